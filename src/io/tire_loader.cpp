#include "io/tire_loader.h"

#include <array>
#include <cstdio>
#include <filesystem>

#include "io/toml_reader.h"

namespace apex {
namespace {

const Range kAny = Range::any();
// Physical bounds (issue 13), wide enough for any road tire from a kart's to a truck's.
const Range kWheelMass = Range::left_open(0.0, 500.0);      // [kg] wheel, tire, hub and brake
const Range kSpinInertia = Range::left_open(0.0, 200.0);    // [kg m^2]
const Range kBlendSpeed = Range::closed(0.0, 20.0);         // [m/s] the low-speed model's range

// Pacejka '89 key names in the order of Pacejka89Coefficients (docs/tires.md).
constexpr std::array<const char*, 15> kLateralKeys = {"a0", "a1", "a2",   "a3",   "a4",  "a5",  "a6", "a7",
                                                      "a8", "a9", "a10", "a111", "a112", "a12", "a13"};

bool is_tir(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".tir";
}

// The apex side of a Magic Formula tire from its .tir: geometry and carcass from the file, and the equivalent
// constant Crr (My / (R0 Fz) at rest and nominal load, QSY1 LMY) for closed forms that need one number.
void take_from_tir(TireParams& p, const std::string& tir, TirReport* report) {
  p.model = TireModelKind::kMagicFormula;
  p.tir_file = tir;
  p.mf = load_tir(tir, report);
  p.radius = p.mf.UNLOADED_RADIUS;
  p.width = p.mf.WIDTH;
  p.vertical_stiffness = p.mf.VERTICAL_STIFFNESS;
  p.vertical_damping = p.mf.VERTICAL_DAMPING;
  p.rolling_resistance = p.mf.QSY1 * p.mf.LMY;
}

// A .tir named directly: the wheel assembly is the tyre's own [INERTIA] (0 when the file has none; a car then
// refuses it, see tire_fits_a_car), the low-speed treatment apex's usual one.
TireParams load_tir_directly(const std::string& path, TirReport* report) {
  TireParams p;
  p.source_file = path;
  take_from_tir(p, path, report);
  p.mass = p.mf.MASS;
  p.spin_inertia = p.mf.IYY;
  return p;
}

}  // namespace

void check_tire_for_a_car(const TireParams& p) {
  if (p.mass > 0.0 && p.spin_inertia > 0.0) return;
  throw InputError(Error{p.source_file, 0, "INERTIA.MASS",
                         "a car naming a .tir directly needs its [INERTIA] MASS and IYY > 0 (or name the .tir from a "
                         "tire TOML with the wheel's mass_kg and spin_inertia_kg_m2: docs/tires.md)"});
}

TireParams load_tire(const std::string& path, TirReport* report) {
  if (is_tir(path)) return load_tir_directly(path, report);
  const TomlTable t = TomlTable::load(path);
  TireParams p;
  p.source_file = path;
  const std::string model = t.selector("model", {"pacejka89", "magic_formula"});
  p.mass = t.number("mass_kg", kWheelMass);
  p.spin_inertia = t.number("spin_inertia_kg_m2", kSpinInertia);
  p.low_speed_blend_low = t.number("low_speed_blend_low_m_per_s", kBlendSpeed);
  p.low_speed_blend_high = t.number("low_speed_blend_high_m_per_s", Range::left_open(0.0, 20.0));
  std::string tir;
  double pressure = 0.0;
  if (model == "pacejka89") {
    t.forbid({"tire_file", "inflation_pressure_kPa"}, R"(model = "pacejka89")");
    p.model = TireModelKind::kPacejka89;
    p.combined_slip = t.string_enum("combined_slip", {"friction_ellipse", "slip_vector"}) == "friction_ellipse"
                          ? CombinedSlip::kFrictionEllipse
                          : CombinedSlip::kSlipVector;
    p.friction_scale = t.number("friction_scale", Range::left_open(0.0, 5.0));
    p.radius = t.number("radius_m", Range::closed(0.05, 2.0));
    p.width = t.number("width_m", Range::closed(0.02, 2.0));
    p.vertical_stiffness = t.number("vertical_stiffness_N_per_m", Range::closed(1e3, 1e8));
    p.vertical_damping = t.number("vertical_damping_N_s_per_m", Range::closed(0.0, 1e6));
    p.rolling_resistance = t.number("rolling_resistance_coefficient", Range::closed(0.0, 0.5));
    // Coefficients are in the formula's native units (kN, percent, degrees); the tire model converts.
    const TomlTable c = t.sub("pacejka89");
    for (std::size_t i = 0; i < kLateralKeys.size(); ++i) p.pacejka.a[i] = c.number(kLateralKeys[i], kAny);
    // Keys built with append, not "b" + to_string(i): GCC 12 at -O3 warns falsely on that (-Wrestrict, PR 105651).
    const auto key = [](char prefix, std::size_t i) {
      std::string k(1, prefix);
      k.append(std::to_string(i));
      return k;
    };
    for (std::size_t i = 0; i < p.pacejka.b.size(); ++i) p.pacejka.b[i] = c.number(key('b', i), kAny);
    for (std::size_t i = 0; i < p.pacejka.c.size(); ++i) p.pacejka.c[i] = c.number(key('c', i), kAny);
  } else if (model == "magic_formula") {
    // Geometry, carcass, grip and rolling resistance all come from the .tir; only the wheel assembly is here.
    t.forbid({"combined_slip", "friction_scale", "radius_m", "width_m", "vertical_stiffness_N_per_m",
              "vertical_damping_N_s_per_m", "rolling_resistance_coefficient", "pacejka89"},
             R"(model = "magic_formula" (the .tir file gives it))");
    p.model = TireModelKind::kMagicFormula;
    tir = t.string("tire_file");
    pressure = t.number("inflation_pressure_kPa", Range::left_open(0.0, 2000.0)) * 1000.0;
  }
  t.finish();
  if (!(p.low_speed_blend_high > p.low_speed_blend_low)) {
    t.fail("low_speed_blend_high_m_per_s", "must be greater than low_speed_blend_low_m_per_s");
  }
  if (p.model == TireModelKind::kMagicFormula) {
    namespace fs = std::filesystem;
    if (tir.empty()) t.fail("tire_file", "must not be empty");
    const fs::path resolved = (fs::path(path).parent_path() / tir).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec)) t.fail("tire_file", "file not found: " + resolved.string());
    take_from_tir(p, resolved.string(), report);
    p.mf.INFLPRES = pressure;
    if (p.mf.PRESMAX > p.mf.PRESMIN && (pressure < p.mf.PRESMIN || pressure > p.mf.PRESMAX)) {
      char range[96];
      std::snprintf(range, sizeof range, "outside the .tir's valid range [%g, %g] kPa", p.mf.PRESMIN / 1000.0,
                    p.mf.PRESMAX / 1000.0);
      t.fail("inflation_pressure_kPa", range);
    }
  }
  return p;
}

}  // namespace apex
