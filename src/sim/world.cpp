#include "sim/world.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "sim/state_hash.h"

namespace apex {

World::World(std::shared_ptr<const GroundMesh> ground, const SimSettings& settings,
             std::unique_ptr<GroundIndex> index)
    : ground_(std::move(ground)), settings_(settings), index_(std::move(index)) {
  physics_ = std::make_unique<PhysicsWorld>(*ground_, settings_.solver, settings_.ground_in_background);
  ground_min_z_ = ground_lowest_z(*ground_);
  if (index_) index_->rebind(*ground_);
  else index_ = std::make_unique<GroundIndex>(*ground_);
}

World::~World() {
  cars_.clear();      // before the bodies they point to
  physics_.reset();
}

CarId World::add_car(const CarParams& car, const SpawnPose& pose) {
  cars_.push_back(std::make_unique<SimCar>(car, pose, *ground_, *index_, *physics_, dt()));
  return cars_.back()->id();
}

CarId World::add_car(const CarParams& car) {
  return add_car(car, SpawnPose{ground_->spawn_position, ground_->spawn_heading, ground_->spawn_at_height});
}

// The step protocol, in order, for every substep: contacts of every car (wheels and chassis with the ground, then
// car with car) -> each car's forces from its inputs, in id order (SimCar::apply_forces) -> one rigid-body step of
// the whole world. Then each car's snapshot and status.
uint32_t World::step(std::span<const DriverInputs> inputs) {
  if (inputs.size() != cars_.size())
    throw std::invalid_argument("World::step: " + std::to_string(inputs.size()) + " inputs for " +
                                std::to_string(cars_.size()) + " cars");
  const double h = dt() / settings_.substeps;
  for (int s = 0; s < settings_.substeps; ++s) {
    physics_->collide(h);
    for (size_t i = 0; i < cars_.size(); ++i) cars_[i]->apply_forces(inputs[i], h);
    physics_->step(h);
  }
  time_ += dt();
  ++steps_;
  last_inputs_.assign(inputs.begin(), inputs.end());
  uint32_t status = kStepOk;
  for (size_t i = 0; i < cars_.size(); ++i) status |= cars_[i]->finish_step(inputs[i], dt(), time_, ground_min_z_);
  return status;
}

uint64_t World::state_hash() const {
  StateHasher h;
  h.add(time_);
  for (const auto& c : cars_) h.add_word(c->state_hash());
  return h.value();
}

}  // namespace apex

namespace apex {

WorldState World::save_state() const {
  WorldState s;
  s.steps = steps_;
  s.time = time_;
  s.random_seed = PhysicsWorld::random_seed();
  for (const auto& c : cars_) s.cars.push_back(c->save_state());
  return s;
}

void World::restore_state(const WorldState& s) {
  if (s.cars.size() != cars_.size())
    throw std::invalid_argument("World::restore_state: a state of " + std::to_string(s.cars.size()) +
                                " cars for a world of " + std::to_string(cars_.size()));
  steps_ = s.steps;
  time_ = s.time;
  PhysicsWorld::set_random_seed(static_cast<unsigned long>(s.random_seed));
  for (size_t i = 0; i < cars_.size(); ++i) {
    cars_[i]->restore_state(s.cars[i]);
    cars_[i]->snap_.time = time_;
  }
  last_inputs_.clear();
}

}  // namespace apex
