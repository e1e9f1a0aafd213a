#include "planner3_connect.h"

#include "dualarm/geometry.h"
#include "dualarm/kinematics.h"
#include "planner_run.h"

#include <algorithm>
#include <cstdlib>
#include <utility>

namespace dualarm::planner3 {
namespace {

using detail::unwrapped_near;

constexpr std::array<std::array<int, 2>, 2> kPairings{std::array<int, 2>{0, 1},
                                                      std::array<int, 2>{1, 0}};

// A transfer from `at` to the exact goal pose, into `c`: the last links' angles of `at`, else the
// nearest others within 3 steps (the exact pose is up to half a step from the grid's, where the
// same angles may touch an obstacle).
bool reach_goal_pose(const Problem& p, const Step& at, Config& c) {
  const ClosedChain m = motion(p, at.coords.pairing);
  std::vector<std::array<int, 2>> offsets;
  for (int a = -3; a <= 3; ++a) {
    for (int b = -3; b <= 3; ++b) offsets.push_back({a, b});
  }
  std::stable_sort(offsets.begin(), offsets.end(), [](const auto& x, const auto& y) {
    return std::abs(x[0]) + std::abs(x[1]) < std::abs(y[0]) + std::abs(y[1]);
  });
  std::vector<Config> scratch;
  for (const auto& off : offsets) {
    c = at.exact;
    c.object = p.scene.goal.object;
    c.object.theta = nearest_equivalent(c.object.theta, at.exact.object.theta);
    bool solved = true;
    for (std::size_t i = 0; i < 2 && solved; ++i) {
      const Vec2 g = grasp_point(p.scene.object, c.object, at.coords.pairing[i]);
      Redundancy r = redundancy_of(at.exact.arms[i]);
      r.phi[0] += off[i] * p.grid.step_rad;
      solved = arm_on_point(p.scene.arms[i], g, r, at.exact.arms[i], c.arms[i]);
    }
    if (!solved || !p.validity.is_free(c)) continue;
    scratch.assign(1, at.drawn);
    if (m.append(c, scratch) && m.append(c, scratch, ChainEnd::Exact)) return true;
  }
  return false;
}

// A two-arm transit from the scene's start to a free grasp of the start pose with pairing `pr`
// found by `scan`, into `w`: in turn, direct, by RPP, then to goals spread over the whole
// cross-section, each with a longer grid search.
bool grasp_start(const Problem& p, SearchState& s, std::array<int, 2> pr, const Chain3Scan& scan,
                 std::vector<Config>& w) {
  const Config& start = p.scene.start;
  const TransitAim aim = grasp_aim(p, start.object, pr, scan);
  TransitRun run = transit_run(p, s);
  long other = 0;
  bool found = in_turn(run, aim, start, w) || direct(run, aim, start, w) ||
               plan_transit_rpp(run, aim, start, w, other);
  TransitSettings ts = join_settings(p.settings, kJoinExpansions);
  const std::size_t spread = goals_spread(p);
  const std::size_t stride = std::max<std::size_t>(1, aim.goals.size() / spread);
  for (std::size_t k = 0; !found && k < aim.goals.size() && !stopped(s); k += stride) {
    const TransitResult r = plan_transit(
        p.validity, start, unwrapped_near(aim.goals[k], start, p.scene), ts, s.context);
    if (r.found) {
      w = r.waypoints;
      found = true;
    }
  }
  return found;
}

}  // namespace

bool begin_route(const Problem& p, SearchState& s) {
  const Config& start = p.scene.start;
  Route& route = s.route;
  for (const std::array<int, 2> pr : kPairings) {
    Chain3Coords c;
    if (chain3_coords_of(p.scene, p.grid, start, pr, c, grasp_tolerance(p.scene)) &&
        leaves_exactly(p, make_step(p, c, start))) {
      route.path.push_back(make_step(p, c, start));
      return true;
    }
  }
  for (const std::array<int, 2> pr : kPairings) {
    const Chain3Scan scan = chain3_scan_pair(p.scene, p.validity, p.grid, start.object, pr);
    if (scan.found.empty()) continue;
    std::vector<Config> w;
    const bool found = grasp_start(p, s, pr, scan, w);
    if (stopped(s)) return false;
    if (!found) continue;
    Chain3Coords c;
    if (!chain3_coords_of(p.scene, p.grid, w.back(), pr, c, grasp_tolerance(p.scene)) ||
        !leaves_exactly(p, make_step(p, c, w.back()))) {
      continue;
    }
    route.start_transit.kind = SegmentKind::TwoArmTransit;
    route.start_transit.pairing = pr;
    route.start_transit.waypoints = std::move(w);
    route.path.push_back(make_step(p, c, route.start_transit.waypoints.back()));
    return true;
  }
  s.why_not = "no free grasp of the start pose could be reached from the start";
  return false;
}

bool finish_route(const Problem& p, SearchState& s) {
  Config c;
  if (!reach_goal_pose(p, s.route.path.back(), c)) return false;
  TransitAim aim;
  aim.moving = {true, true};
  const Config goal = unwrapped_near(p.scene.goal, c, p.scene);
  for (std::size_t i = 0; i < 2; ++i) {
    aim.target[i] = effector_point(p.scene.arms[i], goal.arms[i]);
    aim.wave[i] = wavefront(p, c.object, aim.target[i], nullptr);
  }
  // the paper's strategies, then RPP (the goal configuration is the only one of its region)
  const TransitSettings ts = join_settings(p.settings, kJoinExpansions);
  const std::array<TransitStrategy, 4> strategies{straight_transit, shortcut_transit, grid_transit,
                                                  rpp_strategy(p, s.rng, progress(s), aim)};
  TransitResult r = plan_transit(p.validity, c, goal, ts, strategies, s.context);
  if (!r.found) return false;
  TransitPath t;
  t.waypoints = std::move(r.waypoints);
  s.route.goal_pose_config = c;
  s.route.goal_transit = std::move(t);
  return true;
}

}  // namespace dualarm::planner3
