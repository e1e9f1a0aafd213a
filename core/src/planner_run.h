#pragma once
// What every planner's run does around its own search: the plan's header, its total time, the
// statuses and sentences of a stop, the regrasp count, and the checker's certificate, so that a
// planner is solved only when the checker accepts it. Internal to the core.

#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/transit.h"
#include "dualarm/validity.h"

#include "text.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace dualarm::detail {

/// Transits between the first and the last transfer (the plan format's `regrasps`).
int count_regrasps(const std::vector<PlanSegment>& segments);

/// `c` with the joints without stops and the bar's angle made nearest those of `ref`, so that the
/// straight motion ref -> c takes the short way round.
Config unwrapped_near(Config c, const Config& ref, const Scene& scene);

/// Whether arm `arm` has the same joint values in a and b (within 1e-9 rad, modulo 2 pi).
bool same_arm(const Config& a, const Config& b, std::size_t arm);
/// The same for both arms.
bool same_joints(const Config& a, const Config& b);

/// The transit settings of a planner's settings struct: its transit options and bound.
template <class Settings>
TransitSettings transit_settings(const Settings& s) {
  return dualarm::transit_settings(s.transit, s.transit_max_expansions);
}

class PlanRun {
 public:
  PlanRun(const Scene& scene, const char* planner, PlanContext& context);

  Plan& plan() { return plan_; }
  /// transit_arms_only, and the plan when it ends the run: certified when found, stopped by the
  /// context, or failed when not found and `needed` (the planner cannot carry the bar out of the
  /// way and back); nullopt when the planner goes on.
  std::optional<Plan> end_arms_only(const Validity& validity, const TransitSettings& transit,
                                    bool needed);

  /// The plan with `status` and `message`, its total time, and segments only when solved.
  Plan finish(PlanStatus status, std::string message);
  /// The plan stopped by the context (timeout or cancelled) during `phase`.
  Plan stopped(const char* phase);
  /// When the bar ends where it starts: a transit of the arms from the start to the goal, the
  /// plan's one segment. NotApplicable when the bar moves; NotFound leaves the plan empty.
  enum class ArmsOnly { NotApplicable, Found, NotFound, Stopped };
  ArmsOnly transit_arms_only(const Validity& validity, const TransitSettings& transit);

  /// Counts the regrasps, then runs the checker (stopped by the context like the rest): solved
  /// when it accepts the plan; throws InternalError naming its first violation when it does not.
  Plan certify();

 private:
  const Scene& scene_;
  PlanContext& context_;
  Plan plan_;
  double t0_ = 0.0;
};

}  // namespace dualarm::detail
