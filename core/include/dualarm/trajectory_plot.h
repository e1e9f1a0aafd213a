#pragma once
/// An SVG plot of a trajectory: every joint's position and velocity over time.

#include "dualarm/scene.h"
#include "dualarm/trajectory.h"

#include <string>

namespace dualarm {

/// Each planar joint's position and velocity over time, its limits dashed, the grip events marked.
std::string render_trajectory_svg(const Scene& scene, const Trajectory& trajectory);

}  // namespace dualarm
