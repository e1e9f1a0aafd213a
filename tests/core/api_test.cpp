#include "dualarm/api.h"

#include "dualarm/check.h"
#include "dualarm/kinematics.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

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
  CHECK(good["samples"].get<long>() > 2);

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
