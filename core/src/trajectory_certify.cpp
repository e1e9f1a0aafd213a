#include "trajectory_certify.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dualarm::timing {
namespace {

constexpr double kDeviationFloorFraction = 1.0 / 64.0;  // halving below this goes to 0
constexpr double kChordSlowing = 1.25;  // shorter chords between samples, for the checker
constexpr int kMaxChordSlowings = 4;    // per segment, then its blends are halved all at once

double halved(double deviation, double initial) {
  const double h = 0.5 * deviation;
  return h < initial * kDeviationFloorFraction ? 0.0 : h;
}

}  // namespace

bool relax_blends(Run& run, std::size_t s, const std::vector<double>& at, bool may_slow) {
  SegmentTiming& tm = run.timing[s];
  const double initial = run.settings.blend_deviation;
  const std::size_t corners = tm.corner_s.size();
  bool changed = false;
  bool stuck = corners == 0;  // a place with no blend near it
  if (corners > 0 && tm.local_relaxations < kMaxLocalRelaxations) {
    std::vector<char> near(corners, 0);
    for (double s_at : at) {
      // corner_s is increasing: the two corners on either side of s_at
      const auto it = std::lower_bound(tm.corner_s.begin(), tm.corner_s.end(), s_at);
      const auto c = static_cast<std::size_t>(it - tm.corner_s.begin());
      bool blended = false;  // whether halving a deviation here changes the path
      for (std::size_t k = c >= 2 ? c - 2 : 0; k <= c + 1 && k < corners; ++k) {
        near[k] = 1;
        blended = blended || (tm.corner_arc[k] && tm.deviation[tm.corner_waypoint[k]] > 0.0);
      }
      stuck = stuck || !blended;
    }
    for (std::size_t c = 0; c < corners; ++c) {
      if (!near[c]) continue;
      double& d = tm.deviation[tm.corner_waypoint[c]];
      if (d > 0.0) changed = true;
      d = halved(d, initial);
    }
    ++tm.local_relaxations;
  }
  const bool slow = may_slow && stuck && tm.chord_slowings < kMaxChordSlowings;
  if (slow) {
    ++tm.chord_slowings;
    tm.chord_factor *= kChordSlowing;
  }
  if (!changed && !slow) {
    for (std::size_t w = 1; w + 1 < tm.deviation.size(); ++w) {  // the ends are no corners
      double& d = tm.deviation[w];
      if (d > 0.0) changed = true;
      d = halved(d, initial);
    }
  }
  tm.sigma = tm.chord_factor;
  tm.dirty = true;
  return changed || slow;
}

double violation_s(const SegmentTiming& tm, const Violation& v) {
  if (v.waypoint < 0 || tm.sample_s.empty()) return 0.0;
  const std::vector<double>& ss = tm.sample_s;
  const auto w = std::min(static_cast<std::size_t>(v.waypoint), ss.size() - 1);
  return w + 1 < ss.size() ? std::lerp(ss[w], ss[w + 1], v.t) : ss[w];
}

std::string violation_text(const Violation& v) {
  return "rule '" + v.rule + "' at segment " + std::to_string(v.segment) + ", its sample " +
         std::to_string(v.waypoint) + ": " + v.message;
}

std::vector<Violation> segment_violations(const Run& run, std::size_t s) {
  Plan one = run.plan;
  one.segments.clear();
  const PlanSegment& src = run.plan.segments[s];
  PlanSegment seg{src.kind, src.pairing, src.arm, {}};
  for (const TrajectorySample& sample : run.timing[s].samples)
    seg.waypoints.push_back(sample.config);
  one.segments.push_back(std::move(seg));
  CheckSettings settings;
  settings.max_violations = 1000;
  std::vector<Violation> out;
  for (Violation& v : check_plan(run.scene, one, settings).violations) {
    if (v.rule == "start" || v.rule == "goal") continue;
    v.segment = static_cast<int>(s);
    // the checker saw a plan of one segment; name it as the trajectory's
    const std::string alone = "segment 0 (";
    if (v.message.compare(0, alone.size(), alone) == 0) {
      v.message = "segment " + std::to_string(s) + " (" + v.message.substr(alone.size());
    }
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace dualarm::timing
