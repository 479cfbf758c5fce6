// Small text helpers shared by the loaders.
#pragma once
#include <algorithm>
#include <cctype>
#include <string>

namespace apex {

/// ASCII lower case (names in files are matched ignoring case).
inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace apex
