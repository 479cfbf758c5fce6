// Geomipmapping of a height-map terrain (no GL here, so the selection is testable without a context): the map in
// square chunks of kTerrainChunk cells, each drawn at a level l (every 2^l-th sample) chosen by its distance from
// the eye, neighbours at most one level apart; a chunk next to a coarser one folds its odd edge vertices onto
// their even neighbours (degenerate triangles dropped), so the shared edge is the coarser one's and no crack opens.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "track/terrain.h"

namespace apex {

constexpr int kTerrainChunk = 64;  ///< [cells] a chunk's side at level 0
constexpr int kTerrainLevels = 7;  ///< levels 0 (every sample) .. 6 (one quad a chunk)

/// Edge sides of a chunk, as bits of a stitch mask: the neighbour on that side is one level coarser.
enum TerrainSide : int { kSideWest = 1, kSideEast = 2, kSideNorth = 4, kSideSouth = 8 };

struct TerrainLodSettings {
  float detail_distance = 120.0f;  ///< [m] chunks nearer than this are drawn at level 0; each doubling, one coarser
  float view_distance = 3000.0f;   ///< [m] chunks farther than this (to their bounds) are not drawn
};

/// One chunk drawn: which, at what level, with which stitching.
struct TerrainDraw {
  int chunk = 0;
  int level = 0;
  int mask = 0;
};

class TerrainLod {
 public:
  explicit TerrainLod(const Terrain& t);
  int chunks_x() const { return nx_; }
  int chunks_y() const { return ny_; }
  /// The padded vertex grid's row length: the map's columns rounded up to whole chunks (the extra samples repeat
  /// the last column's position, so they draw nothing).
  int stride() const { return stride_; }
  int padded_rows() const { return rows_; }
  /// Bounds of chunk c [m] world.
  const Eigen::Vector3f& lo(int c) const { return lo_[c]; }
  const Eigen::Vector3f& hi(int c) const { return hi_[c]; }
  /// First vertex of chunk c in the padded grid (row-major, stride()).
  int base_vertex(int c) const;

  /// The chunks to draw from `eye`, with their levels and stitch masks; `in_view` (may be empty) culls by bounds.
  std::vector<TerrainDraw> select(const Eigen::Vector3f& eye, const TerrainLodSettings& s,
                                  const std::function<bool(const Eigen::Vector3f&, const Eigen::Vector3f&)>& in_view =
                                      {}) const;

  /// A chunk's triangles at `level` with `mask`'s sides stitched, as indices into the padded grid relative to the
  /// chunk's base vertex (stride `stride`). Zero-area triangles are left out.
  static std::vector<uint32_t> chunk_indices(int level, int mask, int stride);

 private:
  int nx_ = 0, ny_ = 0, stride_ = 0, rows_ = 0;
  std::vector<Eigen::Vector3f> lo_, hi_;
};

}  // namespace apex
