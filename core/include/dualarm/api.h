#pragma once
/// The one door of the core: JSON text in, JSON text out. The CLI and the wasm module both call
/// these, so the two cannot disagree. Three tiers of outcome: a plan's status (`failed` when no
/// path was found), InputError for input refused before any planning (the message names path and
/// rule), and InternalError when the core breaks its own invariant (internal_error.h).

#include "dualarm/check.h"
#include "dualarm/internal_error.h"
#include "dualarm/link.h"
#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/planner1.h"
#include "dualarm/planner2.h"
#include "dualarm/planner3.h"
#include "dualarm/render_svg.h"
#include "dualarm/scene_io.h"
#include "dualarm/settings_field.h"
#include "dualarm/trajectory.h"
#include "dualarm/trajectory_io.h"

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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

/// Plans the scene with the options (a JSON object, see docs/api.md; empty text for the
/// defaults) and returns the plan document, compact, whatever its status. `progress` is called
/// with (fraction, phase), the fraction in [0, 1] and never smaller than the one before;
/// returning false cancels (status cancelled). Throws InputError when the scene or the
/// options cannot be used, every issue's path starting with "scene" or "options"; a scene that is
/// valid but outside the planner's assumptions gives a plan with status invalid_scene.
std::string plan(std::string_view scene_text, std::string_view options_text,
                 ProgressFn progress = {});

/// plan_digest of a plan document (see plan_io.h): 16 hex digits, the same for equal plans
/// whatever their timings. Throws InputError when the text is not a dualarm-plan/1 document.
std::string plan_digest(std::string_view plan_text);

/// The version string of the core ("dualarm 0.1.0").
std::string version();

/// How this core was built, for benchmark tables:
/// {"version": "0.1.0", "build_type": "Release", "compiler": "...", "target": "native"|"wasm"}.
std::string build_info();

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

/// The planners `plan` can run, by their number in the paper (Planner 1 is its section 4).
inline constexpr std::array<int, 3> kPlanners{1, 2, 3};
// Limits of the options' grid, also the CLI's --grid.
inline constexpr int kMinGridCells = 4;     // per axis of the workspace
inline constexpr int kMaxGridCells = 1024;  // per axis of the workspace
inline constexpr int kMinThetaCells = 8;    // over a full turn
inline constexpr int kMaxThetaCells = 720;  // over a full turn (half a degree)

// The plan options that every planner shares, one row each: X(type, name, default, row, label,
// doc), as the planners' own (planner3.h); three lists for the table's order (plan_options.cpp).
#define DUALARM_PLAN_PLANNER_OPTION(X) \
  X(int, planner, 1, (planner_number()), "planner", "the planner, by its number in the paper")
#define DUALARM_PLAN_RUN_OPTIONS(X)                                                        \
  X(double, time_limit_s, 60.0, (number(Sign::Positive).with_unit("s")), "time limit (s)", \
    "seconds before the run stops with status timeout")                                    \
  X(std::uint64_t, seed, 1, (kind(Kind::Seed)), "seed",                                    \
    "the seed of every random choice, written into the plan")
#define DUALARM_PLAN_PROGRESS_OPTION(X)                                            \
  X(double, progress_interval_s, 0.05, (number(Sign::NonNegative).with_unit("s")), \
    "progress interval (s)", "seconds between two progress calls")

/// The options document of `plan`, read. The time limit is in seconds: past it the plan comes
/// back with status timeout; the seed is written into the plan, and randomized planners draw from
/// it; progress calls are at least progress_interval_s seconds apart.
struct PlanOptions {
  DUALARM_PLAN_PLANNER_OPTION(DUALARM_SETTINGS_FIELD)
  DUALARM_PLAN_RUN_OPTIONS(DUALARM_SETTINGS_FIELD)
  DUALARM_PLAN_PROGRESS_OPTION(DUALARM_SETTINGS_FIELD)
  Planner1Settings planner1{};  // planner 1's settings (grid, arbitration, ...)
  Planner2Settings planner2{};  // planner 2's (C_grasp grid, jump points, ...)
  Planner3Settings planner3{};  // planner 3's (closed-chain grid, escapes, transits, ...)
};

// The options come from one table (plan_options.cpp): each is one row with its name, planners,
// type, range, label and doc; the defaults are the settings structs'.

/// Reads an options document; empty text gives the defaults. Throws InputError with paths that
/// start with "options" ("options.grid[2]: must be from 8 to 720 (got 4)"); unknown keys are
/// errors, since a misspelt setting would otherwise be silently ignored.
PlanOptions read_plan_options(std::string_view options_text);

/// Refuses options out of range as read_plan_options does, for options built or changed in C++
/// (the CLI's flags, a caller of plan_planner1/2/3, whose settings must be in range): throws
/// InputError with one issue per setting of the chosen planner that is out of range, in the
/// document's units ("options.transit_step_deg: must be from 0.5 to 30 (got 57.29577951308232)"
/// for a transit_step_rad of 1).
void check_plan_options(const PlanOptions& options);

/// The options document read and written back with every key, in the table's order (that of
/// docs/api.md), as compact JSON: {"planner":1,"grid":[128,128,120],...}. The document's own
/// values are kept as it wrote them, and a key it leaves out gets the default of its planner (a
/// key several planners share, such as arbitration, has the default of the document's planner),
/// so that reading the result gives the planner the same settings bit for bit. Throws like
/// read_plan_options.
std::string normalized_plan_options(std::string_view options_text);

/// The table, as a JSON array of one object per option, in its order: {"name", "planners": [3],
/// "type": "planner" | "grid" | "seed" | "boolean" | "integer" | "number" | "choice", "min",
/// "max" (when bounded), "min_exclusive" (numbers), "choices" (choices and the planner), "unit"
/// (when it has one), "defaults": {"3": 0.8} (each planner's), "label", "doc"}.
std::string plan_option_schema();

/// The options' keys, in the table's order.
std::vector<std::string_view> plan_option_keys();

/// A share link (docs/link-format.md): `base + "#scene=" + payload`, carrying the scene and the
/// options text exactly as given, the same bytes as web/link.js's encodeLink. The texts are not
/// validated; throws InputError ("link: ...") for a link past the format's limits.
std::string encode_link(std::string_view scene_text, std::string_view options_text,
                        std::string_view base);

#if DUALARM_LINK_DECODER
/// The scene and options texts of a link, not yet validated (give them to the readers, which
/// prefix their messages "scene" and "options"). Native builds only: it inflates with zlib.
/// Throws InputError ("link: ...") naming what is wrong with the link.
LinkTexts decode_link(std::string_view link);
#endif

/// `plan` with the options read and then changed by `adjust` (the CLI's flags over its --options
/// file), returning the struct. Scene and options errors are reported together, as by `plan`.
/// `cancel`, when set, is asked at every poll of the planner's loops (the CLI's Ctrl-C), so that
/// a cancel does not wait for the next progress call.
Plan plan_result(std::string_view scene_text, std::string_view options_text,
                 const std::function<void(PlanOptions&)>& adjust, ProgressFn progress,
                 CancelFn cancel = {});
/// The JSON text `plan` returns for a plan (compact, one line).
std::string plan_json(const Plan& plan);

// ---- timed trajectories (issue 7) ----

/// The timed trajectory of a solved plan, as a controller reads it (docs/trajectory-format.md):
/// the `dualarm-trajectory/1` JSON document (indented) or the CSV text, each ending in a newline,
/// exactly what `dualarm export` writes. `options_text` is a JSON object (empty text for the
/// defaults): {"format": "json" | "csv", "rate_hz", "blend_deviation", "limit_fraction",
/// "mapping": {a dualarm-mapping/1 document}}. Throws InputError: paths starting with "scene",
/// "plan" (also a plan that is not solved, or one the path checker rejects, its violation
/// named), "options", "mapping" or "trajectory" (too long, or not certifiable).
std::string export_trajectory(std::string_view scene_text, std::string_view plan_text,
                              std::string_view options_text);

/// The SVG plot of the same trajectory: each planar joint's position and velocity over time, its
/// limits dashed, the grip events marked. The options are export_trajectory's (format and mapping
/// are read and checked, and do not change the plot). Throws like export_trajectory.
std::string trajectory_svg(std::string_view scene_text, std::string_view plan_text,
                           std::string_view options_text);

/// All three from one timing, for a front end that offers them together: {"json": <the JSON
/// document's text>, "csv": <the CSV text>, "svg": <the plot>}, compact, each text exactly what
/// export_trajectory and trajectory_svg return. `format` is read and checked, and changes nothing.
/// Throws like export_trajectory.
std::string trajectory_files(std::string_view scene_text, std::string_view plan_text,
                             std::string_view options_text);

enum class TrajectoryFormat { Json, Csv };

/// The options document of export_trajectory, read.
struct ExportOptions {
  TrajectoryFormat format = TrajectoryFormat::Json;
  TrajectorySettings settings{};  // rate_hz, blend_deviation, limit_fraction
  std::string mapping_text;       // a dualarm-mapping/1 document; empty for none
};

// Bounds of the export's settings, also the CLI's.
inline constexpr double kMinRateHz = 1.0;
inline constexpr double kMaxRateHz = 10000.0;
inline constexpr double kMaxBlendDeviation = 1.0;  // rad and m: a blend that leaves the path more
                                                   // than this is no longer a corner's

/// Reads an options document; empty text gives the defaults. Throws InputError with paths that
/// start with "options" (unknown keys are errors); a `mapping` is kept as text for
/// time_plan_documents, which reads it against the scene.
ExportOptions read_export_options(std::string_view options_text);

/// A trajectory with what its writers need.
struct TimedPlan {
  Scene scene;
  Trajectory trajectory;
  std::optional<TrajectoryMapping> mapping;
};

/// Reads the scene, the plan and the mapping (their issues reported together, each path starting
/// with its document), refuses a plan that is not solved or that the checker rejects, and times
/// it. Throws like export_trajectory.
TimedPlan time_plan_documents(std::string_view scene_text, std::string_view plan_text,
                              const ExportOptions& options);

/// The text export_trajectory returns for a timed plan, in `format`.
std::string trajectory_text(const TimedPlan& timed, TrajectoryFormat format);

}  // namespace dualarm::api
