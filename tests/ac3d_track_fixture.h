// A TORCS / Speed Dreams style track written by the tests (no copyrighted track in the repository): an AC3D
// .acc mesh with SGI .rgb textures (written with OpenImageIO), materials that say nothing ("ac3dmat1", white) so
// that the texture names carry the surfaces, multi-layer texture lines and two uv pairs per vertex as .acc files
// have, generated object names (TKMN, TKRS, TERR, B0RT), a terrain around the road rising away from it, walls,
// trees with cut-out textures and a concrete bridge over the back straight.
//
// The layout is a stadium: two straights of kStraight along +x and -x joined by half circles of radius kRadius,
// the road kWidth wide, driven counter-clockwise. World frame (z up, metres) as apex loads it (y-up file).
#pragma once
#include <string>
#include <vector>

#include "core/math.h"

namespace apex::test {

struct Ac3dTrack {
  static constexpr double kStraight = 240.0;  ///< [m] length of each straight
  static constexpr double kRadius = 60.0;     ///< [m] centreline radius of the half circles
  static constexpr double kWidth = 12.0;      ///< [m] asphalt width
  static constexpr double kCurb = 1.5;        ///< [m] curb width on both edges in the turns
  static constexpr double kBridgeZ = 6.0;     ///< [m] height of the bridge deck over the back straight
  static constexpr double kLength = 2 * kStraight + 2 * 3.14159265358979323846 * kRadius;  ///< [m] lap

  std::string mesh;              ///< the .acc file
  std::string dir;               ///< its folder
  std::vector<Vec3> centerline;  ///< [m] world, every ~2 m, closed, counter-clockwise, from (0, -kRadius)
  /// Mean sRGB colour [0, 255] of the asphalt texture.
  Vec3 asphalt_mean{0, 0, 0};

  /// The centreline point at arc length s [m] (wrapping) and the unit direction of travel there.
  static Vec3 point_at(double s);
  static Vec2 direction_at(double s);
};

/// Writes the track into `dir`: track.acc, textures next to it (one named with another case, one named .rgb but
/// shipped as .png) and some in dir/textures, which the sidecar track.toml lists under texture_paths.
Ac3dTrack write_ac3d_track(const std::string& dir);

}  // namespace apex::test
