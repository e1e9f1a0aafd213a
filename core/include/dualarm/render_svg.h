#pragma once
/// SVG figures: a scene, or a plan as a filmstrip of labelled snapshots like the paper's figures.

#include "dualarm/plan.h"
#include "dualarm/scene.h"

#include <string>

namespace dualarm {

struct RenderSettings {
  double panel_width_px = 320.0;  // px, width of one snapshot
  int columns = 4;                // snapshots per row of the filmstrip
  int between_events = 1;         // evenly spaced snapshots between two events
};

/// The scene: workspace, obstacles, arms at start (solid) and goal (dashed), bar at start and goal.
std::string render_scene_svg(const Scene& scene, const RenderSettings& settings = {});
/// A filmstrip: one panel per event (start, grasp, each ungrasp and regrasp, each swap, goal) and
/// evenly spaced panels between them, labelled (a), (b), ... with the event, and the bar's swept
/// trace.
std::string render_plan_svg(const Scene& scene, const Plan& plan,
                            const RenderSettings& settings = {});

}  // namespace dualarm
