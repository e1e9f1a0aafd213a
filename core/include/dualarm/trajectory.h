#pragma once
/// Timed trajectories from plans: both arms on one clock, every joint within its max_velocity and
/// max_acceleration, a stop at every segment boundary (so at every grasp and release), and as fast
/// as the limits allow along the path in between. The path's corners are blended by arcs that
/// leave it by at most `blend_deviation`; the time law along the blended path comes from a
/// forward-backward pass over its phase plane (s, ds/dt). Transfer samples are re-projected by
/// inverse kinematics so both effectors are on their grasp points, and the resampled trajectory,
/// read as a plan, must pass the path checker.
///
/// How (core/src/trajectory*.cpp):
/// - Each segment of the plan is timed on its own, from rest to rest, in the path vector of both
///   arms' joints then the bar's (x, y, theta). Repeated waypoints are dropped.
/// - Corners: an interior waypoint is blended by a circular arc (Kunz and Stilman, "Time-optimal
///   trajectory generation for path following with bounded acceleration and velocity", 2012):
///   blend length l = min(|q_i - q_i-1| / 2, |q_i+1 - q_i| / 2, delta sin(a/2) / (1 - cos(a/2)))
///   for the angle a between the two lines and the corner's deviation delta, radius l / tan(a/2).
///   A corner flatter than 1e-6 rad needs no arc; a reversal (a within 1e-6 of pi) or delta = 0
///   is a stop.
/// - Time law: s is cut into about 2000 intervals per segment (at least 2 per piece, at most
///   0.005 rad of turn per interval on an arc). The limit curve x_max(s) = (ds/dt)^2 comes from
///   |q_j'| sqrt(x) <= f v_j and from |q_j' u + q_j'' x| <= f a_j (u = d2s/dt2, f =
///   limit_fraction; only the joints are bound); a forward pass takes the largest u, a backward
///   pass the smallest, x = 0 at both ends and at stops. dt = 2 ds / (sqrt(x_i) + sqrt(x_i+1)),
///   u constant on each interval.
/// - Sampling at k / rate_hz: each stretch between two stops is slowed uniformly (by >= 1, which
///   only lowers velocities and accelerations) to whole samples, so a sample falls on every stop
///   and segments share their boundary samples. Positions from the path at s(t); velocities
///   q' ds/dt / scale (in a transfer made tangent to the closure, v - J^T (J J^T)^-1 J v, as the
///   re-projection carries them) and accelerations (q' u + q'' x) / scale^2 of the path, both
///   exactly 0 at the samples at rest (segment ends and stops).
/// - Re-projection: every transfer sample is moved onto its grasp points by min-norm
///   Gauss-Newton, q += J^T (J J^T)^-1 (target - fk(q)), to 1e-12 of the workspace diagonal, over
///   the whole closed chain (both arms' joints and the bar's pose, 4 equations) from the path's
///   values: a blend near a stretched arm can leave a grasp point out of that arm's reach at the
///   path's bar pose, and a correction of the arms alone there and of the chain elsewhere would
///   jump between the two. A joint the correction pushes past its stop is held on it and the rest
///   of the chain makes up for it. The plan's waypoints at segment boundaries are re-projected
///   with the bar held (unchanged when already closed to that tolerance), so transits keep it.
///   In every transit the bar, and in a one-arm transit the arm that holds, stay exactly as
///   planned.
/// - Limits measured: after sampling a segment, measure_limits' finite differences over its
///   samples; while a ratio exceeds 1 the segment is slowed by max(velocity ratio, sqrt
///   (acceleration ratio)) * 1.01 and resampled (TrajectorySegment::time_scale). The acceleration
///   at each boundary sample, across two segments, slows both when it exceeds.
/// - Certify: each newly timed segment's samples are checked by check_plan (start and goal rules
///   aside); the corners nearest every violation (or a failed re-projection) have their deviation
///   halved, to 0 below 1/64 of blend_deviation, and after 24 such rounds a segment's corners are
///   halved all together. Where no corner near a violation has an arc that halving would narrow,
///   the checker objects to its straight chords between two samples: the segment is slowed by
///   1.25 (shorter chords), at most 4 times, before its blends are halved all together. Last,
///   trajectory_as_plan of the whole must pass check_plan.

#include "dualarm/check.h"
#include "dualarm/plan.h"
#include "dualarm/scene.h"

#include <array>
#include <string>
#include <vector>

namespace dualarm {

struct TrajectorySettings {
  double rate_hz = 100.0;  // samples per second, from 1 to 10000; every segment lasts whole samples
  // How far (joint rad and bar m/rad together, 0 to 1) a corner's blend may leave the path; 0 stops
  // at every waypoint. Where the checker rejects a segment's blended samples, the blends nearest
  // the violation are halved and the segment retimed, down to 0 (the path itself).
  double blend_deviation = 0.02;
  // The fraction of each joint's limits the profile aims at, leaving the rest to the re-projection;
  // the samples are then measured and the segment slowed until they keep the limits themselves.
  // More than 0, at most 1.
  double limit_fraction = 0.95;
  long max_samples = 2'000'000;  // a longer trajectory is refused; at least 2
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
  double start_time = 0.0;  // s
  double end_time = 0.0;    // s
  // the largest deviation its corners' blends were finally built with (the setting for a segment
  // of 2 waypoints, which has no corner)
  double blend_deviation = 0.0;
  // >= 1: how much the profile was slowed in all (whole samples per stretch, measured limits)
  double time_scale = 1.0;
  // corners whose blend was narrowed (or made a stop) because the checker or the re-projection
  // objected to it
  int relaxed_corners = 0;
};

struct TrajectorySample {
  double time = 0.0;  // s, k / rate_hz
  Config config;      // joint positions and bar pose (both re-projected in transfers)
  std::array<std::vector<double>, 2> velocity;      // rad/s, per arm and joint
  std::array<std::vector<double>, 2> acceleration;  // rad/s^2 (0 at rest)
  // each arm's gripper closed on the bar; a boundary sample has the grip of the segment it begins
  std::array<bool, 2> holding{false, false};
};

struct Trajectory {
  std::string scene;
  double rate_hz = 100.0;
  double duration = 0.0;                  // s, the last sample's time
  std::vector<TrajectorySample> samples;  // at k / rate_hz, k = 0, 1, ...
  std::vector<TrajectoryEvent> events;    // in time order, arm 0 before arm 1 at one time
  std::vector<TrajectorySegment> segments;
};

/// The timed trajectory of a solved plan. Throws InputError: "plan.status: must be solved to be
/// timed (got ...)", "plan: rejected by the path checker at ..." (its first violation named),
/// "settings: ..." for settings out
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
