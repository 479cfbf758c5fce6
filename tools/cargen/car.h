// The car model's generators. Model frame = apex vehicle frame (x forward, y left, z up, metres) with the origin
// on the ground midway between the axles; wheels are a separate model with the spin axis along +y (outer face +y)
// and the origin at the wheel centre. Dimensions are the Corvette C5's (params/cars/corvette_c5.toml).
#pragma once

#include "mesh.h"

namespace cargen {

constexpr double kWheelbase = 2.654;   // [m]
constexpr double kTrack = 1.576;       // [m]
constexpr double kWheelRadius = 0.339; // [m] P275/40ZR18
constexpr double kWheelWidth = 0.275;  // [m]

// Body (paint), cabin (glass), lights (headlight, taillight), underbody (trim).
trackgen::Scene make_body();
// Tire (rubber), rim and spokes (rim), hub (trim).
trackgen::Scene make_wheel();

}  // namespace cargen
