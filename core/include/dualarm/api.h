#pragma once
/// The one door of the core: JSON text in, JSON text out. The CLI and the wasm module both call
/// these, so the two cannot disagree. Bad input throws InputError (the message names path and
/// rule).

#include "dualarm/check.h"
#include "dualarm/render_svg.h"
#include "dualarm/scene_io.h"

#include <string>
#include <string_view>

namespace dualarm::api {

/// {"valid": bool, "errors": ["path: rule", ...], "warnings": [...], "name": "..."}. Never throws.
/// `name` is the scene's name, or for an invalid scene the document's `name` string when it has
/// one (else "").
std::string validate_scene(std::string_view scene_text);

/// The scene written back with every default explicit, plus the joint points of both arms at start
/// and goal and the bar's end points, for drawing: {"scene": {...}, "start": {...}, "goal": {...}}.
/// Throws InputError for an invalid scene.
std::string describe_scene(std::string_view scene_text);

/// {"valid": bool, "violations": [{"rule", "segment", "waypoint", "t", "message"}], "samples": n}.
/// Throws InputError when the scene or the plan document cannot be read.
/// In the two-document functions (this one and render_svg), every issue's path starts with the
/// document it is in: "scene.arms[1].links[2]: ...", "plan.segments[0].kind: ...", "plan: ...".
std::string check_plan(std::string_view scene_text, std::string_view plan_text);

/// An SVG document of the scene, or of the plan's filmstrip when `plan_text` is not empty.
std::string render_svg(std::string_view scene_text, std::string_view plan_text);

/// The version string of the core ("dualarm 0.1.0").
std::string version();

// The same doors with the structs and settings the CLI needs; the JSON functions above are these
// plus the conversion, so both front ends see the same result.

/// What validate_scene reports, as the reader's struct. Never throws.
SceneReadResult validate_scene_result(std::string_view scene_text);
/// The JSON text validate_scene returns for that result (`scene_text` gives the declared name).
std::string validate_result_json(const SceneReadResult& result, std::string_view scene_text);
/// The checker's report with explicit settings (the CLI's --max-violations). Throws like
/// check_plan.
CheckReport check_plan_report(std::string_view scene_text, std::string_view plan_text,
                              const CheckSettings& settings);
/// The JSON text check_plan returns for a report.
std::string check_report_json(const CheckReport& report);
/// render_svg with explicit filmstrip settings (the CLI's --columns and --between).
std::string render_svg_with(std::string_view scene_text, std::string_view plan_text,
                            const RenderSettings& settings);

}  // namespace dualarm::api
