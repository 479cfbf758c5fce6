// Where the shipped data lives: next to the sources the binary was built from, or under the current directory.
#pragma once
#include <string>

namespace apex {

/// Resolves a path relative to the project root (e.g. "params/cars/corvette_c5.toml"): the current directory
/// first, then the source tree the binary was built from.
std::string data_path(const std::string& relative);
/// The default car file.
std::string default_car_path();
/// The shipped default circuit (tracks/apex_park) and surfaces file.
std::string default_track_path();
std::string default_surfaces_path();

}  // namespace apex
