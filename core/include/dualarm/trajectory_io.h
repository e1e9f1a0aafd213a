#pragma once
/// Writing trajectories for controllers: a JSON document shaped like ROS
/// trajectory_msgs/JointTrajectory (with the grip events and the plan's segment boundaries beside
/// it) and CSV at the trajectory's rate, each arm's joints named as the mapping onto real arms says
/// (dualarm/trajectory_mapping.h); the SVG plot of every joint is dualarm/trajectory_plot.h.

#include "dualarm/scene.h"
#include "dualarm/trajectory.h"
#include "dualarm/trajectory_mapping.h"
#include "dualarm/trajectory_plot.h"

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>

namespace dualarm {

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

}  // namespace dualarm
