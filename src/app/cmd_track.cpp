// apex track info FILE: what the loader made of a mesh track: triangles, clean-up, bounds, surfaces, spawn,
// gates, load time and memory, and the time for the physics engine to make it collision-ready.
// apex track centreline FILE [--write]: the centreline found on the mesh, compared with the sidecar's, written to
// the sidecar on request.
#include <CLI/CLI.hpp>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/paths.h"
#include "app/track_options.h"
#include "io/car_loader.h"
#include "core/units.h"
#include "io/track_sidecar.h"
#include "physics/world.h"
#include "sim/simulation.h"
#include "track/centerline.h"
#include "track/ground_query.h"

namespace apex {
namespace {

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

const char* kind_name(SurfaceKind k) {
  return k == SurfaceKind::kRoad ? "road" : k == SurfaceKind::kRunoff ? "run-off" : "barrier";
}

// Seconds since this process started (the kernel's start time against its uptime, to 10 ms): what a user waits
// from typing the command, shared libraries' loading included.
double seconds_since_process_start() {
  std::ifstream stat("/proc/self/stat"), up("/proc/uptime");
  std::string line;
  std::getline(stat, line);
  const size_t close = line.rfind(')');  // the command name may hold spaces; fields after it are numbers
  if (close == std::string::npos) return 0.0;
  std::istringstream fields(line.substr(close + 2));
  std::string f;
  unsigned long long start_ticks = 0;
  for (int i = 3; i <= 22 && fields >> f; ++i)
    if (i == 22) start_ticks = std::stoull(f);
  double uptime = 0.0;
  up >> uptime;
  return uptime - static_cast<double>(start_ticks) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double polyline_length(const std::vector<Vec3>& p, bool closed) {
  double l = 0.0;
  for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  if (closed && p.size() > 2) l += (p.front() - p.back()).norm();
  return l;
}

struct InfoOptions {
  TrackOptions track;
  bool surfaces = false;        ///< --surfaces: every name and the surface it gave
  bool collision_only = false;  ///< --collision-only: load as apex run does (no render data), time the first step
};

int info(const InfoOptions& io) {
  const TrackOptions& o = io.track;
  // With render data (the textures are checked as apex drive would), or as apex run loads.
  LoadedTrack lt = o.load(!io.collision_only);
  const auto t0 = std::chrono::steady_clock::now();
  // The car on it, one step: the ground's pieces near the spawn are collision-ready, the rest are built on a
  // worker thread meanwhile (physics/ode_ground.h); then wait for them all.
  const auto ground = std::make_shared<const GroundMesh>(std::move(lt.track.ground));
  Simulation sim(load_car(default_car_path()), ground, SimSettings{}, std::move(lt.index));
  sim.step(DriverInputs{});
  const double first_step_s = seconds_since_process_start();
  const double first_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto near = sim.physics().ground_pieces();
  sim.physics().finish_ground();
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Track& t = lt.track;
  const GroundMesh& g = *ground;

  std::printf("track %s (%s)\n", t.name.c_str(), t.source.c_str());
  std::printf("  up axis %s, scale %g m/unit\n", t.up_axis.c_str(), t.scale);
  const GroundCleanReport& c = t.clean;
  std::printf("  triangles: %zu read, %zu for collision (%zu vertices after welding %zu)\n", c.input_triangles,
              c.output_triangles, c.output_vertices, c.welded_vertices);
  std::printf("  clean-up: %zu non-finite and %zu degenerate removed, %zu facing down flipped, %zu walls made "
              "two-sided\n", c.non_finite_triangles, c.degenerate_triangles, c.flipped_triangles,
              c.two_sided_triangles);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (size_t i = 0; i + 2 < g.vertices.size(); i += 3) {
    const Vec3 v(g.vertices[i], g.vertices[i + 1], g.vertices[i + 2]);
    lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  }
  std::printf("  bounds: x %.1f .. %.1f, y %.1f .. %.1f, z %.1f .. %.1f m\n", lo.x(), hi.x(), lo.y(), hi.y(), lo.z(),
              hi.z());
  if (g.terrain) {
    const Terrain& tr = *g.terrain;
    std::printf("  terrain: %s, %d x %d samples %.2f m apart (%.0f x %.0f m), z %.1f .. %.1f m in steps of %.1f mm, "
                "surface %s\n", tr.source.c_str(), tr.columns, tr.rows, tr.cell, tr.x_max() - tr.x_min,
                tr.y_max - tr.y_min(), tr.min_z, tr.max_z, 1000.0 * tr.vertical_resolution,
                g.surfaces[tr.surface].name.c_str());
  }
  std::vector<size_t> count(g.surfaces.size(), 0);
  for (uint16_t s : g.triangle_surface) ++count[std::min<size_t>(s, count.size() - 1)];
  std::printf("  surfaces (index as in telemetry's surface_* channels):\n");
  for (size_t s = 0; s < g.surfaces.size(); ++s) {
    if (count[s] == 0) continue;
    std::printf("    %2zu %-10s %-8s friction x%.2f, rolling resistance x%.1f: %zu triangles\n", s, g.surfaces[s].name.c_str(),
                kind_name(g.surfaces[s].kind), g.surfaces[s].friction, g.surfaces[s].rolling_resistance, count[s]);
  }
  if (io.surfaces) {
    std::printf("  names (%zu), most triangles first: surface, what matched\n", t.surface_names.size());
    for (const SurfaceNameUse& u : t.surface_names) {
      std::printf("    %-32s %-10s %-8s %zu triangles\n", u.name.c_str(), g.surfaces[u.surface].name.c_str(),
                  u.source.c_str(), u.triangles);
    }
  }
  if (!io.collision_only) {
    size_t textured = 0;
    for (const MeshMaterial& m : lt.mesh.materials) textured += !m.base_color_texture.empty();
    std::printf("  materials: %zu, %zu with a base-colour texture found and readable, %zu texture%s missing\n",
                lt.mesh.materials.size(), textured, lt.mesh.missing_textures.size(),
                lt.mesh.missing_textures.size() == 1 ? "" : "s");
  }
  const GroundIndex index(g);
  const Vec3& sp = g.spawn_position;
  std::printf("  spawn (%s): (%.2f, %.2f, %.2f) m heading %.1f deg, %.0f m of road ahead\n",
              t.spawn_from_sidecar ? "sidecar" : o.spawn.empty() && o.area.empty() ? "chosen" : "option", sp.x(),
              sp.y(), sp.z(), units::rad_to_deg(g.spawn_heading), road_run_length(index, sp, g.spawn_heading));
  if (t.finish) {  // point to point
    std::printf("  start line (%s) and finish line (%s), %zu sector gates\n",
                t.start_placed ? "1 m ahead of the spawn" : "sidecar",
                t.finish_placed ? "10 m before the centreline's end" : "sidecar", t.sectors.size());
  } else if (t.has_start_finish) {
    std::printf("  start/finish gate%s, %zu sector gate%s (%zu sectors)\n",
                t.start_finish_extracted ? " (across the extracted line)" : "", t.sectors.size(),
                t.sectors.size() == 1 ? "" : "s", t.sectors.size() + 1);
  }
  if (!t.centerline.empty()) {
    std::printf("  centreline (%s): %zu points, %.0f m%s", t.centerline_extracted ? "extracted" : "sidecar",
                t.centerline.size(), polyline_length(t.centerline, g.path_closed), g.path_closed ? " (closed)" : " (open)");
    if (!t.centerline_widths.empty()) {
      const auto [lo, hi] = std::minmax_element(t.centerline_widths.begin(), t.centerline_widths.end());
      std::printf(", width %.1f .. %.1f m (median %.1f)", *lo, *hi, t.road_width);
    } else if (t.road_width > 0.0) {
      std::printf(", width %.1f m", t.road_width);
    }
    std::printf("\n");
  } else {
    std::printf("  centreline: none found from the spawn\n");
  }
  for (const TestArea& a : t.areas) {
    std::printf("  area %-10s at (%.1f, %.1f, %.1f) m heading %.0f deg\n", a.name.c_str(), a.position.x(),
                a.position.y(), a.position.z(), units::rad_to_deg(a.heading));
  }
  std::printf("  load %.2f s (import %.2f, clean-up %.2f, spawn %.2f, centreline %.2f)%s\n", lt.load_seconds,
              lt.phases.import, lt.phases.ground, lt.phases.spawn, lt.phases.centerline,
              io.collision_only ? "" : " with render data");
  std::printf("  first step %.2f s from the command's start (car and %zu of %zu ground pieces collision-ready in "
              "%.2f s); whole ground collision-ready %.2f s after the load; peak memory %.0f MB\n",
              first_step_s, near.first, near.second, first_s, build_s, peak_rss_mb());
  return 0;
}

/// Horizontal distance [m] from p to the polyline `line` (closed: through its closing segment).
double distance_to_line(const Vec2& p, const std::vector<Vec3>& line, bool closed) {
  double best = 1e300;
  const size_t n = line.size(), segments = closed ? n : n - 1;
  for (size_t i = 0; i < segments; ++i) {
    const Vec2 a = line[i].head<2>(), b = line[(i + 1) % n].head<2>(), ab = b - a;
    const double u = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
    best = std::min(best, (a + u * ab - p).norm());
  }
  return best;
}

struct CenterlineOptions {
  TrackOptions track;
  bool write = false;  ///< --write: into the mesh's sidecar
};

/// apex track centreline FILE: the centreline found on the mesh from the spawn (even when the sidecar has one, so
/// the two can be compared), its width, banking and curvature, and on request written to the sidecar.
int centerline(const CenterlineOptions& co) {
  const LoadedTrack lt = co.track.load();
  const Track& t = lt.track;
  const GroundMesh& g = t.ground;
  const GroundIndex index(g);
  const auto c = extract_centerline(index, g.spawn_position, g.spawn_heading);
  if (!c || c->points.size() < 3) {
    std::fprintf(stderr, "apex track centreline: %s: no road under the spawn (%.2f, %.2f, %.2f) to follow\n",
                 t.source.c_str(), g.spawn_position.x(), g.spawn_position.y(), g.spawn_position.z());
    return 1;
  }
  const auto [wlo, whi] = std::minmax_element(c->width.begin(), c->width.end());
  const auto [blo, bhi] = std::minmax_element(c->banking.begin(), c->banking.end());
  double kmax = 0.0;
  for (double k : c->curvature) kmax = std::max(kmax, std::fabs(k));
  std::printf("centreline of %s (%s), followed from the spawn (%.2f, %.2f) m heading %.1f deg:\n", t.name.c_str(),
              t.source.c_str(), g.spawn_position.x(), g.spawn_position.y(), units::rad_to_deg(g.spawn_heading));
  std::printf("  %zu points, %.1f m, %s; width %.1f .. %.1f m, banking %.1f .. %.1f deg, tightest radius %.0f m\n",
              c->points.size(), c->length(), c->closed ? "closed" : "open (the road did not lead back to the start)",
              *wlo, *whi, units::rad_to_deg(*blo), units::rad_to_deg(*bhi), kmax > 0.0 ? 1.0 / kmax : 0.0);
  if (!t.centerline_extracted && !t.centerline.empty()) {
    std::vector<double> d;
    for (const Vec3& p : c->points) d.push_back(distance_to_line(p.head<2>(), t.centerline, g.path_closed));
    double sum = 0.0;
    size_t within = 0;
    for (double x : d) sum += x, within += x <= 1.0;
    std::printf("  against the sidecar's centreline: largest distance %.2f m, mean %.2f m, %.1f %% of points within "
                "1 m\n", *std::max_element(d.begin(), d.end()), sum / d.size(), 100.0 * within / d.size());
  }
  if (co.write) {
    const std::string side = sidecar_path(co.track.file);
    const bool gate =
        write_centerline_to_sidecar(side, *c, "written by apex track centreline from the mesh, followed from the spawn");
    std::printf("wrote %s: [centerline]%s\n", side.c_str(), gate ? " and [start_finish]" : "");
  }
  return 0;
}

}  // namespace

Command add_track_command(CLI::App& app) {
  auto o = std::make_shared<InfoOptions>();
  auto co = std::make_shared<CenterlineOptions>();
  CLI::App* track = app.add_subcommand("track", "mesh tracks");
  track->require_subcommand(1);
  CLI::App* cmd = track->add_subcommand("info", "what the loader makes of a track mesh");
  o->track.add_to(*cmd, true);
  cmd->add_flag("--surfaces", o->surfaces, "list every material, texture, node or mesh name and the surface it gave");
  cmd->add_flag("--collision-only", o->collision_only,
                "load as apex run does (no textures, normals or uvs for the renderer): the time to the first step");
  CLI::App* cl = track->add_subcommand("centreline", "the centreline found on a mesh from its spawn: length, width, "
                                                    "banking, curvature; --write puts it into the sidecar");
  cl->alias("centerline");
  co->track.add_to(*cl, true);
  cl->add_flag("--write", co->write,
               "append it (and a start/finish gate across its start, when there is none) to the mesh's sidecar "
               "MESH.toml, creating it if needed; refused when the sidecar already has a centreline");
  return [o, co, cl] { return cl->parsed() ? centerline(*co) : info(*o); };
}

}  // namespace apex
