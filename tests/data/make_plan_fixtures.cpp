// Writes the plan fixtures of the path checker tests: tests/data/plans/*.json and
// tests/data/plans/manifest.json, for the scenes tests/data/scenes/check-*.json.
//
// Usage: make_plan_fixtures <repo root>
//
// Every case states by hand the verdict it must get (valid, or the rule, segment and waypoint
// of its first violation); the generator checks each plan against that before writing anything,
// so a fixture that does not break the rule it is named after is never written.

#include "dualarm/check.h"
#include "dualarm/kinematics.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace dualarm;

struct Expected {
  bool valid = true;
  std::string rule;  // first violation's rule, empty when valid
  std::optional<int> segment;
  std::optional<int> waypoint;
};

struct Case {
  std::string name;
  std::string scene;  // file name under tests/data/scenes/
  Plan plan;
  Expected expected;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

Config make_config(const Pose& object, std::vector<double> left, std::vector<double> right) {
  Config c;
  c.object = object;
  c.arms = {std::move(left), std::move(right)};
  return c;
}

// The grasp configuration of both arms at `pose` with the given elbow postures, its shoulder
// values taken modulo 2 pi nearest to `near` so that consecutive waypoints do not jump.
Config grasp_at(const Scene& scene, const Pose& pose, std::array<int, 2> pairing,
                std::array<int, 2> elbow, const Config& near) {
  for (const GraspConfig& g : grasp_configurations(scene, pose, pairing)) {
    if (g.elbow != elbow) continue;
    Config c = make_config(pose, {g.q[0][0], g.q[0][1]}, {g.q[1][0], g.q[1][1]});
    for (std::size_t i = 0; i < 2; ++i) {
      c.arms[i][0] = nearest_equivalent(c.arms[i][0], near.arms[i][0]);
    }
    return c;
  }
  throw std::runtime_error("no grasp configuration at the requested pose and postures");
}

Pose lerp_pose(const Pose& a, const Pose& b, double t) {
  return {std::lerp(a.x, b.x, t), std::lerp(a.y, b.y, t), std::lerp(a.theta, b.theta, t)};
}

Config lerp_config(const Config& a, const Config& b, double t) {
  Config c = a;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < c.arms[i].size(); ++j) {
      c.arms[i][j] = std::lerp(a.arms[i][j], b.arms[i][j], t);
    }
  }
  c.object = lerp_pose(a.object, b.object, t);
  return c;
}

// A transfer carrying the bar from `from` through each pose of `to` in turn, `steps` equal steps
// of the pose per leg, the arms at every waypoint from inverse kinematics.
PlanSegment transfer(const Scene& scene, const Config& from, const std::vector<Pose>& to, int steps,
                     std::array<int, 2> elbow) {
  PlanSegment seg;
  seg.kind = SegmentKind::Transfer;
  seg.pairing = {0, 1};
  seg.waypoints.push_back(from);
  for (const Pose& target : to) {
    const Pose leg_start = seg.waypoints.back().object;
    for (int k = 1; k <= steps; ++k) {
      const Pose p = lerp_pose(leg_start, target, static_cast<double>(k) / steps);
      seg.waypoints.push_back(grasp_at(scene, p, seg.pairing, elbow, seg.waypoints.back()));
    }
  }
  return seg;
}

PlanSegment transit(SegmentKind kind, std::vector<Config> waypoints, int arm = -1) {
  PlanSegment seg;
  seg.kind = kind;
  seg.arm = arm;
  seg.waypoints = std::move(waypoints);
  return seg;
}

Plan solved(const std::string& scene_name, std::vector<PlanSegment> segments) {
  Plan plan;
  plan.scene = scene_name;
  plan.planner = "fixture";
  plan.status = PlanStatus::Solved;
  plan.message = "";
  plan.seed = 0;
  // regrasps: the transit segments between the first and the last transfer
  std::vector<int> transfers;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (segments[k].kind == SegmentKind::Transfer) transfers.push_back(static_cast<int>(k));
  }
  double regrasps = 0.0;
  if (transfers.size() > 1) {
    regrasps = static_cast<double>(transfers.back() - transfers.front() + 1) -
               static_cast<double>(transfers.size());
  }
  plan.stats = {{"time_ms", 0.0}, {"regrasps", regrasps}};
  plan.segments = std::move(segments);
  return plan;
}

int last(const PlanSegment& s) {
  return static_cast<int>(s.waypoints.size()) - 1;
}

// The basic scene's real manipulation: grasp, carry and turn the bar, let the right arm go and
// regrasp the same point after a detour, carry the bar to its goal, let go and park the arms.
std::vector<PlanSegment> basic_manipulation(const Scene& scene) {
  const std::array<int, 2> elbow{-1, +1};  // both elbows outside, the last links under the bar
  const Pose p0 = scene.start.object;
  const Pose p1{4.4, 4.4, 0.35};
  const Pose p2 = scene.goal.object;

  const Config g0 = grasp_at(scene, p0, {0, 1}, elbow, scene.start);
  Config approach = lerp_config(scene.start, g0, 0.5);
  // both elbows bend a little more on the way, so the tips come up to the bar from below
  approach.arms[0][1] -= 0.15;
  approach.arms[1][1] += 0.15;
  PlanSegment reach = transit(SegmentKind::TwoArmTransit, {scene.start, approach, g0});

  PlanSegment carry = transfer(scene, g0, {p1}, 36, elbow);
  const Config g1 = carry.waypoints.back();

  // The right arm bends its elbow to pull its tip off the grasp point, swings down and back.
  Config back = g1;
  back.arms[1][1] += 0.5;
  Config swing = back;
  swing.arms[1][0] -= 0.35;
  swing.arms[1][1] += 0.3;
  PlanSegment regrasp = transit(SegmentKind::OneArmTransit, {g1, back, swing, back, g1}, 1);
  regrasp.pairing = {0, 1};

  PlanSegment carry2 = transfer(scene, g1, {p2}, 36, elbow);
  const Config g2 = carry2.waypoints.back();

  Config leave = g2;
  leave.arms[0][1] -= 0.4;
  leave.arms[1][1] += 0.4;
  PlanSegment park = transit(SegmentKind::TwoArmTransit, {g2, leave, scene.goal});
  return {reach, carry, regrasp, carry2, park};
}

std::vector<Case> basic_cases(const Scene& scene) {
  const std::string file = "check-basic.json";
  const std::vector<PlanSegment> valid = basic_manipulation(scene);
  std::vector<Case> cases;
  const auto add = [&](std::string name, std::vector<PlanSegment> segments, Expected e) {
    cases.push_back({std::move(name), file, solved(scene.name, std::move(segments)), std::move(e)});
  };

  add("basic-valid", valid, {});

  {
    Plan failed;
    failed.scene = scene.name;
    failed.planner = "fixture";
    failed.status = PlanStatus::Failed;
    failed.message = "no path at this resolution";
    failed.stats = {{"time_ms", 0.0}, {"regrasps", 0.0}};
    cases.push_back({"status-failed", file, failed, {false, "status", std::nullopt, std::nullopt}});
  }
  add("structure-no-segments", {}, {false, "structure", std::nullopt, std::nullopt});

  {
    auto s = valid;
    s[0].waypoints[0].arms[0][1] += 0.01;
    add("start-off", s, {false, "start", 0, 0});
  }
  {
    auto s = valid;
    s[4].waypoints.back().arms[1][0] += 0.01;
    add("goal-off", s, {false, "goal", 4, last(s[4])});
  }
  {
    // 1e-6 rad is far under the grasp tolerance but a thousand times the continuity one
    auto s = valid;
    s[2].waypoints[0].arms[1][0] += 1e-6;
    add("continuity-gap", s, {false, "continuity", 2, 0});
  }
  {
    auto s = valid;
    s[0].waypoints[1].object.x += 0.05;
    add("bar-moves-in-transit", s, {false, "bar-moves", 0, 1});
  }
  {
    auto s = valid;
    s[1].waypoints[20].arms[1][1] += 0.002;
    add("closure-off-at-waypoint", s, {false, "closure", 1, 20});
  }
  {
    // the same carry in one straight joint motion drifts off the grasp between its ends
    auto s = valid;
    s[1].waypoints = {s[1].waypoints.front(), s[1].waypoints.back()};
    add("closure-between-sparse-waypoints", s, {false, "closure", 1, 0});
  }
  {
    auto s = valid;
    s[2].waypoints[2].arms[0][0] += 0.001;
    add("holding-arm-moves", s, {false, "holding-arm", 2, 2});
  }
  {
    // the right arm comes back beside its grasp point; the next transfer starts there too
    auto s = valid;
    s[2].waypoints.back().arms[1][0] -= 0.01;
    s[3].waypoints.front().arms[1][0] -= 0.01;
    add("holding-arm-regrasp-off", s, {false, "holding-arm", 2, last(s[2])});
  }
  {
    // on the way to the goal the left arm stretches down into the block
    auto s = valid;
    Config into = s[4].waypoints[1];
    into.arms[0] = {0.3, 0.0};
    s[4].waypoints.insert(s[4].waypoints.begin() + 2, into);
    add("collision-with-block", s, {false, "collision", 4, 1});
  }
  {
    // the left arm stretched over the block, then under it: both waypoints are free but the
    // straight motion between them sweeps through the block
    auto s = valid;
    const Pose bar = scene.start.object;
    const Config over = make_config(bar, {0.62, 0.0}, scene.start.arms[1]);
    const Config under = make_config(bar, {0.05, 0.0}, scene.start.arms[1]);
    s[0].waypoints = {scene.start, over, under, over, s[0].waypoints.back()};
    add("collision-between-waypoints", s, {false, "collision", 0, 1});
  }
  {
    auto s = valid;
    s[4].waypoints[1].arms[1] = {0.9, 3.05};
    add("joint-limit-elbow", s, {false, "joint-limit", 4, 1});
  }
  return cases;
}

std::vector<Case> turn_cases(const Scene& scene) {
  const std::string file = "check-turn.json";
  std::vector<Case> cases;
  const auto one_transit = [&](std::vector<Config> waypoints) {
    return solved(scene.name, {transit(SegmentKind::TwoArmTransit, std::move(waypoints))});
  };
  {
    // the free left shoulder ends one full turn past its goal value: the same configuration
    Config end = scene.goal;
    end.arms[0][0] += kTwoPi;
    cases.push_back({"wrap-goal-free-joint", file, one_transit({scene.start, end}), {}});
  }
  {
    Config begin = scene.start;
    begin.arms[0][0] -= kTwoPi;
    cases.push_back({"wrap-start-free-joint", file, one_transit({begin, scene.goal}), {}});
  }
  {
    // theta modulo 2 pi at both ends; the bar does not move inside the transit
    Config begin = scene.start;
    Config end = scene.goal;
    begin.object.theta += kTwoPi;
    end.object.theta += kTwoPi;
    cases.push_back({"wrap-bar-theta", file, one_transit({begin, end}), {}});
  }
  {
    // the right shoulder has stops: ending at goal + 2 pi (still inside [-7, 7]) is not the goal
    Config end = scene.goal;
    end.arms[1][0] += kTwoPi;
    cases.push_back(
        {"wrap-goal-limited-joint", file, one_transit({scene.start, end}), {false, "goal", 0, 1}});
  }
  return cases;
}

// The bar is carried over the ridge and set down beyond it: the left arm reaches over the ridge,
// and both arms pass over the bar, which only the upper layer allows.
std::vector<PlanSegment> above_crossing(const Scene& scene) {
  const std::array<int, 2> elbow{-1,
                                 -1};  // the left elbow high, so its forearm reaches over the ridge
  const Config g0 = grasp_at(scene, scene.start.object, {0, 1}, elbow, scene.start);
  PlanSegment reach = transit(SegmentKind::TwoArmTransit, {scene.start, g0});
  const Pose over{6.9, 4.6, 0.0};
  PlanSegment carry = transfer(scene, g0, {over, scene.goal.object}, 24, elbow);
  PlanSegment park = transit(SegmentKind::TwoArmTransit, {carry.waypoints.back(), scene.goal});
  return {reach, carry, park};
}

std::vector<Case> above_cases(const Scene& above, const Scene& same) {
  std::vector<Case> cases;
  cases.push_back({"above-arms-cross-over-ridge",
                   "check-above.json",
                   solved(above.name, above_crossing(above)),
                   {}});
  // the same motion with the arms in the plane of the ridge and the bar: the right forearm meets
  // the bar as the bar nears the ridge
  cases.push_back({"same-layer-rejects-above-plan",
                   "check-above-same.json",
                   solved(same.name, above_crossing(same)),
                   {false, "collision", 1, 18}});
  return cases;
}

std::string describe(const CheckReport& r) {
  if (r.valid) return "valid";
  const Violation& v = r.violations.front();
  return v.rule + " at segment " + std::to_string(v.segment) + " waypoint " +
         std::to_string(v.waypoint) + ": " + v.message;
}

bool matches(const CheckReport& r, const Expected& e) {
  if (r.valid || e.valid) return r.valid == e.valid;
  const Violation& v = r.violations.front();
  return v.rule == e.rule && v.segment == e.segment.value_or(-1) &&
         v.waypoint == e.waypoint.value_or(-1);
}

nlohmann::ordered_json optional_int(const std::optional<int>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_plan_fixtures <repo root>\n";
    return 2;
  }
  const std::string root = argv[1];
  try {
    std::map<std::string, Scene> scenes;
    for (const char* file :
         {"check-basic.json", "check-turn.json", "check-above.json", "check-above-same.json"}) {
      scenes[file] = parse_scene(read_text(root + "/tests/data/scenes/" + file));
    }
    std::vector<Case> cases = basic_cases(scenes.at("check-basic.json"));
    for (const std::vector<Case>& more :
         {turn_cases(scenes.at("check-turn.json")),
          above_cases(scenes.at("check-above.json"), scenes.at("check-above-same.json"))}) {
      cases.insert(cases.end(), more.begin(), more.end());
    }

    bool ok = true;
    nlohmann::ordered_json manifest_cases = nlohmann::ordered_json::array();
    for (const Case& c : cases) {
      const Scene& s = scenes.at(c.scene);
      const CheckReport report = check_plan(s, c.plan);
      const bool good = matches(report, c.expected);
      ok = ok && good;
      std::cout << (good ? "ok   " : "FAIL ") << c.name << ": " << describe(report) << " ("
                << report.samples << " samples)\n";
      manifest_cases.push_back(
          {{"name", c.name},
           {"scene", "tests/data/scenes/" + c.scene},
           {"plan", "tests/data/plans/" + c.name + ".json"},
           {"valid", c.expected.valid},
           {"rule", c.expected.valid ? nlohmann::ordered_json(nullptr)
                                     : nlohmann::ordered_json(c.expected.rule)},
           {"segment", optional_int(c.expected.segment)},
           {"waypoint", optional_int(c.expected.waypoint)}});
    }
    if (!ok) {
      std::cerr << "some cases do not get the verdict they state; nothing written\n";
      return 1;
    }
    for (const Case& c : cases) {
      write_text(root + "/tests/data/plans/" + c.name + ".json", write_plan(c.plan) + "\n");
    }
    write_text(root + "/tests/data/plans/manifest.json",
               nlohmann::ordered_json{{"cases", manifest_cases}}.dump(2) + "\n");
    std::cout << cases.size() << " cases written\n";
  } catch (const std::exception& e) {
    std::cerr << "make_plan_fixtures: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
