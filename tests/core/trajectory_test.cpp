// Timed trajectories of real plans (Planner 1 on figure-2, Planner 2 on figure-4, Planner 3 on
// figure-5): the limits by finite differences at every sample, rest at every event and boundary,
// times k / rate, closure at every transfer sample, the samples accepted by the checker, the
// refusals of bad plans and settings, the blends' gain, and a golden digest for the wasm build.

#include "support.h"

#include "dualarm/trajectory.h"

#include "dualarm/check.h"
#include "dualarm/kinematics.h"
#include "dualarm/planner1.h"
#include "dualarm/planner2.h"
#include "dualarm/planner3.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

using test::read_repo_file;

// Finite differences of positions computed here may exceed a limit by rounding only.
constexpr double kLimitTol = 1e-9;  // relative

Scene load(const std::string& path) {
  return test::load_scene(path);
}

struct Case {
  Scene scene;
  Plan plan;
};

const Case& figure2() {
  static const Case c = [] {
    Case k{load("scenes/figure-2.json"), {}};
    PlanContext context(7, 60.0);
    k.plan = plan_planner1(k.scene, {}, context);
    return k;
  }();
  return c;
}

const Case& figure4() {
  static const Case c = [] {
    Case k{load("scenes/figure-4.json"), {}};
    PlanContext context(1, 120.0);
    k.plan = plan_planner2(k.scene, {}, context);
    return k;
  }();
  return c;
}

const Case& figure5() {
  static const Case c = [] {
    Case k{load("scenes/figure-5.json"), {}};
    PlanContext context(1, 60.0);
    k.plan = plan_planner3(k.scene, {}, context);
    return k;
  }();
  return c;
}

const Trajectory& figure2_trajectory() {
  static const Trajectory t = time_plan(figure2().scene, figure2().plan);
  return t;
}

const Trajectory& figure4_trajectory() {
  static const Trajectory t = time_plan(figure4().scene, figure4().plan);
  return t;
}

std::string first_violation(const CheckReport& r) {
  return r.violations.empty() ? std::string() : r.violations.front().message;
}

// The first issue's text of what `f` throws as InputError, empty when it does not throw one.
template <typename F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.issues().empty() ? std::string("(no issue)") : e.issues().front().text();
  }
  return {};
}

// Every property the issue asks of a trajectory, measured here from its samples.
void require_sound_trajectory(const Scene& scene, const Plan& plan, const Trajectory& tr) {
  REQUIRE(tr.samples.size() >= 2);
  REQUIRE(tr.segments.size() == plan.segments.size());
  const double rate = tr.rate_hz;
  // times k / rate, strictly increasing
  for (std::size_t k = 0; k < tr.samples.size(); ++k) {
    REQUIRE(tr.samples[k].time == static_cast<double>(k) / rate);
    if (k > 0) REQUIRE(tr.samples[k].time > tr.samples[k - 1].time);
  }
  CHECK(tr.duration == tr.samples.back().time);
  // the segments tile the samples, sharing their boundary samples
  CHECK(tr.segments.front().first_sample == 0);
  CHECK(tr.segments.back().last_sample == static_cast<long>(tr.samples.size()) - 1);
  for (std::size_t s = 0; s < tr.segments.size(); ++s) {
    const TrajectorySegment& seg = tr.segments[s];
    CHECK(seg.kind == plan.segments[s].kind);
    CHECK(seg.last_sample > seg.first_sample);
    CHECK(seg.time_scale >= 1.0);
    if (s > 0) CHECK(seg.first_sample == tr.segments[s - 1].last_sample);
  }
  // velocity and acceleration within the limits by finite differences, at every sample
  double worst_v = 0.0;
  double worst_a = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    for (std::size_t j = 0; j < arm.links.size(); ++j) {
      for (std::size_t k = 0; k + 1 < tr.samples.size(); ++k) {
        const double q0 = tr.samples[k].config.arms[i][j];
        const double q1 = tr.samples[k + 1].config.arms[i][j];
        worst_v = std::max(worst_v, std::abs(q1 - q0) * rate / arm.max_velocity[j]);
        if (k > 0) {
          const double qm = tr.samples[k - 1].config.arms[i][j];
          worst_a = std::max(worst_a,
                             std::abs(q1 - 2.0 * q0 + qm) * rate * rate / arm.max_acceleration[j]);
        }
      }
    }
  }
  INFO("velocity ratio " << worst_v << ", acceleration ratio " << worst_a);
  CHECK(worst_v <= 1.0 + kLimitTol);
  CHECK(worst_a <= 1.0 + kLimitTol);
  CHECK(worst_v > 0.5);  // and as fast as they allow: some joint comes near its limit
  const LimitUse use = measure_limits(scene, tr);
  CHECK_THAT(use.velocity, Catch::Matchers::WithinRel(worst_v, 1e-12));
  CHECK_THAT(use.acceleration, Catch::Matchers::WithinRel(worst_a, 1e-12));
  // the velocities and accelerations given with the samples keep the limits too, and the
  // velocities agree with the positions' central differences (which differ from the derivative by
  // at most max_acceleration / rate; twice that leaves room for the transfers' re-projection)
  double given_v = 0.0;
  double given_a = 0.0;
  double worst_fit = 0.0;
  for (std::size_t k = 1; k + 1 < tr.samples.size(); ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      const Arm& arm = scene.arms[i];
      for (std::size_t j = 0; j < arm.links.size(); ++j) {
        const TrajectorySample& at = tr.samples[k];
        given_v = std::max(given_v, std::abs(at.velocity[i][j]) / arm.max_velocity[j]);
        given_a = std::max(given_a, std::abs(at.acceleration[i][j]) / arm.max_acceleration[j]);
        const double central =
            (tr.samples[k + 1].config.arms[i][j] - tr.samples[k - 1].config.arms[i][j]) * rate / 2;
        worst_fit = std::max(worst_fit, std::abs(central - at.velocity[i][j]) /
                                            (2.0 * arm.max_acceleration[j] / rate));
      }
    }
  }
  INFO("given velocity ratio " << given_v << ", acceleration ratio " << given_a
                               << ", velocity against positions " << worst_fit);
  CHECK(given_v <= 1.0);
  CHECK(given_a <= 1.0);
  CHECK(worst_fit <= 1.0);
  // rest (zero velocity and acceleration) at every segment boundary, so at every event
  for (const TrajectorySegment& seg : tr.segments) {
    for (long k : {seg.first_sample, seg.last_sample}) {
      for (std::size_t i = 0; i < 2; ++i) {
        for (double v : tr.samples[static_cast<std::size_t>(k)].velocity[i]) REQUIRE(v == 0.0);
        for (double a : tr.samples[static_cast<std::size_t>(k)].acceleration[i]) REQUIRE(a == 0.0);
      }
    }
  }
  for (const TrajectoryEvent& e : tr.events) {
    const TrajectorySample& at = tr.samples[static_cast<std::size_t>(e.sample)];
    CHECK(at.time == e.time);
    for (std::size_t i = 0; i < 2; ++i) {
      for (double v : at.velocity[i]) REQUIRE(v == 0.0);
    }
  }
  // closure at every transfer sample, to 1e-9 of the workspace diagonal
  const double closure_tol = 1e-9 * scene.diagonal();
  double worst_closure = 0.0;
  for (const TrajectorySegment& seg : tr.segments) {
    if (seg.kind != SegmentKind::Transfer) continue;
    for (long k = seg.first_sample; k <= seg.last_sample; ++k) {
      const Config& c = tr.samples[static_cast<std::size_t>(k)].config;
      for (std::size_t i = 0; i < 2; ++i) {
        const Vec2 e = effector_point(scene.arms[i], c.arms[i]);
        const Vec2 g = grasp_point(scene.object, c.object, seg.pairing[i]);
        worst_closure = std::max(worst_closure, (e - g).norm());
      }
    }
  }
  CHECK(worst_closure <= closure_tol);
  // the start and the goal at the ends
  CHECK(tr.samples.front().config.arms == plan.segments.front().waypoints.front().arms);
  CHECK(tr.samples.back().config.arms == plan.segments.back().waypoints.back().arms);
  CHECK(tr.samples.front().config.object.x == scene.start.object.x);
  CHECK(tr.samples.back().config.object.x == scene.goal.object.x);
  // the samples read as a plan pass the checker
  const CheckReport report = check_plan(scene, trajectory_as_plan(tr, plan));
  INFO(first_violation(report));
  CHECK(report.valid);
}

// FNV-1a over the %.17g text of every value of every sample.
std::string trajectory_digest(const Trajectory& tr) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](double v) {
    char buf[40];
    const int n = std::snprintf(buf, sizeof buf, "%.17g;", v);
    for (int i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ull;
    }
  };
  for (const TrajectorySample& s : tr.samples) {
    add(s.time);
    for (std::size_t i = 0; i < 2; ++i) {
      for (double v : s.config.arms[i]) add(v);
      for (double v : s.velocity[i]) add(v);
      for (double v : s.acceleration[i]) add(v);
      add(s.holding[i] ? 1.0 : 0.0);
    }
    add(s.config.object.x);
    add(s.config.object.y);
    add(s.config.object.theta);
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace

TEST_CASE("planner 1's figure-2 plan times within the limits, closed and certified",
          "[trajectory]") {
  const Case& c = figure2();
  REQUIRE(c.plan.status == PlanStatus::Solved);
  const Trajectory& tr = figure2_trajectory();
  require_sound_trajectory(c.scene, c.plan, tr);
  CHECK(tr.scene == c.scene.name);
  CHECK(tr.rate_hz == 100.0);
}

TEST_CASE("planner 2's figure-4 plan times within the limits, closed and certified",
          "[trajectory]") {
  const Case& c = figure4();
  REQUIRE(c.plan.status == PlanStatus::Solved);
  require_sound_trajectory(c.scene, c.plan, figure4_trajectory());
}

TEST_CASE("figure-4's blends are kept where the checker does not object, and save time",
          "[trajectory]") {
  // figure-4's transfers hold the bar against the arms' last links; with the gripper's 1 cm of
  // tip exempt from the bar, no blend of the default width makes them touch
  const Case& c = figure4();
  const Trajectory& tr = figure4_trajectory();
  int relaxed = 0;
  int corners = 0;
  for (std::size_t s = 0; s < tr.segments.size(); ++s) {
    relaxed += tr.segments[s].relaxed_corners;
    corners += static_cast<int>(c.plan.segments[s].waypoints.size()) - 2;
    CHECK(tr.segments[s].blend_deviation == 0.02);
  }
  INFO(relaxed << " of " << corners << " corners narrowed");
  CHECK(corners > 0);
  CHECK(relaxed == 0);
  // what blends are left still save time over stopping at every waypoint
  TrajectorySettings stop;
  stop.blend_deviation = 0.0;
  const Trajectory slow = time_plan(c.scene, c.plan, stop);
  INFO("blended " << tr.duration << " s, stopping " << slow.duration << " s");
  CHECK(tr.duration < 0.9 * slow.duration);
  CHECK(figure2_trajectory().segments[1].relaxed_corners == 0);
}

TEST_CASE("repeated waypoints are passed over and a segment that does not move lasts one sample",
          "[trajectory]") {
  const Case& c = figure2();
  Plan plan = c.plan;
  // a waypoint of the long transfer said twice, and a still two-arm transit after it
  PlanSegment& transfer = plan.segments[1];
  REQUIRE(transfer.kind == SegmentKind::Transfer);
  std::vector<Config> waypoints;
  for (std::size_t w = 0; w < transfer.waypoints.size(); ++w) {
    waypoints.push_back(transfer.waypoints[w]);
    if (w == 5) waypoints.push_back(transfer.waypoints[w]);
  }
  transfer.waypoints = waypoints;
  PlanSegment still{SegmentKind::TwoArmTransit, {0, 1}, -1, {}};
  still.waypoints.push_back(waypoints.back());
  still.waypoints.push_back(waypoints.back());
  plan.segments.insert(plan.segments.begin() + 2, still);
  REQUIRE(check_plan(c.scene, plan).valid);
  const Trajectory tr = time_plan(c.scene, plan);
  require_sound_trajectory(c.scene, plan, tr);
  CHECK(tr.segments[2].last_sample == tr.segments[2].first_sample + 1);
  // the still transit opens both grippers, and the next transit keeps them open
  const long k = tr.segments[2].first_sample;
  int releases = 0;
  for (const TrajectoryEvent& e : tr.events) {
    if (e.sample == k && e.kind == GripKind::Release) ++releases;
  }
  CHECK(releases == 2);
  CHECK(tr.duration == Approx(figure2_trajectory().duration + 0.01).margin(0.05));
}

TEST_CASE("planner 3's figure-5 plan times within the limits, closed and certified",
          "[trajectory]") {
  const Case& c = figure5();
  REQUIRE(c.plan.status == PlanStatus::Solved);
  const Trajectory tr = time_plan(c.scene, c.plan);
  require_sound_trajectory(c.scene, c.plan, tr);
}

TEST_CASE("a trajectory's grip events follow the segments: grasp, release, arm 0 first",
          "[trajectory]") {
  const Case& c = figure2();
  const Trajectory& tr = figure2_trajectory();
  // the grip of each segment as the issue gives it
  auto grip = [](const PlanSegment& s, std::size_t arm) {
    if (s.kind == SegmentKind::Transfer) return true;
    if (s.kind == SegmentKind::OneArmTransit) return s.arm != static_cast<int>(arm);
    return false;
  };
  std::size_t e = 0;
  for (std::size_t s = 0; s < c.plan.segments.size(); ++s) {
    const PlanSegment& seg = c.plan.segments[s];
    const long k = tr.segments[s].first_sample;
    for (std::size_t i = 0; i < 2; ++i) {
      const bool before = s > 0 && grip(c.plan.segments[s - 1], i);
      const bool now = grip(seg, i);
      INFO("segment " << s << " arm " << i);
      if (before && !now) {
        REQUIRE(e < tr.events.size());
        CHECK(tr.events[e].kind == GripKind::Release);
        CHECK(tr.events[e].arm == static_cast<int>(i));
        CHECK(tr.events[e].sample == k);
        CHECK(tr.events[e].grasp_point == c.plan.segments[s - 1].pairing[i]);
        ++e;
      } else if (!before && now) {
        REQUIRE(e < tr.events.size());
        CHECK(tr.events[e].kind == GripKind::Grasp);
        CHECK(tr.events[e].arm == static_cast<int>(i));
        CHECK(tr.events[e].sample == k);
        CHECK(tr.events[e].grasp_point == seg.pairing[i]);
        ++e;
      }
      // samples take the grip of the segment that begins at them
      for (long m = k; m < tr.segments[s].last_sample; ++m) {
        REQUIRE(tr.samples[static_cast<std::size_t>(m)].holding[i] == now);
      }
    }
  }
  CHECK(e == tr.events.size());
  CHECK(tr.events.size() >= 4);  // figure-2 has regrasps
}

TEST_CASE("a transit keeps the bar, and a one-arm transit its holding arm, exactly as planned",
          "[trajectory]") {
  // figure-2's plan has a one-arm transit, figure-5's two-arm transits of 3-link arms
  const Trajectory five = time_plan(figure5().scene, figure5().plan);
  int transits = 0;
  int one_arm = 0;
  for (const auto& [plan, tr] :
       {std::pair<const Plan*, const Trajectory*>{&figure2().plan, &figure2_trajectory()},
        {&figure5().plan, &five}}) {
    for (std::size_t s = 0; s < tr->segments.size(); ++s) {
      const TrajectorySegment& seg = tr->segments[s];
      if (seg.kind == SegmentKind::Transfer) continue;
      ++transits;
      if (seg.kind == SegmentKind::OneArmTransit) ++one_arm;
      const Config& w0 = plan->segments[s].waypoints.front();
      for (long k = seg.first_sample; k <= seg.last_sample; ++k) {
        const Config& q = tr->samples[static_cast<std::size_t>(k)].config;
        REQUIRE(q.object.x == w0.object.x);
        REQUIRE(q.object.y == w0.object.y);
        REQUIRE(q.object.theta == w0.object.theta);
        if (seg.kind == SegmentKind::OneArmTransit) {
          const std::size_t holder = seg.arm == 0 ? 1 : 0;
          REQUIRE(q.arms[holder] == w0.arms[holder]);
        }
      }
    }
  }
  CHECK(transits >= 4);
  CHECK(one_arm >= 1);
}

TEST_CASE("the blends make a trajectory faster than stopping at every waypoint", "[trajectory]") {
  const Case& c = figure2();
  TrajectorySettings stop;
  stop.blend_deviation = 0.0;
  const Trajectory slow = time_plan(c.scene, c.plan, stop);
  require_sound_trajectory(c.scene, c.plan, slow);
  for (const TrajectorySegment& s : slow.segments) CHECK(s.blend_deviation == 0.0);
  const Trajectory& fast = figure2_trajectory();
  INFO("blended " << fast.duration << " s, stopping " << slow.duration << " s");
  CHECK(fast.duration < 0.8 * slow.duration);
}

TEST_CASE("the rate sets the samples: every segment lasts whole samples at any rate",
          "[trajectory]") {
  const Case& c = figure2();
  TrajectorySettings s;
  s.rate_hz = 37.0;
  const Trajectory tr = time_plan(c.scene, c.plan, s);
  require_sound_trajectory(c.scene, c.plan, tr);
  CHECK(tr.rate_hz == 37.0);
  // the default rate's trajectory lasts about as long
  CHECK_THAT(tr.duration, Catch::Matchers::WithinAbs(figure2_trajectory().duration, 0.5));
}

TEST_CASE("a plan the checker rejects is refused, naming the rule", "[trajectory]") {
  const Case& c = figure2();
  SECTION("a waypoint of a transfer off its grasp points") {
    Plan bad = c.plan;
    PlanSegment* transfer = nullptr;
    for (PlanSegment& s : bad.segments) {
      if (s.kind == SegmentKind::Transfer && s.waypoints.size() >= 3) transfer = &s;
    }
    REQUIRE(transfer != nullptr);
    transfer->waypoints[1].arms[0][0] += 0.2;
    const std::string what = input_error([&] { time_plan(c.scene, bad); });
    CHECK_THAT(what, Catch::StartsWith("plan: rejected by the path checker at segment "));
    CHECK_THAT(what, Catch::Contains(": closure: "));
  }
  SECTION("a waypoint moved into a collision") {
    const Case& f = figure4();
    Plan bad = f.plan;
    // swing an arm's first joint of a transit waypoint until the checker names a collision
    bool found = false;
    for (PlanSegment& s : bad.segments) {
      if (found || s.kind == SegmentKind::Transfer || s.waypoints.size() < 3) continue;
      for (double turn = 0.3; turn < 6.0 && !found; turn += 0.3) {
        Plan trial = bad;
        PlanSegment& ts = trial.segments[static_cast<std::size_t>(&s - bad.segments.data())];
        ts.waypoints[1].arms[static_cast<std::size_t>(
            ts.kind == SegmentKind::OneArmTransit ? ts.arm : 0)][0] += turn;
        const CheckReport r = check_plan(f.scene, trial);
        if (!r.valid && r.violations.front().rule == "collision") {
          bad = trial;
          found = true;
        }
      }
    }
    REQUIRE(found);
    const std::string what = input_error([&] { time_plan(f.scene, bad); });
    CHECK_THAT(what, Catch::StartsWith("plan: rejected by the path checker at segment "));
    CHECK_THAT(what, Catch::Contains(": collision: "));
  }
  SECTION("a plan that is not solved") {
    Plan failed = c.plan;
    failed.status = PlanStatus::Failed;
    const std::string what = input_error([&] { time_plan(c.scene, failed); });
    CHECK_THAT(what, Catch::StartsWith("plan.status: must be solved to be timed (got failed"));
  }
}

TEST_CASE("settings out of range are refused, naming them", "[trajectory]") {
  const Case& c = figure2();
  TrajectorySettings s;
  SECTION("rate") {
    s.rate_hz = GENERATE(0.0, 0.5, 20000.0, std::nan(""));
    CHECK_THAT(input_error([&] { time_plan(c.scene, c.plan, s); }),
               Catch::StartsWith("settings: rate_hz"));
  }
  SECTION("deviation") {
    s.blend_deviation = GENERATE(-0.1, std::nan(""), 2.0);
    CHECK_THAT(input_error([&] { time_plan(c.scene, c.plan, s); }),
               Catch::StartsWith("settings: blend_deviation"));
  }
  SECTION("fraction") {
    s.limit_fraction = GENERATE(0.0, -1.0, 1.5);
    CHECK_THAT(input_error([&] { time_plan(c.scene, c.plan, s); }),
               Catch::StartsWith("settings: limit_fraction"));
  }
  SECTION("too many samples") {
    s.max_samples = 50;
    CHECK_THAT(input_error([&] { time_plan(c.scene, c.plan, s); }),
               Catch::StartsWith("trajectory: ") && Catch::Contains("max_samples"));
  }
}

TEST_CASE("measure_limits finds the largest ratio and where it is", "[trajectory]") {
  const Scene& scene = figure2().scene;
  Trajectory tr;
  tr.rate_hz = 10.0;
  for (int k = 0; k < 4; ++k) {
    TrajectorySample s;
    s.time = k / 10.0;
    s.config = scene.start;
    tr.samples.push_back(s);
  }
  CHECK(measure_limits(scene, tr).arm == -1);
  // arm 1's joint 2 jumps at sample 2: velocity 0.05 * 10 / limit, acceleration 0.05 * 100
  tr.samples[2].config.arms[1][1] += 0.05;
  tr.samples[3].config.arms[1][1] += 0.05;
  const LimitUse use = measure_limits(scene, tr);
  CHECK_THAT(use.velocity, Catch::Matchers::WithinRel(0.5 / scene.arms[1].max_velocity[1], 1e-9));
  CHECK_THAT(use.acceleration,
             Catch::Matchers::WithinRel(5.0 / scene.arms[1].max_acceleration[1], 1e-9));
  CHECK(use.arm == 1);
  CHECK(use.joint == 1);
  CHECK(use.sample == 1);
}

TEST_CASE("the figure-2 trajectory is the same on every run, natively and in wasm",
          "[trajectory]") {
  const Case& c = figure2();
  const Trajectory again = time_plan(c.scene, c.plan);
  CHECK(trajectory_digest(again) == trajectory_digest(figure2_trajectory()));
  // Golden: a change to the blends, the time law, the sampling or the re-projection shows here,
  // in both builds.
  CHECK(trajectory_digest(figure2_trajectory()) == "e91441cfaf8876c7");
}

}  // namespace dualarm
