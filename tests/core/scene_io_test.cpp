// Reading and writing scene documents: every rule and default of `dualarm-scene/1`, hostile input,
// and the round trip.

#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace dualarm;
using Json = nlohmann::json;
using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;

// A valid scene that every table row breaks in one place.
constexpr const char* kBase = R"({
  "format": "dualarm-scene/1",
  "name": "table-base",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "obstacles": [{"name": "block", "polygon": [[4, 3], [6, 3], [6, 4.5], [4, 4.5]]}],
  "arms": [
    {"name": "left", "base": [2.5, 0.5], "links": [2.4, 2.2]},
    {"name": "right", "base": [7.5, 0.5], "links": [2.4, 2.2]}
  ],
  "object": {"length": 3},
  "start": {"object": [5, 6.5, 0], "arms": [[1.2, 0.5], [1.9, -0.5]]},
  "goal": {"object": [5, 6, 0.3], "arms": [[1.0, 0.7], [2.0, -0.6]]}
})";

// Sets the value at a JSON pointer; a null value removes the member.
struct Edit {
  const char* pointer;
  const char* value;
};

std::string edited(const std::vector<Edit>& edits) {
  Json doc = Json::parse(kBase);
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

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::filesystem::path data_scenes_dir() {
  return std::filesystem::path(DUALARM_SOURCE_DIR) / "tests" / "data" / "scenes";
}

std::vector<std::string> texts(const std::vector<InputIssue>& issues) {
  std::vector<std::string> out;
  for (const InputIssue& i : issues) out.push_back(i.text());
  return out;
}

// A ceiling against hangs and quadratic work, far above the milliseconds these take.
constexpr auto kHostileCeiling = std::chrono::seconds(2);

struct Timed {
  SceneReadResult result;
  std::chrono::steady_clock::duration elapsed;
};

Timed timed_read(const std::string& text) {
  const auto t0 = std::chrono::steady_clock::now();
  SceneReadResult r = read_scene(text);
  return {std::move(r), std::chrono::steady_clock::now() - t0};
}

void require_same(const Scene& a, const Scene& b) {
  CHECK(a.name == b.name);
  CHECK(a.description == b.description);
  CHECK(a.workspace.lo == b.workspace.lo);
  CHECK(a.workspace.hi == b.workspace.hi);
  CHECK(a.arms_layer == b.arms_layer);
  REQUIRE(a.obstacles.size() == b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    CHECK(a.obstacles[i].name == b.obstacles[i].name);
    CHECK(a.obstacles[i].polygon == b.obstacles[i].polygon);
    CHECK(a.obstacles[i].box.lo == b.obstacles[i].box.lo);
    CHECK(a.obstacles[i].box.hi == b.obstacles[i].box.hi);
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& x = a.arms[i];
    const Arm& y = b.arms[i];
    CHECK(x.name == y.name);
    CHECK(x.base == y.base);
    CHECK(x.links == y.links);
    CHECK(x.radius == y.radius);
    REQUIRE(x.limits.size() == y.limits.size());
    for (std::size_t j = 0; j < x.limits.size(); ++j) {
      CHECK(x.limits[j].limited == y.limits[j].limited);
      CHECK(x.limits[j].lo == y.limits[j].lo);
      CHECK(x.limits[j].hi == y.limits[j].hi);
    }
    CHECK(x.max_velocity == y.max_velocity);
    CHECK(x.max_acceleration == y.max_acceleration);
  }
  CHECK(a.object.length == b.object.length);
  CHECK(a.object.radius == b.object.radius);
  CHECK(a.object.grasp_points == b.object.grasp_points);
  for (const auto& [c, d] : {std::pair{&a.start, &b.start}, std::pair{&a.goal, &b.goal}}) {
    CHECK(c->arms == d->arms);
    CHECK(c->object.x == d->object.x);
    CHECK(c->object.y == d->object.y);
    CHECK(c->object.theta == d->object.theta);
  }
}

struct Case {
  std::vector<Edit> edits;
  std::string expected;  // the first error
  std::size_t count;     // number of errors
};

}  // namespace

TEST_CASE("the base document of the rule table is a valid scene", "[scene_io]") {
  const SceneReadResult r = read_scene(kBase);
  CHECK(texts(r.errors).empty());
  CHECK(texts(r.warnings).empty());
  REQUIRE(r.scene.has_value());
  CHECK(r.scene->name == "table-base");
}

TEST_CASE("every broken scene rule is reported with its path and rule", "[scene_io]") {
  const Case c = GENERATE(values<Case>({
      // format, name, description, $schema
      {{{"/format", "\"dualarm-scene/2\""}},
       R"(format: must be "dualarm-scene/1" (got "dualarm-scene/2"))",
       1},
      {{{"/format", nullptr}}, "format: required key is missing", 1},
      {{{"/format", "1"}}, R"(format: must be "dualarm-scene/1", got number)", 1},
      {{{"/name", "\"\""}}, "name: must be 1 to 100 characters (got 0)", 1},
      {{{"/name", "7"}}, "name: must be a string, got number", 1},
      {{{"/description", "[]"}}, "description: must be a string, got array", 1},
      {{{"/$schema", "5"}}, "$schema: must be a string, got number", 1},
      // workspace
      {{{"/workspace", nullptr}}, "workspace: required key is missing", 1},
      {{{"/workspace", "[0, 0, 10, 8]"}}, "workspace: must be an object, got array", 1},
      {{{"/workspace/min", nullptr}}, "workspace.min: required key is missing", 1},
      {{{"/workspace/min", "[0, 0, 0]"}}, "workspace.min: must have exactly 2 values (got 3)", 1},
      {{{"/workspace/max/1", "\"8\""}}, "workspace.max[1]: must be a number, got string", 1},
      {{{"/workspace/max", "[10, 0]"}},
       "workspace: min must be < max on both axes (got min [0, 0], max [10, 0])",
       1},
      {{{"/workspace/min", "[10, 0]"}},
       "workspace: min must be < max on both axes (got min [10, 0], max [10, 8])",
       1},
      {{{"/workspace/min", "[-1e10, -1e10]"}, {"/workspace/max", "[1e10, 1e10]"}},
       "workspace: each side must be at most 1000 m (got 2e+10 by 2e+10 m)",
       1},
      {{{"/workspace/max", "[1000.5, 8]"}},
       "workspace: each side must be at most 1000 m (got 1000.5 by 8 m)",
       1},
      // arms_layer
      {{{"/arms_layer", "\"below\""}}, R"(arms_layer: must be "same" or "above" (got "below"))", 1},
      {{{"/arms_layer", "true"}}, R"(arms_layer: must be "same" or "above", got boolean)", 1},
      // obstacles
      {{{"/obstacles", nullptr}}, "obstacles: required key is missing", 1},
      {{{"/obstacles", "{}"}}, "obstacles: must be an array, got object", 1},
      {{{"/obstacles/0", "[]"}}, "obstacles[0]: must be an object, got array", 1},
      {{{"/obstacles/0/name", "3"}}, "obstacles[0].name: must be a string, got number", 1},
      {{{"/obstacles/0/polygon", nullptr}}, "obstacles[0].polygon: required key is missing", 1},
      {{{"/obstacles/0/polygon", "[[4, 3], [6, 3]]"}},
       "obstacles[0].polygon: must have 3 to 1000 vertices (got 2)",
       1},
      {{{"/obstacles/0/polygon", "[[4, 3], [6, 4.5], [6, 3], [4, 4.5]]"}},
       "obstacles[0].polygon: must be a simple polygon: edges may not cross, touch or fold back, "
       "and the area may not be zero",
       1},
      {{{"/obstacles/0/polygon", "[[4, 3], [6, 3], [8, 3]]"}},
       "obstacles[0].polygon: must be a simple polygon: edges may not cross, touch or fold back, "
       "and the area may not be zero",
       1},
      {{{"/obstacles/0/polygon/1", "[6]"}},
       "obstacles[0].polygon[1]: must have exactly 2 values (got 1)",
       1},
      {{{"/obstacles/0/polygon/2/0", "null"}},
       "obstacles[0].polygon[2][0]: must be a number, got null",
       1},
      // arms
      {{{"/arms", nullptr}}, "arms: required key is missing", 1},
      {{{"/arms", "[]"}}, "arms: must have exactly 2 entries (got 0)", 1},
      {{{"/arms/1", "\"right\""}}, "arms[1]: must be an object, got string", 1},
      {{{"/arms/0/name", "false"}}, "arms[0].name: must be a string, got boolean", 1},
      {{{"/arms/0/base", nullptr}}, "arms[0].base: required key is missing", 1},
      {{{"/arms/0/base", "[12, 0.5]"}},
       "arms[0].base: must be inside the workspace (got [12, 0.5], workspace [0, 0] to [10, 8])",
       1},
      {{{"/arms/1/base", "[7.5, -0.1]"}},
       "arms[1].base: must be inside the workspace (got [7.5, -0.1], workspace [0, 0] to [10, "
       "8])",
       1},
      {{{"/arms/1/links", nullptr}}, "arms[1].links: required key is missing", 1},
      {{{"/arms/1/links", "[2.4]"}}, "arms[1].links: must have 2 to 8 links (got 1)", 1},
      {{{"/arms/1/links", "[1, 1, 1, 1, 1, 1, 1, 1, 1]"}},
       "arms[1].links: must have 2 to 8 links (got 9)",
       1},
      {{{"/arms/1/links/1", "0"}}, "arms[1].links[1]: link length must be > 0 (got 0)", 1},
      {{{"/arms/0/links/0", "-2.4"}}, "arms[0].links[0]: link length must be > 0 (got -2.4)", 1},
      {{{"/arms/0/links/0", "\"2.4\""}}, "arms[0].links[0]: must be a number, got string", 1},
      {{{"/arms/0/radius", "-0.1"}}, "arms[0].radius: must be >= 0 (got -0.1)", 1},
      {{{"/arms/0/joint_limits", "{}"}}, "arms[0].joint_limits: must be an array, got object", 1},
      {{{"/arms/0/joint_limits", "[null]"}},
       "arms[0].joint_limits: must have exactly 2 entries, one per joint (got 1)",
       1},
      {{{"/arms/0/joint_limits", "[[1, -1], null]"}},
       "arms[0].joint_limits[0]: lo must be < hi (got [1, -1])",
       1},
      {{{"/arms/0/joint_limits", "[null, [0.5, 0.5]]"}},
       "arms[0].joint_limits[1]: lo must be < hi (got [0.5, 0.5])",
       1},
      {{{"/arms/0/joint_limits", R"([null, "free"])"}},
       "arms[0].joint_limits[1]: must be null or [lo, hi], got string",
       1},
      {{{"/arms/0/joint_limits", "[null, [-1, 0, 1]]"}},
       "arms[0].joint_limits[1]: must have exactly 2 values (got 3)",
       1},
      {{{"/arms/0/max_velocity", "[1, 0]"}}, "arms[0].max_velocity[1]: must be > 0 (got 0)", 1},
      {{{"/arms/0/max_velocity", "[1, 1, 1]"}},
       "arms[0].max_velocity: must have exactly 2 values, one per joint (got 3)",
       1},
      {{{"/arms/1/max_acceleration", "[-2, 2]"}},
       "arms[1].max_acceleration[0]: must be > 0 (got -2)",
       1},
      {{{"/arms/1/max_acceleration", "2"}},
       "arms[1].max_acceleration: must be an array, got number",
       1},
      // object
      {{{"/object", nullptr}}, "object: required key is missing", 1},
      {{{"/object/length", nullptr}}, "object.length: required key is missing", 1},
      {{{"/object/length", "0"}}, "object.length: must be > 0 (got 0)", 1},
      {{{"/object/radius", "-1"}}, "object.radius: must be >= 0 (got -1)", 1},
      {{{"/object/grasp_points", "[[0.5, 0], [0.5, 0]]"}},
       "object.grasp_points: the two grasp points must differ (got [0.5, 0] twice)",
       1},
      {{{"/object/grasp_points", "[[0, 0], [1, 0], [2, 0]]"}},
       "object.grasp_points: must have exactly 2 points (got 3)",
       1},
      {{{"/object/grasp_points", "[[0, 0], [1]]"}},
       "object.grasp_points[1]: must have exactly 2 values (got 1)",
       1},
      // start and goal: structure
      {{{"/start", nullptr}}, "start: required key is missing", 1},
      {{{"/goal", "[]"}}, "goal: must be an object, got array", 1},
      {{{"/start/object", "[5, 6.5]"}},
       "start.object: must have exactly 3 values [x, y, theta] (got 2)",
       1},
      {{{"/start/object/2", "\"0\""}}, "start.object[2]: must be a number, got string", 1},
      {{{"/start/arms", nullptr}}, "start.arms: required key is missing", 1},
      {{{"/start/arms", "[[1.2, 0.5]]"}}, "start.arms: must have exactly 2 entries (got 1)", 1},
      {{{"/goal/arms/0", "[1.0, 0.7, 0.1]"}},
       "goal.arms[0]: must have exactly 2 values, one per joint of arm 'left' (got 3)",
       1},
      {{{"/goal/arms/1", "{}"}}, "goal.arms[1]: must be an array, got object", 1},
      {{{"/start/arms/1/0", "\"1.9\""}}, "start.arms[1][0]: must be a number, got string", 1},
      // start and goal: joint limits (closed intervals) and collisions
      {{{"/arms/0/joint_limits", "[null, [-0.4, 0.4]]"}},
       "start.arms[0][1]: joint 2 of arm 'left' is 0.5, outside its limits [-0.4, 0.4]",
       2},
      {{{"/arms/1/joint_limits", "[[-3, 1.9], null]"}},
       "goal.arms[1][0]: joint 1 of arm 'right' is 2.0, outside its limits [-3.0, 1.9]",
       1},
      {{{"/start/object", "[5, 3.75, 0]"}}, "start: bar and obstacle 'block' collide", 1},
      {{{"/goal/arms/0", "[0.6, 0.7]"}}, "goal: arm 'left' link 2 and obstacle 'block' collide", 1},
      {{{"/start/arms/1", "[0, 0]"}}, "start: arm 'right' link 2 and wall collide", 1},
      {{{"/arms/1/name", nullptr}, {"/start/arms/1", "[0, 0]"}},
       "start: arm 'arm2' link 2 and wall collide",
       1},
      {{{"/goal/object", "[5, 7.9, 0.3]"}}, "goal: bar and wall collide", 1},
  }));
  const std::string text = edited(c.edits);
  INFO(text);
  const SceneReadResult r = read_scene(text);
  CHECK_FALSE(r.scene.has_value());
  REQUIRE_FALSE(r.errors.empty());
  CHECK(r.errors.front().text() == c.expected);
  CHECK(texts(r.errors).size() == c.count);
}

TEST_CASE("arms of the two arms that cross are named in the collision message", "[scene_io]") {
  // Moving the right arm's base next to the left one makes their first links cross at start.
  const SceneReadResult r = read_scene(edited({{"/arms/1/base", "[4.0, 0.5]"}}));
  REQUIRE_FALSE(r.errors.empty());
  const std::string first = r.errors.front().text();
  CHECK_THAT(first, StartsWith("start: arm '") && Contains("' link ") && Contains(" and arm '") &&
                        EndsWith(" collide"));
  CHECK_THAT(first, Contains("arm 'left'") && Contains("arm 'right'"));
}

TEST_CASE("start and goal are checked only when every other rule holds", "[scene_io]") {
  // The bar sits on the block at start, but the bad link length hides that.
  const SceneReadResult r =
      read_scene(edited({{"/start/object", "[5, 3.75, 0]"}, {"/arms/0/links/0", "0"}}));
  CHECK(texts(r.errors) ==
        std::vector<std::string>{"arms[0].links[0]: link length must be > 0 (got 0)"});
}

TEST_CASE("all the errors of a document are reported in document order", "[scene_io]") {
  const SceneReadResult r = read_scene(edited({{"/name", "\"\""},
                                               {"/obstacles/0/polygon/0/1", "true"},
                                               {"/arms/1/radius", "-1"},
                                               {"/object/length", "-3"},
                                               {"/goal/arms/1", "[2.0]"}}));
  CHECK(texts(r.errors) == std::vector<std::string>{
                               "name: must be 1 to 100 characters (got 0)",
                               "obstacles[0].polygon[0][1]: must be a number, got boolean",
                               "arms[1].radius: must be >= 0 (got -1)",
                               "object.length: must be > 0 (got -3)",
                               "goal.arms[1]: must have exactly 2 values, one per joint of arm "
                               "'right' (got 1)",
                           });
}

TEST_CASE("parse_scene throws one InputError that carries every issue", "[scene_io]") {
  const std::string text = edited({{"/name", "\"\""}, {"/object/radius", "-1"}});
  try {
    parse_scene(text);
    FAIL("parse_scene accepted a bad scene");
  } catch (const InputError& e) {
    REQUIRE(e.issues().size() == 2);
    CHECK(e.issues()[0].path == "name");
    CHECK(e.issues()[0].message == "must be 1 to 100 characters (got 0)");
    CHECK(std::string(e.what()) ==
          "name: must be 1 to 100 characters (got 0)\nobject.radius: must be >= 0 (got -1)");
  }
  CHECK_NOTHROW(parse_scene(kBase));
}

TEST_CASE("names are limited in characters, not bytes", "[scene_io]") {
  std::string hundred;
  for (int i = 0; i < 100; ++i) hundred += "\xc3\xa9";  // e with acute accent, two bytes
  CHECK(read_scene(edited({{"/name", Json(hundred).dump().c_str()}})).scene.has_value());
  const SceneReadResult r = read_scene(edited({{"/name", Json(hundred + "e").dump().c_str()}}));
  CHECK(texts(r.errors) == std::vector<std::string>{"name: must be 1 to 100 characters (got 101)"});

  const std::string long_text(10001, 'x');
  const SceneReadResult d = read_scene(edited({{"/description", Json(long_text).dump().c_str()}}));
  CHECK(texts(d.errors) ==
        std::vector<std::string>{"description: must be at most 10000 characters (got 10001)"});
  CHECK(read_scene(edited({{"/description", Json(long_text.substr(1)).dump().c_str()}}))
            .scene.has_value());
}

TEST_CASE("a scene that leaves out every optional field gets the documented defaults",
          "[scene_io]") {
  const Scene s = parse_scene(R"({
    "format": "dualarm-scene/1",
    "workspace": {"min": [-1, -2], "max": [10, 8]},
    "obstacles": [{"polygon": [[4, 3], [6, 3], [5, 4.5]]}],
    "arms": [{"base": [2.5, 0.5], "links": [2.4, 2.2, 1.0]}, {"base": [7.5, 0.5], "links": [2.4, 2.2]}],
    "object": {"length": 3},
    "start": {"object": [5, 6.5, 0], "arms": [[1.2, 0.5, 0.3], [1.9, -0.5]]},
    "goal": {"object": [5, 6, 0.3], "arms": [[1.0, 0.7, 0.3], [2.0, -0.6]]}
  })");
  CHECK(s.name == "scene");
  CHECK(s.description.empty());
  CHECK(s.arms_layer == ArmsLayer::Same);
  CHECK(s.workspace.lo == Vec2{-1.0, -2.0});
  CHECK(s.workspace.hi == Vec2{10.0, 8.0});
  REQUIRE(s.obstacles.size() == 1);
  CHECK(s.obstacles[0].name.empty());
  CHECK(s.obstacles[0].box.lo == Vec2{4.0, 3.0});
  CHECK(s.obstacles[0].box.hi == Vec2{6.0, 4.5});
  CHECK(s.arms[0].name == "arm1");
  CHECK(s.arms[1].name == "arm2");
  CHECK(s.arms[0].links == std::vector<double>{2.4, 2.2, 1.0});
  for (const Arm& arm : s.arms) {
    CHECK(arm.radius == 0.0);
    REQUIRE(arm.limits.size() == arm.links.size());
    for (const JointLimit& l : arm.limits) CHECK_FALSE(l.limited);
    CHECK(arm.max_velocity == std::vector<double>(arm.links.size(), 1.0));
    CHECK(arm.max_acceleration == std::vector<double>(arm.links.size(), 2.0));
  }
  CHECK(s.object.length == 3.0);
  CHECK(s.object.radius == 0.0);
  CHECK(s.object.grasp_points[0] == Vec2{-1.5, 0.0});
  CHECK(s.object.grasp_points[1] == Vec2{1.5, 0.0});
  CHECK(s.start.arms[0] == std::vector<double>{1.2, 0.5, 0.3});
  CHECK(s.goal.object.theta == 0.3);
}

TEST_CASE("every field given explicitly is read as written", "[scene_io]") {
  const Scene s = parse_scene(read_text(data_scenes_dir() / "block_three_link.json"));
  CHECK(s.name == "block-three-link");
  CHECK(s.arms[0].name == "left");
  CHECK(s.arms[0].radius == 0.05);
  REQUIRE(s.arms[0].limits.size() == 3);
  CHECK_FALSE(s.arms[0].limits[0].limited);
  CHECK(s.arms[0].limits[1].limited);
  CHECK(s.arms[0].limits[1].lo == -2.8);
  CHECK(s.arms[0].limits[1].hi == 2.8);
  CHECK(s.arms[0].max_velocity == std::vector<double>{1.0, 1.2, 1.5});
  CHECK(s.arms[0].max_acceleration == std::vector<double>{2.0, 2.5, 3.0});
  CHECK(s.arms[1].max_velocity == std::vector<double>{1.0, 1.0, 1.0});
  CHECK(s.object.radius == 0.05);

  const Scene above = parse_scene(read_text(data_scenes_dir() / "above_layer.json"));
  CHECK(above.arms_layer == ArmsLayer::Above);
  CHECK(above.object.grasp_points[0] == Vec2{-0.8, 0.0});
  CHECK(above.object.grasp_points[1] == Vec2{0.8, 0.1});
}

TEST_CASE("the arms layer decides whether arms collide with obstacles", "[scene_io]") {
  // With the arms above, the left arm may reach over the pillar; in the same plane it may not.
  const std::string text = read_text(data_scenes_dir() / "above_layer.json");
  CHECK(read_scene(text).scene.has_value());
  const SceneReadResult same = read_scene(replaced(text, R"("above")", R"("same")"));
  CHECK(texts(same.errors) ==
        std::vector<std::string>{"start: arm 'a' link 2 and obstacle 'pillar' collide",
                                 "goal: arm 'a' link 2 and obstacle 'pillar' collide"});
}

TEST_CASE("unknown keys are ignored with a warning, and $schema silently", "[scene_io]") {
  const SceneReadResult r = read_scene(edited({{"/colour", "\"red\""},
                                               {"/$schema", "\"dualarm-scene-1.schema.json\""},
                                               {"/obstacles/0/colour", "\"grey\""},
                                               {"/obstacles/0/my key", "1"},
                                               {"/workspace/units", "\"m\""},
                                               {"/arms/1/mass", "2"},
                                               {"/object/mass", "1"},
                                               {"/goal/time", "3"}}));
  REQUIRE(r.scene.has_value());
  CHECK(r.errors.empty());
  CHECK(texts(r.warnings) == std::vector<std::string>{
                                 "colour: unknown key, ignored",
                                 "workspace.units: unknown key, ignored",
                                 "obstacles[0].colour: unknown key, ignored",
                                 R"(obstacles[0]["my key"]: unknown key, ignored)",
                                 "arms[1].mass: unknown key, ignored",
                                 "object.mass: unknown key, ignored",
                                 "goal.time: unknown key, ignored",
                             });
  // A $schema key below the top level is an unknown key like any other.
  const SceneReadResult nested = read_scene(edited({{"/object/$schema", "\"x\""}}));
  CHECK(texts(nested.warnings) == std::vector<std::string>{"object.$schema: unknown key, ignored"});
}

TEST_CASE("a key given twice is an error, not a silent choice", "[scene_io]") {
  const SceneReadResult r =
      read_scene(replaced(kBase, R"("name": "table-base")", R"("name": "a", "name": "b")"));
  CHECK_FALSE(r.scene.has_value());
  CHECK(texts(r.errors) == std::vector<std::string>{"name: duplicate key"});
}

TEST_CASE("text that is not JSON is reported with its line and column", "[scene_io]") {
  const SceneReadResult r = read_scene("{\n  \"format\": NaN\n}");
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].path.empty());
  CHECK_THAT(r.errors[0].message, StartsWith("not valid JSON: ") && Contains("invalid literal") &&
                                      EndsWith(" at line 2, column 13"));

  const auto message = [](const char* text) {
    const SceneReadResult e = read_scene(text);
    REQUIRE(e.errors.size() == 1);
    return e.errors[0].message;
  };
  CHECK_THAT(message(""), StartsWith("not valid JSON: ") && EndsWith("at line 1, column 1"));
  CHECK_THAT(message("{\"a\": [1, 2,]}"), EndsWith("at line 1, column 13"));
  CHECK_THAT(message("{} {}"), StartsWith("not valid JSON: ") && EndsWith("at line 1, column 4"));
  CHECK_THAT(message("{\"a\": Infinity}"), StartsWith("not valid JSON: "));
  // Bytes that are not UTF-8 give a message that is itself valid UTF-8.
  const std::string bad = message("{\"name\": \"\xff\xfe\"}");
  CHECK_THAT(bad, StartsWith("not valid JSON: "));
  CHECK(bad.find('\xff') == std::string::npos);
}

TEST_CASE("a document that is not an object is rejected at the root", "[scene_io]") {
  const std::string doc = GENERATE("[]", "3", "\"scene\"", "null");
  const SceneReadResult r = read_scene(doc);
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].path.empty());
  CHECK_THAT(r.errors[0].text(), StartsWith("must be an object, got "));
}

TEST_CASE("numbers too large for a double are rejected as not finite", "[scene_io]") {
  const SceneReadResult r = read_scene(replaced(kBase, "[2.4, 2.2]", "[2.4, 1e400]"));
  CHECK(texts(r.errors) ==
        std::vector<std::string>{"arms[0].links[1]: must be a finite number (got 1e400)"});
  const SceneReadResult neg = read_scene(replaced(kBase, "[5, 6.5, 0]", "[5, 6.5, -1e999]"));
  CHECK(texts(neg.errors) ==
        std::vector<std::string>{"start.object[2]: must be a finite number (got -1e999)"});
}

TEST_CASE("documents nested deeper than 64 levels are rejected before parsing", "[scene_io]") {
  const std::string deep(100000, '[');
  const Timed t = timed_read(deep);
  CHECK(texts(t.result.errors) ==
        std::vector<std::string>{"nesting deeper than 64 levels at byte 64"});
  CHECK(t.elapsed < kHostileCeiling);

  CHECK_FALSE(check_document_limits(std::string(64, '[') + std::string(64, ']')).has_value());
  const auto over = check_document_limits("{\"a\": " + std::string(65, '['));
  REQUIRE(over.has_value());
  CHECK(over->text() == "nesting deeper than 64 levels at byte 69");
  CHECK(check_document_limits("[[[", kMaxDocumentBytes, 2)->message ==
        "nesting deeper than 2 levels at byte 2");
}

TEST_CASE("brackets inside strings do not count as nesting", "[scene_io]") {
  const std::string brackets(1000, '[');
  CHECK_FALSE(check_document_limits("[\"" + brackets + "\"]").has_value());
  // An escaped quote does not end the string; an escaped backslash does not escape the quote.
  CHECK_FALSE(check_document_limits("[\"\\\"" + brackets + "\"]").has_value());
  CHECK(check_document_limits("[\"\\\\\"" + brackets + "\"]").has_value());
}

TEST_CASE("documents over 16 MiB are rejected before parsing", "[scene_io]") {
  const std::string big(17u * 1024u * 1024u, ' ');
  const Timed t = timed_read(big);
  CHECK(texts(t.result.errors) ==
        std::vector<std::string>{"document is 17.0 MiB, over the 16 MiB limit"});
  CHECK(t.elapsed < kHostileCeiling);

  // Just over the limit reads as over it, never as "16.0 MiB".
  const std::string just_over(kMaxDocumentBytes + 1, ' ');
  CHECK(check_document_limits(just_over)->message == "document is 16.1 MiB, over the 16 MiB limit");
  CHECK_FALSE(check_document_limits(std::string(kMaxDocumentBytes, ' ')).has_value());
  CHECK(check_document_limits("[1, 2, 3]", 5)->message ==
        "document is 9 bytes, over the 5 bytes limit");
}

TEST_CASE("the size message names a file's own size, or says more than the limit", "[scene_io]") {
  // a reader that stops one byte past the limit knows the file's size from elsewhere (stat)
  CHECK(document_size_message(20000000u) == "document is 19.1 MiB, over the 16 MiB limit");
  CHECK(document_size_message(std::uint64_t{5} << 40) ==
        "document is 5242880.0 MiB, over the 16 MiB limit");
  CHECK(document_size_message(std::nullopt) == "document is more than the 16 MiB limit");
  CHECK(document_size_message(std::nullopt, 5) == "document is more than the 5 bytes limit");
}

TEST_CASE("huge counts are rejected before their entries are read", "[scene_io]") {
  std::string obstacles = "[";
  for (int i = 0; i < 100000; ++i) obstacles += i == 0 ? "{}" : ",{}";
  obstacles += "]";
  const Timed t = timed_read(replaced(
      kBase, R"([{"name": "block", "polygon": [[4, 3], [6, 3], [6, 4.5], [4, 4.5]]}])", obstacles));
  CHECK(texts(t.result.errors) ==
        std::vector<std::string>{"obstacles: must have at most 1000 entries (got 100000)"});
  CHECK(t.elapsed < kHostileCeiling);

  std::string polygon = "[";
  for (int i = 0; i < 100000; ++i) polygon += i == 0 ? "[0,0]" : ",[0,0]";
  polygon += "]";
  const Timed p = timed_read(replaced(kBase, "[[4, 3], [6, 3], [6, 4.5], [4, 4.5]]", polygon));
  CHECK(texts(p.result.errors) ==
        std::vector<std::string>{"obstacles[0].polygon: must have 3 to 1000 vertices (got "
                                 "100000)"});
  CHECK(p.elapsed < kHostileCeiling);
}

TEST_CASE("a document with thousands of problems reports the first hundred and a count",
          "[scene_io]") {
  std::string obstacles = "[";
  for (int i = 0; i < 1000; ++i)
    obstacles += std::string(i == 0 ? "" : ",") + R"({"polygon": 1, "c": 0})";
  obstacles += "]";
  const SceneReadResult r = read_scene(replaced(
      kBase, R"([{"name": "block", "polygon": [[4, 3], [6, 3], [6, 4.5], [4, 4.5]]}])", obstacles));
  REQUIRE(r.errors.size() == 101);
  CHECK(r.errors[0].text() == "obstacles[0].polygon: must be an array, got number");
  CHECK(r.errors[99].text() == "obstacles[99].polygon: must be an array, got number");
  CHECK(r.errors[100].text() == "900 more errors not shown");
  REQUIRE(r.warnings.size() == 101);
  CHECK(r.warnings[100].text() == "900 more warnings not shown");
}

TEST_CASE("a scene read, written and read again is the same scene", "[scene_io]") {
  const std::string file = GENERATE("block_three_link.json", "above_layer.json",
                                    "concave_obstacles.json", "open_two_link.json");
  INFO(file);
  const Scene first = parse_scene(read_text(data_scenes_dir() / file));
  const int indent = GENERATE(2, -1);
  const std::string written = write_scene(first, indent);
  const SceneReadResult again = read_scene(written);
  CHECK(texts(again.errors).empty());
  CHECK(texts(again.warnings).empty());
  REQUIRE(again.scene.has_value());
  require_same(first, *again.scene);
  CHECK(write_scene(*again.scene, indent) == written);
  CHECK(Json::parse(written) == scene_to_json(first));
}

TEST_CASE("the writer makes every default explicit", "[scene_io]") {
  const Json j = scene_to_json(parse_scene(read_text(data_scenes_dir() / "open_two_link.json")));
  CHECK(j.at("format") == "dualarm-scene/1");
  CHECK(j.at("arms_layer") == "same");
  CHECK(j.at("description").is_string());
  CHECK(j.at("object").at("radius") == 0.0);
  CHECK(j.at("object").at("grasp_points") == Json::parse("[[-1.5, 0.0], [1.5, 0.0]]"));
  for (const Json& arm : j.at("arms")) {
    CHECK(arm.at("name").is_string());
    CHECK(arm.at("radius") == 0.0);
    CHECK(arm.at("joint_limits") == Json::parse("[null, null]"));
    CHECK(arm.at("max_velocity") == Json::parse("[1.0, 1.0]"));
    CHECK(arm.at("max_acceleration") == Json::parse("[2.0, 2.0]"));
  }
  CHECK(j.at("arms")[1].at("name") == "arm2");
}

TEST_CASE("a scene built in code with empty per-joint lists is written with the defaults",
          "[scene_io]") {
  Scene s = parse_scene(kBase);
  s.arms[0].limits.clear();
  s.arms[0].max_velocity.clear();
  s.arms[1].max_acceleration.clear();
  const Json j = scene_to_json(s);
  CHECK(j.at("arms")[0].at("joint_limits") == Json::parse("[null, null]"));
  CHECK(j.at("arms")[0].at("max_velocity") == Json::parse("[1.0, 1.0]"));
  CHECK(j.at("arms")[1].at("max_acceleration") == Json::parse("[2.0, 2.0]"));
  CHECK(read_scene(write_scene(s)).scene.has_value());
}

TEST_CASE("written numbers keep every bit of the doubles", "[scene_io]") {
  Scene s = parse_scene(kBase);
  s.start.object.theta = 0.1 + 0.2;  // 0.30000000000000004
  s.obstacles[0].polygon[0].x() = 4.000000000000001;
  s.obstacles[0].box = points_box(s.obstacles[0].polygon);
  const Scene back = parse_scene(write_scene(s));
  CHECK(back.start.object.theta == s.start.object.theta);
  CHECK(back.obstacles[0].polygon[0].x() == s.obstacles[0].polygon[0].x());
}

TEST_CASE("every small test scene reads without error or warning", "[scene_io]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data_scenes_dir())) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    INFO(entry.path().filename().string());
    const SceneReadResult r = read_scene(read_text(entry.path()));
    CHECK(texts(r.errors).empty());
    CHECK(texts(r.warnings).empty());
  }
  CHECK(count >= 4);
}
