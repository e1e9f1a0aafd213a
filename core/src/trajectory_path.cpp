#include "trajectory_path.h"

#include "dualarm/detmath.h"
#include "dualarm/geometry.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dualarm::timing {
namespace {

constexpr double kCollinearRad = 1e-6;  // a corner flatter than this needs no arc
constexpr double kReversalRad = 1e-6;   // a corner this close to pi is a stop

// The waypoints with repeated ones dropped, and the lines between them.
struct Polyline {
  std::vector<Vec> pts;
  std::vector<std::size_t> index;  // each kept point's waypoint
  std::vector<Vec> dir;            // line i: unit direction from pts[i] to pts[i + 1]
  std::vector<double> len;         // line i: its length
};

Polyline polyline(const std::vector<Vec>& waypoints) {
  Polyline p;
  for (std::size_t w = 0; w < waypoints.size(); ++w) {
    if (!p.pts.empty() && !(norm(minus(waypoints[w], p.pts.back())) > 0.0)) continue;
    p.pts.push_back(waypoints[w]);
    p.index.push_back(w);
  }
  if (p.pts.size() < 2) return p;
  const std::size_t m = p.pts.size() - 1;  // number of lines of the polyline
  p.dir.resize(m);
  p.len.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Vec d = minus(p.pts[i + 1], p.pts[i]);
    p.len[i] = norm(d);
    p.dir[i] = scaled(d, 1.0 / p.len[i]);
  }
  return p;
}

// A corner between two lines: its blend length, the arc's radius and normal, or a stop.
struct Corner {
  double l = 0.0;
  double angle = 0.0;
  double radius = 0.0;
  Vec n;
  bool stop = false;
  bool by_deviation = false;  // its length is the deviation's, not half a line's
};

// The blend of the corner from line d0 (length len0) into line d1 (length len1).
Corner corner_blend(const Vec& d0, const Vec& d1, double len0, double len1, double deviation) {
  Corner c;
  const double cos_a = std::clamp(dot(d0, d1), -1.0, 1.0);
  // the normal of d0 in the corner's plane, towards d1; its length is sin(a), so that atan2
  // gives small angles to full precision (acos would not)
  Vec n = minus(d1, scaled(d0, cos_a));
  const double nn = norm(n);
  const double a = dm::atan2(nn, cos_a);
  if (a < kCollinearRad) return c;  // straight on, no arc
  if (deviation <= 0.0 || a > kPi - kReversalRad) {
    c.stop = true;
    return c;
  }
  double s2 = 0.0;
  double c2 = 0.0;
  dm::sincos(0.5 * a, s2, c2);
  double s4 = 0.0;
  double c4 = 0.0;
  dm::sincos(0.25 * a, s4, c4);
  const double one_minus_cos_half = 2.0 * s4 * s4;
  const double by_deviation = deviation * s2 / one_minus_cos_half;
  c.l = std::min({0.5 * len0, 0.5 * len1, by_deviation});
  c.by_deviation = c.l == by_deviation;
  c.radius = c.l * c2 / s2;
  if (!(c.l > 0.0) || !(c.radius > 0.0) || !(nn > 0.0)) {
    c.stop = true;
    c.l = 0.0;
    return c;
  }
  c.n = scaled(n, 1.0 / nn);
  c.angle = a;
  return c;
}

}  // namespace

void evaluate(const Piece& p, double s, Vec& q, Vec& dq, Vec& ddq) {
  const std::size_t n = p.a.size();
  q.resize(n);
  dq.resize(n);
  ddq.resize(n);
  s = std::clamp(s, 0.0, p.length);
  if (!p.arc) {
    const double t = s / p.length;
    for (std::size_t j = 0; j < n; ++j) {
      q[j] = std::lerp(p.a[j], p.b[j], t);
      dq[j] = p.d[j];
      ddq[j] = 0.0;
    }
    return;
  }
  const double phi = s / p.radius;
  double sp = 0.0;
  double cp = 0.0;
  dm::sincos(phi, sp, cp);
  double sh = 0.0;
  double ch = 0.0;
  dm::sincos(0.5 * phi, sh, ch);
  const double one_minus_cos = 2.0 * sh * sh;  // 1 - cos(phi) without cancellation
  for (std::size_t j = 0; j < n; ++j) {
    q[j] = p.a[j] + p.radius * sp * p.d[j] + p.radius * one_minus_cos * p.n[j];
    dq[j] = cp * p.d[j] + sp * p.n[j];
    ddq[j] = (cp * p.n[j] - sp * p.d[j]) / p.radius;
  }
}

Path build_path(const std::vector<Vec>& waypoints, const std::vector<double>& deviation) {
  const Polyline poly = polyline(waypoints);
  const std::vector<Vec>& pts = poly.pts;
  const std::vector<Vec>& dir = poly.dir;
  Path path;
  if (pts.size() < 2) return path;
  const std::size_t m = pts.size() - 1;  // number of lines of the polyline
  // corner i (1..m-1) between lines i-1 and i; corners 0 and m are the ends
  std::vector<Corner> corners(m + 1);
  for (std::size_t i = 1; i < m; ++i) {
    corners[i] =
        corner_blend(dir[i - 1], dir[i], poly.len[i - 1], poly.len[i], deviation[poly.index[i]]);
  }
  double s = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    // the line from corner i's blend end to corner i+1's blend start
    const double l0 = corners[i].l;
    const double l1 = corners[i + 1].l;
    Piece line;
    line.s0 = s;
    line.a = l0 > 0.0 ? minus(pts[i], scaled(dir[i], -l0)) : pts[i];
    line.b = l1 > 0.0 ? minus(pts[i + 1], scaled(dir[i], l1)) : pts[i + 1];
    line.d = dir[i];
    line.length = poly.len[i] - l0 - l1;
    line.stop_after = corners[i + 1].stop;
    if (line.length > 0.0) {
      s += line.length;
      path.pieces.push_back(std::move(line));
    } else if (!path.pieces.empty()) {
      path.pieces.back().stop_after = path.pieces.back().stop_after || corners[i + 1].stop;
    }
    if (i + 1 < m) {
      path.corner_waypoint.push_back(poly.index[i + 1]);
      path.corner_arc.push_back(l1 > 0.0 && corners[i + 1].by_deviation ? 1 : 0);
      path.corner_s.push_back(l1 > 0.0 ? s + 0.5 * corners[i + 1].radius * corners[i + 1].angle
                                       : s);
    }
    if (l1 > 0.0) {
      const Corner& c = corners[i + 1];
      Piece arc;
      arc.arc = true;
      arc.s0 = s;
      arc.a = minus(pts[i + 1], scaled(dir[i], l1));
      arc.d = dir[i];
      arc.n = c.n;
      arc.radius = c.radius;
      arc.length = c.radius * c.angle;
      s += arc.length;
      path.pieces.push_back(std::move(arc));
    }
  }
  path.length = s;
  return path;
}

}  // namespace dualarm::timing
