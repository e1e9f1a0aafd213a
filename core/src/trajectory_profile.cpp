#include "trajectory_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace dualarm::timing {
namespace {

constexpr double kTinySlope = 1e-12;        // |dq_j/ds| below this: joint j does not move here
constexpr double kSpeedCap = 1e4;           // ds/dt where no joint binds (a bar-only motion)
constexpr double kAccelCap = 1e8;           // d2s/dt2 where no joint binds
constexpr int kIntervalsPerSegment = 2000;  // the s grid's resolution along a segment
constexpr double kArcStepRad = 0.005;       // and at most this much turn per interval on an arc
constexpr int kMinIntervalsPerPiece = 2;    // so that a piece between two stops gets under way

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

}  // namespace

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

}  // namespace dualarm::timing
