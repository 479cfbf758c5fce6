// The shipped default circuit (tracks/apex_park), loaded once per test binary with the shipped surfaces.
#pragma once
#include "assets/track_loader.h"
#include "support.h"

namespace apex::test {

inline const LoadedTrack& default_track() {
  static const LoadedTrack t = [] {
    TrackLoadOptions o;
    o.surfaces_file = source_path("params/surfaces.toml");
    return load_track(source_path("tracks/apex_park/apex_park.gltf"), o);
  }();
  return t;
}

}  // namespace apex::test
