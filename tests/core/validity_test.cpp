// The validity seam: free configurations, and free motions proven over their whole length (not
// only at the spec's samples), as the path checker proves them.

#include "dualarm/validity.h"

#include "dualarm/check.h"
#include "dualarm/kinematics.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

// Arms above the bar: only the two arms collide with each other; the bar sits high up, out of
// their way. Arm 2's elbow is limited to [-2, 2].
constexpr const char* kAboveScene = R"({
  "format": "dualarm-scene/1",
  "name": "validity-above",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "arms_layer": "above",
  "obstacles": [],
  "arms": [
    {"name": "left", "base": [4, 1], "links": [2, 2], "radius": 0.1},
    {"name": "right", "base": [6, 1], "links": [2, 2], "radius": 0.1,
     "joint_limits": [null, [-2, 2]]}
  ],
  "object": {"length": 2},
  "start": {"object": [5, 7, 0], "arms": [[3.0, 0.0], [0.1, 0.0]]},
  "goal": {"object": [5, 7, 0], "arms": [[3.0, 0.0], [0.1, 0.0]]}
})";

// Arms in the bar's layer with a thin wall between them: links hit the obstacle.
constexpr const char* kSameScene = R"({
  "format": "dualarm-scene/1",
  "name": "validity-same",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "arms_layer": "same",
  "obstacles": [{"name": "post", "polygon": [[4.98, 3], [5.02, 3], [5.02, 3.2], [4.98, 3.2]]}],
  "arms": [
    {"name": "left", "base": [3, 1], "links": [2, 1.5]},
    {"name": "right", "base": [7, 1], "links": [2, 1.5]}
  ],
  "object": {"length": 2},
  "start": {"object": [5, 7, 0], "arms": [[1.5, 0.0], [1.6, 0.0]]},
  "goal": {"object": [5, 7, 0], "arms": [[1.5, 0.0], [1.6, 0.0]]}
})";

Config arms_at(const Scene& scene, std::vector<double> left, std::vector<double> right) {
  Config c;
  c.object = scene.start.object;
  c.arms = {std::move(left), std::move(right)};
  return c;
}

// The checker's verdict on the single motion a -> b.
bool checker_accepts(Scene scene, const Config& a, const Config& b) {
  scene.start = a;
  scene.goal = b;
  Plan plan;
  plan.status = PlanStatus::Solved;
  PlanSegment seg;
  seg.kind = SegmentKind::TwoArmTransit;
  seg.waypoints = {a, b};
  plan.segments = {seg};
  return check_plan(scene, plan).valid;
}

// A seeded generator local to the test: splitmix64, one draw per call.
struct SplitMix {
  std::uint64_t state;
  double uniform(double lo, double hi) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    const double u = static_cast<double>(z >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }
};

// Arms in the bar's layer with thick links, a block between them and the bar within their reach:
// transits graze all three.
constexpr const char* kSameThickScene = R"({
  "format": "dualarm-scene/1",
  "name": "validity-same-thick",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "arms_layer": "same",
  "obstacles": [{"name": "block", "polygon": [[4.6, 2.5], [5.4, 2.5], [5.4, 3.5], [4.6, 3.5]]}],
  "arms": [
    {"name": "left", "base": [3, 1], "links": [2, 1.5, 1], "radius": 0.12},
    {"name": "right", "base": [7, 1], "links": [2, 1.5, 1], "radius": 0.08,
     "joint_limits": [null, [-2.5, 2.5], null]}
  ],
  "object": {"length": 2, "radius": 0.05},
  "start": {"object": [5, 5.2, 0.3], "arms": [[1.5, 0.0, 0.0], [1.6, 0.0, 0.0]]},
  "goal": {"object": [5, 5.2, 0.3], "arms": [[1.5, 0.0, 0.0], [1.6, 0.0, 0.0]]}
})";

// The sampling, as the spec defines it, `density` times as dense: every sample k / n of a -> b,
// std::lerp per value, within the stops and free of collision. A motion proven free passes it at
// any density.
bool sampled_free(const Validity& v, const Config& a, const Config& b, long density = 1) {
  const long n = density * motion_steps(*v.scene, a, b);
  for (long k = 1; k < n; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n);
    Config c = a;
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t j = 0; j < c.arms[i].size(); ++j) {
        c.arms[i][j] = std::lerp(a.arms[i][j], b.arms[i][j], t);
      }
    }
    c.object = {std::lerp(a.object.x, b.object.x, t), std::lerp(a.object.y, b.object.y, t),
                std::lerp(a.object.theta, b.object.theta, t)};
    if (!v.is_free(c)) return false;
  }
  return true;
}

// What a refused motion must show: a configuration of it that collides (the proof's t), or a
// stretch left unproven only where the clearance is below a hair.
void check_refusal(const Validity& v, const Config& a, const Config& b) {
  const MotionProof proof = v.prove_motion(a, b);
  REQUIRE(proof.verdict != MotionVerdict::Free);
  if (proof.verdict == MotionVerdict::Collides) {
    Config c = a;
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t j = 0; j < c.arms[i].size(); ++j) {
        c.arms[i][j] = std::lerp(a.arms[i][j], b.arms[i][j], proof.t);
      }
    }
    c.object = {std::lerp(a.object.x, b.object.x, proof.t),
                std::lerp(a.object.y, b.object.y, proof.t),
                std::lerp(a.object.theta, b.object.theta, proof.t)};
    CHECK_FALSE(v.first_collision(c).free);
  } else {
    CHECK(proof.verdict == MotionVerdict::NotProven);
    CHECK(proof.clearance_m < 1e-6);
  }
}

// One motion of a sweep across contact, `gap` from it: free ends, a verdict that the reference
// sampling does not contradict (a motion proven free passes it, dense too), and free exactly for a
// positive gap away from contact. Returns the verdict.
bool graze(const Validity& v, const Config& from, const Config& to, double gap, bool reference) {
  REQUIRE(v.is_free(from));
  REQUIRE(v.is_free(to));
  const bool seam = v.is_motion_free(from, to);
  if (seam) {
    CHECK(reference);
    CHECK(sampled_free(v, from, to, 7));
  } else {
    check_refusal(v, from, to);
  }
  if (std::abs(gap) > 1e-4) CHECK(seam == (gap > 0.0));
  return seam;
}

// Both arms of kSameThickScene gripping the bar at `pose` (arm i's last link at phi[i], its
// effector `gap` short of grasp point i along it, elbows `elbow`), or false.
bool grip(const Scene& scene, const Pose& pose, const std::array<double, 2>& phi, double gap,
          int elbow, Config& out) {
  out.object = pose;
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec2 g = grasp_point(scene.object, pose, static_cast<int>(i)) -
                   gap * Vec2{std::cos(phi[i]), std::sin(phi[i])};
    const Ik3Result ik = ik_3link(scene.arms[i], g, phi[i]);
    if (ik.count == 0) return false;
    const auto& q = ik.solutions[ik.count == 2 && elbow < 0 ? 1 : 0];
    out.arms[i] = {q[0], q[1], q[2]};
  }
  return true;
}

}  // namespace

TEST_CASE("a motion that does not move needs one step", "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  CHECK(motion_steps(scene, scene.start, scene.start) == 1);
}

TEST_CASE("motion steps follow the joint step, the travel bound and the bar's motion",
          "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  const double travel_step = 0.001 * scene.diagonal();
  Config b = scene.start;

  SECTION("an elbow turn moves the effector by at most l2 * dq") {
    const double dq = 0.05;
    b.arms[0][1] += dq;
    const double expected = std::ceil(std::max(dq / (0.5 * kPi / 180.0), 2.0 * dq / travel_step));
    CHECK(motion_steps(scene, scene.start, b) == static_cast<long>(expected));
  }
  SECTION("a shoulder turn moves the effector by at most (l1 + l1 + l2) * dq") {
    // the bound sums l_m times the turn of link m's absolute angle, which both joints add to
    const double dq = 0.05;
    b.arms[1][0] -= dq;
    CHECK(motion_steps(scene, scene.start, b) ==
          static_cast<long>(std::ceil((2.0 * dq + 2.0 * dq) / travel_step)));
  }
  SECTION("a tiny joint turn is bounded by the joint step") {
    SamplingSettings coarse;
    coarse.travel_step_fraction = 1.0;
    b.arms[0][1] += 0.1;
    CHECK(motion_steps(scene, scene.start, b, coarse) ==
          static_cast<long>(std::ceil(0.1 / coarse.joint_step_rad)));
  }
  SECTION("the bar counts its translation plus its turn times its half length") {
    b.object.x += 0.3;
    b.object.y += 0.4;
    b.object.theta += 0.2;
    CHECK(motion_steps(scene, scene.start, b) ==
          static_cast<long>(std::ceil((0.5 + 0.2 * 1.0) / travel_step)));
  }
  SECTION("a motion too long to count saturates, and the unbounded count says how long") {
    b.arms[0][0] += 1e300;
    CHECK(motion_steps(scene, scene.start, b) == kMaxMotionSteps);
    CHECK(motion_steps_unbounded(scene, scene.start, b) > 1e300);
  }
}

TEST_CASE("a configuration is free only without collision and within the joint limits",
          "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  const Validity v(scene);
  CHECK(v.is_free(scene.start));
  // the right arm folded back over the left one
  CHECK_FALSE(v.is_free(arms_at(scene, {3.0, 0.0}, {kPi, 0.0})));
  // collision-free, but the right elbow is past its limit of 2 rad
  CHECK_FALSE(v.is_free(arms_at(scene, {3.0, 0.0}, {0.1, 2.1})));
  CHECK(v.is_free(arms_at(scene, {3.0, 0.0}, {0.1, 2.0})));
  // the left elbow has no stop
  CHECK(v.is_free(arms_at(scene, {3.0, 9.0}, {0.1, 0.0})));
}

TEST_CASE("a motion between free ends fails when it sweeps through the other arm", "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  const Validity v(scene);
  // the left arm points left; the right arm, pointing right, swings up to just short of it
  const Config a = arms_at(scene, {kPi, 0.0}, {0.0, 0.0});
  const Config b = arms_at(scene, {kPi, 0.0}, {kPi - 0.4, 0.0});
  REQUIRE(v.is_free(a));
  REQUIRE(v.is_free(b));
  CHECK(v.is_motion_free(a, b));
  // the same end reached the other way round, down through pointing left, crosses the left arm
  const Config c = arms_at(scene, {kPi, 0.0}, {kPi - 0.4 - kTwoPi, 0.0});
  REQUIRE(v.is_free(c));
  CHECK_FALSE(v.is_motion_free(a, c));
  CHECK_FALSE(v.is_interior_free(a, c));
  CHECK_FALSE(checker_accepts(scene, a, c));
}

TEST_CASE("a motion fails when either end is not free, but its interior may be", "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  const Validity v(scene);
  const Config a = arms_at(scene, {3.0, 0.0}, {0.1, 0.0});
  const Config b = arms_at(scene, {3.0, 0.0}, {0.1, 2.2});  // elbow past its limit
  CHECK_FALSE(v.is_motion_free(a, b));
  CHECK_FALSE(v.is_motion_free(b, a));
  const Config c = arms_at(scene, {3.0, 0.0}, {0.1, 2.0});
  CHECK(v.is_motion_free(a, c));
  // only the end is past the limit, but so is the motion's last stretch before it, though no
  // sample at the spec's density lands there
  const Config d = arms_at(scene, {3.0, 0.0}, {0.1, 2.0 + 1e-6});
  CHECK_FALSE(v.is_motion_free(a, d));
  CHECK_FALSE(v.is_interior_free(a, d));
}

TEST_CASE("a thin post that a link sweeps across is found by the sampling", "[validity]") {
  const Scene scene = parse_scene(kSameScene);
  const Validity v(scene);
  // the left arm's effector sweeps across the 4 cm post at 1.5 m from its elbow
  const Config a = arms_at(scene, {0.3, 0.9}, {1.6, 0.0});
  const Config b = arms_at(scene, {0.3, 1.6}, {1.6, 0.0});
  REQUIRE(v.is_free(a));
  REQUIRE(v.is_free(b));
  CHECK_FALSE(v.is_motion_free(a, b));
  CHECK_FALSE(checker_accepts(scene, a, b));
}

TEST_CASE("the seam and the path checker give the same verdict on every motion", "[validity]") {
  const std::string text = GENERATE(std::string(kAboveScene), std::string(kSameScene));
  const Scene scene = parse_scene(text);
  INFO("scene " << scene.name);
  const Validity v(scene);
  SplitMix rng{7};
  int accepted = 0;
  int refused = 0;
  for (int trial = 0; trial < 150; ++trial) {
    Config a = scene.start;
    for (auto& arm : a.arms) {
      for (double& q : arm) q = rng.uniform(-kPi, kPi);
    }
    Config b = a;
    for (auto& arm : b.arms) {
      for (double& q : arm) q += rng.uniform(-0.6, 0.6);
    }
    const bool seam = v.is_motion_free(a, b);
    INFO("trial " << trial);
    CHECK(seam == checker_accepts(scene, a, b));
    (seam ? accepted : refused) += 1;
  }
  // both verdicts occur, so the agreement says something
  CHECK(accepted > 10);
  CHECK(refused > 10);
}

TEST_CASE(
    "in the bar's layer, with the bar fixed, motions between free ends get the checker's "
    "verdict",
    "[validity]") {
  const Scene scene = parse_scene(kSameThickScene);
  const Validity v(scene);
  SplitMix rng{23};
  int accepted = 0;
  int refused = 0;
  for (int trial = 0; trial < 40000 && (accepted < 200 || refused < 100); ++trial) {
    Config a = scene.start;
    for (auto& arm : a.arms) {
      for (double& q : arm) q = rng.uniform(-kPi, kPi);
    }
    if (!v.is_free(a)) continue;
    // one arm or both, far or near
    const double reach = rng.uniform(0.05, 2.5);
    const bool both = rng.uniform(0.0, 1.0) < 0.5;
    Config b = a;
    for (std::size_t i = 0; i < (both ? 2U : 1U); ++i) {
      for (double& q : b.arms[i]) q += rng.uniform(-reach, reach);
    }
    if (!v.is_free(b)) continue;
    const bool seam = v.is_motion_free(a, b);
    INFO("trial " << trial);
    CHECK(seam == checker_accepts(scene, a, b));
    (seam ? accepted : refused) += 1;
  }
  // free ends with blocked motions between them, and long free motions: both occur
  CHECK(accepted >= 200);
  CHECK(refused >= 100);
}

TEST_CASE("with the bar moving, motions proven free pass the sampling, the grips' included",
          "[validity]") {
  const Scene scene = parse_scene(kSameThickScene);
  const Validity v(scene);
  SplitMix rng{41};
  int accepted = 0;
  int refused = 0;
  int gripped_accepted = 0;
  int gripped_refused = 0;
  for (int trial = 0; trial < 40000 && (accepted < 150 || refused < 150 || gripped_accepted < 50 ||
                                        gripped_refused < 50);
       ++trial) {
    const bool gripping = trial % 2 == 0;
    Config a = scene.start;
    Config b = scene.start;
    const Pose p{rng.uniform(3.5, 6.5), rng.uniform(3.8, 5.5), rng.uniform(-0.6, 0.6)};
    const double reach = rng.uniform(0.001, 0.2);
    const Pose q{p.x + rng.uniform(-reach, reach), p.y + rng.uniform(-reach, reach),
                 p.theta + rng.uniform(-reach, reach)};
    if (gripping) {
      // a transfer's step: both ends gripped, the straight motion between them strays a little
      const std::array<double, 2> phi{rng.uniform(0.3, 2.8), rng.uniform(0.3, 2.8)};
      const std::array<double, 2> phi_b{phi[0] + rng.uniform(-reach, reach),
                                        phi[1] + rng.uniform(-reach, reach)};
      // up to 9 mm past the grasp point along the last link: the gripper's 1 cm still covers
      // the bar at the ends, and the stray between them may or may not push the link into it
      const double gap = rng.uniform(-0.009, 0.004);
      const int elbow = rng.uniform(0.0, 1.0) < 0.5 ? 1 : -1;
      if (!grip(scene, p, phi, gap, elbow, a) || !grip(scene, q, phi_b, gap, elbow, b)) continue;
      for (std::size_t i = 0; i < 2; ++i) {
        for (std::size_t j = 0; j < 3; ++j)
          b.arms[i][j] = nearest_equivalent(b.arms[i][j], a.arms[i][j]);
      }
    } else {
      for (auto& arm : a.arms) {
        for (double& x : arm) x = rng.uniform(-kPi, kPi);
      }
      b = a;
      for (auto& arm : b.arms) {
        for (double& x : arm) x += rng.uniform(-2.0 * reach, 2.0 * reach);
      }
      // the bar too, across the block's top at times
      a.object = {p.x, p.y - 0.8, p.theta};
      b.object = {p.x + 4.0 * (q.x - p.x), p.y - 0.8 + 4.0 * (q.y - p.y),
                  p.theta + 4.0 * (q.theta - p.theta)};
    }
    if (!v.is_free(a) || !v.is_free(b)) continue;
    const bool seam = v.is_motion_free(a, b);
    INFO("trial " << trial);
    if (seam) {
      CHECK(sampled_free(v, a, b, 3));
    } else {
      check_refusal(v, a, b);
    }
    (seam ? accepted : refused) += 1;
    if (gripping) (seam ? gripped_accepted : gripped_refused) += 1;
  }
  CHECK(accepted >= 150);
  CHECK(refused >= 150);
  // gripped: the straight motion strays from the grasp by less than the gap, or by more
  CHECK(gripped_accepted >= 50);
  CHECK(gripped_refused >= 50);
}

TEST_CASE(
    "a bar that sweeps past the block or a link is proven free or refused on both sides of "
    "contact",
    "[validity]") {
  // kSameThickScene's block, small arms at the sides, out of the bar's way unless it dips
  Scene scene = parse_scene(kSameThickScene);
  scene.arms[0].base = {1.0, 0.5};
  scene.arms[1].base = {9.0, 0.5};
  for (Arm& arm : scene.arms) arm.links = {0.5, 0.5, 0.3};
  const Validity v(scene);
  Config arms = scene.start;
  arms.arms = {std::vector<double>{kPi / 2.0, 0.0, 0.0},
               // link 1 up to (9, 1), link 2 right to (9.5, 1), link 3 down
               std::vector<double>{kPi / 2.0, -kPi / 2.0, -kPi / 2.0}};
  int accepted = 0;
  int refused = 0;
  for (int k = 0; k <= 40; ++k) {
    const double gap = 0.0005 * (k - 20);
    // over the block's top (y = 3.5) from left of it to right of it, the bar's radius 0.05
    Config a = arms;
    Config b = arms;
    a.object = {2.5, 3.55 + gap, 0.0};
    b.object = {7.5, 3.55 + gap, 0.0};
    // upright, its lower end over the right arm's link 2 (radius 0.08, at y = 1) while the arm
    // stands still
    Config c = arms;
    Config d = arms;
    c.object = {8.6, 2.13 + gap, kPi / 2.0};
    d.object = {9.8, 2.13 + gap, kPi / 2.0};
    INFO("gap " << gap);
    for (const auto& [from, to] : {std::pair{a, b}, std::pair{c, d}}) {
      const bool seam = graze(v, from, to, gap, sampled_free(v, from, to));
      (seam ? accepted : refused) += 1;
    }
  }
  CHECK(accepted > 0);
  CHECK(refused > 0);
}

TEST_CASE("with the bar fixed, the arms' probe agrees with is_free and measures their clearance",
          "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  const Validity v(scene);
  SplitMix rng{11};
  int free = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Config c = scene.start;
    for (auto& arm : c.arms) {
      for (double& q : arm) q = rng.uniform(-kPi, kPi);
    }
    const ArmsProbe probe = v.probe_arms(c);
    INFO("trial " << trial << ", clearance " << probe.clearance);
    CHECK(probe.free == v.is_free(c));
    // the clearance is positive exactly when free, apart from the right elbow's limit
    if (c.arms[1][1] >= -2.0 && c.arms[1][1] <= 2.0) CHECK(probe.free == (probe.clearance > 0.0));
    if (probe.free) ++free;
  }
  CHECK(free > 50);
  CHECK(free < 350);

  // the left arm pointing left along y = 1, the right one pointing up from (6, 1): 2 m apart
  const Config apart = arms_at(scene, {kPi, 0.0}, {kPi / 2.0, 0.0});
  CHECK_THAT(v.probe_arms(apart).clearance,
             Catch::Matchers::WithinAbs(2.0 - 0.2 - kContactEpsilon, 1e-12));
}

TEST_CASE("a motion is proven free when the ends' clearances exceed the arms' travel",
          "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  const Validity v(scene);
  const Config a = arms_at(scene, {kPi, 0.0}, {kPi / 2.0, 0.0});
  const double ca = v.probe_arms(a).clearance;  // 1.8 m

  // the right elbow turns 0.4 rad: its link 2 (2 m) travels at most 0.8 m
  const Config b = arms_at(scene, {kPi, 0.0}, {kPi / 2.0, 0.4});
  CHECK(v.proves_motion_free(a, ca, b, v.probe_arms(b).clearance));
  // claimed clearances below the travel prove nothing
  CHECK_FALSE(v.proves_motion_free(a, 0.3, b, 0.3));
  // a moving bar, or arms in the bar's layer, are outside the proof
  Config moved = b;
  moved.object.x += 0.1;
  CHECK_FALSE(v.proves_motion_free(a, ca, moved, 10.0));
  const Scene same = parse_scene(kSameScene);
  const Validity vs(same);
  CHECK_FALSE(vs.proves_motion_free(same.start, 10.0, same.start, 10.0));
  CHECK(vs.probe_arms(same.start).free);

  // every motion it proves, the checker accepts
  SplitMix rng{5};
  int proven = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Config p = scene.start;
    for (auto& arm : p.arms) {
      for (double& q : arm) q = rng.uniform(-kPi, kPi);
    }
    Config q = p;
    for (auto& arm : q.arms) {
      for (double& x : arm) x += rng.uniform(-0.3, 0.3);
    }
    const ArmsProbe pp = v.probe_arms(p);
    const ArmsProbe pq = v.probe_arms(q);
    if (!pp.free || !pq.free || !v.proves_motion_free(p, pp.clearance, q, pq.clearance)) continue;
    ++proven;
    INFO("trial " << trial);
    CHECK(checker_accepts(scene, p, q));
  }
  CHECK(proven > 10);
}

TEST_CASE("motions that graze the other arm get the checker's verdict on both sides of contact",
          "[validity]") {
  // (the checker proves motions through the same seam)
  const Scene scene = parse_scene(kAboveScene);
  const Validity v(scene);
  // the right arm points straight up from (6, 1); the left arm's elbow stands 2.2 m + gap left of
  // it, and link 2 (2 m) swings from -0.5 to 0.5 rad absolute, its tip passing the right arm at the
  // gap (radii 0.1 each): free for a positive gap, touching for a negative one
  int accepted = 0;
  int refused = 0;
  for (int k = 0; k <= 40; ++k) {
    const double gap = 0.0005 * (k - 20);
    const double q1 = std::acos((-0.2 - gap) / 2.0);
    const Config a = arms_at(scene, {q1, -0.5 - q1}, {kPi / 2.0, 0.0});
    const Config b = arms_at(scene, {q1, 0.5 - q1}, {kPi / 2.0, 0.0});
    INFO("gap " << gap);
    const bool seam = graze(v, a, b, gap, checker_accepts(scene, a, b));
    (seam ? accepted : refused) += 1;
  }
  CHECK(accepted > 0);
  CHECK(refused > 0);
}

TEST_CASE("a link that cuts a corner between two samples is refused, not missed", "[validity]") {
  // The left arm from (1, 1), link 1 at 45 degrees: its elbow E = (1 + sqrt 2, 1 + sqrt 2). A small
  // square post has its corner on link 2's line, 1.495 m out along it, 5 mm inside the effector's
  // reach: the link meets the post only while it points within about 3.3 mrad of the corner.
  Scene scene = parse_scene(kSameScene);
  scene.arms[0].base = {1.0, 1.0};
  const double e = 1.0 + std::sqrt(2.0);
  const double c = e + 1.495 / std::sqrt(2.0);
  scene.obstacles[0].polygon = {{c, c}, {c + 0.04, c}, {c + 0.04, c + 0.04}, {c, c + 0.04}};
  scene.obstacles[0].box = points_box(scene.obstacles[0].polygon);
  const Validity v(scene);
  // link 2 sweeps across the corner in one joint step of 0.5 degrees: the spec's samples are the
  // two ends, 4.2 mrad to either side of it, and both miss the post
  const Config a = arms_at(scene, {kPi / 4.0, -0.0042}, {1.6, 0.0});
  const Config b = arms_at(scene, {kPi / 4.0, 0.0043}, {1.6, 0.0});
  REQUIRE(motion_steps(scene, a, b) == 1);
  REQUIRE(v.is_free(a));
  REQUIRE(v.is_free(b));
  CHECK(sampled_free(v, a, b));
  const MotionProof proof = v.prove_motion(a, b);
  CHECK(proof.verdict == MotionVerdict::Collides);
  CHECK(proof.t > 0.0);
  CHECK(proof.t < 1.0);
  check_refusal(v, a, b);
  CHECK_FALSE(sampled_free(v, a, b, 64));  // denser sampling finds it too
  CHECK_FALSE(v.is_motion_free(a, b));
  CHECK_FALSE(checker_accepts(scene, a, b));
  // passing 2 mm outside the reach instead, the same sweep is proven free
  Scene clear = scene;
  const double f = c + 0.007 / std::sqrt(2.0);
  clear.obstacles[0].polygon = {{f, f}, {f + 0.04, f}, {f + 0.04, f + 0.04}, {f, f + 0.04}};
  clear.obstacles[0].box = points_box(clear.obstacles[0].polygon);
  const Validity vc(clear);
  CHECK(vc.prove_motion(a, b).verdict == MotionVerdict::Free);
  CHECK(checker_accepts(clear, a, b));
}

TEST_CASE("a proof stops at a graze below its floor and within its budget", "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  // the left arm's tip swings past the right arm, which points up from (6, 1): at its nearest the
  // gap between the capsules is `gap`
  const auto sweep = [&](double gap) {
    const double q1 = std::acos((-0.2 - gap) / 2.0);
    return std::pair{arms_at(scene, {q1, -0.5 - q1}, {kPi / 2.0, 0.0}),
                     arms_at(scene, {q1, 0.5 - q1}, {kPi / 2.0, 0.0})};
  };
  const Validity v(scene);
  SECTION("a gap of a few epsilons is proven, a touch is not") {
    const auto [a, b] = sweep(5e-9);
    CHECK(v.prove_motion(a, b).verdict == MotionVerdict::Free);
    const auto [c, d] = sweep(0.0);
    CHECK(v.prove_motion(c, d).verdict != MotionVerdict::Free);
  }
  SECTION("a budget too small to prove a close pass refuses it") {
    ProofSettings tight;
    tight.max_evaluations = 8;
    const Validity vt(scene, {}, tight);
    const auto [a, b] = sweep(1e-4);
    const MotionProof proof = vt.prove_motion(a, b);
    CHECK(proof.verdict == MotionVerdict::NotProven);
    CHECK(proof.group == 2);  // the two arms
    CHECK(proof.evaluations <= 9);
    CHECK(v.prove_motion(a, b).verdict == MotionVerdict::Free);
  }
  SECTION("keep_going stops a long proof") {
    const auto [a, b] = sweep(1e-7);
    int asked = 0;
    const std::function<bool()> stop = [&] { return ++asked < 2; };
    const MotionProof proof = v.prove_motion(a, b, &stop);
    CHECK(proof.verdict == MotionVerdict::Stopped);
    CHECK(asked == 2);
  }
}

namespace {

// Elbows and effectors of both 2-link arms of `c`, and their links' directions.
struct TwoLinkPoints {
  std::array<Vec2, 2> elbow{};
  std::array<Vec2, 2> effector{};
  TwoLinkDirections directions{};
};

TwoLinkPoints two_link_points(const Scene& scene, const Config& c) {
  TwoLinkPoints out;
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    const ArmPoints p = forward_kinematics(arm, c.arms[i]);
    out.elbow[i] = p.p[1];
    out.effector[i] = p.effector();
    out.directions.link1[i] = (p.p[1] - arm.base) / arm.links[0];
    out.directions.link2[i] = (p.effector() - p.p[1]) / arm.links[1];
  }
  return out;
}

}  // namespace

TEST_CASE("the two-link fast path never finds the arms apart where the exact model has them touch",
          "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  const Validity v(scene);
  const ClearanceRange wide{0.0, 100.0};
  SplitMix rng{23};
  int apart = 0;
  int touching = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    Config c = scene.start;
    for (auto& arm : c.arms) {
      for (double& q : arm) q = rng.uniform(-kPi, kPi);
    }
    const TwoLinkPoints p = two_link_points(scene, c);
    const double fast = v.two_link_clearance(p.elbow, p.effector, wide);
    const bool exact_free = v.first_collision(c).free;
    INFO("trial " << trial << ", fast clearance " << fast);
    if (fast > kContactEpsilon) CHECK(exact_free);
    if (exact_free) CHECK(fast > 0.0);
    // the same distance as the exact model's, which is less the contact epsilon too
    if (fast > 0.0) {
      CHECK_THAT(fast,
                 Catch::Matchers::WithinAbs(v.probe_arms(c).clearance + kContactEpsilon, 1e-12));
      // and the same from the links' directions
      CHECK_THAT(v.two_link_clearance(p.directions, wide), Catch::Matchers::WithinAbs(fast, 1e-12));
    } else {
      CHECK(fast == 0.0);
    }
    (exact_free ? apart : touching) += 1;
  }
  CHECK(apart > 500);
  CHECK(touching > 500);
}

TEST_CASE("the two-link fast path agrees with the exact model on both sides of contact",
          "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  const Validity v(scene);
  // the left arm straight up along x = 4, the right one straight, its tip `gap` beyond the
  // radii from the left arm's links
  for (const double gap : {-1e-3, -1e-9, 0.0, 0.5e-9, 0.9e-9, 1.1e-9, 2e-9, 1e-8, 1e-3}) {
    const double alpha = std::acos((-2.0 + 0.2 + gap) / 4.0);
    const Config c = arms_at(scene, {kPi / 2.0, 0.0}, {alpha, 0.0});
    const TwoLinkPoints p = two_link_points(scene, c);
    const double fast = v.two_link_clearance(p.elbow, p.effector, {kContactEpsilon, 100.0});
    const bool exact_free = v.first_collision(c).free;
    INFO("gap " << gap << ", fast clearance " << fast);
    CHECK(exact_free == (gap > kContactEpsilon));
    CHECK((fast > kContactEpsilon) == exact_free);
    if (std::abs(gap) > 1e-6)
      CHECK_THAT(fast, Catch::Matchers::WithinAbs(std::max(gap, kContactEpsilon), 1e-12));
  }
}

TEST_CASE("the two-link fast path answers within its floor and its cap", "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  const Validity v(scene);
  // 2 m apart less the radii: 1.8 m of clearance
  const TwoLinkPoints p = two_link_points(scene, arms_at(scene, {kPi, 0.0}, {kPi / 2.0, 0.0}));
  CHECK_THAT(v.two_link_clearance(p.elbow, p.effector, {0.0, 100.0}),
             Catch::Matchers::WithinAbs(1.8, 1e-12));
  CHECK(v.two_link_clearance(p.elbow, p.effector, {0.0, 1.0}) == 1.0);
  CHECK(v.two_link_clearance(p.elbow, p.effector, {2.0, 3.0}) == 2.0);
}

TEST_CASE("every motion the two-link fast path keeps apart, the exact proof finds free",
          "[validity]") {
  const Scene scene = parse_scene(kAboveScene);
  const Validity v(scene);
  const ClearanceRange range{0.0, 100.0};
  SplitMix rng{29};
  int proven = 0;
  int halved = 0;  // proven only by testing halves
  for (int trial = 0; trial < 600; ++trial) {
    Config a = scene.start;
    for (auto& arm : a.arms) {
      for (double& q : arm) q = rng.uniform(-kPi, kPi);
    }
    Config b = a;
    for (auto& arm : b.arms) {
      for (double& q : arm) q += rng.uniform(-0.4, 0.4);
    }
    if (!v.is_free(a) || !v.is_free(b)) continue;
    // the bound on the travel of the arms' link points, summed over the arms
    double travel = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
      const double turn1 = std::abs(b.arms[i][0] - a.arms[i][0]);
      const double turn2 = turn1 + std::abs(b.arms[i][1] - a.arms[i][1]);
      travel += scene.arms[i].links[0] * turn1 + scene.arms[i].links[1] * turn2;
    }
    const TwoLinkPoints pa = two_link_points(scene, a);
    const TwoLinkPoints pb = two_link_points(scene, b);
    const double ca = v.two_link_clearance(pa.elbow, pa.effector, range);
    const double cb = v.two_link_clearance(pb.elbow, pb.effector, range);
    if (!v.two_link_motion_clear(pa.directions, ca, pb.directions, cb, travel, 3, range)) continue;
    ++proven;
    if (!(ca + cb > travel)) ++halved;
    INFO("trial " << trial);
    CHECK(v.prove_motion(a, b).verdict == MotionVerdict::Free);
  }
  CHECK(proven > 50);
  CHECK(halved > 5);
}

}  // namespace dualarm
