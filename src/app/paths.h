// Where the shipped data lives: under the current directory, or in the tree the running binary belongs to (never a
// path compiled in: a copied or moved tree uses its own files, and a missing file is named in the error).
#pragma once
#include <string>
#include <utility>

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

/// A new file in the user's data folder ($XDG_DATA_HOME/apex/FOLDER, else ~/.local/share/apex/FOLDER, created):
/// FOLDER/VERB-YYYYMMDD-HHMMSS.EXT (-2, -3, ... when that name is taken), for what a command keeps without being
/// given a path (a drive's replay, a race's results), so that nothing is written into the current folder unasked.
/// The file is created empty, claiming the name. InputError naming `option` when there is no such folder (no
/// HOME) or it cannot be created.
std::string new_data_file(const std::string& folder, const std::string& verb, const std::string& ext,
                          const char* option);

/// A file new_data_file claimed, removed again if it is still empty when this goes (the run failed before writing
/// it): no empty results file is left behind by a race that never finished.
class ClaimedFile {
 public:
  explicit ClaimedFile(std::string path) : path_(std::move(path)) {}
  ~ClaimedFile();
  ClaimedFile(const ClaimedFile&) = delete;
  ClaimedFile& operator=(const ClaimedFile&) = delete;

 private:
  std::string path_;
};

}  // namespace apex
