// The mapping of a trajectory's planar joints onto real arms: read onto the scene's arms by name,
// strictly, every rule's refusal naming its path.

#include "trajectory_fixtures.h"

#include "dualarm/trajectory_mapping.h"

#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace dualarm {

using namespace trajectory_test;

TEST_CASE("a mapping is read onto the scene's arms by name, its real joints in order",
          "[trajectory_io]") {
  const TrajectoryMapping mapping = parse_mapping(kMapping, figure2());
  // the document lists right first; arms[0] is the scene's left
  CHECK(mapping.arms[0].name == "scara_l");
  CHECK(mapping.arms[1].name == "scara_r");
  CHECK(mapping.arms[0].joints == std::vector<std::string>{"lift", "shoulder", "elbow", "wrist"});
  REQUIRE(mapping.arms[0].mapped.size() == 2);
  CHECK(mapping.arms[0].mapped[0].planar == 1);
  CHECK(mapping.arms[0].mapped[0].sign == -1.0);
  CHECK(mapping.arms[0].mapped[0].offset == 0.0);  // offset defaults to 0
  CHECK(mapping.arms[0].mapped[1].offset == 1.5);
  // held joints in the controller's order, whatever the document's
  REQUIRE(mapping.arms[0].held.size() == 2);
  CHECK(mapping.arms[0].held[0] == std::pair<std::string, double>{"lift", 0.2});
  CHECK(mapping.arms[0].held[1] == std::pair<std::string, double>{"wrist", 0.7});

  // both real arms call their joints alike: every name gets its arm's prefix
  CHECK(trajectory_joint_names(figure2(), mapping) ==
        std::vector<std::string>{"scara_l_lift", "scara_l_shoulder", "scara_l_elbow",
                                 "scara_l_wrist", "scara_r_lift", "scara_r_shoulder",
                                 "scara_r_elbow", "scara_r_wrist"});
  // names that differ are kept as they are
  std::string distinct = kMapping;
  for (const char* joint : {"lift", "shoulder", "elbow", "wrist"}) {
    distinct =
        replaced(distinct, std::string("\"") + joint + "\"", std::string("\"r_") + joint + "\"");
  }
  distinct = replaced(distinct, R"("joint": "shoulder")", R"("joint": "r_shoulder")");
  distinct = replaced(distinct, R"("joint": "elbow")", R"("joint": "r_elbow")");
  distinct =
      replaced(distinct, R"({"lift": 0.1, "wrist": -0.3})", R"({"r_lift": 0.1, "r_wrist": -0.3})");
  const TrajectoryMapping plain = parse_mapping(distinct, figure2());
  CHECK(trajectory_joint_names(figure2(), plain) ==
        std::vector<std::string>{"lift", "shoulder", "elbow", "wrist", "r_lift", "r_shoulder",
                                 "r_elbow", "r_wrist"});
  CHECK(trajectory_joint_names(figure2(), std::nullopt) ==
        std::vector<std::string>{"left_joint1", "left_joint2", "right_joint1", "right_joint2"});
}

TEST_CASE("the documented PUMA mapping gives figure 1's arms six joints each", "[trajectory_io]") {
  const Scene scene = parse_scene(read_repo_file("scenes/figure-1.json"));
  const TrajectoryMapping mapping =
      parse_mapping(read_repo_file("docs/examples/puma-mapping.json"), scene);
  const std::vector<std::string> names = trajectory_joint_names(scene, mapping);
  REQUIRE(names.size() == 12);
  CHECK(names[0] == "puma_left_joint_1");
  CHECK(names[11] == "puma_right_joint_6");
  // joints 2, 3 and 5 carry the plane's three joints; the waist and the rolls are held
  for (std::size_t arm = 0; arm < 2; ++arm) {
    REQUIRE(mapping.arms[arm].mapped.size() == 3);
    CHECK(mapping.arms[arm].mapped[0].joint == "joint_2");
    CHECK(mapping.arms[arm].mapped[1].joint == "joint_3");
    CHECK(mapping.arms[arm].mapped[2].joint == "joint_5");
    REQUIRE(mapping.arms[arm].held.size() == 3);
    CHECK(mapping.arms[arm].held[0].first == "joint_1");
  }
  CHECK(mapping.arms[1].held[0].second == kPi);
}

TEST_CASE("two scene arms of one name get their numbers in the export, and map in order",
          "[trajectory_io]") {
  const Scene twins =
      parse_scene(replaced(figure2_text(), R"("name": "right")", R"("name": "left")"));
  CHECK(trajectory_joint_names(twins, std::nullopt) ==
        std::vector<std::string>{"left1_joint1", "left1_joint2", "left2_joint1", "left2_joint2"});
  // the document's first entry is arm 0, its second arm 1
  const TrajectoryMapping mapping =
      parse_mapping(replaced(kMapping, R"("arm": "right")", R"("arm": "left")"), twins);
  CHECK(mapping.arms[0].name == "scara_r");
  CHECK(mapping.arms[1].name == "scara_l");
}

TEST_CASE("a mapping that breaks a rule is refused with the path and the rule", "[trajectory_io]") {
  struct Case {
    std::string from;
    std::string to;
    std::string message;
  };
  const Case c = GENERATE(values<Case>({
      {R"("sign": -1, "offset": 0.5)", R"("sign": 0.5, "offset": 0.5)",
       "mapping.arms[0].map[0].sign: must be 1 or -1 (got 0.5)"},
      {R"("planar": 1, "joint": "elbow", "sign": 1)", R"("planar": 0, "joint": "elbow", "sign": 1)",
       "mapping.arms[0].map[1].planar: planar joint 0 is mapped twice"},
      {R"("planar": 1, "joint": "elbow", "sign": 1)", R"("planar": 0, "joint": "elbow", "sign": 1)",
       "mapping.arms[0].map: planar joint 1 of arm \"right\" is not mapped"},
      {R"("planar": 1, "joint": "elbow", "sign": 1)", R"("planar": 2, "joint": "elbow", "sign": 1)",
       "mapping.arms[0].map[1].planar: must be 0 or 1 (got 2)"},
      {R"("offset": 0.5)", R"("offset": 0.5, "gain": 2)",
       "mapping.arms[0].map[0].gain: unknown key"},
      {R"("offset": 0.5)", R"("offset": "half")",
       "mapping.arms[0].map[0].offset: must be a number"},
      {R"("arm": "right")", R"("arm": "middle")", "mapping.arms[0].arm: names no arm of the scene"},
      {R"("arm": "right")", R"("arm": "left")",
       "mapping.arms[1].arm: arm \"left\" is mapped twice"},
      {R"("name": "scara_r")", R"("name": "scara_l")",
       "mapping.arms[1].name: must differ from the other real arm's name"},
      {R"("hold": {"lift": 0.1, "wrist": -0.3})", R"("hold": {"lift": 0.1})",
       "mapping.arms[0].joints: joint \"wrist\" is neither driven by map nor held"},
      {R"("hold": {"lift": 0.1, "wrist": -0.3})",
       R"("hold": {"lift": 0.1, "wrist": -0.3, "elbow": 0})",
       "mapping.arms[0].hold.elbow: joint \"elbow\" is both driven by map and held"},
      {R"("hold": {"lift": 0.1, "wrist": -0.3})",
       R"("hold": {"lift": 0.1, "wrist": -0.3, "j7": 0})",
       "mapping.arms[0].hold.j7: names no joint of \"scara_r\""},
      {R"("joints": ["lift", "shoulder", "elbow", "wrist"],
     "map": [{"planar": 0)",
       R"("joints": ["lift", "shoulder", "elbow", "elbow", "wrist"],
     "map": [{"planar": 0)",
       "mapping.arms[0].joints[3]: names joint \"elbow\" twice"},
      {R"("planar": 0, "joint": "shoulder", "sign": -1)",
       R"("planar": 0, "joint": "hip", "sign": -1)",
       "mapping.arms[0].map[0].joint: names no joint of \"scara_r\""},
      {R"("planar": 0, "joint": "shoulder", "sign": -1)",
       R"("planar": 0, "joint": "elbow", "sign": -1)",
       "mapping.arms[0].map[1].joint: joint \"elbow\" is driven twice"},
      {R"("format": "dualarm-mapping/1")", R"("format": "dualarm-mapping/2")",
       "mapping.format: must be \"dualarm-mapping/1\""},
      {R"("format": "dualarm-mapping/1")", R"("format": "dualarm-mapping/1", "robots": 2)",
       "mapping.robots: unknown key"},
      {R"("arm": "right")", R"("arm": "right", "speed": 1)", "mapping.arms[0].speed: unknown key"},
      {R"("format")", R"(]"format")", "mapping: "},
  }));
  const std::string text = replaced(kMapping, c.from, c.to);
  INFO(text);
  try {
    parse_mapping(text, figure2());
    FAIL("the mapping was accepted");
  } catch (const InputError& error) {
    CHECK_THAT(error.what(), Contains(c.message));
    for (const InputIssue& issue : error.issues()) CHECK_THAT(issue.path, StartsWith("mapping"));
  }
}

TEST_CASE("a mapping needs exactly one entry per scene arm", "[trajectory_io]") {
  const std::string one = R"({"format": "dualarm-mapping/1", "arms": [
    {"arm": "left", "name": "a", "joints": ["x", "y"],
     "map": [{"planar": 0, "joint": "x", "sign": 1}, {"planar": 1, "joint": "y", "sign": 1}]}]})";
  CHECK_THROWS_WITH(parse_mapping(one, figure2()), Contains("mapping.arms: must have exactly 2"));
  CHECK_THROWS_WITH(parse_mapping(R"({"format": "dualarm-mapping/1"})", figure2()),
                    Contains("mapping.arms: required key is missing"));
}

}  // namespace dualarm
