// Planner 2: plans the checker accepts on figure-4, which needs a change of component; failure
// with the components reached where no transit joins start and goal; joint limits; a transfer
// through the glue of arm 2's sub-grids; invalid_scene outside its assumptions; stop statuses;
// the same plan on every run, natively and in wasm.

#include "support.h"

#include "dualarm/planner2.h"

#include "dualarm/cgrasp.h"
#include "dualarm/check.h"
#include "dualarm/kinematics.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"
#include "dualarm/validity.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace dualarm {
namespace {

using test::count_kind;
using test::read_repo_file;
using test::require_accepted;

Scene load(const std::string& path) {
  return test::load_scene(path);
}

Plan run(const Scene& scene, const Planner2Settings& settings = {}, std::uint64_t seed = 1) {
  PlanContext context(seed, 120.0);
  return plan_planner2(scene, settings, context);
}

// Figure-4 at the paper's settings, planned once for the test cases that read it.
const Plan& figure4_plan() {
  static const Plan plan = run(load("scenes/figure-4.json"));
  return plan;
}

// The components of C_grasp that hold a free grasp of the bar at `pose`, as (pairing, id).
std::set<std::pair<int, int>> grasp_components(const Scene& scene, const Validity& validity,
                                               const std::array<CgraspGrid, 2>& grids,
                                               const Pose& pose) {
  std::set<std::pair<int, int>> out;
  for (int p = 0; p < 2; ++p) {
    const CgraspGrid& g = grids[static_cast<std::size_t>(p)];
    for (const GraspConfig& gc : grasp_configurations(scene, pose, g.pairing)) {
      Config c;
      c.object = pose;
      for (std::size_t i = 0; i < 2; ++i) {
        c.arms[i] = {held_joint_angle(scene.arms[i], 0, gc.q[i][0]),
                     held_joint_angle(scene.arms[i], 1, gc.q[i][1])};
      }
      const int comp = cgrasp_component_of(scene, validity, g, c);
      if (comp >= 0) out.insert({p, comp});
    }
  }
  return out;
}

}  // namespace

TEST_CASE("planner 2 solves figure-4 with a change of component, as in the paper", "[planner2]") {
  const Scene scene = load("scenes/figure-4.json");
  const Plan& plan = figure4_plan();
  require_accepted(scene, plan);
  CHECK(plan.planner == "planner2");
  CHECK(plan.seed == 1);
  // two transfers with a transit between them that changes the pairing: the swap of grasps
  REQUIRE(count_kind(plan, SegmentKind::Transfer) >= 2);
  CHECK(plan.stats.at("regrasps") >= 1.0);
  CHECK(plan.stats.at("components_used") >= 2.0);
  std::vector<std::array<int, 2>> pairings;
  for (const PlanSegment& s : plan.segments) {
    if (s.kind == SegmentKind::Transfer) pairings.push_back(s.pairing);
  }
  CHECK(pairings.front() == std::array<int, 2>{0, 1});
  CHECK(pairings.back() == std::array<int, 2>{1, 0});
  for (const char* key :
       {"time_ms", "grid_ms", "components_ms", "graph_ms", "transfer_ms", "check_ms", "components",
        "components_p01", "components_p10", "largest_component_p01", "nodes_reached", "links",
        "jump_points", "jump_points_tried", "transit_searches", "transfer_expansions"}) {
    INFO(key);
    CHECK(plan.stats.count(key) == 1);
  }
  CHECK(plan.stats.at("components_p01") > 1.0);
  CHECK(plan.stats.at("jump_points_tried") >= 1.0);
}

TEST_CASE("figure-4 needs the change: no component holds both a start and a goal grasp",
          "[planner2]") {
  const Scene scene = load("scenes/figure-4.json");
  const Validity validity(scene);
  PlanContext context;
  const std::array<CgraspGrid, 2> grids{
      build_cgrasp(scene, validity, {0, 1}, CgraspSettings{}, context),
      build_cgrasp(scene, validity, {1, 0}, CgraspSettings{}, context)};
  const auto start = grasp_components(scene, validity, grids, scene.start.object);
  const auto goal = grasp_components(scene, validity, grids, scene.goal.object);
  REQUIRE_FALSE(start.empty());
  REQUIRE_FALSE(goal.empty());
  std::vector<std::pair<int, int>> both;
  std::set_intersection(start.begin(), start.end(), goal.begin(), goal.end(),
                        std::back_inserter(both));
  CHECK(both.empty());
  // the start holds the bar only with pairing [0, 1], the goal only with [1, 0]
  for (const auto& c : start) CHECK(c.first == 0);
  for (const auto& c : goal) CHECK(c.first == 1);
}

TEST_CASE("planner 2 keeps every joint within its limits", "[planner2]") {
  const Scene scene = load("scenes/figure-4.json");
  const Plan& plan = figure4_plan();
  REQUIRE(plan.status == PlanStatus::Solved);
  long limited_values = 0;
  for (const PlanSegment& s : plan.segments) {
    for (const Config& w : s.waypoints) {
      for (std::size_t a = 0; a < 2; ++a) {
        for (std::size_t k = 0; k < 2; ++k) {
          const JointLimit& l = scene.arms[a].limits[k];
          REQUIRE(l.limited);  // figure-4 has a stop on every joint
          INFO("arm " << a << " joint " << k << " value " << w.arms[a][k]);
          CHECK((l.lo <= w.arms[a][k] && w.arms[a][k] <= l.hi));
          ++limited_values;
        }
      }
    }
  }
  CHECK(limited_values > 100);
  // and the limits bind: the grids leave out the cells beyond them
  CHECK(plan.stats.at("free_cells_p01") < 2.0 * 120 * 120 * 120 / 4.0);
}

TEST_CASE("planner 2 transfers through the glue, arm 2 passing its straight posture",
          "[planner2]") {
  // The start holds arm 2's elbow on one branch, the goal only on the other; the scene's stops
  // keep the elbow from folding, so one transfer must take arm 2 through q2 = 0.
  const Scene scene = load("tests/data/scenes/p2-glue.json");
  const Plan plan = run(scene);
  require_accepted(scene, plan);
  REQUIRE(count_kind(plan, SegmentKind::Transfer) == 1);
  CHECK(plan.stats.at("regrasps") == 0.0);
  const PlanSegment& transfer =
      *std::find_if(plan.segments.begin(), plan.segments.end(),
                    [](const PlanSegment& s) { return s.kind == SegmentKind::Transfer; });
  const double first = transfer.waypoints.front().arms[1][1];
  const double last = transfer.waypoints.back().arms[1][1];
  CHECK(first * last < 0.0);
  double nearest = kPi;
  for (const Config& w : transfer.waypoints) nearest = std::min(nearest, std::abs(w.arms[1][1]));
  CHECK(nearest == 0.0);  // the configuration between the branches is exactly straight
  // Without the glue the branches are apart: a change of component takes arm 2 across. With arm
  // 1's elbow held to the side it has at start and goal, no jump point changes arm 1's posture,
  // so the regrasp is arm 2's alone, or a swap of grasps, which is not needed.
  Planner2Settings unglued;
  unglued.cgrasp.glue_increments = 0.0;
  Scene one_sided = scene;
  REQUIRE(scene.start.arms[0][1] < 0.0);
  REQUIRE(scene.goal.arms[0][1] < 0.0);
  one_sided.arms[0].limits[1].hi = 0.0;
  const Plan apart = run(one_sided, unglued);
  require_accepted(one_sided, apart);
  CHECK(count_kind(apart, SegmentKind::Transfer) >= 2);
  CHECK(apart.stats.at("regrasps") >= 1.0);
  // arm 2 lets go and takes its other posture while arm 1 holds the bar: a one-arm transit
  const auto one = std::find_if(apart.segments.begin(), apart.segments.end(),
                                [](const auto& s) { return s.kind == SegmentKind::OneArmTransit; });
  REQUIRE(one != apart.segments.end());
  CHECK(one->arm == 1);
  for (const Config& w : one->waypoints) CHECK(w.arms[0] == one->waypoints.front().arms[0]);
  CHECK(one->waypoints.front().arms[1][1] * one->waypoints.back().arms[1][1] < 0.0);
}

TEST_CASE("planner 2 fails, naming the components reached, when no transit joins start and goal",
          "[planner2]") {
  // Each arm reaches only its own end of the bar: no transfer turns it end for end, and no bar
  // pose lets the arms swap.
  const Scene scene = load("tests/data/scenes/p2-no-swap.json");
  Planner2Settings coarse;
  coarse.cgrasp.cells_per_turn = 60;
  coarse.max_jump_points = 4;
  coarse.transit_max_expansions = 5000;
  const Plan plan = run(scene, coarse);
  INFO(plan.message);
  REQUIRE(plan.status == PlanStatus::Failed);
  CHECK(plan.segments.empty());
  CHECK_THAT(plan.message, Catch::Matches("no path in the manipulation graph: the start reached "
                                          "[0-9]+ of [0-9]+ components \\(its grasps lie in "
                                          "[0-9]+\\), the goal's grasps lie in [0-9]+ components? "
                                          "and the goal was not reached from any"));
  CHECK(plan.stats.at("nodes_reached") >= 1.0);
  CHECK(plan.stats.at("nodes_reached") < plan.stats.at("components"));
}

TEST_CASE("planner 2 moves only the arms when the bar ends where it starts", "[planner2]") {
  Scene scene = load("tests/data/scenes/p2-block.json");
  scene.goal.arms = {std::vector<double>{2.4, -0.9}, std::vector<double>{0.7, 0.9}};
  REQUIRE(Validity(scene).is_free(scene.goal));
  const Plan plan = run(scene);
  require_accepted(scene, plan);
  REQUIRE(plan.segments.size() == 1);
  CHECK(plan.segments[0].kind == SegmentKind::TwoArmTransit);
  CHECK(plan.stats.count("grid_ms") == 0);  // no grid was needed
}

TEST_CASE("planner 2 refuses scenes outside the paper's assumptions", "[planner2]") {
  const auto [path, reason] = GENERATE(table<std::string, std::string>({
      {"scenes/figure-2.json", "planner 2 needs the arms in the bar's plane"},
      {"tests/data/scenes/block_three_link.json", "planner 2 needs two 2-link arms"},
  }));
  const Plan plan = run(load(path));
  CHECK(plan.status == PlanStatus::InvalidScene);
  CHECK_THAT(plan.message, Catch::StartsWith(reason));
  CHECK(plan.segments.empty());
}

TEST_CASE("planner 2 stops with timeout or cancelled, in the grid and in the graph search",
          "[planner2]") {
  const Scene scene = load("scenes/figure-4.json");
  {
    PlanContext context(1, 1e-6);
    const Plan plan = plan_planner2(scene, {}, context);
    CHECK(plan.status == PlanStatus::Timeout);
    CHECK_THAT(plan.message, Catch::StartsWith("the time limit of "));
    CHECK(plan.segments.empty());
  }
  test::check_cancels_in_each_phase(
      {"cgrasp grid", "cgrasp components", "jump points", "graph search", "transfer search",
       "check"},
      [&](PlanContext& context) { return plan_planner2(scene, {}, context); });
}

TEST_CASE("planner 2 polls while it lists the components' cells, not only while it groups them",
          "[planner2]") {
  // The grouping polls once per row of arm 1's first joint and branch (2 n polls a grid); the
  // lists of each node's cells, 2 n^2 rows of psi per grid, poll every 512 rows on top. Counted
  // in polls, the same plan.
  const Scene scene = load("scenes/figure-4.json");
  const Planner2Settings settings;
  test::PollCount count;
  PlanContext context = count.context();
  const Plan plan = plan_planner2(scene, settings, context);
  CHECK(plan_digest(plan) == plan_digest(figure4_plan()));
  const long n = settings.cgrasp.cells_per_turn;
  const long builds = cgrasp_pairings_mirror(scene, settings.cgrasp) ? 1 : 2;
  CHECK(count.in("cgrasp components") >= builds * 2 * n + 2 * (2 * n * n / 512));
}

TEST_CASE("planner 2 gives the same plan on every run, natively and in wasm", "[planner2]") {
  const Scene scene = load("scenes/figure-4.json");
  const Plan again = run(scene);
  CHECK(plan_digest(again) == plan_digest(figure4_plan()));
  // Golden: a change to the grids, the graph search, the transits or the trigonometry that
  // changes the plan shows here, in both builds.
  CHECK(plan_digest(figure4_plan()) == "e889787f905953f4");
  // another seed draws other jump points; the plan is still accepted
  const Plan other = run(scene, {}, 12345);
  require_accepted(scene, other);
}

}  // namespace dualarm
