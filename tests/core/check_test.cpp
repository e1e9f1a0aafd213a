// The path checker: every fixture of tests/data/plans/manifest.json gets the verdict the manifest
// states, and small hand-built plans pin the continuous proof, the closure's sampling density, the
// tolerances at their edges and the reporting of stretches.

#include "support.h"

#include "dualarm/check.h"

#include "dualarm/collision.h"
#include "dualarm/geometry.h"
#include "dualarm/kinematics.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace dualarm {
namespace {

using test::read_repo_file;

// 10 m x 10 m, no obstacle, two stretched-out 2-link arms of radius 0 and a bar of length 2 far
// above them: every body is free unless a test adds something.
Scene open_scene() {
  Scene s;
  s.name = "open";
  s.workspace = {{0.0, 0.0}, {10.0, 10.0}};
  for (std::size_t i = 0; i < 2; ++i) {
    Arm& a = s.arms[i];
    a.name = i == 0 ? "left" : "right";
    a.base = i == 0 ? Vec2{3.0, 1.0} : Vec2{8.0, 1.0};
    a.links = {2.0, 2.0};
    a.limits = {JointLimit{}, JointLimit{true, -3.0, 3.0}};
    a.max_velocity = {1.0, 1.0};
    a.max_acceleration = {2.0, 2.0};
  }
  s.object.length = 2.0;
  s.object.grasp_points = {Vec2{-1.0, 0.0}, Vec2{1.0, 0.0}};
  s.start.object = {5.0, 9.0, 0.0};
  s.start.arms = {std::vector<double>{0.2, 0.0}, std::vector<double>{kPi / 2.0, 0.0}};
  s.goal = s.start;
  return s;
}

Config config(const Pose& object, std::vector<double> left, std::vector<double> right) {
  Config c;
  c.object = object;
  c.arms = {std::move(left), std::move(right)};
  return c;
}

PlanSegment segment(SegmentKind kind, std::vector<Config> waypoints) {
  PlanSegment seg;
  seg.kind = kind;
  seg.waypoints = std::move(waypoints);
  if (kind == SegmentKind::OneArmTransit) seg.arm = 1;
  return seg;
}

Plan solved(std::vector<PlanSegment> segments) {
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.segments = std::move(segments);
  return plan;
}

// A scene whose start and goal are the two waypoints of a single two-arm transit.
Plan one_motion(Scene& scene, const Config& from, const Config& to) {
  scene.start = from;
  scene.goal = to;
  return solved({segment(SegmentKind::TwoArmTransit, {from, to})});
}

// Both arms of open_scene() holding the bar at (5, 4, 0), elbows outside.
Config held_bar(const Scene& scene) {
  const Pose pose{5.0, 4.0, 0.0};
  for (const GraspConfig& g : grasp_configurations(scene, pose, {0, 1})) {
    if (g.elbow == std::array<int, 2>{-1, +1}) {
      return config(pose, {g.q[0][0], g.q[0][1]}, {g.q[1][0], g.q[1][1]});
    }
  }
  FAIL("open_scene() has no grasp configuration at (5, 4, 0)");
  return {};
}

std::vector<std::string> rules(const CheckReport& r) {
  std::vector<std::string> out;
  for (const Violation& v : r.violations) out.push_back(v.rule);
  return out;
}

}  // namespace

TEST_CASE("every plan fixture gets the verdict, first rule, segment and waypoint of the manifest",
          "[check]") {
  const auto manifest = nlohmann::json::parse(read_repo_file("tests/data/plans/manifest.json"));
  const auto& cases = manifest.at("cases");
  REQUIRE(cases.size() >= 12);

  int valid = 0;
  std::vector<std::string> rules_seen;
  for (const auto& c : cases) {
    const std::string name = c.at("name").get<std::string>();
    INFO("case " << name);
    const Scene scene = parse_scene(read_repo_file(c.at("scene").get<std::string>()));
    const Plan plan = parse_plan(read_repo_file(c.at("plan").get<std::string>()), scene);
    const CheckReport report = check_plan(scene, plan);

    CHECK(report.valid == c.at("valid").get<bool>());
    if (c.at("valid").get<bool>()) {
      ++valid;
      CHECK(report.violations.empty());
      CHECK(report.samples > 0);
      continue;
    }
    REQUIRE_FALSE(report.violations.empty());
    const Violation& first = report.violations.front();
    INFO("first violation: " << first.rule << " at " << first.segment << "/" << first.waypoint
                             << ": " << first.message);
    CHECK(first.rule == c.at("rule").get<std::string>());
    CHECK(first.segment == (c.at("segment").is_null() ? -1 : c.at("segment").get<int>()));
    CHECK(first.waypoint == (c.at("waypoint").is_null() ? -1 : c.at("waypoint").get<int>()));
    CHECK_FALSE(first.message.empty());
    rules_seen.push_back(first.rule);
  }

  // at least one valid plan and one invalid plan per rule
  CHECK(valid >= 1);
  for (const char* rule : {"status", "structure", "start", "goal", "continuity", "bar-moves",
                           "closure", "holding-arm", "collision", "joint-limit"}) {
    INFO("rule " << rule);
    CHECK(std::find(rules_seen.begin(), rules_seen.end(), rule) != rules_seen.end());
  }
}

TEST_CASE("the upper-layer fixture really passes an arm over the ridge", "[check]") {
  const Scene scene = parse_scene(read_repo_file("tests/data/scenes/check-above.json"));
  const Plan plan =
      parse_plan(read_repo_file("tests/data/plans/above-arms-cross-over-ridge.json"), scene);
  REQUIRE(scene.arms_layer == ArmsLayer::Above);
  REQUIRE(check_plan(scene, plan).valid);
  int over_ridge = 0;
  for (const PlanSegment& seg : plan.segments) {
    for (const Config& c : seg.waypoints) {
      for (std::size_t i = 0; i < 2; ++i) {
        const ArmPoints p = forward_kinematics(scene.arms[i], c.arms[i]);
        for (int k = 0; k < p.n; ++k) {
          if (segment_polygon_distance(p.link(k), scene.obstacles[0].polygon) <=
              scene.arms[i].radius) {
            ++over_ridge;
          }
        }
      }
    }
  }
  CHECK(over_ridge > 0);
}

TEST_CASE("the valid manipulation fixture holds the bar with tips that overlap it", "[check]") {
  const Scene scene = parse_scene(read_repo_file("tests/data/scenes/check-basic.json"));
  const Plan plan = parse_plan(read_repo_file("tests/data/plans/basic-valid.json"), scene);
  REQUIRE(scene.arms_layer == ArmsLayer::Same);
  REQUIRE(check_plan(scene, plan).valid);
  // without the tip exemption every transfer waypoint would be a link-bar collision
  int transfers = 0;
  for (const PlanSegment& seg : plan.segments) {
    if (seg.kind != SegmentKind::Transfer) continue;
    ++transfers;
    for (const Config& c : seg.waypoints) {
      const Segment bar = bar_segment(scene.object, c.object);
      for (std::size_t i = 0; i < 2; ++i) {
        const Vec2 tip = effector_point(scene.arms[i], c.arms[i]);
        CHECK(point_segment_distance(tip, bar) < scene.arms[i].radius + scene.object.radius);
      }
    }
  }
  CHECK(transfers == 2);
}

TEST_CASE("a plan that is not solved gets one status violation", "[check]") {
  const Scene scene = open_scene();
  Plan plan;
  plan.status = GENERATE(PlanStatus::Failed, PlanStatus::Timeout, PlanStatus::Cancelled,
                         PlanStatus::InvalidScene);
  const CheckReport r = check_plan(scene, plan);
  CHECK_FALSE(r.valid);
  REQUIRE(r.violations.size() == 1);
  CHECK(r.violations[0].rule == "status");
  CHECK(r.violations[0].message.find(to_string(plan.status)) != std::string::npos);
}

TEST_CASE("hand-built plans with a broken structure are rejected without crashing", "[check]") {
  Scene scene = open_scene();
  const Config rest = scene.start;
  Plan plan = solved({segment(SegmentKind::TwoArmTransit, {rest, rest})});
  REQUIRE(check_plan(scene, plan).valid);

  const int mutation = GENERATE(range(0, 8));
  int segment_index = 0;
  switch (mutation) {
    case 0:  // no segment at all
      plan.segments.clear();
      segment_index = -1;
      break;
    case 1:
      plan.segments[0].waypoints.pop_back();
      break;
    case 2:
      plan.segments[0].waypoints.clear();
      break;
    case 3:
      plan.segments[0].kind = SegmentKind::Transfer;
      plan.segments[0].pairing = {1, 1};
      break;
    case 4:
      plan.segments[0].kind = SegmentKind::OneArmTransit;
      plan.segments[0].arm = 2;
      break;
    case 5:
      plan.segments[0].waypoints[1].arms[0].push_back(0.0);
      break;
    case 6:
      plan.segments[0].waypoints[1].arms[1].clear();
      break;
    case 7:
      plan.segments[0].waypoints[1].object.theta = std::numeric_limits<double>::quiet_NaN();
      break;
  }
  INFO("mutation " << mutation);
  const CheckReport r = check_plan(scene, plan);
  CHECK_FALSE(r.valid);
  REQUIRE_FALSE(r.violations.empty());
  for (const Violation& v : r.violations) CHECK(v.rule == "structure");
  CHECK(r.violations[0].segment == segment_index);
  CHECK(r.samples == 0);
}

TEST_CASE("a motion too long to sample is refused as structure", "[check]") {
  Scene scene = open_scene();
  Config far = scene.start;
  far.arms[0][0] += 1e9;  // free joint: a billion radians is legal but absurd
  const Plan plan = one_motion(scene, scene.start, far);
  const CheckReport r = check_plan(scene, plan);
  REQUIRE(r.violations.size() == 1);
  CHECK(r.violations[0].rule == "structure");
  CHECK(r.samples == 0);
}

TEST_CASE("the closure's sampling follows the joint and travel bounds", "[check]") {
  Scene scene = open_scene();
  CheckSettings settings;
  settings.max_violations = 1000;

  SECTION("arm joints: n = ceil(sum_m l_m sum_{j<=m} |dq_j| / (0.001 diagonal))") {
    // joint 1 turns 0.1 rad: 0.1 / 0.5 degrees = 11.5 steps; travel 2 * 0.1 + 2 * 0.1 = 0.4 m
    // over 0.0141421 m steps = 28.3, so 29 steps and 30 samples
    Config to = scene.start;
    to.arms[0][0] += 0.1;
    const CheckReport r = check_plan(scene, one_motion(scene, scene.start, to), settings);
    CHECK(r.valid);
    CHECK(motion_steps(scene, scene.start, to) == 29);
  }
  SECTION("a large joint turn of a short arm is sampled every 0.5 degrees") {
    // joint 2 turns 1 rad on a link of 0.1 m: 114.6 steps of 0.5 degrees beat 7.1 travel steps
    scene.arms[0].links = {2.0, 0.1};
    Config to = scene.start;
    to.arms[0][1] += 1.0;
    const CheckReport r = check_plan(scene, one_motion(scene, scene.start, to), settings);
    CHECK(r.valid);
    CHECK(motion_steps(scene, scene.start, to) == 115);
  }
  SECTION("the bar: |d(x, y)| + |d theta| max(L / 2, |grasp point|)") {
    // a transfer whose arms do not follow the bar: closure fails but every sample is tested
    for (const Vec2& g : {Vec2{1.0, 0.0}, Vec2{0.0, 1.5}}) {
      scene.object.grasp_points = {Vec2{-1.0, 0.0}, g};
      Config to = scene.start;
      to.object = {5.3, 9.0, 0.2};
      Plan plan = one_motion(scene, scene.start, to);
      plan.segments[0].kind = SegmentKind::Transfer;
      const CheckReport r = check_plan(scene, plan, settings);
      CHECK_FALSE(r.valid);
      // 0.3 + 0.2 * 1.0 = 0.5 m: 35.4 -> 36 steps; 0.3 + 0.2 * 1.5 = 0.6 m: 42.4 -> 43 steps
      CHECK(motion_steps(scene, scene.start, to) == (g.y() == 0.0 ? 36 : 43));
    }
  }
  SECTION("a motion that moves nothing is one step") {
    const CheckReport r = check_plan(scene, one_motion(scene, scene.start, scene.start), settings);
    CHECK(r.valid);
    CHECK(motion_steps(scene, scene.start, scene.start) == 1);
    CHECK(r.samples == 2);  // the proof evaluates the two ends and is done
  }
}

TEST_CASE("a collision in a gap smaller than one step of any sampling is found", "[check]") {
  Scene scene = open_scene();
  // a 2 cm post 3.5 m from the left base, at 0.7 rad: the stretched arm sweeps over it
  const Vec2 c = scene.arms[0].base + 3.5 * Vec2{std::cos(0.7), std::sin(0.7)};
  Obstacle post;
  post.name = "post";
  post.polygon = {c + Vec2{-0.01, -0.01}, c + Vec2{0.01, -0.01}, c + Vec2{0.01, 0.01},
                  c + Vec2{-0.01, 0.01}};
  post.box = points_box(post.polygon);
  scene.obstacles.push_back(post);
  Config to = scene.start;
  to.arms[0][0] = 1.2;
  const Plan plan = one_motion(scene, scene.start, to);

  const CheckReport fine = check_plan(scene, plan);
  CHECK_FALSE(fine.valid);
  REQUIRE(fine.violations.size() == 1);
  CHECK(fine.violations[0].rule == "collision");
  CHECK(fine.violations[0].segment == 0);
  CHECK(fine.violations[0].waypoint == 0);
  CHECK(fine.violations[0].message.find("arm 'left' link 2 and obstacle 'post'") !=
        std::string::npos);
  // the post is at 0.5 of the sweep from 0.2 to 1.2 rad and 0.003 rad wide each side; the
  // default sampling steps 4 m of tip travel in 283 steps of 0.0035 rad
  CHECK_THAT(fine.violations[0].t, Catch::Matchers::WithinAbs(0.5, 0.004));

  // 15 steps of 0.067 rad would sample the shoulder at 0.667 and 0.733 rad, on either side of the
  // post; the proof does not depend on the sampling and finds the post all the same
  CheckSettings coarse;
  coarse.joint_step_rad = 0.07;
  coarse.travel_step_fraction = 0.05;
  const CheckReport still = check_plan(scene, plan, coarse);
  CHECK_FALSE(still.valid);
  REQUIRE(still.violations.size() == 1);
  CHECK(still.violations[0].rule == "collision");
}

TEST_CASE("a collision stretch is reported once, separate stretches once each", "[check]") {
  Scene scene = open_scene();
  Obstacle slab;
  slab.name = "slab";
  slab.polygon = {{5.0, 2.0}, {6.0, 2.0}, {6.0, 3.0}, {5.0, 3.0}};
  slab.box = points_box(slab.polygon);
  scene.obstacles.push_back(slab);
  const Pose bar = scene.start.object;
  const Config low = scene.start;                              // passes under the slab
  const Config into = config(bar, {0.45, 0.0}, low.arms[1]);   // through the slab
  const Config deeper = config(bar, {0.5, 0.0}, low.arms[1]);  // still through it
  const Config high = config(bar, {1.2, 0.0}, low.arms[1]);    // above it

  SECTION("three waypoints in a row inside the slab") {
    scene.goal = high;
    const Plan plan =
        solved({segment(SegmentKind::TwoArmTransit, {low, into, deeper, into, high})});
    const CheckReport r = check_plan(scene, plan);
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].rule == "collision");
    CHECK(r.violations[0].waypoint == 0);
  }
  SECTION("in, out and in again") {
    scene.goal = high;
    const Plan plan = solved({segment(SegmentKind::TwoArmTransit, {low, high, low, high})});
    const CheckReport r = check_plan(scene, plan);
    REQUIRE(r.violations.size() == 3);
    for (int k = 0; k < 3; ++k) {
      CHECK(r.violations[static_cast<std::size_t>(k)].rule == "collision");
      CHECK(r.violations[static_cast<std::size_t>(k)].waypoint == k);
    }
  }
}

TEST_CASE("violations come in path order and stop at max_violations", "[check]") {
  Scene scene = open_scene();
  const Config a = scene.start;
  Config b = a;
  b.arms[0][0] += 0.1;
  // the bar moves in every transit, and every segment starts 1e-3 away from the last end
  std::vector<PlanSegment> segments;
  for (int k = 0; k < 6; ++k) {
    Config from = k % 2 == 0 ? a : b;
    Config to = k % 2 == 0 ? b : a;
    from.object.x += 1e-3 * k;
    to.object.x += 1e-3 * k + 5e-4;
    segments.push_back(segment(SegmentKind::TwoArmTransit, {from, to}));
  }
  const Plan plan = solved(segments);
  CheckSettings settings;
  settings.max_violations = GENERATE(1, 4, 100);
  const CheckReport r = check_plan(scene, plan, settings);
  CHECK_FALSE(r.valid);
  CHECK(static_cast<int>(r.violations.size()) == std::min(settings.max_violations, 12));
  for (std::size_t k = 1; k < r.violations.size(); ++k) {
    const Violation& p = r.violations[k - 1];
    const Violation& v = r.violations[k];
    CHECK(std::make_tuple(p.segment, p.waypoint, p.t) <=
          std::make_tuple(v.segment, v.waypoint, v.t));
  }
  CHECK(r.violations[0].rule == "bar-moves");
}

TEST_CASE("tolerances hold just inside and fail just outside", "[check]") {
  Scene scene = open_scene();
  const double diagonal = scene.diagonal();
  const double factor = GENERATE(0.9, 1.1);
  const bool inside = factor < 1.0;
  INFO("factor " << factor);

  SECTION("start and goal within 1e-6") {
    Config to = scene.start;
    to.arms[0][0] += 0.1;
    Plan plan = one_motion(scene, scene.start, to);
    const bool at_goal = GENERATE(false, true);
    Config& c = at_goal ? plan.segments[0].waypoints[1] : plan.segments[0].waypoints[0];
    c.arms[1][1] += factor * 1e-6;  // a limited joint: plain difference
    const CheckReport r = check_plan(scene, plan);
    CHECK(r.valid == inside);
    if (!inside) CHECK(rules(r) == std::vector<std::string>{at_goal ? "goal" : "start"});
  }
  SECTION("continuity within 1e-9") {
    Config mid = scene.start;
    mid.arms[0][0] += 0.1;
    scene.goal = scene.start;
    Plan plan = solved({segment(SegmentKind::TwoArmTransit, {scene.start, mid}),
                        segment(SegmentKind::TwoArmTransit, {mid, scene.start})});
    plan.segments[1].waypoints[0].arms[0][0] += factor * 1e-9;
    const CheckReport r = check_plan(scene, plan);
    CHECK(r.valid == inside);
    if (!inside) CHECK(rules(r) == std::vector<std::string>{"continuity"});
  }
  SECTION("a fixed bar within 1e-9") {
    Config to = scene.start;
    to.object.theta += factor * 1e-9;
    const CheckReport r = check_plan(scene, one_motion(scene, scene.start, to));
    CHECK(r.valid == inside);
    if (!inside) CHECK(rules(r) == std::vector<std::string>{"bar-moves"});
  }
  SECTION("closure at a waypoint within 1e-6 of the diagonal") {
    Config held = held_bar(scene);
    held.object.y += factor * 1e-6 * diagonal;  // the bar off both effectors, away from the links
    scene.start = scene.goal = held;
    Plan plan = solved({segment(SegmentKind::Transfer, {held, held})});
    const CheckReport r = check_plan(scene, plan);
    CHECK(r.valid == inside);
    if (!inside) {
      CHECK(rules(r) == std::vector<std::string>{"closure", "closure"});
      CHECK(r.violations[0].waypoint == 0);
      CHECK(r.violations[0].message.find("arm 'left'") != std::string::npos);
      CHECK(r.violations[1].message.find("arm 'right'") != std::string::npos);
    }
  }
  SECTION("closure at a waypoint within 1e-4 m however large the workspace") {
    // 1000 m by 1000 m: 1e-6 of the diagonal would be 1.4 mm, the absolute cap is 0.1 mm
    scene.workspace = {{0.0, 0.0}, {1000.0, 1000.0}};
    Config held = held_bar(scene);
    held.object.y += factor * 1e-4;
    scene.start = scene.goal = held;
    Plan plan = solved({segment(SegmentKind::Transfer, {held, held})});
    const CheckReport r = check_plan(scene, plan);
    CHECK(r.valid == inside);
    if (!inside) {
      CHECK(rules(r) == std::vector<std::string>{"closure", "closure"});
      CHECK(r.violations[0].message.find("tolerance 0.0001 m") != std::string::npos);
    }
  }
  SECTION("the holding arm of a one-arm transit within 1e-6 of the diagonal") {
    Config held = held_bar(scene);
    scene.start = scene.goal = held;
    Config away = held;
    away.arms[1][1] += 0.3;
    Plan plan = solved({segment(SegmentKind::OneArmTransit, {held, away, held})});
    REQUIRE(check_plan(scene, plan).valid);
    // turn the holding arm's shoulder so its effector moves by factor * 1e-6 diagonal
    const double reach = (effector_point(scene.arms[0], held.arms[0]) - scene.arms[0].base).norm();
    for (Config& c : plan.segments[0].waypoints) c.arms[0][0] -= factor * 1e-6 * diagonal / reach;
    scene.start = plan.segments[0].waypoints.front();
    scene.goal = plan.segments[0].waypoints.back();
    const CheckReport r = check_plan(scene, plan);
    CHECK(r.valid == inside);
    if (!inside) {
      REQUIRE_FALSE(r.violations.empty());
      CHECK(r.violations[0].rule == "holding-arm");
      CHECK(r.violations[0].message.find("arm 'left'") != std::string::npos);
    }
  }
  SECTION("closure between waypoints within the gripper length") {
    // Two parallel stretched arms 2 m apart turn their shoulders together by delta while the bar
    // slides along the chord between the end positions of the effectors: the waypoints hold
    // exactly and the middle sample is off by the sagitta rho (1 - cos(delta / 2)).
    scene.arms[1].base = scene.arms[0].base + Vec2{2.0, 0.0};
    // pins 5 mm beyond the bar's ends, so that the forearms cross its line outside it
    scene.object.length = 1.99;
    scene.object.grasp_points = {Vec2{-1.0, 0.0}, Vec2{1.0, 0.0}};
    const double rho = 4.0;                          // m, stretched reach
    const double tol = 0.005 * scene.object.length;  // below 0.01 m: the gripper length
    REQUIRE(gripper_length(scene) == tol);
    const double delta = 2.0 * std::acos(1.0 - factor * tol / rho);
    const auto at = [&](double q1) {
      const Vec2 e = effector_point(scene.arms[0], std::vector<double>{q1, 0.0});
      return config({e.x() + 1.0, e.y(), 0.0}, {q1, 0.0}, {q1, 0.0});
    };
    scene.start = at(1.0);
    scene.goal = at(1.0 + delta);
    const Plan plan = solved({segment(SegmentKind::Transfer, {scene.start, scene.goal})});
    const CheckReport r = check_plan(scene, plan);
    CHECK(r.valid == inside);
    if (!inside) {
      CHECK(rules(r) == std::vector<std::string>{"closure", "closure"});
      for (const Violation& v : r.violations) {
        CHECK(v.waypoint == 0);
        CHECK(v.t > 0.3);
        CHECK(v.t < 0.5);
        CHECK(v.message.find("the gripper length") != std::string::npos);
      }
    }
  }
}

TEST_CASE("angles compare modulo 2 pi only at start and goal and only for joints without stop",
          "[check]") {
  Scene scene = open_scene();
  Config to = scene.start;
  to.arms[0][0] += 0.1;
  Plan plan = one_motion(scene, scene.start, to);

  SECTION("a free shoulder and the bar's theta at start + 2 pi") {
    for (Config& c : plan.segments[0].waypoints) {
      c.arms[0][0] += kTwoPi;
      c.object.theta -= kTwoPi;
    }
    CHECK(check_plan(scene, plan).valid);
  }
  SECTION("a limited elbow at goal + 2 pi, inside its limits") {
    scene.arms[0].limits[1] = {true, -7.0, 7.0};
    scene.goal.arms[0][1] -= kTwoPi;  // the plan ends one turn past the goal's value
    const CheckReport r = check_plan(scene, plan);
    CHECK(rules(r) == std::vector<std::string>{"goal"});
    CHECK(r.violations[0].message.find("does not wrap") != std::string::npos);
  }
  SECTION("continuity never wraps") {
    Plan two = solved({plan.segments[0], segment(SegmentKind::TwoArmTransit, {to, scene.goal})});
    two.segments[1].waypoints[0].arms[0][0] += kTwoPi;
    two.segments[1].waypoints[1].arms[0][0] += kTwoPi;
    const CheckReport r = check_plan(scene, two);
    CHECK(rules(r) == std::vector<std::string>{"continuity"});
  }
}

TEST_CASE("a joint leaving its limits is reported at the first waypoint past them", "[check]") {
  Scene scene = open_scene();
  scene.arms[0].limits[1] = {true, -3.0, 2.92};
  Config a = scene.start;
  a.arms[0][1] = 2.9;
  Config b = a;
  b.arms[0][1] = 2.95;
  // the straight motion between two waypoints within the stops stays within them, so the
  // waypoints decide
  const Plan plan = one_motion(scene, a, b);
  const CheckReport r = check_plan(scene, plan);
  REQUIRE(rules(r) == std::vector<std::string>{"joint-limit"});
  CHECK(r.violations[0].waypoint == 1);
  CHECK(r.violations[0].t == 0.0);
  CHECK(r.violations[0].message.find("arm 'left' joint 2 is 2.95 rad") != std::string::npos);
}

}  // namespace dualarm

namespace dualarm {

TEST_CASE("a transit that passes every sample but crosses the bar between two is refused",
          "[check]") {
  // One straight motion of a two-arm transit that an earlier Planner 2 made on figure-4: the
  // right arm's elbow turns 0.94 rad while its link 2 passes the bar's end.
  const Scene scene = parse_scene(read_repo_file("tests/data/scenes/figure-4-graze.json"));
  const Plan plan =
      parse_plan(read_repo_file("tests/data/plans/collision-between-samples.json"), scene);
  const Config& a = plan.segments[0].waypoints[0];
  const Config& b = plan.segments[0].waypoints[1];
  const CollisionModel model = make_collision_model(scene);
  // sampled at density times the spec's, every sample free or not
  const auto samples_free = [&](long density) {
    const long n = density * motion_steps(scene, a, b);
    for (long k = 0; k <= n; ++k) {
      Config c = a;
      c.arms[1][1] =
          std::lerp(a.arms[1][1], b.arms[1][1], static_cast<double>(k) / static_cast<double>(n));
      if (!check_collision(model, c).free) return false;
    }
    return true;
  };
  CHECK(samples_free(1));
  CHECK_FALSE(samples_free(4));

  const CheckReport r = check_plan(scene, plan);
  CHECK_FALSE(r.valid);
  REQUIRE(rules(r) == std::vector<std::string>{"collision"});
  CHECK(r.violations[0].segment == 0);
  CHECK(r.violations[0].waypoint == 0);
  CHECK(r.violations[0].t > 0.95);
  CHECK(r.violations[0].message.find("arm 'right' link 2 and bar collide") != std::string::npos);
}

}  // namespace dualarm
