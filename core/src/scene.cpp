#include "dualarm/scene.h"

#include "dualarm/detmath.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace dualarm {

double Arm::reach() const {
  return std::accumulate(links.begin(), links.end(), 0.0);
}

double Scene::diagonal() const {
  return (workspace.hi - workspace.lo).norm();
}

double gripper_length(const Scene& scene) {
  return std::min(0.005 * scene.object.length, 0.01);
}

double grasp_tolerance(const Scene& scene) {
  return std::min(1e-6 * scene.diagonal(), 1e-4);
}

Segment bar_segment(const Bar& bar, const Pose& pose) {
  double s = 0.0;
  double c = 0.0;
  dm::sincos(pose.theta, s, c);
  return bar_segment(bar, pose, s, c);
}

Segment bar_segment(const Bar& bar, const Pose& pose, double s, double c) {
  const Vec2 mid{pose.x, pose.y};
  const Vec2 half = 0.5 * bar.length * Vec2{c, s};
  return {mid - half, mid + half};
}

Vec2 grasp_point(const Bar& bar, const Pose& pose, int j) {
  double s = 0.0;
  double c = 0.0;
  dm::sincos(pose.theta, s, c);
  return grasp_point(bar, pose, j, s, c);
}

Vec2 grasp_point(const Bar& bar, const Pose& pose, int j, double s, double c) {
  assert(j == 0 || j == 1);
  const Vec2& g = bar.grasp_points[static_cast<std::size_t>(j)];
  return {pose.x + c * g.x() - s * g.y(), pose.y + s * g.x() + c * g.y()};
}

}  // namespace dualarm
