#pragma once
// Transfer samples onto their grasp points: min-norm Gauss-Newton over the closed chain of both
// arms and the bar, joints held on the stops they would pass. Internal to the core.

#include "dualarm/scene.h"

#include "trajectory_path.h"

#include <array>

namespace dualarm::timing {

// Per arm and joint: held where it is (on its stop) by the re-projection.
using Frozen = std::array<std::array<bool, kMaxLinks>, 2>;

// A transfer sample: the whole closed chain, bar included, so that the correction is smooth along
// the path even where a blend has left a stretched arm short of its grasp point. A boundary (a
// plan's waypoint, which a transit shares): the bar held first, so that the transit keeps it.
bool project_config(const Scene& scene, Config& c, std::array<int, 2> pairing, Frozen& frozen,
                    bool hold_bar_first = false);

// The path's velocity v (path vector) made tangent to the closure at c: the frozen joints still,
// then v - J^T (J J^T)^-1 J v, which is how the re-projection carries the path's motion.
void project_velocity(const Scene& scene, const Config& c, std::array<int, 2> pairing,
                      const Frozen& frozen, Vec& v);

}  // namespace dualarm::timing
