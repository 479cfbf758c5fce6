#include "physics/ode_ground.h"

#include <algorithm>

namespace apex::physics {

namespace {
constexpr double kTerrainThickness = 20.0;  // [m] the heightfield is solid this far below its lowest sample
}

OdeGround::OdeGround(const GroundMesh& ground, const Vec3& near, double near_radius, bool background)
    : ground_(ground) {
  static_assert(sizeof(dTriIndex) == sizeof(uint32_t), "ODE's triangle indices are the GroundMesh's");
  if (ground.terrain) make_terrain();
  std::vector<GroundTile> ranges = ground.tiles;
  if (ranges.empty() && ground.triangle_count() > 0) {  // an untiled ground is one piece
    GroundTile all;
    all.count = static_cast<uint32_t>(ground.triangle_count());
    ranges.push_back(all);
  }
  std::vector<double> distance;
  for (const GroundTile& r : ranges) {
    auto t = std::make_unique<Tile>();
    t->range = r;
    tiles_.push_back(std::move(t));
    // Horizontal distance from `near` to the tile's bounds (0 inside); an untiled ground is at distance 0.
    const Vec2 p = near.head<2>();
    const Vec2 d = (r.min.head<2>() - p).cwiseMax(p - r.max.head<2>()).cwiseMax(Vec2::Zero());
    distance.push_back(ground.tiles.empty() ? 0.0 : d.norm());
  }
  order_.resize(tiles_.size());
  for (size_t i = 0; i < order_.size(); ++i) order_[i] = i;
  std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) { return distance[a] < distance[b]; });
  for (size_t i : order_)
    if (!background || distance[i] <= near_radius) ready(i);
  if (background && built() < tiles_.size()) worker_ = std::thread([this] { work(); });
}

void OdeGround::make_terrain() {
  // ODE's heightfield is y-up in its own frame, samples centred on its origin: x along the width (our columns),
  // z along the depth (our rows, north to south). Turned +90 degrees about x, its y is world z and its z world -y,
  // so the image's row order is ODE's depth order and the heights go in as they are (no copy: the Terrain
  // outlives the geom, as the GroundMesh does).
  const Terrain& t = *ground_.terrain;
  const double width = (t.columns - 1) * t.cell, depth = (t.rows - 1) * t.cell;
  terrain_data_ = dGeomHeightfieldDataCreate();
  dGeomHeightfieldDataBuildDouble(terrain_data_, t.heights.data(), 0, width, depth, t.columns, t.rows, 1.0, 0.0,
                                  kTerrainThickness, 0);
  dGeomHeightfieldDataSetBounds(terrain_data_, t.min_z, t.max_z);
  terrain_geom_ = dCreateHeightfield(nullptr, terrain_data_, 1);
  dMatrix3 r = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0};  // rows: x' = x, y' = -z, z' = y (exact, no trigonometry)
  dGeomSetRotation(terrain_geom_, r);
  dGeomSetPosition(terrain_geom_, t.x_min + 0.5 * width, t.y_max - 0.5 * depth, 0.0);
}

OdeGround::~OdeGround() {
  stop_ = true;
  if (worker_.joinable()) worker_.join();
  if (terrain_geom_) dGeomDestroy(terrain_geom_);
  if (terrain_data_) dGeomHeightfieldDataDestroy(terrain_data_);
  for (auto& t : tiles_) {
    if (t->geom) {
      dGeomTriMeshClearTCCache(t->geom);  // ODE's trimesh destructor leaves its temporal-coherence caches allocated
      dGeomDestroy(t->geom);
    }
    if (t->data) dGeomTriMeshDataDestroy(t->data);
  }
}

void OdeGround::build(Tile& t) {
  // Straight over the mesh's arrays: the tile's triangles are contiguous in the index array, and every tile
  // shares the one vertex array.
  t.data = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(t.data, ground_.vertices.data(), 3 * sizeof(double),
                              static_cast<int>(ground_.vertices.size() / 3), ground_.indices.data() + 3 * t.range.first,
                              static_cast<int>(3 * t.range.count), 3 * sizeof(dTriIndex));
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    t.state = 2;
  }
  done_.notify_all();
}

OdeGround::Tile& OdeGround::ready(size_t i) {
  Tile& t = *tiles_[i];
  while (t.state != 2) {
    int pending = 0;
    if (t.state.compare_exchange_strong(pending, 1)) {
      build(t);  // here: an error reaches the caller
    } else {     // the worker is on it; it hands the tile back (state 0) if its build failed
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, [&] { return t.state != 1; });
    }
  }
  if (!t.geom) {
    t.geom = dCreateTriMesh(nullptr, t.data, nullptr, nullptr, nullptr);
    // Temporal coherence: a chassis' query reuses the triangles found near it the step before while it stays
    // within them (same contacts in the same order, less tree traversal). The wheels' contacts come from
    // physics/wheel_ground, not from the tiles.
    dGeomTriMeshEnableTC(t.geom, dBoxClass, 1);
  }
  return t;
}

void OdeGround::work() {
  for (size_t i : order_) {
    if (stop_) return;
    Tile& t = *tiles_[i];
    int pending = 0;
    if (!t.state.compare_exchange_strong(pending, 1)) continue;
    try {
      build(t);
    } catch (...) {  // ODE's handlers throw (physics/ode_library.cpp): leave the tile to the main thread, which
                     // reports the error when a car needs it
      if (t.data) dGeomTriMeshDataDestroy(t.data), t.data = nullptr;
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        t.state = 0;
      }
      done_.notify_all();
      return;
    }
  }
}

void OdeGround::finish() {
  for (size_t i = 0; i < tiles_.size(); ++i) ready(i);
}

size_t OdeGround::built() const {
  size_t n = 0;
  for (const auto& t : tiles_) n += t->state == 2;
  return n;
}

void OdeGround::collide(dGeomID geom, int per_tile, std::vector<dContactGeom>& out) {
  dReal box[6];
  dGeomGetAABB(geom, box);
  dContactGeom cg[16];
  per_tile = std::min(per_tile, 16);
  for (size_t i = 0; i < tiles_.size(); ++i) {
    const GroundTile& r = tiles_[i]->range;
    if (!ground_.tiles.empty() && (box[0] > r.max.x() || box[1] < r.min.x() || box[2] > r.max.y() ||
                                   box[3] < r.min.y() || box[4] > r.max.z() || box[5] < r.min.z()))
      continue;
    Tile& t = ready(i);
    const int n = dCollide(geom, t.geom, per_tile, cg, sizeof(dContactGeom));
    for (int k = 0; k < n; ++k) {
      cg[k].side2 += static_cast<int>(r.first);
      out.push_back(cg[k]);
    }
  }
  collide_terrain(geom, per_tile, out);  // after the tiles, so the order of the contacts is fixed
}

void OdeGround::collide_terrain(dGeomID geom, int per_tile, std::vector<dContactGeom>& out) {
  if (!terrain_geom_) return;
  dReal box[6], t[6];
  dGeomGetAABB(geom, box);
  dGeomGetAABB(terrain_geom_, t);
  if (box[0] > t[1] || box[1] < t[0] || box[2] > t[3] || box[3] < t[2] || box[4] > t[5] || box[5] < t[4]) return;
  dContactGeom cg[16];
  const int n = dCollide(geom, terrain_geom_, std::min(per_tile, 16), cg, sizeof(dContactGeom));
  for (int k = 0; k < n; ++k) {
    cg[k].side2 = kTerrainContact;
    out.push_back(cg[k]);
  }
}

}  // namespace apex::physics
