#include "dualarm/trajectory.h"

#include "dualarm/detmath.h"
#include "dualarm/kinematics.h"
#include "dualarm/scene_io.h"

#include "text.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

using detail::number_text;
using Vec = std::vector<double>;

constexpr double kCollinearRad = 1e-6;      // a corner flatter than this needs no arc
constexpr double kReversalRad = 1e-6;       // a corner this close to pi is a stop
constexpr double kTinySlope = 1e-12;        // |dq_j/ds| below this: joint j does not move here
constexpr double kSpeedCap = 1e4;           // ds/dt where no joint binds (a bar-only motion)
constexpr double kAccelCap = 1e8;           // d2s/dt2 where no joint binds
constexpr int kIntervalsPerSegment = 2000;  // the s grid's resolution along a segment
constexpr double kArcStepRad = 0.005;       // and at most this much turn per interval on an arc
constexpr int kMinIntervalsPerPiece = 2;    // so that a piece between two stops gets under way
constexpr int kProjectionSteps = 30;        // Gauss-Newton steps of the re-projection
constexpr double kProjectionTolFraction = 1e-12;  // of the workspace diagonal
constexpr double kMaxProjectionStepRad = 0.5;     // a larger correction jumps branches: failure
constexpr double kRescaleMargin = 1.01;           // slowing by the measured ratio, a little more
constexpr int kMaxRescales = 60;
constexpr int kSlowingsBeforeNarrowing = 4;
constexpr double kDeviationFloorFraction = 1.0 / 64.0;  // halving below this goes to 0
constexpr int kMaxLocalRelaxations = 24;
constexpr double kChordSlowing = 1.25;  // shorter chords between samples, for the checker
constexpr int kMaxChordSlowings = 4;    // per segment, then its blends are halved all at once

[[noreturn]] void fail(const char* path, std::string message) {
  throw InputError({InputIssue{path, std::move(message)}});
}

double dot(const Vec& a, const Vec& b) {
  double d = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) d += a[j] * b[j];
  return d;
}

double norm(const Vec& a) {
  return std::sqrt(dot(a, a));
}

Vec minus(const Vec& a, const Vec& b) {
  Vec d(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) d[j] = a[j] - b[j];
  return d;
}

Vec scaled(const Vec& a, double k) {
  Vec d(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) d[j] = a[j] * k;
  return d;
}

// The path vector of a configuration: arm 0's joints, arm 1's, then the bar's x, y, theta.
Vec to_vec(const Config& c) {
  Vec v;
  v.reserve(c.arms[0].size() + c.arms[1].size() + 3);
  for (const auto& q : c.arms) v.insert(v.end(), q.begin(), q.end());
  v.push_back(c.object.x);
  v.push_back(c.object.y);
  v.push_back(c.object.theta);
  return v;
}

void from_vec(const Vec& v, Config& c) {
  std::size_t j = 0;
  for (auto& q : c.arms) {
    for (double& x : q) x = v[j++];
  }
  c.object = {v[j], v[j + 1], v[j + 2]};
}

// One piece of the blended path: a straight line from `a` to `b`, or an arc that leaves `a` along
// `d` and turns towards `n` (unit, perpendicular to d) with radius r.
struct Piece {
  bool arc = false;
  double s0 = 0.0;      // arc length at its start
  double length = 0.0;  // its arc length
  Vec a, b;             // line: ends; arc: a is its start
  Vec d;                // unit direction (line), tangent at the start (arc)
  Vec n;                // arc: unit normal towards the centre
  double radius = 0.0;
  bool stop_after = false;  // ds/dt = 0 where it ends
};

struct Path {
  std::vector<Piece> pieces;
  double length = 0.0;
  // each interior corner: the plan's waypoint index and where the path passes it (the arc's middle)
  std::vector<std::size_t> corner_waypoint;
  std::vector<double> corner_s;
  // whether its arc is as long as the deviation allows (so that halving it narrows the arc)
  std::vector<char> corner_arc;
};

// q(s), q'(s), q''(s) on one piece, s measured from the piece's start.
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

// The waypoints' polyline with each interior corner blended by a circular arc (Kunz and Stilman
// 2012) that leaves it by at most deviation[i] at waypoint i, repeated waypoints dropped.
Path build_path(const std::vector<Vec>& waypoints, const std::vector<double>& deviation) {
  std::vector<Vec> pts;
  std::vector<std::size_t> index;  // each kept point's waypoint
  for (std::size_t w = 0; w < waypoints.size(); ++w) {
    if (!pts.empty() && !(norm(minus(waypoints[w], pts.back())) > 0.0)) continue;
    pts.push_back(waypoints[w]);
    index.push_back(w);
  }
  Path path;
  if (pts.size() < 2) return path;
  const std::size_t m = pts.size() - 1;  // number of lines of the polyline
  std::vector<Vec> dir(m);
  std::vector<double> len(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Vec d = minus(pts[i + 1], pts[i]);
    len[i] = norm(d);
    dir[i] = scaled(d, 1.0 / len[i]);
  }
  // corner i (1..m-1): its blend length, the arc's radius and normal, or a stop
  struct Corner {
    double l = 0.0;
    double angle = 0.0;
    double radius = 0.0;
    Vec n;
    bool stop = false;
    bool by_deviation = false;  // its length is the deviation's, not half a line's
  };
  std::vector<Corner> corners(m + 1);
  for (std::size_t i = 1; i < m; ++i) {
    Corner& c = corners[i];
    const Vec& d0 = dir[i - 1];
    const Vec& d1 = dir[i];
    const double cos_a = std::clamp(dot(d0, d1), -1.0, 1.0);
    // the normal of d0 in the corner's plane, towards d1; its length is sin(a), so that atan2
    // gives small angles to full precision (acos would not)
    Vec n = minus(d1, scaled(d0, cos_a));
    const double nn = norm(n);
    const double a = dm::atan2(nn, cos_a);
    if (a < kCollinearRad) continue;  // straight on, no arc
    const double deviation_i = deviation[index[i]];
    if (deviation_i <= 0.0 || a > kPi - kReversalRad) {
      c.stop = true;
      continue;
    }
    double s2 = 0.0;
    double c2 = 0.0;
    dm::sincos(0.5 * a, s2, c2);
    double s4 = 0.0;
    double c4 = 0.0;
    dm::sincos(0.25 * a, s4, c4);
    const double one_minus_cos_half = 2.0 * s4 * s4;
    const double by_deviation = deviation_i * s2 / one_minus_cos_half;
    c.l = std::min({0.5 * len[i - 1], 0.5 * len[i], by_deviation});
    c.by_deviation = c.l == by_deviation;
    c.radius = c.l * c2 / s2;
    if (!(c.l > 0.0) || !(c.radius > 0.0) || !(nn > 0.0)) {
      c.stop = true;
      c.l = 0.0;
      continue;
    }
    c.n = scaled(n, 1.0 / nn);
    c.angle = a;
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
    line.length = len[i] - l0 - l1;
    line.stop_after = corners[i + 1].stop;
    if (line.length > 0.0) {
      s += line.length;
      path.pieces.push_back(std::move(line));
    } else if (!path.pieces.empty()) {
      path.pieces.back().stop_after = path.pieces.back().stop_after || corners[i + 1].stop;
    }
    if (i + 1 < m) {
      path.corner_waypoint.push_back(index[i + 1]);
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

// The joints' limits along the path vector (the bar's three coordinates are free).
struct Limits {
  Vec velocity;      // f * max_velocity, per path coordinate that is a joint
  Vec acceleration;  // f * max_acceleration
};

Limits path_limits(const Scene& scene, double fraction) {
  Limits lim;
  for (const Arm& arm : scene.arms) {
    for (std::size_t j = 0; j < arm.links.size(); ++j) {
      lim.velocity.push_back(fraction * arm.max_velocity[j]);
      lim.acceleration.push_back(fraction * arm.max_acceleration[j]);
    }
  }
  return lim;
}

// The largest x = (ds/dt)^2 at which the joints keep their limits with q' and q'' given: the
// velocity limits |q_j'| sqrt(x) <= v_j, and the acceleration limits |q_j' u + q_j'' x| <= a_j,
// which leave some u only while every pair of the joints' u intervals overlaps.
double x_limit(const Limits& lim, const Vec& dq, const Vec& ddq) {
  double x = kSpeedCap * kSpeedCap;
  const std::size_t nj = lim.velocity.size();
  for (std::size_t j = 0; j < nj; ++j) {
    const double g = std::abs(dq[j]);
    if (g > kTinySlope) {
      const double v = lim.velocity[j] / g;
      x = std::min(x, v * v);
    } else if (ddq[j] != 0.0) {
      x = std::min(x, lim.acceleration[j] / std::abs(ddq[j]));
    }
  }
  for (std::size_t j = 0; j < nj; ++j) {
    if (!(std::abs(dq[j]) > kTinySlope)) continue;
    const double bj = ddq[j] / dq[j];
    const double aj = lim.acceleration[j] / std::abs(dq[j]);
    for (std::size_t k = j + 1; k < nj; ++k) {
      if (!(std::abs(dq[k]) > kTinySlope)) continue;
      const double bk = ddq[k] / dq[k];
      const double ak = lim.acceleration[k] / std::abs(dq[k]);
      if (bj != bk) x = std::min(x, (aj + ak) / std::abs(bj - bk));
    }
  }
  return x;
}

// The interval of u = d2s/dt2 that keeps every joint's acceleration at speed x.
std::pair<double, double> u_range(const Limits& lim, const Vec& dq, const Vec& ddq, double x) {
  double lo = -kAccelCap;
  double hi = kAccelCap;
  for (std::size_t j = 0; j < lim.velocity.size(); ++j) {
    if (!(std::abs(dq[j]) > kTinySlope)) continue;
    const double b1 = (lim.acceleration[j] - ddq[j] * x) / dq[j];
    const double b2 = (-lim.acceleration[j] - ddq[j] * x) / dq[j];
    lo = std::max(lo, std::min(b1, b2));
    hi = std::min(hi, std::max(b1, b2));
  }
  return {lo, hi};
}

// The time law along a path: x = (ds/dt)^2 on a grid of s, constant u on each interval.
struct Profile {
  std::vector<double> s;  // grid, s[0] = 0, s.back() = length
  std::vector<double> x;
  std::vector<double> t;   // time at each grid point, from 0
  std::vector<int> piece;  // the piece of interval i (s[i] to s[i+1])
  // the grid points where the path stops (its ends and its stop corners), in order: each stretch
  // between two of them is sampled in whole samples, so that a sample falls on every stop
  std::vector<std::size_t> stops;
  double duration = 0.0;
};

Profile time_law(const Path& path, const Limits& lim) {
  Profile pr;
  if (path.pieces.empty()) {
    pr.s = {0.0};
    pr.x = {0.0};
    pr.t = {0.0};
    pr.stops = {0};
    return pr;
  }
  // the grid: every piece cut in equal intervals, fine enough along s and around arcs
  const double ds_target = path.length / kIntervalsPerSegment;
  std::vector<char> stop_at;  // per grid point
  pr.s.push_back(0.0);
  stop_at.push_back(1);
  for (std::size_t p = 0; p < path.pieces.size(); ++p) {
    const Piece& pc = path.pieces[p];
    double count = std::ceil(pc.length / ds_target);
    if (pc.arc) count = std::max(count, std::ceil(pc.length / pc.radius / kArcStepRad));
    const int c = std::max(kMinIntervalsPerPiece, static_cast<int>(std::min(count, 1e6)));
    for (int k = 1; k <= c; ++k) {
      pr.s.push_back(k == c ? pc.s0 + pc.length : pc.s0 + pc.length * (static_cast<double>(k) / c));
      pr.piece.push_back(static_cast<int>(p));
      stop_at.push_back(k == c && (pc.stop_after || p + 1 == path.pieces.size()) ? 1 : 0);
    }
  }
  const std::size_t n_int = pr.piece.size();
  // q' and q'' at each interval's two ends, on its own piece
  std::vector<Vec> dq0(n_int), ddq0(n_int), dq1(n_int), ddq1(n_int);
  Vec q;
  for (std::size_t i = 0; i < n_int; ++i) {
    const Piece& pc = path.pieces[static_cast<std::size_t>(pr.piece[i])];
    evaluate(pc, pr.s[i] - pc.s0, q, dq0[i], ddq0[i]);
    evaluate(pc, pr.s[i + 1] - pc.s0, q, dq1[i], ddq1[i]);
  }
  // the velocity limit curve, from both sides of each grid point
  std::vector<double> xmax(n_int + 1, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n_int; ++i) {
    xmax[i] = std::min(xmax[i], x_limit(lim, dq0[i], ddq0[i]));
    xmax[i + 1] = std::min(xmax[i + 1], x_limit(lim, dq1[i], ddq1[i]));
  }
  for (std::size_t g = 0; g <= n_int; ++g) {
    if (!stop_at[g]) continue;
    xmax[g] = 0.0;
    pr.stops.push_back(g);
  }
  // forward: accelerate as hard as the limits allow
  pr.x.assign(n_int + 1, 0.0);
  for (std::size_t i = 0; i < n_int; ++i) {
    const double ds = pr.s[i + 1] - pr.s[i];
    double u = u_range(lim, dq0[i], ddq0[i], pr.x[i]).second;
    pr.x[i + 1] = std::clamp(pr.x[i] + 2.0 * u * ds, 0.0, xmax[i + 1]);
  }
  // backward: decelerate as hard as the limits allow into every stop; keep the lower
  for (std::size_t i = n_int; i-- > 0;) {
    const double ds = pr.s[i + 1] - pr.s[i];
    double u = u_range(lim, dq1[i], ddq1[i], pr.x[i + 1]).first;
    pr.x[i] = std::min(pr.x[i], std::max(0.0, pr.x[i + 1] - 2.0 * u * ds));
  }
  // time from the grid: dt = 2 ds / (sqrt(x_i) + sqrt(x_i+1))
  pr.t.assign(n_int + 1, 0.0);
  for (std::size_t i = 0; i < n_int; ++i) {
    const double ds = pr.s[i + 1] - pr.s[i];
    const double v = std::sqrt(pr.x[i]) + std::sqrt(pr.x[i + 1]);
    if (!(v > 0.0)) throw std::logic_error("time_plan: an interval of the grid has no speed");
    pr.t[i + 1] = pr.t[i] + 2.0 * ds / v;
  }
  pr.duration = pr.t.back();
  return pr;
}

// Solves the 4 x 4 system m w = r by Gaussian elimination with partial pivoting (plain loops, so
// that every build rounds alike). False when m is singular.
bool solve4(std::array<std::array<double, 4>, 4> m, std::array<double, 4> r,
            std::array<double, 4>& w) {
  for (std::size_t c = 0; c < 4; ++c) {
    std::size_t p = c;
    for (std::size_t i = c + 1; i < 4; ++i) {
      if (std::abs(m[i][c]) > std::abs(m[p][c])) p = i;
    }
    if (!(std::abs(m[p][c]) > 0.0)) return false;
    std::swap(m[p], m[c]);
    std::swap(r[p], r[c]);
    for (std::size_t i = c + 1; i < 4; ++i) {
      const double f = m[i][c] / m[c][c];
      for (std::size_t k = c; k < 4; ++k) m[i][k] -= f * m[c][k];
      r[i] -= f * r[c];
    }
  }
  for (std::size_t c = 4; c-- > 0;) {
    double v = r[c];
    for (std::size_t k = c + 1; k < 4; ++k) v -= m[c][k] * w[k];
    w[c] = v / m[c][c];
  }
  return true;
}

// The first joint of c beyond its stop, as {arm, joint}, or {-1, -1}.
std::pair<int, int> joint_beyond_limit(const Scene& scene, const Config& c) {
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    for (std::size_t j = 0; j < arm.limits.size() && j < c.arms[i].size(); ++j) {
      const JointLimit& l = arm.limits[j];
      if (l.limited && !(l.lo <= c.arms[i][j] && c.arms[i][j] <= l.hi)) {
        return {static_cast<int>(i), static_cast<int>(j)};
      }
    }
  }
  return {-1, -1};
}

using Frozen = std::array<std::array<bool, kMaxLinks>, 2>;

// The closure's residual (each effector minus its grasp point) and its Jacobian: per arm the
// joints' columns (zero for a frozen joint), and for the bar (x, y, theta) the columns -1, -1 and
// -dg/dtheta.
struct ChainJacobian {
  std::array<double, 4> f{};
  std::array<std::array<double, kMaxLinks>, 2> jx{};
  std::array<std::array<double, kMaxLinks>, 2> jy{};
  std::array<Vec2, 2> dg_dtheta{};
  double worst = 0.0;  // the larger effector's distance to its grasp point
};

ChainJacobian chain_jacobian(const Scene& scene, const Config& c, std::array<int, 2> pairing,
                             const Frozen& frozen) {
  ChainJacobian j;
  const Bar& bar = scene.object;
  double st = 0.0;
  double ct = 0.0;
  dm::sincos(c.object.theta, st, ct);
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    const ArmPoints pts = forward_kinematics(arm, c.arms[i]);
    const int g = pairing[i];
    const Vec2 e = pts.effector() - grasp_point(bar, c.object, g, st, ct);
    j.f[2 * i] = e.x();
    j.f[2 * i + 1] = e.y();
    j.worst = std::max(j.worst, e.norm());
    const Vec2& gp = bar.grasp_points[static_cast<std::size_t>(g)];
    j.dg_dtheta[i] = Vec2{-st * gp.x() - ct * gp.y(), ct * gp.x() - st * gp.y()};
    // d effector / d q_m = sum over links k >= m of l_k (-sin phi_k, cos phi_k)
    double phi = 0.0;
    const std::size_t n = arm.links.size();
    for (std::size_t k = 0; k < n; ++k) {
      phi += c.arms[i][k];
      double s = 0.0;
      double co = 0.0;
      dm::sincos(phi, s, co);
      j.jx[i][k] = -arm.links[k] * s;
      j.jy[i][k] = arm.links[k] * co;
    }
    for (std::size_t k = n - 1; k-- > 0;) {
      j.jx[i][k] += j.jx[i][k + 1];
      j.jy[i][k] += j.jy[i][k + 1];
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (frozen[i][k]) j.jx[i][k] = j.jy[i][k] = 0.0;
    }
  }
  return j;
}

// J J^T; the arms' rows meet only through the bar's columns.
std::array<std::array<double, 4>, 4> chain_gram(const Scene& scene, const ChainJacobian& j,
                                                bool bar_free) {
  std::array<std::array<double, 4>, 4> m{};
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t k = 0; k < scene.arms[i].links.size(); ++k) {
      const double a[2] = {j.jx[i][k], j.jy[i][k]};
      for (std::size_t r = 0; r < 2; ++r) {
        for (std::size_t q = 0; q < 2; ++q) m[2 * i + r][2 * i + q] += a[r] * a[q];
      }
    }
  }
  for (std::size_t i = 0; i < 2 && bar_free; ++i) {
    for (std::size_t h = 0; h < 2; ++h) {
      const double bi[3][2] = {
          {-1.0, 0.0}, {0.0, -1.0}, {-j.dg_dtheta[i].x(), -j.dg_dtheta[i].y()}};
      const double bh[3][2] = {
          {-1.0, 0.0}, {0.0, -1.0}, {-j.dg_dtheta[h].x(), -j.dg_dtheta[h].y()}};
      for (std::size_t v = 0; v < 3; ++v) {
        for (std::size_t r = 0; r < 2; ++r) {
          for (std::size_t q = 0; q < 2; ++q) m[2 * i + r][2 * h + q] += bi[v][r] * bh[v][q];
        }
      }
    }
  }
  return m;
}

// J^T w added to the path vector d (arm 0's joints, arm 1's, the bar's x, y, theta), times k.
void add_jacobian_transpose(const Scene& scene, const ChainJacobian& j,
                            const std::array<double, 4>& w, bool bar_free, double k, Vec& d) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t m = 0; m < scene.arms[i].links.size(); ++m, ++at) {
      d[at] += k * (j.jx[i][m] * w[2 * i] + j.jy[i][m] * w[2 * i + 1]);
    }
  }
  if (!bar_free) return;
  double bx = 0.0;
  double by = 0.0;
  double bt = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    bx -= w[2 * i];
    by -= w[2 * i + 1];
    bt -= j.dg_dtheta[i].x() * w[2 * i] + j.dg_dtheta[i].y() * w[2 * i + 1];
  }
  d[at] += k * bx;
  d[at + 1] += k * by;
  d[at + 2] += k * bt;
}

// The closed chain onto its grasp points with the joints in `frozen` held: min-norm Gauss-Newton
// over the other joints of both arms and, when bar_free, the bar's pose together (4 equations),
// for when a joint stop leaves an arm too few joints of its own (a 2-link arm has none to spare).
bool project_chain(const Scene& scene, Config& c, std::array<int, 2> pairing, const Frozen& frozen,
                   bool bar_free, double tol) {
  Vec d;
  for (int step = 0; step <= kProjectionSteps; ++step) {
    const ChainJacobian j = chain_jacobian(scene, c, pairing, frozen);
    if (j.worst <= tol) return true;
    if (step == kProjectionSteps) break;
    std::array<double, 4> w{};
    if (!solve4(chain_gram(scene, j, bar_free), j.f, w)) return false;
    // the step -J^T (J J^T)^-1 f
    d.assign(to_vec(c).size(), 0.0);
    add_jacobian_transpose(scene, j, w, bar_free, -1.0, d);
    double largest = 0.0;
    for (double v : d) largest = std::max(largest, std::abs(v));
    if (!(largest <= kMaxProjectionStepRad)) return false;
    Vec q = to_vec(c);
    for (std::size_t k = 0; k < q.size(); ++k) q[k] += d[k];
    from_vec(q, c);
  }
  return false;
}

// The path's velocity v (path vector) made tangent to the closure at c: the frozen joints still,
// then v - J^T (J J^T)^-1 J v, which is how the re-projection carries the path's motion.
void project_velocity(const Scene& scene, const Config& c, std::array<int, 2> pairing,
                      const Frozen& frozen, Vec& v) {
  const ChainJacobian j = chain_jacobian(scene, c, pairing, frozen);
  std::size_t at = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t m = 0; m < scene.arms[i].links.size(); ++m, ++at) {
      if (frozen[i][m]) v[at] = 0.0;
    }
  }
  // J v
  std::array<double, 4> r{};
  at = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t m = 0; m < scene.arms[i].links.size(); ++m, ++at) {
      r[2 * i] += j.jx[i][m] * v[at];
      r[2 * i + 1] += j.jy[i][m] * v[at];
    }
  }
  for (std::size_t i = 0; i < 2; ++i) {
    r[2 * i] -= v[at] + j.dg_dtheta[i].x() * v[at + 2];
    r[2 * i + 1] -= v[at + 1] + j.dg_dtheta[i].y() * v[at + 2];
  }
  std::array<double, 4> w{};
  if (!solve4(chain_gram(scene, j, true), r, w)) return;
  add_jacobian_transpose(scene, j, w, true, -1.0, v);
}

// Both arms of c onto their grasp points. A joint the correction pushes past its stop is held on
// it, the other joints making up for it (the closure's exact solution may lie a hair beyond a stop
// that the plan touches).
bool project_with(const Scene& scene, Config& c, std::array<int, 2> pairing, bool bar_free,
                  Frozen& frozen) {
  const double tol = kProjectionTolFraction * scene.diagonal();
  frozen = {};
  if (!project_chain(scene, c, pairing, frozen, bar_free, tol)) return false;
  for (int round = 0; round < 2 * kMaxLinks; ++round) {
    const auto [arm, joint] = joint_beyond_limit(scene, c);
    if (arm < 0) return true;
    const auto i = static_cast<std::size_t>(arm);
    const auto j = static_cast<std::size_t>(joint);
    const JointLimit& l = scene.arms[i].limits[j];
    c.arms[i][j] = c.arms[i][j] < l.lo ? l.lo : l.hi;
    frozen[i][j] = true;
    if (!project_chain(scene, c, pairing, frozen, bar_free, tol)) return false;
  }
  return false;
}

// A transfer sample: the whole closed chain, bar included, so that the correction is smooth along
// the path even where a blend has left a stretched arm short of its grasp point. A boundary (a
// plan's waypoint, which a transit shares): the bar held first, so that the transit keeps it.
bool project_config(const Scene& scene, Config& c, std::array<int, 2> pairing, Frozen& frozen,
                    bool hold_bar_first = false) {
  const Config start = c;
  if (hold_bar_first && project_with(scene, c, pairing, false, frozen)) return true;
  c = start;
  return project_with(scene, c, pairing, true, frozen);
}

std::array<bool, 2> grip_of(const PlanSegment& seg) {
  switch (seg.kind) {
    case SegmentKind::Transfer:
      return {true, true};
    case SegmentKind::OneArmTransit:
      return {seg.arm != 0, seg.arm != 1};
    case SegmentKind::TwoArmTransit:
      break;
  }
  return {false, false};
}

// The finite-difference ratios of samples [first, last] of `v`: velocity from each pair inside,
// acceleration at each sample with both neighbours inside.
LimitUse measure_range(const Scene& scene, const std::vector<TrajectorySample>& v, double rate,
                       std::size_t first, std::size_t last) {
  LimitUse use;
  double best = 0.0;
  auto note = [&](double ratio, bool velocity, int arm, int joint, std::size_t k) {
    double& slot = velocity ? use.velocity : use.acceleration;
    slot = std::max(slot, ratio);
    if (ratio > best) {
      best = ratio;
      use.arm = arm;
      use.joint = joint;
      use.sample = static_cast<long>(k);
    }
  };
  for (int i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[static_cast<std::size_t>(i)];
    for (std::size_t j = 0; j < arm.links.size(); ++j) {
      const double vmax = arm.max_velocity[j];
      const double amax = arm.max_acceleration[j];
      for (std::size_t k = first; k < last; ++k) {
        const double q0 = v[k].config.arms[static_cast<std::size_t>(i)][j];
        const double q1 = v[k + 1].config.arms[static_cast<std::size_t>(i)][j];
        note(std::abs(q1 - q0) * rate / vmax, true, i, static_cast<int>(j), k);
        if (k > first) {
          const double qm = v[k - 1].config.arms[static_cast<std::size_t>(i)][j];
          note(std::abs(q1 - 2.0 * q0 + qm) * rate * rate / amax, false, i, static_cast<int>(j), k);
        }
      }
    }
  }
  return use;
}

// The acceleration ratio at sample k from its two neighbours, the largest over the joints.
double acceleration_ratio_at(const Scene& scene, const std::vector<TrajectorySample>& v,
                             double rate, std::size_t k) {
  double r = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < scene.arms[i].links.size(); ++j) {
      const double d =
          v[k + 1].config.arms[i][j] - 2.0 * v[k].config.arms[i][j] + v[k - 1].config.arms[i][j];
      r = std::max(r, std::abs(d) * rate * rate / scene.arms[i].max_acceleration[j]);
    }
  }
  return r;
}

// One segment as timed: its samples from its first to its last (both included).
struct SegmentTiming {
  std::vector<double> deviation;             // per waypoint of the plan's segment (its corners')
  std::vector<std::size_t> corner_waypoint;  // the last path's corners, as Path has them
  std::vector<double> corner_s;
  std::vector<char> corner_arc;
  std::vector<double> sample_s;  // each sample's s along the last path
  double failed_s = 0.0;         // where the last re-projection failed
  int local_relaxations = 0;
  int chord_slowings = 0;
  double chord_factor = 1.0;  // the slowing the checker's chords asked for
  double sigma = 1.0;         // the slowing asked for
  double scale = 1.0;         // the slowing applied (>= sigma, whole samples)
  bool dirty = true;
  bool certified = false;  // its samples alone pass the checker
  std::vector<TrajectorySample> samples;
};

struct Run {
  const Scene& scene;
  const Plan& plan;
  const TrajectorySettings& settings;
  Limits limits;
  std::vector<Config> boundary;  // segment s runs from boundary[s] to boundary[s + 1]
  std::vector<SegmentTiming> timing;
};

std::string segment_name(const Plan& plan, std::size_t s) {
  return "segment " + std::to_string(s) + " (" + to_string(plan.segments[s].kind) + ")";
}

// Samples segment s's time law at the rate, slowed by timing.sigma: each stretch between two
// stops lasts whole samples. False when a transfer sample cannot be re-projected.
bool sample_segment(Run& run, std::size_t s, const Path& path, const Profile& pr,
                    long samples_before) {
  const PlanSegment& seg = run.plan.segments[s];
  SegmentTiming& tm = run.timing[s];
  const double rate = run.settings.rate_hz;
  // the samples of each stretch, and the slowing that its whole samples give
  const std::size_t runs = pr.stops.size() - 1;
  std::vector<long> counts(runs);
  std::vector<double> scales(runs);
  double wanted = 0.0;
  long k_count = 0;
  for (std::size_t r = 0; r < runs; ++r) {
    const double length = pr.t[pr.stops[r + 1]] - pr.t[pr.stops[r]];
    const double w = length * tm.sigma * rate;
    wanted += w;
    counts[r] = std::max(1L, static_cast<long>(std::ceil(std::min(w, 1e15))));
    scales[r] = static_cast<double>(counts[r]) / (rate * length);
    k_count += counts[r];
  }
  const double budget = static_cast<double>(run.settings.max_samples - samples_before);
  if (!(wanted <= budget) || !(static_cast<double>(k_count) <= budget)) {
    fail("trajectory", segment_name(run.plan, s) + " needs " + number_text(std::max(wanted, 1.0)) +
                           " samples, more than the " + std::to_string(run.settings.max_samples) +
                           " allowed (max_samples) in all");
  }
  if (runs == 0) k_count = 1;  // nothing moves: the segment still lasts one sample
  tm.scale = pr.duration > 0.0 ? static_cast<double>(k_count) / (rate * pr.duration) : 1.0;
  const Config& first = run.boundary[s];
  const Config& last = run.boundary[s + 1];
  // in a transit, the boundaries' re-projection (if any) is spread linearly along the path
  const Vec start_shift = minus(to_vec(first), to_vec(seg.waypoints.front()));
  const Vec end_shift = minus(to_vec(last), to_vec(seg.waypoints.back()));
  const std::array<bool, 2> grip = grip_of(seg);

  tm.samples.assign(static_cast<std::size_t>(k_count) + 1, TrajectorySample{});
  for (TrajectorySample& out : tm.samples) {
    out.holding = grip;
    for (std::size_t i = 0; i < 2; ++i) {
      out.velocity[i].assign(run.scene.arms[i].links.size(), 0.0);
      out.acceleration[i].assign(run.scene.arms[i].links.size(), 0.0);
    }
  }
  tm.samples.front().config = first;  // at rest on the boundaries
  tm.samples.back().config = last;
  tm.sample_s.assign(tm.samples.size(), 0.0);
  tm.sample_s.back() = path.length;
  Vec q;
  Vec dq;
  Vec ddq;
  Vec velocity(to_vec(first).size(), 0.0);
  std::size_t interval = 0;
  long at = 0;  // the stretch's first sample in the segment
  for (std::size_t r = 0; r < runs; ++r) {
    const double t0 = pr.t[pr.stops[r]];
    const double length = pr.t[pr.stops[r + 1]] - t0;
    const long count = counts[r];
    const double inv = 1.0 / scales[r];
    for (long k = 1; k <= count && at + k < k_count; ++k) {
      TrajectorySample& out = tm.samples[static_cast<std::size_t>(at + k)];
      // the profile's time, its interval, then s, ds/dt and d2s/dt2 under constant u; a stop
      // corner is reached exactly
      const bool stop = k == count;
      const double t = stop ? pr.t[pr.stops[r + 1]]
                            : t0 + length * (static_cast<double>(k) / static_cast<double>(count));
      while (interval + 2 < pr.t.size() && pr.t[interval + 1] <= t) ++interval;
      if (stop) interval = pr.stops[r + 1] - 1;
      const double ds = pr.s[interval + 1] - pr.s[interval];
      const double u = (pr.x[interval + 1] - pr.x[interval]) / (2.0 * ds);
      const double tau = t - pr.t[interval];
      const double v0 = std::sqrt(pr.x[interval]);
      const double sv = stop ? pr.s[interval + 1]
                             : std::clamp(pr.s[interval] + v0 * tau + 0.5 * u * tau * tau,
                                          pr.s[interval], pr.s[interval + 1]);
      const double sdot = stop ? 0.0 : std::max(0.0, v0 + u * tau);
      const Piece& pc = path.pieces[static_cast<std::size_t>(pr.piece[interval])];
      evaluate(pc, sv - pc.s0, q, dq, ddq);
      tm.sample_s[static_cast<std::size_t>(at + k)] = sv;
      if (seg.kind != SegmentKind::Transfer) {
        const double f = path.length > 0.0 ? sv / path.length : 0.0;
        for (std::size_t j = 0; j + 3 < q.size(); ++j) {
          q[j] += std::lerp(start_shift[j], end_shift[j], f);
        }
      }
      out.config = first;  // for the vectors' sizes
      from_vec(q, out.config);
      // what stays still stays exactly as in the plan
      if (seg.kind != SegmentKind::Transfer) out.config.object = first.object;
      if (seg.kind == SegmentKind::OneArmTransit) {
        const std::size_t holder = seg.arm == 0 ? 1 : 0;
        out.config.arms[holder] = first.arms[holder];
      }
      Frozen frozen{};
      if (seg.kind == SegmentKind::Transfer &&
          !project_config(run.scene, out.config, seg.pairing, frozen)) {
        tm.failed_s = sv;
        return false;
      }
      if (stop) continue;  // at rest
      // velocities of the path, slowed by the stretch's scale, and in a transfer made tangent to
      // the closure as the re-projection moves; accelerations of the path
      for (std::size_t j = 0; j < q.size(); ++j) velocity[j] = dq[j] * sdot * inv;
      if (seg.kind == SegmentKind::Transfer) {
        project_velocity(run.scene, out.config, seg.pairing, frozen, velocity);
      }
      std::size_t j = 0;
      for (std::size_t i = 0; i < 2; ++i) {
        const bool still = seg.kind == SegmentKind::OneArmTransit && static_cast<int>(i) != seg.arm;
        for (std::size_t m = 0; m < run.scene.arms[i].links.size(); ++m, ++j) {
          if (still) continue;
          out.velocity[i][m] = velocity[j];
          out.acceleration[i][m] = (dq[j] * u + ddq[j] * sdot * sdot) * inv * inv;
        }
      }
    }
    at += count;
  }
  return true;
}

std::vector<Vec> waypoint_vectors(const PlanSegment& seg) {
  std::vector<Vec> w;
  w.reserve(seg.waypoints.size());
  for (const Config& c : seg.waypoints) w.push_back(to_vec(c));
  return w;
}

double halved(double deviation, double initial) {
  const double h = 0.5 * deviation;
  return h < initial * kDeviationFloorFraction ? 0.0 : h;
}

// Halves the blends near each place of `at` along segment s's path (the nearest corners), or,
// once that has been done kMaxLocalRelaxations times, every blend of the segment. Where no blend
// is left near a place, the objection is to the straight chords the checker draws between two
// samples: with `may_slow` the segment is then slowed, which shortens them, a few times at most.
// Without that, a place with nothing to narrow halves every blend. False when nothing changed.
bool relax_blends(Run& run, std::size_t s, const std::vector<double>& at, bool may_slow) {
  SegmentTiming& tm = run.timing[s];
  const double initial = run.settings.blend_deviation;
  const std::size_t corners = tm.corner_s.size();
  bool changed = false;
  bool stuck = corners == 0;  // a place with no blend near it
  if (corners > 0 && tm.local_relaxations < kMaxLocalRelaxations) {
    std::vector<char> near(corners, 0);
    for (double s_at : at) {
      // corner_s is increasing: the two corners on either side of s_at
      const auto it = std::lower_bound(tm.corner_s.begin(), tm.corner_s.end(), s_at);
      const auto c = static_cast<std::size_t>(it - tm.corner_s.begin());
      bool blended = false;  // whether halving a deviation here changes the path
      for (std::size_t k = c >= 2 ? c - 2 : 0; k <= c + 1 && k < corners; ++k) {
        near[k] = 1;
        blended = blended || (tm.corner_arc[k] && tm.deviation[tm.corner_waypoint[k]] > 0.0);
      }
      stuck = stuck || !blended;
    }
    for (std::size_t c = 0; c < corners; ++c) {
      if (!near[c]) continue;
      double& d = tm.deviation[tm.corner_waypoint[c]];
      if (d > 0.0) changed = true;
      d = halved(d, initial);
    }
    ++tm.local_relaxations;
  }
  const bool slow = may_slow && stuck && tm.chord_slowings < kMaxChordSlowings;
  if (slow) {
    ++tm.chord_slowings;
    tm.chord_factor *= kChordSlowing;
  }
  if (!changed && !slow) {
    for (std::size_t w = 1; w + 1 < tm.deviation.size(); ++w) {  // the ends are no corners
      double& d = tm.deviation[w];
      if (d > 0.0) changed = true;
      d = halved(d, initial);
    }
  }
  tm.sigma = tm.chord_factor;
  tm.dirty = true;
  return changed || slow;
}

// Where along segment s's path the violation is.
double violation_s(const SegmentTiming& tm, const Violation& v) {
  if (v.waypoint < 0 || tm.sample_s.empty()) return 0.0;
  const std::vector<double>& ss = tm.sample_s;
  const auto w = std::min(static_cast<std::size_t>(v.waypoint), ss.size() - 1);
  return w + 1 < ss.size() ? std::lerp(ss[w], ss[w + 1], v.t) : ss[w];
}

// A violation of the samples read as a plan: its waypoints are the segment's samples.
std::string violation_text(const Violation& v) {
  return "rule '" + v.rule + "' at segment " + std::to_string(v.segment) + ", its sample " +
         std::to_string(v.waypoint) + ": " + v.message;
}

// The checker's violations of segment s's samples alone, read as a plan of that one segment (so
// that the rules of the start and the goal do not apply): every stretch, to relax them at once.
std::vector<Violation> segment_violations(const Run& run, std::size_t s) {
  Plan one = run.plan;
  one.segments.clear();
  const PlanSegment& src = run.plan.segments[s];
  PlanSegment seg{src.kind, src.pairing, src.arm, {}};
  for (const TrajectorySample& sample : run.timing[s].samples)
    seg.waypoints.push_back(sample.config);
  one.segments.push_back(std::move(seg));
  CheckSettings settings;
  settings.max_violations = 1000;
  std::vector<Violation> out;
  for (Violation& v : check_plan(run.scene, one, settings).violations) {
    if (v.rule == "start" || v.rule == "goal") continue;
    v.segment = static_cast<int>(s);
    // the checker saw a plan of one segment; name it as the trajectory's
    const std::string alone = "segment 0 (";
    if (v.message.compare(0, alone.size(), alone) == 0) {
      v.message = "segment " + std::to_string(s) + " (" + v.message.substr(alone.size());
    }
    out.push_back(std::move(v));
  }
  return out;
}

// Times segment s: blends, time law, sampling, then slowing until the samples keep the limits.
// Slowing cannot mend a jump (a re-projection that changes branch at a tight blend): when a few
// slowings have not sufficed, the blends near the worst sample are narrowed instead.
void time_segment(Run& run, std::size_t s, long samples_before) {
  SegmentTiming& tm = run.timing[s];
  const std::vector<Vec> waypoints = waypoint_vectors(run.plan.segments[s]);
  for (;;) {
    const Path path = build_path(waypoints, tm.deviation);
    tm.corner_waypoint = path.corner_waypoint;
    tm.corner_s = path.corner_s;
    tm.corner_arc = path.corner_arc;
    const Profile pr = time_law(path, run.limits);
    for (int attempt = 0;; ++attempt) {
      if (!sample_segment(run, s, path, pr, samples_before)) {
        if (!relax_blends(run, s, {tm.failed_s}, false)) {
          fail("trajectory", segment_name(run.plan, s) +
                                 ": a sample of the plan's own motion cannot be re-projected "
                                 "onto the grasp points");
        }
        break;
      }
      const LimitUse use =
          measure_range(run.scene, tm.samples, run.settings.rate_hz, 0, tm.samples.size() - 1);
      const double need = std::max(use.velocity, std::sqrt(use.acceleration));
      if (need <= 1.0) {
        tm.dirty = false;
        return;
      }
      if (attempt >= kSlowingsBeforeNarrowing &&
          relax_blends(run, s, {tm.sample_s[static_cast<std::size_t>(use.sample)]}, false)) {
        break;
      }
      if (attempt >= kMaxRescales) {
        fail("trajectory", segment_name(run.plan, s) + " still exceeds the joint limits after " +
                               std::to_string(kMaxRescales) + " slowings (by " + number_text(need) +
                               " at sample " + std::to_string(use.sample) + ")");
      }
      tm.sigma = tm.scale * need * kRescaleMargin;
    }
  }
}

void check_settings(const TrajectorySettings& s) {
  if (!(s.rate_hz >= 1.0 && s.rate_hz <= 10000.0)) {
    fail("settings", "rate_hz is " + number_text(s.rate_hz) + "; it must be from 1 to 10000");
  }
  if (!(s.blend_deviation >= 0.0 && s.blend_deviation <= 1.0)) {
    fail("settings",
         "blend_deviation is " + number_text(s.blend_deviation) + "; it must be from 0 to 1");
  }
  if (!(s.limit_fraction > 0.0 && s.limit_fraction <= 1.0)) {
    fail("settings", "limit_fraction is " + number_text(s.limit_fraction) +
                         "; it must be more than 0 and at most 1");
  }
  if (s.max_samples < 2) {
    fail("settings", "max_samples is " + std::to_string(s.max_samples) + "; it must be at least 2");
  }
}

// A plan that is not solved, or that the checker rejects (its first violation named), has no
// trajectory.
void check_source(const Scene& scene, const Plan& plan) {
  if (plan.status != PlanStatus::Solved) {
    std::string rule = "must be solved to be timed (got ";
    rule += to_string(plan.status);
    if (!plan.message.empty()) rule += ": " + plan.message;
    fail("plan.status", rule + ")");
  }
  CheckSettings settings;
  settings.max_violations = 1;
  const CheckReport report = check_plan(scene, plan, settings);
  if (!report.valid) {
    std::string rule = "rejected by the path checker";
    if (!report.violations.empty()) {
      const Violation& v = report.violations.front();
      rule += " at " + violation_place(v, "the plan") + ": " + v.rule + ": " + v.message;
    }
    fail("plan", rule);
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    const std::size_t n = arm.links.size();
    bool ok = arm.max_velocity.size() == n && arm.max_acceleration.size() == n;
    for (std::size_t j = 0; ok && j < n; ++j) {
      ok = arm.max_velocity[j] > 0.0 && std::isfinite(arm.max_velocity[j]) &&
           arm.max_acceleration[j] > 0.0 && std::isfinite(arm.max_acceleration[j]);
    }
    if (!ok) {
      fail("plan", "the scene's arm " + std::to_string(i + 1) +
                       " lacks a positive, finite max_velocity and max_acceleration per joint");
    }
  }
}

// Each boundary between segments, re-projected when a transfer meets it, so that both segments
// share it exactly.
std::vector<Config> boundaries(const Scene& scene, const Plan& plan) {
  const std::size_t n = plan.segments.size();
  std::vector<Config> b(n + 1);
  for (std::size_t s = 0; s <= n; ++s) {
    b[s] = s < n ? plan.segments[s].waypoints.front() : plan.segments[n - 1].waypoints.back();
    const PlanSegment* transfer = nullptr;
    if (s > 0 && plan.segments[s - 1].kind == SegmentKind::Transfer) {
      transfer = &plan.segments[s - 1];
    } else if (s < n && plan.segments[s].kind == SegmentKind::Transfer) {
      transfer = &plan.segments[s];
    }
    Frozen frozen{};
    if (transfer != nullptr && !project_config(scene, b[s], transfer->pairing, frozen, true)) {
      fail("trajectory", "the plan's waypoint at the start of segment " + std::to_string(s) +
                             " cannot be re-projected onto its grasp points");
    }
  }
  return b;
}

Trajectory assemble(const Run& run) {
  Trajectory tr;
  tr.scene = run.scene.name;
  tr.rate_hz = run.settings.rate_hz;
  const double rate = run.settings.rate_hz;
  for (std::size_t s = 0; s < run.timing.size(); ++s) {
    const SegmentTiming& tm = run.timing[s];
    const PlanSegment& seg = run.plan.segments[s];
    TrajectorySegment out;
    out.kind = seg.kind;
    out.pairing = seg.pairing;
    out.arm = seg.arm;
    out.first_sample = tr.samples.empty() ? 0 : static_cast<long>(tr.samples.size()) - 1;
    // consecutive segments share their boundary sample: it takes the grip of the later one
    const std::size_t skip = tr.samples.empty() ? 0 : 1;
    if (skip == 1) tr.samples.back().holding = tm.samples.front().holding;
    tr.samples.insert(tr.samples.end(), tm.samples.begin() + static_cast<long>(skip),
                      tm.samples.end());
    out.last_sample = static_cast<long>(tr.samples.size()) - 1;
    out.start_time = static_cast<double>(out.first_sample) / rate;
    out.end_time = static_cast<double>(out.last_sample) / rate;
    // the largest deviation of its corners (the setting's when it has none)
    out.blend_deviation = seg.waypoints.size() > 2
                              ? *std::max_element(tm.deviation.begin() + 1, tm.deviation.end() - 1)
                              : run.settings.blend_deviation;
    out.time_scale = tm.scale;
    out.relaxed_corners = static_cast<int>(
        seg.waypoints.size() > 2
            ? std::count_if(tm.deviation.begin() + 1, tm.deviation.end() - 1,
                            [&](double d) { return d < run.settings.blend_deviation; })
            : 0);
    tr.segments.push_back(out);
  }
  for (std::size_t k = 0; k < tr.samples.size(); ++k) {
    tr.samples[k].time = static_cast<double>(k) / rate;
  }
  tr.duration = tr.samples.back().time;
  // the grip events: a change of an arm's grip at a segment boundary
  for (std::size_t s = 0; s < tr.segments.size(); ++s) {
    const PlanSegment& seg = run.plan.segments[s];
    const std::array<bool, 2> now = grip_of(seg);
    const std::array<bool, 2> before =
        s == 0 ? std::array<bool, 2>{false, false} : grip_of(run.plan.segments[s - 1]);
    const long k = tr.segments[s].first_sample;
    for (std::size_t i = 0; i < 2; ++i) {
      const int held_before = s == 0 ? -1 : run.plan.segments[s - 1].pairing[i];
      const int held_now = seg.pairing[i];
      const bool released = before[i] && (!now[i] || held_before != held_now);
      const bool grasped = now[i] && (!before[i] || held_before != held_now);
      const double t = tr.samples[static_cast<std::size_t>(k)].time;
      if (released) {
        tr.events.push_back({t, k, static_cast<int>(i), GripKind::Release, held_before});
      }
      if (grasped) tr.events.push_back({t, k, static_cast<int>(i), GripKind::Grasp, held_now});
    }
  }
  return tr;
}

}  // namespace

Trajectory time_plan(const Scene& scene, const Plan& plan, const TrajectorySettings& settings) {
  check_settings(settings);
  check_source(scene, plan);
  Run run{
      scene, plan, settings, path_limits(scene, settings.limit_fraction), boundaries(scene, plan),
      {}};
  run.timing.resize(plan.segments.size());
  for (std::size_t s = 0; s < run.timing.size(); ++s) {
    run.timing[s].deviation.assign(plan.segments[s].waypoints.size(), settings.blend_deviation);
  }

  // a bound on the rounds: every round slows a segment or halves blends, which end at 0
  const int max_rounds = (kMaxLocalRelaxations + 32) * static_cast<int>(plan.segments.size()) + 16;
  for (int round = 0; round < max_rounds; ++round) {
    long before = 0;
    for (std::size_t s = 0; s < run.timing.size(); ++s) {
      if (run.timing[s].dirty) {
        time_segment(run, s, before);
        run.timing[s].certified = false;
      }
      before += static_cast<long>(run.timing[s].samples.size()) - 1;
    }
    Trajectory tr = assemble(run);
    // the finite differences across each boundary: slow both neighbours if they exceed
    bool again = false;
    for (std::size_t s = 1; s < tr.segments.size(); ++s) {
      const std::size_t k = static_cast<std::size_t>(tr.segments[s].first_sample);
      const double r = acceleration_ratio_at(scene, tr.samples, settings.rate_hz, k);
      if (r > 1.0) {
        for (std::size_t t : {s - 1, s}) {
          run.timing[t].sigma = run.timing[t].scale * std::sqrt(r) * kRescaleMargin;
          run.timing[t].dirty = true;
        }
        again = true;
      }
    }
    if (again) continue;
    // certify each newly timed segment's samples; relax the blends wherever the checker objects
    for (std::size_t s = 0; s < run.timing.size(); ++s) {
      SegmentTiming& tm = run.timing[s];
      if (tm.certified) continue;
      const std::vector<Violation> found = segment_violations(run, s);
      if (found.empty()) {
        tm.certified = true;
        continue;
      }
      std::vector<double> at;
      for (const Violation& v : found) at.push_back(violation_s(tm, v));
      if (!relax_blends(run, s, at, true)) {
        fail("trajectory", "the checker rejects the timed samples even without blends: " +
                               violation_text(found.front()));
      }
      again = true;
    }
    if (again) continue;
    // and the whole, as the exporters will hand it on
    const CheckReport report = check_plan(scene, trajectory_as_plan(tr, plan));
    if (report.valid) return tr;
    const Violation& v = report.violations.front();
    const std::size_t s = v.segment >= 0 ? static_cast<std::size_t>(v.segment) : 0;
    if (v.segment < 0 || !relax_blends(run, s, {violation_s(run.timing[s], v)}, true)) {
      fail("trajectory",
           "the checker rejects the timed samples even without blends: " + violation_text(v));
    }
  }
  fail("trajectory", "the timing did not settle after " + std::to_string(max_rounds) + " rounds");
}

Plan trajectory_as_plan(const Trajectory& trajectory, const Plan& source) {
  Plan out = source;
  out.segments.clear();
  for (std::size_t s = 0; s < trajectory.segments.size(); ++s) {
    const TrajectorySegment& ts = trajectory.segments[s];
    PlanSegment seg;
    seg.kind = ts.kind;
    seg.pairing = ts.pairing;
    seg.arm = ts.arm;
    for (long k = ts.first_sample; k <= ts.last_sample; ++k) {
      seg.waypoints.push_back(trajectory.samples[static_cast<std::size_t>(k)].config);
    }
    out.segments.push_back(std::move(seg));
  }
  return out;
}

LimitUse measure_limits(const Scene& scene, const Trajectory& trajectory) {
  if (trajectory.samples.size() < 2) return {};
  return measure_range(scene, trajectory.samples, trajectory.rate_hz, 0,
                       trajectory.samples.size() - 1);
}

}  // namespace dualarm
