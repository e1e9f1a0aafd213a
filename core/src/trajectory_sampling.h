#pragma once
// One timing run's state, and the sampling of a segment's time law at the trajectory's rate: whole
// samples per stretch between stops, transfer samples re-projected, the limits measured on the
// samples by finite differences. Internal to the core.

#include "dualarm/plan.h"
#include "dualarm/scene.h"
#include "dualarm/trajectory.h"

#include "trajectory_path.h"
#include "trajectory_profile.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace dualarm::timing {

// One segment as timed: its samples from its first to its last (both included).
struct SegmentTiming {
  std::vector<double> deviation;             // per waypoint of the plan's segment (its corners')
  std::vector<std::size_t> corner_waypoint;  // the last path's corners, as Path has them
  std::vector<double> corner_s;
  std::vector<char> corner_arc;
  std::vector<double> sample_s;  // each sample's s along the last path
  double failed_s = 0.0;         // where the last re-projection failed
  int local_relaxations = 0;
  int chord_slowings = 0;
  double chord_factor = 1.0;  // the slowing the checker's chords asked for
  double sigma = 1.0;         // the slowing asked for
  double scale = 1.0;         // the slowing applied (>= sigma, whole samples)
  bool dirty = true;
  bool certified = false;  // its samples alone pass the checker
  std::vector<TrajectorySample> samples;
};

struct Run {
  const Scene& scene;
  const Plan& plan;
  const TrajectorySettings& settings;
  Limits limits;
  std::vector<Config> boundary;  // segment s runs from boundary[s] to boundary[s + 1]
  std::vector<SegmentTiming> timing;
};

// Refuses the plan or the settings: an InputError at `path`.
[[noreturn]] void fail(const char* path, std::string message);

// "segment 3 (transfer)"
std::string segment_name(const Plan& plan, std::size_t s);

// Each arm's gripper closed on the bar during the segment.
std::array<bool, 2> grip_of(const PlanSegment& seg);

// Samples segment s's time law at the rate, slowed by timing.sigma: each stretch between two
// stops lasts whole samples. False when a transfer sample cannot be re-projected.
bool sample_segment(Run& run, std::size_t s, const Path& path, const Profile& pr,
                    long samples_before);

// The finite-difference ratios of samples [first, last] of `v`: velocity from each pair inside,
// acceleration at each sample with both neighbours inside.
LimitUse measure_range(const Scene& scene, const std::vector<TrajectorySample>& v, double rate,
                       std::size_t first, std::size_t last);

// The acceleration ratio at sample k from its two neighbours, the largest over the joints.
double acceleration_ratio_at(const Scene& scene, const std::vector<TrajectorySample>& v,
                             double rate, std::size_t k);

}  // namespace dualarm::timing
