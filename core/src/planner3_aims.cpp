#include "planner3_aims.h"

#include "dualarm/detmath.h"
#include "dualarm/workspace_potential.h"
#include "planner_run.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dualarm::planner3 {
namespace {

// Rasterises segment s into `cells` (set to `value`) by samples a quarter cell apart, so that the
// cells it crosses form a 4-connected chain that the wavefront cannot pass.
void rasterise(const WorkspaceGrid& g, const Segment& s, std::vector<std::uint8_t>& cells,
               std::uint8_t value) {
  const double len = (s.b - s.a).norm();
  const double step = 0.25 * std::min(g.dx, g.dy);
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  for (int k = 0; k <= n; ++k) {
    const Vec2 p = s.a + (static_cast<double>(k) / n) * (s.b - s.a);
    int i = 0;
    int j = 0;
    g.cell_of(p, i, j);
    cells[static_cast<std::size_t>(g.index(i, j))] = value;
  }
}

double angle_of(const Vec2& d) {
  return dm::atan2(d.y(), d.x());
}

}  // namespace

bool in_sector(double a, double lo, double hi) {
  const double span = hi - lo;
  double d = std::fmod(a - lo, kTwoPi);
  if (d < 0.0) d += kTwoPi;
  return d <= span;
}

std::vector<std::int32_t> wavefront(const Problem& p, const Pose& pose, const Vec2& source,
                                    const Segment* barrier) {
  const WorkspaceGrid& g = p.potential.grid;
  std::vector<std::uint8_t> free = p.potential.free_points;
  // the bar (held fixed during a transit) is an obstacle to the arms too
  rasterise(g, bar_segment(p.scene.object, pose), free, 0);
  if (barrier != nullptr) rasterise(g, *barrier, free, 0);
  return nf1(g, free, source);
}

double aim_value(const Problem& p, const TransitAim& aim, const Config& c,
                 std::array<ArmPoints, 2>& pts) {
  double u = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    if (aim.moving[i]) u += arm_aim(p, aim, i, c.arms[i], pts[i]);
  }
  return u;
}

double arm_aim(const Problem& p, const TransitAim& aim, std::size_t i, const std::vector<double>& q,
               ArmPoints& pts) {
  forward_kinematics(p.scene.arms[i], q, pts);
  return nf1_value(p.potential.grid, aim.wave[i], pts.effector(), p.potential.unreached);
}

int barrier_cuts(const Problem& p, const TransitAim& aim, const Config& c) {
  if (!aim.barrier) return 0;
  ArmPoints pts;
  forward_kinematics(p.scene.arms[static_cast<std::size_t>(aim.barrier_arm)],
                     c.arms[static_cast<std::size_t>(aim.barrier_arm)], pts);
  int cuts = 0;
  for (int k = 0; k < pts.n; ++k)
    cuts += segments_intersect(pts.link(k), aim.barrier_segment) ? 1 : 0;
  return cuts;
}

bool in_goal_sector(const Problem& p, const TransitAim& aim, const Config& c) {
  if (!aim.sector) return true;
  const auto arm = static_cast<std::size_t>(aim.barrier_arm);
  const ArmPoints pts = forward_kinematics(p.scene.arms[arm], c.arms[arm]);
  const Vec2 d = pts.p[2] - pts.p[3];
  return in_sector(dm::atan2(d.y(), d.x()), aim.sector_lo, aim.sector_hi);
}

// (The pairing held after the transit does not change the arms' inverse kinematics.)
bool goal_near(const Problem& p, const TransitAim& aim, const Config& c, Config& out) {
  out = c;
  for (std::size_t i = 0; i < 2; ++i) {
    if (!aim.moving[i]) continue;
    if (!arm_on_point(p.scene.arms[i], aim.target[i], redundancy_of(c.arms[i]), c.arms[i],
                      out.arms[i])) {
      return false;
    }
  }
  return in_goal_sector(p, aim, out) && p.validity.is_free(out);
}

std::vector<std::size_t> nearest_goals(const Problem& p, const TransitAim& aim, const Config& c,
                                       std::size_t tries) {
  std::vector<std::pair<double, std::size_t>> near;
  for (std::size_t k = 0; k < aim.goals.size(); ++k) {
    near.emplace_back(joint_travel(detail::unwrapped_near(aim.goals[k], c, p.scene), c), k);
  }
  std::stable_sort(near.begin(), near.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (tries == 0) tries = static_cast<std::size_t>(p.settings.transit_goals_tried);
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < near.size() && t < tries; ++t) out.push_back(near[t].second);
  return out;
}

std::size_t goals_spread(const Problem& p) {
  return 4 * static_cast<std::size_t>(p.settings.transit_goals_tried);
}

TransitAim grasp_aim(const Problem& p, const Pose& pose, std::array<int, 2> pairing,
                     const Chain3Scan& scan) {
  TransitAim aim;
  aim.moving = {true, true};
  for (std::size_t i = 0; i < 2; ++i) {
    aim.target[i] = grasp_point(p.scene.object, pose, pairing[i]);
    aim.wave[i] = wavefront(p, pose, aim.target[i], nullptr);
  }
  for (const Chain3Found& f : scan.found) aim.goals.push_back(f.config);
  return aim;
}

BarrierAim barrier_aim(const Problem& p, const Config& m, std::size_t arm, const Vec2& g,
                       int obstacle, TransitAim& aim) {
  // P: the obstacle's point nearest G
  const std::vector<Vec2>& poly = p.scene.obstacles[static_cast<std::size_t>(obstacle)].polygon;
  Vec2 pt = poly.front();
  double best = (pt - g).norm();
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[(k + 1) % poly.size()];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((g - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + s * ab;
    if ((q - g).norm() < best) {
      best = (q - g).norm();
      pt = q;
    }
  }
  const double cell = std::max(p.potential.grid.dx, p.potential.grid.dy);
  if (!(best > 1e-3)) return BarrierAim::NoRoom;
  // the sectors about G cut by the barrier and the bar
  std::vector<std::pair<double, int>> rays;  // angle, 1 for the barrier
  rays.emplace_back(angle_of(pt - g), 1);
  const Segment bar = bar_segment(p.scene.object, m.object);
  for (const Vec2& end : {bar.a, bar.b}) {
    if ((end - g).norm() > 1e-9) rays.emplace_back(angle_of(end - g), 0);
  }
  std::sort(rays.begin(), rays.end());
  const ArmPoints pts = forward_kinematics(p.scene.arms[arm], m.arms[arm]);
  const double link = angle_of(pts.p[2] - pts.p[3]);
  // the sector holding the last link: between rays k and k+1 (cyclically)
  const std::size_t n = rays.size();
  std::size_t k = n - 1;
  for (std::size_t r = 0; r < n; ++r) {
    const double lo = rays[r].first;
    const double hi = r + 1 < n ? rays[r + 1].first : rays[0].first + kTwoPi;
    if (in_sector(link, lo, hi)) {
      k = r;
      break;
    }
  }
  // the other side of the barrier: the sector beyond whichever bound of k is the barrier
  const std::size_t next = (k + 1) % n;
  std::size_t lo_ray = 0;
  std::size_t hi_ray = 0;
  if (rays[next].second == 1) {
    lo_ray = next;
    hi_ray = (next + 1) % n;
  } else if (rays[k].second == 1) {
    lo_ray = (k + n - 1) % n;
    hi_ray = k;
  } else {
    return BarrierAim::Unbounded;
  }
  aim.moving[arm] = true;
  aim.target[arm] = g;
  aim.sector = true;
  aim.sector_lo = rays[lo_ray].first;
  aim.sector_hi = rays[hi_ray].first;
  if (aim.sector_hi <= aim.sector_lo) aim.sector_hi += kTwoPi;
  const double mid = 0.5 * (aim.sector_lo + aim.sector_hi);
  const double half = 0.5 * (aim.sector_hi - aim.sector_lo);
  double s = 0.0;
  double c = 0.0;
  dm::sincos(mid, s, c);
  double sin_half = 0.0;
  double cos_half = 0.0;
  dm::sincos(std::min(half, 0.5 * kPi), sin_half, cos_half);
  const double r = std::min(10.0, 2.0 / std::max(sin_half, 0.2)) * cell;
  const Segment barrier{g, pt};
  aim.wave[arm] = wavefront(p, m.object, g + r * Vec2{c, s}, &barrier);
  aim.barrier = true;
  aim.barrier_arm = static_cast<int>(arm);
  const Vec2 u = (pt - g) / best;
  aim.barrier_segment = {g + std::min(1.5 * cell, 0.5 * best) * u, pt};
  return BarrierAim::Drawn;
}

}  // namespace dualarm::planner3
