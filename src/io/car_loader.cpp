#include "io/car_loader.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/units.h"
#include "vehicle/engine.h"
#include "io/toml_reader.h"

namespace apex {
namespace {

const Range kAny = Range::any();
const Range kUnit = Range::closed(0.0, 1.0);

// Physical bounds (issue 13): every dimensional key has a range that holds any road vehicle, from a kart to a
// heavy truck, so that a typo (an extra three zeros, a unit slip) is named at load time instead of reaching the
// physics engine as a value it cannot integrate. Each bound's reason is beside it; docs/params.md lists them.
const Range kMass = Range::closed(50.0, 50000.0);            // [kg] a kart with its driver to a loaded truck
const Range kInertia = Range::closed(1.0, 1e6);              // [kg m^2] a kart's ~10 to a truck's ~3e5
const Range kCarLength = Range::closed(0.5, 20.0);           // [m] wheelbase and body length
const Range kCarWidth = Range::closed(0.3, 5.0);             // [m] track and body width
const Range kCarHeight = Range::left_open(0.0, 5.0);         // [m] CG and body heights
const Range kClearance = Range::closed(0.0, 2.0);            // [m] body above the ground
const Range kSpring = Range::closed(100.0, 1e7);             // [N/m] a soft seat to a solid-axle truck
const Range kDamper = Range::left_open(0.0, 1e6);            // [N s/m]
const Range kTravel = Range::left_open(0.0, 1.0);            // [m] suspension travel each way
const Range kBumpStop = Range::left_open(0.0, 1e8);          // [N/m]
const Range kRollBar = Range::closed(0.0, 1e7);              // [N m/rad]
const Range kTorque = Range::closed(0.0, 2e4);               // [N m] engine: a truck diesel makes ~3500
const Range kDrivelineTorque = Range::left_open(0.0, 1e5);   // [N m] clutch, brakes, steering rack
const Range kRpm = Range::closed(0.0, 30000.0);              // [rpm] engine speeds
const Range kEngineInertia = Range::left_open(0.0, 100.0);   // [kg m^2] crank, flywheel, clutch
const Range kRatio = Range::closed(0.05, 50.0);              // [-] gear, reverse and final drive ratios
const Range kRate = Range::left_open(0.0, 1e4);              // [1/s] controller and pressure rates
const Range kSpeed = Range::closed(0.0, 100.0);              // [m/s] controller speed thresholds

// A coefficient per rpm becomes one per rad/s with the same physical meaning: x/rpm = x * (rpm per rad/s)/(rad/s).
constexpr double kRpmPerRadPerS = units::rad_per_s_to_rpm(1.0);  // 60/(2 pi)

double rpm(const TomlTable& t, std::string_view key, const Range& range) {
  return units::rpm_to_rad_per_s(t.number(key, range));
}

std::vector<double> rpm_array(const TomlTable& t, std::string_view key, const Range& each, std::size_t min_size,
                              Order order) {
  std::vector<double> v = t.number_array(key, each, min_size, order);
  for (double& x : v) x = units::rpm_to_rad_per_s(x);
  return v;
}

// A string that must not be empty (the name, a file reference).
std::string non_empty(const TomlTable& t, std::string_view key) {
  std::string s = t.string(key);
  if (t.has(key) && s.empty()) t.fail(key, "must not be empty");
  return s;
}

void read_chassis(const TomlTable& t, CarParams& car) {
  ChassisParams& c = car.chassis;
  c.total_mass = t.number("total_mass_kg", kMass);
  c.cg_height = t.number("cg_height_m", kCarHeight);
  c.front_weight_fraction = t.number("front_weight_fraction", Range::open(0.0, 1.0));
  car.wheelbase = t.number("wheelbase_m", kCarLength);
  c.inertia_xx = t.number("roll_inertia_kg_m2", kInertia);
  c.inertia_yy = t.number("pitch_inertia_kg_m2", kInertia);
  c.inertia_zz = t.number("yaw_inertia_kg_m2", kInertia);
  c.body_length = t.number("body_length_m", kCarLength);
  c.body_width = t.number("body_width_m", kCarWidth);
  c.body_height = t.number("body_height_m", kCarHeight);
  c.body_ground_clearance = t.number("body_ground_clearance_m", kClearance);
}

AxleSuspensionParams read_axle(const TomlTable& t) {
  AxleSuspensionParams a;
  a.track = t.number("track_m", kCarWidth);
  a.spring_rate = t.number("spring_rate_N_per_m", kSpring);
  a.damper_bump = t.number("damper_bump_N_s_per_m", kDamper);
  a.damper_rebound = t.number("damper_rebound_N_s_per_m", kDamper);
  a.travel_bump = t.number("travel_bump_m", kTravel);
  a.travel_rebound = t.number("travel_rebound_m", kTravel);
  a.bump_stop_rate = t.number("bump_stop_rate_N_per_m", kBumpStop);
  a.anti_roll_rate = t.number("anti_roll_rate_N_m_per_rad", kRollBar);
  return a;
}

SteeringParams read_steering(const TomlTable& t) {
  SteeringParams s;
  s.max_steer = units::deg_to_rad(t.number("max_steer_deg", Range::left_open(0.0, 60.0)));
  s.steering_ratio = t.number("steering_ratio", Range::closed(1.0, 100.0));
  s.ackermann = t.number("ackermann", kUnit);
  s.max_steer_torque = t.number("max_steer_torque_N_m", kDrivelineTorque);
  s.mechanical_trail = t.number("mechanical_trail_m", Range::closed(-0.1, 0.2));
  return s;
}

EngineParams read_engine(const TomlTable& t) {
  EngineParams e;
  const std::string curve = t.selector("torque_curve", {"table", "quadratic"});
  if (curve == "table") {
    t.forbid({"quadratic_c0_N_m", "quadratic_c1_N_m_per_rpm", "quadratic_c2_N_m_per_rpm2"},
             R"(torque_curve = "table")");
    e.curve = TorqueCurveKind::kTable;
    e.table_speed = rpm_array(t, "torque_table_rpm", kRpm, 2, Order::kAscending);
    e.table_torque = t.number_array("torque_table_N_m", kTorque, 2);
  } else if (curve == "quadratic") {
    t.forbid({"torque_table_rpm", "torque_table_N_m"}, R"(torque_curve = "quadratic")");
    e.curve = TorqueCurveKind::kQuadratic;
    // T(rpm) = c0 + c1 rpm + c2 rpm^2 with rpm = kRpmPerRadPerS * omega, rewritten in omega.
    e.quad_c0 = t.number("quadratic_c0_N_m");
    e.quad_c1 = t.number("quadratic_c1_N_m_per_rpm") * kRpmPerRadPerS;
    e.quad_c2 = t.number("quadratic_c2_N_m_per_rpm2") * kRpmPerRadPerS * kRpmPerRadPerS;
  }
  e.idle_speed = rpm(t, "idle_rpm", Range::left_open(0.0, 30000.0));
  e.redline_speed = rpm(t, "redline_rpm", Range::left_open(0.0, 30000.0));
  e.limiter_hysteresis = rpm(t, "limiter_hysteresis_rpm", kRpm);
  e.inertia = t.number("inertia_kg_m2", kEngineInertia);
  e.friction_torque = t.number("friction_N_m", kTorque);
  e.friction_per_speed = t.number("friction_N_m_per_rpm", Range::closed(0.0, 10.0)) * kRpmPerRadPerS;
  e.throttle_gamma = t.number("throttle_gamma", Range::closed(0.1, 10.0));
  e.idle_gain = t.number("idle_gain_per_rpm", Range::closed(0.0, 1.0)) * kRpmPerRadPerS;
  e.stall_speed = rpm(t, "stall_rpm", kRpm);
  const double cyl = t.number("cylinders", Range::closed(1, 16));
  if (t.has("cylinders") && cyl != std::floor(cyl)) t.fail("cylinders", "must be a whole number");
  e.cylinders = std::isfinite(cyl) ? static_cast<int>(cyl) : 0;  // NaN: the key is missing, finish() says so
  return e;
}

// Checks between keys run after finish(), when no value is a placeholder for a missing key.
void check_engine(const TomlTable& t, const EngineParams& e) {
  if (e.curve == TorqueCurveKind::kTable && e.table_speed.size() != e.table_torque.size()) {
    t.fail("torque_table_rpm", "must have the same length as " + t.key_path("torque_table_N_m"));
  }
  if (!(e.redline_speed > e.idle_speed)) t.fail("redline_rpm", "must be greater than " + t.key_path("idle_rpm"));
  if (!(e.stall_speed < e.idle_speed)) t.fail("stall_rpm", "must be less than " + t.key_path("idle_rpm"));
  if (e.curve == TorqueCurveKind::kQuadratic) {
    // The curve's largest value between standstill and the redline (its ends and its vertex) within kTorque.
    double peak = std::max(engine_full_torque(e, 0.0), engine_full_torque(e, e.redline_speed));
    if (e.quad_c2 < 0.0) {
      const double w = -e.quad_c1 / (2.0 * e.quad_c2);
      if (w > 0.0 && w < e.redline_speed) peak = std::max(peak, engine_full_torque(e, w));
    }
    if (!kTorque.contains(peak)) {
      char reach[32];  // %g: a peak of any size (a cast to an integer is undefined past its range)
      std::snprintf(reach, sizeof reach, std::fabs(peak) < 1e9 ? "%.0f" : "%.3g", peak);
      t.fail("quadratic_c0_N_m", std::string("the curve reaches ") + reach + " N m below the redline, " +
                                     kTorque.describe());
    }
  }
}

ClutchParams read_clutch(const TomlTable& t) {
  ClutchParams c;
  c.max_torque = t.number("max_torque_N_m", kDrivelineTorque);
  c.auto_launch = t.boolean("auto_launch");
  c.launch_engage_start = rpm(t, "launch_engage_start_rpm", kRpm);
  c.launch_engage_full = rpm(t, "launch_engage_full_rpm", kRpm);  // > start: check_clutch
  return c;
}

void check_clutch(const TomlTable& t, const ClutchParams& c) {
  if (!(c.launch_engage_full > c.launch_engage_start)) {
    t.fail("launch_engage_full_rpm", "must be greater than " + t.key_path("launch_engage_start_rpm"));
  }
}

DrivelineParams read_driveline(const TomlTable& t) {
  DrivelineParams d;
  d.gear_ratios = t.number_array("gear_ratios", kRatio, 1, Order::kDescending);
  d.reverse_ratio = t.number("reverse_ratio", kRatio);
  d.final_drive = t.number("final_drive", kRatio);
  d.efficiency = t.number("efficiency", Range::left_open(0.0, 1.0));
  d.shift_time = t.number("shift_time_s", Range::closed(0.0, 5.0));
  d.layout = t.string_enum("layout", {"rear", "front"}) == "front" ? DriveLayout::kFront : DriveLayout::kRear;
  const std::string diff = t.selector("differential", {"open", "limited_slip"});
  if (diff == "limited_slip") {
    d.diff = DiffKind::kLimitedSlip;
    d.lsd_preload = t.number("lsd_preload_N_m", kTorque);
    d.lsd_ramp = t.number("lsd_ramp", Range::closed(0.0, 10.0));
  } else if (diff == "open") {
    t.forbid({"lsd_preload_N_m", "lsd_ramp"}, R"(differential = "open")");
    d.diff = DiffKind::kOpen;
  }
  const TomlTable map = t.sub("shift_map");
  d.shift_throttle = map.number_array("throttle", kUnit, 1, Order::kAscending);
  d.upshift_speed = rpm_array(map, "upshift_rpm", kRpm, 1, Order::kAny);
  d.downshift_speed = rpm_array(map, "downshift_rpm", kRpm, 1, Order::kAny);
  d.min_time_between_shifts = map.number("min_time_between_shifts_s", Range::closed(0.0, 60.0));
  return d;
}

void check_driveline(const TomlTable& t, const DrivelineParams& d) {
  const TomlTable map = t.sub("shift_map");
  const std::string throttle = map.key_path("throttle");
  if (d.upshift_speed.size() != d.shift_throttle.size()) {
    map.fail("upshift_rpm", "must have the same length as " + throttle);
  }
  if (d.downshift_speed.size() != d.shift_throttle.size()) {
    map.fail("downshift_rpm", "must have the same length as " + throttle);
  }
  // A downshift point at or above the upshift point would make the shifter hunt between two gears.
  for (std::size_t i = 0; i < d.downshift_speed.size(); ++i) {
    if (!(d.downshift_speed[i] < d.upshift_speed[i])) {
      map.fail_element("downshift_rpm", i, "must be below " + map.key_path("upshift_rpm"));
    }
  }
}

BrakeParams read_brakes(const TomlTable& t) {
  BrakeParams b;
  b.max_torque = t.number("max_torque_N_m", kDrivelineTorque);
  b.front_bias = t.number("front_bias", kUnit);
  b.handbrake_torque = t.number("handbrake_torque_N_m", Range::closed(0.0, 1e5));
  return b;
}

// ABS and traction control: every key is required even with enabled = false, so that a car file carries a
// complete, checked set that one switch (`apex sweep --set abs.enabled=true,false`) turns on.
AbsParams read_abs(const TomlTable& t) {
  AbsParams a;
  a.enabled = t.boolean("enabled");
  a.release_slip = t.number("slip_threshold", Range::left_open(0.0, 1.0));
  a.reapply_slip = t.number("reapply_slip_threshold", Range::closed(0.0, 1.0));  // < slip_threshold: check_abs
  a.release_rate = t.number("release_rate_per_s", kRate);
  a.apply_rate = t.number("apply_rate_per_s", kRate);
  a.rebuild_fraction = t.number("rebuild_fraction", Range::left_open(0.0, 1.0));
  a.probe_rate = t.number("probe_rate_per_s", kRate);
  a.control_period = t.number("control_period_s", Range::left_open(0.0, 0.1));
  a.min_speed = t.number("min_speed_m_per_s", kSpeed);
  return a;
}

void check_abs(const TomlTable& t, const AbsParams& a) {
  if (!(a.reapply_slip < a.release_slip)) {
    t.fail("reapply_slip_threshold", "must be less than " + t.key_path("slip_threshold"));
  }
}

TractionControlParams read_traction_control(const TomlTable& t) {
  TractionControlParams c;
  c.enabled = t.boolean("enabled");
  c.slip_target = t.number("slip_target", Range::left_open(0.0, 1.0));
  c.slip_band = t.number("slip_band", Range::left_open(0.0, 1.0));
  c.cut_rate = t.number("cut_rate_per_s", kRate);
  c.restore_rate = t.number("restore_rate_per_s", kRate);
  c.control_period = t.number("control_period_s", Range::left_open(0.0, 0.1));
  c.min_reference_speed = t.number("min_reference_speed_m_per_s", Range::left_open(0.0, 100.0));
  return c;
}

AeroParams read_aero(const TomlTable& t) {
  AeroParams a;
  const std::string model = t.selector("drag_model", {"coefficient", "combined"});
  if (model == "coefficient") {
    t.forbid({"drag_constant_N_s2_per_m2"}, R"(drag_model = "coefficient")");
    a.drag = DragModel::kCoefficient;
    a.drag_coefficient = t.number("drag_coefficient", Range::closed(0.0, 5.0));
    a.frontal_area = t.number("frontal_area_m2", Range::left_open(0.0, 50.0));
    a.air_density = t.number("air_density_kg_per_m3", Range::closed(0.1, 5.0));
  } else if (model == "combined") {
    t.forbid({"drag_coefficient", "frontal_area_m2", "air_density_kg_per_m3"}, R"(drag_model = "combined")");
    a.drag = DragModel::kCombined;
    a.drag_constant = t.number("drag_constant_N_s2_per_m2", Range::closed(0.0, 100.0));
  }
  a.downforce_front = t.number("downforce_front_N_s2_per_m2", Range::closed(0.0, 100.0));
  a.downforce_rear = t.number("downforce_rear_N_s2_per_m2", Range::closed(0.0, 100.0));
  return a;
}

ResistanceParams read_resistance(const TomlTable& t) {
  ResistanceParams r;
  const std::string model = t.selector("rolling_model", {"load", "linear"});
  if (model == "linear") {
    r.rolling = RollingModel::kLinear;
    r.linear_coefficient = t.number("linear_coefficient_N_s_per_m", Range::closed(0.0, 1e4));
  } else if (model == "load") {
    t.forbid({"linear_coefficient_N_s_per_m"}, R"(rolling_model = "load")");
    r.rolling = RollingModel::kLoad;
  }
  return r;
}

// A tire file named by the car: relative to the car file's directory, reported lexically normalised.
TireParams referenced_tire(const TomlTable& tires, std::string_view key, const std::string& relative) {
  namespace fs = std::filesystem;
  const fs::path resolved = (fs::path(tires.file()).parent_path() / relative).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) tires.fail(key, "file not found: " + resolved.string());
  TireParams p = load_tire(resolved.string());
  check_tire_for_a_car(p);
  return p;
}

// Combinations no car has, once every key and both tires are read: the physics engine would refuse them or
// could not integrate them.
void check_whole_car(const TomlTable& chassis, const TomlTable& tires, const CarParams& car) {
  const ChassisParams& c = car.chassis;
  double wheels = 0.0;
  for (int i = 0; i < 4; ++i) wheels += car.tire(i).mass;  // fl fr rl rr
  if (!(c.total_mass - wheels >= 20.0))
    chassis.fail("total_mass_kg", "leaves " + std::to_string(static_cast<int>(c.total_mass - wheels)) +
                                      " kg for the body after the four wheels' " +
                                      std::to_string(static_cast<int>(wheels)) + " kg; it needs at least 20 kg");
  const double ixx = c.inertia_xx, iyy = c.inertia_yy, izz = c.inertia_zz;
  if (ixx > iyy + izz || iyy > ixx + izz || izz > ixx + iyy)
    chassis.fail(ixx > iyy + izz ? "roll_inertia_kg_m2" : iyy > ixx + izz ? "pitch_inertia_kg_m2" : "yaw_inertia_kg_m2",
                 "is more than the other two together: no rigid body has such inertias");
  const double roof = c.body_ground_clearance + c.body_height;
  if (!(c.cg_height < roof))
    chassis.fail("cg_height_m", "is at or above the body's roof (body_ground_clearance_m + body_height_m = " +
                                    std::to_string(roof) + " m)");
  for (const char* axle : {"front", "rear"}) {
    const TireParams& t = std::string(axle) == "front" ? car.front_tire : car.rear_tire;
    if (!(2.0 * t.radius < car.wheelbase))
      tires.fail(axle, "the tire's diameter (" + std::to_string(2.0 * t.radius) + " m) does not fit in the " +
                           "wheelbase (" + std::to_string(car.wheelbase) + " m)");
  }
}

}  // namespace

CarParams load_car(const std::string& path, const std::vector<TomlOverride>& overrides) {
  const TomlTable root = TomlTable::load(path, overrides);
  CarParams car;
  car.source_file = path;
  car.name = non_empty(root, "name");
  const TomlTable chassis = root.sub("chassis");
  read_chassis(chassis, car);
  const TomlTable suspension = root.sub("suspension");
  car.front = read_axle(suspension.sub("front"));
  car.rear = read_axle(suspension.sub("rear"));
  const TomlTable tires = root.sub("tires");
  const std::string front_tire = non_empty(tires, "front");
  const std::string rear_tire = non_empty(tires, "rear");
  car.steering = read_steering(root.sub("steering"));
  const TomlTable engine = root.sub("engine");
  car.engine = read_engine(engine);
  const TomlTable clutch = root.sub("clutch");
  car.clutch = read_clutch(clutch);
  const TomlTable driveline = root.sub("driveline");
  car.driveline = read_driveline(driveline);
  car.brakes = read_brakes(root.sub("brakes"));
  const TomlTable abs_table = root.sub("abs");
  car.abs = read_abs(abs_table);
  car.traction_control = read_traction_control(root.sub("traction_control"));
  car.aero = read_aero(root.sub("aero"));
  car.resistance = read_resistance(root.sub("resistance"));
  root.finish();

  check_engine(engine, car.engine);
  check_clutch(clutch, car.clutch);
  check_driveline(driveline, car.driveline);
  check_abs(abs_table, car.abs);
  // The tire files are read last, so that a problem in the car file itself is reported first.
  car.front_tire = referenced_tire(tires, "front", front_tire);
  car.rear_tire = referenced_tire(tires, "rear", rear_tire);
  check_whole_car(chassis, tires, car);
  return car;
}

std::string resolved_car_toml(const std::string& path, const std::vector<TomlOverride>& overrides) {
  namespace fs = std::filesystem;
  const TomlTable root = TomlTable::load(path, overrides);
  const TomlTable tires = root.sub("tires");
  // As referenced_tire resolves them, then absolute: the copy lives in another folder.
  auto absolute = [&](const char* key) {
    return fs::absolute((fs::path(path).parent_path() / tires.string(key)).lexically_normal()).lexically_normal().string();
  };
  return root.to_toml({{"tires.front", absolute("front")}, {"tires.rear", absolute("rear")}});
}

}  // namespace apex
