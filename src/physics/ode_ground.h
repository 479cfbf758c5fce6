// Internal to physics/: the ground as ODE trimeshes, one per GroundTile, straight over the GroundMesh's own arrays
// (no copy: the mesh must outlive it). The tiles near the spawn are built before the first step; the rest are
// built by a worker thread, nearest first, while the car drives. A tile a geom reaches before the worker has
// built it is built (or waited for) then, so contacts never depend on the worker's timing: runs stay
// deterministic. A height-map terrain (GroundMesh::terrain) is one ODE heightfield over the terrain's own heights,
// collided after the tiles; its contacts carry side2 = kTerrainContact.
#pragma once
#include <ode/ode.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "track/ground.h"

namespace apex::physics {

/// side2 of a contact with the terrain's heightfield (tile contacts carry their triangle's index, >= 0).
constexpr int kTerrainContact = -2;

class OdeGround {
 public:
  /// Builds the tiles whose bounds come within `near_radius` [m] (horizontally) of `near`, and starts the worker
  /// on the rest unless `background` is false (then everything is built here).
  OdeGround(const GroundMesh& ground, const Vec3& near, double near_radius, bool background = true);
  ~OdeGround();
  OdeGround(const OdeGround&) = delete;
  OdeGround& operator=(const OdeGround&) = delete;

  /// Contacts of `geom` with every tile its bounding box overlaps, up to `per_tile` from each, appended to `out`
  /// in tile order; each contact's side2 is the triangle's index in the GroundMesh.
  void collide(dGeomID geom, int per_tile, std::vector<dContactGeom>& out);
  /// Contacts of `geom` with the terrain's heightfield (none without a terrain), up to `per_tile`, appended.
  void collide_terrain(dGeomID geom, int per_tile, std::vector<dContactGeom>& out);
  /// Builds (or waits for) every tile.
  void finish();
  size_t tiles() const { return tiles_.size(); }
  size_t built() const;  ///< tiles built so far
  bool has_terrain() const { return terrain_geom_ != nullptr; }

 private:
  struct Tile {
    GroundTile range;
    dTriMeshDataID data = nullptr;
    dGeomID geom = nullptr;          ///< created on the main thread at first use
    std::atomic<int> state{0};       ///< 0 pending, 1 being built, 2 built
  };
  void build(Tile& t);               ///< any thread: the ODE trimesh data
  Tile& ready(size_t i);             ///< main thread: built (here, or by waiting) and with its geom
  void work();
  void make_terrain();

  const GroundMesh& ground_;
  std::vector<std::unique_ptr<Tile>> tiles_;
  std::vector<size_t> order_;        ///< the worker's order: nearest the spawn first
  std::mutex mutex_;
  std::condition_variable done_;
  std::atomic<bool> stop_{false};
  std::thread worker_;
  dHeightfieldDataID terrain_data_ = nullptr;
  dGeomID terrain_geom_ = nullptr;
};

}  // namespace apex::physics
