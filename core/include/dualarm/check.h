#pragma once
/// The path checker: certifies a plan against every rule of `dualarm-plan/1`.

#include "dualarm/plan.h"
#include "dualarm/scene.h"

#include <string>
#include <vector>

namespace dualarm {

/// One broken rule. `segment` and `waypoint` are 0-based, -1 when not tied to one;
/// for a violation between two waypoints, `waypoint` is the first of them and `t` in [0, 1] the
/// fraction of the way to the next.
struct Violation {
  std::string rule;    // "start", "goal", "continuity", "bar-moves", "closure", "holding-arm",
                       // "collision", "joint-limit", "structure", "status"
  int segment = -1;
  int waypoint = -1;
  double t = 0.0;
  std::string message;  // a sentence naming the pair, the values and the tolerance
};

struct CheckSettings {
  int max_violations = 10;                 // stop after this many
  double joint_step_rad = 0.5 * kPi / 180.0;  // spec: sample at least every 0.5 degrees
  double travel_step_fraction = 0.001;     // spec: and every 0.1 % of the workspace diagonal
};

struct CheckReport {
  bool valid = false;
  std::vector<Violation> violations;  // in path order, at most max_violations
  long samples = 0;                   // configurations tested for collision
};

CheckReport check_plan(const Scene& scene, const Plan& plan, const CheckSettings& settings = {});

}  // namespace dualarm
