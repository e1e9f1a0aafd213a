#pragma once
// The transit tests' scenes and checks, shared by the tests of the transit door's strategies.

#include "dualarm/check.h"
#include "dualarm/scene_io.h"
#include "dualarm/transit.h"

#include <catch2/catch.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace dualarm::transit_test {

using Catch::Matchers::WithinAbs;

// Two 2-link arms of reach 2 whose bases are 2 m apart, above the bar: each arm's direct motion
// from start to goal points at the other's base on the way, so both must fold to get past.
inline constexpr const char* kCrossing = R"({
  "format": "dualarm-scene/1",
  "name": "transit-crossing",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "arms_layer": "above",
  "obstacles": [],
  "arms": [
    {"name": "left", "base": [4, 4], "links": [1, 1], "radius": 0.05},
    {"name": "right", "base": [6, 4], "links": [1, 1], "radius": 0.05}
  ],
  "object": {"length": 2},
  "start": {"object": [5, 7.5, 0], "arms": [[-0.3, 0.0], [1.5707963267948966, 0.0]]},
  "goal": {"object": [5, 7.5, 0], "arms": [[0.9, 0.0], [3.4415926535897931, 0.0]]}
})";

// The right arm hangs from (2, 4) just left of the left arm's reach; the left arm turns from 2.4
// to -2.4 rad, the short way round through pi, where it points at the right arm's base.
inline constexpr const char* kWrap = R"({
  "format": "dualarm-scene/1",
  "name": "transit-wrap",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "arms_layer": "above",
  "obstacles": [],
  "arms": [
    {"name": "left", "base": [4, 4], "links": [1, 1], "radius": 0.05},
    {"name": "right", "base": [2, 4], "links": [1, 1], "radius": 0.05}
  ],
  "object": {"length": 2},
  "start": {"object": [5, 7.5, 0], "arms": [[2.4, 0.0], [-1.5707963267948966, 0.0]]},
  "goal": {"object": [5, 7.5, 0], "arms": [[-2.4, 0.0], [-1.5707963267948966, 0.0]]}
})";

// The left arm turns from 2.8 to -2.8 rad; its shoulder stops at +-3 rad, so it must go round
// through 0, where the right arm leans over its reach and has to make way.
inline constexpr const char* kLimited = R"({
  "format": "dualarm-scene/1",
  "name": "transit-limited",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "arms_layer": "above",
  "obstacles": [],
  "arms": [
    {"name": "left", "base": [4, 4], "links": [0.8, 0.8], "radius": 0.05,
     "joint_limits": [[-3, 3], null]},
    {"name": "right", "base": [6, 4], "links": [1.5, 1.5], "radius": 0.05}
  ],
  "object": {"length": 2},
  "start": {"object": [5, 7.5, 0], "arms": [[2.8, 0.0], [2.4, 0.0]]},
  "goal": {"object": [5, 7.5, 0], "arms": [[-2.8, 0.0], [2.4, 0.0]]}
})";

// The left arm must swing from -0.5 to 2.0 rad past the right arm, which leans into its reach;
// with its shoulder stopped at +-3 and its elbow at +-1 rad it can neither go round nor fold
// enough, so the goal is reachable only if the right arm moves.
inline constexpr const char* kPocket = R"({
  "format": "dualarm-scene/1",
  "name": "transit-pocket",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "arms_layer": "above",
  "obstacles": [],
  "arms": [
    {"name": "left", "base": [4, 4], "links": [1, 1], "radius": 0.05,
     "joint_limits": [[-3, 3], [-1, 1]]},
    {"name": "right", "base": [6, 4], "links": [1, 1], "radius": 0.05}
  ],
  "object": {"length": 2},
  "start": {"object": [5, 7.5, 0], "arms": [[-0.5, 0.0], [2.5415926535897931, 0.0]]},
  "goal": {"object": [5, 7.5, 0], "arms": [[2.0, 0.0], [2.5415926535897931, 0.0]]}
})";

inline std::string replaced(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The checker's verdict on the path as the one segment of a plan from its first to its last
// waypoint.
inline CheckReport check_path(Scene scene, const std::vector<Config>& waypoints) {
  scene.start = waypoints.front();
  scene.goal = waypoints.back();
  Plan plan;
  plan.status = PlanStatus::Solved;
  PlanSegment seg;
  seg.kind = SegmentKind::TwoArmTransit;
  seg.waypoints = waypoints;
  plan.segments = {seg};
  return check_plan(scene, plan);
}

// The grid search, which most tests here are about: no straight shortcuts first.
inline TransitSettings grid_only() {
  TransitSettings settings;
  settings.shortcuts = false;
  return settings;
}

inline TransitResult transit(const Validity& v, const Config& from, const Config& to,
                             const TransitSettings& settings = grid_only()) {
  PlanContext context;
  TransitResult r = plan_transit(v, from, to, settings, context);
  CHECK(context.stop_status() == PlanStatus::Solved);
  return r;
}

// Found, from `from` exactly to `to` modulo 2 pi on joints without stop (exactly on the others),
// and certified by the checker.
inline void require_path(const Scene& scene, const TransitResult& r, const Config& from,
                         const Config& to) {
  REQUIRE(r.found);
  REQUIRE(r.waypoints.size() >= 2);
  CHECK(r.waypoints.front().arms == from.arms);
  const Config& last = r.waypoints.back();
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t k = 0; k < last.arms[i].size(); ++k) {
      const std::vector<JointLimit>& limits = scene.arms[i].limits;
      if (k < limits.size() && limits[k].limited) {
        CHECK(last.arms[i][k] == to.arms[i][k]);
      } else {
        CHECK_THAT(wrap_angle(last.arms[i][k] - to.arms[i][k]), WithinAbs(0.0, 1e-12));
      }
    }
  }
  for (const Config& c : r.waypoints) {
    CHECK(c.object.x == from.object.x);
    CHECK(c.object.y == from.object.y);
    CHECK(c.object.theta == from.object.theta);
  }
  const CheckReport report = check_path(scene, r.waypoints);
  INFO((report.violations.empty() ? std::string() : report.violations.front().message));
  CHECK(report.valid);
}

}  // namespace dualarm::transit_test
