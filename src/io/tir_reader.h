// Reader of MDI / Adams tyre property files (.tir) for the Magic Formula (MF 5.2, PAC2002, MF 6.1, MF 6.2).
// Same rules as the TOML loader: a bad value, a duplicate key, an unknown coefficient in a section apex reads, a
// missing required coefficient or an unsupported FITTYP is an InputError "file:line: SECTION.KEY: message".
// [UNITS] converts every dimensional parameter to SI once, here. A coefficient the file leaves out takes the
// format's default (vehicle/magic_formula.h) and is listed in the report; sections and keys apex does not use
// (contact patch, turn slip, rigid ring, shape, ...) are listed as ignored. docs/tires.md has the details.
#pragma once
#include <string>
#include <vector>

#include "vehicle/magic_formula.h"

namespace apex {

struct TirReport {
  std::vector<std::string> defaulted;  ///< "PKY4 = 2": coefficients the file did not give
  std::vector<std::string> ignored;    ///< "[TURNSLIP_COEFFICIENTS]", "MODEL.USE_MODE": read past, not used
  std::vector<std::string> notes;      ///< consequences worth knowing ("no combined-slip coefficients: ...")
};

/// Loads a .tir file; `report` (optional) receives what was defaulted and ignored.
MagicFormulaParams load_tir(const std::string& path, TirReport* report = nullptr);

}  // namespace apex
