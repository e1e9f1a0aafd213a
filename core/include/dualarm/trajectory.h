#pragma once
/// Timed trajectories from plans: both arms on one clock, every joint within its max_velocity and
/// max_acceleration, a stop at every segment boundary (so at every grasp and release), and as fast
/// as the limits allow along the path in between. The path's corners are blended by arcs that
/// leave it by at most `blend_deviation`; the time law along the blended path comes from a
/// forward-backward pass over its phase plane (s, ds/dt). Transfer samples are re-projected by
/// inverse kinematics so both effectors are on their grasp points, and the resampled trajectory,
/// read as a plan, must pass the path checker.

#include "dualarm/check.h"
#include "dualarm/plan.h"
#include "dualarm/scene.h"

#include <array>
#include <string>
#include <vector>

namespace dualarm {

struct TrajectorySettings {
  double rate_hz = 100.0;  // samples per second, from 1 to 10000; every segment lasts whole samples
  // How far (joint rad and bar m/rad together) a corner's blend may leave the path; 0 stops at
  // every waypoint. A segment whose blended samples the checker rejects is retimed with the
  // deviation halved, down to 0 (the path itself).
  double blend_deviation = 0.02;
  // The fraction of each joint's limits the profile aims at, leaving the rest to the re-projection;
  // the samples are then measured and the segment slowed until they keep the limits themselves.
  double limit_fraction = 0.95;
  long max_samples = 2'000'000;  // a longer trajectory is refused
};

enum class GripKind { Grasp, Release };

/// An arm closing or opening its gripper; both arms stand still then.
struct TrajectoryEvent {
  double time = 0.0;  // s
  long sample = 0;    // index in Trajectory::samples
  int arm = 0;        // 0 or 1
  GripKind kind = GripKind::Grasp;
  int grasp_point = 0;  // the bar's grasp point the arm takes or leaves
};

/// One segment of the source plan, as timed.
struct TrajectorySegment {
  SegmentKind kind = SegmentKind::TwoArmTransit;
  std::array<int, 2> pairing{0, 1};
  int arm = -1;
  long first_sample = 0;  // the segment runs from samples[first_sample] to samples[last_sample]
  long last_sample = 0;
  double start_time = 0.0;       // s
  double end_time = 0.0;         // s
  double blend_deviation = 0.0;  // the deviation its blends were finally built with
  double time_scale = 1.0;       // >= 1: how much the profile was slowed to keep the limits
};

struct TrajectorySample {
  double time = 0.0;  // s, k / rate_hz
  Config config;      // joint positions (re-projected in transfers) and the bar pose
  std::array<std::vector<double>, 2> velocity;      // rad/s, per arm and joint
  std::array<std::vector<double>, 2> acceleration;  // rad/s^2
  std::array<bool, 2> holding{false, false};        // each arm's gripper closed on the bar
};

struct Trajectory {
  std::string scene;
  double rate_hz = 100.0;
  double duration = 0.0;                  // s, the last sample's time
  std::vector<TrajectorySample> samples;  // at k / rate_hz, k = 0, 1, ...
  std::vector<TrajectoryEvent> events;    // in time order, arm 0 before arm 1 at one time
  std::vector<TrajectorySegment> segments;
};

/// The timed trajectory of a solved plan. Throws InputError: "plan: ..." for a plan that is not
/// solved or that the checker rejects (its first violation named), "settings: ..." for settings out
/// of range, "trajectory: ..." when the trajectory would exceed max_samples or its resampled path
/// is rejected by the checker even without blends.
Trajectory time_plan(const Scene& scene, const Plan& plan, const TrajectorySettings& settings = {});

/// The trajectory's samples read as a plan: the source's segments, each with one waypoint per
/// sample. This is what time_plan certifies with the checker.
Plan trajectory_as_plan(const Trajectory& trajectory, const Plan& source);

/// How close the samples come to the limits, measured by finite differences of the positions:
/// velocity (q[k+1] - q[k]) * rate, acceleration (q[k+1] - 2 q[k] + q[k-1]) * rate^2, each divided
/// by the joint's limit. A trajectory keeps its limits when both ratios are at most 1.
struct LimitUse {
  double velocity = 0.0;      // the largest ratio over all samples and joints
  double acceleration = 0.0;  // the largest ratio
  int arm = -1;               // where the larger of the two is, -1 for no motion
  int joint = -1;
  long sample = -1;
};
LimitUse measure_limits(const Scene& scene, const Trajectory& trajectory);

}  // namespace dualarm
