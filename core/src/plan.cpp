#include "dualarm/plan.h"

#include <cstddef>

namespace dualarm {

// The names are literals, so each view's data ends with a NUL.
const char* to_string(SegmentKind kind) {
  return kSegmentKindNames.at(static_cast<std::size_t>(kind)).data();
}

const char* to_string(PlanStatus status) {
  return kPlanStatusNames.at(static_cast<std::size_t>(status)).data();
}

}  // namespace dualarm
