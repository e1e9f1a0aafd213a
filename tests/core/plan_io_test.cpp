// Reading and writing plan documents: the structure rules of `dualarm-plan/1` and the round trip.

#include "dualarm/plan_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace {

using namespace dualarm;
using Json = nlohmann::json;
using Catch::Matchers::StartsWith;

// 2-link arms named "left" and "right".
constexpr const char* kScene = R"({
  "format": "dualarm-scene/1",
  "name": "plan-io",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "obstacles": [],
  "arms": [
    {"name": "left", "base": [2.5, 0.5], "links": [2.4, 2.2]},
    {"name": "right", "base": [7.5, 0.5], "links": [2.4, 2.2]}
  ],
  "object": {"length": 3},
  "start": {"object": [5, 6.5, 0], "arms": [[1.2, 0.5], [1.9, -0.5]]},
  "goal": {"object": [5, 6, 0.3], "arms": [[1.0, 0.7], [2.0, -0.6]]}
})";

// One segment of each kind. The reader judges structure only, so the motion need not be real.
constexpr const char* kPlan = R"({
  "format": "dualarm-plan/1",
  "scene": "plan-io",
  "planner": "planner3",
  "status": "solved",
  "message": "",
  "seed": 1,
  "stats": {"time_ms": 412.0, "regrasps": 3},
  "segments": [
    {"kind": "two_arm_transit",
     "waypoints": [{"arms": [[1.2, 0.5], [1.9, -0.5]], "object": [5, 6.5, 0]},
                   {"arms": [[1.0, 0.7], [2.0, -0.6]], "object": [5, 6.5, 0]}]},
    {"kind": "transfer", "pairing": [0, 1],
     "waypoints": [{"arms": [[1.0, 0.7], [2.0, -0.6]], "object": [5, 6.5, 0]},
                   {"arms": [[1.1, 0.6], [2.1, -0.7]], "object": [5, 6.2, 0.3]}]},
    {"kind": "one_arm_transit", "arm": 1, "pairing": [1, 0],
     "waypoints": [{"arms": [[1.1, 0.6], [2.1, -0.7]], "object": [5, 6.2, 0.3]},
                   {"arms": [[1.1, 0.6], [2.0, -0.6]], "object": [5, 6.2, 0.3]},
                   {"arms": [[1.0, 0.7], [2.0, -0.6]], "object": [5, 6.2, 0.3]}]}
  ]
})";

const Scene& scene() {
  static const Scene s = parse_scene(kScene);
  return s;
}

struct Edit {
  const char* pointer;
  const char* value;  // nullptr removes the member
};

std::string edited(const std::vector<Edit>& edits) {
  Json doc = Json::parse(kPlan);
  for (const Edit& e : edits) {
    const Json::json_pointer at(e.pointer);
    if (e.value == nullptr) {
      doc.at(at.parent_pointer()).erase(at.back());
    } else {
      doc[at] = Json::parse(e.value);
    }
  }
  return doc.dump();
}

std::vector<std::string> texts(const std::vector<InputIssue>& issues) {
  std::vector<std::string> out;
  for (const InputIssue& i : issues) out.push_back(i.text());
  return out;
}

struct Case {
  std::vector<Edit> edits;
  std::string expected;  // the only error
};

}  // namespace

TEST_CASE("a plan with one segment of each kind is read field by field", "[plan_io]") {
  const PlanReadResult r = read_plan(kPlan, scene());
  CHECK(texts(r.errors).empty());
  CHECK(texts(r.warnings).empty());
  REQUIRE(r.plan.has_value());
  const Plan& p = *r.plan;
  CHECK(p.scene == "plan-io");
  CHECK(p.planner == "planner3");
  CHECK(p.status == PlanStatus::Solved);
  CHECK(p.message.empty());
  CHECK(p.seed == 1u);
  CHECK(p.stats == std::map<std::string, double>{{"regrasps", 3.0}, {"time_ms", 412.0}});
  REQUIRE(p.segments.size() == 3);
  CHECK(p.segments[0].kind == SegmentKind::TwoArmTransit);
  CHECK(p.segments[1].kind == SegmentKind::Transfer);
  CHECK(p.segments[1].pairing == std::array<int, 2>{0, 1});
  CHECK(p.segments[2].kind == SegmentKind::OneArmTransit);
  CHECK(p.segments[2].arm == 1);
  CHECK(p.segments[2].pairing == std::array<int, 2>{1, 0});
  REQUIRE(p.segments[2].waypoints.size() == 3);
  CHECK(p.segments[1].waypoints[1].arms[1] == std::vector<double>{2.1, -0.7});
  CHECK(p.segments[1].waypoints[1].object.y == 6.2);
  CHECK(p.segments[1].waypoints[1].object.theta == 0.3);
}

TEST_CASE("a plan that is not solved needs no segments and has defaults", "[plan_io]") {
  const Plan p = parse_plan(R"({"format": "dualarm-plan/1", "scene": "s", "planner": "planner1",
                                "status": "timeout"})",
                            scene());
  CHECK(p.status == PlanStatus::Timeout);
  CHECK(p.seed == 0u);
  CHECK(p.message.empty());
  CHECK(p.stats.empty());
  CHECK(p.segments.empty());
  const Plan empty = parse_plan(edited({{"/status", "\"failed\""}, {"/segments", "[]"}}), scene());
  CHECK(empty.status == PlanStatus::Failed);
}

TEST_CASE("every broken plan rule is reported with its path and rule", "[plan_io]") {
  const Case c = GENERATE(values<Case>({
      {{{"/format", "\"dualarm-plan/2\""}},
       R"(format: must be "dualarm-plan/1" (got "dualarm-plan/2"))"},
      {{{"/format", nullptr}}, "format: required key is missing"},
      {{{"/scene", nullptr}}, "scene: required key is missing"},
      {{{"/scene", "1"}}, "scene: must be a string, got number"},
      {{{"/planner", "null"}}, "planner: must be a string, got null"},
      {{{"/status", "\"done\""}},
       R"(status: must be "solved", "failed", "timeout", "cancelled", or "invalid_scene" (got "done"))"},
      {{{"/status", nullptr}}, "status: required key is missing"},
      {{{"/message", "[]"}}, "message: must be a string, got array"},
      // the seed: an unsigned 64-bit integer written as one
      {{{"/seed", "1.5"}}, "seed: must be an unsigned 64-bit integer (got 1.5)"},
      {{{"/seed", "1.0"}}, "seed: must be an unsigned 64-bit integer (got 1.0)"},
      {{{"/seed", "-1"}}, "seed: must be an unsigned 64-bit integer (got -1)"},
      {{{"/seed", "\"7\""}}, "seed: must be an unsigned 64-bit integer, got string"},
      {{{"/seed", "18446744073709551616"}},
       "seed: must be an unsigned 64-bit integer (got 1.8446744073709552e+19)"},
      // stats
      {{{"/stats", "[1]"}}, "stats: must be an object, got array"},
      {{{"/stats/time_ms", "\"fast\""}}, "stats.time_ms: must be a number, got string"},
      // segments
      {{{"/segments", nullptr}}, "segments: required key is missing for a solved plan"},
      {{{"/segments", "{}"}}, "segments: must be an array, got object"},
      {{{"/status", "\"failed\""}},
       R"(segments: only a solved plan carries segments (got 3 with status "failed"))"},
      {{{"/segments/0", "3"}}, "segments[0]: must be an object, got number"},
      {{{"/segments/0/kind", nullptr}}, "segments[0].kind: required key is missing"},
      {{{"/segments/0/kind", "\"fly\""}},
       R"(segments[0].kind: must be "two_arm_transit", "one_arm_transit", or "transfer" (got "fly"))"},
      // pairing and arm
      {{{"/segments/1/pairing", nullptr}},
       "segments[1].pairing: required key is missing for a transfer segment"},
      {{{"/segments/2/pairing", nullptr}},
       "segments[2].pairing: required key is missing for a one_arm_transit segment"},
      {{{"/segments/1/pairing", "[0, 0]"}},
       "segments[1].pairing: the two arms must hold different grasp points (got [0, 0])"},
      {{{"/segments/1/pairing", "[0, 1.5]"}},
       "segments[1].pairing[1]: must be an integer (got 1.5)"},
      {{{"/segments/1/pairing", "[0, 2]"}}, "segments[1].pairing[1]: must be 0 or 1 (got 2)"},
      {{{"/segments/1/pairing", "[-1, 1]"}}, "segments[1].pairing[0]: must be 0 or 1 (got -1)"},
      {{{"/segments/1/pairing", "[0]"}},
       "segments[1].pairing: must have exactly 2 entries (got 1)"},
      {{{"/segments/1/pairing", "\"01\""}}, "segments[1].pairing: must be an array, got string"},
      {{{"/segments/2/arm", nullptr}},
       "segments[2].arm: required key is missing for a one_arm_transit segment"},
      {{{"/segments/2/arm", "2"}}, "segments[2].arm: must be 0 or 1 (got 2)"},
      {{{"/segments/2/arm", "0.5"}}, "segments[2].arm: must be an integer (got 0.5)"},
      {{{"/segments/2/arm", "true"}}, "segments[2].arm: must be an integer, got boolean"},
      // waypoints
      {{{"/segments/0/waypoints", nullptr}}, "segments[0].waypoints: required key is missing"},
      {{{"/segments/0/waypoints",
         R"([{"arms": [[1.2, 0.5], [1.9, -0.5]], "object": [5, 6.5, 0]}])"}},
       "segments[0].waypoints: must have at least 2 waypoints (got 1)"},
      {{{"/segments/0/waypoints/1", "[]"}},
       "segments[0].waypoints[1]: must be an object, got array"},
      {{{"/segments/0/waypoints/1/object", nullptr}},
       "segments[0].waypoints[1].object: required key is missing"},
      {{{"/segments/0/waypoints/1/object", "[5, 6.5]"}},
       "segments[0].waypoints[1].object: must have exactly 3 values [x, y, theta] (got 2)"},
      {{{"/segments/0/waypoints/1/arms", "[[1.0, 0.7]]"}},
       "segments[0].waypoints[1].arms: must have exactly 2 entries (got 1)"},
      {{{"/segments/2/waypoints/2/arms/0", "[1.0, 0.7, 0.0]"}},
       "segments[2].waypoints[2].arms[0]: must have exactly 2 values, one per joint of arm "
       "'left' (got 3)"},
      {{{"/segments/1/waypoints/0/arms/1/1", "\"x\""}},
       "segments[1].waypoints[0].arms[1][1]: must be a number, got string"},
  }));
  const std::string text = edited(c.edits);
  INFO(text);
  const PlanReadResult r = read_plan(text, scene());
  CHECK_FALSE(r.plan.has_value());
  CHECK(texts(r.errors) == std::vector<std::string>{c.expected});
}

TEST_CASE("the largest seed is read exactly", "[plan_io]") {
  const Plan p = parse_plan(edited({{"/seed", "18446744073709551615"}}), scene());
  CHECK(p.seed == 18446744073709551615u);
  CHECK(Json::parse(write_plan(p)).at("seed").get<std::uint64_t>() == 18446744073709551615u);
}

TEST_CASE("plan numbers must be finite", "[plan_io]") {
  std::string text = kPlan;
  text.replace(text.find("412.0"), 5, "1e400");
  CHECK(texts(read_plan(text, scene()).errors) ==
        std::vector<std::string>{"stats.time_ms: must be a finite number (got 1e400)"});
  text = kPlan;
  text.replace(text.find("[5, 6.2, 0.3]"), 13, "[5, 6.2, 1e309]");
  CHECK(texts(read_plan(text, scene()).errors) ==
        std::vector<std::string>{
            "segments[1].waypoints[1].object[2]: must be a finite number (got 1e309)"});
}

TEST_CASE("unknown keys and fields a segment does not use are ignored with a warning",
          "[plan_io]") {
  const PlanReadResult r = read_plan(edited({{"/author", "\"me\""},
                                             {"/$schema", "\"dualarm-plan-1.schema.json\""},
                                             {"/segments/0/pairing", "[1, 0]"},
                                             {"/segments/0/arm", "0"},
                                             {"/segments/1/arm", "1"},
                                             {"/segments/1/waypoints/0/t", "0.5"}}),
                                     scene());
  REQUIRE(r.plan.has_value());
  CHECK(texts(r.warnings) == std::vector<std::string>{
                                 "author: unknown key, ignored",
                                 "segments[0].pairing: not used by a two_arm_transit segment, "
                                 "ignored",
                                 "segments[0].arm: not used by a two_arm_transit segment, ignored",
                                 "segments[1].arm: not used by a transfer segment, ignored",
                                 "segments[1].waypoints[0].t: unknown key, ignored",
                             });
  // Ignored fields keep their defaults.
  CHECK(r.plan->segments[0].pairing == std::array<int, 2>{0, 1});
  CHECK(r.plan->segments[0].arm == -1);
  CHECK(r.plan->segments[1].arm == -1);
}

TEST_CASE("every problem of a plan is reported at once", "[plan_io]") {
  const PlanReadResult r = read_plan(
      edited({{"/seed", "-3"}, {"/segments/1/pairing", "[1, 1]"}, {"/segments/2/arm", "5"}}),
      scene());
  CHECK(texts(r.errors) == std::vector<std::string>{
                               "seed: must be an unsigned 64-bit integer (got -3)",
                               "segments[1].pairing: the two arms must hold different grasp "
                               "points (got [1, 1])",
                               "segments[2].arm: must be 0 or 1 (got 5)",
                           });
  CHECK_THROWS_AS(parse_plan(edited({{"/seed", "-3"}}), scene()), InputError);
}

TEST_CASE("plan documents have the same hostile-input limits as scenes", "[plan_io]") {
  CHECK(texts(read_plan(std::string(100000, '['), scene()).errors) ==
        std::vector<std::string>{"nesting deeper than 64 levels at byte 64"});
  CHECK(texts(read_plan(std::string(17u * 1024u * 1024u, ' '), scene()).errors) ==
        std::vector<std::string>{"document is 17.0 MiB, over the 16 MiB limit"});
  const PlanReadResult bad = read_plan("{\"format\": \"dualarm-plan/1\",}", scene());
  REQUIRE(bad.errors.size() == 1);
  CHECK_THAT(bad.errors[0].text(), StartsWith("not valid JSON: "));
}

TEST_CASE("a plan written and read back is the same plan", "[plan_io]") {
  const Plan first = parse_plan(kPlan, scene());
  const int indent = GENERATE(2, -1);
  const std::string written = write_plan(first, indent);
  const PlanReadResult again = read_plan(written, scene());
  CHECK(texts(again.errors).empty());
  CHECK(texts(again.warnings).empty());
  REQUIRE(again.plan.has_value());
  const Plan& p = *again.plan;
  CHECK(p.scene == first.scene);
  CHECK(p.planner == first.planner);
  CHECK(p.status == first.status);
  CHECK(p.message == first.message);
  CHECK(p.seed == first.seed);
  CHECK(p.stats == first.stats);
  REQUIRE(p.segments.size() == first.segments.size());
  for (std::size_t k = 0; k < p.segments.size(); ++k) {
    const PlanSegment& a = p.segments[k];
    const PlanSegment& b = first.segments[k];
    CHECK(a.kind == b.kind);
    CHECK(a.pairing == b.pairing);
    CHECK(a.arm == b.arm);
    REQUIRE(a.waypoints.size() == b.waypoints.size());
    for (std::size_t w = 0; w < a.waypoints.size(); ++w) {
      CHECK(a.waypoints[w].arms == b.waypoints[w].arms);
      CHECK(a.waypoints[w].object.x == b.waypoints[w].object.x);
      CHECK(a.waypoints[w].object.y == b.waypoints[w].object.y);
      CHECK(a.waypoints[w].object.theta == b.waypoints[w].object.theta);
    }
  }
  CHECK(write_plan(p, indent) == written);
  CHECK(Json::parse(written) == plan_to_json(first));
}

TEST_CASE("the plan writer writes every field, and only the fields a kind uses", "[plan_io]") {
  Plan p;
  p.scene = "s";
  p.planner = "planner2";
  p.status = PlanStatus::InvalidScene;
  p.message = "arms[0].links[1]: link length must be > 0";
  const Json j = plan_to_json(p);
  CHECK(j.at("format") == "dualarm-plan/1");
  CHECK(j.at("status") == "invalid_scene");
  CHECK(j.at("message") == p.message);
  CHECK(j.at("seed") == 0);
  CHECK(j.at("stats") == Json::object());
  CHECK(j.at("segments") == Json::array());

  const Json solved = plan_to_json(parse_plan(kPlan, scene()));
  const Json& segments = solved.at("segments");
  CHECK_FALSE(segments[0].contains("pairing"));
  CHECK_FALSE(segments[0].contains("arm"));
  CHECK(segments[1].at("pairing") == Json::parse("[0, 1]"));
  CHECK_FALSE(segments[1].contains("arm"));
  CHECK(segments[2].at("arm") == 1);
}
