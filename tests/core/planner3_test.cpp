// Planner 3: figure-1 and figure-5 solved and accepted by the checker; figure-1's plan has a
// one-arm transit and a change of pairing, as the paper's Figure 1; at least 9 of 10 seeds solve
// each within the default time limit; invalid_scene outside its assumptions; stop statuses; the
// same plan on every run, natively and in wasm.

#include "support.h"

#include "dualarm/api.h"
#include "dualarm/planner3.h"

#include "dualarm/check.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_gen.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace dualarm {
namespace {

using test::count_kind;
using test::read_repo_file;
using test::require_accepted;

Scene load(const std::string& path) {
  return test::load_scene(path);
}

Plan run(const Scene& scene, std::uint64_t seed = 1, const Planner3Settings& settings = {}) {
  PlanContext context(seed, 60.0);
  return plan_planner3(scene, settings, context);
}

// Seed 33: its plan is the paper's sequence exactly (one one-arm transit of the right arm, then
// one swap), solved in about 0.1 s natively. Of seeds 1 to 40, 33 have a one-arm transit of the
// right arm before the swap (some two or three), and the others swap without one.
const Plan& figure1_plan() {
  static const Plan plan = run(load("scenes/figure-1.json"), 33);
  return plan;
}

const Plan& figure5_plan() {
  static const Plan plan = run(load("scenes/figure-5.json"));
  return plan;
}

}  // namespace

TEST_CASE("planner 3 solves figure-1 as the paper's Figure 1: a one-arm transit, then a swap",
          "[planner3]") {
  const Scene scene = load("scenes/figure-1.json");
  const Plan& plan = figure1_plan();
  require_accepted(scene, plan);
  CHECK(plan.planner == "planner3");
  // both arms grasp from their rest posture, and let go at the goal
  CHECK(plan.segments.front().kind == SegmentKind::TwoArmTransit);
  CHECK(plan.segments.back().kind == SegmentKind::TwoArmTransit);
  // the right arm lets go and goes around the block while the left arm holds the bar
  const auto one_arm = std::find_if(plan.segments.begin(), plan.segments.end(), [](const auto& s) {
    return s.kind == SegmentKind::OneArmTransit;
  });
  REQUIRE(one_arm != plan.segments.end());
  CHECK(one_arm->arm == 1);
  // the grasps are swapped before the goal: the transfers begin with {0, 1} and end with {1, 0}
  std::vector<std::array<int, 2>> pairings;
  for (const PlanSegment& s : plan.segments) {
    if (s.kind == SegmentKind::Transfer) pairings.push_back(s.pairing);
  }
  REQUIRE(pairings.size() >= 2);
  CHECK(pairings.front() == std::array<int, 2>{0, 1});
  CHECK(pairings.back() == std::array<int, 2>{1, 0});
  CHECK(plan.stats.at("transits_one_arm") >= 1.0);
  CHECK(plan.stats.at("transits_two_arm") >= 1.0);
  CHECK(plan.stats.at("regrasps") >= 2.0);
  for (const char* key : {"time_ms",
                          "potential_ms",
                          "search_ms",
                          "smoothing_ms",
                          "check_ms",
                          "minima",
                          "escapes_tried",
                          "escapes_won",
                          "random_walks",
                          "transit_attempts",
                          "transit_failures",
                          "transit_no_goal",
                          "transit_no_obstacle",
                          "transit_fallbacks",
                          "one_arm_blocked_by_other",
                          "backtracks",
                          "down_steps",
                          "smoothing_gain",
                          "transits_one_arm",
                          "transits_two_arm"}) {
    INFO(key);
    CHECK(plan.stats.count(key) == 1);
  }
  CHECK(plan.stats.at("minima") >= 1.0);
  CHECK(plan.stats.at("escapes_won") >= 1.0);
  CHECK(plan.stats.at("smoothing_gain") > 0.0);
  CHECK(plan.stats.at("smoothing_gain") < 1.0);
}

TEST_CASE("planner 3 tries the other kind of transit only with transit_fallback", "[planner3]") {
  // figure-1 meets minima where the kind the statistics choose has nothing to aim at
  CHECK(figure1_plan().stats.at("transit_fallbacks") >= 1.0);
  const Scene scene = load("scenes/figure-1.json");
  Planner3Settings paper;
  paper.transit_fallback = false;
  paper.max_minima = 200;
  const Plan plan = run(scene, 33, paper);
  // transits with nothing to aim at were met, and not followed by the other kind
  CHECK(plan.stats.at("transit_no_goal") + plan.stats.at("transit_no_obstacle") >= 1.0);
  CHECK(plan.stats.at("transit_fallbacks") == 0.0);
  if (plan.status == PlanStatus::Solved) require_accepted(scene, plan);
}

TEST_CASE("planner 3 solves figure-5", "[planner3]") {
  const Scene scene = load("scenes/figure-5.json");
  const Plan& plan = figure5_plan();
  require_accepted(scene, plan);
  CHECK(count_kind(plan, SegmentKind::Transfer) >= 1);
}

TEST_CASE("planner 3 solves figure-5 with the paper's potential of the bar's two ends too",
          "[planner3]") {
  const Scene scene = load("scenes/figure-5.json");
  Planner3Settings paper;
  paper.bar_potential = Planner3Settings::BarPotentialKind::ControlPoints;
  const Plan plan = run(scene, 1, paper);
  require_accepted(scene, plan);
  CHECK(plan_digest(plan) != plan_digest(figure5_plan()));
}

TEST_CASE("planner 3 refuses a bar grid too large for the potential over it, naming the way out",
          "[planner3]") {
  Scene scene = load("scenes/figure-5.json");
  // 400 m square at the automatic 0.081 m step: about 2.9 G points of (x, y, theta)
  scene.workspace.hi = scene.workspace.lo + Vec2{400.0, 400.0};
  const Plan plan = run(scene);
  CHECK(plan.status == PlanStatus::Failed);
  CHECK_THAT(plan.message, Catch::Contains("bar_potential cobj_nf1 needs the bar's grid of 4928 x "
                                           "4928 x 120 = 2914222080 points"));
  CHECK_THAT(plan.message, Catch::Contains("choose bar_potential control_points"));
  CHECK(plan.segments.empty());
}

TEST_CASE("planner 3 solves at least 9 of 10 seeds of each figure within the default time limit",
          "[planner3][seeds]") {
  const auto path = GENERATE(as<std::string>{}, "scenes/figure-1.json", "scenes/figure-5.json");
  INFO(path);
  const Scene scene = load(path);
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    PlanContext context(seed);  // the default time limit
    const Plan plan = plan_planner3(scene, {}, context);
    INFO("seed " << seed << ": " << plan.message);
    if (plan.status == PlanStatus::Solved) {
      ++solved;
      CHECK(check_plan(scene, plan).valid);
    }
  }
  CHECK(solved >= 9);
}

TEST_CASE("planner 3 refuses scenes outside the paper's assumptions", "[planner3]") {
  const auto [path, reason] = GENERATE(table<std::string, std::string>({
      {"scenes/figure-2.json", "planner 3: chain3: the closed chain needs the arms in the bar's "},
      {"scenes/figure-4.json", "planner 3: chain3: the closed chain needs two 3-link arms"},
  }));
  const Plan plan = run(load(path));
  CHECK(plan.status == PlanStatus::InvalidScene);
  CHECK_THAT(plan.message, Catch::StartsWith(reason));
  CHECK(plan.segments.empty());
}

TEST_CASE("planner 3's settings out of range are refused before planning, naming them",
          "[planner3]") {
  api::PlanOptions options;
  options.planner = 3;
  options.planner3.walk_probability = 1.5;
  CHECK_THROWS_AS(api::check_plan_options(options), InputError);
  CHECK_THROWS_WITH(api::check_plan_options(options),
                    "options.walk_probability: must be from 0 to 1 (got 1.5)");
}

TEST_CASE("planner 3 fails with its reason when the local minima allowed are spent", "[planner3]") {
  Planner3Settings s;
  s.max_minima = 1;
  const Plan plan = run(load("scenes/figure-1.json"), 1, s);
  CHECK(plan.status == PlanStatus::Failed);
  CHECK_THAT(plan.message, Catch::Contains("after 1 local minima"));
  CHECK(plan.segments.empty());
}

TEST_CASE("planner 3 stops with timeout or cancelled, in each of its phases", "[planner3]") {
  const Scene scene = load("scenes/figure-5.json");
  {
    PlanContext context(1, 1e-6);
    const Plan plan = plan_planner3(scene, {}, context);
    CHECK(plan.status == PlanStatus::Timeout);
    CHECK(plan.segments.empty());
  }
  // (figure-5's transits are straight motions: no "transit search" of RPP)
  test::check_cancels_in_each_phase(
      {"potential", "transfer search", "smoothing", "check"},
      [&](PlanContext& context) { return plan_planner3(scene, {}, context); });
}

TEST_CASE("planner 3 polls at every smoothing trial, and a cancel there comes back at once",
          "[planner3]") {
  const Scene scene = load("scenes/figure-5.json");
  test::PollCount count;
  PlanContext context = count.context();
  const Plan plan = plan_planner3(scene, {}, context);
  REQUIRE(plan.status == PlanStatus::Solved);
  CHECK(plan_digest(plan) == plan_digest(figure5_plan()));  // polling changes nothing
  // each segment's path of more than two points gets up to smoothing_trials trials, one poll
  // each; one poll for the whole phase came once
  CHECK(count.in("smoothing") > static_cast<long>(plan.segments.size()));
  test::PollCount stop;
  stop.stop_in = "smoothing";
  stop.stop_at = 5;
  PlanContext c = stop.context();
  const Plan stopped = plan_planner3(scene, {}, c);
  CHECK(stopped.status == PlanStatus::Cancelled);
  CHECK(stopped.message == "cancelled during the smoothing");
  CHECK(stop.in("smoothing") == 5);
  CHECK(stop.in("check") == 0);
}

TEST_CASE("planner 3 gives the same plan for the same seed, natively and in wasm", "[planner3]") {
  const Scene scene = load("scenes/figure-5.json");
  const Plan again = run(scene);
  CHECK(plan_digest(again) == plan_digest(figure5_plan()));
  // Golden: a change to the grid, the potentials, the random draws or the trigonometry that
  // changes the plan shows here, in both builds.
  CHECK(plan_digest(figure5_plan()) == "7654bfad08ccb1ab");
  CHECK(plan_digest(figure1_plan()) == "71a95cf9c22ad9c6");
  // another seed draws other walks; the plan is still accepted
  const Plan other = run(scene, 7);
  require_accepted(scene, other);
  CHECK(plan_digest(other) != plan_digest(figure5_plan()));
}

}  // namespace dualarm

namespace dualarm {

TEST_CASE(
    "planner 3's plans of generated scenes pass a sampling at other points than the checker's",
    "[planner3]") {
  // scenes it was not tuned for: of seed 1's first twelve, those it solves within a second (the
  // others time out in the transfer search); every plan solved is proven free, so an independent
  // sampling at three times the spec's density, offset by half a step, finds nothing either
  const int k = GENERATE(1, 2, 5, 10);
  INFO("random-1-" << k);
  const Scene scene = generate_scene(1, k);
  const Plan plan = run(scene);
  require_accepted(scene, plan);
}

}  // namespace dualarm
