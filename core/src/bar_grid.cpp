#include "dualarm/bar_grid.h"

#include "dualarm/detmath.h"
#include "dualarm/validity.h"
#include "search.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>

namespace dualarm {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Marks a cell gets while its slice is built; its status follows from them.
constexpr std::uint8_t kInside = 1;  // the bar's midpoint is inside an obstacle
constexpr std::uint8_t kUnsure = 2;  // within the band of a boundary: the exact test decides
constexpr std::uint8_t kHit = 4;     // collides with a band's width to spare

// Half-width of the band around every boundary, per metre of coordinate size: far above the
// rounding of the interval arithmetic (a few ulp of the coordinates) and far below a cell, so a
// cell outside every band is classified as the exact test classifies it.
constexpr double kBandPerMetre = 1e-9;

// Work between two polls of keep_going, so that a stop comes within a millisecond or two even
// for 1000 obstacles of 1000 vertices (a slice then sweeps a million edges): rows of an edge's
// sweep, rows of an obstacle's scanline, and exact tests, each counted as one unit (an exact test
// costs about as much as a few dozen rows against 1000 obstacle boxes).
constexpr long kWorkPerPoll = 4096;
constexpr long kWorkPerExactCheck = 32;

// Counts work and asks keep_going every kWorkPerPoll units; true once it said stop.
class Poll {
 public:
  explicit Poll(const std::function<bool()>& keep_going) : keep_going_(keep_going) {}
  bool stop_after(long work) {
    work_ += work;
    if (work_ < kWorkPerPoll) return false;
    work_ = 0;
    return keep_going_ && !keep_going_();
  }

 private:
  const std::function<bool()>& keep_going_;
  long work_ = 0;
};

// A closed interval of x; every empty one is stored as {+inf, -inf}, so hulls ignore it.
struct Span {
  double lo = kInf;
  double hi = -kInf;
  bool empty() const { return !(lo <= hi); }
};

Span make_span(double lo, double hi) {
  return lo <= hi ? Span{lo, hi} : Span{};
}

Span hull(const Span& a, const Span& b) {
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

// Narrows s to the x where lo <= a + b (x - px) <= hi. Every caller's a + b X is a distance, so
// rounding moves the ends by a few ulp of a distance, not of a slope.
Span clip(const Span& s, double px, double a, double b, double lo, double hi) {
  if (s.empty()) return s;
  if (b == 0.0) return lo <= a && a <= hi ? s : Span{};
  double x0 = px + (lo - a) / b;
  double x1 = px + (hi - a) / b;
  if (b < 0.0) std::swap(x0, x1);
  return make_span(std::max(s.lo, x0), std::min(s.hi, x1));
}

// The row at height y against the discs of radii rho_out and rho_in around c; rho_in < 0 skips
// the second.
void disc_spans(const Vec2& c, double rho_out, double rho_in, double y, Span& out, Span& in) {
  const double dy = y - c.y();
  const double dy2 = dy * dy;
  const double q = rho_out * rho_out - dy2;
  if (q < 0.0) return;
  const double w = std::sqrt(q);
  out = hull(out, {c.x() - w, c.x() + w});
  if (rho_in < 0.0) return;
  const double q_in = rho_in * rho_in - dy2;
  if (q_in < 0.0) return;
  const double w_in = std::sqrt(q_in);
  in = hull(in, {c.x() - w_in, c.x() + w_in});
}

// A side of a sweep: the segment p, p + len u, u a unit vector, with the reciprocals the row
// solves multiply by.
struct Side {
  Vec2 p{0.0, 0.0};
  double ux = 0.0;
  double uy = 0.0;
  double len = 0.0;  // m
  double inv_ux = 0.0;
  double inv_uy = 0.0;
  double y_lo = 0.0;  // m
  double y_hi = 0.0;  // m
};

Side make_side(const Vec2& p, const Vec2& d) {
  Side s;
  s.p = p;
  s.len = std::sqrt(d.x() * d.x() + d.y() * d.y());
  s.y_lo = std::min(p.y(), p.y() + d.y());
  s.y_hi = std::max(p.y(), p.y() + d.y());
  if (s.len == 0.0) return s;
  s.ux = d.x() / s.len;
  s.uy = d.y() / s.len;
  s.inv_ux = s.ux != 0.0 ? 1.0 / s.ux : 0.0;
  s.inv_uy = s.uy != 0.0 ? 1.0 / s.uy : 0.0;
  return s;
}

// The row at height y against the points within rho of the side that project onto it (its
// capsule without the end discs), for rho_out and rho_in (skipped when negative). Both
// constraints are distances, so rounding moves the ends by a few ulp of a distance.
void side_spans(const Side& s, double rho_out, double rho_in, double y, Span& out, Span& in) {
  if (s.len == 0.0 || y < s.y_lo - rho_out || y > s.y_hi + rho_out) return;
  const double dy = y - s.p.y();
  // Along: 0 <= (z - p).u = dy uy + ux X <= len, with X = x - p.x.
  double a0 = -kInf;
  double a1 = kInf;
  const double t = dy * s.uy;
  if (s.ux != 0.0) {
    a0 = -t * s.inv_ux;
    a1 = (s.len - t) * s.inv_ux;
    if (s.ux < 0.0) std::swap(a0, a1);
  } else if (t < 0.0 || t > s.len) {
    return;
  }
  // Across: |cross(u, z - p)| = |ux dy - uy X| <= rho.
  const double c = s.ux * dy;
  const auto across = [&](double rho, Span& acc) {
    if (s.uy != 0.0) {
      double b0 = (c - rho) * s.inv_uy;
      double b1 = (c + rho) * s.inv_uy;
      if (s.uy < 0.0) std::swap(b0, b1);
      acc = hull(acc, make_span(s.p.x() + std::max(a0, b0), s.p.x() + std::min(a1, b1)));
    } else if (std::abs(c) <= rho) {
      acc = hull(acc, make_span(s.p.x() + a0, s.p.x() + a1));
    }
  };
  across(rho_out, out);
  if (rho_in >= 0.0) across(rho_in, in);
}

// The bar's midpoints at which its segment (half-vector h) meets the edge a, b form the
// parallelogram v0 + s d + t h2, s and t in [0, 1]: the Minkowski sum of the edge and the segment.
struct Sweep {
  std::array<Vec2, 4> v{};     // a - h, b - h, b + h, a + h
  std::array<Side, 4> side{};  // v0 + s d, v3 + s d, v0 + t h2, v1 + t h2
  double y_lo = 0.0;           // m, lowest vertex
  double y_hi = 0.0;           // m, highest vertex
};

Sweep make_sweep(const Vec2& a, const Vec2& b, const Vec2& h) {
  Sweep s;
  s.v = {a - h, b - h, b + h, a + h};
  const Vec2 d = b - a;
  const Vec2 h2 = 2.0 * h;
  s.side = {make_side(s.v[0], d), make_side(s.v[3], d), make_side(s.v[0], h2),
            make_side(s.v[1], h2)};
  s.y_lo = std::min({s.v[0].y(), s.v[1].y(), s.v[2].y(), s.v[3].y()});
  s.y_hi = std::max({s.v[0].y(), s.v[1].y(), s.v[2].y(), s.v[3].y()});
  return s;
}

// The row against the parallelogram grown by rho_out and by rho_in (skipped when negative):
// convex sets, so one interval each, the hull of the row's intersections with the capsules of
// the four sides (which hold the parallelogram's own crossings too).
void grown_spans(const Sweep& s, double rho_out, double rho_in, double y, Span& out, Span& in) {
  for (const Vec2& v : s.v) disc_spans(v, rho_out, rho_in, y, out, in);
  for (const Side& side : s.side) side_spans(side, rho_out, rho_in, y, out, in);
}

// The row against the parallelogram shrunk by eta > 0 (empty when it is flat): the bar's segment
// crosses the edge there with eta to spare on every side.
Span shrunk_span(const Sweep& s, double eta, double y) {
  const Side& sd = s.side[0];
  const Side& sh = s.side[2];
  const double cr = sd.ux * sh.uy - sd.uy * sh.ux;
  if (cr == 0.0) return {};
  const double sign = cr > 0.0 ? 1.0 : -1.0;
  const double dy = y - s.v[0].y();
  Span out{-kInf, kInf};
  // Distance from the sides along h2 (s = 0 and s = 1): cross(z - v0, u_h2).
  out = clip(out, s.v[0].x(), -dy * sh.ux * sign, sh.uy * sign, eta, sd.len * std::abs(cr) - eta);
  // Distance from the sides along d (t = 0 and t = 1): cross(u_d, z - v0).
  out = clip(out, s.v[0].x(), sd.ux * dy * sign, -sd.uy * sign, eta, sh.len * std::abs(cr) - eta);
  return out;
}

// One axis of the grid: cell i has its centre at x0 + (i + 0.5) step.
struct Axis {
  double x0 = 0.0;        // m
  double inv_step = 0.0;  // 1/m
  int n = 0;
};

// Cells [i0, i1] whose centres lie in [lo, hi]; empty when i0 > i1. Clamped in double first, so
// infinite ends convert safely; values kept non-negative truncate as floor does.
void cells_in(const Axis& a, double lo, double hi, int& i0, int& i1) {
  const double top = static_cast<double>(a.n);
  const double t0 = std::clamp((lo - a.x0) * a.inv_step - 0.5, -1.0, top);
  const double t1 = std::clamp((hi - a.x0) * a.inv_step - 0.5, -1.0, top);
  i0 = std::max(a.n + 1 - static_cast<int>(top + 1.0 - t0), 0);  // ceil(t0)
  i1 = std::min(static_cast<int>(t1 + 1.0) - 1, a.n - 1);        // floor(t1)
}

// ORs `m` into the row's cells whose centres lie in the span; true when it marked any.
bool mark(std::uint8_t* row, const Axis& ax, const Span& s, std::uint8_t m) {
  if (s.empty()) return false;
  int i0 = 0;
  int i1 = -1;
  cells_in(ax, s.lo, s.hi, i0, i1);
  for (int i = i0; i <= i1; ++i) row[i] = static_cast<std::uint8_t>(row[i] | m);
  return i0 <= i1;
}

// The midpoints inside each obstacle do not depend on the bar's orientation: one template slice,
// by scanline crossings with a half-open rule at vertices, as point_in_polygon counts them.
// Empty when `poll` said stop.
std::vector<std::uint8_t> inside_slice(const Scene& scene, const Axis& ax, const Axis& ay,
                                       const std::vector<double>& row_y, Poll& poll) {
  std::vector<std::uint8_t> base(static_cast<std::size_t>(ax.n) * ay.n, 0);
  std::vector<double> xs;
  for (const Obstacle& o : scene.obstacles) {
    const Aabb box = points_box(o.polygon);
    int j0 = 0;
    int j1 = -1;
    cells_in(ay, box.lo.y(), box.hi.y(), j0, j1);
    const std::size_t n = o.polygon.size();
    for (int j = j0; j <= j1; ++j) {
      // a row costs one unit per 64 edges of the polygon
      if (poll.stop_after(1 + static_cast<long>(n / 64))) return {};
      const double y = row_y[static_cast<std::size_t>(j)];
      xs.clear();
      for (std::size_t e = 0; e < n; ++e) {
        const Vec2& a = o.polygon[e];
        const Vec2& b = o.polygon[(e + 1) % n];
        if ((a.y() > y) == (b.y() > y)) continue;
        xs.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
      }
      std::sort(xs.begin(), xs.end());
      std::uint8_t* row = base.data() + static_cast<std::size_t>(j) * ax.n;
      for (std::size_t m = 0; m + 1 < xs.size(); m += 2) {
        mark(row, ax, make_span(xs[m], xs[m + 1]), kInside);
      }
    }
  }
  return base;
}

// Builds the grid's slices, one orientation of the bar each: the walls and the obstacles' grown
// sweeps mark the cells, then each cell's status follows from its marks, or from the exact test
// within the bands.
struct SliceBuilder {
  const Scene& scene;
  const Validity& validity;
  const BarGrid& g;
  Axis ax;
  Axis ay;
  double r = 0.0;                      // m, the bar's radius grown by the margin
  double band = 0.0;                   // m, half-width of the band around every boundary
  double rho_out = 0.0;                // m, the sweeps grown by r + band hold every colliding cell
  double rho_in = -1.0;                // m, those grown by r - band only colliding ones (< 0: none)
  bool grow_inner = false;             // rho_in is used; else the sweep shrunk by the band
  std::vector<double> row_y{};         // m, the rows' centres
  std::vector<std::uint8_t> inside{};  // inside_slice
  std::vector<std::uint8_t> unsure_row{};  // per row: some cell of it is in a band
  std::vector<std::uint8_t> wall_row{};    // the walls' marks, the same in every row
  long exact_checks = 0;

  // The walls: both ends of the bar at half-axis h, grown by r, stay inside the workspace; the
  // same columns are out in every row.
  void mark_walls(std::uint8_t* st, const Vec2& h) {
    const Aabb& ws = scene.workspace;
    const double x_lo = ws.lo.x() + r + std::abs(h.x());
    const double x_hi = ws.hi.x() - r - std::abs(h.x());
    const double y_lo = ws.lo.y() + r + std::abs(h.y());
    const double y_hi = ws.hi.y() - r - std::abs(h.y());
    std::fill(wall_row.begin(), wall_row.end(), 0);
    mark(wall_row.data(), ax, make_span(-kInf, x_lo - band), kHit);
    mark(wall_row.data(), ax, make_span(x_hi + band, kInf), kHit);
    bool wall_unsure = mark(wall_row.data(), ax, make_span(x_lo - band, x_lo + band), kUnsure);
    wall_unsure =
        mark(wall_row.data(), ax, make_span(x_hi - band, x_hi + band), kUnsure) || wall_unsure;
    // locals, since the stores through `st` may alias every member
    const int nx = ax.n;
    const std::uint8_t* wall = wall_row.data();
    for (int j = 0; j < ay.n; ++j) {
      const double y = row_y[static_cast<std::size_t>(j)];
      std::uint8_t* row = st + static_cast<std::size_t>(j) * nx;
      const std::uint8_t* in = inside.data() + static_cast<std::size_t>(j) * nx;
      std::uint8_t extra = 0;
      if (y < y_lo - band || y > y_hi + band) {
        extra = kHit;
      } else if (y < y_lo + band || y > y_hi - band) {
        extra = kUnsure;
      }
      for (int i = 0; i < nx; ++i) row[i] = static_cast<std::uint8_t>(in[i] | wall[i] | extra);
      unsure_row[static_cast<std::size_t>(j)] = wall_unsure || extra == kUnsure ? 1 : 0;
    }
  }

  // The obstacles: per edge, the rows its grown sweep reaches, one interval each. False when
  // `poll` said stop.
  bool mark_obstacles(std::uint8_t* st, const Vec2& h, Poll& poll) {
    // locals, since the stores through `st` may alias every member
    const int nx = ax.n;
    const double out_rho = rho_out;
    const double in_rho = rho_in;
    const double half_band = band;
    const bool grown = grow_inner;
    for (const Obstacle& o : scene.obstacles) {
      const std::size_t n = o.polygon.size();
      for (std::size_t e = 0; e < n; ++e) {
        const Sweep sw = make_sweep(o.polygon[e], o.polygon[(e + 1) % n], h);
        int j0 = 0;
        int j1 = -1;
        cells_in(ay, sw.y_lo - out_rho, sw.y_hi + out_rho, j0, j1);
        // One row more each way: rows the rounding might have dropped are free anyway.
        j0 = std::max(j0 - 1, 0);
        j1 = std::min(j1 + 1, ay.n - 1);
        if (poll.stop_after(1 + std::max(j1 - j0 + 1, 0))) return false;
        for (int j = j0; j <= j1; ++j) {
          const double y = row_y[static_cast<std::size_t>(j)];
          Span out;
          Span in;
          grown_spans(sw, out_rho, in_rho, y, out, in);
          if (out.empty()) continue;
          if (!grown) in = shrunk_span(sw, half_band, y);
          std::uint8_t* row = st + static_cast<std::size_t>(j) * nx;
          bool unsure = false;
          if (in.empty()) {
            unsure = mark(row, ax, out, kUnsure);
          } else {
            mark(row, ax, in, kHit);
            unsure = mark(row, ax, make_span(out.lo, in.lo), kUnsure);
            unsure = mark(row, ax, make_span(in.hi, out.hi), kUnsure) || unsure;
          }
          if (unsure) unsure_row[static_cast<std::size_t>(j)] = 1;
        }
      }
    }
    return true;
  }

  // Settles slice k: a mark of its own decides, except in the bands, where the exact test does. A
  // midpoint inside an obstacle counts only away from every edge's band, where the scanline is
  // exact. False when `poll` said stop.
  bool settle(std::uint8_t* st, int k, double margin_m, Poll& poll) {
    const int nx = ax.n;  // a local, since the stores through `st` may alias every member
    for (int j = 0; j < ay.n; ++j) {
      std::uint8_t* row = st + static_cast<std::size_t>(j) * nx;
      if (unsure_row[static_cast<std::size_t>(j)] == 0) {
        for (int i = 0; i < nx; ++i) row[i] = row[i] == 0 ? 1 : 0;
        continue;
      }
      for (int i = 0; i < nx; ++i) {
        const std::uint8_t m = row[i];
        if ((m & kHit) == 0 && (m & kUnsure) != 0) {
          if (poll.stop_after(kWorkPerExactCheck)) return false;
          ++exact_checks;
          row[i] = validity.is_bar_free(g.pose(i, j, k), margin_m) ? 1 : 0;
        } else {
          row[i] = m == 0 ? 1 : 0;
        }
      }
    }
    return true;
  }
};

}  // namespace

Pose BarGrid::pose(int i, int j, int k) const {
  return {origin.x() + (i + 0.5) * dx, origin.y() + (j + 0.5) * dy, k * dtheta};
}

void BarGrid::cell_of(const Pose& p, int& i, int& j, int& k) const {
  const auto axis = [](double t, double o, double step, int n) {
    const double c = std::floor((t - o) / step);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(n - 1)));
  };
  i = axis(p.x, origin.x(), dx, spec.nx);
  j = axis(p.y, origin.y(), dy, spec.ny);
  double t = std::round(wrap_angle(p.theta) / dtheta);
  if (!std::isfinite(t)) t = 0.0;
  const int n = spec.ntheta;
  k = detail::wrapped_index(static_cast<int>(t), n);
}

BarGrid build_bar_grid(const Scene& scene, const BarGridSpec& spec,
                       const std::function<bool()>& keep_going) {
  assert(spec.nx > 0 && spec.ny > 0 && spec.ntheta > 0);
  const Aabb& ws = scene.workspace;
  BarGrid g;
  g.spec = spec;
  g.origin = ws.lo;
  g.dx = spec.cell_m > 0.0 ? spec.cell_m : (ws.hi.x() - ws.lo.x()) / spec.nx;
  g.dy = spec.cell_m > 0.0 ? spec.cell_m : (ws.hi.y() - ws.lo.y()) / spec.ny;
  g.dtheta = kTwoPi / spec.ntheta;
  const int nx = spec.nx;
  const int ny = spec.ny;
  const std::size_t slice = static_cast<std::size_t>(nx) * ny;
  // the memory is reserved at once and filled slice by slice, between polls, so that its first
  // touch does not delay a stop
  g.free.reserve(slice * static_cast<std::size_t>(spec.ntheta));

  const Validity validity(scene);
  SliceBuilder b{scene, validity, g, {ws.lo.x(), 1.0 / g.dx, nx}, {ws.lo.y(), 1.0 / g.dy, ny}};
  b.r = scene.object.radius + spec.margin_m;
  const double size = scene.diagonal() + ws.lo.cwiseAbs().maxCoeff() + ws.hi.cwiseAbs().maxCoeff();
  b.band = kBandPerMetre * size;
  b.rho_out = b.r + b.band;
  // Cells in the sweep grown by r - band collide for sure; a bar thinner than that has no such
  // set, and the sweep shrunk by the band (the segment crossing the edge) takes its place.
  b.grow_inner = b.r >= 2.0 * b.band;
  b.rho_in = b.grow_inner ? b.r - b.band : -1.0;

  b.row_y.resize(static_cast<std::size_t>(ny));
  for (int j = 0; j < ny; ++j) b.row_y[static_cast<std::size_t>(j)] = g.pose(0, j, 0).y;
  Poll poll(keep_going);
  b.inside = inside_slice(scene, b.ax, b.ay, b.row_y, poll);
  if (b.inside.empty()) {
    g.stopped = true;
    return g;
  }
  b.unsure_row.resize(static_cast<std::size_t>(ny));
  b.wall_row.resize(static_cast<std::size_t>(nx));

  for (int k = 0; k < spec.ntheta; ++k) {
    if (keep_going && !keep_going()) {
      g.stopped = true;
      break;
    }
    g.free.resize(slice * static_cast<std::size_t>(k + 1));
    double sn = 0.0;
    double cs = 0.0;
    dm::sincos(g.pose(0, 0, k).theta, sn, cs);
    const Vec2 h = 0.5 * scene.object.length * Vec2{cs, sn};
    std::uint8_t* st = g.free.data() + static_cast<std::size_t>(k) * slice;
    b.mark_walls(st, h);
    if (!b.mark_obstacles(st, h, poll) || !b.settle(st, k, spec.margin_m, poll)) {
      g.stopped = true;
      break;
    }
  }
  g.exact_checks = b.exact_checks;
  return g;
}

}  // namespace dualarm
