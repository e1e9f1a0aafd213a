#include "dualarm/planner3.h"

#include "planner_run.h"

#include <optional>
#include <string>

namespace dualarm {
namespace {

std::optional<std::string> bad_settings(const Planner3Settings& s) {
  if (!(s.walk_probability >= 0.0 && s.walk_probability <= 1.0)) {
    return std::string("walk_probability must be in [0, 1]");
  }
  if (s.escape_attempts < 1) return std::string("escape_attempts must be at least 1");
  if (s.walk_max_steps < 1) return std::string("walk_max_steps must be at least 1");
  if (s.max_minima < 1) return std::string("max_minima must be at least 1");
  if (!(s.transit_step_rad > 0.0 && s.transit_step_rad <= kPi / 4.0)) {
    return std::string("transit_step_rad must be in (0, pi/4]");
  }
  if (s.transit_walk_max_steps < 1) return std::string("transit_walk_max_steps must be >= 1");
  if (s.transit_max_motions < 1) return std::string("transit_max_motions must be >= 1");
  if (s.transit_goals_tried < 1) return std::string("transit_goals_tried must be >= 1");
  if (s.smoothing_trials < 0) return std::string("smoothing_trials must be >= 0");
  if (s.potential_grid < 8 || s.potential_grid > 1024) {
    return std::string("potential_grid must be in [8, 1024]");
  }
  return std::nullopt;
}

}  // namespace

Plan plan_planner3(const Scene& scene, const Planner3Settings& settings, PlanContext& context) {
  detail::PlanRun run(scene, "planner3", context);
  const Chain3Grid grid = make_chain3_grid(scene, settings.chain);
  if (grid.status == PlanStatus::InvalidScene) {
    return run.finish(PlanStatus::InvalidScene, "planner 3: " + grid.message);
  }
  if (const auto why = bad_settings(settings)) return run.finish(PlanStatus::Failed, *why);
  return run.finish(PlanStatus::Failed, "planner 3's search is not built yet");
}

}  // namespace dualarm
