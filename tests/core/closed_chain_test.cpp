// The closed chain's motions: closure along them for arms of 2 to 8 links in either layer, the
// halfway policies, blocked motions refused.

#include "support.h"

#include "dualarm/closed_chain.h"
#include "dualarm/kinematics.h"
#include "dualarm/validity.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace {

using namespace dualarm;

// Two n-link arms below a bar of length 2 held at its ends: links 1 and 2 of 2.2 m and links
// 3..n of 0.6 m in all (2.5 m and none for 2 links).
Scene chain_scene(int links, ArmsLayer layer) {
  Scene scene;
  scene.workspace = {{0, 0}, {10, 8}};
  scene.arms_layer = layer;
  const std::array<Vec2, 2> bases{Vec2{2, 0.5}, Vec2{8, 0.5}};
  for (std::size_t i = 0; i < 2; ++i) {
    Arm& arm = scene.arms[i];
    arm.name = i == 0 ? "left" : "right";
    arm.base = bases[i];
    arm.links = links == 2 ? std::vector<double>{2.5, 2.5} : std::vector<double>{2.2, 2.2};
    for (int k = 2; k < links; ++k) arm.links.push_back(0.6 / (links - 2));
    arm.radius = 0.02;
    arm.limits.assign(arm.links.size(), JointLimit{});
    arm.max_velocity.assign(arm.links.size(), 1.0);
    arm.max_acceleration.assign(arm.links.size(), 2.0);
  }
  scene.object.length = 2.0;
  scene.object.radius = 0.02;
  scene.object.grasp_points = {Vec2{-1.0, 0.0}, Vec2{1.0, 0.0}};
  return scene;
}

// Both arms on their grasp points at `pose`, links 3..n at `phi` (rad), each elbow outwards.
Config grasp_at(const Scene& scene, const Pose& pose, double phi) {
  Config c;
  c.object = pose;
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    Redundancy r;
    r.count = arm.joints() - 2;
    for (int k = 0; k < r.count; ++k) r.phi[static_cast<std::size_t>(k)] = phi;
    const IkSolutions ik =
        ik_redundant(arm, grasp_point(scene.object, pose, static_cast<int>(i)), r);
    REQUIRE(ik.count == 2);
    const std::vector<double> zero(static_cast<std::size_t>(arm.joints()), 0.0);
    joints_near(ik, i == 0 ? 1 : 0, r, zero, c.arms[i]);
  }
  return c;
}

// The larger distance of an effector from its grasp point at `c`.
double closure_at(const Scene& scene, const Config& c) {
  double worst = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec2 e = effector_point(scene.arms[i], c.arms[i]);
    worst = std::max(worst, (e - grasp_point(scene.object, c.object, static_cast<int>(i))).norm());
  }
  return worst;
}

// `c` with its joints and the bar's angle the equivalents nearest those of `ref`.
Config unwrapped_near(Config c, const Config& ref) {
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < c.arms[i].size(); ++j) {
      c.arms[i][j] = nearest_equivalent(c.arms[i][j], ref.arms[i][j]);
    }
  }
  c.object.theta = nearest_equivalent(c.object.theta, ref.object.theta);
  return c;
}

// The largest distance of an effector from its grasp point at `samples` + 1 points of each
// motion between the waypoints.
double worst_closure(const Scene& scene, const std::vector<Config>& w, int samples) {
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    for (int s = 0; s <= samples; ++s) {
      const double t = static_cast<double>(s) / samples;
      Config c = w[k];
      for (std::size_t i = 0; i < 2; ++i) {
        for (std::size_t j = 0; j < c.arms[i].size(); ++j) {
          c.arms[i][j] = std::lerp(w[k].arms[i][j], w[k + 1].arms[i][j], t);
        }
      }
      c.object = {std::lerp(w[k].object.x, w[k + 1].object.x, t),
                  std::lerp(w[k].object.y, w[k + 1].object.y, t),
                  std::lerp(w[k].object.theta, w[k + 1].object.theta, t)};
      worst = std::max(worst, closure_at(scene, c));
    }
  }
  return worst;
}

const Pose kStart{5.0, 4.0, 0.0};
const Pose kGoal{5.0, 4.3, 0.15};
constexpr double kUp = 0.5 * kPi;

// A scene of chain_scene with its validity and two grasp configurations: `a` at kStart, links
// 3..n up, and `b` at kGoal, links 3..n turned by `turn` (rad).
struct ChainCase {
  ChainCase(int links, ArmsLayer layer, double turn)
      : scene(chain_scene(links, layer)),
        validity(scene, {}, kPlannerProof),
        a(grasp_at(scene, kStart, kUp)),
        b(unwrapped_near(grasp_at(scene, kGoal, kUp + turn), a)) {}
  ChainCase(const ChainCase&) = delete;  // validity points at scene
  ChainCase& operator=(const ChainCase&) = delete;

  Scene scene;
  Validity validity;
  Config a;
  Config b;
};

}  // namespace

TEST_CASE("the closed chain keeps both effectors on the bar along its motions for 2 to 8 links",
          "[closed_chain]") {
  const int links = GENERATE(2, 3, 4, 5, 6, 7, 8);
  const ArmsLayer layer = GENERATE(ArmsLayer::Same, ArmsLayer::Above);
  const ChainCase t(links, layer, 0.3);
  const Scene& scene = t.scene;
  const Validity& validity = t.validity;
  const Config& a = t.a;
  const Config& b = t.b;
  INFO(links << " links, layer " << (layer == ArmsLayer::Same ? "same" : "above"));
  REQUIRE(validity.is_free(a));
  REQUIRE(validity.is_free(b));
  const ClosedChain chain{scene, validity, {0, 1}};
  std::vector<Config> w{a};
  REQUIRE(chain.append(b, w, ChainEnd::Exact));
  CHECK(w.size() > 2);  // densified: the straight motion a -> b strays far from the bar
  CHECK(w.back().arms == b.arms);
  CHECK(worst_closure(scene, {a, b}, 8) > gripper_length(scene));
  CHECK(worst_closure(scene, w, 64) <= gripper_length(scene));
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    CHECK(validity.is_motion_free(w[k], w[k + 1]));
    // waypoints exact or drawn back, within the tolerance at waypoints
    const double off = closure_at(scene, w[k]);
    CHECK(off <= grasp_tolerance(scene));
    if (k > 0) CHECK(off > 0.5 * grasp_tolerance(scene));
  }
}

TEST_CASE("the arm-led closed chain of 2-link arms keeps closure", "[closed_chain]") {
  const ChainCase t(2, ArmsLayer::Same, 0.0);
  const Scene& scene = t.scene;
  const Config& a = t.a;
  const Config& b = t.b;
  ClosedChainSettings settings;
  settings.halfway = ChainHalfway::ArmLed;
  const ClosedChain chain{scene, t.validity, {0, 1}, settings};
  std::vector<Config> w{a};
  REQUIRE(chain.append(b, w, ChainEnd::Exact));
  CHECK(w.size() > 2);
  CHECK(worst_closure(scene, w, 64) <= gripper_length(scene));
  Config mid;
  REQUIRE(chain.halfway(a, b, mid));
  // arm 1 leads: its joints halfway, exactly
  CHECK(mid.arms[0][0] == std::lerp(a.arms[0][0], b.arms[0][0], 0.5));
  CHECK(mid.arms[0][1] == std::lerp(a.arms[0][1], b.arms[0][1], 0.5));
  CHECK(closure_at(scene, mid) < 1e-12);
}

TEST_CASE("the closed chain refuses a motion whose bar passes through an obstacle",
          "[closed_chain]") {
  const int links = GENERATE(2, 3, 5);
  const ArmsLayer layer = GENERATE(ArmsLayer::Same, ArmsLayer::Above);
  Scene scene = chain_scene(links, layer);
  Obstacle o;
  o.name = "between";
  o.polygon = {{4.9, 4.12}, {5.1, 4.12}, {5.1, 4.18}, {4.9, 4.18}};
  o.box = {{4.9, 4.12}, {5.1, 4.18}};
  scene.obstacles.push_back(o);
  const Validity validity(scene, {}, kPlannerProof);
  const Config a = grasp_at(scene, kStart, kUp);
  const Config b = unwrapped_near(grasp_at(scene, kGoal, kUp), a);
  REQUIRE(validity.is_free(a));
  REQUIRE(validity.is_free(b));
  const ClosedChain chain{scene, validity, {0, 1}};
  std::vector<Config> w{a};
  CHECK_FALSE(chain.append(b, w, ChainEnd::Exact));
  std::vector<Config> scratch;
  CHECK_FALSE(chain.step_free(a, b, scratch));
  // without the obstacle the same motion is possible
  scene.obstacles.clear();
  const Validity open(scene, {}, kPlannerProof);
  const ClosedChain clear{scene, open, {0, 1}};
  CHECK(clear.step_free(a, b, scratch));
}

TEST_CASE("a closed-chain motion that cannot be closed is refused, or kept when refuse_open is off",
          "[closed_chain]") {
  const ChainCase t(3, ArmsLayer::Above, 0.3);
  const Scene& scene = t.scene;
  const Validity& validity = t.validity;
  const Config& a = t.a;
  const Config& b = t.b;
  ClosedChainSettings settings;
  settings.max_densify_depth = 0;
  std::vector<Config> w{a};
  CHECK_FALSE(ClosedChain{scene, validity, {0, 1}, settings}.append(b, w));
  settings.refuse_open = false;
  settings.check_motions = false;
  settings.draw_back = false;
  w.assign(1, a);
  REQUIRE(ClosedChain{scene, validity, {0, 1}, settings}.append(b, w));
  REQUIRE(w.size() == 2);
  CHECK(w.back().arms == b.arms);
}

TEST_CASE("a custom halfway solver is asked for each halfway configuration", "[closed_chain]") {
  const ChainCase t(2, ArmsLayer::Above, 0.0);
  const Scene& scene = t.scene;
  const Validity& validity = t.validity;
  ClosedChainSettings settings;
  settings.halfway = ChainHalfway::Custom;
  settings.draw_back = false;
  int calls = 0;
  const ClosedChain bar_led{scene, validity, {0, 1}};
  const ClosedChain chain{
      scene, validity, {0, 1}, settings, [&](const Config& x, const Config& y, Config& mid) {
        ++calls;
        return bar_led.halfway(x, y, mid);
      }};
  std::vector<Config> w{t.a};
  REQUIRE(chain.append(t.b, w));
  CHECK(calls == static_cast<int>(w.size()) - 2);
  CHECK(worst_closure(scene, w, 64) <= gripper_length(scene));
}
