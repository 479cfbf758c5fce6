// Parameter files and input scripts: every shipped file loads, values arrive in SI, and each kind of bad file
// gives its exact "file:line: key: message". Bad files are a good file with one line edited, written to a temp
// directory, so the expected line is found from the text rather than hard-coded.
#include <gtest/gtest.h>

#include "error_of.h"
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/units.h"
#include "io/car_loader.h"
#include "io/inputs_loader.h"

namespace fs = std::filesystem;
using apex::InputError;

namespace {

const fs::path kParams = fs::path(APEX_SOURCE_DIR) / "params";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

bool is_key_line(const std::string& line, const std::string& key) {
  return line.rfind(key + " ", 0) == 0 || line.rfind(key + "=", 0) == 0;
}

// 1-based line of `key` inside `[section]` ("" = top level), or of the section header itself when key is "".
int find_line(const std::vector<std::string>& lines, const std::string& section, const std::string& key) {
  std::size_t i = 0;
  if (!section.empty()) {
    while (i < lines.size() && lines[i] != "[" + section + "]") ++i;
    if (i == lines.size()) return 0;
    if (key.empty()) return static_cast<int>(i) + 1;
    ++i;
  }
  for (; i < lines.size() && lines[i].rfind("[", 0) != 0; ++i) {
    if (is_key_line(lines[i], key)) return static_cast<int>(i) + 1;
  }
  return 0;
}

using apex::test::error_of;

// A copy of the C5 car and its tires in a fresh temp directory: <dir>/cars/car.toml, <dir>/tires/*.toml.
class BadFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("apex_test_params_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    car_ = split_lines(read_text(kParams / "cars" / "corvette_c5.toml"));
    for (const char* t : {"c5_front.toml", "c5_rear.toml", "c5_front.tir", "c5_rear.tir", "report_2010.toml"}) {
      write_text(dir_ / "tires" / t, read_text(kParams / "tires" / t));
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Replaces the line of `key` in `[section]` by `replacement`; returns its line number.
  int edit(std::vector<std::string>& lines, const std::string& section, const std::string& key,
           const std::string& replacement) {
    const int line = find_line(lines, section, key);
    EXPECT_GT(line, 0) << section << "." << key << " not found";
    if (line > 0) lines[line - 1] = replacement;
    return line;
  }
  int edit_car(const std::string& section, const std::string& key, const std::string& replacement) {
    return edit(car_, section, key, replacement);
  }
  std::string car_file() const { return (dir_ / "cars" / "car.toml").string(); }
  // Writes the edited car and returns load_car's error message ("" if it loaded).
  std::string load_error() {
    write_text(car_file(), join_lines(car_));
    return error_of([&] { apex::load_car(car_file()); });
  }
  std::string at(int line) const { return car_file() + ":" + std::to_string(line) + ": "; }

  fs::path dir_;
  std::vector<std::string> car_;
};

}  // namespace

// ---- good files -------------------------------------------------------------------------------------------

TEST(Params, EveryShippedFileLoads) {
  int cars = 0, tires = 0;
  for (const auto& e : fs::directory_iterator(kParams / "cars")) {
    if (e.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(apex::load_car(e.path().string())) << error_of([&] { apex::load_car(e.path().string()); });
    ++cars;
  }
  for (const auto& e : fs::directory_iterator(kParams / "tires")) {
    if (e.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(apex::load_tire(e.path().string())) << error_of([&] { apex::load_tire(e.path().string()); });
    ++tires;
  }
  if (fs::is_directory(kParams / "inputs")) {  // driver scripts, if any are shipped
    for (const auto& e : fs::directory_iterator(kParams / "inputs")) {
      if (e.path().extension() != ".toml") continue;
      EXPECT_NO_THROW(apex::InputSchedule::load(e.path().string()))
          << error_of([&] { apex::InputSchedule::load(e.path().string()); });
    }
  }
  EXPECT_GE(cars, 2);  // corvette_c5, report_2010: guards against iterating the wrong directory
  EXPECT_GE(tires, 3);
}

TEST(Params, CorvetteValuesAreSi) {
  const apex::CarParams car = apex::load_car((kParams / "cars" / "corvette_c5.toml").string());
  constexpr double kTol = 1e-9;
  EXPECT_NEAR(car.engine.idle_speed, 73.30, 0.005);  // 700 rpm
  EXPECT_NEAR(car.engine.idle_speed, 700 * 2 * apex::units::kPi / 60, kTol);
  EXPECT_NEAR(car.engine.redline_speed, 6000 * 2 * apex::units::kPi / 60, kTol);
  EXPECT_NEAR(car.engine.friction_per_speed, 0.005 * 60 / (2 * apex::units::kPi), kTol);  // N m/rpm -> N m s/rad
  EXPECT_NEAR(car.engine.idle_gain, 0.002 * 60 / (2 * apex::units::kPi), kTol);
  ASSERT_EQ(car.engine.table_speed.size(), 12u);
  EXPECT_NEAR(car.engine.table_speed[7], 4400 * 2 * apex::units::kPi / 60, kTol);
  EXPECT_DOUBLE_EQ(car.engine.table_torque[7], 475.0);
  EXPECT_NEAR(car.steering.max_steer, 30 * apex::units::kPi / 180, kTol);
  EXPECT_NEAR(car.clutch.launch_engage_full, 3000 * 2 * apex::units::kPi / 60, kTol);
  EXPECT_NEAR(car.driveline.upshift_speed[1], 5800 * 2 * apex::units::kPi / 60, kTol);
  EXPECT_DOUBLE_EQ(car.wheelbase, 2.654);
  EXPECT_DOUBLE_EQ(car.chassis.total_mass, 1470.0);
  EXPECT_EQ(car.driveline.gear_ratios.size(), 6u);
  EXPECT_EQ(car.driveline.diff, apex::DiffKind::kLimitedSlip);
  EXPECT_EQ(car.aero.drag, apex::DragModel::kCoefficient);
  EXPECT_EQ(car.resistance.rolling, apex::RollingModel::kLoad);
  // The tires: Magic Formula from the .tir next to each tire TOML; its [DIMENSION] in metres, kPa -> Pa.
  EXPECT_EQ(car.front_tire.model, apex::TireModelKind::kMagicFormula);
  EXPECT_DOUBLE_EQ(car.front_tire.radius, 0.3261);
  EXPECT_DOUBLE_EQ(car.rear_tire.radius, 0.3386);
  EXPECT_DOUBLE_EQ(car.rear_tire.width, 0.275);
  EXPECT_DOUBLE_EQ(car.front_tire.mf.INFLPRES, 207000.0);
  EXPECT_DOUBLE_EQ(car.front_tire.mf.NOMPRES, 200000.0);
  EXPECT_DOUBLE_EQ(car.front_tire.mf.FNOMIN, 4000.0);
  EXPECT_DOUBLE_EQ(car.front_tire.mass, 20.0);  // the wheel assembly, from the TOML, not the tyre's 10.5 kg
  EXPECT_EQ(car.front_tire.mf.fittyp, 61);
}

// The '89 coefficients land where tire_params.h says: a111, a112, a12, a13 in a[11..14].
TEST(Params, ReportTireCoefficientsInPlace) {
  const apex::TireParams t = apex::load_tire((kParams / "tires" / "report_2010.toml").string());
  EXPECT_EQ(t.model, apex::TireModelKind::kPacejka89);
  EXPECT_DOUBLE_EQ(t.radius, 0.339);
  EXPECT_DOUBLE_EQ(t.friction_scale, 1.0);
  EXPECT_EQ(t.combined_slip, apex::CombinedSlip::kFrictionEllipse);
  EXPECT_DOUBLE_EQ(t.pacejka.a[10], -0.15);
  EXPECT_DOUBLE_EQ(t.pacejka.a[11], -8.5);
  EXPECT_DOUBLE_EQ(t.pacejka.a[12], -0.29);
  EXPECT_DOUBLE_EQ(t.pacejka.a[13], 17.8);
  EXPECT_DOUBLE_EQ(t.pacejka.a[14], -2.4);
  EXPECT_DOUBLE_EQ(t.pacejka.b[2], 1688.0);
  EXPECT_DOUBLE_EQ(t.pacejka.c[17], -1.1);
}

TEST(Params, ReportQuadraticKeepsTorqueValues) {
  const apex::CarParams car = apex::load_car((kParams / "cars" / "report_2010.toml").string());
  ASSERT_EQ(car.engine.curve, apex::TorqueCurveKind::kQuadratic);
  // The SI coefficients give the report's torque at the same engine speed: T = 528.7 + 0.152 R - 0.0000217 R^2.
  for (double rpm : {1000.0, 3500.0, 6000.0}) {
    const double w = rpm * 2 * apex::units::kPi / 60;
    const double t_si = car.engine.quad_c0 + car.engine.quad_c1 * w + car.engine.quad_c2 * w * w;
    EXPECT_NEAR(t_si, 528.7 + 0.152 * rpm - 0.0000217 * rpm * rpm, 1e-9) << rpm << " rpm";
  }
  EXPECT_DOUBLE_EQ(car.chassis.total_mass, 1500.0);
  EXPECT_DOUBLE_EQ(car.driveline.efficiency, 0.7);
  EXPECT_EQ(car.aero.drag, apex::DragModel::kCombined);
  EXPECT_DOUBLE_EQ(car.aero.drag_constant, 0.4257);
  EXPECT_EQ(car.resistance.rolling, apex::RollingModel::kLinear);
  EXPECT_DOUBLE_EQ(car.resistance.linear_coefficient, 12.8);
  EXPECT_DOUBLE_EQ(car.front_tire.friction_scale, 1.0);
  EXPECT_EQ(car.front_tire.combined_slip, apex::CombinedSlip::kFrictionEllipse);
}

// ---- bad car and tire files -------------------------------------------------------------------------------

TEST_F(BadFile, SyntaxError) {
  const int line = edit_car("engine", "idle_rpm", "idle_rpm = = 700");
  EXPECT_EQ(load_error(), at(line) + "syntax error: Error while parsing value: could not determine value type");
}

TEST_F(BadFile, TypoIsUnknownKeyNotMissingKey) {
  const int line = edit_car("engine", "idle_rpm", "idel_rpm = 700");
  EXPECT_EQ(load_error(), at(line) + "engine.idel_rpm: unknown key");
}

TEST_F(BadFile, CylindersMustBeAWholeNumber) {
  const int line = edit_car("engine", "cylinders", "cylinders = 7.5");
  EXPECT_EQ(load_error(), at(line) + "engine.cylinders: must be a whole number");
}

TEST_F(BadFile, UnknownTable) {
  const int line = edit_car("brakes", "", "[brakez]");
  EXPECT_EQ(load_error(), at(line) + "brakez: unknown key");
}

TEST_F(BadFile, MissingKeyPointsAtTableHeader) {
  edit_car("engine", "stall_rpm", "");
  EXPECT_EQ(load_error(), at(find_line(car_, "engine", "")) + "engine.stall_rpm: missing required key");
}

TEST_F(BadFile, MissingTopLevelKeyIsLineOne) {
  edit_car("", "name", "");
  EXPECT_EQ(load_error(), at(1) + "name: missing required key");
}

TEST_F(BadFile, MissingSelector) {
  edit_car("engine", "torque_curve", "");  // its variant's keys are then neither used nor "unknown"
  EXPECT_EQ(load_error(), at(find_line(car_, "engine", "")) + "engine.torque_curve: missing required key");
}

TEST_F(BadFile, WrongType) {
  const int line = edit_car("engine", "idle_rpm", "idle_rpm = \"700\"");
  EXPECT_EQ(load_error(), at(line) + "engine.idle_rpm: expected a number, got a string");
}

TEST_F(BadFile, WrongTypeBoolean) {
  const int line = edit_car("clutch", "auto_launch", "auto_launch = 1");
  EXPECT_EQ(load_error(), at(line) + "clutch.auto_launch: expected a boolean, got an integer");
}

TEST_F(BadFile, NegativeMass) {
  const int line = edit_car("chassis", "total_mass_kg", "total_mass_kg = -1470");
  EXPECT_EQ(load_error(), at(line) + "chassis.total_mass_kg: must be in [50, 50000]");
}

// Physical bounds (issue 13): values that parse but that no road vehicle has are named at load time, before the
// physics engine sees them (1e308 made ODE abort in dxNormalize4; a 1e6 N m engine or a 1e308 final drive made
// NaN rows). The message gives the range.
TEST_F(BadFile, ValuesNoCarHasAreOutOfTheirPhysicalRange) {
  const struct {
    const char *section, *key, *line, *message;
  } cases[] = {
      {"chassis", "total_mass_kg", "total_mass_kg = 1e308", "chassis.total_mass_kg: must be in [50, 50000]"},
      {"chassis", "roll_inertia_kg_m2", "roll_inertia_kg_m2 = 1e308", "chassis.roll_inertia_kg_m2: must be in [1, 1e+06]"},
      {"chassis", "wheelbase_m", "wheelbase_m = 1e308", "chassis.wheelbase_m: must be in [0.5, 20]"},
      {"chassis", "cg_height_m", "cg_height_m = 1e308", "chassis.cg_height_m: must be in (0, 5]"},
      {"chassis", "body_length_m", "body_length_m = 1e308", "chassis.body_length_m: must be in [0.5, 20]"},
      {"driveline", "final_drive", "final_drive = 1e308", "driveline.final_drive: must be in [0.05, 50]"},
      {"engine", "torque_table_N_m", "torque_table_N_m = [380, 400, 420, 440, 455, 465, 472, 475e3, 462, 440, 410, 370]",
       "engine.torque_table_N_m[7]: must be in [0, 20000]"},
      {"suspension.front", "spring_rate_N_per_m", "spring_rate_N_per_m = 31500e6",
       "suspension.front.spring_rate_N_per_m: must be in [100, 1e+07]"},
  };
  for (const auto& c : cases) {
    SetUp();
    const int line = edit_car(c.section, c.key, c.line);
    EXPECT_EQ(load_error(), at(line) + c.message) << c.key;
  }
}

// Combinations no car has: a body lighter than 20 kg once the wheels are off (ODE's dMassCheck aborted on a total
// below the wheels), an inertia larger than the other two together, a CG above the roof, a tire taller than the
// wheelbase.
TEST_F(BadFile, CombinationsNoCarHasAreNamed) {
  int line = edit_car("chassis", "total_mass_kg", "total_mass_kg = 100");
  EXPECT_EQ(load_error(), at(line) + "chassis.total_mass_kg: leaves 16 kg for the body after the four wheels' 84 kg; "
                                     "it needs at least 20 kg");
  SetUp();
  line = edit_car("chassis", "yaw_inertia_kg_m2", "yaw_inertia_kg_m2 = 9000");
  EXPECT_EQ(load_error(), at(line) + "chassis.yaw_inertia_kg_m2: is more than the other two together: no rigid body "
                                     "has such inertias");
  SetUp();
  line = edit_car("chassis", "cg_height_m", "cg_height_m = 1.3");
  EXPECT_NE(load_error().find(at(line) + "chassis.cg_height_m: is at or above the body's roof"), std::string::npos)
      << load_error();
  SetUp();
  edit_car("chassis", "wheelbase_m", "wheelbase_m = 0.6");
  EXPECT_NE(load_error().find("tires.front: the tire's diameter"), std::string::npos) << load_error();
}

// An empty car file names the first key it lacks, not a check that read a placeholder.
TEST_F(BadFile, EmptyFileNamesWhatIsMissing) {
  car_.clear();
  EXPECT_EQ(load_error(), at(1) + "name: missing required key");
}

TEST_F(BadFile, FractionOutOfRange) {
  const int line = edit_car("brakes", "front_bias", "front_bias = 1.2");
  EXPECT_EQ(load_error(), at(line) + "brakes.front_bias: must be in [0, 1]");
}

// A bad value in the .tir a car's tire names: the .tir's own path and line, its SECTION.KEY.
TEST_F(BadFile, ZeroTireRadius) {
  write_text(car_file(), join_lines(car_));
  std::vector<std::string> tir = split_lines(read_text(dir_ / "tires" / "c5_front.tir"));
  const int line = edit(tir, "DIMENSION", "UNLOADED_RADIUS", "UNLOADED_RADIUS = 0  $ broken");
  write_text(dir_ / "tires" / "c5_front.tir", join_lines(tir));
  const std::string tir_file = (dir_ / "tires" / "c5_front.tir").lexically_normal().string();
  EXPECT_EQ(error_of([&] { apex::load_car(car_file()); }),
            tir_file + ":" + std::to_string(line) + ": DIMENSION.UNLOADED_RADIUS: must be > 0");
}

// The tire TOML of a Magic Formula tire: its pressure key, and the '89 keys that do not belong there.
TEST_F(BadFile, MagicFormulaTireToml) {
  const fs::path file = dir_ / "tires" / "c5_front.toml";
  const std::vector<std::string> base = split_lines(read_text(file));
  std::vector<std::string> tire = base;
  int line = edit(tire, "", "inflation_pressure_kPa", "inflation_pressure_kPa = 0");
  write_text(file, join_lines(tire));
  EXPECT_EQ(error_of([&] { apex::load_tire(file.string()); }),
            file.string() + ":" + std::to_string(line) + ": inflation_pressure_kPa: must be in (0, 2000]");
  tire = base;
  line = edit(tire, "", "inflation_pressure_kPa", "inflation_pressure_kPa = 300");
  write_text(file, join_lines(tire));
  EXPECT_EQ(error_of([&] { apex::load_tire(file.string()); }),
            file.string() + ":" + std::to_string(line) +
                ": inflation_pressure_kPa: outside the .tir's valid range [170, 230] kPa");
  tire = base;
  tire.push_back("radius_m = 0.33");
  write_text(file, join_lines(tire));
  EXPECT_EQ(error_of([&] { apex::load_tire(file.string()); }),
            file.string() + ":" + std::to_string(tire.size()) +
                R"(: radius_m: is not used with model = "magic_formula" (the .tir file gives it))");
}

TEST_F(BadFile, PacejkaTypo) {
  std::vector<std::string> tire = split_lines(read_text(dir_ / "tires" / "report_2010.toml"));
  const int line = edit(tire, "pacejka89", "a111", "a11 = -8.5");
  const fs::path file = dir_ / "tires" / "report_2010.toml";
  write_text(file, join_lines(tire));
  EXPECT_EQ(error_of([&] { apex::load_tire(file.string()); }),
            file.string() + ":" + std::to_string(line) + ": pacejka89.a11: unknown key");
}

TEST_F(BadFile, RatiosNotDescending) {
  const int line = edit_car("driveline", "gear_ratios", "gear_ratios = [2.66, 1.78, 1.90, 1.00, 0.74, 0.50]");
  EXPECT_EQ(load_error(), at(line) + "driveline.gear_ratios: must be strictly descending");
}

TEST_F(BadFile, RatioElementRange) {
  const int line = edit_car("driveline", "gear_ratios", "gear_ratios = [2.66, 1.78, 1.30, 1.00, 0.74, -0.5]");
  EXPECT_EQ(load_error(), at(line) + "driveline.gear_ratios[5]: must be in [0.05, 50]");
}

TEST_F(BadFile, RedlineBelowIdle) {
  const int line = edit_car("engine", "redline_rpm", "redline_rpm = 600");
  EXPECT_EQ(load_error(), at(line) + "engine.redline_rpm: must be greater than engine.idle_rpm");
}

TEST_F(BadFile, TorqueTableLengths) {
  const int line = edit_car("engine", "torque_table_rpm", "torque_table_rpm = [1000, 2000, 3000]");
  EXPECT_EQ(load_error(), at(line) + "engine.torque_table_rpm: must have the same length as engine.torque_table_N_m");
}

TEST_F(BadFile, DownshiftAboveUpshift) {
  const int line = edit_car("driveline.shift_map", "downshift_rpm", "downshift_rpm = [1200, 6000]");
  EXPECT_EQ(load_error(),
            at(line) + "driveline.shift_map.downshift_rpm[1]: must be below driveline.shift_map.upshift_rpm");
}

TEST_F(BadFile, EnumValue) {
  const int line = edit_car("driveline", "layout", "layout = \"middle\"");
  EXPECT_EQ(load_error(), at(line) + "driveline.layout: must be one of \"rear\", \"front\"");
}

TEST_F(BadFile, MissingTireFile) {
  const int line = edit_car("tires", "front", "front = \"../tires/nope.toml\"");
  EXPECT_EQ(load_error(), at(line) + "tires.front: file not found: " + (dir_ / "tires" / "nope.toml").string());
}

TEST_F(BadFile, KeyOfTheOtherVariant) {
  edit_car("driveline", "differential", "differential = \"open\"");  // the lsd_* keys stay
  EXPECT_EQ(load_error(), at(find_line(car_, "driveline", "lsd_preload_N_m")) +
                              "driveline.lsd_preload_N_m: is not used with differential = \"open\"");
}

// The quadratic curve's peak below the redline must be an engine's torque: a c0 of 5.2e88 N m (fuzz_car's input,
// tests/corpus/car/regression_quadratic_torque_huge.toml) is named with the peak it makes, which had been cast
// to a long long past its range (UBSan: undefined behaviour).
TEST_F(BadFile, QuadraticTorqueCurveOutOfRangeNamesItsPeak) {
  std::vector<std::string> car = split_lines(read_text(kParams / "cars" / "report_2010.toml"));
  const int line = edit(car, "engine", "quadratic_c0_N_m", "quadratic_c0_N_m = 5.2333e88");
  write_text(car_file(), join_lines(car));
  EXPECT_EQ(error_of([&] { apex::load_car(car_file()); }),
            at(line) + "engine.quadratic_c0_N_m: the curve reaches 5.23e+88 N m below the redline, must be in "
                       "[0, 20000]");
  car = split_lines(read_text(kParams / "cars" / "report_2010.toml"));
  edit(car, "engine", "quadratic_c0_N_m", "quadratic_c0_N_m = 25000");  // a small excess reads in whole N m
  write_text(car_file(), join_lines(car));
  EXPECT_NE(error_of([&] { apex::load_car(car_file()); }).find("the curve reaches 25"), std::string::npos);
}

TEST_F(BadFile, TorqueKeyOfTheOtherVariant) {
  const int line = edit_car("engine", "idle_rpm", "quadratic_c0_N_m = 500");
  EXPECT_EQ(load_error(), at(line) + "engine.quadratic_c0_N_m: is not used with torque_curve = \"table\"");
}

// The driver aids' sections ([abs], [traction_control]): values in SI as written, the C5 with both on, the
// 2010 report's car with both off; the relation between the two ABS thresholds; a rate that must be positive.
TEST(Params, DriverAidsSections) {
  const apex::CarParams c5 = apex::load_car((kParams / "cars" / "corvette_c5.toml").string());
  EXPECT_TRUE(c5.abs.enabled);
  EXPECT_DOUBLE_EQ(c5.abs.release_slip, 0.15);
  EXPECT_DOUBLE_EQ(c5.abs.reapply_slip, 0.08);
  EXPECT_DOUBLE_EQ(c5.abs.release_rate, 25.0);
  EXPECT_DOUBLE_EQ(c5.abs.control_period, 0.005);
  EXPECT_DOUBLE_EQ(c5.abs.min_speed, 2.0);
  EXPECT_TRUE(c5.traction_control.enabled);
  EXPECT_DOUBLE_EQ(c5.traction_control.slip_target, 0.08);
  EXPECT_DOUBLE_EQ(c5.traction_control.min_reference_speed, 1.0);
  const apex::CarParams report = apex::load_car((kParams / "cars" / "report_2010.toml").string());
  EXPECT_FALSE(report.abs.enabled);
  EXPECT_FALSE(report.traction_control.enabled);
}

TEST_F(BadFile, AbsReapplyAboveRelease) {
  const int line = edit_car("abs", "reapply_slip_threshold", "reapply_slip_threshold = 0.2");
  EXPECT_EQ(load_error(), at(line) + "abs.reapply_slip_threshold: must be less than abs.slip_threshold");
}

TEST_F(BadFile, TractionControlRateMustBePositive) {
  const int line = edit_car("traction_control", "cut_rate_per_s", "cut_rate_per_s = 0");
  EXPECT_EQ(load_error(), at(line) + "traction_control.cut_rate_per_s: must be in (0, 10000]");
}

TEST_F(BadFile, MissingAbsKey) {
  edit_car("abs", "control_period_s", "");
  EXPECT_EQ(load_error(), at(find_line(car_, "abs", "")) + "abs.control_period_s: missing required key");
}

TEST(Params, NonexistentFile) {
  EXPECT_EQ(error_of([] { apex::load_car("no/such/car.toml"); }), "no/such/car.toml: cannot open file");
}

// ---- input scripts ----------------------------------------------------------------------------------------

class Inputs : public BadFile {
 protected:
  std::string write(const std::string& text) {
    const fs::path p = dir_ / "inputs.toml";
    write_text(p, text);
    return p.string();
  }
};

const char* const kScript = R"([[keyframe]]
time_s = 0
throttle = 0
steer_deg = 0
[[keyframe]]
time_s = 1
throttle = 1
gear = "2"
[[keyframe]]
time_s = 3
brake = 0.5
steer_deg = 10
steering_wheel_deg = -90
automatic = false
gear = "R"
)";

TEST_F(Inputs, InterpolatesAndSteps) {
  const auto s = apex::InputSchedule::load(write(kScript));
  constexpr double kTol = 1e-12;
  const double deg = apex::units::kPi / 180;
  EXPECT_DOUBLE_EQ(s.end_time(), 3.0);
  EXPECT_NEAR(s.at(0.25).throttle, 0.25, kTol);  // linear between t = 0 and 1
  EXPECT_NEAR(s.at(2.5).throttle, 1.0, kTol);    // held after its last keyframe
  EXPECT_NEAR(s.at(0.0).brake, 0.5, kTol);       // held before its first (only) keyframe
  EXPECT_NEAR(s.at(1.5).steer_angle, 5 * deg, kTol);  // 0 at t = 0 to 10 deg at t = 3
  EXPECT_NEAR(s.at(-1.0).steer_angle, 0.0, kTol);
  EXPECT_NEAR(s.at(9.0).steering_wheel_angle, -90 * deg, kTol);
  EXPECT_NEAR(s.at(1.0).clutch, 0.0, kTol);  // never set: DriverInputs default
  EXPECT_EQ(s.at(0.99).gear, apex::kGearKeep);
  EXPECT_EQ(s.at(1.0).gear, 2);
  EXPECT_EQ(s.at(2.99).gear, 2);
  EXPECT_EQ(s.at(3.0).gear, apex::kGearReverse);
  EXPECT_TRUE(s.at(2.99).automatic);
  EXPECT_FALSE(s.at(3.0).automatic);
  EXPECT_FALSE(s.at(1.0).shift_up);
}

TEST_F(Inputs, Constant) {
  apex::DriverInputs in;
  in.throttle = 0.7;
  in.steer_angle = 0.1;
  in.gear = 3;
  in.shift_up = true;
  const auto s = apex::InputSchedule::constant(in);
  for (double t : {0.0, 12.5}) {
    EXPECT_DOUBLE_EQ(s.at(t).throttle, 0.7);
    EXPECT_DOUBLE_EQ(s.at(t).steer_angle, 0.1);
    EXPECT_EQ(s.at(t).gear, 3);
    EXPECT_FALSE(s.at(t).shift_up);
  }
  EXPECT_DOUBLE_EQ(s.end_time(), 0.0);
}

TEST_F(Inputs, TimeNotAscending) {
  std::vector<std::string> lines = split_lines(kScript);
  const int line = 10;  // time_s of the third keyframe
  ASSERT_EQ(lines[line - 1], "time_s = 3");
  lines[line - 1] = "time_s = 1";
  const std::string file = write(join_lines(lines));
  EXPECT_EQ(error_of([&] { apex::InputSchedule::load(file); }),
            file + ":10: keyframe[2].time_s: must be strictly ascending");
}

TEST_F(Inputs, ThrottleOutOfRange) {
  std::vector<std::string> lines = split_lines(kScript);
  ASSERT_EQ(lines[6], "throttle = 1");
  lines[6] = "throttle = 1.5";
  const std::string file = write(join_lines(lines));
  EXPECT_EQ(error_of([&] { apex::InputSchedule::load(file); }), file + ":7: keyframe[1].throttle: must be in [0, 1]");
}

TEST_F(Inputs, BadGearAndUnknownKey) {
  std::vector<std::string> lines = split_lines(kScript);
  lines[7] = "gear = 2";
  std::string file = write(join_lines(lines));
  EXPECT_EQ(error_of([&] { apex::InputSchedule::load(file); }),
            file + ":8: keyframe[1].gear: expected a string, got an integer");
  lines[7] = "geer = \"2\"";
  file = write(join_lines(lines));
  EXPECT_EQ(error_of([&] { apex::InputSchedule::load(file); }), file + ":8: keyframe[1].geer: unknown key");
}

TEST_F(Inputs, MissingTime) {
  std::vector<std::string> lines = split_lines(kScript);
  lines[5] = "";  // time_s of the second keyframe
  const std::string file = write(join_lines(lines));
  EXPECT_EQ(error_of([&] { apex::InputSchedule::load(file); }), file + ":5: keyframe[1].time_s: missing required key");
}
