#include "dualarm/transit.h"

#include "dualarm/geometry.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <vector>

namespace dualarm {

TransitProblem transit_problem(const Validity& validity, const Config& from, const Config& to,
                               const TransitSettings& settings) {
  assert(settings.step_rad > 0.0);
  assert(from.object.x == to.object.x && from.object.y == to.object.y &&
         from.object.theta == to.object.theta);
  const Scene& scene = *validity.scene;
  TransitProblem problem{validity, from, to, settings, {}};
  for (std::size_t i = 0; i < 2; ++i) {
    if (!settings.moving[i]) {
      assert(from.arms[i] == to.arms[i]);
      continue;
    }
    const Arm& arm = scene.arms[i];
    for (std::size_t k = 0; k < arm.links.size(); ++k) {
      const JointLimit limit = k < arm.limits.size() ? arm.limits[k] : JointLimit{};
      problem.joints.push_back(
          {i, k, limit.limited, limit.lo, limit.hi, from.arms[i][k], to.arms[i][k]});
    }
  }
  return problem;
}

Config transit_goal_near(const TransitProblem& problem, const Config& near) {
  Config goal = problem.to;
  for (const TransitJoint& g : problem.joints) {
    const double v = near.arms[g.arm][g.index];
    goal.arms[g.arm][g.index] = g.limited ? g.to : nearest_equivalent(g.to, v);
  }
  return goal;
}

bool straight_transit(const TransitProblem& problem, PlanContext& /*context*/,
                      TransitResult& result) {
  const Config direct = transit_goal_near(problem, problem.from);
  if (!problem.validity.is_motion_free(problem.from, direct)) return false;
  result.waypoints = {problem.from, direct};
  return true;
}

// Where the arms are in each other's way, one often passes while the other waits or goes round
// the other way.
bool shortcut_transit(const TransitProblem& problem, PlanContext& /*context*/,
                      TransitResult& result) {
  if (!problem.settings.shortcuts) return false;
  const Validity& validity = problem.validity;
  const Config& from = problem.from;
  const Config direct = transit_goal_near(problem, from);
  std::vector<std::size_t> wrapping;
  for (std::size_t j = 0; j < problem.joints.size(); ++j) {
    const TransitJoint& g = problem.joints[j];
    if (!g.limited && direct.arms[g.arm][g.index] != g.from) wrapping.push_back(j);
  }
  const bool both = problem.settings.moving[0] && problem.settings.moving[1];
  const std::size_t ways = std::size_t{1} << std::min<std::size_t>(wrapping.size(), 4);
  for (std::size_t way = 0; way < ways; ++way) {
    Config goal = direct;
    for (std::size_t w = 0; w < wrapping.size() && w < 4; ++w) {
      if ((way >> w & 1u) == 0) continue;
      const TransitJoint& g = problem.joints[wrapping[w]];
      double& q = goal.arms[g.arm][g.index];
      q += q > g.from ? -kTwoPi : kTwoPi;  // the long way round
    }
    if (way != 0 && validity.is_motion_free(from, goal)) {
      result.waypoints = {from, goal};
      return true;
    }
    if (!both) continue;
    for (const std::size_t first : {std::size_t{0}, std::size_t{1}}) {
      Config mid = from;
      mid.arms[first] = goal.arms[first];
      if (validity.is_free(mid) && validity.is_motion_free(from, mid) &&
          validity.is_motion_free(mid, goal)) {
        result.waypoints = {from, mid, goal};
        return true;
      }
    }
  }
  return false;
}

TransitSettings transit_settings(const TransitOptions& options, long max_expansions) {
  TransitSettings t;
  static_cast<TransitOptions&>(t) = options;
  t.max_expansions = max_expansions;
  return t;
}

TransitResult plan_transit(const Validity& validity, const Config& from, const Config& to,
                           const TransitSettings& settings,
                           std::span<const TransitStrategy> strategies, PlanContext& context) {
  const TransitProblem problem = transit_problem(validity, from, to, settings);
  TransitResult result;
  if (!validity.is_free(from) || !validity.is_free(to)) return result;
  for (const TransitStrategy& strategy : strategies) {
    if (strategy(problem, context, result)) {
      result.found = true;
      return result;
    }
  }
  return result;
}

TransitResult plan_transit(const Validity& validity, const Config& from, const Config& to,
                           const TransitSettings& settings, PlanContext& context) {
  const std::array<TransitStrategy, 3> paper{straight_transit, shortcut_transit, grid_transit};
  return plan_transit(validity, from, to, settings, paper, context);
}

}  // namespace dualarm
