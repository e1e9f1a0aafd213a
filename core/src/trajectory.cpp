#include "dualarm/trajectory.h"

#include <stdexcept>

namespace dualarm {

Trajectory time_plan(const Scene&, const Plan&, const TrajectorySettings&) {
  throw std::logic_error("time_plan: being written");
}

Plan trajectory_as_plan(const Trajectory&, const Plan& source) {
  return source;
}

LimitUse measure_limits(const Scene&, const Trajectory&) {
  return {};
}

}  // namespace dualarm
