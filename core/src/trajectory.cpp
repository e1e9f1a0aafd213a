#include "dualarm/trajectory.h"

#include "dualarm/check.h"
#include "dualarm/scene_io.h"

#include "text.h"
#include "trajectory_certify.h"
#include "trajectory_closure.h"
#include "trajectory_path.h"
#include "trajectory_profile.h"
#include "trajectory_sampling.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

using detail::number_text;
using namespace timing;

constexpr double kRescaleMargin = 1.01;  // slowing by the measured ratio, a little more
constexpr int kMaxRescales = 60;
constexpr int kSlowingsBeforeNarrowing = 4;

std::vector<Vec> waypoint_vectors(const PlanSegment& seg) {
  std::vector<Vec> w;
  w.reserve(seg.waypoints.size());
  for (const Config& c : seg.waypoints) w.push_back(to_vec(c));
  return w;
}

// Times segment s: blends, time law, sampling, then slowing until the samples keep the limits.
// Slowing cannot mend a jump (a re-projection that changes branch at a tight blend): when a few
// slowings have not sufficed, the blends near the worst sample are narrowed instead.
void time_segment(Run& run, std::size_t s, long samples_before) {
  SegmentTiming& tm = run.timing[s];
  const std::vector<Vec> waypoints = waypoint_vectors(run.plan.segments[s]);
  for (;;) {
    const Path path = build_path(waypoints, tm.deviation);
    tm.corner_waypoint = path.corner_waypoint;
    tm.corner_s = path.corner_s;
    tm.corner_arc = path.corner_arc;
    const Profile pr = time_law(path, run.limits);
    for (int attempt = 0;; ++attempt) {
      if (!sample_segment(run, s, path, pr, samples_before)) {
        if (!relax_blends(run, s, {tm.failed_s}, false)) {
          fail("trajectory", segment_name(run.plan, s) +
                                 ": a sample of the plan's own motion cannot be re-projected "
                                 "onto the grasp points");
        }
        break;
      }
      const LimitUse use =
          measure_range(run.scene, tm.samples, run.settings.rate_hz, 0, tm.samples.size() - 1);
      const double need = std::max(use.velocity, std::sqrt(use.acceleration));
      if (need <= 1.0) {
        tm.dirty = false;
        return;
      }
      if (attempt >= kSlowingsBeforeNarrowing &&
          relax_blends(run, s, {tm.sample_s[static_cast<std::size_t>(use.sample)]}, false)) {
        break;
      }
      if (attempt >= kMaxRescales) {
        fail("trajectory", segment_name(run.plan, s) + " still exceeds the joint limits after " +
                               std::to_string(kMaxRescales) + " slowings (by " + number_text(need) +
                               " at sample " + std::to_string(use.sample) + ")");
      }
      tm.sigma = tm.scale * need * kRescaleMargin;
    }
  }
}

void check_settings(const TrajectorySettings& s) {
  if (!(s.rate_hz >= 1.0 && s.rate_hz <= 10000.0)) {
    fail("settings", "rate_hz is " + number_text(s.rate_hz) + "; it must be from 1 to 10000");
  }
  if (!(s.blend_deviation >= 0.0 && s.blend_deviation <= 1.0)) {
    fail("settings",
         "blend_deviation is " + number_text(s.blend_deviation) + "; it must be from 0 to 1");
  }
  if (!(s.limit_fraction > 0.0 && s.limit_fraction <= 1.0)) {
    fail("settings", "limit_fraction is " + number_text(s.limit_fraction) +
                         "; it must be more than 0 and at most 1");
  }
  if (s.max_samples < 2) {
    fail("settings", "max_samples is " + std::to_string(s.max_samples) + "; it must be at least 2");
  }
}

// A plan that is not solved, or that the checker rejects (its first violation named), has no
// trajectory.
void check_source(const Scene& scene, const Plan& plan) {
  if (plan.status != PlanStatus::Solved) {
    std::string rule = "must be solved to be timed (got ";
    rule += to_string(plan.status);
    if (!plan.message.empty()) rule += ": " + plan.message;
    fail("plan.status", rule + ")");
  }
  CheckSettings settings;
  settings.max_violations = 1;
  const CheckReport report = check_plan(scene, plan, settings);
  if (!report.valid) {
    std::string rule = "rejected by the path checker";
    if (!report.violations.empty()) {
      const Violation& v = report.violations.front();
      rule += " at " + violation_place(v, "the plan") + ": " + v.rule + ": " + v.message;
    }
    fail("plan", rule);
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    const std::size_t n = arm.links.size();
    bool ok = arm.max_velocity.size() == n && arm.max_acceleration.size() == n;
    for (std::size_t j = 0; ok && j < n; ++j) {
      ok = arm.max_velocity[j] > 0.0 && std::isfinite(arm.max_velocity[j]) &&
           arm.max_acceleration[j] > 0.0 && std::isfinite(arm.max_acceleration[j]);
    }
    if (!ok) {
      fail("plan", "the scene's arm " + std::to_string(i + 1) +
                       " lacks a positive, finite max_velocity and max_acceleration per joint");
    }
  }
}

// Each boundary between segments, re-projected when a transfer meets it, so that both segments
// share it exactly.
std::vector<Config> boundaries(const Scene& scene, const Plan& plan) {
  const std::size_t n = plan.segments.size();
  std::vector<Config> b(n + 1);
  for (std::size_t s = 0; s <= n; ++s) {
    b[s] = s < n ? plan.segments[s].waypoints.front() : plan.segments[n - 1].waypoints.back();
    const PlanSegment* transfer = nullptr;
    if (s > 0 && plan.segments[s - 1].kind == SegmentKind::Transfer) {
      transfer = &plan.segments[s - 1];
    } else if (s < n && plan.segments[s].kind == SegmentKind::Transfer) {
      transfer = &plan.segments[s];
    }
    Frozen frozen{};
    if (transfer != nullptr && !project_config(scene, b[s], transfer->pairing, frozen, true)) {
      fail("trajectory", "the plan's waypoint at the start of segment " + std::to_string(s) +
                             " cannot be re-projected onto its grasp points");
    }
  }
  return b;
}

Trajectory assemble(const Run& run) {
  Trajectory tr;
  tr.scene = run.scene.name;
  tr.rate_hz = run.settings.rate_hz;
  const double rate = run.settings.rate_hz;
  for (std::size_t s = 0; s < run.timing.size(); ++s) {
    const SegmentTiming& tm = run.timing[s];
    const PlanSegment& seg = run.plan.segments[s];
    TrajectorySegment out;
    out.kind = seg.kind;
    out.pairing = seg.pairing;
    out.arm = seg.arm;
    out.first_sample = tr.samples.empty() ? 0 : static_cast<long>(tr.samples.size()) - 1;
    // consecutive segments share their boundary sample: it takes the grip of the later one
    const std::size_t skip = tr.samples.empty() ? 0 : 1;
    if (skip == 1) tr.samples.back().holding = tm.samples.front().holding;
    tr.samples.insert(tr.samples.end(), tm.samples.begin() + static_cast<long>(skip),
                      tm.samples.end());
    out.last_sample = static_cast<long>(tr.samples.size()) - 1;
    out.start_time = static_cast<double>(out.first_sample) / rate;
    out.end_time = static_cast<double>(out.last_sample) / rate;
    // the largest deviation of its corners (the setting's when it has none)
    out.blend_deviation = seg.waypoints.size() > 2
                              ? *std::max_element(tm.deviation.begin() + 1, tm.deviation.end() - 1)
                              : run.settings.blend_deviation;
    out.time_scale = tm.scale;
    out.relaxed_corners = static_cast<int>(
        seg.waypoints.size() > 2
            ? std::count_if(tm.deviation.begin() + 1, tm.deviation.end() - 1,
                            [&](double d) { return d < run.settings.blend_deviation; })
            : 0);
    tr.segments.push_back(out);
  }
  for (std::size_t k = 0; k < tr.samples.size(); ++k) {
    tr.samples[k].time = static_cast<double>(k) / rate;
  }
  tr.duration = tr.samples.back().time;
  // the grip events: a change of an arm's grip at a segment boundary
  for (std::size_t s = 0; s < tr.segments.size(); ++s) {
    const PlanSegment& seg = run.plan.segments[s];
    const std::array<bool, 2> now = grip_of(seg);
    const std::array<bool, 2> before =
        s == 0 ? std::array<bool, 2>{false, false} : grip_of(run.plan.segments[s - 1]);
    const long k = tr.segments[s].first_sample;
    for (std::size_t i = 0; i < 2; ++i) {
      const int held_before = s == 0 ? -1 : run.plan.segments[s - 1].pairing[i];
      const int held_now = seg.pairing[i];
      const bool released = before[i] && (!now[i] || held_before != held_now);
      const bool grasped = now[i] && (!before[i] || held_before != held_now);
      const double t = tr.samples[static_cast<std::size_t>(k)].time;
      if (released) {
        tr.events.push_back({t, k, static_cast<int>(i), GripKind::Release, held_before});
      }
      if (grasped) tr.events.push_back({t, k, static_cast<int>(i), GripKind::Grasp, held_now});
    }
  }
  return tr;
}

}  // namespace

Trajectory time_plan(const Scene& scene, const Plan& plan, const TrajectorySettings& settings) {
  check_settings(settings);
  check_source(scene, plan);
  Run run{
      scene, plan, settings, path_limits(scene, settings.limit_fraction), boundaries(scene, plan),
      {}};
  run.timing.resize(plan.segments.size());
  for (std::size_t s = 0; s < run.timing.size(); ++s) {
    run.timing[s].deviation.assign(plan.segments[s].waypoints.size(), settings.blend_deviation);
  }

  // a bound on the rounds: every round slows a segment or halves blends, which end at 0
  const int max_rounds = (kMaxLocalRelaxations + 32) * static_cast<int>(plan.segments.size()) + 16;
  for (int round = 0; round < max_rounds; ++round) {
    long before = 0;
    for (std::size_t s = 0; s < run.timing.size(); ++s) {
      if (run.timing[s].dirty) {
        time_segment(run, s, before);
        run.timing[s].certified = false;
      }
      before += static_cast<long>(run.timing[s].samples.size()) - 1;
    }
    Trajectory tr = assemble(run);
    // the finite differences across each boundary: slow both neighbours if they exceed
    bool again = false;
    for (std::size_t s = 1; s < tr.segments.size(); ++s) {
      const std::size_t k = static_cast<std::size_t>(tr.segments[s].first_sample);
      const double r = acceleration_ratio_at(scene, tr.samples, settings.rate_hz, k);
      if (r > 1.0) {
        for (std::size_t t : {s - 1, s}) {
          run.timing[t].sigma = run.timing[t].scale * std::sqrt(r) * kRescaleMargin;
          run.timing[t].dirty = true;
        }
        again = true;
      }
    }
    if (again) continue;
    // certify each newly timed segment's samples; relax the blends wherever the checker objects
    for (std::size_t s = 0; s < run.timing.size(); ++s) {
      SegmentTiming& tm = run.timing[s];
      if (tm.certified) continue;
      const std::vector<Violation> found = segment_violations(run, s);
      if (found.empty()) {
        tm.certified = true;
        continue;
      }
      std::vector<double> at;
      for (const Violation& v : found) at.push_back(violation_s(tm, v));
      if (!relax_blends(run, s, at, true)) {
        fail("trajectory", "the checker rejects the timed samples even without blends: " +
                               violation_text(found.front()));
      }
      again = true;
    }
    if (again) continue;
    // and the whole, as the exporters will hand it on
    const CheckReport report = check_plan(scene, trajectory_as_plan(tr, plan));
    if (report.valid) return tr;
    const Violation& v = report.violations.front();
    const std::size_t s = v.segment >= 0 ? static_cast<std::size_t>(v.segment) : 0;
    if (v.segment < 0 || !relax_blends(run, s, {violation_s(run.timing[s], v)}, true)) {
      fail("trajectory",
           "the checker rejects the timed samples even without blends: " + violation_text(v));
    }
  }
  fail("trajectory", "the timing did not settle after " + std::to_string(max_rounds) + " rounds");
}

Plan trajectory_as_plan(const Trajectory& trajectory, const Plan& source) {
  Plan out = source;
  out.segments.clear();
  for (std::size_t s = 0; s < trajectory.segments.size(); ++s) {
    const TrajectorySegment& ts = trajectory.segments[s];
    PlanSegment seg;
    seg.kind = ts.kind;
    seg.pairing = ts.pairing;
    seg.arm = ts.arm;
    for (long k = ts.first_sample; k <= ts.last_sample; ++k) {
      seg.waypoints.push_back(trajectory.samples[static_cast<std::size_t>(k)].config);
    }
    out.segments.push_back(std::move(seg));
  }
  return out;
}

}  // namespace dualarm
