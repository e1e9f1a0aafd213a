// Planner 1: plans the checker accepts, regrasps where the scene needs them (a change of pairing,
// an end passing under a base), failure on a scene without a path, invalid_scene outside the
// paper's assumptions, timeout and cancellation, and the same plan on every run.

#include "support.h"

#include "dualarm/planner1.h"

#include "dualarm/check.h"
#include "dualarm/kinematics.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

namespace dualarm {
namespace {

using test::read_repo_file;
using test::require_accepted;

// The small test scenes, and the bundled ones in scenes/ by their path.
Scene test_scene(const std::string& name) {
  const bool bundled = name.find('/') != std::string::npos;
  return parse_scene(
      read_repo_file(bundled ? name + ".json" : "tests/data/scenes/" + name + ".json"));
}

Plan run(const Scene& scene, const Planner1Settings& settings = {}) {
  PlanContext context(7, 60.0);
  return plan_planner1(scene, settings, context);
}

int transfers(const Plan& p) {
  return static_cast<int>(
      std::count_if(p.segments.begin(), p.segments.end(),
                    [](const PlanSegment& s) { return s.kind == SegmentKind::Transfer; }));
}

// The pairings of the transfers, in order.
std::vector<std::array<int, 2>> transfer_pairings(const Plan& p) {
  std::vector<std::array<int, 2>> out;
  for (const PlanSegment& s : p.segments) {
    if (s.kind == SegmentKind::Transfer) out.push_back(s.pairing);
  }
  return out;
}

}  // namespace

TEST_CASE("planner 1 carries the bar across a free scene without regrasp", "[planner1]") {
  const Scene scene = test_scene("p1-free");
  const Plan plan = run(scene);
  require_accepted(scene, plan);
  CHECK(plan.planner == "planner1");
  CHECK(plan.seed == 7);
  CHECK(plan.stats.at("regrasps") == 0.0);
  CHECK(transfers(plan) == 1);
  for (const char* key : {"time_ms", "grid_ms", "potential_ms", "bar_search_ms", "transit_ms",
                          "check_ms", "cells_expanded", "bar_path_cells", "transit_expansions"}) {
    INFO(key);
    CHECK(plan.stats.count(key) == 1);
  }
  CHECK(plan.stats.at("bar_path_cells") >= 2.0);
  // the first segment brings the arms from the scene's start to their first grasp
  REQUIRE(!plan.segments.empty());
  CHECK(plan.segments.front().kind == SegmentKind::TwoArmTransit);
}

TEST_CASE("planner 1 moves only the arms when the bar ends where it starts", "[planner1]") {
  Scene scene = test_scene("p1-free");
  scene.goal.object = scene.start.object;
  scene.goal.object.theta += 2.0 * kPi;  // the same pose
  scene.goal.arms = {std::vector<double>{1.2, 2.0}, std::vector<double>{1.9, -2.0}};
  const Plan plan = run(scene);
  require_accepted(scene, plan);
  REQUIRE(plan.segments.size() == 1);
  CHECK(plan.segments[0].kind == SegmentKind::TwoArmTransit);
  CHECK(plan.stats.at("regrasps") == 0.0);
}

TEST_CASE("planner 1 changes the pairing when the bar turns by half a turn between the arms",
          "[planner1]") {
  const Scene scene = test_scene("scenes/p1-half-turn");
  const Plan plan = run(scene);
  require_accepted(scene, plan);
  CHECK(plan.stats.at("regrasps") >= 1.0);
  const auto pairings = transfer_pairings(plan);
  REQUIRE(pairings.size() >= 2);
  // each arm reaches only the end near it at the start and at the goal
  CHECK(pairings.front() == std::array<int, 2>{0, 1});
  CHECK(pairings.back() == std::array<int, 2>{1, 0});
}

TEST_CASE("planner 1 fails on the half turn when regrasps are forbidden", "[planner1]") {
  const Scene scene = test_scene("scenes/p1-half-turn");
  Planner1Settings settings;
  settings.allow_regrasps = false;
  const Plan plan = run(scene, settings);
  CHECK(plan.status == PlanStatus::Failed);
  CHECK(plan.segments.empty());
  CHECK_THAT(plan.message, Catch::Contains("no bar path at 128x128x120"));
}

TEST_CASE("planner 1 changes the grasp type where an arm comes near its folded configuration",
          "[planner1]") {
  // Each bar end passes right under each base, where the arm holding it would have its links
  // superposed (elbow angle pi): its grasp configurations stop being close from one cell to the
  // next, so the type must change before.
  const Scene scene = test_scene("p1-corridor");
  Planner1Settings settings;
  settings.regrasp_placement = RegraspPlacement::RunEnds;
  const Plan at_ends = run(scene, settings);
  require_accepted(scene, at_ends);
  CHECK(at_ends.stats.at("regrasps") >= 1.0);
  const auto pairings = transfer_pairings(at_ends);
  CHECK(std::adjacent_find(pairings.begin(), pairings.end(), std::not_equal_to<>()) !=
        pairings.end());
  // the paper's placement: a run goes on until an arm is nearly folded, and a regrasp follows
  int folded_ends = 0;
  for (std::size_t s = 0; s + 1 < at_ends.segments.size(); ++s) {
    const PlanSegment& seg = at_ends.segments[s];
    if (seg.kind != SegmentKind::Transfer) continue;
    const Config& last = seg.waypoints.back();
    bool folded = false;
    for (std::size_t i = 0; i < 2; ++i) {
      folded = folded || std::abs(wrap_angle(last.arms[i][1])) > kPi - 0.3;
    }
    if (folded) {
      ++folded_ends;
      CHECK(at_ends.segments[s + 1].kind != SegmentKind::Transfer);
    }
  }
  CHECK(folded_ends >= 1);

  // the roomiest placement moves the regrasps away from the fold, keeping their number
  settings.regrasp_placement = RegraspPlacement::Roomiest;
  const Plan roomy = run(scene, settings);
  require_accepted(scene, roomy);
  CHECK(roomy.stats.at("regrasps") == at_ends.stats.at("regrasps"));
}

TEST_CASE("planner 1 places the grasps otherwise when a transit is not found", "[planner1]") {
  // With no transit search and no shortcuts, only the straight transit is tried; none swaps the
  // ends the arms hold on the half turn: every placement fails, and each failed one is ruled out.
  const Scene scene = test_scene("scenes/p1-half-turn");
  Planner1Settings settings;
  settings.transit_max_expansions = 0;
  settings.transit.shortcuts = false;
  settings.transit_retries = 0;
  const Plan once = run(scene, settings);
  CHECK(once.status == PlanStatus::Failed);
  CHECK_THAT(once.message, Catch::StartsWith("no transit path of the arms "));
  CHECK_THAT(once.message, !Catch::Contains("placements"));
  CHECK(once.stats.at("grasp_placements") == 1.0);

  settings.transit_retries = 3;
  const Plan retried = run(scene, settings);
  CHECK(retried.status == PlanStatus::Failed);
  CHECK_THAT(retried.message, Catch::EndsWith(" (4 placements of the grasps tried)"));
  CHECK(retried.stats.at("grasp_placements") == 4.0);
}

TEST_CASE("planner 1 fails quickly when a wall separates start and goal", "[planner1]") {
  const Scene scene = test_scene("scenes/p1-wall");
  const Plan plan = run(scene);
  CHECK(plan.status == PlanStatus::Failed);
  CHECK(plan.segments.empty());
  INFO(plan.message);
  CHECK_THAT(plan.message, Catch::StartsWith("no bar path at 128x128x120: the search reached "));
  CHECK_THAT(plan.message, Catch::EndsWith(" free cells without reaching the goal"));
  CHECK(plan.stats.at("cells_expanded") > 0.0);
}

TEST_CASE("planner 1 refuses scenes outside the paper's assumptions", "[planner1]") {
  Scene scene = test_scene("p1-free");
  std::string expected;
  SECTION("arms in the bar's plane") {
    scene.arms_layer = ArmsLayer::Same;
    expected =
        "planner 1 needs arms_layer \"above\" (the arms move above the bar's plane); this scene "
        "has \"same\"";
  }
  SECTION("an arm with three links") {
    Arm& arm = scene.arms[1];
    arm.links = {2.0, 2.0, 1.0};
    arm.limits.assign(3, JointLimit{});
    arm.max_velocity.assign(3, 1.0);
    arm.max_acceleration.assign(3, 2.0);
    scene.start.arms[1] = {1.0, 0.5, 0.2};
    scene.goal.arms[1] = {1.0, 0.5, 0.2};
    expected = "planner 1 needs two 2-link arms; arm 'right' has 3 links";
  }
  SECTION("a joint with stops") {
    scene.arms[0].limits[1] = JointLimit{true, -2.8, 2.8};
    expected = "planner 1 needs joints without stops; arm 'left' joint 2 is limited to [-2.8, 2.8]";
  }
  const Plan plan = run(scene);
  CHECK(plan.status == PlanStatus::InvalidScene);
  CHECK(plan.message == expected);
  CHECK(plan.segments.empty());
  CHECK(plan.stats.count("time_ms") == 1);
  CHECK(plan.stats.at("regrasps") == 0.0);
}

TEST_CASE("planner 1 stops with status timeout at its time limit", "[planner1]") {
  const Scene scene = parse_scene(read_repo_file("scenes/figure-2.json"));
  PlanContext context(1, 0.0005);
  const Plan plan = plan_planner1(scene, {}, context);
  CHECK(plan.status == PlanStatus::Timeout);
  CHECK(plan.segments.empty());
  CHECK_THAT(plan.message, Catch::StartsWith("the time limit of 0.0005 s was reached during the "));
}

TEST_CASE("planner 1 stops with status cancelled when the progress callback says so",
          "[planner1]") {
  const Scene scene = test_scene("scenes/p1-half-turn");
  int calls = 0;
  std::vector<std::string> phases;
  PlanContext context(1, 60.0, [&](double fraction, std::string_view phase) {
    CHECK(fraction >= 0.0);
    CHECK(fraction <= 1.0);
    phases.emplace_back(phase);
    return ++calls < 3;
  });
  context.report_interval_s = 0.0;
  const Plan plan = plan_planner1(scene, {}, context);
  CHECK(plan.status == PlanStatus::Cancelled);
  CHECK(calls == 3);
  CHECK(plan.segments.empty());
  CHECK_THAT(plan.message, Catch::StartsWith("cancelled during the "));
  REQUIRE(phases.size() == 3);
  CHECK(phases.front() == "grid");
}

TEST_CASE("planner 1 honours a cancel in every phase, the grid and the checker included",
          "[planner1]") {
  // Every phase polls the context (grid: each orientation slice; check: each motion), so a stop
  // comes back within one slice or one motion of work, not at the phase's end.
  const std::string phase =
      GENERATE(std::string("grid"), std::string("potential"), std::string("bar search"),
               std::string("transit"), std::string("check"));
  INFO(phase);
  const Scene scene = test_scene("scenes/figure-2");
  int calls_in_phase = 0;
  PlanContext context(1, 60.0, [&](double, std::string_view at) {
    if (at == phase) ++calls_in_phase;
    return at != phase;
  });
  context.report_interval_s = 0.0;
  Planner1Settings settings;
  settings.transit.shortcuts = false;  // so that a transit searches its grid
  const Plan plan = plan_planner1(scene, settings, context);
  CHECK(calls_in_phase == 1);
  CHECK(plan.status == PlanStatus::Cancelled);
  CHECK(plan.segments.empty());
  CHECK_THAT(plan.message, Catch::StartsWith("cancelled during the "));
}

TEST_CASE("planner 1 polls every few thousand edges in its grid and potential on 1000 obstacles",
          "[planner1]") {
  // 1000 polygons of 1000 vertices, the scene format's worst case: a slice of the grid sweeps a
  // million edges, a potential cell tests a thousand boxes. Counted in polls, not in seconds.
  const Scene scene = test::cluttered("scenes/figure-2", 1000, 1000);
  REQUIRE(scene.obstacles.size() == 1000);
  Planner1Settings settings;
  settings.grid_x = 32;
  settings.grid_y = 32;
  settings.grid_theta = 3;
  test::PollCount count;
  PlanContext context = count.context();
  const Plan plan = plan_planner1(scene, settings, context);
  INFO(plan.message);
  CHECK(plan.status == PlanStatus::Failed);
  // a unit of work is a row of an edge's sweep, or 64 boxes of a potential cell; a poll every
  // 4096 units (one per slice came 3 times, one per potential once)
  CHECK(count.in("grid") >= 3L * test::edge_count(scene) / 4096L);
  CHECK(count.in("potential") >= 32L * 32L * (1000L / 64L) / 4096L);
  // and a cancel inside the first slice comes back at once (the bitmap's own stop is tested in
  // workspace_potential_test.cpp)
  test::PollCount stop;
  stop.stop_in = "grid";
  stop.stop_at = 3;
  PlanContext c = stop.context();
  const Plan p = plan_planner1(scene, settings, c);
  CHECK(p.status == PlanStatus::Cancelled);
  CHECK(p.message == "cancelled during the grid construction");
  CHECK(stop.in("grid") == 3);
  CHECK(stop.in("potential") == 0);
}

TEST_CASE("planner 1 refuses a grid of more than 2e8 cells as invalid, naming the option",
          "[planner1]") {
  // docs/api.md, option grid: at most 2e8 cells in all, a larger grid answered invalid_scene
  const Scene scene = test_scene("p1-free");
  Planner1Settings settings;
  settings.grid_x = 1024;
  settings.grid_y = 1024;
  settings.grid_theta = 720;
  const Plan plan = run(scene, settings);
  CHECK(plan.status == PlanStatus::InvalidScene);
  CHECK(plan.message ==
        "grid 1024x1024x720 has 754974720 cells; planner 1 needs at least 1x1x3 and at most 2e8 "
        "(200000000) cells");
  CHECK(plan.segments.empty());
  // a grid just under the limit, 512 x 542 x 720 = 199 802 880 cells, is not refused
  settings.grid_x = 512;
  settings.grid_y = 542;
  PlanContext context(1, 1e-9);
  CHECK(plan_planner1(scene, settings, context).status == PlanStatus::Timeout);
}

TEST_CASE("planner 1 gives the same plan on every run, natively and in wasm", "[planner1]") {
  const Scene scene = test_scene("scenes/p1-half-turn");
  const Plan a = run(scene);
  const Plan b = run(scene);
  REQUIRE(a.status == PlanStatus::Solved);
  CHECK(plan_digest(a) == plan_digest(b));
  // Golden: these tests run natively and under Node, so both builds must give this plan. A change
  // to the planner, the grid, the transits or the trigonometry that moves it updates this value.
  CHECK(plan_digest(a) == "e6b9f412f324493c");
}

TEST_CASE("planner 1 solves figures 2 and 3 with two regrasps, as in the paper", "[planner1]") {
  // Golden digests too: a change to the planner, the grid, the transits or the trigonometry that
  // moves these plans updates them (the wasm build runs this test as well).
  const auto [name, digest] = GENERATE(table<std::string, std::string>({
      {"figure-2", "06b6b735102d284a"},
      {"figure-3", "fece86d36cf35ea0"},
  }));
  INFO(name);
  const Scene scene = test_scene("scenes/" + name);
  const Plan plan = run(scene);
  INFO(plan.message);
  require_accepted(scene, plan);
  CHECK(plan.stats.at("regrasps") == 2.0);
  CHECK(transfer_pairings(plan).size() == 3);
  CHECK(plan_digest(plan) == digest);
}

TEST_CASE("planner 1 fails on figures 2 and 3 when regrasps are forbidden", "[planner1]") {
  const std::string name = GENERATE(std::string("figure-2"), std::string("figure-3"));
  INFO(name);
  const Scene scene = test_scene("scenes/" + name);
  Planner1Settings settings;
  settings.allow_regrasps = false;
  const Plan plan = run(scene, settings);
  CHECK(plan.status == PlanStatus::Failed);
  CHECK(plan.segments.empty());
  CHECK_THAT(plan.message, Catch::StartsWith("no bar path at 128x128x120: the search reached "));
}

}  // namespace dualarm

namespace dualarm {

TEST_CASE("two effectors on one grasp point collide, and planner 1 plans around it", "[planner1]") {
  // p1-half-turn with arms of radius 0: an earlier Planner 1 ended a transit with both effectors
  // on one grasp point, 3e-15 m apart by rounding, which the checker then counted as free
  const Scene scene = test_scene("p1-half-turn-thin");
  const Plan touching =
      parse_plan(read_repo_file("tests/data/plans/touching-effectors.json"), scene);
  const CheckReport r = check_plan(scene, touching);
  CHECK_FALSE(r.valid);
  REQUIRE_FALSE(r.violations.empty());
  CHECK(r.violations[0].rule == "collision");
  CHECK(r.violations[0].segment == 2);
  CHECK(r.violations[0].waypoint == 1);
  CHECK(r.violations[0].message.find("arm 'left' link 2 and arm 'right' link 2 collide") !=
        std::string::npos);

  const Plan plan = run(scene);
  require_accepted(scene, plan);
  CHECK(plan.stats.at("regrasps") >= 1.0);
}

}  // namespace dualarm
