// The published JSON Schemas against the readers: every bundled scene validates, bad documents
// fail, and the schemas are never stricter than the readers.

#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"

// GCC 12 reports a false -Wrestrict in std::string::replace inlined from valijson's json_pointer;
// the warning is emitted after inlining, so it must be off for the whole file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace dualarm;
using Json = nlohmann::json;
namespace fs = std::filesystem;

fs::path repo() {
  return fs::path(DUALARM_SOURCE_DIR);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::unique_ptr<valijson::Schema> load_schema(const fs::path& path) {
  const Json doc = Json::parse(read_text(path));
  auto schema = std::make_unique<valijson::Schema>();
  valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
  const valijson::adapters::NlohmannJsonAdapter adapter(doc);
  parser.populateSchema(adapter, *schema);
  return schema;
}

const valijson::Schema& scene_schema() {
  static const std::unique_ptr<valijson::Schema> s =
      load_schema(repo() / "docs" / "dualarm-scene-1.schema.json");
  return *s;
}

const valijson::Schema& plan_schema() {
  static const std::unique_ptr<valijson::Schema> s =
      load_schema(repo() / "docs" / "dualarm-plan-1.schema.json");
  return *s;
}

// The schema's complaints, one line each ("<context>: <description>"); empty when valid.
std::vector<std::string> schema_errors(const valijson::Schema& schema, const std::string& text) {
  const Json doc = Json::parse(text);
  valijson::Validator validator;
  valijson::ValidationResults results;
  const valijson::adapters::NlohmannJsonAdapter adapter(doc);
  std::vector<std::string> out;
  if (validator.validate(schema, adapter, &results)) return out;
  valijson::ValidationResults::Error error;
  while (results.popError(error)) {
    std::string where;
    for (const std::string& c : error.context) where += c;
    out.push_back(where + ": " + error.description);
  }
  if (out.empty()) out.push_back("invalid");
  return out;
}

std::vector<fs::path> json_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".json") out.push_back(entry.path());
  }
  return out;
}

constexpr const char* kBase = R"({
  "format": "dualarm-scene/1",
  "name": "schema-base",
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

struct Edit {
  const char* pointer;
  const char* value;  // nullptr removes the member
};

std::string edited(const char* base, const std::vector<Edit>& edits) {
  Json doc = Json::parse(base);
  for (const Edit& e : edits) {
    const Json::json_pointer at(e.pointer);
    if (e.value == nullptr) {
      Json& parent = doc.at(at.parent_pointer());
      if (parent.is_array()) {
        parent.erase(std::stoul(at.back()));
      } else {
        parent.erase(at.back());
      }
    } else {
      doc[at] = Json::parse(e.value);
    }
  }
  return doc.dump();
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

}  // namespace

TEST_CASE("every bundled and test scene validates against the scene schema", "[schema]") {
  std::vector<fs::path> files = json_files(repo() / "scenes");
  const std::vector<fs::path> data = json_files(repo() / "tests" / "data" / "scenes");
  CHECK(files.size() >= 5);
  CHECK(data.size() >= 4);
  files.insert(files.end(), data.begin(), data.end());
  for (const fs::path& file : files) {
    INFO(file.string());
    const std::string text = read_text(file);
    CHECK(joined(schema_errors(scene_schema(), text)) == "");
    CHECK(read_scene(text).errors.empty());
  }
}

TEST_CASE("documents that break a rule the schema can express fail it", "[schema]") {
  const std::vector<Edit> edit = GENERATE(values<std::vector<Edit>>({
      {{"/format", nullptr}},
      {{"/format", "\"dualarm-scene/2\""}},
      {{"/name", "\"\""}},
      {{"/workspace/min", "[0]"}},
      {{"/arms_layer", "\"below\""}},
      {{"/obstacles", nullptr}},
      {{"/obstacles/0/polygon", "[[4, 3], [6, 3]]"}},
      {{"/obstacles/0/polygon/1/0", "\"6\""}},
      {{"/arms/1", nullptr}},
      {{"/arms/2", R"({"base": [5, 0.5], "links": [1, 1]})"}},
      {{"/arms/0/links", "[2.4]"}},
      {{"/arms/0/links/1", "0"}},
      {{"/arms/0/radius", "-0.1"}},
      {{"/arms/0/joint_limits", R"([null, "free"])"}},
      {{"/arms/0/joint_limits", "[null, [1]]"}},
      {{"/arms/1/max_velocity", "[1, 0]"}},
      {{"/arms/1/max_acceleration", "[1, -2]"}},
      {{"/object/length", "0"}},
      {{"/object/radius", "-1"}},
      {{"/object/grasp_points", "[[0, 0]]"}},
      {{"/start/object", "[5, 6.5]"}},
      {{"/goal/arms", "[[1.0, 0.7]]"}},
      {{"/goal", nullptr}},
  }));
  const std::string text = edited(kBase, edit);
  INFO(text);
  CHECK_FALSE(schema_errors(scene_schema(), text).empty());
  CHECK_FALSE(read_scene(text).scene.has_value());
}

TEST_CASE("every scene the reader accepts passes the schema", "[schema]") {
  // Static: the generator keeps pointers into these across the runs of the test case.
  static const std::string hundred_json = [] {
    std::string hundred;
    for (int i = 0; i < 100; ++i) hundred += "\xc3\xa9";  // two bytes, one character
    return Json(hundred).dump();
  }();
  static const std::string description = Json(std::string(10000, 'x')).dump();
  const std::vector<Edit> edit = GENERATE(values<std::vector<Edit>>({
      {},
      {{"/$schema", "\"../docs/dualarm-scene-1.schema.json\""}},
      {{"/colour", "\"red\""}, {"/obstacles/0/colour", "\"grey\""}, {"/arms/0/mass", "1"}},
      {{"/name", hundred_json.c_str()}, {"/description", description.c_str()}},
      {{"/obstacles", "[]"}, {"/arms_layer", "\"above\""}},
      {{"/obstacles/0/name", nullptr}, {"/arms/0/name", nullptr}, {"/arms/1/name", "\"\""}},
      {{"/arms/0/joint_limits", "[null, [-2.8, 2.8]]"},
       {"/arms/0/max_velocity", "[1, 1.5]"},
       {"/arms/0/max_acceleration", "[2, 3]"},
       {"/arms/0/radius", "0"},
       {"/object/radius", "0.05"},
       {"/object/grasp_points", "[[-1, 0], [1, 0.2]]"}},
      {{"/arms/0/links", "[1.2, 1.2, 1.2]"},
       {"/start/arms/0", "[1.2, 0.5, 0.3]"},
       {"/goal/arms/0", "[1.0, 0.7, 0.3]"}},
      {{"/start/object", "[5, 6.5, 12.566370614359172]"}, {"/goal/arms/1", "[8.283, -0.6]"}},
  }));
  const std::string text = edited(kBase, edit);
  INFO(text);
  const SceneReadResult r = read_scene(text);
  for (const InputIssue& e : r.errors) UNSCOPED_INFO(e.text());
  REQUIRE(r.scene.has_value());
  CHECK(joined(schema_errors(scene_schema(), text)) == "");
  // What the reader writes back passes too.
  CHECK(joined(schema_errors(scene_schema(), write_scene(*r.scene))) == "");
}

TEST_CASE("rules the schema cannot express are left to the reader", "[schema]") {
  // Each passes the schema, as its description says, and fails the reader.
  const std::vector<Edit> edit = GENERATE(values<std::vector<Edit>>({
      {{"/workspace/max", "[0, 8]"}},
      {{"/obstacles/0/polygon", "[[4, 3], [6, 4.5], [6, 3], [4, 4.5]]"}},
      {{"/arms/0/base", "[12, 0.5]"}},
      {{"/arms/0/joint_limits", "[[1, -1], null]"}},
      {{"/arms/0/joint_limits", "[null, null, null]"}},
      {{"/object/grasp_points", "[[1, 0], [1, 0]]"}},
      {{"/start/arms/0", "[1.2, 0.5, 0.3]"}},
      {{"/start/object", "[5, 3.75, 0]"}},
  }));
  const std::string text = edited(kBase, edit);
  INFO(text);
  CHECK(joined(schema_errors(scene_schema(), text)) == "");
  CHECK_FALSE(read_scene(text).scene.has_value());
}

namespace {

constexpr const char* kPlan = R"({
  "format": "dualarm-plan/1",
  "scene": "schema-base",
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
                   {"arms": [[1.0, 0.7], [2.0, -0.6]], "object": [5, 6.2, 0.3]}]}
  ]
})";

}  // namespace

TEST_CASE("plans the reader accepts pass the plan schema, and so do written plans", "[schema]") {
  const Scene scene = parse_scene(kBase);
  const std::vector<Edit> edit = GENERATE(values<std::vector<Edit>>({
      {},
      // valijson reads integers as int64, so seeds past 2^63 - 1 cannot be checked with it.
      {{"/seed", "9223372036854775807"}, {"/stats/extra", "-1.5"}},
      {{"/status", "\"timeout\""},
       {"/segments", nullptr},
       {"/stats", nullptr},
       {"/seed", nullptr},
       {"/message", nullptr}},
      {{"/status", "\"failed\""}, {"/segments", "[]"}},
      {{"/segments/0/pairing", "[1, 1]"}, {"/segments/1/arm", "7"}},
      {{"/author", "\"me\""}, {"/$schema", "\"../docs/dualarm-plan-1.schema.json\""}},
  }));
  const std::string text = edited(kPlan, edit);
  INFO(text);
  const PlanReadResult r = read_plan(text, scene);
  for (const InputIssue& e : r.errors) UNSCOPED_INFO(e.text());
  REQUIRE(r.plan.has_value());
  CHECK(joined(schema_errors(plan_schema(), text)) == "");
  CHECK(joined(schema_errors(plan_schema(), write_plan(*r.plan))) == "");
}

TEST_CASE("plans that break a rule the plan schema can express fail it", "[schema]") {
  const Scene scene = parse_scene(kBase);
  const std::vector<Edit> edit = GENERATE(values<std::vector<Edit>>({
      {{"/format", "\"dualarm-plan/0\""}},
      {{"/status", "\"done\""}},
      {{"/planner", nullptr}},
      {{"/seed", "-1"}},
      {{"/seed", "1.5"}},
      {{"/stats/time_ms", "\"fast\""}},
      {{"/segments", nullptr}},
      {{"/status", "\"failed\""}},
      {{"/segments/0/kind", "\"fly\""}},
      {{"/segments/1/pairing", nullptr}},
      {{"/segments/1/pairing", "[0, 0]"}},
      {{"/segments/1/pairing", "[0, 1.5]"}},
      {{"/segments/2/arm", nullptr}},
      {{"/segments/2/arm", "2"}},
      {{"/segments/0/waypoints",
        R"([{"arms": [[1.2, 0.5], [1.9, -0.5]], "object": [5, 6.5, 0]}])"}},
      {{"/segments/0/waypoints/0/object", "[5, 6.5]"}},
      {{"/segments/0/waypoints/0/arms/1/0", "\"x\""}},
  }));
  const std::string text = edited(kPlan, edit);
  INFO(text);
  CHECK_FALSE(schema_errors(plan_schema(), text).empty());
  CHECK_FALSE(read_plan(text, scene).plan.has_value());
}

TEST_CASE("every plan fixture the reader accepts passes the plan schema", "[schema]") {
  const fs::path plans = repo() / "tests" / "data" / "plans";
  if (!fs::exists(plans)) return;
  int read = 0;
  for (const fs::path& file : json_files(plans)) {
    const Json doc = Json::parse(read_text(file));
    if (!doc.is_object() || !doc.contains("format") || doc.at("format") != "dualarm-plan/1") {
      continue;  // the manifest
    }
    const fs::path scene_file =
        repo() / "tests" / "data" / "scenes" / (doc.at("scene").get<std::string>() + ".json");
    if (!fs::exists(scene_file)) continue;
    INFO(file.string());
    const SceneReadResult scene = read_scene(read_text(scene_file));
    REQUIRE(scene.scene.has_value());
    const std::string text = read_text(file);
    if (!read_plan(text, *scene.scene).plan) continue;
    ++read;
    CHECK(joined(schema_errors(plan_schema(), text)) == "");
  }
  CHECK(read > 0);
}
