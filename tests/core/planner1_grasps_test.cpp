// Planner 1's grasp sets: the types' bits, the joint values that put the effectors on the grasp
// points, and which types continue over a step.

#include "support.h"

#include "planner1_grasps.h"

#include "dualarm/kinematics.h"

#include <catch2/catch.hpp>

#include <array>
#include <cstddef>

namespace dualarm::planner1 {
namespace {

using Catch::Matchers::WithinAbs;

struct Fixture {
  Scene scene = test::load_scene("tests/data/scenes/p1-free.json");
  Validity validity{scene, {}, kPlannerProof};
  Planner1Settings settings{};
  ArmsModel arms =
      make_arms_model(scene, validity, settings, {10.0 / 128, 10.0 / 128, kTwoPi / 120});
};

TEST_CASE("planner 1's grasp types order pairing, then arm 1's elbow, then arm 2's", "[planner1]") {
  CHECK(pairing_of(0) == std::array<int, 2>{0, 1});
  CHECK(pairing_of(3) == std::array<int, 2>{0, 1});
  CHECK(pairing_of(4) == std::array<int, 2>{1, 0});
  CHECK(elbow_bit(2, 0) == 1);
  CHECK(elbow_bit(2, 1) == 0);
  CHECK(elbow_bit(1, 1) == 1);
  CHECK(has_type(TypeMask{0b100}, 2));
  CHECK_FALSE(has_type(TypeMask{0b100}, 1));
}

TEST_CASE("a grasp set's joint values put each effector on its grasp point", "[planner1]") {
  const Fixture f;
  GraspSet set;
  compute_grasp_set(f.arms, f.scene.start.object, set);
  REQUIRE(set.reach != 0);
  int tested = 0;
  for (int t = 0; t < kTypes; ++t) {
    if (!has_type(set.reach, t)) continue;
    INFO("type " << t);
    const Config c = make_config(grasp_joints(f.arms, set, t, nullptr), f.scene.start.object);
    for (std::size_t i = 0; i < 2; ++i) {
      const Vec2 e = effector_point(f.scene.arms[i], c.arms[i]);
      const Vec2 g = grasp_point(f.scene.object, c.object, held_point(t, static_cast<int>(i)));
      CHECK_THAT(e.x(), WithinAbs(g.x(), 1e-9));
      CHECK_THAT(e.y(), WithinAbs(g.y(), 1e-9));
      // elbow +1 (bit 0) bends link 2 counterclockwise
      CHECK((c.arms[i][1] >= 0.0) == (elbow_bit(t, static_cast<int>(i)) == 0));
    }
    ++tested;
  }
  CHECK(tested >= 2);
}

TEST_CASE("present types continue over a null step and none over a long one", "[planner1]") {
  const Fixture f;
  GraspSet a;
  compute_grasp_set(f.arms, f.scene.start.object, a);
  const TypeMask present = present_types(f.arms, a, 0xFF);
  REQUIRE(present != 0);
  GraspSet same = a;
  CHECK(continuing_types(f.arms, a, same, 0xFF) == present);

  Pose far = f.scene.start.object;
  far.x += 0.5;  // m, many grid cells
  GraspSet b;
  compute_grasp_set(f.arms, far, b);
  CHECK(continuing_types(f.arms, a, b, 0xFF) == 0);
}

}  // namespace
}  // namespace dualarm::planner1
