#pragma once
// The time law along a path: the phase plane (s, ds/dt) under the joints' velocity and
// acceleration limits, by a forward and a backward pass. Internal to the core.

#include "dualarm/scene.h"

#include "trajectory_path.h"

#include <cstddef>
#include <vector>

namespace dualarm::timing {

// The joints' limits along the path vector (the bar's three coordinates are free).
struct Limits {
  Vec velocity;      // f * max_velocity, per path coordinate that is a joint
  Vec acceleration;  // f * max_acceleration
};

// The joints' limits of `scene`, times `fraction`.
Limits path_limits(const Scene& scene, double fraction);

// The time law along a path: x = (ds/dt)^2 on a grid of s, constant u on each interval.
struct Profile {
  std::vector<double> s;  // grid, s[0] = 0, s.back() = length
  std::vector<double> x;
  std::vector<double> t;   // time at each grid point, from 0
  std::vector<int> piece;  // the piece of interval i (s[i] to s[i+1])
  // the grid points where the path stops (its ends and its stop corners), in order: each stretch
  // between two of them is sampled in whole samples, so that a sample falls on every stop
  std::vector<std::size_t> stops;
  double duration = 0.0;
};

// The fastest time law along `path` that keeps `lim`, at rest at its ends and its stops.
Profile time_law(const Path& path, const Limits& lim);

}  // namespace dualarm::timing
