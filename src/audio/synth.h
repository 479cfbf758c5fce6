// Synthesised sound loops (no recorded samples): the engine's harmonic series at a base frequency (pitched by the
// player to the firing frequency), filtered noise for tire skid and wind, and a two-tone horn. Pure functions of
// their parameters; each loop holds whole cycles so it repeats without a click.
#pragma once
#include <cstdint>
#include <vector>

namespace apex::audio {

inline constexpr int kSampleRate = 48000;     ///< [Hz]
inline constexpr double kEngineBaseHz = 50.0; ///< [Hz] fundamental of the engine loops (pitch = f_fire / this)

/// One second of the engine's firing harmonics at kEngineBaseHz: amplitude of harmonic k is k^-rolloff (a rich
/// on-load sound for a small rolloff, a dull overrun sound for a large one). Mono int16.
std::vector<int16_t> engine_loop(double rolloff);
/// One second of noise through a two-pole resonator at centre_hz with quality q (tire squeal, wind).
std::vector<int16_t> noise_loop(double centre_hz, double q, uint32_t seed);
/// One second of a two-tone horn (odd harmonics of both tones).
std::vector<int16_t> horn_loop(double tone1_hz, double tone2_hz);

/// Firing frequency [Hz] of a four-stroke engine: rpm / 60 * cylinders / 2.
inline double firing_frequency(double rpm, int cylinders) { return rpm / 60.0 * cylinders / 2.0; }

}  // namespace apex::audio
