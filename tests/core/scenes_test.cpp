// The bundled scenes: each one is valid and has the setting of the paper's figure it reconstructs.

#include "dualarm/collision.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace dualarm;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::filesystem::path scenes_dir() {
  return std::filesystem::path(DUALARM_SOURCE_DIR) / "scenes";
}

struct Expected {
  const char* name;
  ArmsLayer layer;
  int links;
  bool limited;
  std::size_t obstacles;
};

}  // namespace

TEST_CASE("every bundled scene reads without error or warning", "[scenes]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scenes_dir())) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    INFO(entry.path().filename().string());
    const SceneReadResult result = read_scene(read_text(entry.path()));
    for (const auto& e : result.errors) UNSCOPED_INFO(e.text());
    REQUIRE(result.errors.empty());
    CHECK(result.warnings.empty());
    REQUIRE(result.scene.has_value());
    CHECK(result.scene->name == entry.path().stem().string());
    CHECK_FALSE(result.scene->description.empty());
  }
  CHECK(count >= 5);
}

TEST_CASE("the five figure scenes have the paper's settings", "[scenes]") {
  const Expected expected = GENERATE(Expected{"figure-1", ArmsLayer::Same, 3, true, 1},
                                     Expected{"figure-2", ArmsLayer::Above, 2, false, 2},
                                     Expected{"figure-3", ArmsLayer::Above, 2, false, 2},
                                     Expected{"figure-4", ArmsLayer::Same, 2, true, 2},
                                     Expected{"figure-5", ArmsLayer::Same, 3, true, 2});
  INFO(expected.name);
  const Scene scene = parse_scene(read_text(scenes_dir() / (std::string(expected.name) + ".json")));
  CHECK(scene.arms_layer == expected.layer);
  CHECK(scene.obstacles.size() == expected.obstacles);
  for (const Arm& arm : scene.arms) {
    CHECK(arm.joints() == expected.links);
    bool any_limit = false;
    for (const JointLimit& limit : arm.limits) any_limit = any_limit || limit.limited;
    CHECK(any_limit == expected.limited);
  }
  // The two arms are identical, as in the paper.
  CHECK(scene.arms[0].links == scene.arms[1].links);
  const CollisionModel model = make_collision_model(scene);
  CHECK(check_collision(model, scene.start).free);
  CHECK(check_collision(model, scene.goal).free);
}
