#pragma once
/// The one door of the core: JSON text in, JSON text out. The CLI and the wasm module both call
/// these, so the two cannot disagree. Bad input throws InputError (the message names path and rule).

#include <string>
#include <string_view>

namespace dualarm::api {

/// {"valid": bool, "errors": ["path: rule", ...], "warnings": [...], "name": "..."}. Never throws.
std::string validate_scene(std::string_view scene_text);

/// The scene written back with every default explicit, plus the joint points of both arms at start
/// and goal and the bar's end points, for drawing: {"scene": {...}, "start": {...}, "goal": {...}}.
/// Throws InputError for an invalid scene.
std::string describe_scene(std::string_view scene_text);

/// {"valid": bool, "violations": [{"rule", "segment", "waypoint", "t", "message"}], "samples": n}.
/// Throws InputError when the scene or the plan document cannot be read.
std::string check_plan(std::string_view scene_text, std::string_view plan_text);

/// An SVG document of the scene, or of the plan's filmstrip when `plan_text` is not empty.
std::string render_svg(std::string_view scene_text, std::string_view plan_text);

/// The version string of the core ("dualarm 0.1.0").
std::string version();

}  // namespace dualarm::api
