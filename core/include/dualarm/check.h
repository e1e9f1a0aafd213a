#pragma once
/// The path checker: certifies a plan against every rule of `dualarm-plan/1`.

#include "dualarm/plan.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"

#include <functional>
#include <string>
#include <vector>

namespace dualarm {

/// One broken rule. `segment` and `waypoint` are 0-based, -1 when not tied to one;
/// for a violation between two waypoints, `waypoint` is the first of them and `t` in [0, 1] the
/// fraction of the way to the next.
struct Violation {
  std::string rule;  // "start", "goal", "continuity", "bar-moves", "closure", "holding-arm",
                     // "collision", "joint-limit", "structure", "status"
  int segment = -1;
  int waypoint = -1;
  double t = 0.0;
  std::string message;  // a sentence naming the pair, the values and the tolerance
};

struct CheckSettings {
  int max_violations = 10;                    // stop after this many (at least 1 is kept)
  double joint_step_rad = 0.5 * kPi / 180.0;  // spec: sample at least every 0.5 degrees
  double travel_step_fraction = 0.001;        // spec: and every 0.1 % of the workspace diagonal
  long max_samples_per_motion = 10'000'000;   // a longer motion is refused as "structure"
  ProofSettings proof;                        // the bounds of each motion's collision proof
  // Asked before each motion between two waypoints and every 256 configurations of its proof;
  // false stops the check (CheckReport::stopped).
  std::function<bool()> keep_going;
};

struct CheckReport {
  bool valid = false;
  std::vector<Violation> violations;  // in path order, at most max_violations
  long samples = 0;                   // configurations whose collisions or clearances were computed
  bool stopped = false;               // keep_going said stop: not valid, the rest is unchecked
};

/// Certifies `plan` against every rule of `dualarm-plan/1` for `scene` (a scene as the reader
/// returns it). A plan that is not solved gets one "status" violation; a plan whose structure is
/// broken (missing segments or waypoints, bad pairing or arm index, wrong vector lengths, values
/// that are not finite) gets only its "structure" violations, since its motion cannot be read.
/// Otherwise every waypoint is checked, and every straight motion between two waypoints on its
/// whole length: collisions by Validity::prove_motion (a motion that cannot be proven free is
/// refused), joint limits by its ends, closure at the spec's samples. A stretch of consecutive
/// failures of one rule (same bodies, same arm) is reported once, where it begins.
CheckReport check_plan(const Scene& scene, const Plan& plan, const CheckSettings& settings = {});

/// Where a violation is, as messages name it: "segment 2, waypoint 5 (t=0.40)" (0-based, as in the
/// plan's arrays), "segment 2", or `whole` for one not tied to a segment.
std::string violation_place(const Violation& v, const std::string& whole);

}  // namespace dualarm
