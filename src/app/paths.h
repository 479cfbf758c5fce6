// Where the shipped data lives: under the current directory, or in the tree the running binary belongs to (never a
// path compiled in: a copied or moved tree uses its own files, and a missing file is named in the error).
#pragma once
#include <string>

namespace apex {

/// Resolves a path relative to the project root (e.g. "params/cars/corvette_c5.toml"): the current directory
/// first, then each folder up from the binary's (build/headless/src/apex finds the checkout's root), then an
/// install's PREFIX/share/apex; else the relative path as given (its loader's error names it).
std::string data_path(const std::string& relative);
/// The default car file.
std::string default_car_path();
/// The shipped default circuit (tracks/apex_park) and surfaces file.
std::string default_track_path();
std::string default_surfaces_path();

}  // namespace apex
