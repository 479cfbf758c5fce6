#include "io/tir_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string_view>

#include "core/error.h"
#include "io/file_bytes.h"

namespace apex {
namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

// One value of the file, before unit conversion.
struct Entry {
  std::string section, name, text;  // text: the value as written (quotes removed for strings)
  bool quoted = false;
  int line = 0;
};

// The numeric keys apex reads: where they go and in what unit they are given.
struct Key {
  double MagicFormulaParams::*member;
  MfDimension dim;
  double def;
  bool coefficient;  // a Magic Formula coefficient (listed when defaulted), not a dimension or limit
};

const std::map<std::string, Key, std::less<>>& key_table() {
  using D = MfDimension;
  using P = MagicFormulaParams;
  static const std::map<std::string, Key, std::less<>> table = [] {
    std::map<std::string, Key, std::less<>> t = {
        {"LONGVL", {&P::LONGVL, D::kSpeed, 16.7, false}},
        {"VXLOW", {&P::VXLOW, D::kSpeed, 1.0, false}},
        {"UNLOADED_RADIUS", {&P::UNLOADED_RADIUS, D::kLength, 0, false}},
        {"WIDTH", {&P::WIDTH, D::kLength, 0, false}},
        {"ASPECT_RATIO", {&P::ASPECT_RATIO, D::kNone, 0, false}},
        {"RIM_RADIUS", {&P::RIM_RADIUS, D::kLength, 0, false}},
        {"RIM_WIDTH", {&P::RIM_WIDTH, D::kLength, 0, false}},
        {"FNOMIN", {&P::FNOMIN, D::kForce, 0, false}},
        {"VERTICAL_STIFFNESS", {&P::VERTICAL_STIFFNESS, D::kStiffness, 0, false}},
        {"VERTICAL_DAMPING", {&P::VERTICAL_DAMPING, D::kDamping, 0, false}},
        {"MASS", {&P::MASS, D::kMass, 0, false}},
        {"IYY", {&P::IYY, D::kInertia, 0, false}},
        {"NOMPRES", {&P::NOMPRES, D::kPressure, 0, false}},
        {"INFLPRES", {&P::INFLPRES, D::kPressure, 0, false}},
        {"LONGITUDINAL_STIFFNESS", {&P::LONGITUDINAL_STIFFNESS, D::kStiffness, 0, false}},
        {"LATERAL_STIFFNESS", {&P::LATERAL_STIFFNESS, D::kStiffness, 0, false}},
        {"FZMIN", {&P::FZMIN, D::kForce, 0, false}},
        {"FZMAX", {&P::FZMAX, D::kForce, 0, false}},
        {"KPUMIN", {&P::KPUMIN, D::kNone, 0, false}},
        {"KPUMAX", {&P::KPUMAX, D::kNone, 0, false}},
        {"ALPMIN", {&P::ALPMIN, D::kAngle, 0, false}},
        {"ALPMAX", {&P::ALPMAX, D::kAngle, 0, false}},
        {"CAMMIN", {&P::CAMMIN, D::kAngle, 0, false}},
        {"CAMMAX", {&P::CAMMAX, D::kAngle, 0, false}},
        {"PRESMIN", {&P::PRESMIN, D::kPressure, 0, false}},
        {"PRESMAX", {&P::PRESMAX, D::kPressure, 0, false}},
    };
#define APEX_MF_KEY(name, def, dim) t.emplace(#name, Key{&P::name, D::dim, def, true});
    APEX_MF_SCALING(APEX_MF_KEY)
    APEX_MF_LONGITUDINAL(APEX_MF_KEY)
    APEX_MF_LATERAL(APEX_MF_KEY)
    APEX_MF_ALIGNING(APEX_MF_KEY)
    APEX_MF_OVERTURNING(APEX_MF_KEY)
    APEX_MF_ROLLING(APEX_MF_KEY)
#undef APEX_MF_KEY
    return t;
  }();
  return table;
}

// One edit apart: a letter changed, added, dropped, or two neighbours swapped (LMUYY, LMY, LUMY for LMUY).
bool one_edit_apart(std::string_view a, std::string_view b) {
  if (a.size() < b.size()) std::swap(a, b);
  if (a.size() - b.size() > 1) return false;
  size_t i = 0;
  while (i < b.size() && a[i] == b[i]) ++i;
  if (a.size() > b.size()) return a.substr(i + 1) == b.substr(i);  // one letter more
  if (i == a.size()) return false;                                    // the same
  if (a.substr(i + 1) == b.substr(i + 1)) return true;               // one letter changed
  return i + 1 < a.size() && a[i] == b[i + 1] && a[i + 1] == b[i] && a.substr(i + 2) == b.substr(i + 2);
}

// The scaling factor apex reads that an unknown one in the file looks like a typo of: one edit apart and not in
// the file itself (a file listing LCX next to MF-Swift's LCZ has no typo). "" when none.
std::string scaling_typo_of(const std::string& name, const std::set<std::string, std::less<>>& in_file) {
#define APEX_MF_NAME(n, def, dim) #n,
  static const char* const known[] = {APEX_MF_SCALING(APEX_MF_NAME)};
#undef APEX_MF_NAME
  for (const char* k : known)
    if (!in_file.count(k) && one_edit_apart(name, k)) return k;
  return "";
}

// Sections apex reads. Strict ones: a key apex does not know is an error (a typo, or a coefficient of a model apex
// does not implement). Lenient ones carry settings of other tools (Adams' USE_MODE, MF-Swift's vertical model):
// apex takes what it knows and lists the rest as ignored. Any other section is ignored as a whole.
enum class Policy { kStrict, kLenient, kIgnored };
const std::set<std::string, std::less<>>& strict_sections() {
  static const std::set<std::string, std::less<>> s = {
      "UNITS", "DIMENSION", "OPERATING_CONDITIONS", "SCALING_COEFFICIENTS", "LONGITUDINAL_COEFFICIENTS",
      "LATERAL_COEFFICIENTS", "ALIGNING_COEFFICIENTS", "OVERTURNING_COEFFICIENTS", "ROLLING_COEFFICIENTS",
      "INFLATION_PRESSURE_RANGE", "VERTICAL_FORCE_RANGE", "LONG_SLIP_RANGE", "SLIP_ANGLE_RANGE",
      "INCLINATION_ANGLE_RANGE"};
  return s;
}
const std::set<std::string, std::less<>>& lenient_sections() {
  static const std::set<std::string, std::less<>> s = {"MDI_HEADER", "MODEL", "VERTICAL", "INERTIA", "STRUCTURAL"};
  return s;
}
Policy section_policy(const std::string& s) {
  if (strict_sections().count(s)) return Policy::kStrict;
  if (lenient_sections().count(s)) return Policy::kLenient;
  return Policy::kIgnored;
}
// The section apex reads that an unknown one looks like a typo of (one edit apart): a misspelt
// [ROLLING_COEFFICIENT] would otherwise be skipped whole, its coefficients left at their defaults. "" when none.
std::string section_typo_of(const std::string& s) {
  for (const auto* names : {&strict_sections(), &lenient_sections()})
    for (const std::string& k : *names)
      if (one_edit_apart(s, k)) return k;
  return "";
}

// Unit factors to SI of the five [UNITS] quantities.
struct Units {
  double length = 1, force = 1, angle = 1, mass = 1, time = 1;
  double factor(MfDimension d) const {
    switch (d) {
      case MfDimension::kNone: return 1.0;
      case MfDimension::kLength: return length;
      case MfDimension::kForce: return force;
      case MfDimension::kAngle: return angle;
      case MfDimension::kMass: return mass;
      case MfDimension::kSpeed: return length / time;
      case MfDimension::kStiffness: return force / length;
      case MfDimension::kDamping: return force * time / length;
      case MfDimension::kPressure: return force / (length * length);
      case MfDimension::kInertia: return mass * length * length;
    }
    return 1.0;
  }
};

std::optional<double> unit_factor(const std::string& quantity, const std::string& unit) {
  static const std::map<std::string, std::map<std::string, double>> known = {
      {"LENGTH", {{"METER", 1}, {"METRE", 1}, {"M", 1}, {"MILLIMETER", 1e-3}, {"MILLIMETRE", 1e-3}, {"MM", 1e-3},
                  {"CENTIMETER", 1e-2}, {"CM", 1e-2}, {"KILOMETER", 1e3}, {"KM", 1e3}, {"INCH", 0.0254},
                  {"IN", 0.0254}, {"FOOT", 0.3048}, {"FT", 0.3048}}},
      {"FORCE", {{"NEWTON", 1}, {"N", 1}, {"KILONEWTON", 1e3}, {"KN", 1e3}, {"POUND_FORCE", 4.4482216152605},
                 {"LBF", 4.4482216152605}, {"KILOGRAM_FORCE", 9.80665}, {"KGF", 9.80665}}},
      {"ANGLE", {{"RADIAN", 1}, {"RADIANS", 1}, {"RAD", 1}, {"DEGREE", M_PI / 180}, {"DEGREES", M_PI / 180},
                 {"DEG", M_PI / 180}}},
      {"MASS", {{"KG", 1}, {"KILOGRAM", 1}, {"GRAM", 1e-3}, {"G", 1e-3}, {"TONNE", 1e3}, {"POUND_MASS", 0.45359237},
                {"LBM", 0.45359237}, {"KPOUND_MASS", 453.59237}}},
      {"TIME", {{"SECOND", 1}, {"SEC", 1}, {"S", 1}, {"MILLISECOND", 1e-3}, {"MS", 1e-3}, {"MINUTE", 60},
                {"MIN", 60}, {"HOUR", 3600}, {"H", 3600}}},
  };
  const auto q = known.find(quantity);
  if (q == known.end()) return std::nullopt;
  const auto u = q->second.find(upper(unit));
  if (u == q->second.end()) return std::nullopt;
  return u->second;
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& key, const std::string& message) {
  throw InputError(Error{file, line, key, message});
}

// Strips a comment: `$` or `!` outside single quotes starts one.
std::string strip_comment(const std::string& line) {
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\'') quoted = !quoted;
    else if (!quoted && (line[i] == '$' || line[i] == '!')) return line.substr(0, i);
  }
  return line;
}

std::vector<Entry> parse(const std::string& path, TirReport& report) {
  std::ifstream in(path);
  if (!in || is_directory(path)) fail(path, 0, "", cannot_open_message(path));
  std::vector<Entry> entries;
  std::string raw, section;
  int line = 0;
  std::set<std::string> ignored_sections;
  while (std::getline(in, raw)) {
    ++line;
    const std::string s = trim(strip_comment(raw));
    if (s.empty()) continue;
    if (s.front() == '[') {
      if (s.back() != ']' || s.size() < 3) fail(path, line, "", "malformed section header \"" + s + "\"");
      section = upper(trim(s.substr(1, s.size() - 2)));
      if (const std::string typo = section_typo_of(section); !typo.empty() && section_policy(section) == Policy::kIgnored)
        fail(path, line, "[" + section + "]", "unknown section: a typo of [" + typo + "]?");
      if (section_policy(section) == Policy::kIgnored && ignored_sections.insert(section).second) {
        report.ignored.push_back("[" + section + "]");
      }
      continue;
    }
    const Policy policy = section_policy(section);
    if (policy == Policy::kIgnored) continue;  // e.g. [SHAPE]'s table rows
    const auto eq = s.find('=');
    if (section.empty()) fail(path, line, "", "a value before the first [SECTION]");
    if (eq == std::string::npos) fail(path, line, section, "expected NAME = value, got \"" + s + "\"");
    Entry e;
    e.section = section;
    e.name = upper(trim(s.substr(0, eq)));
    e.line = line;
    std::string v = trim(s.substr(eq + 1));
    if (e.name.empty()) fail(path, line, section, "a value without a name");
    if (!v.empty() && v.front() == '\'') {
      if (v.size() < 2 || v.back() != '\'') fail(path, line, section + "." + e.name, "unterminated string " + v);
      e.text = trim(v.substr(1, v.size() - 2));
      e.quoted = true;
    } else {
      e.text = v;
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

double number_of(const std::string& path, const Entry& e) {
  const std::string key = e.section + "." + e.name;
  if (e.quoted) fail(path, e.line, key, "must be a number, got '" + e.text + "'");
  std::string t = e.text;
  std::replace(t.begin(), t.end(), 'D', 'E');  // Fortran exponents (1.5D-3)
  std::replace(t.begin(), t.end(), 'd', 'e');
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size()) fail(path, e.line, key, "must be a number, got \"" + e.text + "\"");
  if (!std::isfinite(v)) fail(path, e.line, key, "must be finite");
  return v;
}

std::string format_default(const std::string& name, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s = %g", name.c_str(), v);
  return buf;
}

}  // namespace

MagicFormulaParams load_tir(const std::string& path, TirReport* report_out) {
  TirReport report;
  const std::vector<Entry> entries = parse(path, report);
  MagicFormulaParams p;
  const auto& table = key_table();

  // First pass: names, duplicates, [UNITS] and [MODEL] strings.
  std::map<std::string, const Entry*> seen;
  Units units;
  std::optional<int> fittyp;
  std::string format;
  for (const Entry& e : entries) {
    const std::string key = e.section + "." + e.name;
    if (e.section == "MDI_HEADER") continue;  // FILE_TYPE, FILE_VERSION, FILE_FORMAT: nothing to check
    // [UNITS] MASS is the unit of [INERTIA] MASS: units have their own names.
    const auto [it, fresh] = seen.emplace(e.section == "UNITS" ? key : e.name, &e);
    if (!fresh) {
      fail(path, e.line, key, "duplicate key (first at line " + std::to_string(it->second->line) + ")");
    }
    if (e.section == "UNITS") {
      if (e.name != "LENGTH" && e.name != "FORCE" && e.name != "ANGLE" && e.name != "MASS" && e.name != "TIME") {
        fail(path, e.line, key, "unknown quantity (expected LENGTH, FORCE, ANGLE, MASS or TIME)");
      }
      const auto f = unit_factor(e.name, e.text);
      if (!f) fail(path, e.line, key, "unknown unit '" + e.text + "'");
      if (e.name == "LENGTH") units.length = *f;
      else if (e.name == "FORCE") units.force = *f;
      else if (e.name == "ANGLE") units.angle = *f;
      else if (e.name == "MASS") units.mass = *f;
      else units.time = *f;
    } else if (e.name == "FITTYP") {
      const double v = number_of(path, e);
      if (v != std::floor(v)) fail(path, e.line, key, "must be a whole number");
      // Compared as a double: a huge whole number has no int (its conversion would be undefined).
      if (v != 6 && v != 21 && v != 52 && v != 61 && v != 62) {
        fail(path, e.line, key,
             "unsupported Magic Formula version " + e.text +
                 " (apex reads MF 5.2: 6, 21, 52; MF 6.1: 61; MF 6.2: 62, steady state as 6.1)");
      }
      fittyp = static_cast<int>(v);
    } else if (e.name == "PROPERTY_FILE_FORMAT") {
      format = upper(e.text);
    } else if (e.name == "TYRESIDE") {
      const std::string side = upper(e.text);
      if (side == "LEFT" || side == "SYMMETRIC" || side == "UNKNOWN") p.right_side = false;
      else if (side == "RIGHT") p.right_side = true;
      else fail(path, e.line, key, "must be 'Left' or 'Right', got '" + e.text + "'");
    }
  }
  if (!fittyp) {
    if (format == "PAC2002" || format == "MF_05" || format == "PAC_MC") {
      fittyp = 52;
    } else {
      fail(path, 0, "MODEL.FITTYP",
           "missing: which Magic Formula version the coefficients are for (52, 61 or 62; or PROPERTY_FILE_FORMAT = "
           "'PAC2002')");
    }
  }
  p.fittyp = *fittyp;

  // Second pass: the numbers, converted to SI.
  static const std::set<std::string, std::less<>> handled = {"FITTYP", "TYRESIDE", "PROPERTY_FILE_FORMAT"};
  std::set<std::string, std::less<>> given, scaling_in_file;
  for (const Entry& e : entries)
    if (e.section == "SCALING_COEFFICIENTS") scaling_in_file.insert(e.name);
  for (const Entry& e : entries) {
    if (e.section == "MDI_HEADER" || e.section == "UNITS" || handled.count(e.name)) continue;
    const std::string key = e.section + "." + e.name;
    const auto k = table.find(e.name);
    if (k == table.end()) {
      const bool other_scaling = e.section == "SCALING_COEFFICIENTS" && !e.name.empty() && e.name[0] == 'L';
      if (other_scaling)  // another tool's factor (MF-Swift has more), unless it looks like a typo of one of ours
        if (const std::string typo = scaling_typo_of(e.name, scaling_in_file); !typo.empty())
          fail(path, e.line, key, "unknown scaling factor; " + typo + ", which this file does not give, is one " +
                                      "apex reads (a typo? it would stay 1)");
      if (section_policy(e.section) == Policy::kLenient || other_scaling) {
        report.ignored.push_back(key);
        continue;
      }
      fail(path, e.line, key, "unknown coefficient (a typo? docs/tires.md lists what apex reads)");
    }
    p.*(k->second.member) = number_of(path, e) * units.factor(k->second.dim);
    given.insert(e.name);
  }

  // Required values, then the format's defaults for the rest.
  static const char* const required[] = {"FNOMIN", "UNLOADED_RADIUS", "WIDTH", "VERTICAL_STIFFNESS", "PCX1",
                                         "PDX1",   "PKX1",            "PCY1",  "PDY1",               "PKY1"};
  for (const char* r : required) {
    if (!given.count(r)) fail(path, 0, r, "missing (apex needs it: docs/tires.md)");
  }
  for (const auto& [name, k] : table) {
    if (given.count(name) || !k.coefficient) continue;
    p.*(k.member) = k.def;
    report.defaulted.push_back(format_default(name, k.def));
  }
  if (!given.count("VERTICAL_DAMPING")) report.defaulted.push_back("VERTICAL_DAMPING = 0");
  if (!given.count("LONGVL")) report.defaulted.push_back("LONGVL = 16.7");

  // Physical bounds (the line is that of the offending key).
  const auto line_of = [&](const char* name) {
    const auto it = seen.find(name);
    return it == seen.end() ? 0 : it->second->line;
  };
  const auto key_of = [&](const char* name) {
    const auto it = seen.find(name);
    return it == seen.end() ? std::string(name) : it->second->section + "." + name;
  };
  const auto positive = [&](const char* name, double v) {
    if (!(v > 0.0)) fail(path, line_of(name), key_of(name), "must be > 0");
  };
  positive("FNOMIN", p.FNOMIN);
  positive("UNLOADED_RADIUS", p.UNLOADED_RADIUS);
  positive("WIDTH", p.WIDTH);
  positive("VERTICAL_STIFFNESS", p.VERTICAL_STIFFNESS);
  positive("LFZO", p.LFZO);
  positive("PCX1", p.PCX1);
  positive("PCY1", p.PCY1);
  if (p.PKY2 == 0.0) fail(path, line_of("PKY2"), key_of("PKY2"), "must not be 0 (cornering stiffness load)");
  if (p.VERTICAL_DAMPING < 0.0) fail(path, line_of("VERTICAL_DAMPING"), key_of("VERTICAL_DAMPING"), "must be >= 0");
  if (p.LONGVL < 0.0) fail(path, line_of("LONGVL"), key_of("LONGVL"), "must be >= 0");
  for (const char* s : {"LMUX", "LMUY", "LKX", "LKY"}) {
    if (!(p.*(table.at(s).member) >= 0.0)) fail(path, line_of(s), key_of(s), "must be >= 0");
  }
  // Physical ranges in SI, after [UNITS]: numbers written in other units than the file declares (LENGTH = 'mm' on
  // metres, ANGLE = 'degree' on radians) give a tyre of 0.3 mm or a fit range of half a degree, which would load and
  // run. The message names the [UNITS] entry the value was read with.
  const auto units_note = [&](MfDimension d) {
    std::string out;
    const auto note = [&](const char* q) {
      const auto it = seen.find(std::string("UNITS.") + q);
      if (it == seen.end()) return;
      out += std::string(out.empty() ? " (read with " : ", ") + "[UNITS] " + q + " = '" + it->second->text + "'";
    };
    if (d == MfDimension::kLength || d == MfDimension::kSpeed || d == MfDimension::kStiffness ||
        d == MfDimension::kPressure)
      note("LENGTH");
    if (d == MfDimension::kForce || d == MfDimension::kStiffness || d == MfDimension::kPressure) note("FORCE");
    if (d == MfDimension::kAngle) note("ANGLE");
    if (d == MfDimension::kSpeed) note("TIME");
    return out.empty() ? out : out + ")";
  };
  const auto within = [&](const char* name, double lo, double hi, const char* unit, const char* what) {
    const double v = p.*(table.at(name).member);
    if (!given.count(name) || (v >= lo && v <= hi)) return;
    const std::string u = *unit ? std::string(" ") + unit : "";
    char buf[256];
    std::snprintf(buf, sizeof buf, "is %g%s%s: must be in [%g, %g]%s (%s)", v, u.c_str(),
                  units_note(table.at(name).dim).c_str(), lo, hi, u.c_str(), what);
    fail(path, line_of(name), key_of(name), buf);
  };
  within("UNLOADED_RADIUS", 0.1, 2.0, "m", "a road vehicle's tyre");
  within("WIDTH", 0.03, 1.5, "m", "a road vehicle's tyre");
  within("FNOMIN", 100.0, 2e5, "N", "a tyre's nominal load");
  within("VERTICAL_STIFFNESS", 1e4, 1e8, "N/m", "a tyre's radial stiffness");
  within("LONGVL", 1.0, 100.0, "m/s", "the fit's reference speed");
  within("FZMAX", 100.0, 2e6, "N", "a tyre's load");
  for (const char* k : {"NOMPRES", "INFLPRES", "PRESMIN", "PRESMAX"}) {
    if (p.*(table.at(k).member) != 0.0) within(k, 2e4, 2e6, "Pa", "a tyre's inflation pressure: 20 kPa to 2 MPa");
  }
  for (const char* k : {"ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX"}) within(k, -M_PI / 2, M_PI / 2, "rad", "an angle of +-90 deg");
  for (const char* k : {"KPUMIN", "KPUMAX"}) within(k, -10.0, 10.0, "", "a slip ratio");
  if (given.count("ALPMIN") && given.count("ALPMAX") && p.ALPMAX - p.ALPMIN < 2.0 * M_PI / 180.0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "the slip-angle range [%g, %g] rad%s spans less than 2 deg: not a tyre fit's range",
                  p.ALPMIN, p.ALPMAX, units_note(MfDimension::kAngle).c_str());
    fail(path, line_of("ALPMAX"), key_of("ALPMAX"), buf);
  }
  const auto range = [&](const char* lo, const char* hi, double a, double b) {
    if (given.count(lo) && given.count(hi) && !(b > a)) {
      fail(path, line_of(hi), key_of(hi), std::string("must be greater than ") + lo);
    }
  };
  range("FZMIN", "FZMAX", p.FZMIN, p.FZMAX);
  range("KPUMIN", "KPUMAX", p.KPUMIN, p.KPUMAX);
  range("ALPMIN", "ALPMAX", p.ALPMIN, p.ALPMAX);
  range("CAMMIN", "CAMMAX", p.CAMMIN, p.CAMMAX);
  range("PRESMIN", "PRESMAX", p.PRESMIN, p.PRESMAX);
  if (p.NOMPRES < 0.0 || p.INFLPRES < 0.0) fail(path, line_of("INFLPRES"), key_of("INFLPRES"), "must be >= 0");
  if (p.NOMPRES > 0.0 && !given.count("INFLPRES")) {
    p.INFLPRES = p.NOMPRES;
    report.defaulted.push_back("INFLPRES = NOMPRES");
  }
  if (p.NOMPRES == 0.0) report.notes.push_back("no NOMPRES: the pressure terms are off (the fit's own pressure)");
  if (p.RBX1 == 0.0 || p.RBY1 == 0.0) {
    report.notes.push_back(
        "no combined-slip coefficients (RBX1 / RBY1): Fx and Fy do not reduce each other; apex keeps the resultant "
        "inside the friction ellipse");
  }
  if (mf_relaxation_length_y(p, p.FNOMIN * p.LFZO) <= 0.0) {
    report.notes.push_back(
        "no lateral relaxation length (PTY1, PTY2, or [STRUCTURAL] LATERAL_STIFFNESS): the slip angle is steady state");
  }
  if (report_out) *report_out = std::move(report);
  return p;
}

}  // namespace apex
