#pragma once
/// The scene model of `dualarm-scene/1`: constant data that every part of the core reads.

#include "dualarm/geometry.h"

#include <array>
#include <string>
#include <vector>

namespace dualarm {

constexpr int kMaxLinks = 8;

/// m: two bodies collide when they come within this of each other (scene format: in favour of
/// collision, so that touching is colliding and rounding cannot make contact look free).
constexpr double kContactEpsilon = 1e-9;
/// m: the longest side a workspace may have (scene format); the absolute tolerances below are then
/// far above double rounding everywhere in it.
constexpr double kMaxWorkspaceSide = 1000.0;

enum class ArmsLayer { Same, Above };

/// A joint without stop (`limited == false`) turns freely; otherwise lo <= q <= hi.
struct JointLimit {
  bool limited = false;
  double lo = 0.0;  // rad
  double hi = 0.0;  // rad
};

struct Arm {
  std::string name;
  Vec2 base{0.0, 0.0};                   // m
  std::vector<double> links;             // m, 2 to kMaxLinks lengths
  double radius = 0.0;                   // m, every link is a capsule of this radius
  std::vector<JointLimit> limits;        // one per joint
  std::vector<double> max_velocity;      // rad/s, one per joint
  std::vector<double> max_acceleration;  // rad/s^2, one per joint

  int joints() const { return static_cast<int>(links.size()); }
  double reach() const;  // m, sum of the link lengths
};

struct Obstacle {
  std::string name;
  std::vector<Vec2> polygon;  // m, simple, either orientation
  Aabb box{};                 // m, derived from polygon by the reader
};

/// The movable bar AB, a capsule of `radius` around a segment of `length`.
struct Bar {
  double length = 1.0;                                                // m
  double radius = 0.0;                                                // m
  std::array<Vec2, 2> grasp_points{Vec2{-0.5, 0.0}, Vec2{0.5, 0.0}};  // m, in the bar frame
};

/// Bar pose: midpoint and direction from A to B.
struct Pose {
  double x = 0.0;      // m
  double y = 0.0;      // m
  double theta = 0.0;  // rad, not reduced modulo 2 pi
};

/// A configuration of the whole system: both arms' joint values and the bar pose.
struct Config {
  std::array<std::vector<double>, 2> arms;  // rad
  Pose object{};
};

struct Scene {
  std::string name = "scene";
  std::string description;
  Aabb workspace{};  // m; the rectangle is a wall
  ArmsLayer arms_layer = ArmsLayer::Same;
  std::vector<Obstacle> obstacles;
  std::array<Arm, 2> arms;
  Bar object{};
  Config start{};
  Config goal{};

  double diagonal() const;  // m, length of the workspace diagonal
};

/// m, the gripper length g = min(0.005 L, 0.01 m) (scene format): the last radius_arm +
/// radius_object + g of an arm's last link is exempt from collision with the bar, and an effector
/// stays within g of its grasp point between a transfer's waypoints.
double gripper_length(const Scene& scene);
/// m, how far an effector may be from its grasp point at a waypoint: min(1e-6 of the workspace
/// diagonal, 1e-4 m) (plan format, rule 3).
double grasp_tolerance(const Scene& scene);

/// Bar end points A and B at a pose.
Segment bar_segment(const Bar& bar, const Pose& pose);
/// The same with sin and cos of pose.theta given (dm::sincos's, for the same bits).
Segment bar_segment(const Bar& bar, const Pose& pose, double sin_theta, double cos_theta);
/// Grasp point j (0 or 1) in the world at a pose.
Vec2 grasp_point(const Bar& bar, const Pose& pose, int j);
/// The same with sin and cos of pose.theta given (dm::sincos's, for the same bits).
Vec2 grasp_point(const Bar& bar, const Pose& pose, int j, double sin_theta, double cos_theta);

}  // namespace dualarm
