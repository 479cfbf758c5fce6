// Collision ground from an arbitrary triangle soup (a track mesh): non-finite and degenerate triangles removed,
// vertices welded, and faces oriented for the physics engine's one-sided triangles. Plain data in, plain data out.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "track/ground.h"

namespace apex {

/// What a mesh importer hands over: world-frame triangles (z up, metres) with a surface each.
struct RawTriangles {
  std::vector<double> positions;          ///< [m] x, y, z triples
  std::vector<uint32_t> indices;          ///< three per triangle
  std::vector<uint16_t> triangle_surface; ///< index into surfaces, one per triangle
  std::vector<Surface> surfaces;
};

/// What the clean-up did (printed by `apex track info`).
struct GroundCleanReport {
  size_t input_triangles = 0;
  size_t input_vertices = 0;
  size_t non_finite_triangles = 0;  ///< removed: a vertex with NaN or infinite coordinates
  size_t degenerate_triangles = 0;  ///< removed: repeated vertex after welding, or area below 1e-10 m^2
  size_t welded_vertices = 0;       ///< vertices merged into another within the weld tolerance
  size_t flipped_triangles = 0;     ///< facing down (normal z < -0.3): winding reversed to face up
  size_t two_sided_triangles = 0;   ///< steep (|normal z| <= 0.3: walls): a reversed copy added so both sides collide
  size_t output_triangles = 0;
  size_t output_vertices = 0;
};

/// Weld tolerance [m]: positions equal after rounding to this grid are one vertex.
constexpr double kWeldTolerance = 1e-4;

/// Builds the collision ground, its triangles in spatial tiles (tile_ground). Throws InputError (naming `what`,
/// the source file) when nothing is left.
///
/// Orientation rule. ODE's triangles collide only from their front side (counter-clockwise). A ground triangle
/// is driven on from above, so one that faces down is flipped: that fixes meshes exported with inverted normals,
/// and it makes the underside of an overhang (a bridge) face up, which a car driving under it never reaches. A
/// wall can be met from either side and its winding says nothing reliable, so it collides on both.
GroundMesh build_ground(RawTriangles raw, const std::string& what, GroundCleanReport* report = nullptr);

}  // namespace apex
