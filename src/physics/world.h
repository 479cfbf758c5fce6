// The physics module's public face: cars (chassis + four wheels on Hinge-2 joints each) on a trimesh ground, in ODE.
// No ODE type appears here; everything ODE lives in physics/*.cpp (ARCHITECTURE convention 9).
#pragma once
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "core/frame.h"
#include "core/math.h"
#include "track/ground.h"

namespace apex {

enum class Solver { kQuickStep, kWorldStep };

/// The default is dWorldStep (a direct solve per island of touching bodies), by measurement (bench/README.md,
/// "Solver choice"): cheaper than QuickStep(50) for an apex car, stable from 30 Hz in the stability battery, and a
/// car's trajectory does not depend on cars it never touches (QuickStep reorders its constraints with ODE's one
/// global random generator, so every other car's island shifts it).
struct SolverSettings {
  Solver solver = Solver::kWorldStep;
  int iterations = 50;           ///< QuickStep iterations (with Solver::kQuickStep)
  double erp = 0.2;              ///< [-] global joint error reduction (hinge-2 alignment)
  double cfm = 1e-9;             ///< global constraint force mixing
};

struct ChassisBuild {
  double mass = 0.0;             ///< [kg] sprung body
  Vec3 inertia{0, 0, 0};         ///< [kg m^2] principal moments about the CG, body axes
  Vec3 position{0, 0, 0};        ///< [m] CG, world
  Quat orientation = Quat::Identity();
  Vec3 box_size{1, 1, 1};        ///< [m] collision box
  Vec3 box_offset{0, 0, 0};      ///< [m] box centre relative to the CG, body frame
};

struct WheelBuild {
  Vec3 position{0, 0, 0};        ///< [m] wheel centre at build time = joint anchor, world
  double radius = 0.0, width = 0.0, mass = 0.0, spin_inertia = 0.0;
  bool steerable = false;
  double max_steer = 0.0;        ///< [rad] steering stops
};

struct BodyKinematics {
  Vec3 position{0, 0, 0};        ///< [m] world
  Quat orientation = Quat::Identity();
  Vec3 velocity{0, 0, 0};        ///< [m/s] world
  Vec3 angular_velocity{0, 0, 0};///< [rad/s] world
};

struct WheelKinematics {
  BodyKinematics body;           ///< the wheel body
  Vec3 spin_axis{0, 1, 0};       ///< world, points to the car's left (hinge-2 axis 2)
  Vec3 strut_axis{0, 0, 1};      ///< world, hinge-2 axis 1 (steering and suspension), up
  double steer_angle = 0.0;      ///< [rad] relative to the chassis, positive left
  double spin_rate = 0.0;        ///< [rad/s] relative to the chassis, positive rolling forward
  double travel = 0.0;           ///< [m] along axis 1 from the joint anchor, positive = compression
  double travel_rate = 0.0;      ///< [m/s]
};

struct ContactPatch {
  int contacts = 0;              ///< ODE contact points this step (0 = wheel in the air)
  Vec3 point{0, 0, 0};           ///< [m] world, mean of the contact points
  Vec3 normal{0, 0, 1};          ///< world, from the ground towards the wheel
  double depth = 0.0;            ///< [m] largest penetration
  int surface = 0;               ///< ground surface index under the patch
  bool barrier = false;          ///< one of the wheel's contacts is on a barrier-kind surface (it touched a wall)
  double normal_force = 0.0;     ///< [N] solved contact force of the previous step (the tire's load Fz)
};

/// ERP/CFM of the tire's radial spring as a contact softness, for the whole patch (split over its contacts).
struct TireContact {
  double stiffness = 0.0;        ///< [N/m]
  double damping = 0.0;          ///< [N s/m]
};

/// Wall time spent in collision and in the rigid-body solver since the last reset [s] (`apex bench step`).
struct PhysicsTiming {
  double collide = 0.0;  ///< [s] contact generation (dCollide, contact joints)
  double solve = 0.0;    ///< [s] dWorldStep / dWorldQuickStep
};

/// A car's handle in its world: the index it was added under (0, 1, ...), stable for the world's life.
using CarId = int;

/// One rigid body's dynamic state, the exact values ODE integrates (a replay keyframe saves them bit for bit).
struct BodyState {
  std::array<double, 3> position{};          ///< [m] world
  std::array<double, 4> quaternion{1, 0, 0, 0};  ///< w x y z, as ODE holds it (its rotation matrix is derived)
  std::array<double, 3> velocity{};          ///< [m/s] world
  std::array<double, 3> angular_velocity{};  ///< [rad/s] world
};

/// Everything of a car in the physics engine that the next step depends on and that is not fixed when it is built
/// (masses, joint anchors and axes relative to the bodies, contact softness): the five bodies and each tire
/// patch's normal force of the last step (the tire's load in the next step, before the solver runs again).
/// Per-step commands (suspension ERP/CFM, motors, forces) are set anew by the car every substep.
struct PhysicsCarState {
  std::array<BodyState, 1 + kNumWheels> bodies{};  ///< chassis, then wheels fl fr rl rr
  std::array<double, kNumWheels> patch_normal_force{};  ///< [N] ContactPatch::normal_force
};

/// One car's five bodies and four Hinge-2 joints in a PhysicsWorld: its per-step commands and queries. Owned by
/// the world (PhysicsWorld::car); commands are given before the world's collide/step.
///
/// The wheel bodies do not spin: the driveline integrates each wheel's spin (vehicle/driveline.h), and the
/// world holds each wheel body turning with the chassis about its axle, as a spin-locking motor would but without
/// its constraint row (four rows fewer for the solver, a quarter of its work): before the solver, every torque
/// applied to a wheel body about its spin axis (the tire's force at the patch, its moments) is carried over to
/// the chassis, which is what that motor transmitted; after it, the wheel's spin relative to the chassis (left
/// by contact with another car, or the chassis' own pitch acceleration) is set back to zero.
class PhysicsCar {
 public:
  ~PhysicsCar();
  PhysicsCar(const PhysicsCar&) = delete;
  PhysicsCar& operator=(const PhysicsCar&) = delete;

  CarId id() const;
  /// Moves the car to a new build configuration (same car, another place): bodies at rest, steering centred.
  void place(const ChassisBuild& chassis, const std::array<WheelBuild, kNumWheels>& wheels);
  /// Chassis and wheel velocities for a car rolling straight at v [m/s] along its heading (used by --speed-kmh;
  /// the driveline holds the wheels' spin).
  void set_rolling_speed(double v, const std::array<double, kNumWheels>& radius);

  // --- per-step commands, before the world's collide/step ---
  /// The tires' radial springs, as the softness of the wheel-ground contacts the next collide makes.
  void set_tire_contact(const std::array<TireContact, kNumWheels>& tires);
  void set_suspension(int wheel, double erp, double cfm);
  void set_steer_target(int wheel, double angle, double max_torque, double dt);
  void add_wheel_force(int wheel, const Vec3& force, const Vec3& point);
  void add_wheel_torque(int wheel, const Vec3& torque);
  void add_chassis_force(const Vec3& force, const Vec3& point);
  /// Force along the strut between wheel and chassis (positive pushes the wheel down, the chassis up).
  void add_strut_force(int wheel, double force);

  /// The wheel's patch on the ground (track contacts only: another car's body never makes a tire patch).
  const ContactPatch& patch(int wheel) const;
  WheelKinematics wheel(int wheel) const;
  BodyKinematics chassis() const;
  /// Torque [N m] that the steering actuator applied to the wheel about its steering axis in the last step
  /// (positive turns the wheel left): what the rack must hold against the tires, for force feedback.
  double steer_axis_torque(int wheel) const;
  /// Angle [rad] between the wheel's spin axis and the plane normal to the strut axis (Hinge-2 joint error).
  double joint_error(int wheel) const;
  /// All body positions, orientations and velocities (for state hashes and the watchdog): per body (chassis,
  /// then wheels fl fr rl rr) position, linear velocity, angular velocity (world), quaternion w x y z.
  std::vector<double> state_vector() const;
  /// Kinetic plus gravitational potential energy of the five bodies [J], z = 0 as datum (spring energy excluded).
  double mechanical_energy() const;
  /// Contact points this step between this car and other cars (chassis boxes and wheels).
  int car_contacts() const;
  /// The dynamic state, bit-exact (PhysicsCarState); restore_state puts it back exactly, the bodies' rotation
  /// matrices recomputed from the quaternions as ODE's own step does. Between steps only.
  PhysicsCarState save_state() const;
  void restore_state(const PhysicsCarState& s);
  /// Contact points this step between the chassis box and the ground (bottoming, a roll, a wall).
  int chassis_ground_contacts() const;
  /// One of them is on a barrier-kind surface: the body hit a wall (track limits: sim/track_limits.h).
  bool chassis_barrier_contact() const;

 private:
  friend class PhysicsWorld;
  struct Impl;
  explicit PhysicsCar(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The ground and any number of cars in one ODE world: one nested collision space per car, one contact group.
/// Wheels against the ground get the tire's normal-only contact (the tire model adds the tangential forces);
/// chassis against the ground, and every car-to-car pair (boxes and wheels), get ordinary ODE Coulomb friction.
class PhysicsWorld {
 public:
  /// Collides with `ground`'s own arrays: the mesh must outlive the world. The ground's tiles near its spawn are
  /// collision-ready on return; with `background_ground` the rest are built on a worker thread while the cars
  /// drive (a wheel reaching one first builds it then), else here.
  PhysicsWorld(const GroundMesh& ground, const SolverSettings& solver, bool background_ground = true);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Builds a car in its build configuration; its id is the number of cars before it.
  CarId add_car(const ChassisBuild& chassis, const std::array<WheelBuild, kNumWheels>& wheels);
  int car_count() const;
  PhysicsCar& car(CarId id);
  const PhysicsCar& car(CarId id) const;
  void set_solver(const SolverSettings& s);

  /// Collision of every car, in id order: creates this step's contacts and fills the patches (normal force is last
  /// step's), then the car-to-car contacts.
  void collide(double dt);
  /// One rigid-body step of dt with the configured solver; afterwards the patches' normal forces are updated.
  void step(double dt);

  const PhysicsTiming& timing() const;
  void reset_timing();
  /// ODE's process-wide random generator, which QuickStep reorders its constraints with: part of the state a
  /// replay keyframe saves (with dWorldStep it is never drawn from).
  static unsigned long random_seed();
  static void set_random_seed(unsigned long seed);
  /// Makes the whole ground collision-ready (waits for the worker).
  void finish_ground();
  /// Ground pieces collision-ready and in all.
  std::pair<size_t, size_t> ground_pieces() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The height [m] of the ground as the physics engine collides with it (triangles and terrain) under each (x, y)
/// of `points`: the nearest hit of a ray cast straight down from z_top [m]; NaN where it meets nothing. Builds its
/// own collision of `ground` (for tests and checks; a car's contacts come from PhysicsWorld).
std::vector<double> collision_heights(const GroundMesh& ground, const std::vector<Vec2>& points, double z_top);

/// Quarter-car rig: a sprung mass on a Hinge-2 suspension whose hub is welded to the world, no gravity, released
/// from x0 [m] along the strut with the given suspension ERP/CFM at step h [s]. Returns the displacement [m] after
/// every step. Shows what the ERP/CFM conversion really does at a step size.
std::vector<double> quarter_car_free_response(double mass, double erp, double cfm, double h, double x0,
                                              double duration);

}  // namespace apex
