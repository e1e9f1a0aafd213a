// Forward and inverse kinematics, grasp configurations and angle equivalence.

#include "support.h"

#include "dualarm/kinematics.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace {

using namespace dualarm;
using Catch::Matchers::WithinAbs;
using test::TestRandom;

Arm make_arm(Vec2 base, std::vector<double> links) {
  Arm arm;
  arm.base = base;
  arm.links = std::move(links);
  arm.limits.assign(arm.links.size(), JointLimit{});
  arm.max_velocity.assign(arm.links.size(), 1.0);
  arm.max_acceleration.assign(arm.links.size(), 2.0);
  return arm;
}

Vec2 effector_2link(const Vec2& base, double l1, double l2, const Ik2& s) {
  return effector_point(make_arm(base, {l1, l2}), std::vector<double>{s.q1, s.q2});
}

// Two 2-link arms below a bar of length 2 whose grasp points are its ends.
Scene grasp_scene() {
  Scene scene;
  scene.workspace = {{0, 0}, {10, 8}};
  scene.arms[0] = make_arm({3, 0.5}, {2.5, 2.0});
  scene.arms[0].name = "left";
  scene.arms[1] = make_arm({7, 0.5}, {2.5, 2.0});
  scene.arms[1].name = "right";
  scene.object.length = 2.0;
  scene.object.grasp_points = {Vec2{-1.0, 0.0}, Vec2{1.0, 0.0}};
  return scene;
}

}  // namespace

TEST_CASE("forward kinematics accumulates absolute link angles from the base", "[kinematics]") {
  const Arm arm = make_arm({1, 2}, {2.0, 1.0, 0.5});
  const std::vector<double> q{0.5 * kPi, -0.5 * kPi, -0.5 * kPi};
  const ArmPoints p = forward_kinematics(arm, q);
  REQUIRE(p.n == 3);
  CHECK(p.p[0] == Vec2{1, 2});
  CHECK_THAT(p.p[1].x(), WithinAbs(1.0, 1e-15));
  CHECK_THAT(p.p[1].y(), WithinAbs(4.0, 1e-15));
  CHECK_THAT(p.p[2].x(), WithinAbs(2.0, 1e-15));
  CHECK_THAT(p.p[2].y(), WithinAbs(4.0, 1e-15));
  CHECK_THAT(p.effector().x(), WithinAbs(2.0, 1e-15));
  CHECK_THAT(p.effector().y(), WithinAbs(3.5, 1e-15));
  CHECK(p.link(1).a == p.p[1]);
  CHECK(p.link(1).b == p.p[2]);
  CHECK(effector_point(arm, q) == p.effector());
}

TEST_CASE("angles are not reduced: a full extra turn gives the same points", "[kinematics]") {
  const Arm arm = make_arm({0, 0}, {1.0, 1.0});
  const Vec2 e1 = effector_point(arm, std::vector<double>{0.3, 0.4});
  const Vec2 e2 = effector_point(arm, std::vector<double>{0.3 + kTwoPi, 0.4 - 2.0 * kTwoPi});
  CHECK_THAT((e1 - e2).norm(), WithinAbs(0.0, 1e-12));
}

TEST_CASE("2-link IK lands on the target on both elbow branches", "[kinematics]") {
  TestRandom rng{1234};
  for (int i = 0; i < 3000; ++i) {
    const Vec2 base{rng.uniform(-5, 5), rng.uniform(-5, 5)};
    const double l1 = rng.uniform(0.1, 3);
    const double l2 = rng.uniform(0.1, 3);
    const double d = rng.uniform(std::abs(l1 - l2), l1 + l2);
    const double a = rng.uniform(-kPi, kPi);
    const Vec2 target = base + d * Vec2{std::cos(a), std::sin(a)};
    const Ik2Result r = ik_2link(base, l1, l2, target);
    INFO("case " << i << " l1 " << l1 << " l2 " << l2 << " d " << d);
    REQUIRE(r.count == 2);
    for (const Ik2& s : r.solutions) {
      REQUIRE((effector_2link(base, l1, l2, s) - target).norm() < 1e-9);
      REQUIRE(s.q1 > -kPi);
      REQUIRE(s.q1 <= kPi);
      REQUIRE(std::abs(s.q2) <= kPi);
    }
    REQUIRE(r.solutions[0].elbow == +1);
    REQUIRE(r.solutions[0].q2 >= 0.0);
    REQUIRE(r.solutions[1].elbow == -1);
    REQUIRE(r.solutions[1].q2 <= 0.0);
  }
}

TEST_CASE("2-link IK reaches the annulus edges and nothing beyond the tolerance", "[kinematics]") {
  const Vec2 base{1, 1};
  const double l1 = 2.0;
  const double l2 = 1.0;
  const auto at = [&](double d) { return ik_2link(base, l1, l2, base + Vec2{0, d}); };

  const Ik2Result outer = at(3.0);
  REQUIRE(outer.count == 2);
  CHECK(outer.near_singular);
  CHECK(outer.solutions[0].q2 == 0.0);
  CHECK_THAT(outer.solutions[0].q1, WithinAbs(0.5 * kPi, 1e-15));

  const Ik2Result inner = at(1.0);
  REQUIRE(inner.count == 2);
  CHECK(inner.near_singular);
  CHECK(inner.solutions[0].q2 == kPi);
  CHECK(inner.solutions[1].q2 == -kPi);

  // Within reach_tol the target is projected onto the annulus.
  const Ik2Result projected = at(3.0 + 1e-13);
  REQUIRE(projected.count == 2);
  CHECK_THAT((effector_2link(base, l1, l2, projected.solutions[0]) - (base + Vec2{0, 3})).norm(),
             WithinAbs(0.0, 1e-14));

  CHECK(at(3.0 + 1e-9).count == 0);
  CHECK(at(1.0 - 1e-9).count == 0);
  CHECK(ik_2link(base, l1, l2, base + Vec2{0, 3.0 + 1e-9}, 1e-9, 1e-8).count == 2);
  CHECK(ik_2link(base, l1, l2, Vec2{NAN, 1.0}).count == 0);
}

TEST_CASE("2-link IK flags postures near the aligned links only within the tolerance",
          "[kinematics]") {
  const Vec2 base{0, 0};
  // q2 = 1e-4 exactly: the target is where FK puts the effector.
  const Ik2 posture{0.0, 1e-4, +1};
  const Vec2 target = effector_2link(base, 2.0, 1.0, posture);
  const Ik2Result strict = ik_2link(base, 2.0, 1.0, target, 1e-9);
  REQUIRE(strict.count == 2);
  CHECK_FALSE(strict.near_singular);
  CHECK_THAT(strict.solutions[0].q2, WithinAbs(1e-4, 1e-9));
  const Ik2Result loose = ik_2link(base, 2.0, 1.0, target, 1e-3);
  CHECK(loose.near_singular);

  // Folded near pi.
  const Vec2 folded = effector_2link(base, 2.0, 1.0, Ik2{0.3, kPi - 1e-4, +1});
  CHECK_FALSE(ik_2link(base, 2.0, 1.0, folded, 1e-9).near_singular);
  CHECK(ik_2link(base, 2.0, 1.0, folded, 1e-3).near_singular);
}

TEST_CASE("2-link IK with the target on the base of equal links chooses q1 = 0", "[kinematics]") {
  const Ik2Result r = ik_2link({2, 3}, 1.5, 1.5, {2, 3});
  REQUIRE(r.count == 2);
  CHECK(r.near_singular);
  CHECK(r.solutions[0].q1 == 0.0);
  CHECK(r.solutions[0].q2 == kPi);
  CHECK(r.solutions[1].q1 == 0.0);
  CHECK(r.solutions[1].q2 == -kPi);
  CHECK_THAT((effector_2link({2, 3}, 1.5, 1.5, r.solutions[0]) - Vec2{2, 3}).norm(),
             WithinAbs(0.0, 1e-15));
}

TEST_CASE("3-link IK puts the effector on the target with the given last-link angle",
          "[kinematics]") {
  const Arm arm = make_arm({5, 0.5}, {2.4, 2.2, 1.0});
  TestRandom rng{99};
  int solved = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 target{rng.uniform(0, 10), rng.uniform(0, 6)};
    const double phi3 = rng.uniform(-3 * kPi, 3 * kPi);
    const Ik3Result r = ik_3link(arm, target, phi3);
    const Vec2 wrist = target - 1.0 * Vec2{std::cos(phi3), std::sin(phi3)};
    const double d = (wrist - arm.base).norm();
    INFO("case " << i);
    // Reachable exactly when the wrist is in the first two links' annulus.
    REQUIRE((r.count == 2) == (d >= 0.2 && d <= 4.6));
    if (r.count == 0) continue;
    ++solved;
    for (std::size_t k = 0; k < 2; ++k) {
      const auto& q = r.solutions[k];
      const ArmPoints p = forward_kinematics(arm, q);
      REQUIRE((p.effector() - target).norm() < 1e-9);
      REQUIRE(std::abs(wrap_angle(q[0] + q[1] + q[2] - phi3)) < 1e-12);
      REQUIRE(q[2] > -kPi);
      REQUIRE(q[2] <= kPi);
      REQUIRE(r.elbow[k] * q[1] >= 0.0);
    }
  }
  CHECK(solved > 500);
}

TEST_CASE("3-link IK gives nothing for arms with another link count", "[kinematics]") {
  CHECK(ik_3link(make_arm({0, 0}, {1.0, 1.0}), {1, 1}, 0.0).count == 0);
  CHECK(ik_3link(make_arm({0, 0}, {1.0, 1.0, 1.0, 1.0}), {1, 1}, 0.0).count == 0);
}

TEST_CASE("grasp configurations put both effectors on their grasp points, for both pairings",
          "[kinematics]") {
  const Scene scene = grasp_scene();
  const Pose pose{5.0, 3.0, 0.3};
  for (const std::array<int, 2> pairing : {std::array<int, 2>{0, 1}, std::array<int, 2>{1, 0}}) {
    const std::vector<GraspConfig> configs = grasp_configurations(scene, pose, pairing);
    REQUIRE(configs.size() == 4);
    for (std::size_t c = 0; c < configs.size(); ++c) {
      const GraspConfig& g = configs[c];
      CHECK(g.pairing == pairing);
      for (std::size_t i = 0; i < 2; ++i) {
        const Vec2 e = effector_point(scene.arms[i], g.q[i]);
        const Vec2 target = grasp_point(scene.object, pose, pairing[i]);
        CHECK((e - target).norm() < 1e-9);
        CHECK(g.elbow[i] * g.q[i][1] >= 0.0);
      }
      for (std::size_t o = 0; o < c; ++o) CHECK(configs[o].elbow != g.elbow);
    }
    CHECK(configs[0].elbow == std::array<int, 2>{+1, +1});
    CHECK(configs[3].elbow == std::array<int, 2>{-1, -1});
  }
}

TEST_CASE("grasp configurations collapse a singular arm's two postures into one", "[kinematics]") {
  Scene scene = grasp_scene();
  scene.arms[1].base = {5.5, 1.0};
  // Arm 1 exactly stretched to grasp point A: (3, 5) is 4.5 above its base.
  const Pose pose{4.0, 5.0, 0.0};
  const std::vector<GraspConfig> configs = grasp_configurations(scene, pose, {0, 1});
  REQUIRE(configs.size() == 2);
  CHECK(configs[0].elbow == std::array<int, 2>{+1, +1});
  CHECK(configs[1].elbow == std::array<int, 2>{+1, -1});
  CHECK(configs[0].q[0][1] == 0.0);
}

TEST_CASE("grasp configurations are empty when unreachable or not 2-link", "[kinematics]") {
  Scene scene = grasp_scene();
  CHECK(grasp_configurations(scene, {5.0, 7.9, 0.0}, {0, 1}).empty());
  scene.arms[1] = make_arm({7, 0.5}, {2.4, 2.2, 1.0});
  CHECK(grasp_configurations(scene, {5.0, 3.0, 0.0}, {0, 1}).empty());
}

TEST_CASE("nearest_equivalent moves an angle by whole turns towards the reference",
          "[kinematics]") {
  CHECK_THAT(nearest_equivalent(0.5, 10.0), WithinAbs(0.5 + 2 * kTwoPi, 1e-12));
  CHECK_THAT(nearest_equivalent(0.5, -10.0), WithinAbs(0.5 - 2 * kTwoPi, 1e-12));
  CHECK(nearest_equivalent(0.5, 0.4) == 0.5);
  TestRandom rng{5};
  for (int i = 0; i < 1000; ++i) {
    const double a = rng.uniform(-50, 50);
    const double ref = rng.uniform(-50, 50);
    const double n = nearest_equivalent(a, ref);
    REQUIRE(std::abs(n - ref) <= kPi + 1e-12);
    REQUIRE_THAT(std::remainder(n - a, kTwoPi), WithinAbs(0.0, 1e-12));
  }
}

TEST_CASE("redundancy parameters are the absolute angles of links 3..n", "[kinematics]") {
  const std::vector<double> q{0.3, -0.2, 0.5, 1.0, -0.25};
  const Redundancy r = redundancy_of(q);
  REQUIRE(r.count == 3);
  CHECK(r.phi[0] == 0.3 + -0.2 + 0.5);
  CHECK(r.phi[1] == 0.3 + -0.2 + 0.5 + 1.0);
  CHECK(r.phi[2] == 0.3 + -0.2 + 0.5 + 1.0 + -0.25);
  CHECK(last_link_angle(q) == r.phi[2]);
  CHECK(redundancy_of(std::vector<double>{0.1, 0.2}).count == 0);
  CHECK(last_link_angle(std::vector<double>{0.1, 0.2}) == 0.1 + 0.2);
}

TEST_CASE("n-link IK puts the effector on the target with links 3..n at the given angles",
          "[kinematics]") {
  const int links = GENERATE(2, 3, 4, 5, 6, 7, 8);
  std::vector<double> lengths{2.0, 1.5};
  for (int k = 2; k < links; ++k) lengths.push_back(0.8 / (links - 2));
  const Arm arm = make_arm({1, 1}, lengths);
  TestRandom rng{static_cast<std::uint64_t>(links)};
  int reached = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 target{rng.uniform(-3, 5), rng.uniform(-3, 5)};
    Redundancy r;
    r.count = links - 2;
    for (int k = 0; k < r.count; ++k) r.phi[static_cast<std::size_t>(k)] = rng.uniform(-7, 7);
    const IkSolutions ik = ik_redundant(arm, target, r);
    if (ik.count == 0) continue;
    ++reached;
    REQUIRE(ik.joints == links);
    for (std::size_t b = 0; b < 2; ++b) {
      const std::vector<double> q(ik.q[b].begin(), ik.q[b].begin() + links);
      const Vec2 e = effector_point(arm, q);
      REQUIRE_THAT(e.x(), WithinAbs(target.x(), 1e-9));
      REQUIRE_THAT(e.y(), WithinAbs(target.y(), 1e-9));
      const Redundancy got = redundancy_of(q);
      for (int k = 0; k < r.count; ++k) {
        const auto j = static_cast<std::size_t>(k);
        REQUIRE_THAT(std::remainder(got.phi[j] - r.phi[j], kTwoPi), WithinAbs(0.0, 1e-9));
      }
      // joints_near keeps the point and the angles, its joints near the reference
      std::vector<double> near;
      const std::vector<double> ref(static_cast<std::size_t>(links), 20.0);
      joints_near(ik, b, r, ref, near);
      const Vec2 en = effector_point(arm, near);
      REQUIRE_THAT(en.x(), WithinAbs(target.x(), 1e-9));
      REQUIRE_THAT(en.y(), WithinAbs(target.y(), 1e-9));
      REQUIRE(std::abs(near[0] - 20.0) <= kPi + 1e-12);
      REQUIRE(std::abs(near[1] - 20.0) <= kPi + 1e-12);
    }
  }
  CHECK(reached > 20);
}

TEST_CASE("3-link IK is n-link IK with the last link's angle as redundancy", "[kinematics]") {
  const Arm arm = make_arm({0, 0}, {2.0, 1.5, 0.7});
  TestRandom rng{11};
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 target{rng.uniform(-4, 4), rng.uniform(-4, 4)};
    const double phi = rng.uniform(-4, 4);
    Redundancy r;
    r.count = 1;
    r.phi[0] = phi;
    const Ik3Result three = ik_3link(arm, target, phi);
    const IkSolutions n = ik_redundant(arm, target, r);
    REQUIRE(three.count == n.count);
    for (std::size_t b = 0; b < static_cast<std::size_t>(n.count); ++b) {
      for (std::size_t j = 0; j < 3; ++j) REQUIRE(three.solutions[b][j] == n.q[b][j]);
    }
  }
}

TEST_CASE("the nearest branch is the one nearer the reference modulo 2 pi, the first on a tie",
          "[kinematics]") {
  const Arm arm = make_arm({0, 0}, {2.0, 1.5});
  const IkSolutions ik = ik_redundant(arm, {2.5, 1.0}, Redundancy{});
  REQUIRE(ik.count == 2);
  const std::array<double, 2> up{ik.q[0][0] + kTwoPi, ik.q[0][1] - 0.01};
  const std::array<double, 2> down{ik.q[1][0] - kTwoPi, ik.q[1][1] + 0.01};
  CHECK(nearest_branch(ik, up) == 0);
  CHECK(nearest_branch(ik, down) == 1);
  // halfway between the two branches' joints: equally near both
  IkSolutions tie = ik;
  tie.q[1] = tie.q[0];
  CHECK(nearest_branch(tie, down) == 0);
}

TEST_CASE("an arm tracking a point is refused outside its joint limits", "[kinematics]") {
  Arm arm = make_arm({0, 0}, {2.0, 1.5, 0.5});
  const Vec2 target{2.0, 1.5};
  Redundancy r;
  r.count = 1;
  r.phi[0] = 0.5 * kPi;
  const std::vector<double> ref{0.0, 0.0, 0.0};
  std::vector<double> q;
  REQUIRE(arm_on_point(arm, target, r, ref, q));
  CHECK_THAT((effector_point(arm, q) - target).norm(), WithinAbs(0.0, 1e-12));
  CHECK(q[2] == r.phi[0] - q[0] - q[1]);  // the last joint takes up the rounding
  arm.limits[1] = JointLimit{true, q[1] + 0.1, q[1] + 0.2};
  CHECK_FALSE(arm_on_point(arm, target, r, ref, q));
  CHECK_FALSE(arm_on_point(arm, {10.0, 0.0}, r, ref, q));
}
