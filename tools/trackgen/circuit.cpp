// Circuit cross-sections (with the inside-width clamp that keeps offset curves from folding) and their meshes.
#include "circuit.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace trackgen {
namespace {

constexpr double kRunoffBase = 16.0;     // [m] grass run-off
constexpr double kRunoffGravel = 25.0;   // [m] on the outside of the slow corners that end long straights
constexpr double kRunoffPit = 20.0;      // [m] right of the pit straight: gap + pit lane + 8 m of grass
constexpr double kPitS0 = 120.0;         // [m] layout s where the pit lane leaves the road (entry) ...
constexpr double kPitS1 = 1150.0;        // ... and where it rejoins (exit)
constexpr double kWidthSlope = 0.2;      // run-off width may change by at most 0.2 m per metre along the track
constexpr double kWidthSmooth = 7.5;     // [m] half-window of the moving average; kWidthSlope * this = margin
constexpr double kWidthMargin = 1.5;     // [m]

double sgn(int side) { return side == 0 ? 1.0 : -1.0; }

double cyc_dist(double a, double b, double L) {
  double d = std::fmod(std::abs(a - b), L);
  return std::min(d, L - d);
}

// 1 on [a, b], C1 ramps over ramp_in before a and ramp_out after b, periodic in L.
double window(double s, double a, double b, double ramp_in, double ramp_out, double L) {
  double w = 0;
  for (double shift : {-L, 0.0, L}) {
    const double x = s + shift;
    w = std::max(w, smoothstep(a - ramp_in, a, x) * (1.0 - smoothstep(b, b + ramp_out, x)));
  }
  return w;
}

bool inside(double s, double a, double b, double L) {
  for (double shift : {-L, 0.0, L})
    if (s + shift >= a && s + shift <= b) return true;
  return false;
}

// Distance along the ray o + t * d to the nearest centreline segment not within `skip` metres of arc length.
double ray_hit(const std::vector<Station>& st, std::size_t i, V2 d, double skip, double L) {
  double best = 1e9;
  const std::size_t n = st.size();
  for (std::size_t j = 0; j < n; ++j) {
    const Station& a = st[j];
    const Station& b = st[(j + 1) % n];
    if (cyc_dist(a.s, st[i].s, L) < skip || cyc_dist(b.s, st[i].s, L) < skip) continue;
    const V2 e = b.c - a.c;
    const double den = cross(d, e);
    if (std::abs(den) < 1e-12) continue;
    const double t = cross(a.c - st[i].c, e) / den;
    const double u = cross(a.c - st[i].c, d) / den;
    if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  return best;
}

}  // namespace

Circuit build_circuit(const Layout& layout) {
  const double L = layout.length();
  const double gate = layout.gate_s();
  Circuit out;
  out.pit_wall_s0 = kPitS0 + 150.0;
  out.pit_wall_s1 = kPitS1 - 150.0;
  std::vector<double> forced = {gate - 1.0, gate, gate + 1.0, out.pit_wall_s0, out.pit_wall_s1};
  for (double s : layout.sector_s()) forced.push_back(s);
  std::vector<double> ss = layout.stations(forced);
  // Rotate so that the lap starts at the gate.
  std::size_t g0 = 0;
  for (std::size_t i = 0; i < ss.size(); ++i)
    if (std::abs(ss[i] - gate) < 1e-6) g0 = i;
  std::rotate(ss.begin(), ss.begin() + static_cast<long>(g0), ss.end());

  std::vector<Station>& st = out.st;
  for (double s : ss) {
    Station k;
    k.s = s;
    k.sg = layout.wrap(s - gate);
    k.c = layout.point(s);
    const double h = layout.heading(s);
    k.n = {-std::sin(h), std::cos(h)};
    k.z = layout.elevation(s);
    k.bank = layout.bank(s);
    k.kappa = layout.curvature(s);
    double curb = 0;
    for (int side = 0; side < 2; ++side) k.runoff[side] = kRunoffBase;
    for (const Segment& g : layout.segments()) {
      if (g.radius == 0) continue;
      const double a = g.s0, b = g.s0 + g.length;
      // Curbs on both edges of every corner tighter than 200 m, with 8 m tapers in and out.
      if (g.radius < 200) curb = std::max(curb, window(s, a, b, 8, 8, L));
      if (g.gravel_outside) {
        const int outside = g.angle > 0 ? 1 : 0;
        k.runoff[outside] =
            std::max(k.runoff[outside], kRunoffBase + (kRunoffGravel - kRunoffBase) * window(s, a - 20, b + 60, 40, 40, L));
        if (inside(s, a - 20, b + 60, L)) k.gravel[outside] = true;
      }
    }
    k.curb = kCurbWidth * curb;
    k.runoff[1] = std::max(k.runoff[1], kRunoffBase + (kRunoffPit - kRunoffBase) * window(s, kPitS0 + 20, kPitS1 - 20, 60, 60, L));
    k.pit_width = kPitWidth * window(s, kPitS0 + 60, kPitS1 - 60, 60, 60, L);
    k.pit_gap = kPitGap * window(s, kPitS0 + 140, kPitS1 - 140, 80, 80, L);
    st.push_back(k);
  }

  // Width clamp. The run-off's outer edge (plus the barrier) must stay clear of (a) the centre of curvature on
  // the inside of a corner, with 3 m to spare, and (b) half-way to any other part of the track the cross-section
  // points at. Then limit the width's rate of change along the track and smooth it; the margin covers what the
  // moving average can add (slope * half-window).
  const std::size_t n = st.size();
  std::vector<double> allow[2];
  for (int side = 0; side < 2; ++side) {
    allow[side].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      Station& k = st[i];
      double total = 1e9;
      if (sgn(side) * k.kappa > 0) total = 1.0 / std::abs(k.kappa) - 3.0;
      total = std::min(total, 0.5 * ray_hit(st, i, sgn(side) * k.n, 30.0, L) - 0.5);
      allow[side][i] = total - kRoadHalfWidth - k.curb - kBarrierThickness;
      k.runoff[side] = std::min(k.runoff[side], allow[side][i] - kWidthMargin);
    }
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t k = 1; k <= 2 * n; ++k) {
        const std::size_t i = k % n, p = (k - 1) % n;
        const double ds = layout.wrap(st[i].s - st[p].s);
        st[i].runoff[side] = std::min(st[i].runoff[side], st[p].runoff[side] + kWidthSlope * ds);
      }
      for (std::size_t k = 2 * n; k >= 1; --k) {
        const std::size_t i = (k - 1) % n, p = k % n;
        const double ds = layout.wrap(st[p].s - st[i].s);
        st[i].runoff[side] = std::min(st[i].runoff[side], st[p].runoff[side] + kWidthSlope * ds);
      }
    }
    std::vector<double> smooth(n);
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0, wsum = 0;
      for (long o = -40; o <= 40; ++o) {
        const std::size_t j = (i + n + static_cast<std::size_t>(o + 40) - 40) % n;
        if (cyc_dist(st[j].s, st[i].s, L) > kWidthSmooth) continue;
        const double w = layout.wrap(st[(j + 1) % n].s - st[(j + n - 1) % n].s);  // 2x the station's share of s
        sum += w * st[j].runoff[side];
        wsum += w;
      }
      smooth[i] = sum / wsum;
    }
    for (std::size_t i = 0; i < n; ++i) {
      st[i].runoff[side] = smooth[i];
      if (smooth[i] > allow[side][i] + 1e-9 || smooth[i] < 2.0) {
        char msg[160];
        std::snprintf(msg, sizeof msg, "circuit: run-off width %.2f m (allowed %.2f m) at s = %.1f m, side %d",
                      smooth[i], allow[side][i], st[i].s, side);
        throw std::runtime_error(msg);
      }
    }
  }
  for (const Station& k : st)
    if (k.runoff[1] < k.pit_gap + k.pit_width + 2.0) throw std::runtime_error("circuit: pit lane squeezed");

  Station last = st.front();
  last.sg = L;
  st.push_back(last);
  return out;
}

V3 road_point(const Station& st, int side, double d) {
  const double sg = sgn(side);
  return lift(st.c + (sg * d * std::cos(st.bank)) * st.n, st.z - sg * d * std::sin(st.bank));
}

V3 runoff_point(const Station& st, int side, double x) {
  const V3 e = road_point(st, side, kRoadHalfWidth + st.curb);
  return V3{e.x + sgn(side) * x * st.n.x, e.y + sgn(side) * x * st.n.y, e.z - kRunoffFall * x};
}

namespace {

// A strip of up-facing quads between consecutive stations, rows ordered left to right across the track.
// Consecutive quads of the same material share their rows, so normals are smooth along the track.
struct Strip {
  std::size_t last = static_cast<std::size_t>(-1);
  const Mesh* mesh = nullptr;
  std::vector<std::uint32_t> row;
};

struct Row {
  std::vector<V3> p;
  std::vector<V2> uv;
};

std::vector<std::uint32_t> emit_row(Mesh& m, const Row& r) {
  std::vector<std::uint32_t> ids;
  for (std::size_t k = 0; k < r.p.size(); ++k) ids.push_back(m.vertex(r.p[k], r.uv[k]));
  return ids;
}

void strip_quads(Strip& s, Mesh& m, std::size_t i, const Row& a, const Row& b, const char* what) {
  std::vector<std::uint32_t> ra = (s.last == i && s.mesh == &m) ? s.row : emit_row(m, a);
  std::vector<std::uint32_t> rb = emit_row(m, b);
  for (std::size_t k = 0; k + 1 < ra.size(); ++k) m.quad(ra[k], ra[k + 1], rb[k + 1], rb[k], kUp, what);
  s.last = i + 1;
  s.mesh = &m;
  s.row = rb;
}

double curb_profile(double d, double w) {
  // Height above the road plane at distance d past the road edge, for a curb of width w (<= kCurbWidth): a 0.3 m
  // rise, flat top, a 0.15 m fall back to the run-off; height and slopes scale with the taper.
  if (w <= 0) return 0.0;
  const double f = w / kCurbWidth;
  const double h = kCurbHeight * f;
  if (d <= 0.3 * f) return h * d / (0.3 * f);
  if (d >= w - 0.15 * f) return h * (w - d) / (0.15 * f);
  return h;
}

}  // namespace

void add_circuit_surfaces(const Circuit& c, Scene& scene) {
  const std::vector<Station>& st = c.st;
  const double L = st.back().sg;
  Strip road, curb[2], band[2][3];
  for (std::size_t i = 0; i + 1 < st.size(); ++i) {
    const Station* ab[2] = {&st[i], &st[i + 1]};
    for (Mesh& m : scene.meshes) m.tag = st[i].s;
    const double mid = 0.5 * (st[i].sg + st[i + 1].sg);
    const bool gate = mid < 1.0 || mid > L - 1.0;
    // Road: left edge, centre, right edge.
    Row rr[2];
    for (int e = 0; e < 2; ++e) {
      const Station& k = *ab[e];
      const double v = k.sg < 0.5 * L ? k.sg : k.sg - L;  // continuous across the gate, which is sg = 0 = L
      rr[e].p = {road_point(k, 0, kRoadHalfWidth), road_point(k, 0, 0), road_point(k, 1, kRoadHalfWidth)};
      if (gate)  // chequer: 1 m tiles
        rr[e].uv = {{0, v + 1}, {6, v + 1}, {12, v + 1}};
      else
        rr[e].uv = {{0, k.sg / 12}, {0.5, k.sg / 12}, {1, k.sg / 12}};
    }
    strip_quads(road, scene[gate ? "start_line" : "asphalt"], i, rr[0], rr[1], "road");

    for (int side = 0; side < 2; ++side) {
      // Curb: road edge, top of the rise, start of the fall, outer edge.
      Row cr[2];
      for (int e = 0; e < 2; ++e) {
        const Station& k = *ab[e];
        const double w = k.curb, f = w / kCurbWidth;
        const double ds[4] = {0.0, 0.3 * f, w - 0.15 * f, w};
        for (int q = 0; q < 4; ++q) {
          const int qq = side == 0 ? 3 - q : q;  // left to right
          V3 p = road_point(k, side, kRoadHalfWidth + ds[qq]);
          p.z += curb_profile(ds[qq], w);
          cr[e].p.push_back(p);
          cr[e].uv.push_back({ds[qq] / kCurbWidth, k.sg / 2.0});
        }
      }
      if (ab[0]->curb > 1e-6 || ab[1]->curb > 1e-6) strip_quads(curb[side], scene["curb"], i, cr[0], cr[1], "curb");

      // Run-off bands: [0, gap] grass, [gap, gap + pit] pit lane, [gap + pit, width] grass or gravel.
      for (int b = 0; b < 3; ++b) {
        Row br[2];
        for (int e = 0; e < 2; ++e) {
          const Station& k = *ab[e];
          const double gap = side == 1 ? k.pit_gap : 0, pit = side == 1 ? k.pit_width : 0;
          const double xs[4] = {0, gap, gap + pit, k.runoff[side]};
          const double x0 = xs[b], x1 = xs[b + 1];
          const double vs = b == 1 ? k.sg / 12.0 : k.sg / 8.0;
          const V2 uv0{b == 1 ? 0.0 : x0 / 8.0, vs}, uv1{b == 1 ? 1.0 : x1 / 8.0, vs};
          if (side == 0) {
            br[e].p = {runoff_point(k, side, x1), runoff_point(k, side, x0)};
            br[e].uv = {uv1, uv0};
          } else {
            br[e].p = {runoff_point(k, side, x0), runoff_point(k, side, x1)};
            br[e].uv = {uv0, uv1};
          }
        }
        const double w0 = length(br[0].p[1] - br[0].p[0]), w1 = length(br[1].p[1] - br[1].p[0]);
        if (w0 < 1e-6 && w1 < 1e-6) continue;
        const char* mat = b == 1 ? "pit_asphalt" : (b == 2 && st[i].gravel[side] ? "gravel" : "grass");
        strip_quads(band[side][b], scene[mat], i, br[0], br[1], "run-off");
      }
    }
  }
}

namespace {

// A wall face strip: two points per station (bottom and top, or inner and outer), facing `facing`.
struct WallStrip {
  std::size_t last = static_cast<std::size_t>(-1);
  std::uint32_t a = 0, b = 0;
  void add(Mesh& m, std::size_t i, V3 p0, V3 p1, V2 t0, V2 t1, V3 q0, V3 q1, V2 u0, V2 u1, V3 facing,
           const char* what) {
    if (last != i) {
      a = m.vertex(p0, t0);
      b = m.vertex(p1, t1);
    }
    const std::uint32_t c = m.vertex(q1, u1), d = m.vertex(q0, u0);
    m.quad_toward(a, b, c, d, facing, what);
    a = d;
    b = c;
    last = i + 1;
  }
};

}  // namespace

void add_circuit_walls(const Circuit& c, Scene& scene, const std::function<double(double, double)>& ground) {
  const std::vector<Station>& st = c.st;
  Mesh& m = scene["concrete_barrier"];
  WallStrip inner[2], top[2], outer[2], pit_in, pit_top, pit_out;
  struct Section {
    V3 ib, it, ot, ob;  // inner bottom, inner top, outer top, outer bottom
  };
  auto barrier = [&](const Station& k, int side) {
    const V3 e = runoff_point(k, side, k.runoff[side]);
    const V3 o = runoff_point(k, side, k.runoff[side] + kBarrierThickness);
    const double zt = e.z + kBarrierHeight;
    const double zb = std::min(ground(o.x, o.y), o.z) - 0.3;
    return Section{{e.x, e.y, e.z - 0.3}, {e.x, e.y, zt}, {o.x, o.y, zt}, {o.x, o.y, zb}};
  };
  auto pit_wall = [&](const Station& k) {
    const V3 e = runoff_point(k, 1, k.pit_gap - 2.3);
    const V3 o = runoff_point(k, 1, k.pit_gap - 1.7);
    const double zt = e.z + kBarrierHeight;
    return Section{{e.x, e.y, e.z - 0.3}, {e.x, e.y, zt}, {o.x, o.y, zt}, {o.x, o.y, o.z - 0.3}};
  };
  auto in_wall = [&](const Station& k) { return k.s >= c.pit_wall_s0 - 1e-6 && k.s <= c.pit_wall_s1 + 1e-6; };
  const std::size_t n = st.size() - 1;  // st[n] is st[0] again
  for (std::size_t i = 0; i < n; ++i) {
    const Station &k0 = st[i], &k1 = st[i + 1];
    m.tag = k0.s;
    const double v0 = k0.sg / 4, v1 = k1.sg / 4;
    for (int side = 0; side < 2; ++side) {
      const V3 toward_road = lift((-sgn(side)) * k0.n, 0), away = lift(sgn(side) * k0.n, 0);
      const Section a = barrier(k0, side), b = barrier(k1, side);
      inner[side].add(m, i, a.ib, a.it, {v0, 0}, {v0, 0.25}, b.ib, b.it, {v1, 0}, {v1, 0.25}, toward_road, "barrier");
      top[side].add(m, i, a.it, a.ot, {v0, 0.25}, {v0, 0.4}, b.it, b.ot, {v1, 0.25}, {v1, 0.4}, kUp, "barrier top");
      outer[side].add(m, i, a.ot, a.ob, {v0, 0.4}, {v0, 1}, b.ot, b.ob, {v1, 0.4}, {v1, 1}, away, "barrier outer");
    }
    if (in_wall(k0) && in_wall(k1)) {
      const Section a = pit_wall(k0), b = pit_wall(k1);
      const V3 toward_road = lift(k0.n, 0), toward_pit = lift(-1.0 * k0.n, 0);
      pit_in.add(m, i, a.ib, a.it, {v0, 0}, {v0, 0.25}, b.ib, b.it, {v1, 0}, {v1, 0.25}, toward_road, "pit wall");
      pit_top.add(m, i, a.it, a.ot, {v0, 0.25}, {v0, 0.4}, b.it, b.ot, {v1, 0.25}, {v1, 0.4}, kUp, "pit wall top");
      pit_out.add(m, i, a.ot, a.ob, {v0, 0.4}, {v0, 1}, b.ot, b.ob, {v1, 0.4}, {v1, 1}, toward_pit, "pit wall");
      // End caps where the wall starts and stops.
      const V3 t = lift(V2{k0.n.y, -k0.n.x}, 0);  // forward
      for (int e = 0; e < 2; ++e) {
        const bool cap = e == 0 ? !in_wall(st[(i + n - 1) % n]) : !in_wall(st[(i + 2) % n]);
        if (!cap) continue;
        const Section s = e == 0 ? a : b;
        const std::uint32_t q0 = m.vertex(s.ib, {0, 0}), q1 = m.vertex(s.it, {0, 0.25}),
                            q2 = m.vertex(s.ot, {0.15, 0.25}), q3 = m.vertex(s.ob, {0.15, 0});
        m.quad_toward(q0, q1, q2, q3, e == 0 ? -1.0 * t : t, "pit wall cap");
      }
    }
  }
}

}  // namespace trackgen
