#pragma once
/// Writing trajectories for controllers: a JSON document shaped like ROS
/// trajectory_msgs/JointTrajectory (with the grip events and the plan's segment boundaries beside
/// it), CSV at the trajectory's rate, the optional mapping of each planar joint onto a named joint
/// of a real arm (`dualarm-mapping/1`, docs/trajectory-format.md), and an SVG plot of every joint.

#include "dualarm/scene.h"
#include "dualarm/trajectory.h"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dualarm {

/// One planar joint driving one joint of a real arm: real = sign * planar + offset.
struct JointMapping {
  int planar = 0;       // index of the planar joint in its arm
  std::string joint;    // the real arm's joint name
  double sign = 1.0;    // +1 or -1
  double offset = 0.0;  // rad
};

/// A real arm standing in for one planar arm: its full joint list in controller order, each joint
/// either driven by a planar joint or held at a value.
struct ArmMapping {
  std::string name;                                  // the real arm's name
  std::vector<std::string> joints;                   // every joint of the real arm, in order
  std::vector<JointMapping> mapped;                  // one per planar joint of the scene's arm
  std::vector<std::pair<std::string, double>> held;  // the other joints, at fixed values (rad)
};

struct TrajectoryMapping {
  std::array<ArmMapping, 2> arms;  // for scene arm 0 and arm 1
};

/// Reads a `dualarm-mapping/1` document for `scene` (each scene arm named by its `arm` key, every
/// planar joint mapped exactly once, every real joint mapped or held exactly once, signs +-1,
/// finite offsets and values). Throws InputError with paths starting "mapping".
TrajectoryMapping parse_mapping(std::string_view text, const Scene& scene);

/// The controller's joint names: with a mapping, each real arm's joints in order; without one,
/// "<arm name>_joint<k>" (k from 1) for both arms.
std::vector<std::string> trajectory_joint_names(const Scene& scene,
                                                const std::optional<TrajectoryMapping>& mapping);

/// `dualarm-trajectory/1`: {format, scene, rate_hz, duration, joint_names, points: [{positions,
/// velocities, accelerations, time_from_start: {sec, nanosec}}], object_poses, events, segments}.
nlohmann::json trajectory_to_json(const Scene& scene, const Trajectory& trajectory,
                                  const std::optional<TrajectoryMapping>& mapping);
std::string write_trajectory_json(const Scene& scene, const Trajectory& trajectory,
                                  const std::optional<TrajectoryMapping>& mapping, int indent = 2);

/// A header row ("time", the joint names, "<arm name>_grip" for both arms), then one row per
/// sample: time (s), every position (rad), each grip (1 closed, 0 open). %.17g numbers, "\n" ends.
std::string write_trajectory_csv(const Scene& scene, const Trajectory& trajectory,
                                 const std::optional<TrajectoryMapping>& mapping);

/// Each planar joint's position and velocity over time, its limits dashed, the grip events marked.
std::string render_trajectory_svg(const Scene& scene, const Trajectory& trajectory);

}  // namespace dualarm
