#include "dualarm/plan.h"

namespace dualarm {

const char* to_string(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::TwoArmTransit:
      return "two_arm_transit";
    case SegmentKind::OneArmTransit:
      return "one_arm_transit";
    case SegmentKind::Transfer:
      return "transfer";
  }
  return "?";
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::Failed:
      return "failed";
    case PlanStatus::Timeout:
      return "timeout";
    case PlanStatus::Cancelled:
      return "cancelled";
    case PlanStatus::InvalidScene:
      return "invalid_scene";
  }
  return "?";
}

}  // namespace dualarm
