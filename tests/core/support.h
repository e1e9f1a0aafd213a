#pragma once
// What several unit test files need: the source tree's files and scenes, the checker's verdict
// on a plan, the stop statuses of a planner, and a seeded generator.

#include "dualarm/check.h"
#include "dualarm/collision.h"
#include "dualarm/kinematics.h"
#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/scene_gen.h"
#include "dualarm/scene_io.h"
#include "dualarm/validity.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <string_view>

namespace dualarm::test {

/// A file of the source tree, by its path from the root (DUALARM_SOURCE_DIR); fails the test
/// when it cannot be read.
inline std::string read_repo_file(const std::string& relative) {
  const std::string path = std::string(DUALARM_SOURCE_DIR) + "/" + relative;
  std::ifstream in(path, std::ios::binary);
  INFO("reading " << path);
  REQUIRE(in.good());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A scene of the source tree, by its path from the root.
inline Scene load_scene(const std::string& relative) {
  return parse_scene(read_repo_file(relative));
}

/// The first place where an independent sampled check, at other points than any the path checker
/// takes (three times the spec's density, offset by half a step), finds a collision or an
/// effector of a transfer farther than the gripper length from its grasp point; empty when none.
inline std::string resampled_violation(const Scene& scene, const Plan& plan) {
  const CollisionModel model = make_collision_model(scene);
  const double g = gripper_length(scene);
  for (std::size_t s = 0; s < plan.segments.size(); ++s) {
    const PlanSegment& seg = plan.segments[s];
    for (std::size_t w = 0; w + 1 < seg.waypoints.size(); ++w) {
      const Config& a = seg.waypoints[w];
      const Config& b = seg.waypoints[w + 1];
      const long n = 3 * motion_steps(scene, a, b);
      for (long k = 0; k < n; ++k) {
        const double t = (static_cast<double>(k) + 0.5) / static_cast<double>(n);
        Config c = a;
        for (std::size_t i = 0; i < 2; ++i) {
          for (std::size_t j = 0; j < c.arms[i].size(); ++j) {
            c.arms[i][j] = a.arms[i][j] + t * (b.arms[i][j] - a.arms[i][j]);
          }
        }
        c.object = {a.object.x + t * (b.object.x - a.object.x),
                    a.object.y + t * (b.object.y - a.object.y),
                    a.object.theta + t * (b.object.theta - a.object.theta)};
        const std::string place = "segment " + std::to_string(s) + " waypoint " +
                                  std::to_string(w) + " t " + std::to_string(t) + ": ";
        if (const CollisionResult r = check_collision(model, c); !r.free) {
          return place + describe_collision(scene, r);
        }
        if (seg.kind != SegmentKind::Transfer) continue;
        for (std::size_t i = 0; i < 2; ++i) {
          const Vec2 e = effector_point(scene.arms[i], c.arms[i]);
          if ((e - grasp_point(scene.object, c.object, seg.pairing[i])).norm() > g) {
            return place + "effector " + std::to_string(i) + " off its grasp point";
          }
        }
      }
    }
  }
  return "";
}

/// A solved plan that the path checker accepts: the planner checked it, this checks it again, and
/// so does an independent sampling at other points.
inline void require_accepted(const Scene& scene, const Plan& plan) {
  INFO(plan.message);
  REQUIRE(plan.status == PlanStatus::Solved);
  const CheckReport report = check_plan(scene, plan);
  INFO((report.violations.empty() ? std::string() : report.violations.front().message));
  REQUIRE(report.valid);
  CHECK(resampled_violation(scene, plan).empty());
}

inline int count_kind(const Plan& p, SegmentKind kind) {
  return static_cast<int>(std::count_if(p.segments.begin(), p.segments.end(),
                                        [&](const PlanSegment& s) { return s.kind == kind; }));
}

/// `plan(context)` cancelled by its progress callback as it enters each of `phases` in turn:
/// each is reported, and the plan is Cancelled with no segments.
template <typename PlanFn>
void check_cancels_in_each_phase(std::initializer_list<std::string_view> phases,
                                 const PlanFn& plan) {
  for (const std::string_view phase : phases) {
    INFO(phase);
    bool seen = false;
    PlanContext context(1, 120.0, [&](double, std::string_view now) {
      seen = seen || now == phase;
      return !seen;
    });
    context.report_interval_s = 0.0;
    const Plan p = plan(context);
    CHECK(seen);
    CHECK(p.status == PlanStatus::Cancelled);
    CHECK_THAT(p.message, Catch::StartsWith("cancelled during the "));
    CHECK(p.segments.empty());
  }
}

/// The polls of a run by phase: a progress callback called at every poll (report_interval_s 0)
/// that counts them, and stops the run at poll `stop_at` of phase `stop_in` when given. A work
/// counter, not a clock: a loop that polls every N units of work polls at least work / N times.
struct PollCount {
  std::map<std::string, long, std::less<>> polls;
  std::string stop_in;
  long stop_at = 0;

  PlanContext context(double time_limit_s = 600.0) {
    PlanContext c(1, time_limit_s, [this](double, std::string_view phase) {
      const long n = ++polls[std::string(phase)];
      return !(phase == stop_in && n >= stop_at);
    });
    c.report_interval_s = 0.0;
    return c;
  }
  long in(std::string_view phase) const {
    const auto it = polls.find(phase);
    return it == polls.end() ? 0 : it->second;
  }
};

/// `base` (a path from the root without ".json") with obstacles of `vertices` vertices scattered
/// by add_clutter up to `count` in all: the heavy cases of the stop tests.
inline Scene cluttered(const std::string& base, int count, int vertices) {
  ClutterSettings settings;
  settings.obstacles = count;
  settings.vertices = vertices;
  return add_clutter(load_scene(base + ".json"), settings);
}

/// The edges of every obstacle of a scene.
inline long edge_count(const Scene& scene) {
  long n = 0;
  for (const Obstacle& o : scene.obstacles) n += static_cast<long>(o.polygon.size());
  return n;
}

/// splitmix64: a small seeded generator so that the random cases are the same everywhere.
struct TestRandom {
  std::uint64_t state = 0;

  double uniform(double lo, double hi) {
    state += 0x9e3779b97f4a7c15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

}  // namespace dualarm::test
