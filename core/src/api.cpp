#include "dualarm/api.h"

#include "api_detail.h"
#include "dualarm/kinematics.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"
#include "json_util.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace dualarm::api {
namespace {

using detail::in_document;
using detail::is_planner;
using detail::parse_scene_of;
using detail::unknown_planner;

using nlohmann::json;

// Messages may quote bytes of the input; replace what is not UTF-8 instead of throwing on dump.
std::string dump(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

json point_json(const Vec2& p) {
  return json::array({p.x(), p.y()});
}

std::vector<std::string> issue_texts(const std::vector<InputIssue>& issues) {
  std::vector<std::string> texts;
  texts.reserve(issues.size());
  for (const InputIssue& issue : issues) texts.push_back(issue.text());
  return texts;
}

Plan parse_plan_of(std::string_view plan_text, const Scene& scene) {
  try {
    return parse_plan(plan_text, scene);
  } catch (const InputError& error) {
    throw in_document(error, "plan");
  }
}

// The document's own name, for a person to see which scene an error list belongs to.
std::string declared_name(std::string_view scene_text) {
  if (check_document_limits(scene_text)) return "";
  const json doc = json::parse(scene_text.begin(), scene_text.end(), nullptr, false);
  if (!doc.is_object()) return "";
  const auto it = doc.find("name");
  if (it == doc.end() || !it->is_string()) return "";
  const auto& name = it->get_ref<const std::string&>();
  constexpr std::size_t kMaxNameBytes = 400;  // 100 characters of up to 4 bytes
  return name.size() <= kMaxNameBytes ? name : "";
}

json configuration_json(const Scene& scene, const Config& c) {
  json arms = json::array();
  for (size_t i = 0; i < 2; ++i) {
    const ArmPoints points = forward_kinematics(scene.arms[i], c.arms[i]);
    json joints = json::array();
    for (int k = 0; k <= points.n; ++k)
      joints.push_back(point_json(points.p[static_cast<size_t>(k)]));
    arms.push_back(std::move(joints));
  }
  const Segment bar = bar_segment(scene.object, c.object);
  return {{"arms", std::move(arms)},
          {"bar", json::array({point_json(bar.a), point_json(bar.b)})},
          {"grasp_points", json::array({point_json(grasp_point(scene.object, c.object, 0)),
                                        point_json(grasp_point(scene.object, c.object, 1))})}};
}

// ---- the options of plan ----

using json_util::Issues;
using json_util::Sign;

const std::initializer_list<std::string_view> kOptionKeys = {"planner",
                                                             "grid",
                                                             "time_limit_s",
                                                             "seed",
                                                             "allow_regrasps",
                                                             "arbitration",
                                                             "arbitration_epsilon",
                                                             "bar_potential",
                                                             "closeness_cells",
                                                             "transit_step_deg",
                                                             "bar_margin_m",
                                                             "arm_clearance_m",
                                                             "closeness_max_turn_deg",
                                                             "regrasp_placement",
                                                             "transit_retries",
                                                             "transit_shortcuts",
                                                             "cgrasp_cells_per_turn",
                                                             "closeness_increments",
                                                             "glue_increments",
                                                             "max_jump_points",
                                                             "jump_max_expansions",
                                                             "successor_order",
                                                             "walk_probability",
                                                             "escape_attempts",
                                                             "walk_max_steps",
                                                             "max_minima",
                                                             "transit_walk_max_steps",
                                                             "transit_max_motions",
                                                             "transit_goals_tried",
                                                             "smoothing_trials",
                                                             "potential_grid",
                                                             "comfort_weight",
                                                             "arm_potential_weight",
                                                             "reach_votes_swap",
                                                             "transit_fallback",
                                                             "progress_interval_s"};
// In the order of the enum, so that read_choice's index casts to it.
const std::initializer_list<std::string_view> kArbitrationNames = {"min_plus_max", "sum"};
const std::initializer_list<std::string_view> kBarPotentialNames = {"control_points", "cobj_nf1"};
const std::initializer_list<std::string_view> kPlacementNames = {"run_ends", "roomiest"};
const std::initializer_list<std::string_view> kSuccessorNames = {"goal_then_size", "index"};

// Bounds past which a setting is surely a mistake; the reasons are in docs/api.md.
constexpr double kMaxEpsilon = 1.0;            // the trailing point weighs at most the leading one
constexpr double kMaxPotentialWeight = 100.0;  // a term that outweighs the bar's hundredfold
constexpr double kMaxClosenessCells = 100.0;   // beyond, "close" no longer tells postures apart
constexpr double kMinTransitStepDeg = 0.5;     // finer makes the 4-D grid too large to search
constexpr double kMaxTransitStepDeg = 30.0;    // coarser misses passages between the arms
constexpr double kMaxBarMarginM = 1.0e3;       // beyond, no workspace has a free cell
constexpr double kMaxArmClearanceM = 1.0e3;    // likewise for the arms
constexpr double kMaxTurnDeg = 180.0;          // a link cannot turn further between two steps
constexpr std::int64_t kMaxTransitRetries = 64;  // each retry is one more transit search
constexpr std::int64_t kMinCgraspCells = 8;      // per turn: 45 degrees, coarser sees no free space
constexpr std::int64_t kMaxCgraspCells = 200;  // per turn: 2 * 200^3 cells, 16 M, the memory bound
constexpr double kMaxIncrements = 60.0;        // a quarter turn of 120 cells: beyond, not "close"
constexpr std::int64_t kMaxJumpPoints = 100'000;          // each is one transit search
constexpr std::int64_t kMaxJumpExpansions = 100'000'000;  // work bound of one transit search
constexpr std::int64_t kMaxEscapeAttempts = 1'000;  // each is a walk or a transit and a descent
constexpr std::int64_t kMaxWalkSteps = 10'000;      // a walk's duration bound, in grid steps
constexpr std::int64_t kMaxMinima = 10'000'000;     // the search's work bound, in local minima
constexpr std::int64_t kMaxTransitMotions = 10'000'000;  // a transit's work bound, in motions
constexpr std::int64_t kMaxTransitGoals = 100;           // each is one more transit attempt
constexpr std::int64_t kMaxSmoothingTrials = 100'000;    // random shortcuts per subpath
constexpr std::int64_t kMinPotentialGrid = 8;            // cells along the workspace's longer side
constexpr std::int64_t kMaxPotentialGrid = 1024;         // as Planner 1's grid axes

void read_options(const json_util::Json& root, Issues& issues, PlanOptions& out) {
  using json_util::optional_member;
  if (!json_util::expect_object(root, "", issues)) return;
  json_util::refuse_unknown_keys(root, "", kOptionKeys, "options", issues);

  if (const auto* v = optional_member(root, "planner")) {
    constexpr auto kLo = std::numeric_limits<std::int64_t>::min();
    constexpr auto kHi = std::numeric_limits<std::int64_t>::max();
    if (const auto p = json_util::read_integer(*v, "planner", issues, kLo, kHi)) {
      if (is_planner(*p)) {
        out.planner = static_cast<int>(*p);
      } else {
        add_error(issues, "planner", unknown_planner(*p));
      }
    }
  }
  if (const auto* v = optional_member(root, "grid")) {
    const auto* cells = json_util::read_array(*v, "grid", issues, 3, 3, "entries [nx, ny, ntheta]");
    if (cells != nullptr) {
      const auto nx =
          json_util::read_integer((*cells)[0], "grid[0]", issues, kMinGridCells, kMaxGridCells);
      const auto ny =
          json_util::read_integer((*cells)[1], "grid[1]", issues, kMinGridCells, kMaxGridCells);
      const auto nt =
          json_util::read_integer((*cells)[2], "grid[2]", issues, kMinThetaCells, kMaxThetaCells);
      if (nx) out.planner1.grid_x = static_cast<int>(*nx);
      if (ny) out.planner1.grid_y = static_cast<int>(*ny);
      if (nt) out.planner1.grid_theta = static_cast<int>(*nt);
    }
  }
  if (const auto* v = optional_member(root, "time_limit_s")) {
    if (const auto x = json_util::read_number(*v, "time_limit_s", issues, Sign::Positive)) {
      out.time_limit_s = *x;
    }
  }
  if (const auto* v = optional_member(root, "seed")) {
    if (const auto x = json_util::read_unsigned(*v, "seed", issues)) out.seed = *x;
  }
  if (const auto* v = optional_member(root, "allow_regrasps")) {
    if (const auto b = json_util::read_boolean(*v, "allow_regrasps", issues))
      out.planner1.allow_regrasps = *b;
  }
  if (const auto* v = optional_member(root, "arbitration")) {
    if (const auto k = json_util::read_choice(*v, "arbitration", issues, kArbitrationNames)) {
      out.planner1.arbitration = static_cast<Arbitration>(*k);
      out.planner3.arbitration = static_cast<Arbitration>(*k);
    }
  }
  if (const auto* v = optional_member(root, "bar_potential")) {
    if (const auto k = json_util::read_choice(*v, "bar_potential", issues, kBarPotentialNames)) {
      out.planner3.bar_potential = static_cast<Planner3Settings::BarPotentialKind>(*k);
    }
  }
  if (const auto* v = optional_member(root, "arbitration_epsilon")) {
    const auto x = json_util::read_number_within(*v, "arbitration_epsilon", issues,
                                                 Sign::NonNegative, std::nullopt, kMaxEpsilon);
    if (x) {
      out.planner1.arbitration_epsilon = *x;
      out.planner3.arbitration_epsilon = *x;
    }
  }
  if (const auto* v = optional_member(root, "closeness_cells")) {
    const auto x = json_util::read_number_within(*v, "closeness_cells", issues, Sign::Positive,
                                                 std::nullopt, kMaxClosenessCells);
    if (x) out.planner1.closeness_cells = *x;
  }
  if (const auto* v = optional_member(root, "transit_step_deg")) {
    const auto x = json_util::read_number_within(*v, "transit_step_deg", issues, Sign::Any,
                                                 kMinTransitStepDeg, kMaxTransitStepDeg);
    if (x) {
      out.planner1.transit_step_rad = *x * kPi / 180.0;
      out.planner2.transit_step_rad = *x * kPi / 180.0;
      out.planner3.transit_step_rad = *x * kPi / 180.0;
    }
  }
  if (const auto* v = optional_member(root, "bar_margin_m")) {
    // negative asks for the default margin (half a grid step's travel)
    const auto x = json_util::read_number_within(*v, "bar_margin_m", issues, Sign::Any,
                                                 std::nullopt, kMaxBarMarginM);
    if (x) out.planner1.bar_margin_m = *x;
  }
  if (const auto* v = optional_member(root, "arm_clearance_m")) {
    const auto x = json_util::read_number_within(*v, "arm_clearance_m", issues, Sign::NonNegative,
                                                 std::nullopt, kMaxArmClearanceM);
    if (x) out.planner1.arm_clearance_m = *x;
  }
  if (const auto* v = optional_member(root, "closeness_max_turn_deg")) {
    const auto x = json_util::read_number_within(*v, "closeness_max_turn_deg", issues,
                                                 Sign::Positive, std::nullopt, kMaxTurnDeg);
    if (x) out.planner1.closeness_max_turn_rad = *x * kPi / 180.0;
  }
  if (const auto* v = optional_member(root, "regrasp_placement")) {
    if (const auto k = json_util::read_choice(*v, "regrasp_placement", issues, kPlacementNames)) {
      out.planner1.regrasp_placement =
          *k == 0 ? RegraspPlacement::RunEnds : RegraspPlacement::Roomiest;
    }
  }
  if (const auto* v = optional_member(root, "transit_retries")) {
    const auto x = json_util::read_integer(*v, "transit_retries", issues, 0, kMaxTransitRetries);
    if (x) out.planner1.transit_retries = static_cast<int>(*x);
  }
  if (const auto* v = optional_member(root, "transit_shortcuts")) {
    if (const auto b = json_util::read_boolean(*v, "transit_shortcuts", issues)) {
      out.planner1.transit_shortcuts = *b;
      out.planner2.transit_shortcuts = *b;
      out.planner3.transit_shortcuts = *b;
    }
  }
  if (const auto* v = optional_member(root, "cgrasp_cells_per_turn")) {
    const auto x = json_util::read_integer(*v, "cgrasp_cells_per_turn", issues, kMinCgraspCells,
                                           kMaxCgraspCells);
    if (x) {
      out.planner2.cgrasp.cells_per_turn = static_cast<int>(*x);
      out.planner3.chain.cells_per_turn = static_cast<int>(*x);
    }
  }
  if (const auto* v = optional_member(root, "closeness_increments")) {
    const auto x = json_util::read_number_within(*v, "closeness_increments", issues, Sign::Positive,
                                                 std::nullopt, kMaxIncrements);
    if (x) {
      out.planner2.cgrasp.closeness_increments = *x;
      out.planner3.chain.closeness_increments = *x;
    }
  }
  if (const auto* v = optional_member(root, "glue_increments")) {
    const auto x = json_util::read_number_within(*v, "glue_increments", issues, Sign::NonNegative,
                                                 std::nullopt, kMaxIncrements);
    if (x) {
      out.planner2.cgrasp.glue_increments = *x;
      out.planner3.chain.glue_increments = *x;
    }
  }
  if (const auto* v = optional_member(root, "max_jump_points")) {
    const auto x = json_util::read_integer(*v, "max_jump_points", issues, 1, kMaxJumpPoints);
    if (x) out.planner2.max_jump_points = static_cast<int>(*x);
  }
  if (const auto* v = optional_member(root, "jump_max_expansions")) {
    const auto x =
        json_util::read_integer(*v, "jump_max_expansions", issues, 1, kMaxJumpExpansions);
    if (x) out.planner2.transit_max_expansions = static_cast<long>(*x);
  }
  if (const auto* v = optional_member(root, "successor_order")) {
    if (const auto k = json_util::read_choice(*v, "successor_order", issues, kSuccessorNames)) {
      out.planner2.successor_order = static_cast<SuccessorOrder>(*k);
    }
  }
  if (const auto* v = optional_member(root, "walk_probability")) {
    const auto x =
        json_util::read_number_within(*v, "walk_probability", issues, Sign::Any, 0.0, 1.0);
    if (x) out.planner3.walk_probability = *x;
  }
  if (const auto* v = optional_member(root, "escape_attempts")) {
    const auto x = json_util::read_integer(*v, "escape_attempts", issues, 1, kMaxEscapeAttempts);
    if (x) out.planner3.escape_attempts = static_cast<int>(*x);
  }
  if (const auto* v = optional_member(root, "walk_max_steps")) {
    const auto x = json_util::read_integer(*v, "walk_max_steps", issues, 1, kMaxWalkSteps);
    if (x) out.planner3.walk_max_steps = static_cast<int>(*x);
  }
  if (const auto* v = optional_member(root, "max_minima")) {
    const auto x = json_util::read_integer(*v, "max_minima", issues, 1, kMaxMinima);
    if (x) out.planner3.max_minima = static_cast<long>(*x);
  }
  if (const auto* v = optional_member(root, "transit_walk_max_steps")) {
    const auto x = json_util::read_integer(*v, "transit_walk_max_steps", issues, 1, kMaxWalkSteps);
    if (x) out.planner3.transit_walk_max_steps = static_cast<int>(*x);
  }
  if (const auto* v = optional_member(root, "transit_max_motions")) {
    const auto x =
        json_util::read_integer(*v, "transit_max_motions", issues, 1, kMaxTransitMotions);
    if (x) out.planner3.transit_max_motions = static_cast<long>(*x);
  }
  if (const auto* v = optional_member(root, "transit_goals_tried")) {
    const auto x = json_util::read_integer(*v, "transit_goals_tried", issues, 1, kMaxTransitGoals);
    if (x) out.planner3.transit_goals_tried = static_cast<int>(*x);
  }
  if (const auto* v = optional_member(root, "smoothing_trials")) {
    const auto x = json_util::read_integer(*v, "smoothing_trials", issues, 0, kMaxSmoothingTrials);
    if (x) out.planner3.smoothing_trials = static_cast<int>(*x);
  }
  if (const auto* v = optional_member(root, "comfort_weight")) {
    const auto x = json_util::read_number_within(*v, "comfort_weight", issues, Sign::NonNegative,
                                                 std::nullopt, kMaxPotentialWeight);
    if (x) out.planner3.comfort_weight = *x;
  }
  if (const auto* v = optional_member(root, "arm_potential_weight")) {
    const auto x = json_util::read_number_within(
        *v, "arm_potential_weight", issues, Sign::NonNegative, std::nullopt, kMaxPotentialWeight);
    if (x) out.planner3.arm_potential_weight = *x;
  }
  if (const auto* v = optional_member(root, "reach_votes_swap")) {
    if (const auto b = json_util::read_boolean(*v, "reach_votes_swap", issues)) {
      out.planner3.reach_votes_swap = *b;
    }
  }
  if (const auto* v = optional_member(root, "transit_fallback")) {
    if (const auto b = json_util::read_boolean(*v, "transit_fallback", issues)) {
      out.planner3.transit_fallback = *b;
    }
  }
  if (const auto* v = optional_member(root, "potential_grid")) {
    const auto x =
        json_util::read_integer(*v, "potential_grid", issues, kMinPotentialGrid, kMaxPotentialGrid);
    if (x) out.planner3.potential_grid = static_cast<int>(*x);
  }
  if (const auto* v = optional_member(root, "progress_interval_s")) {
    const auto x = json_util::read_number(*v, "progress_interval_s", issues, Sign::NonNegative);
    if (x) out.progress_interval_s = *x;
  }
}

}  // namespace

namespace detail {

// With two documents in play, every path names its document so that "format: ..." is not ambiguous.
InputError in_document(const InputError& error, std::string_view document) {
  std::vector<InputIssue> issues = error.issues();
  for (InputIssue& issue : issues) {
    std::string path(document);
    if (!issue.path.empty() && issue.path.front() != '[') path += '.';
    issue.path = path + issue.path;
  }
  return InputError(std::move(issues));
}

Scene parse_scene_of(std::string_view scene_text) {
  try {
    return parse_scene(scene_text);
  } catch (const InputError& error) {
    throw in_document(error, "scene");
  }
}

std::string planner_list() {
  std::string names;
  for (const int p : kPlanners) {
    if (!names.empty()) names += ", ";
    names += std::to_string(p);
  }
  return names;
}

bool is_planner(std::int64_t number) {
  return std::find(kPlanners.begin(), kPlanners.end(), number) != kPlanners.end();
}

std::string unknown_planner(std::int64_t number) {
  std::string text = "unknown planner ";
  text += std::to_string(number);
  text += " (available: ";
  text += planner_list();
  text += ")";
  return text;
}

}  // namespace detail

SceneReadResult validate_scene_result(std::string_view scene_text) {
  try {
    return read_scene(scene_text);
  } catch (const InputError& error) {
    SceneReadResult result;
    result.errors = error.issues();
    return result;
  } catch (const std::exception& error) {
    // The reader reports problems as issues; anything else is still an answer, never a throw.
    SceneReadResult result;
    result.errors.push_back({"", std::string("cannot read the scene: ") + error.what()});
    return result;
  }
}

std::string validate_result_json(const SceneReadResult& result, std::string_view scene_text) {
  json out;
  out["valid"] = result.scene.has_value();
  out["errors"] = issue_texts(result.errors);
  out["warnings"] = issue_texts(result.warnings);
  try {
    out["name"] = result.scene ? result.scene->name : declared_name(scene_text);
  } catch (const std::exception&) {
    out["name"] = "";
  }
  return dump(out);
}

std::string validate_scene(std::string_view scene_text) {
  try {
    return validate_result_json(validate_scene_result(scene_text), scene_text);
  } catch (const std::exception&) {
    // out of memory while writing the answer: still an answer
    return R"({"errors":["cannot report on this scene"],"name":"","valid":false,"warnings":[]})";
  }
}

std::string describe_scene(std::string_view scene_text) {
  const Scene scene = parse_scene(scene_text);
  json out;
  out["scene"] = scene_to_json(scene);
  out["start"] = configuration_json(scene, scene.start);
  out["goal"] = configuration_json(scene, scene.goal);
  out["diagonal"] = scene.diagonal();
  return dump(out);
}

CheckReport check_plan_report(std::string_view scene_text, std::string_view plan_text,
                              const CheckSettings& settings) {
  const Scene scene = parse_scene_of(scene_text);
  const Plan plan = parse_plan_of(plan_text, scene);
  return dualarm::check_plan(scene, plan, settings);
}

std::string check_report_json(const CheckReport& report) {
  json violations = json::array();
  for (const Violation& v : report.violations) {
    violations.push_back({{"rule", v.rule},
                          {"segment", v.segment},
                          {"waypoint", v.waypoint},
                          {"t", v.t},
                          {"message", v.message}});
  }
  json out;
  out["valid"] = report.valid;
  out["violations"] = std::move(violations);
  out["samples"] = report.samples;
  return dump(out);
}

std::string check_plan(std::string_view scene_text, std::string_view plan_text) {
  return check_report_json(check_plan_report(scene_text, plan_text, CheckSettings{}));
}

std::string render_svg_with(std::string_view scene_text, std::string_view plan_text,
                            const RenderSettings& settings) {
  const Scene scene = parse_scene_of(scene_text);
  if (plan_text.empty()) return render_scene_svg(scene, settings);
  const Plan plan = parse_plan_of(plan_text, scene);
  return render_plan_svg(scene, plan, settings);
}

std::string render_svg(std::string_view scene_text, std::string_view plan_text) {
  return render_svg_with(scene_text, plan_text, RenderSettings{});
}

PlanOptions read_plan_options(std::string_view options_text) {
  PlanOptions options;
  if (options_text.empty()) return options;
  Issues issues;
  if (const std::optional<json_util::Json> doc = json_util::parse_document(options_text, issues)) {
    read_options(*doc, issues, options);
  }
  json_util::close_issues(issues);
  if (json_util::has_errors(issues)) {
    throw in_document(InputError(std::move(issues.errors)), "options");
  }
  return options;
}

std::string normalized_plan_options(std::string_view options_text) {
  // refuses what cannot be read, with its paths
  const int planner = read_plan_options(options_text).planner;
  const PlanOptions defaults;
  // A key that several planners share gives the default of the document's planner: what that
  // planner runs with when the key is left out (Planner 3 sums the ends' potentials).
  const Planner3Settings& p3 = defaults.planner3;
  const bool third = planner == 3;
  const Planner1Settings& p = defaults.planner1;
  json_util::OrderedJson out;
  out["planner"] = defaults.planner;
  out["grid"] = {p.grid_x, p.grid_y, p.grid_theta};
  out["time_limit_s"] = defaults.time_limit_s;
  out["seed"] = defaults.seed;
  out["allow_regrasps"] = p.allow_regrasps;
  const Arbitration arbitration = third ? p3.arbitration : p.arbitration;
  out["arbitration"] = arbitration == Arbitration::Sum ? "sum" : "min_plus_max";
  out["arbitration_epsilon"] = third ? p3.arbitration_epsilon : p.arbitration_epsilon;
  out["bar_potential"] = p3.bar_potential == Planner3Settings::BarPotentialKind::CobjNf1
                             ? "cobj_nf1"
                             : "control_points";
  out["closeness_cells"] = p.closeness_cells;
  out["transit_step_deg"] = (third ? p3.transit_step_rad : p.transit_step_rad) * 180.0 / kPi;
  out["bar_margin_m"] = p.bar_margin_m;
  out["arm_clearance_m"] = p.arm_clearance_m;
  out["closeness_max_turn_deg"] = p.closeness_max_turn_rad * 180.0 / kPi;
  out["regrasp_placement"] =
      p.regrasp_placement == RegraspPlacement::RunEnds ? "run_ends" : "roomiest";
  out["transit_retries"] = p.transit_retries;
  out["transit_shortcuts"] = third ? p3.transit_shortcuts : p.transit_shortcuts;
  const Planner2Settings& p2 = defaults.planner2;
  const Chain3Settings& chain = p3.chain;
  out["cgrasp_cells_per_turn"] = third ? chain.cells_per_turn : p2.cgrasp.cells_per_turn;
  out["closeness_increments"] = third ? chain.closeness_increments : p2.cgrasp.closeness_increments;
  out["glue_increments"] = third ? chain.glue_increments : p2.cgrasp.glue_increments;
  out["max_jump_points"] = p2.max_jump_points;
  out["jump_max_expansions"] = p2.transit_max_expansions;
  out["successor_order"] =
      p2.successor_order == SuccessorOrder::GoalThenSize ? "goal_then_size" : "index";
  out["walk_probability"] = p3.walk_probability;
  out["escape_attempts"] = p3.escape_attempts;
  out["walk_max_steps"] = p3.walk_max_steps;
  out["max_minima"] = p3.max_minima;
  out["transit_walk_max_steps"] = p3.transit_walk_max_steps;
  out["transit_max_motions"] = p3.transit_max_motions;
  out["transit_goals_tried"] = p3.transit_goals_tried;
  out["smoothing_trials"] = p3.smoothing_trials;
  out["potential_grid"] = p3.potential_grid;
  out["comfort_weight"] = p3.comfort_weight;
  out["arm_potential_weight"] = p3.arm_potential_weight;
  out["reach_votes_swap"] = p3.reach_votes_swap;
  out["transit_fallback"] = p3.transit_fallback;
  out["progress_interval_s"] = defaults.progress_interval_s;
  // the document's values as it wrote them: degrees converted twice might not come back exactly
  if (!options_text.empty()) {
    const auto doc = json_util::OrderedJson::parse(options_text.begin(), options_text.end());
    for (auto it = doc.begin(); it != doc.end(); ++it) out[it.key()] = it.value();
  }
  return out.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string plan_json(const Plan& plan) {
  return write_plan(plan, -1);
}

std::string plan_digest(std::string_view plan_text) {
  try {
    return plan_document_digest(plan_text);
  } catch (const InputError& error) {
    throw in_document(error, "plan");
  }
}

std::string version() {
  return std::string("dualarm ") + DUALARM_VERSION;
}

std::string build_info() {
  // CMake's Release (and RelWithDebInfo, MinSizeRel) optimize and define NDEBUG; Debug does not.
#if defined(__OPTIMIZE__) && defined(NDEBUG)
  const char* build_type = "Release";
#elif defined(__OPTIMIZE__)
  const char* build_type = "optimized with assertions";
#else
  const char* build_type = "Debug";
#endif
#if defined(__EMSCRIPTEN__)
  std::string compiler = "emscripten ";
  compiler += std::to_string(__EMSCRIPTEN_major__);
  compiler += '.';
  compiler += std::to_string(__EMSCRIPTEN_minor__);
  compiler += '.';
  compiler += std::to_string(__EMSCRIPTEN_tiny__);
  const char* target = "wasm";
#elif defined(__clang__)
  const std::string compiler = std::string("clang ") + __clang_version__;
  const char* target = "native";
#elif defined(__GNUC__)
  const std::string compiler = std::string("GCC ") + __VERSION__;
  const char* target = "native";
#else
  const std::string compiler = "unknown";
  const char* target = "native";
#endif
  json out;
  out["version"] = DUALARM_VERSION;
  out["build_type"] = build_type;
  out["compiler"] = compiler;
  out["target"] = target;
  return dump(out);
}

}  // namespace dualarm::api
