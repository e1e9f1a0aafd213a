// Random scenes of Planner 3's kind (scene_gen.h): the same seed gives the same scene, every
// scene is valid with a free start and goal at which the arms hold the bar, and scenes differ
// between k and between seeds.

#include "support.h"

#include "dualarm/scene_gen.h"

#include "dualarm/chain3.h"
#include "dualarm/scene_io.h"
#include "dualarm/validity.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace dualarm {
namespace {

TEST_CASE("the same seed and k give the same scene", "[scene_gen]") {
  for (const std::uint64_t seed : {std::uint64_t{1}, std::uint64_t{42}}) {
    for (int k = 1; k <= 2; ++k) {
      INFO("seed " << seed << ", k " << k);
      CHECK(write_scene(generate_scene(seed, k)) == write_scene(generate_scene(seed, k)));
    }
  }
}

TEST_CASE("generated scenes are valid, held and free at start and goal", "[scene_gen]") {
  const SceneGenSettings settings;
  std::set<std::string> texts;
  for (const std::uint64_t seed : {std::uint64_t{1}, std::uint64_t{7}}) {
    for (int k = 1; k <= 4; ++k) {
      const Scene scene = generate_scene(seed, k, settings);
      INFO(scene.name);
      CHECK(scene.name == "random-" + std::to_string(seed) + "-" + std::to_string(k));
      const std::string text = write_scene(scene);
      texts.insert(text);

      const SceneReadResult read = read_scene(text);
      for (const InputIssue& e : read.errors) UNSCOPED_INFO(e.text());
      REQUIRE(read.errors.empty());
      REQUIRE(read.scene.has_value());
      CHECK(write_scene(*read.scene) == text);

      const Scene& s = *read.scene;
      CHECK(s.arms_layer == ArmsLayer::Same);
      CHECK(s.workspace.hi.x() == 10.0);
      CHECK(s.workspace.hi.y() == 8.0);
      CHECK(s.object.length == 3.0);
      CHECK(s.object.radius == 0.0);
      REQUIRE(s.obstacles.size() >= 1);
      REQUIRE(s.obstacles.size() <= 4);
      for (const Obstacle& o : s.obstacles) {
        const double w = o.box.hi.x() - o.box.lo.x();
        const double h = o.box.hi.y() - o.box.lo.y();
        CHECK(o.polygon.size() == 4);
        CHECK(w >= settings.min_obstacle_size_m - 0.006);
        CHECK(w <= settings.max_obstacle_size_m + 0.006);
        CHECK(h >= settings.min_obstacle_size_m - 0.006);
        CHECK(h <= settings.max_obstacle_size_m + 0.006);
      }

      const Validity validity(s);
      CHECK(validity.is_free(s.start));
      CHECK(validity.is_free(s.goal));
      CHECK(std::hypot(s.start.object.x - s.goal.object.x, s.start.object.y - s.goal.object.y) >=
            settings.min_travel_m);

      // the arms hold the bar at both ends with one pairing or the other
      const Chain3Grid grid = make_chain3_grid(s);
      REQUIRE(grid.status == PlanStatus::Solved);
      for (const Config* c : {&s.start, &s.goal}) {
        Chain3Coords coords;
        const bool held = chain3_coords_of(s, grid, *c, {0, 1}, coords) ||
                          chain3_coords_of(s, grid, *c, {1, 0}, coords);
        CHECK(held);
      }
    }
  }
  // different k, and different seeds, give different scenes
  CHECK(texts.size() == 8);
}

// The same draws on every platform: the unit tests also run in wasm, where a std:: distribution or
// the platform's libm would give other numbers. The rounded values are exact; the joints come from
// the inverse kinematics of the grasp found.
TEST_CASE("scene 1 of seed 1 is the same everywhere", "[scene_gen]") {
  const Scene s = generate_scene(1, 1);
  REQUIRE(s.obstacles.size() == 1);
  const std::vector<Vec2>& p = s.obstacles[0].polygon;
  REQUIRE(p.size() == 4);
  CHECK(p[0].x() == 4.56);
  CHECK(p[0].y() == 5.94);
  CHECK(p[2].x() == 6.35);
  CHECK(p[2].y() == 7.63);
  CHECK(s.start.object.x == 6.38);
  CHECK(s.start.object.y == 1.65);
  CHECK(s.start.object.theta == -1.957);
  CHECK(s.goal.object.x == 4.47);
  CHECK(s.goal.object.y == 5.58);
  CHECK(s.goal.object.theta == -3.017);
  CHECK(s.start.arms[0][0] == Approx(1.241025665537162).margin(1e-12));
  CHECK(s.goal.arms[1][2] == Approx(-1.496340461621412).margin(1e-12));
}

TEST_CASE("grasp points beyond the bar's ends are held there", "[scene_gen]") {
  SceneGenSettings settings;
  settings.grasp_beyond_ends_m = 0.05;
  for (int k = 1; k <= 3; ++k) {
    const Scene scene = generate_scene(2, k, settings);
    INFO(scene.name);
    CHECK(scene.object.grasp_points[1].x() == 1.55);
    const SceneReadResult read = read_scene(write_scene(scene));
    REQUIRE(read.errors.empty());
    const Scene& s = *read.scene;
    const Chain3Grid grid = make_chain3_grid(s);
    REQUIRE(grid.status == PlanStatus::Solved);
    for (const Config* c : {&s.start, &s.goal}) {
      Chain3Coords coords;
      CHECK((chain3_coords_of(s, grid, *c, {0, 1}, coords) ||
             chain3_coords_of(s, grid, *c, {1, 0}, coords)));
    }
  }
}

TEST_CASE("scene generation refuses k below 1 and impossible settings", "[scene_gen]") {
  CHECK_THROWS_AS(generate_scene(1, 0), std::invalid_argument);
  SceneGenSettings crowded;
  crowded.base_clearance_m = 20.0;  // no obstacle can be that far from both bases
  crowded.max_draws = 5;
  CHECK_THROWS_WITH(generate_scene(1, 1, crowded),
                    Catch::Contains("random-1-1: no usable draw in 5 draws"));
}

TEST_CASE("add_clutter fills a scene to 1000 obstacles of 1000 vertices, start and goal free",
          "[scene_gen]") {
  const Scene base = parse_scene(test::read_repo_file("scenes/figure-2.json"));
  const Scene scene = add_clutter(base);
  REQUIRE(scene.obstacles.size() == 1000);
  for (std::size_t o = base.obstacles.size(); o < scene.obstacles.size(); ++o) {
    const Obstacle& ob = scene.obstacles[o];
    CHECK(ob.polygon.size() == 1000);
    CHECK(ob.box.lo.x() > scene.workspace.lo.x());
    CHECK(ob.box.lo.y() > scene.workspace.lo.y());
    CHECK(ob.box.hi.x() < scene.workspace.hi.x());
    CHECK(ob.box.hi.y() < scene.workspace.hi.y());
  }
  const Validity validity(scene);
  CHECK(validity.is_free(scene.start));
  CHECK(validity.is_free(scene.goal));
  // the same seed, the same scene; the base's own obstacles first
  const Scene again = add_clutter(base);
  CHECK(again.obstacles.back().polygon == scene.obstacles.back().polygon);
  CHECK(scene.obstacles.front().name == base.obstacles.front().name);
  ClutterSettings bad;
  bad.vertices = 1001;
  CHECK_THROWS_AS(add_clutter(base, bad), std::invalid_argument);
}

}  // namespace
}  // namespace dualarm
