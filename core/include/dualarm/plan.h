#pragma once
/// The plan model of `dualarm-plan/1`: what every planner returns.

#include "dualarm/scene.h"

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace dualarm {

enum class SegmentKind { TwoArmTransit, OneArmTransit, Transfer };
enum class PlanStatus { Solved, Failed, Timeout, Cancelled, InvalidScene };

struct PlanSegment {
  SegmentKind kind = SegmentKind::TwoArmTransit;
  std::array<int, 2> pairing{
      0, 1};     // transfer and one-arm transit: arm i holds grasp point pairing[i]
  int arm = -1;  // one-arm transit: the arm that moves
  std::vector<Config> waypoints;  // at least 2
};

struct Plan {
  std::string scene = "scene";
  std::string planner;
  PlanStatus status = PlanStatus::Failed;
  std::string message;
  std::uint64_t seed = 0;
  std::map<std::string, double> stats;  // at least time_ms and regrasps
  std::vector<PlanSegment> segments;    // only a solved plan carries segments
};

/// The plan format's names of the segment kinds and statuses, in the enums' order.
inline constexpr std::array<std::string_view, 3> kSegmentKindNames{"two_arm_transit",
                                                                   "one_arm_transit", "transfer"};
inline constexpr std::array<std::string_view, 5> kPlanStatusNames{"solved", "failed", "timeout",
                                                                  "cancelled", "invalid_scene"};

const char* to_string(SegmentKind kind);   // "two_arm_transit", ...
const char* to_string(PlanStatus status);  // "solved", ...

}  // namespace dualarm
