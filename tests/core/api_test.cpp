#include "support.h"

#include "dualarm/api.h"

#include "dualarm/check.h"
#include "dualarm/kinematics.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace dualarm;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using Catch::Matchers::WithinAbs;
using nlohmann::json;

namespace {

// Arms above the bar: only arm-arm contacts matter, so the hand-made motions below stay free.
constexpr const char* kScene = R"({
  "format": "dualarm-scene/1",
  "name": "api-test",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "arms_layer": "above",
  "obstacles": [{"name": "block", "polygon": [[7, 5.5], [9, 5.5], [9, 7], [7, 7]]}],
  "arms": [
    {"name": "left", "base": [3, 1], "links": [2, 2], "radius": 0.05},
    {"name": "right", "base": [7, 1], "links": [2, 2], "radius": 0.05}
  ],
  "object": {"length": 2, "radius": 0.05},
  "start": {"object": [5, 5, 0], "arms": [[1.2, 0.3], [1.9, -0.3]]},
  "goal": {"object": [5, 5, 0], "arms": [[1.0, 0.5], [2.1, -0.5]]}
})";

// The arms move from start to goal; the bar stays put.
constexpr const char* kGoodPlan = R"({
  "format": "dualarm-plan/1", "scene": "api-test", "planner": "hand", "status": "solved",
  "message": "", "seed": 0, "stats": {"time_ms": 0, "regrasps": 0},
  "segments": [{"kind": "two_arm_transit", "waypoints": [
    {"arms": [[1.2, 0.3], [1.9, -0.3]], "object": [5, 5, 0]},
    {"arms": [[1.0, 0.5], [2.1, -0.5]], "object": [5, 5, 0]}]}]
})";

// The bar lifts during a two-arm transit, which only a transfer may do.
constexpr const char* kBarMovesPlan = R"({
  "format": "dualarm-plan/1", "scene": "api-test", "planner": "hand", "status": "solved",
  "message": "", "seed": 0, "stats": {"time_ms": 0, "regrasps": 0},
  "segments": [{"kind": "two_arm_transit", "waypoints": [
    {"arms": [[1.2, 0.3], [1.9, -0.3]], "object": [5, 5, 0]},
    {"arms": [[1.1, 0.4], [2.0, -0.4]], "object": [5, 5.5, 0]},
    {"arms": [[1.0, 0.5], [2.1, -0.5]], "object": [5, 5, 0]}]}]
})";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// A coarse grid keeps a Planner-1 run of the small scenes to milliseconds.
constexpr const char* kCoarse = R"({"grid": [32, 32, 40]})";

std::string joined(const std::vector<InputIssue>& issues) {
  std::string text;
  for (const InputIssue& issue : issues) {
    if (!text.empty()) text += '\n';
    text += issue.text();
  }
  return text;
}

}  // namespace

TEST_CASE("validate accepts a good scene and reports its name", "[api]") {
  const json out = json::parse(api::validate_scene(kScene));
  CHECK(out["valid"] == true);
  CHECK(out["errors"].empty());
  CHECK(out["warnings"].empty());
  CHECK(out["name"] == "api-test");
}

TEST_CASE("validate warns about an extra key and still accepts the scene", "[api]") {
  const std::string text =
      replaced(kScene, R"("name": "api-test",)", R"("name": "api-test", "colour": "blue",)");
  const json out = json::parse(api::validate_scene(text));
  CHECK(out["valid"] == true);
  REQUIRE(out["warnings"].size() == 1);
  CHECK_THAT(out["warnings"][0].get<std::string>(), Contains("colour"));
}

TEST_CASE("validate lists every broken rule as path and rule", "[api]") {
  std::string text = replaced(kScene, R"("links": [2, 2], "radius": 0.05},
    {"name": "right")",
                              R"("links": [2, -1], "radius": 0.05},
    {"name": "right")");
  text = replaced(text, R"("length": 2,)", R"("length": 0,)");
  const json out = json::parse(api::validate_scene(text));
  CHECK(out["valid"] == false);
  CHECK(out["name"] == "api-test");  // the declared name, so a person knows which scene
  const auto errors = out["errors"].get<std::vector<std::string>>();
  CHECK(errors.size() >= 2);
  bool link = false, bar = false;
  for (const std::string& e : errors) {
    link = link || e.rfind("arms[0].links[1]: ", 0) == 0;
    bar = bar || e.rfind("object.length: ", 0) == 0;
  }
  CHECK(link);
  CHECK(bar);
}

TEST_CASE("validate never throws, whatever the text", "[api]") {
  const std::string text = GENERATE(as<std::string>{}, "", "not json", "[1, 2", "{}", "null",
                                    std::string(100, '['), R"({"name": 7})");
  std::string answer;
  REQUIRE_NOTHROW(answer = api::validate_scene(text));
  const json out = json::parse(answer);
  CHECK(out["valid"] == false);
  CHECK_FALSE(out["errors"].empty());
  CHECK(out["name"] == "");
}

TEST_CASE("describe gives the joint points of forward kinematics at start and goal", "[api]") {
  const Scene scene = parse_scene(kScene);
  const json out = json::parse(api::describe_scene(kScene));
  CHECK(out["scene"]["name"] == "api-test");
  CHECK(out["scene"]["arms"][0]["joint_limits"].size() == 2);  // defaults written out
  CHECK_THAT(out["diagonal"].get<double>(), WithinAbs(std::hypot(10.0, 8.0), 1e-12));
  for (const char* which : {"start", "goal"}) {
    const Config& c = std::string(which) == "start" ? scene.start : scene.goal;
    for (size_t i = 0; i < 2; ++i) {
      const ArmPoints p = forward_kinematics(scene.arms[i], c.arms[i]);
      const json& joints = out[which]["arms"][i];
      REQUIRE(joints.size() == 3);
      for (size_t k = 0; k < 3; ++k) {
        CHECK_THAT(joints[k][0].get<double>(), WithinAbs(p.p[k].x(), 1e-12));
        CHECK_THAT(joints[k][1].get<double>(), WithinAbs(p.p[k].y(), 1e-12));
      }
    }
    const Segment bar = bar_segment(scene.object, c.object);
    CHECK_THAT(out[which]["bar"][0][0].get<double>(), WithinAbs(bar.a.x(), 1e-12));
    CHECK_THAT(out[which]["bar"][1][0].get<double>(), WithinAbs(bar.b.x(), 1e-12));
    CHECK_THAT(out[which]["grasp_points"][1][1].get<double>(),
               WithinAbs(grasp_point(scene.object, c.object, 1).y(), 1e-12));
  }
}

TEST_CASE("describe throws InputError whose message is one line per issue", "[api]") {
  const std::string text = replaced(kScene, R"("base": [7, 1])", R"("base": [70, 1])");
  try {
    api::describe_scene(text);
    FAIL("an invalid scene was described");
  } catch (const InputError& error) {
    REQUIRE_FALSE(error.issues().empty());
    CHECK(std::string(error.what()) == joined(error.issues()));
    CHECK_THAT(error.what(), Contains("arms[1].base: "));
  }
}

TEST_CASE("check through the api gives what the path checker gives", "[api]") {
  const Scene scene = parse_scene(kScene);
  const char* plan_text = GENERATE(kGoodPlan, kBarMovesPlan);
  const CheckReport direct = check_plan(scene, parse_plan(plan_text, scene));
  const json out = json::parse(api::check_plan(kScene, plan_text));
  CHECK(out["valid"] == direct.valid);
  CHECK(out["samples"] == direct.samples);
  REQUIRE(out["violations"].size() == direct.violations.size());
  for (size_t i = 0; i < direct.violations.size(); ++i) {
    const Violation& v = direct.violations[i];
    const json& w = out["violations"][i];
    CHECK(w["rule"] == v.rule);
    CHECK(w["segment"] == v.segment);
    CHECK(w["waypoint"] == v.waypoint);
    CHECK_THAT(w["t"].get<double>(), WithinAbs(v.t, 0.0));
    CHECK(w["message"] == v.message);
  }
}

TEST_CASE("check accepts a free motion and rejects a bar that moves in a transit", "[api]") {
  const json good = json::parse(api::check_plan(kScene, kGoodPlan));
  CHECK(good["valid"] == true);
  CHECK(good["violations"].empty());
  CHECK(good["samples"].get<long>() >= 2);  // the proof evaluates both ends at least

  const json bad = json::parse(api::check_plan(kScene, kBarMovesPlan));
  CHECK(bad["valid"] == false);
  REQUIRE_FALSE(bad["violations"].empty());
  CHECK(bad["violations"][0]["rule"] == "bar-moves");
  CHECK(bad["violations"][0]["segment"] == 0);
}

TEST_CASE("check reports at most the violations asked for", "[api]") {
  CheckSettings settings;
  settings.max_violations = 1;
  const CheckReport report = api::check_plan_report(kScene, kBarMovesPlan, settings);
  CHECK_FALSE(report.valid);
  CHECK(report.violations.size() == 1);
}

TEST_CASE("check names the document of each issue", "[api]") {
  SECTION("an invalid scene") {
    const std::string scene = replaced(kScene, R"("length": 2,)", R"("length": -2,)");
    try {
      api::check_plan(scene, kGoodPlan);
      FAIL("a plan was checked against an invalid scene");
    } catch (const InputError& error) {
      CHECK_THAT(error.what(), StartsWith("scene.object.length: "));
      CHECK(std::string(error.what()) == joined(error.issues()));
    }
  }
  SECTION("a malformed plan") {
    const std::string plan =
        replaced(kGoodPlan, R"("kind": "two_arm_transit")", R"("kind": "fly")");
    try {
      api::check_plan(kScene, plan);
      FAIL("a malformed plan was checked");
    } catch (const InputError& error) {
      CHECK_THAT(error.what(), StartsWith("plan.segments[0].kind: "));
    }
  }
  SECTION("a plan that is not JSON at all") {
    try {
      api::check_plan(kScene, "{");
      FAIL("broken JSON was checked");
    } catch (const InputError& error) {
      CHECK_THAT(error.what(), StartsWith("plan"));
    }
  }
}

TEST_CASE("render through the api draws the scene or the plan", "[api]") {
  const std::string scene_svg = api::render_svg(kScene, "");
  CHECK_THAT(scene_svg, StartsWith("<?xml"));
  CHECK_THAT(scene_svg, Contains("api-test"));
  CHECK(scene_svg.find("class=\"panel\"") == std::string::npos);

  const std::string plan_svg = api::render_svg(kScene, kGoodPlan);
  CHECK_THAT(plan_svg, Contains("class=\"panel\""));
  CHECK_THAT(plan_svg, Contains("(a) start"));

  RenderSettings settings;
  settings.between_events = 0;
  const std::string two = api::render_svg_with(kScene, kGoodPlan, settings);
  CHECK_THAT(two, Contains("(b) goal"));
  CHECK_THROWS_AS(api::render_svg("{", ""), InputError);
}

TEST_CASE("version names the program and its version", "[api]") {
  CHECK_THAT(api::version(), StartsWith("dualarm "));
  CHECK(api::version().size() > std::string("dualarm ").size());
}

TEST_CASE("plan options default to the paper's settings when the text is empty or {}", "[api]") {
  for (const char* text : {"", "{}"}) {
    const api::PlanOptions options = api::read_plan_options(text);
    CHECK(options.planner == 1);
    CHECK(options.seed == 1);
    CHECK(options.time_limit_s == 60.0);
    CHECK(options.planner1.grid_x == 128);
    CHECK(options.planner1.grid_y == 128);
    CHECK(options.planner1.grid_theta == 120);
    CHECK(options.planner1.allow_regrasps);
    CHECK(options.planner1.arbitration.rule == Arbitration::MinPlusMax);
  }
}

TEST_CASE("plan options set every key they name", "[api]") {
  const api::PlanOptions options = api::read_plan_options(R"({
    "planner": 1, "grid": [32, 48, 40], "time_limit_s": 2.5, "seed": 18446744073709551615,
    "allow_regrasps": false, "arbitration": "sum", "arbitration_epsilon": 0.25,
    "closeness_cells": 3, "transit_step_deg": 6, "progress_interval_s": 0, "bar_margin_m": 0.01,
    "arm_clearance_m": 0.02, "closeness_max_turn_deg": 10, "regrasp_placement": "run_ends",
    "transit_retries": 3, "transit_shortcuts": false})");
  CHECK(options.planner1.grid_x == 32);
  CHECK(options.planner1.grid_y == 48);
  CHECK(options.planner1.grid_theta == 40);
  CHECK(options.time_limit_s == 2.5);
  CHECK(options.seed == 18446744073709551615ULL);
  CHECK_FALSE(options.planner1.allow_regrasps);
  CHECK(options.planner1.arbitration.rule == Arbitration::Sum);
  CHECK(options.planner1.arbitration.epsilon == 0.25);
  CHECK(options.planner1.closeness_cells == 3.0);
  CHECK_THAT(options.planner1.transit.step_rad, WithinAbs(6.0 * kPi / 180.0, 1e-15));
  CHECK(options.progress_interval_s == 0.0);
  CHECK(options.planner1.bar_margin_m == 0.01);
  CHECK(options.planner1.arm_clearance_m == 0.02);
  CHECK_THAT(options.planner1.closeness_max_turn_rad, WithinAbs(10.0 * kPi / 180.0, 1e-15));
  CHECK(options.planner1.regrasp_placement == RegraspPlacement::RunEnds);
  CHECK(options.planner1.transit_retries == 3);
  CHECK_FALSE(options.planner1.transit.shortcuts);
}

TEST_CASE("plan options set planner 2's keys, and the transit keys both planners share", "[api]") {
  const api::PlanOptions options = api::read_plan_options(R"({
    "planner": 2, "cgrasp_cells_per_turn": 90, "closeness_increments": 2.5,
    "glue_increments": 0, "max_jump_points": 12, "jump_max_expansions": 1000,
    "successor_order": "index", "transit_step_deg": 6, "transit_shortcuts": false})");
  CHECK(options.planner == 2);
  CHECK(options.planner2.cgrasp.cells_per_turn == 90);
  CHECK(options.planner2.cgrasp.closeness_increments == 2.5);
  CHECK(options.planner2.cgrasp.glue_increments == 0.0);
  CHECK(options.planner2.max_jump_points == 12);
  CHECK(options.planner2.transit_max_expansions == 1000);
  CHECK(options.planner2.successor_order == SuccessorOrder::Index);
  CHECK_THAT(options.planner2.transit.step_rad, WithinAbs(6.0 * kPi / 180.0, 1e-15));
  CHECK_THAT(options.planner1.transit.step_rad, WithinAbs(6.0 * kPi / 180.0, 1e-15));
  CHECK_FALSE(options.planner2.transit.shortcuts);
  CHECK_FALSE(options.planner1.transit.shortcuts);
  const api::PlanOptions defaults = api::read_plan_options("");
  CHECK(defaults.planner2.cgrasp.cells_per_turn == 120);
  CHECK(defaults.planner2.max_jump_points == 30);
  CHECK(defaults.planner2.successor_order == SuccessorOrder::GoalThenSize);
}

TEST_CASE("plan options set planner 3's keys, and the keys it shares with planners 1 and 2",
          "[api]") {
  const api::PlanOptions options = api::read_plan_options(R"({
    "planner": 3, "walk_probability": 0.5, "escape_attempts": 7, "walk_max_steps": 25,
    "max_minima": 1234567, "transit_walk_max_steps": 9, "transit_max_motions": 2000,
    "transit_goals_tried": 3, "smoothing_trials": 0, "potential_grid": 64,
    "cgrasp_cells_per_turn": 90, "closeness_increments": 2.5, "glue_increments": 0.5,
    "transit_step_deg": 6, "arbitration": "min_plus_max", "arbitration_epsilon": 0.25,
    "transit_shortcuts": false, "comfort_weight": 0, "arm_potential_weight": 1.5,
    "reach_votes_swap": false, "transit_fallback": false, "bar_potential": "control_points"})");
  CHECK(options.planner == 3);
  CHECK(options.planner3.bar_potential == Planner3Settings::BarPotentialKind::ControlPoints);
  CHECK(api::read_plan_options(R"({"bar_potential": "cobj_nf1"})").planner3.bar_potential ==
        Planner3Settings::BarPotentialKind::CobjNf1);
  CHECK(api::read_plan_options("{}").planner3.bar_potential ==
        Planner3Settings::BarPotentialKind::CobjNf1);
  CHECK(options.planner3.comfort_weight == 0.0);
  CHECK(options.planner3.arm_potential_weight == 1.5);
  CHECK_FALSE(options.planner3.reach_votes_swap);
  CHECK_FALSE(options.planner3.transit_fallback);
  const Planner3Settings& p3 = options.planner3;
  CHECK(p3.walk_probability == 0.5);
  CHECK(p3.escape_attempts == 7);
  CHECK(p3.walk_max_steps == 25);
  CHECK(p3.max_minima == 1234567);
  CHECK(p3.transit_walk_max_steps == 9);
  CHECK(p3.transit_max_motions == 2000);
  CHECK(p3.transit_goals_tried == 3);
  CHECK(p3.smoothing_trials == 0);
  CHECK(p3.potential_grid == 64);
  CHECK(p3.chain.cells_per_turn == 90);
  CHECK(p3.chain.closeness_increments == 2.5);
  CHECK(p3.chain.glue_increments == 0.5);
  CHECK_THAT(p3.transit.step_rad, WithinAbs(6.0 * kPi / 180.0, 1e-15));
  CHECK(p3.arbitration.rule == Arbitration::MinPlusMax);
  CHECK(p3.arbitration.epsilon == 0.25);
  CHECK_FALSE(p3.transit.shortcuts);
  // the shared keys still reach the other planners
  CHECK(options.planner2.cgrasp.cells_per_turn == 90);
  CHECK(options.planner1.arbitration.rule == Arbitration::MinPlusMax);
  CHECK_FALSE(options.planner2.transit.shortcuts);
  // the ends of each range are accepted
  const api::PlanOptions low = api::read_plan_options(R"({
    "walk_probability": 0, "escape_attempts": 1, "walk_max_steps": 1, "max_minima": 1,
    "transit_walk_max_steps": 1, "transit_max_motions": 1, "transit_goals_tried": 1,
    "smoothing_trials": 0, "potential_grid": 8})");
  CHECK(low.planner3.walk_probability == 0.0);
  CHECK(low.planner3.potential_grid == 8);
  const api::PlanOptions high = api::read_plan_options(R"({
    "walk_probability": 1, "escape_attempts": 1000, "walk_max_steps": 10000,
    "max_minima": 10000000, "transit_walk_max_steps": 10000, "transit_max_motions": 10000000,
    "transit_goals_tried": 100, "smoothing_trials": 100000, "potential_grid": 1024})");
  CHECK(high.planner3.walk_probability == 1.0);
  CHECK(high.planner3.max_minima == 10'000'000);
  CHECK(high.planner3.transit_max_motions == 10'000'000);
  CHECK(high.planner3.smoothing_trials == 100'000);
}

TEST_CASE("planner 3's defaults are its settings' own, and the options report them", "[api]") {
  const Planner3Settings own;
  const Planner3Settings read = api::read_plan_options("").planner3;
  CHECK(read.walk_probability == own.walk_probability);
  CHECK(read.escape_attempts == own.escape_attempts);
  CHECK(read.max_minima == own.max_minima);
  CHECK(read.chain.cells_per_turn == own.chain.cells_per_turn);
  CHECK(read.transit.step_rad == own.transit.step_rad);
  CHECK(read.arbitration.rule == own.arbitration.rule);
  CHECK(read.transit.shortcuts == own.transit.shortcuts);
  // planner3.h's defaults are the planner's to tune; docs/api.md's table is held to them by
  // tests/node/planner3.test.mjs
  const json reported = json::parse(api::normalized_plan_options(R"({"planner": 3})"));
  CHECK(reported["planner"] == 3);
  CHECK(reported["walk_probability"] == own.walk_probability);
  CHECK(reported["escape_attempts"] == own.escape_attempts);
  CHECK(reported["walk_max_steps"] == own.walk_max_steps);
  CHECK(reported["max_minima"] == own.max_minima);
  CHECK(reported["transit_walk_max_steps"] == own.transit_walk_max_steps);
  CHECK(reported["transit_max_motions"] == own.transit_max_motions);
  CHECK(reported["transit_goals_tried"] == own.transit_goals_tried);
  CHECK(reported["smoothing_trials"] == own.smoothing_trials);
  CHECK(reported["potential_grid"] == own.potential_grid);
  // A shared key reports the default of the document's planner: planner 3's here.
  CHECK(reported["cgrasp_cells_per_turn"] == own.chain.cells_per_turn);
  CHECK(reported["closeness_increments"] == own.chain.closeness_increments);
  CHECK(reported["glue_increments"] == own.chain.glue_increments);
  CHECK_THAT(reported["transit_step_deg"].get<double>(),
             WithinAbs(own.transit.step_rad * 180.0 / kPi, 1e-12));
  CHECK(reported["arbitration"] ==
        (own.arbitration.rule == Arbitration::Sum ? "sum" : "min_plus_max"));
  CHECK(reported["arbitration_epsilon"] == own.arbitration.epsilon);
  CHECK(reported["transit_shortcuts"] == own.transit.shortcuts);
  // and planner 1's for a document of planner 1
  const json first = json::parse(api::normalized_plan_options(""));
  CHECK(first["arbitration"] ==
        (Planner1Settings{}.arbitration.rule == Arbitration::Sum ? "sum" : "min_plus_max"));
  // read back, the report gives planner 3 the settings it has when the keys are left out
  const Planner3Settings again =
      api::read_plan_options(api::normalized_plan_options(R"({"planner": 3})")).planner3;
  CHECK(again.walk_probability == own.walk_probability);
  CHECK(again.transit_max_motions == own.transit_max_motions);
  CHECK(again.arbitration.rule == own.arbitration.rule);
  CHECK(again.arbitration.epsilon == own.arbitration.epsilon);
  CHECK(again.transit.shortcuts == own.transit.shortcuts);
  CHECK(again.chain.glue_increments == own.chain.glue_increments);
  CHECK(again.transit.step_rad == own.transit.step_rad);
}

TEST_CASE("bad plan options are refused with the options path and the value written", "[api]") {
  const auto [text, message] = GENERATE(table<const char*, const char*>({
      {"[1]", "options: must be an object, got array"},
      {"{", "options: "},
      {R"({"grid": [128, 128]})",
       "options.grid: must have exactly 3 entries [nx, ny, ntheta] (got 2)"},
      {R"({"grid": [2, 128, 120]})", "options.grid[0]: must be from 4 to 1024 (got 2)"},
      {R"({"grid": [128, 128, 1000]})", "options.grid[2]: must be from 8 to 720 (got 1000)"},
      {R"({"grid": [128, 128.5, 120]})", "options.grid[1]: must be an integer (got 128.5)"},
      {R"({"planner": 1.5})", "options.planner: must be an integer (got 1.5)"},
      {R"({"planner": 4})", "options.planner: unknown planner 4 (available: 1, 2, 3)"},
      {R"({"cgrasp_cells_per_turn": 7})",
       "options.cgrasp_cells_per_turn: must be from 8 to 200 (got 7)"},
      {R"({"cgrasp_cells_per_turn": 120.5})",
       "options.cgrasp_cells_per_turn: must be an integer (got 120.5)"},
      {R"({"closeness_increments": 0})", "options.closeness_increments: must be > 0 (got 0)"},
      {R"({"glue_increments": 61})", "options.glue_increments: must be at most 60 (got 61)"},
      {R"({"max_jump_points": 0})", "options.max_jump_points: must be from 1 to 100000 (got 0)"},
      {R"({"jump_max_expansions": -5})",
       "options.jump_max_expansions: must be from 1 to 100000000 (got -5)"},
      {R"({"successor_order": "random"})",
       R"(options.successor_order: must be "goal_then_size" or "index" (got "random"))"},
      {R"({"walk_probability": 1.5})", "options.walk_probability: must be from 0 to 1 (got 1.5)"},
      {R"({"walk_probability": -0.1})", "options.walk_probability: must be from 0 to 1 (got -0.1)"},
      {R"({"walk_probability": "0.8"})", "options.walk_probability: must be a number, got string"},
      {R"({"escape_attempts": 0})", "options.escape_attempts: must be from 1 to 1000 (got 0)"},
      {R"({"escape_attempts": 1001})",
       "options.escape_attempts: must be from 1 to 1000 (got 1001)"},
      {R"({"escape_attempts": 2.5})", "options.escape_attempts: must be an integer (got 2.5)"},
      {R"({"walk_max_steps": 0})", "options.walk_max_steps: must be from 1 to 10000 (got 0)"},
      {R"({"walk_max_steps": 10001})",
       "options.walk_max_steps: must be from 1 to 10000 (got 10001)"},
      {R"({"max_minima": 0})", "options.max_minima: must be from 1 to 10000000 (got 0)"},
      {R"({"max_minima": 10000001})",
       "options.max_minima: must be from 1 to 10000000 (got 10000001)"},
      {R"({"transit_walk_max_steps": 0})",
       "options.transit_walk_max_steps: must be from 1 to 10000 (got 0)"},
      {R"({"transit_walk_max_steps": 20000})",
       "options.transit_walk_max_steps: must be from 1 to 10000 (got 20000)"},
      {R"({"transit_max_motions": 0})",
       "options.transit_max_motions: must be from 1 to 10000000 (got 0)"},
      {R"({"transit_max_motions": 10000001})",
       "options.transit_max_motions: must be from 1 to 10000000 (got 10000001)"},
      {R"({"transit_goals_tried": 0})",
       "options.transit_goals_tried: must be from 1 to 100 (got 0)"},
      {R"({"transit_goals_tried": 101})",
       "options.transit_goals_tried: must be from 1 to 100 (got 101)"},
      {R"({"smoothing_trials": -1})",
       "options.smoothing_trials: must be from 0 to 100000 (got -1)"},
      {R"({"smoothing_trials": 100001})",
       "options.smoothing_trials: must be from 0 to 100000 (got 100001)"},
      {R"({"potential_grid": 7})", "options.potential_grid: must be from 8 to 1024 (got 7)"},
      {R"({"comfort_weight": -1})", "options.comfort_weight"},
      {R"({"arm_potential_weight": 101})", "options.arm_potential_weight"},
      {R"({"reach_votes_swap": 1})", "options.reach_votes_swap"},
      {R"({"transit_fallback": "yes"})", "options.transit_fallback"},
      {R"({"bar_potential": "nf2"})", "options.bar_potential"},
      {R"({"bar_potential": 1})", "options.bar_potential"},
      {R"({"potential_grid": 1025})", "options.potential_grid: must be from 8 to 1024 (got 1025)"},
      {R"({"seed": -1})", "options.seed: must be an unsigned 64-bit integer (got -1)"},
      {R"({"time_limit_s": 0})", "options.time_limit_s: must be > 0 (got 0)"},
      {R"({"time_limit_s": "10"})", "options.time_limit_s: must be a number, got string"},
      {R"({"allow_regrasps": 1})", "options.allow_regrasps: must be true or false, got number"},
      {R"({"arbitration": "max"})",
       R"(options.arbitration: must be "min_plus_max" or "sum" (got "max"))"},
      {R"({"arbitration_epsilon": 2})", "options.arbitration_epsilon: must be at most 1 (got 2)"},
      {R"({"closeness_cells": -1})", "options.closeness_cells: must be > 0 (got -1)"},
      {R"({"transit_step_deg": 0.1})",
       "options.transit_step_deg: must be from 0.5 to 30 (got 0.1)"},
      {R"({"arm_clearance_m": -0.1})", "options.arm_clearance_m: must be >= 0 (got -0.1)"},
      {R"({"closeness_max_turn_deg": 200})",
       "options.closeness_max_turn_deg: must be at most 180 (got 200)"},
      {R"({"regrasp_placement": "middle"})",
       R"(options.regrasp_placement: must be "run_ends" or "roomiest" (got "middle"))"},
      {R"({"transit_retries": 65})", "options.transit_retries: must be from 0 to 64 (got 65)"},
      {R"({"progress_interval_s": -0.5})", "options.progress_interval_s: must be >= 0 (got -0.5)"},
      {R"({"gird": [32, 32, 40]})", "options.gird: unknown key (the options are planner, grid, "},
      {R"({"seed": 1, "seed": 2})", "options.seed: "},
  }));
  CAPTURE(text);
  try {
    api::read_plan_options(text);
    FAIL("accepted");
  } catch (const InputError& error) {
    CHECK_THAT(error.what(), StartsWith(message));
  }
}

TEST_CASE("bad plan options are all reported at once", "[api]") {
  try {
    api::read_plan_options(R"({"grid": [1, 2, 3], "seed": 0.5})");
    FAIL("accepted");
  } catch (const InputError& error) {
    REQUIRE(error.issues().size() == 4);
    CHECK(error.issues()[0].path == "options.grid[0]");
    CHECK(error.issues()[3].path == "options.seed");
  }
}

TEST_CASE("the plan digest ignores timings and nothing else", "[api]") {
  const Scene scene = parse_scene(kScene);
  Plan plan = parse_plan(kGoodPlan, scene);
  plan.stats["regrasps"] = 0;
  plan.stats["time_ms"] = 12.5;
  plan.stats["bar_search_ms"] = 3.25;
  const std::string digest = plan_digest(plan);
  CHECK(digest.size() == 16);
  CHECK(digest.find_first_not_of("0123456789abcdef") == std::string::npos);

  Plan slower = plan;
  slower.stats["time_ms"] = 99.0;
  slower.stats["transit_ms"] = 1.0;
  CHECK(plan_digest(slower) == digest);

  Plan moved = plan;
  moved.segments[0].waypoints[1].arms[0][1] =
      std::nextafter(moved.segments[0].waypoints[1].arms[0][1], 9.0);
  CHECK(plan_digest(moved) != digest);
  Plan counted = plan;
  counted.stats["cells_expanded"] = 1;
  CHECK(plan_digest(counted) != digest);
  Plan reseeded = plan;
  reseeded.seed = 2;
  CHECK(plan_digest(reseeded) != digest);
  Plan renamed = plan;
  renamed.message = "x";
  CHECK(plan_digest(renamed) != digest);
}

TEST_CASE("the plan digest of a document is that of the plan it holds, however written", "[api]") {
  const Scene scene = parse_scene(kScene);
  Plan plan = parse_plan(kGoodPlan, scene);
  plan.seed = 18446744073709551615ULL;
  plan.stats["regrasps"] = 2;
  plan.segments[0].waypoints[0].arms[1][0] = 0.1 + 0.2;  // not a short decimal
  const std::string digest = plan_digest(plan);
  CHECK(api::plan_digest(write_plan(plan, 2)) == digest);
  CHECK(api::plan_digest(write_plan(plan, -1)) == digest);
  // 2 and 2.0 are the same number, and key order is not the plan's content
  std::string text = write_plan(plan, -1);
  text = replaced(text, R"("regrasps":2.0)", R"("regrasps":2)");
  text = replaced(text, R"({"format":"dualarm-plan/1",)",
                  R"({"$schema":"x","format":"dualarm-plan/1",)");
  CHECK(api::plan_digest(text) == digest);
}

TEST_CASE("the plan digest refuses what is not a plan document", "[api]") {
  CHECK_THROWS_WITH(api::plan_digest("[]"), StartsWith("plan: must be an object"));
  CHECK_THROWS_WITH(api::plan_digest(R"({"format": "dualarm-scene/1"})"),
                    StartsWith("plan.format: must be \"dualarm-plan/1\""));
  CHECK_THROWS_AS(api::plan_digest("{"), InputError);
}

TEST_CASE("build info names the build type, the compiler and the target", "[api]") {
  const json info = json::parse(api::build_info());
  CHECK(info["version"].get<std::string>() + "" != "");
  CHECK_THAT(api::version(), Contains(info["version"].get<std::string>()));
  CHECK(info["compiler"].get<std::string>().size() > 3);
#ifdef __EMSCRIPTEN__
  CHECK(info["target"] == "wasm");
#else
  CHECK(info["target"] == "native");
#endif
#ifdef NDEBUG
  CHECK(info["build_type"] != "Debug");
#endif
}

TEST_CASE("plan through the api returns the planner's plan as a compact document", "[api]") {
  const std::string scene_text = test::read_repo_file("tests/data/scenes/p1-free.json");
  const std::string text = api::plan(scene_text, kCoarse);
  CHECK(text.find('\n') == std::string::npos);
  const Scene scene = parse_scene(scene_text);
  const Plan plan = parse_plan(text, scene);
  CHECK(plan.status == PlanStatus::Solved);
  CHECK(plan.scene == "p1-free");
  CHECK(plan.seed == 1);
  CHECK(dualarm::check_plan(scene, plan).valid);
  const Plan direct = api::plan_result(scene_text, kCoarse, {}, {});
  CHECK(plan_digest(direct) == api::plan_digest(text));
  CHECK(api::plan_json(direct).find('\n') == std::string::npos);
}

TEST_CASE("plan takes the grid, the seed and the regrasp switch from its options", "[api]") {
  const std::string scene_text = test::read_repo_file("scenes/p1-wall.json");
  const Plan plan = api::plan_result(scene_text, R"({"grid": [24, 20, 16], "seed": 99})", {}, {});
  CHECK(plan.seed == 99);
  CHECK(plan.status == PlanStatus::Failed);
  CHECK_THAT(plan.message, Contains("24x20x16"));
  // `adjust` runs after the options are read: the CLI's flags override its --options file
  const Plan adjusted =
      api::plan_result(scene_text, R"({"seed": 99})", [](api::PlanOptions& o) { o.seed = 5; }, {});
  CHECK(adjusted.seed == 5);
}

TEST_CASE("plan gives a valid scene outside the planner's assumptions status invalid_scene",
          "[api]") {
  const Plan plan = api::plan_result(test::read_repo_file("scenes/figure-1.json"), "", {}, {});
  CHECK(plan.status == PlanStatus::InvalidScene);
  CHECK_FALSE(plan.message.empty());
  CHECK(plan.segments.empty());
}

TEST_CASE("planner 3 refuses a scene of 2-link arms with status invalid_scene, saying why",
          "[api]") {
  const std::string scene_text = test::read_repo_file("scenes/figure-4.json");
  const Plan plan = api::plan_result(scene_text, R"({"planner": 3, "seed": 7})", {}, {});
  CHECK(plan.status == PlanStatus::InvalidScene);
  CHECK(plan.planner == "planner3");
  CHECK(plan.seed == 7);
  CHECK_THAT(plan.message, Contains("3-link"));
  CHECK(plan.segments.empty());
  // the same through the JSON door
  const json doc = json::parse(api::plan(scene_text, R"({"planner": 3})"));
  CHECK(doc["status"] == "invalid_scene");
  CHECK_THAT(doc["message"].get<std::string>(), Contains("3-link"));
}

TEST_CASE("plan refuses a bad scene and bad options together, each path naming its document",
          "[api]") {
  const std::string bad_scene = replaced(kScene, R"("base": [7, 1])", R"("base": [70, 1])");
  try {
    api::plan(bad_scene, R"({"grid": [32, 32, 4]})");
    FAIL("planned");
  } catch (const InputError& error) {
    REQUIRE(error.issues().size() == 2);
    CHECK_THAT(error.issues()[0].path, StartsWith("scene.arms[1].base"));
    CHECK(error.issues()[1].path == "options.grid[2]");
  }
  CHECK_THROWS_WITH(api::plan("{", ""), StartsWith("scene: "));
  CHECK_THROWS_WITH(api::plan_result(kScene, "", [](api::PlanOptions& o) { o.planner = 4; }, {}),
                    "options.planner: unknown planner 4 (available: 1, 2, 3)");
}

TEST_CASE("plan's three tiers: no path is a status, input out of range is refused before planning",
          "[api]") {
  // no path: a plan with status failed, never an exception
  const std::string wall = test::read_repo_file("scenes/p1-wall.json");
  const json failed = json::parse(api::plan(wall, R"({"grid": [24, 20, 16]})"));
  CHECK(failed["status"] == "failed");
  // refused: the reader's message, and the planner never starts (no progress call)
  int calls = 0;
  const auto count = [&calls](double, std::string_view) { return ++calls > 0; };
  CHECK_THROWS_WITH(api::plan(wall, R"({"walk_probability": 1.5})", count),
                    "options.walk_probability: must be from 0 to 1 (got 1.5)");
  // the same for settings changed in C++ after reading, as the CLI's flags are
  const auto out_of_range = [](api::PlanOptions& o) {
    o.planner = 3;
    o.planner3.escape_attempts = 0;
    o.planner3.transit.step_rad = 0.0;
  };
  CHECK_THROWS_WITH(api::plan_result(wall, "", out_of_range, count),
                    "options.transit_step_deg: must be from 0.5 to 30 (got 0.0)\n"
                    "options.escape_attempts: must be from 1 to 1000 (got 0)");
  CHECK(calls == 0);
  // internal: an InternalError, apart from both (planner_run_test.cpp makes one)
  CHECK_THAT(InternalError("x").what(), StartsWith("internal error: "));
}

TEST_CASE("plan reports progress that never goes back, and cancels when told to", "[api]") {
  const std::string scene_text = test::read_repo_file("scenes/p1-half-turn.json");
  const std::string options = R"({"grid": [32, 32, 40], "progress_interval_s": 0})";
  std::vector<std::pair<double, std::string>> calls;
  const Plan plan = api::plan_result(scene_text, options, {}, [&](double f, std::string_view p) {
    calls.emplace_back(f, std::string(p));
    return true;
  });
  REQUIRE(plan.status == PlanStatus::Solved);
  REQUIRE(calls.size() >= 2);
  for (std::size_t k = 0; k < calls.size(); ++k) {
    CAPTURE(k, calls[k].first, calls[k].second);
    CHECK(calls[k].first >= 0.0);
    CHECK(calls[k].first <= 1.0);
    CHECK_FALSE(calls[k].second.empty());
    if (k > 0) CHECK(calls[k].first >= calls[k - 1].first);
  }
  CHECK(plan_digest(api::plan_result(scene_text, options, {}, {})) == plan_digest(plan));

  const std::size_t stop_at = std::max<std::size_t>(1, calls.size() / 2);
  std::size_t seen = 0;
  const Plan cancelled = api::plan_result(
      scene_text, options, {}, [&](double, std::string_view) { return ++seen < stop_at; });
  CHECK(cancelled.status == PlanStatus::Cancelled);
  CHECK(cancelled.segments.empty());
  CHECK(seen == stop_at);
}

TEST_CASE("plan_result's cancel function stops the run at its next poll, between progress calls",
          "[api]") {
  // progress at most once an hour: only the cancel function can stop the run before its end
  const std::string scene_text = test::read_repo_file("scenes/p1-half-turn.json");
  const std::string options = R"({"grid": [32, 32, 40], "progress_interval_s": 3600})";
  long progress_calls = 0;
  const auto progress = [&](double, std::string_view) { return ++progress_calls > 0; };
  long asked = 0;
  const Plan plan =
      api::plan_result(scene_text, options, {}, progress, [&] { return ++asked > 5; });
  CHECK(plan.status == PlanStatus::Cancelled);
  CHECK_THAT(plan.message, Catch::StartsWith("cancelled during the "));
  CHECK(asked == 6);
  CHECK(progress_calls == 0);
  // a cancel function that never says stop changes nothing
  const Plan whole = api::plan_result(scene_text, options, {}, progress, [] { return false; });
  CHECK(plan_digest(whole) == plan_digest(api::plan_result(scene_text, options, {}, {})));
}
