#include "dualarm/planner3.h"

#include "dualarm/chain3.h"
#include "dualarm/validity.h"
#include "planner3_connect.h"
#include "planner3_potential.h"
#include "planner3_problem.h"
#include "planner3_search.h"
#include "planner3_smoothing.h"
#include "planner_run.h"
#include "search.h"

#include <string>

namespace dualarm {

// Planner 3's settings are plan options, the caller's to keep in range (api::check_plan_options);
// the chain's translation step is make_chain3_grid's to refuse.
Plan plan_planner3(const Scene& scene, const Planner3Settings& settings, PlanContext& context) {
  detail::PlanRun run(scene, "planner3", context);
  Plan& plan = run.plan();
  const Chain3Grid grid = make_chain3_grid(scene, settings.chain);
  if (grid.status == PlanStatus::InvalidScene) {
    return run.finish(PlanStatus::InvalidScene, "planner 3: " + grid.message);
  }
  const Validity validity(scene, {}, kPlannerProof);
  const TransitSettings arms_only = planner3::join_settings(settings, 200'000);
  switch (run.transit_arms_only(validity, arms_only)) {
    case detail::PlanRun::ArmsOnly::Found:
      return run.certify();
    case detail::PlanRun::ArmsOnly::Stopped:
      return run.stopped("transit search");
    case detail::PlanRun::ArmsOnly::NotFound:
    case detail::PlanRun::ArmsOnly::NotApplicable:
      break;
  }
  if (!validity.is_free(scene.start)) {
    return run.finish(PlanStatus::Failed, "the start configuration is not free");
  }
  if (!validity.is_free(scene.goal)) {
    return run.finish(PlanStatus::Failed, "the goal configuration is not free");
  }

  // the bar's potential
  planner3::BarPotential potential;
  {
    detail::PhaseTimer phase(context, "potential");
    if (!phase.keep_going(0.0)) return run.stopped("potential");
    const planner3::PotentialBuild built =
        planner3::build_potential(scene, settings, grid, context, potential);
    if (built.outcome == planner3::PotentialBuild::Outcome::Stopped) {
      return run.stopped("potential");
    }
    if (built.outcome == planner3::PotentialBuild::Outcome::Refused) {
      return run.finish(PlanStatus::Failed, built.message);
    }
    phase.record(plan);
  }

  // the search
  const planner3::Problem problem{scene, settings, grid, potential, validity};
  planner3::SearchState search(problem, context);
  {
    const detail::PhaseTimer phase(context, "search");
    const bool began = planner3::begin_route(problem, search);
    const bool found = began && planner3::run_search(problem, search);
    phase.record(plan);
    search.stats.write(plan);
    if (planner3::stopped(search)) return run.stopped(began ? "transfer search" : "start transit");
    if (!found) {
      std::string m = "planner 3 found no path: ";
      m += search.why_not.empty() ? std::string("the search gave up") : search.why_not;
      return run.finish(PlanStatus::Failed, m);
    }
  }

  // smoothing and the plan's segments
  detail::PhaseTimer phase(context, "smoothing");
  if (!phase.keep_going(0.92)) return run.stopped("smoothing");
  planner3::SmoothingStats smoothing;
  const bool ok = planner3::smoothed_segments(problem, search.route, context, plan, smoothing);
  if (context.stop_status() != PlanStatus::Solved) return run.stopped("smoothing");
  phase.record(plan);
  smoothing.write(plan);
  if (!ok) {
    plan.segments.clear();
    return run.finish(PlanStatus::Failed, "planner 3: a smoothed transfer could not be rebuilt");
  }
  return run.certify();
}

}  // namespace dualarm
