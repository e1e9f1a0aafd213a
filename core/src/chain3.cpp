#include "dualarm/chain3.h"

#include "dualarm/detmath.h"
#include "dualarm/kinematics.h"
#include "search.h"
#include "text.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace dualarm {
namespace {

// rad, slack on the closeness and glue bounds, so that a difference of exactly k steps computed
// in double counts as k
constexpr double kAngleSlack = 1e-9;

// Bounds of the settings.
constexpr int kMinCellsPerTurn = 8;
constexpr int kMaxCellsPerTurn = 3600;         // 0.1 degree
constexpr double kMinStepOfDiagonal = 1.0e-4;  // the finest translational step, of the diagonal

// One arm's inverse kinematics at a grid point: both branches, held, with their limit verdicts.
struct ArmSolve {
  bool reached = false;
  double elbow_abs = 0.0;                    // rad, |q2|, the same for both branches
  std::array<std::array<double, 3>, 2> q{};  // [0] elbow +1, [1] elbow -1
  std::array<bool, 2> within{};
};

// A grid point without its elbows: the bar pose and both arms' two branches.
struct PointSolve {
  Pose object{};
  std::array<ArmSolve, 2> arm{};
};

using detail::wrapped_index;

double grid_angle(const Chain3Grid& g, int index) {
  return wrap_angle(static_cast<double>(index) * g.step_rad);
}

int nearest_angle_index(const Chain3Grid& g, double a) {
  return wrapped_index(static_cast<int>(std::lround(wrap_angle(a) / g.step_rad)), g.n);
}

std::size_t branch_of(int elbow) {
  return elbow > 0 ? 0 : 1;
}

// Solves `arm` to `target` with its last link at `phi`: both branches, held and limit-checked.
ArmSolve solve_arm(const Arm& arm, const Vec2& target, double phi) {
  ArmSolve s;
  const Ik3Result ik = ik_3link(arm, target, phi);
  if (ik.count == 0) return s;
  s.reached = true;
  s.elbow_abs = std::abs(ik.solutions[0][1]);
  for (std::size_t b = 0; b < 2; ++b) {
    for (std::size_t j = 0; j < 3; ++j) s.q[b][j] = held_joint_angle(arm, j, ik.solutions[b][j]);
    s.within[b] = joints_within_limits(arm, s.q[b]);
  }
  return s;
}

Pose bar_pose(const Chain3Grid& g, int ix, int iy, int itheta) {
  return {g.origin.x() + (static_cast<double>(ix) + 0.5) * g.step_m,
          g.origin.y() + (static_cast<double>(iy) + 0.5) * g.step_m, grid_angle(g, itheta)};
}

void solve_point(const Scene& scene, const Chain3Grid& g, const Chain3Coords& c, PointSolve& out) {
  out.object = bar_pose(g, c.ix, c.iy, c.itheta);
  double s = 0.0;
  double co = 0.0;
  dm::sincos(out.object.theta, s, co);  // grasp_point's bits, one range reduction for both
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec2 target = grasp_point(scene.object, out.object, c.pairing[i], s, co);
    out.arm[i] = solve_arm(scene.arms[i], target, grid_angle(g, c.iphi[i]));
  }
}

// Calls visit(k, b, q) for each phi index k and branch b (0: elbow +1) whose joint values q of
// `arm` reach `target` within the stops, in scan order, counting the others in `unreachable`.
// False when visit returned false, which ends the scan.
template <class Visit>
bool for_each_branch(const Arm& arm, const Vec2& target, const Chain3Grid& grid, long& unreachable,
                     Visit&& visit) {
  for (int k = 0; k < grid.n; ++k) {
    const ArmSolve s = solve_arm(arm, target, grid_angle(grid, k));
    for (std::size_t b = 0; b < 2; ++b) {
      if (!s.reached || !s.within[b]) {
        ++unreachable;
        continue;
      }
      if (!visit(k, b, s.q[b])) return false;
    }
  }
  return true;
}

bool in_glue(const Chain3Grid& g, const ArmSolve& a) {
  return a.elbow_abs <= g.glue_rad + kAngleSlack || a.elbow_abs >= kPi - g.glue_rad - kAngleSlack;
}

bool usable(const ArmSolve& a, int elbow) {
  return a.reached && a.within[branch_of(elbow)];
}

// Every joint of one arm within closeness: a limited joint moves through its range, so by its
// held values; an unlimited one by the nearest equivalent (the path takes it).
bool arm_close(const Chain3Grid& g, const Arm& arm, const std::array<double, 3>& a,
               const std::array<double, 3>& b) {
  const double bound = g.closeness_rad + kAngleSlack;
  for (std::size_t j = 0; j < 3; ++j) {
    const bool limited = j < arm.limits.size() && arm.limits[j].limited;
    const double d = limited ? a[j] - b[j] : wrap_angle(a[j] - b[j]);
    if (!(std::abs(d) <= bound)) return false;
  }
  return true;
}

// Adjacency of two solved points whose indices are known to be neighbours (or equal).
bool solved_adjacent(const Scene& scene, const Chain3Grid& g, const PointSolve& pa,
                     const Chain3Coords& a, const PointSolve& pb, const Chain3Coords& b) {
  for (std::size_t i = 0; i < 2; ++i) {
    const ArmSolve& x = pa.arm[i];
    const ArmSolve& y = pb.arm[i];
    if (!usable(x, a.elbow[i]) || !usable(y, b.elbow[i])) return false;
    if (a.elbow[i] != b.elbow[i] && !(in_glue(g, x) && in_glue(g, y))) return false;
    if (!arm_close(g, scene.arms[i], x.q[branch_of(a.elbow[i])], y.q[branch_of(b.elbow[i])])) {
      return false;
    }
  }
  return true;
}

bool valid_pairing(const std::array<int, 2>& p) {
  return p == std::array<int, 2>{0, 1} || p == std::array<int, 2>{1, 0};
}

Chain3Grid refuse(Chain3Grid g, const std::string& message) {
  g.status = PlanStatus::InvalidScene;
  g.message = "chain3: " + message;
  return g;
}

void set_arm(Config& c, std::size_t arm, const std::array<double, 3>& q) {
  c.arms[arm].assign(q.begin(), q.end());
}

}  // namespace

Chain3Grid make_chain3_grid(const Scene& scene, const Chain3Settings& settings) {
  Chain3Grid g;
  if (scene.arms_layer != ArmsLayer::Same) {
    return refuse(g, "the closed chain needs the arms in the bar's plane (arms_layer \"same\")");
  }
  for (const Arm& arm : scene.arms) {
    if (arm.joints() != 3) {
      return refuse(g, "the closed chain needs two 3-link arms; arm '" + arm.name + "' has " +
                           std::to_string(arm.joints()) + " links");
    }
  }
  std::string why;
  const std::optional<GraspGridSteps> steps =
      grasp_grid_steps(settings, kMinCellsPerTurn, kMaxCellsPerTurn, why);
  if (!steps) return refuse(g, why);
  const int n = steps->n;
  const double step_rad = steps->step_rad;
  const Vec2 size = scene.workspace.hi - scene.workspace.lo;
  const double finest = kMinStepOfDiagonal * scene.diagonal();
  const double coarsest = std::min(size.x(), size.y());
  const double t = settings.translation_step_m;
  if (!(std::isfinite(t) && (t == 0.0 || (t >= finest && t <= coarsest)))) {
    return refuse(g, "translation_step_m must be 0 (automatic) or between " +
                         detail::number_text(finest) + " m (1e-4 of the workspace diagonal) and " +
                         detail::number_text(coarsest) + " m (the workspace's smaller side), not " +
                         detail::number_text(t));
  }
  g.n = n;
  g.step_rad = step_rad;
  if (t > 0.0) {
    g.step_m = t;
  } else {
    // half the grasp points' spread times the angular step: one step of x or y moves the grasp
    // points as far as one step of theta moves them about the points' middle
    const Vec2 spread = scene.object.grasp_points[1] - scene.object.grasp_points[0];
    g.step_m = std::clamp(0.5 * spread.norm() * step_rad, finest, coarsest);
  }
  g.origin = scene.workspace.lo;
  g.nx = std::max(1, static_cast<int>(std::floor(size.x() / g.step_m)));
  g.ny = std::max(1, static_cast<int>(std::floor(size.y() / g.step_m)));
  g.closeness_rad = steps->closeness_rad;
  g.glue_rad = steps->glue_rad;
  g.status = PlanStatus::Solved;
  return g;
}

bool chain3_in_grid(const Chain3Grid& grid, const Chain3Coords& c) {
  auto in = [](int v, int n) { return v >= 0 && v < n; };
  return in(c.ix, grid.nx) && in(c.iy, grid.ny) && in(c.itheta, grid.n) && in(c.iphi[0], grid.n) &&
         in(c.iphi[1], grid.n) && (c.elbow[0] == 1 || c.elbow[0] == -1) &&
         (c.elbow[1] == 1 || c.elbow[1] == -1) && valid_pairing(c.pairing);
}

bool chain3_joints(const Scene& scene, const Chain3Grid& grid, const Chain3Coords& c,
                   Chain3Joints& out) {
  assert(grid.status == PlanStatus::Solved && chain3_in_grid(grid, c));
  PointSolve p;
  solve_point(scene, grid, c, p);
  out.object = p.object;
  for (std::size_t i = 0; i < 2; ++i) {
    const ArmSolve& a = p.arm[i];
    const std::size_t b = branch_of(c.elbow[i]);
    out.reached[i] = a.reached;
    out.within_limits[i] = a.reached && a.within[b];
    out.elbow_abs[i] = a.elbow_abs;
    out.q[i] = a.q[b];
  }
  return out.reachable();
}

bool chain3_config(const Scene& scene, const Chain3Grid& grid, const Chain3Coords& c, Config& out) {
  Chain3Joints j;
  const bool ok = chain3_joints(scene, grid, c, j);
  out.object = j.object;
  for (std::size_t i = 0; i < 2; ++i) set_arm(out, i, j.q[i]);
  return ok;
}

bool chain3_coords_of(const Scene& scene, const Chain3Grid& grid, const Config& c,
                      std::array<int, 2> pairing, Chain3Coords& out, double grasp_tol_m) {
  if (grid.status != PlanStatus::Solved || !valid_pairing(pairing)) return false;
  if (c.arms[0].size() != 3 || c.arms[1].size() != 3) return false;
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec2 e = effector_point(scene.arms[i], c.arms[i]);
    const Vec2 g = grasp_point(scene.object, c.object, pairing[i]);
    if (!((e - g).norm() <= grasp_tol_m)) return false;
  }
  const Aabb& w = scene.workspace;
  const Pose& p = c.object;
  if (!(p.x >= w.lo.x() && p.x <= w.hi.x() && p.y >= w.lo.y() && p.y <= w.hi.y())) return false;
  Chain3Coords r;
  r.pairing = pairing;
  r.ix = std::clamp(static_cast<int>(std::lround((p.x - grid.origin.x()) / grid.step_m - 0.5)), 0,
                    grid.nx - 1);
  r.iy = std::clamp(static_cast<int>(std::lround((p.y - grid.origin.y()) / grid.step_m - 0.5)), 0,
                    grid.ny - 1);
  r.itheta = nearest_angle_index(grid, p.theta);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::vector<double>& q = c.arms[i];
    r.iphi[i] = nearest_angle_index(grid, q[0] + q[1] + q[2]);
    // ik_3link's branch +1 has q2 in [0, pi]; a folded -pi is pi
    const double q2 = wrap_angle(q[1]);
    r.elbow[i] = q2 >= 0.0 ? +1 : -1;
  }
  out = r;
  return true;
}

bool chain3_adjacent(const Scene& scene, const Chain3Grid& grid, const Chain3Coords& a,
                     const Chain3Coords& b) {
  if (grid.status != PlanStatus::Solved || a == b) return false;
  if (!chain3_in_grid(grid, a) || !chain3_in_grid(grid, b) || a.pairing != b.pairing) return false;
  // at most one axis moved, by one index (the angles wrap)
  const std::array<int, 5> x{a.ix, a.iy, a.itheta, a.iphi[0], a.iphi[1]};
  const std::array<int, 5> y{b.ix, b.iy, b.itheta, b.iphi[0], b.iphi[1]};
  int moved = 0;
  for (std::size_t m = 0; m < 5; ++m) {
    if (x[m] == y[m]) continue;
    const bool step =
        m < 2 ? std::abs(x[m] - y[m]) == 1
              : wrapped_index(x[m] + 1, grid.n) == y[m] || wrapped_index(y[m] + 1, grid.n) == x[m];
    if (!step) return false;
    ++moved;
  }
  if (moved > 1) return false;
  PointSolve pa;
  PointSolve pb;
  solve_point(scene, grid, a, pa);
  solve_point(scene, grid, b, pb);
  return solved_adjacent(scene, grid, pa, a, pb, b);
}

void chain3_neighbours(const Scene& scene, const Chain3Grid& grid, const Chain3Coords& c,
                       std::vector<Chain3Coords>& out) {
  out.clear();
  if (grid.status != PlanStatus::Solved || !chain3_in_grid(grid, c)) return;
  PointSolve here;
  solve_point(scene, grid, c, here);
  if (!usable(here.arm[0], c.elbow[0]) || !usable(here.arm[1], c.elbow[1])) return;
  PointSolve there;
  // 10 moves (axis m, -1 then +1), then the move that stays
  for (int move = 0; move <= 10; ++move) {
    Chain3Coords d = c;
    if (move < 10) {
      const int axis = move / 2;
      const int delta = move % 2 == 0 ? -1 : +1;
      if (axis == 0) d.ix += delta;
      if (axis == 1) d.iy += delta;
      if (axis == 2) d.itheta = wrapped_index(d.itheta + delta, grid.n);
      if (axis >= 3) {
        int& v = d.iphi[static_cast<std::size_t>(axis - 3)];
        v = wrapped_index(v + delta, grid.n);
      }
      if (d.ix < 0 || d.ix >= grid.nx || d.iy < 0 || d.iy >= grid.ny) continue;
      solve_point(scene, grid, d, there);
    } else {
      there = here;
    }
    // elbows unchanged, then arm 1's changed, arm 2's, both
    for (int flip = 0; flip < 4; ++flip) {
      if (move == 10 && flip == 0) continue;  // the point itself
      Chain3Coords e = d;
      if ((flip & 1) != 0) e.elbow[0] = -e.elbow[0];
      if ((flip & 2) != 0) e.elbow[1] = -e.elbow[1];
      if (solved_adjacent(scene, grid, here, c, there, e)) out.push_back(e);
    }
  }
}

Chain3Scan chain3_scan_arm(const Scene& scene, const Validity& validity, const Chain3Grid& grid,
                           const Config& c, int arm, int grasp_index, long max_found) {
  assert(grid.status == PlanStatus::Solved && validity.scene == &scene);
  assert((arm == 0 || arm == 1) && (grasp_index == 0 || grasp_index == 1));
  Chain3Scan scan;
  const std::size_t a = static_cast<std::size_t>(arm);
  if (!validity.is_bar_free(c.object)) {
    // the bar's own pairs decide is_free alone: nothing here is free
    scan.bar_blocked = true;
    scan.complete = true;
    return scan;
  }
  const Vec2 target = grasp_point(scene.object, c.object, grasp_index);
  Config work = c;
  scan.complete = for_each_branch(scene.arms[a], target, grid, scan.unreachable,
                                  [&](int k, std::size_t b, const std::array<double, 3>& q) {
                                    set_arm(work, a, q);
                                    ++scan.tested;
                                    if (!validity.is_free(work)) return true;
                                    Chain3Found f;
                                    f.iphi = {-1, -1};
                                    f.elbow = {0, 0};
                                    f.iphi[a] = k;
                                    f.elbow[a] = b == 0 ? +1 : -1;
                                    f.config = work;
                                    scan.found.push_back(std::move(f));
                                    return static_cast<long>(scan.found.size()) < max_found;
                                  });
  return scan;
}

Chain3Scan chain3_scan_pair(const Scene& scene, const Validity& validity, const Chain3Grid& grid,
                            const Pose& pose, std::array<int, 2> pairing, long max_found) {
  assert(grid.status == PlanStatus::Solved && validity.scene == &scene);
  assert(valid_pairing(pairing));
  Chain3Scan scan;
  if (!validity.is_bar_free(pose)) {
    scan.bar_blocked = true;
    scan.complete = true;
    return scan;
  }
  // each arm's usable (phi, elbow) in scan order, solved once, with its links' pairs with the
  // wall, the obstacles and the bar tested once: a pair of arms is free when both are clear and
  // the arms are clear of each other (is_free's verdict, pair by pair)
  struct Entry {
    int k = 0;
    int elbow = +1;
    std::array<double, 3> q{};
    ArmPoints points{};
    bool clear = false;
  };
  double s = 0.0;
  double co = 0.0;
  dm::sincos(pose.theta, s, co);
  const Segment bar = bar_segment(scene.object, pose, s, co);
  std::array<std::vector<Entry>, 2> entries;
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec2 target = grasp_point(scene.object, pose, pairing[i], s, co);
    for_each_branch(scene.arms[i], target, grid, scan.unreachable,
                    [&](int k, std::size_t b, const std::array<double, 3>& q) {
                      Entry e{k, b == 0 ? +1 : -1, q};
                      forward_kinematics(scene.arms[i], e.q, e.points);
                      const int arm = static_cast<int>(i);
                      e.clear = validity.is_arm_clear_of_scene(arm, e.points) &&
                                validity.is_arm_clear_of_bar(arm, e.points, bar);
                      entries[i].push_back(e);
                      return true;
                    });
  }
  Config work;
  work.object = pose;
  for (const Entry& e0 : entries[0]) {
    if (!e0.clear) {
      scan.tested += static_cast<long>(entries[1].size());
      continue;
    }
    set_arm(work, 0, e0.q);
    for (const Entry& e1 : entries[1]) {
      ++scan.tested;
      if (!e1.clear || !validity.are_arms_clear_of_each_other({e0.points, e1.points})) continue;
      set_arm(work, 1, e1.q);
      scan.found.push_back({{e0.k, e1.k}, {e0.elbow, e1.elbow}, work});
      if (static_cast<long>(scan.found.size()) >= max_found) return scan;
    }
  }
  scan.complete = true;
  return scan;
}

}  // namespace dualarm
