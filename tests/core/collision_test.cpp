// Every colliding pair of the spec, at touching and near-miss distances, in both arm layers.

#include "dualarm/collision.h"

#include "dualarm/kinematics.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <new>
#include <type_traits>
#include <vector>

namespace {

// Counts heap allocations of the whole test program, so a test can show a query makes none.
std::atomic<long> allocations{0};

void* counted_malloc(std::size_t size) noexcept {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}

void* counted_new(std::size_t size) {
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}

}  // namespace

// Every non-aligned form is replaced, so that each block is freed by the family that made it.
void* operator new(std::size_t size) {
  return counted_new(size);
}
void* operator new[](std::size_t size) {
  return counted_new(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace {

using namespace dualarm;

constexpr double kNear = 1e-8;                     // m, a near miss: ten contact epsilons
constexpr double kWithin = 0.5 * kContactEpsilon;  // m, a gap that still collides

Arm make_arm(const char* name, Vec2 base, std::vector<double> links, double radius) {
  Arm arm;
  arm.name = name;
  arm.base = base;
  arm.links = std::move(links);
  arm.radius = radius;
  arm.limits.assign(arm.links.size(), JointLimit{});
  arm.max_velocity.assign(arm.links.size(), 1.0);
  arm.max_acceleration.assign(arm.links.size(), 2.0);
  return arm;
}

Obstacle make_obstacle(const char* name, std::vector<Vec2> polygon) {
  Obstacle o;
  o.name = name;
  o.polygon = std::move(polygon);
  o.box = points_box(o.polygon);
  return o;
}

// A 10 x 10 room: a block at [4, 6]^2, an unnamed U (notch x in (7.5, 8.5), y > 7.5), arm "left"
// at (1, 1) of radius 0.25, arm "right" at (9, 1) of radius 0.125, a bar of length 2 and radius
// 0.0625. Every value is exact in binary so that touching is exact.
Scene make_scene() {
  Scene scene;
  scene.workspace = {{0, 0}, {10, 10}};
  scene.obstacles.push_back(make_obstacle("block", {{4, 4}, {6, 4}, {6, 6}, {4, 6}}));
  scene.obstacles.push_back(make_obstacle("", {{6.5, 6.5},
                                               {9.5, 6.5},
                                               {9.5, 9.5},
                                               {8.5, 9.5},
                                               {8.5, 7.5},
                                               {7.5, 7.5},
                                               {7.5, 9.5},
                                               {6.5, 9.5}}));
  scene.arms[0] = make_arm("left", {1, 1}, {3.0, 2.0}, 0.25);
  scene.arms[1] = make_arm("right", {9, 1}, {3.0, 2.0}, 0.125);
  scene.object.length = 2.0;
  scene.object.radius = 0.0625;
  scene.object.grasp_points = {Vec2{-1.0, 0.0}, Vec2{1.0, 0.0}};
  return scene;
}

ArmPoints chain(std::initializer_list<Vec2> points) {
  ArmPoints out;
  out.n = static_cast<int>(points.size()) - 1;
  std::size_t i = 0;
  for (const Vec2& p : points) out.p[i++] = p;
  return out;
}

// Out of everyone's way.
const ArmPoints kLeftParked = chain({{1, 1}, {2, 1}, {3, 1}});
const ArmPoints kRightParked = chain({{9, 1}, {8, 1}, {7, 1}});
constexpr Pose kBarParked{2.0, 8.0, 0.0};

CollisionResult check(const Scene& scene, const ArmPoints& left, const ArmPoints& right,
                      const Pose& bar) {
  const CollisionModel model = make_collision_model(scene);
  return check_collision(model, {left, right}, bar);
}

BodyRef link(int arm, int index) {
  return {BodyKind::Link, arm, index};
}
BodyRef obstacle(int index) {
  return {BodyKind::Obstacle, -1, index};
}
constexpr BodyRef kBar{BodyKind::Bar, -1, -1};
constexpr BodyRef kWall{BodyKind::Wall, -1, -1};

bool same(const BodyRef& a, const BodyRef& b) {
  return a.kind == b.kind && a.arm == b.arm && a.index == b.index;
}

// The result is a collision of exactly this pair, in this order.
bool collides(const CollisionResult& r, const BodyRef& a, const BodyRef& b) {
  return !r.free && same(r.a, a) && same(r.b, b);
}

}  // namespace

TEST_CASE("the collision model precomputes tip lengths and obstacle boxes", "[collision]") {
  const Scene scene = make_scene();
  const CollisionModel model = make_collision_model(scene);
  CHECK(model.scene == &scene);
  // the gripper length of a bar of 2 m: min(0.005 * 2, 0.01) m
  CHECK(gripper_length(scene) == 0.01);
  CHECK(model.tip_exempt[0] == 0.25 + 0.0625 + 0.01);
  CHECK(model.tip_exempt[1] == 0.125 + 0.0625 + 0.01);
  REQUIRE(model.obstacle_boxes.size() == 2);
  CHECK(model.obstacle_boxes[1].lo == Vec2{6.5, 6.5});
  CHECK(model.obstacle_boxes[1].hi == Vec2{9.5, 9.5});
  CHECK(model.obstacles_box.lo == Vec2{4, 4});
  CHECK(model.obstacles_box.hi == Vec2{9.5, 9.5});
}

TEST_CASE("a configuration clear of everything is free", "[collision]") {
  const Scene scene = make_scene();
  const CollisionResult r = check(scene, kLeftParked, kRightParked, kBarParked);
  CHECK(r.free);
  CHECK(r.a.kind == BodyKind::None);
}

TEST_CASE("a link touching an obstacle at its radius collides and a near miss is free",
          "[collision]") {
  const double radius = GENERATE(0.0, 0.25, 0.5);
  Scene scene = make_scene();
  scene.arms[0].radius = radius;
  const double y = 4.0 - radius;  // link 2 runs along the block's bottom edge, radius below it
  CHECK(collides(check(scene, chain({{1, 1}, {1, y}, {5, y}}), kRightParked, kBarParked),
                 link(0, 1), obstacle(0)));
  CHECK(
      check(scene, chain({{1, 1}, {1, y - kNear}, {5, y - kNear}}), kRightParked, kBarParked).free);
  CHECK(collides(
      check(scene, chain({{1, 1}, {1, y - kWithin}, {5, y - kWithin}}), kRightParked, kBarParked),
      link(0, 1), obstacle(0)));
  // End-on, against the block's left edge.
  CHECK(collides(check(scene, chain({{1, 1}, {1, 5}, {4 - radius, 5}}), kRightParked, kBarParked),
                 link(0, 1), obstacle(0)));
  CHECK(check(scene, chain({{1, 1}, {1, 5}, {4 - radius - kNear, 5}}), kRightParked, kBarParked)
            .free);
}

TEST_CASE("a link lying wholly inside a non-convex obstacle collides, one in its notch is free",
          "[collision]") {
  Scene scene = make_scene();
  scene.arms[0].radius = 0.0;
  scene.arms[1].radius = 0.0;
  // A U around the left arm's base: the left arm of the U is x in [0.5, 1.5], the notch x in
  // (1.5, 2.5) and y in (1.5, 3.5).
  scene.obstacles = {make_obstacle("u", {{0.5, 0.5},
                                         {3.5, 0.5},
                                         {3.5, 3.5},
                                         {2.5, 3.5},
                                         {2.5, 1.5},
                                         {1.5, 1.5},
                                         {1.5, 3.5},
                                         {0.5, 3.5}})};
  CHECK(collides(check(scene, chain({{1, 1}, {1, 2}, {1.25, 3}}), kRightParked, kBarParked),
                 link(0, 0), obstacle(0)));
  // The left arm reaching from above into the notch without touching its walls.
  CHECK(check(scene, chain({{2, 6}, {2, 4}, {2.25, 1.75}}), kRightParked, kBarParked).free);
  CHECK(collides(check(scene, chain({{2, 6}, {2, 4}, {2.25, 1.5}}), kRightParked, kBarParked),
                 link(0, 1), obstacle(0)));
}

TEST_CASE("a link just inside the wall is free and one touching it collides", "[collision]") {
  const Scene scene = make_scene();
  constexpr Pose bar{5.0, 8.0, 0.0};
  // Link 2 of the left arm (radius 0.25) reaching for each wall in turn: the point where it
  // touches, and the way out.
  const std::vector<std::pair<Vec2, Vec2>> reaches{
      {{9.75, 3}, {1, 0}},
      {{0.25, 3}, {-1, 0}},
      {{1, 9.75}, {0, 1}},
      {{1, 0.25}, {0, -1}},
  };
  for (const auto& reaching : reaches) {
    const Vec2 touch = reaching.first;
    const Vec2 out = reaching.second;
    INFO("reaching " << touch.transpose());
    const auto reach = [&](double beyond) {
      return check(scene, chain({{1, 1}, {1, 3}, touch + beyond * out}), kRightParked, bar);
    };
    CHECK(reach(-kNear).free);
    for (double beyond : {-kWithin, 0.0, kNear}) {
      CHECK(collides(reach(beyond), link(0, 1), kWall));
    }
  }
}

TEST_CASE("links of the two arms collide at the sum of their radii", "[collision]") {
  const Scene scene = make_scene();  // radii 0.25 + 0.125
  const ArmPoints left = chain({{1, 1}, {1, 3}, {4, 3}});
  CHECK(collides(check(scene, left, chain({{9, 1}, {9, 3}, {4.375, 3}}), kBarParked), link(0, 1),
                 link(1, 1)));
  CHECK(check(scene, left, chain({{9, 1}, {9, 3}, {4.375 + kNear, 3}}), kBarParked).free);
  CHECK(collides(check(scene, left, chain({{9, 1}, {9, 3}, {4.375 + kWithin, 3}}), kBarParked),
                 link(0, 1), link(1, 1)));
  // Side by side: link 1 of the right arm parallel below link 2 of the left arm.
  CHECK(collides(check(scene, left, chain({{3, 2.625}, {9, 2.625}, {9, 1}}), kBarParked),
                 link(0, 1), link(1, 0)));
  CHECK(
      check(scene, left, chain({{3, 2.625 - kNear}, {9, 2.625 - kNear}, {9, 1}}), kBarParked).free);
}

TEST_CASE("zero-radius links of the two arms collide when they cross or touch", "[collision]") {
  Scene scene = make_scene();
  scene.arms[0].radius = 0.0;
  scene.arms[1].radius = 0.0;
  const ArmPoints left = chain({{1, 1}, {3, 3}, {3.5, 2}});
  CHECK(collides(check(scene, left, chain({{9, 1}, {3, 1}, {1, 3}}), kBarParked), link(0, 0),
                 link(1, 1)));
  CHECK(collides(check(scene, left, chain({{9, 1}, {5, 2}, {3.5, 2}}), kBarParked), link(0, 1),
                 link(1, 1)));
  CHECK(check(scene, left, chain({{9, 1}, {5, 2}, {3.5 + kNear, 2}}), kBarParked).free);
  // two effectors on one point: touching, whatever the rounding leaves of their distance
  const ArmPoints right = chain({{9, 1}, {5, 2}, {3.5 + 3e-15, 2}});
  CHECK(collides(check(scene, left, right, kBarParked), link(0, 1), link(1, 1)));
}

TEST_CASE("links of one arm never collide with each other", "[collision]") {
  Scene scene = make_scene();
  scene.arms[0] = make_arm("left", {1, 1}, {4.0, 2.0, 3.0}, 0.25);
  // Link 3 folds back across link 1.
  CHECK(check(scene, chain({{1, 1}, {5, 1}, {3, 3}, {3, 0.5}}), kRightParked, kBarParked).free);
}

TEST_CASE("a link collides with the bar at the sum of their radii", "[collision]") {
  const Scene scene = make_scene();  // left radius 0.25, bar 0.0625
  const ArmPoints left = chain({{1, 1}, {1, 5}, {2, 5}});
  // The bar's end A is 0.3125 right of link 1.
  CHECK(collides(check(scene, left, kRightParked, {2.3125, 3, 0}), link(0, 0), kBar));
  CHECK(check(scene, left, kRightParked, {2.3125 + kNear, 3, 0}).free);
  // The other arm's links collide with the bar too.
  const ArmPoints right = chain({{9, 1}, {9, 3}, {7, 3}});
  CHECK(collides(check(scene, kLeftParked, right, {7.8125, 2, 0}), link(1, 0), kBar));
  CHECK(check(scene, kLeftParked, right, {7.8125 - kNear, 2, 0}).free);
}

TEST_CASE("the tip of the last link is exempt from the bar and the part before it is not",
          "[collision]") {
  const Scene scene = make_scene();
  const double tip = 0.25 + 0.0625 + 0.01;  // left arm radius + bar radius + gripper length
  const ArmPoints left = chain({{1, 1}, {1, 2.5}, {4, 2.5}});  // effector (4, 2.5)
  const auto bar_across_at = [](double x) { return Pose{x, 2.5, 0.5 * kPi}; };
  // The bar's axis through the effector, and just inside the exempt length.
  CHECK(check(scene, left, kRightParked, bar_across_at(4.0)).free);
  CHECK(check(scene, left, kRightParked, bar_across_at(4.0 - 0.01 + 1e-7)).free);
  // Just before the exempt length, and well before it.
  CHECK(collides(check(scene, left, kRightParked, bar_across_at(4.0 - 0.01 - 1e-7)), link(0, 1),
                 kBar));
  CHECK(collides(check(scene, left, kRightParked, bar_across_at(3.0)), link(0, 1), kBar));
  // The bar in line with the last link, its end A on the effector.
  CHECK(check(scene, left, kRightParked, {5.0, 2.5, 0.0}).free);
  CHECK(collides(check(scene, left, kRightParked, {5.0 - (tip - 0.3125) - 1e-7, 2.5, 0.0}),
                 link(0, 1), kBar));
}

TEST_CASE("both arms grasping the bar's ends are free; pushing one in collides", "[collision]") {
  const Scene scene = make_scene();
  constexpr Pose bar{5.0, 3.0, 0.0};  // A = (4, 3), B = (6, 3)
  const ArmPoints left = chain({{1, 1}, {4, 1}, {4, 3}});
  CHECK(check(scene, left, chain({{9, 1}, {6, 1}, {6, 3}}), bar).free);
  // The right arm's tip is 0.1875 + 0.01 long; pushed 0.005 past B its tip alone meets the bar,
  // pushed 0.02 past its link does.
  CHECK(check(scene, left, chain({{9, 1}, {6, 1}, {6, 3 + 0.005}}), bar).free);
  CHECK(
      collides(check(scene, left, chain({{9, 1}, {6, 1}, {6, 3 + 0.02}}), bar), link(1, 1), kBar));
}

TEST_CASE("a last link no longer than its tip is wholly exempt from the bar", "[collision]") {
  Scene scene = make_scene();
  scene.arms[0].radius = 0.0;
  scene.object.radius = 0.0;  // the tip is the gripper length, 0.01 m
  // The bar crosses the last link 0.0025 above its start.
  const Pose bar{1.5, 3.0 + 0.0025, 0.0};
  CHECK(check(scene, chain({{1, 1}, {1, 3}, {1, 3 + 0.005}}), kRightParked, bar).free);
  CHECK(collides(check(scene, chain({{1, 1}, {1, 3}, {1, 3 + 0.02}}), kRightParked, bar),
                 link(0, 1), kBar));
}

TEST_CASE("the bar collides with an obstacle at its radius", "[collision]") {
  const Scene scene = make_scene();
  CHECK(collides(check(scene, kLeftParked, kRightParked, {5.0, 3.9375, 0.0}), kBar, obstacle(0)));
  CHECK(check(scene, kLeftParked, kRightParked, {5.0, 3.9375 - kNear, 0.0}).free);
  CHECK(collides(check(scene, kLeftParked, kRightParked, {5.0, 5.0, 0.3}), kBar, obstacle(0)));
  // Inside the U's notch it is free; touching the notch floor it collides with obstacle 2.
  CHECK(check(scene, kLeftParked, kRightParked, {8.0, 8.75, 0.5 * kPi}).free);
  CHECK(collides(check(scene, kLeftParked, kRightParked, {8.0, 8.5625, 0.5 * kPi}), kBar,
                 obstacle(1)));
}

TEST_CASE("the bar just inside the wall is free and touching it collides", "[collision]") {
  const Scene scene = make_scene();
  CHECK(check(scene, kLeftParked, kRightParked, {8.9375 - kNear, 5.0, 0.0}).free);
  CHECK(collides(check(scene, kLeftParked, kRightParked, {8.9375, 5.0, 0.0}), kBar, kWall));
  CHECK(collides(check(scene, kLeftParked, kRightParked, {8.9375 + kNear, 5.0, 0.0}), kBar, kWall));
  CHECK(check(scene, kLeftParked, kRightParked, {1.0625 + kNear, 5.0, kPi}).free);
  CHECK(collides(check(scene, kLeftParked, kRightParked, {1.0625, 5.0, kPi}), kBar, kWall));
  CHECK(collides(check(scene, kLeftParked, kRightParked, {1.0625 - kNear, 5.0, kPi}), kBar, kWall));
}

TEST_CASE("layer 'above' frees the links from obstacles, walls and the bar but not each other",
          "[collision]") {
  Scene same = make_scene();
  Scene above = make_scene();
  above.arms_layer = ArmsLayer::Above;
  const CollisionModel same_model = make_collision_model(same);
  const CollisionModel above_model = make_collision_model(above);
  const auto config = [](std::vector<double> q0, std::vector<double> q1, Pose bar) {
    Config c;
    c.arms = {std::move(q0), std::move(q1)};
    c.object = bar;
    return c;
  };
  const std::vector<double> right_parked{kPi, 0.0};  // (6, 1), (4, 1)

  // Link 2 of the left arm along the diagonal into the block.
  const Config into_block = config({0.25 * kPi, 0.0}, right_parked, kBarParked);
  CHECK(collides(check_collision(same_model, into_block), link(0, 1), obstacle(0)));
  CHECK(check_collision(above_model, into_block).free);

  // Link 2 of the left arm folded out through the left wall.
  const Config through_wall = config({0.5 * kPi, 0.5 * kPi}, right_parked, kBarParked);
  CHECK(collides(check_collision(same_model, through_wall), link(0, 1), kWall));
  CHECK(check_collision(above_model, through_wall).free);

  // The bar across link 1 of the left arm.
  const Config across_bar = config({0.5 * kPi, -0.5 * kPi}, right_parked, {2.0, 2.5, 0.0});
  CHECK(collides(check_collision(same_model, across_bar), link(0, 0), kBar));
  CHECK(check_collision(above_model, across_bar).free);

  // The two arms overlapping along y = 1.
  const Config arms_overlap = config({0.0, 0.0}, right_parked, kBarParked);
  CHECK(collides(check_collision(same_model, arms_overlap), link(0, 0), link(1, 1)));
  CHECK(collides(check_collision(above_model, arms_overlap), link(0, 0), link(1, 1)));

  // The bar still meets obstacles and walls.
  const Config bar_in_block = config({0.5 * kPi, 0.0}, right_parked, {5.0, 5.0, 0.0});
  CHECK(collides(check_collision(above_model, bar_in_block), kBar, obstacle(0)));
  const Config bar_out = config({0.5 * kPi, 0.0}, right_parked, {9.5, 5.0, 0.0});
  CHECK(collides(check_collision(above_model, bar_out), kBar, kWall));
}

TEST_CASE("the first colliding pair is reported in the documented order", "[collision]") {
  const Scene scene = make_scene();
  // Bar through the wall, left link 2 in the block, right link 2 in the U, arms crossing.
  const ArmPoints left = chain({{1, 1}, {5, 5}, {8, 8}});
  const ArmPoints right = chain({{9, 1}, {5, 5}, {1, 9}});
  const Pose out{0.5, 5.0, 0.0};
  CHECK(collides(check(scene, left, right, out), kBar, kWall));
  CHECK(collides(check(scene, left, right, kBarParked), link(0, 0), obstacle(0)));
  const ArmPoints right_in_u = chain({{9, 1}, {9, 3}, {8, 7}});
  CHECK(collides(check(scene, kLeftParked, right_in_u, kBarParked), link(1, 1), obstacle(1)));
}

TEST_CASE("joint limits are inclusive and report the offending joint", "[collision]") {
  Scene scene = make_scene();
  scene.arms[0].limits[1] = {true, -1.0, 1.0};
  scene.arms[1].limits[0] = {true, -3.0, 3.0};
  Config c;
  c.arms = {std::vector<double>{50.0, 1.0}, std::vector<double>{-3.0, 7.0}};
  int arm = -1;
  int joint = -1;
  CHECK(within_joint_limits(scene, c, &arm, &joint));
  CHECK(arm == -1);

  c.arms[0][1] = 1.0 + 1e-12;
  CHECK_FALSE(within_joint_limits(scene, c, &arm, &joint));
  CHECK(arm == 0);
  CHECK(joint == 1);

  c.arms[0][1] = 0.0;
  c.arms[1][0] = -3.5;
  CHECK_FALSE(within_joint_limits(scene, c, &arm, &joint));
  CHECK(arm == 1);
  CHECK(joint == 0);

  c.arms[1][0] = NAN;
  CHECK_FALSE(within_joint_limits(scene, c));
}

TEST_CASE("bodies and collisions are described with names, or numbers from 1", "[collision]") {
  Scene scene = make_scene();
  CHECK(describe_body(scene, link(0, 1)) == "arm 'left' link 2");
  CHECK(describe_body(scene, kBar) == "bar");
  CHECK(describe_body(scene, obstacle(0)) == "obstacle 'block'");
  CHECK(describe_body(scene, obstacle(1)) == "obstacle 2");
  CHECK(describe_body(scene, kWall) == "wall");
  scene.arms[1].name.clear();
  CHECK(describe_body(scene, link(1, 0)) == "arm 2 link 1");
  CHECK(describe_collision(scene, {false, link(0, 1), obstacle(0)}) ==
        "arm 'left' link 2 and obstacle 'block'");
  CHECK(describe_collision(scene, {}) == "no collision");
}

TEST_CASE("an arm's clearance of the scene is its least distance to the wall, obstacles and bar",
          "[collision]") {
  const Scene scene = make_scene();
  const CollisionModel model = make_collision_model(scene);
  const Segment parked_bar = bar_segment(scene.object, kBarParked);
  // parked along y = 1 with radius 0.25: 0.75 m from the floor and from the left wall
  CHECK_THAT(arm_scene_clearance(model, 0, kLeftParked, parked_bar),
             Catch::Matchers::WithinAbs(0.75 - kContactEpsilon, 1e-12));
  // link 2 ends 0.5 m below the block (radius 0.25): 0.25 m
  CHECK_THAT(arm_scene_clearance(model, 0, chain({{1, 1}, {5, 1}, {5, 3.5}}), parked_bar),
             Catch::Matchers::WithinAbs(0.25 - kContactEpsilon, 1e-12));
  // a link inside the block: its radius below zero
  CHECK(arm_scene_clearance(model, 0, chain({{1, 1}, {4.5, 4.5}, {5, 5}}), parked_bar) <= 0.0);

  // random arms and bars: positive exactly when check_collision's pairs of the arm are free, and
  // it falls at most by how far the links move
  const Arm& arm = scene.arms[1];
  std::uint64_t state = 3;
  const auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  int clear = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::vector<double> p = {uniform(-kPi, kPi), uniform(-kPi, kPi)};
    const std::vector<double> q = {p[0] + uniform(-0.05, 0.05), p[1] + uniform(-0.05, 0.05)};
    const Segment bar =
        bar_segment(scene.object, {uniform(3, 9), uniform(1, 5), uniform(-kPi, kPi)});
    const ArmPoints pp = forward_kinematics(arm, p);
    const double c = arm_scene_clearance(model, 1, pp, bar);
    INFO("trial " << trial << ", clearance " << c);
    CHECK((c > 0.0) == (arm_clear_of_scene(model, 1, pp) && arm_clear_of_bar(model, 1, pp, bar)));
    const double travel = arm.links[0] * std::abs(q[0] - p[0]) +
                          arm.links[1] * (std::abs(q[0] - p[0]) + std::abs(q[1] - p[1]));
    CHECK(std::abs(arm_scene_clearance(model, 1, forward_kinematics(arm, q), bar) - c) <=
          travel + 1e-12);
    if (c > 0.0) ++clear;
  }
  CHECK(clear > 200);
  CHECK(clear < 1800);
}

TEST_CASE("collision queries allocate nothing", "[collision]") {
  static_assert(std::is_trivially_destructible_v<ArmPoints>);
  static_assert(std::is_trivially_destructible_v<CollisionResult>);
  const Scene scene = make_scene();
  const long at_start = allocations.load();
  const CollisionModel model = make_collision_model(scene);
  REQUIRE(allocations.load() > at_start);  // the counter does see the model's boxes
  Config c;
  c.arms = {std::vector<double>{0.25 * kPi, 0.0}, std::vector<double>{kPi, 0.0}};
  c.object = {5.0, 8.0, 0.1};
  int colliding = 0;
  const long before = allocations.load();
  for (int i = 0; i < 1000; ++i) {
    c.arms[0][0] = 0.001 * i;
    c.object.y = 2.0 + 0.006 * i;
    colliding += check_collision(model, c).free ? 0 : 1;
    colliding += check_collision(model, {kLeftParked, kRightParked}, c.object).free ? 0 : 1;
  }
  const long after = allocations.load();
  CHECK(after - before == 0);
  CHECK(colliding > 0);  // the loop did reach colliding configurations
}
