#include "sim/simulation.h"

namespace apex {

Simulation::Simulation(const CarParams& car, const GroundMesh& ground, const SimSettings& settings)
    : Simulation(car, std::make_shared<const GroundMesh>(ground), settings) {}

Simulation::Simulation(const CarParams& car, std::shared_ptr<const GroundMesh> ground, const SimSettings& settings,
                       std::unique_ptr<GroundIndex> index)
    : world_(std::move(ground), settings, std::move(index)), car_(&world_.car(world_.add_car(car))) {}

}  // namespace apex
