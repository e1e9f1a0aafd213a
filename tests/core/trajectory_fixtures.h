#pragma once
// What the tests of the trajectory exports share: figure 2 planned by Planner 1 and timed once
// for all of them, a mapping onto two 4-joint arms, and helpers to read the exported text.

#include "support.h"

#include "dualarm/planner1.h"
#include "dualarm/scene_io.h"
#include "dualarm/trajectory.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace dualarm::trajectory_test {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using nlohmann::json;
using test::read_repo_file;

// A 4-joint arm working in the plane for each of figure 2's 2-link arms: shoulder and elbow
// driven, wrist and lift held. Both real arms name their joints alike, so the export prefixes them.
inline const char* const kMapping = R"({
  "format": "dualarm-mapping/1",
  "arms": [
    {"arm": "right", "name": "scara_r", "joints": ["lift", "shoulder", "elbow", "wrist"],
     "map": [{"planar": 0, "joint": "shoulder", "sign": -1, "offset": 0.5},
             {"planar": 1, "joint": "elbow", "sign": 1, "offset": -0.25}],
     "hold": {"lift": 0.1, "wrist": -0.3}},
    {"arm": "left", "name": "scara_l", "joints": ["lift", "shoulder", "elbow", "wrist"],
     "map": [{"planar": 1, "joint": "elbow", "sign": -1},
             {"planar": 0, "joint": "shoulder", "sign": 1, "offset": 1.5}],
     "hold": {"wrist": 0.7, "lift": 0.2}}
  ]
})";

inline const std::string& figure2_text() {
  static const std::string text = read_repo_file("scenes/figure-2.json");
  return text;
}

inline const Scene& figure2() {
  static const Scene scene = parse_scene(figure2_text());
  return scene;
}

// Planner 1's plan of figure 2 (two regrasps), planned once for every test.
inline const Plan& figure2_plan() {
  static const Plan plan = [] {
    PlanContext context(1, 60.0);
    return plan_planner1(figure2(), {}, context);
  }();
  return plan;
}

inline const Trajectory& figure2_trajectory() {
  static const Trajectory trajectory = time_plan(figure2(), figure2_plan());
  return trajectory;
}

inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

inline double seconds(const json& time_from_start) {
  return static_cast<double>(time_from_start.at("sec").get<std::int64_t>()) +
         static_cast<double>(time_from_start.at("nanosec").get<std::int64_t>()) * 1e-9;
}

inline std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.emplace_back();
  return fields;
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

inline std::size_t distinct_event_times(const Trajectory& trajectory) {
  std::set<double> times;
  for (const TrajectoryEvent& e : trajectory.events) times.insert(e.time);
  return times.size();
}

// Two samples 0.01 s apart, both at the scene's start, at rest: enough to draw and write (the
// scene's arms have 3 joints).
inline Trajectory standing_still(const Scene& scene) {
  Trajectory trajectory;
  trajectory.scene = scene.name;
  trajectory.duration = 0.01;
  for (int k = 0; k < 2; ++k) {
    TrajectorySample s;
    s.time = k * 0.01;
    s.config = scene.start;
    for (std::size_t arm = 0; arm < 2; ++arm) {
      s.velocity[arm].assign(3, 0.0);
      s.acceleration[arm].assign(3, 0.0);
    }
    trajectory.samples.push_back(s);
  }
  return trajectory;
}

}  // namespace dualarm::trajectory_test
