// The api's planning door: reads the scene and the options, runs the planner asked for.

#include "api_detail.h"
#include "dualarm/api.h"
#include "dualarm/planner1.h"
#include "dualarm/planner2.h"
#include "dualarm/planner3.h"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

namespace dualarm::api {
namespace {

// A planner's parts estimate their own progress (each transit search starts again from 0); the
// caller sees a fraction in [0, 1] that never goes back, so a progress bar only moves forward.
ProgressFn monotone(ProgressFn progress) {
  if (!progress) return progress;
  return [progress = std::move(progress), shown = 0.0](double fraction,
                                                       std::string_view phase) mutable {
    shown = std::max(shown, std::min(fraction, 1.0));
    return progress(shown, phase);
  };
}

Plan run_planner(const Scene& scene, const PlanOptions& options, ProgressFn progress,
                 CancelFn cancel) {
  PlanContext context(options.seed, options.time_limit_s, monotone(std::move(progress)));
  context.report_interval_s = options.progress_interval_s;
  context.cancel = std::move(cancel);
  switch (options.planner) {
    case 1:
      return plan_planner1(scene, options.planner1, context);
    case 2:
      return plan_planner2(scene, options.planner2, context);
    case 3:
      return plan_planner3(scene, options.planner3, context);
    default:
      // only a caller's `adjust` can get here: the reader refuses unknown planners
      throw InputError({{"options.planner", detail::unknown_planner(options.planner)}});
  }
}

}  // namespace

Plan plan_result(std::string_view scene_text, std::string_view options_text,
                 const std::function<void(PlanOptions&)>& adjust, ProgressFn progress,
                 CancelFn cancel) {
  // Both documents are read before either is refused, so one answer lists every issue.
  std::vector<InputIssue> issues;
  std::optional<Scene> scene;
  try {
    scene = detail::parse_scene_of(scene_text);
  } catch (const InputError& error) {
    issues = error.issues();
  }
  PlanOptions options;
  try {
    options = read_plan_options(options_text);
  } catch (const InputError& error) {
    issues.insert(issues.end(), error.issues().begin(), error.issues().end());
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  if (adjust) {
    adjust(options);
    check_plan_options(options);
  }
  return run_planner(*scene, options, std::move(progress), std::move(cancel));
}

std::string plan(std::string_view scene_text, std::string_view options_text, ProgressFn progress) {
  return plan_json(plan_result(scene_text, options_text, {}, std::move(progress)));
}

}  // namespace dualarm::api
