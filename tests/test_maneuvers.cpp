// The test maneuvers (sim/maneuver) and scenario files (io/scenario_loader): each controller does what it says,
// and each headline result is plausible against a closed form or the published C5 figure, with the tolerance and
// the physics it checks written next to it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/scenario_loader.h"
#include "io/telemetry_csv.h"
#include "error_of.h"
#include "sim/maneuver.h"
#include "support.h"

namespace apex {
namespace {

using test::g0;

struct Outcome {
  ManeuverResult r;
  std::vector<SimSnapshot> snaps;
};

Outcome run(const ManeuverSpec& m, double hz = 250.0, bool keep = false) {
  GroundMesh g = make_ground(default_ground_for(m.kind));
  place_for_maneuver(m.kind, g);
  Simulation sim(test::c5(), g, test::at_rate(hz));
  Outcome out;
  out.r = run_maneuver(sim, m, [&](const SimSnapshot& s) {
    if (keep) out.snaps.push_back(s);
  });
  EXPECT_TRUE(out.r.ok) << out.r.message;
  return out;
}

ManeuverSpec spec(ManeuverKind k) {
  ManeuverSpec m;
  m.kind = k;
  return m;
}

/// A constant-speed steering maneuver at v [m/s] with road-wheel steer [rad] (step size or sine amplitude).
ManeuverSpec steering(ManeuverKind k, double v, double steer, double duration) {
  ManeuverSpec m = spec(k);
  m.initial_speed = v;
  m.steer = steer;
  m.duration = duration;
  return m;
}

// ISO 4138 constant radius: the driver holds the 40 m circle (within 0.3 m up to 0.6 g, and never more than 1 m
// off before the test ends at the limit), the steer at 0 g is the Ackermann angle L/R (kinematics), and the car
// understeers mildly (front roll stiffness 25 kN m/rad vs 10 rear): 0.2..3 deg/g.
TEST(Maneuver, SteadyStateCircleHoldsTheRadiusAndGivesTheUndersteerGradient) {
  ManeuverSpec m = spec(ManeuverKind::kSteadyStateCircle);
  m.radius = 40.0;
  m.initial_speed = 4.0;
  m.speed_ramp = 0.5;
  const Outcome r = run(m, 250.0, true);
  const Vec2 centre(-400.0, 40.0);
  double dev_linear = 0.0, dev_all = 0.0, ay_f = 0.0;
  for (const SimSnapshot& s : r.snaps) {
    if (s.speed < 3.9) continue;
    ay_f += (s.accel_body.y() - ay_f) * 0.01;
    const double d = std::fabs((Vec2(s.chassis.position.x(), s.chassis.position.y()) - centre).norm() - 40.0);
    dev_all = std::max(dev_all, d);
    if (ay_f < 0.6 * g0) dev_linear = std::max(dev_linear, d);
  }
  EXPECT_LT(dev_linear, 0.3);
  EXPECT_LT(dev_all, 1.05);
  EXPECT_GT(r.r.value("max lateral accel"), 0.65);
  // 0.5 deg: the linear fit over 0.1-0.4 g extrapolates the tires' cornering curve, which the Magic Formula bends
  // already there (the fit's intercept sits 0.4 deg above L/R with the C5's tyres, 0.1 deg with the '89 set).
  EXPECT_NEAR(r.r.value("steer at 0 g (fit)"), r.r.value("Ackermann angle L/R"), 0.5);
  EXPECT_GT(r.r.value("understeer gradient"), 0.2);
  EXPECT_LT(r.r.value("understeer gradient"), 3.0);
  EXPECT_GT(r.r.understeer_curve.size(), 50u);
  // One gear from the run-in to the limit (ISO 4138): an automatic upshift in the 0.1-0.4 g band opened the clutch
  // there. The C5's first gear reaches 1.2 g on 40 m (22 m/s) below the redline.
  EXPECT_EQ(r.r.value("gear held"), 1.0);
  for (const SimSnapshot& s : r.snaps)
    if (s.time > 0.5) ASSERT_EQ(s.gear, 1) << "t = " << s.time;
}

// ISO 7401 step steer: the input is a step (zero before, a linear ramp over steer_time, then constant to the
// end), the steady yaw-rate gain matches the linear bicycle model r/delta = v / (L + K v^2) with the understeer
// gradient K measured on the circle (15 %), and the response is that of a damped car (90 % in 0.05..0.5 s,
// overshoot under 30 %).
TEST(Maneuver, StepSteerInputIsAStepAndTheGainMatchesTheBicycleModel) {
  ManeuverSpec m = steering(ManeuverKind::kStepSteer, 80.0 / 3.6, 0.02, 3.0);
  m.steer_time = 0.1;
  const Outcome r = run(m, 250.0, true);
  // The step starts after the roll-in (2 s or more, until the speed holds); find it.
  size_t i0 = 0;
  while (i0 < r.snaps.size() && r.snaps[i0].inputs.steer_angle == 0.0) ++i0;
  ASSERT_LT(i0, r.snaps.size());
  const double t0 = r.snaps[i0].time - 2.0 / 250.0;  // the maneuver started one step before the first non-zero steer
  for (size_t i = i0; i < r.snaps.size(); ++i) {
    const double t = r.snaps[i].time - t0, want = 0.02 * std::min(1.0, (t - 1.0 / 250.0) / 0.1);
    ASSERT_NEAR(r.snaps[i].inputs.steer_angle, want, 1e-9) << "t = " << t;
  }
  for (size_t i = 0; i < i0; ++i) ASSERT_EQ(r.snaps[i].inputs.steer_angle, 0.0);

  ManeuverSpec c = spec(ManeuverKind::kSteadyStateCircle);
  c.initial_speed = 4.0;
  c.speed_ramp = 0.5;
  const double K = units::deg_to_rad(run(c).r.value("understeer gradient")) / g0;  // [rad/(m/s^2)]
  const double v = m.initial_speed, L = test::c5().wheelbase;
  EXPECT_NEAR(r.r.value("yaw-rate gain"), v / (L + K * v * v), 0.15 * v / (L + K * v * v));
  EXPECT_GT(r.r.value("yaw-rate response time (50 % steer to 90 %)"), 0.05);
  EXPECT_LT(r.r.value("yaw-rate response time (50 % steer to 90 %)"), 0.5);
  EXPECT_GE(r.r.value("yaw-rate overshoot"), 0.0);
  EXPECT_LT(r.r.value("yaw-rate overshoot"), 30.0);
}

// ISO 7401's steady state and constant speed: the speed holds before the step (within 0.2 km/h of the target), the
// steady values are the mean over 2-3 s after the step, so a run of 8 s gives the same numbers as one of 3 s to
// the last bit (before, the last second's mean was taken while the held throttle let the speed fall: 5.96 1/s at
// 4 s, 5.77 at 10 s); and a step beyond the steering lock is refused, not divided by an angle never reached.
TEST(Maneuver, StepSteerSteadyStateDoesNotDependOnTheDuration) {
  const ManeuverResult a = run(steering(ManeuverKind::kStepSteer, 80.0 / 3.6, 0.02, 3.0)).r;
  const ManeuverResult b = run(steering(ManeuverKind::kStepSteer, 80.0 / 3.6, 0.02, 8.0)).r;
  EXPECT_NEAR(a.value("speed at the step"), 80.0, 0.2);
  for (const char* k : {"yaw-rate gain", "steady lateral accel", "yaw-rate overshoot",
                        "speed in the steady state (2-3 s after the step)"})
    EXPECT_EQ(a.value(k), b.value(k)) << k;
  ManeuverSpec past_lock = steering(ManeuverKind::kStepSteer, 80.0 / 3.6, units::deg_to_rad(45.0), 3.0);
  EXPECT_EQ(test::error_of([&] { check_maneuver(test::c5(), past_lock); }),
            "maneuver.steer_deg: a road-wheel angle of 45 deg is beyond the car's steering lock (max_steer_deg = 30)");
}

// Sine steer at 0.5 Hz, well below the yaw natural frequency: the yaw-rate gain is near the steady gain of the
// step (20 %), and the yaw rate lags the steer by a small positive phase (0..45 deg).
TEST(Maneuver, SineSteerAtLowFrequencyIsNearSteadyState) {
  ManeuverSpec m = steering(ManeuverKind::kSineSteer, 80.0 / 3.6, 0.015, 0.0);
  m.frequency = 0.5;
  m.cycles = 3;
  const ManeuverResult sine = run(m).r;
  const double gain = sine.value("yaw-rate gain");
  const double steady = run(steering(ManeuverKind::kStepSteer, m.initial_speed, 0.015, 3.0)).r.value("yaw-rate gain");
  EXPECT_NEAR(gain, steady, 0.2 * steady);
  const double lag = sine.value("yaw-rate phase lag");
  EXPECT_GT(lag, 0.0);
  EXPECT_LT(lag, 45.0);
}

// Straight line against the published C5 (docs/corvette_c5.md) at 250 Hz: 0-60 mph 4.8 s (one-foot rollout),
// quarter mile 13.3 s @ 108 mph, within 5 % (predictions: the tires' grip scales were calibrated on braking and the
// skidpad).
// Braking from 60 mph with ABS: 35.4 m published, within 5 %; and distance = v^2 / (2 mean decel) by definition.
TEST(Maneuver, StraightLineNearThePublishedFigures) {
  const ManeuverResult a = run(spec(ManeuverKind::kAcceleration)).r;
  EXPECT_NEAR(a.value("0-60 mph (1 ft rollout)"), 4.8, 0.05 * 4.8);
  EXPECT_NEAR(a.value("quarter mile"), 13.3, 0.05 * 13.3);
  EXPECT_NEAR(a.value("quarter mile trap speed"), 108.0, 0.05 * 108.0);
  EXPECT_LT(a.value("0-60 mph"), a.value("0-100 km/h"));  // 60 mph = 96.6 km/h
  ManeuverSpec b = spec(ManeuverKind::kBraking);
  b.initial_speed = 26.8224;
  const ManeuverResult br = run(b).r;
  EXPECT_NEAR(br.value("stopping distance"), 35.4, 0.05 * 35.4);
  const double v0 = br.value("initial speed") / 3.6;
  EXPECT_NEAR(br.value("mean deceleration") * g0, v0 * v0 / (2 * br.value("stopping distance")), 1e-6);
  EXPECT_LT(br.value("peak deceleration"), 1.3);  // the tires' friction (about 1.16 at the braking loads) bounds it
}

// Coast-down in neutral: the simulated time from 120 to 60 km/h matches the force balance of the tires' rolling
// resistance (My(v) at the static loads) plus drag (0.5 rho Cd A v^2) on the mass with the wheels' spin inertia,
// within 3 %.
TEST(Maneuver, CoastDownMatchesTheClosedForm) {
  ManeuverSpec m = spec(ManeuverKind::kCoastDown);
  m.initial_speed = 120.0 / 3.6;
  m.final_speed = 60.0 / 3.6;
  const ManeuverResult r = run(m, 120.0).r;
  EXPECT_NEAR(r.value("coast-down time"), r.value("coast-down time, closed form"),
              0.03 * r.value("coast-down time, closed form"));
}

// Top speed: power-limited in 5th near 280 km/h published (172-175 mph); within 10 %.
TEST(Maneuver, TopSpeedNearThePublishedFigure) {
  const ManeuverResult r = run(spec(ManeuverKind::kTopSpeed), 120.0).r;
  EXPECT_NEAR(r.value("top speed"), 280.0, 28.0);
}

// Double lane change at 80 km/h: the driver follows the ISO 3888-1 path within 1 m and keeps the speed (5 %).
TEST(Maneuver, DoubleLaneChangeFollowsThePath) {
  ManeuverSpec m = spec(ManeuverKind::kDoubleLaneChange);
  m.initial_speed = 80.0 / 3.6;
  const ManeuverResult r = run(m).r;
  EXPECT_LT(r.value("max path deviation"), 1.0);
  EXPECT_NEAR(r.value("exit speed"), 80.0, 4.0);
  EXPECT_GT(r.value("peak lateral accel"), 0.3);
}

// Lift-off: steady state before the lift is the asked lateral acceleration (4 %) and yaw rate v / R (3 %); the
// throttle is then zero for the rest of the run.
TEST(Maneuver, LiftOffStartsFromTheAskedSteadyState) {
  ManeuverSpec m = spec(ManeuverKind::kLiftOff);
  m.radius = 40.0;
  m.lateral_accel = 0.5 * g0;
  const Outcome r = run(m, 250.0, true);
  const double v = r.r.value("speed at lift-off") / 3.6;
  EXPECT_NEAR(r.r.value("lateral accel at lift-off"), 0.5, 0.02);  // the driver holds the radius within 4 %
  EXPECT_NEAR(units::deg_to_rad(r.r.value("yaw rate at lift-off")), v / 40.0, 0.03 * v / 40.0);
  const int last = static_cast<int>(r.snaps.size()) - 1;
  for (int i = last; i > last - static_cast<int>(2.0 * 250) + 5; --i) ASSERT_EQ(r.snaps[i].inputs.throttle, 0.0);
}

// A lateral acceleration beyond the car's limit never becomes steady: the run fails saying what the car held on the
// circle (the C5 about 0.9 g on 40 m), not only that it found no steady state.
TEST(Maneuver, LiftOffBeyondTheLimitSaysWhatTheCarHeld) {
  ManeuverSpec m = spec(ManeuverKind::kLiftOff);
  m.radius = 40.0;
  m.lateral_accel = 1.5 * g0;
  GroundMesh g = make_ground(default_ground_for(m.kind));
  place_for_maneuver(m.kind, g);
  Simulation sim(test::c5(), g, test::at_rate(250.0));
  const ManeuverResult r = run_maneuver(sim, m, {});
  EXPECT_FALSE(r.ok);
  const std::string want = "no steady state at 1.50 g on the 40 m circle in 180 s: the car held at most 0.";
  EXPECT_EQ(r.message.substr(0, want.size()), want) << r.message;
}

// Every shipped scenario file loads.
TEST(Scenario, ShippedFilesLoad) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::source_path("scenarios"))) {
    if (e.path().extension() != ".toml" || e.path().stem().string().find("keyframes") != std::string::npos) continue;
    EXPECT_NO_THROW(load_scenario(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 10);
}

std::string write_tmp(const std::string& name, const std::string& text) {
  const std::string p = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& path) {
  try {
    load_scenario(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, BadFilesGiveFileLineKeyMessage) {
  std::string p = write_tmp("apex_sc1.toml", "[maneuver]\ntype = \"braking\"\ninitial_speed_km_per_h = 100\nradius_m = 3\n");
  EXPECT_EQ(error_of(p), p + ":4: maneuver.radius_m: unknown key");
  p = write_tmp("apex_sc2.toml", "[maneuver]\ntype = \"brake\"\n");
  EXPECT_NE(error_of(p).find(p + ":2: maneuver.type: must be one of"), std::string::npos) << error_of(p);
  p = write_tmp("apex_sc3.toml", "[maneuver]\ntype = \"braking\"\n");
  EXPECT_EQ(error_of(p), p + ":1: maneuver.initial_speed_km_per_h: missing required key");
  p = write_tmp("apex_sc4.toml", "ground = \"moon\"\n[maneuver]\ntype = \"top_speed\"\n");
  EXPECT_NE(error_of(p).find(p + ":1: ground: must be one of"), std::string::npos) << error_of(p);
  p = write_tmp("apex_sc5.toml", "[sim]\nsolver = \"fast\"\n[maneuver]\ntype = \"top_speed\"\n");
  EXPECT_EQ(error_of(p), p + ":2: sim.solver: expected quick:ITERATIONS or world, got \"fast\"");
  p = write_tmp("apex_sc6.toml",
                "[maneuver]\ntype = \"coast_down\"\ninitial_speed_km_per_h = 50\nfinal_speed_km_per_h = 80\n");
  EXPECT_EQ(error_of(p), p + ":4: maneuver.final_speed_km_per_h: must be below the initial speed");
  p = write_tmp("apex_sc7.toml", "plots = [\"gg\", \"pie\"]\n[maneuver]\ntype = \"top_speed\"\n");
  EXPECT_EQ(error_of(p), p + ":1: plots[1]: must be \"gg\", \"wheel-load\", \"understeer\" or \"time:CHANNEL,...\"");
  // A car file that is not there is the scenario's error at the line naming it (relative to the scenario's folder).
  p = write_tmp("apex_sc8.toml", "car = \"nope.toml\"\n[maneuver]\ntype = \"top_speed\"\n");
  const std::string nope = (std::filesystem::path(p).parent_path() / "nope.toml").string();
  EXPECT_EQ(error_of(p), p + ":1: car: file not found: " + nope);
  // Speeds within a road car's 500 km/h, below the watchdog's runaway bound (1000 km/h started and was stopped).
  p = write_tmp("apex_sc9.toml", "[maneuver]\ntype = \"braking\"\ninitial_speed_km_per_h = 1000\n");
  EXPECT_EQ(error_of(p), p + ":3: maneuver.initial_speed_km_per_h: must be in (0, 500]");
  // Telemetry channels are checked when the run opens its file; their errors name the key's line.
  p = write_tmp("apex_sc10.toml",
                "[maneuver]\ntype = \"braking\"\ninitial_speed_km_per_h = 100\n[telemetry]\nchannels = [\"nope\"]\n");
  EXPECT_EQ(load_scenario(p).channels_origin, p + ":5: telemetry.channels");
}

}  // namespace
}  // namespace apex

namespace apex {
namespace {

// apex sweep's overrides: a value replaces the file's; a key not in the file, a value of another type or out of
// its range is an error naming the option.
TEST(Scenario, CarOverridesReplaceValuesAndRejectUnknownKeys) {
  const std::string car = test::source_path("params/cars/corvette_c5.toml");
  EXPECT_DOUBLE_EQ(load_car(car, {{"chassis.cg_height_m", "0.5"}}).chassis.cg_height, 0.5);
  EXPECT_DOUBLE_EQ(load_car(car, {{"suspension.front.anti_roll_rate_N_m_per_rad", "20000"}}).front.anti_roll_rate,
                   20000.0);
  auto err = [&](const std::string& key, const std::string& value) {
    try {
      load_car(car, {{key, value}});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(err("chassis.cg_hieght_m", "0.5"), "--set: chassis.cg_hieght_m: not a key of " + car);
  EXPECT_EQ(err("chassis.cg_height_m", "\"high\""), "--set: chassis.cg_height_m: value \"\"high\"\" is not of the file's type");
  // An overridden value out of range is the option's error, with the line of the file's value it replaced (the
  // file itself is fine); a value with its unit written on it says where the unit goes.
  EXPECT_EQ(err("chassis.cg_height_m", "-1"),
            "--set: chassis.cg_height_m=-1: must be in (0, 5] (in place of " + car + ":8)");
  EXPECT_EQ(err("chassis.cg_height_m", "40cm"),
            "--set: chassis.cg_height_m: bad value \"40cm\": not a number (the unit is in the key's name: give the number "
            "alone)");
}

// apex sweep --plan's case car: the file written by resolved_car_toml, in a folder of its own, loads to the very
// car of load_car with the same override (a bit-identical state after 1500 steps) and finds its tire files from
// there (absolute paths).
TEST(Scenario, ResolvedCarFileLoadsToTheSameCarFromAnotherFolder) {
  const std::string car = test::source_path("params/cars/corvette_c5.toml");
  const std::vector<TomlOverride> set = {{"chassis.cg_height_m", "0.47"}, {"steering.steering_ratio", "15"}};
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "apex_resolved_car";
  std::filesystem::create_directories(dir);
  const std::string copy = (dir / "car.toml").string();
  std::ofstream(copy) << resolved_car_toml(car, set);
  auto hash = [](const CarParams& c) {
    Simulation sim(c, make_ground("skidpad"), test::at_rate(120));
    DriverInputs in;
    in.gear = 1;
    in.throttle = 0.7;
    for (int i = 0; i < 1500; ++i) {
      in.steer_angle = i > 200 ? 0.05 : 0.0;
      EXPECT_EQ(sim.step(in), kStepOk);
      in.gear = kGearKeep;
    }
    return sim.state_hash();
  };
  const CarParams resolved = load_car(copy);
  EXPECT_DOUBLE_EQ(resolved.chassis.cg_height, 0.47);
  EXPECT_EQ(hash(resolved), hash(load_car(car, set)));
  EXPECT_NE(hash(resolved), hash(load_car(car)));  // the hash does see the override
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace apex

namespace apex {
namespace {

// Telemetry channel selection and rate: prefixes pick the wheel channels, time_s always comes first, 50 Hz from a
// 250 Hz run keeps every fifth step; an unknown channel is an error naming it.
TEST(Telemetry, ChannelsAndRateAreSelectable) {
  const std::string p = (std::filesystem::temp_directory_path() / "apex_tel.csv").string();
  TelemetrySelection sel;
  sel.channels = {"speed", "fz"};
  sel.rate_hz = 50.0;
  Simulation sim(test::c5(), make_ground("flat"), test::at_rate(250));
  {
    TelemetryCsv csv(p, sel);
    EXPECT_EQ(csv.names(), (std::vector<std::string>{"time_s", "speed_m_per_s", "fz_fl_N", "fz_fr_N", "fz_rl_N",
                                                     "fz_rr_N"}));
    for (int i = 0; i < 250; ++i) {
      sim.step({});
      csv.write(sim.snapshot());
    }
    csv.close();  // rows() counts the rows in the file: the last ones are written on close
    EXPECT_EQ(csv.rows(), 50u);
    EXPECT_FALSE(csv.failed());
  }
  std::ifstream f(p);
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header, "time_s,speed_m_per_s,fz_fl_N,fz_fr_N,fz_rl_N,fz_rr_N");
  sel.channels = {"fzz"};
  try {
    TelemetryCsv bad(p, sel);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--channels: fzz: no such telemetry channel (docs/telemetry.md lists them)");
  }
}

}  // namespace
}  // namespace apex

namespace apex {
namespace {

// Frequency response: from 0.5 to 2 Hz the yaw-rate gain falls and its phase lag grows at every step (a damped
// second-order yaw mode above its bandwidth), each frequency near the asked speed (2 km/h: the speed controller
// trails a little in the first one).
TEST(Maneuver, SineSteerFrequencyResponseRollsOff) {
  ManeuverSpec m = spec(ManeuverKind::kSineSteer);
  m.initial_speed = 80.0 / 3.6;
  m.steer = 0.015;
  m.frequencies = {0.5, 1.0, 2.0};
  m.cycles = 3;
  const ManeuverResult r = run(m).r;
  double gain = 1e9, lag = -1e9;
  for (const char* f : {" at 0.5 Hz", " at 1 Hz", " at 2 Hz"}) {
    const std::string s(f);
    EXPECT_LT(r.value("yaw-rate gain" + s), gain) << s;
    EXPECT_GT(r.value("yaw-rate phase lag" + s), lag) << s;
    EXPECT_NEAR(r.value("mean speed" + s), 80.0, 2.0) << s;
    gain = r.value("yaw-rate gain" + s);
    lag = r.value("yaw-rate phase lag" + s);
  }
}

}  // namespace
}  // namespace apex
