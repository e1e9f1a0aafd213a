#include "planner_run.h"

#include "dualarm/check.h"
#include "dualarm/geometry.h"
#include "dualarm/internal_error.h"
#include "dualarm/kinematics.h"

#include <cmath>
#include <utility>

namespace dualarm::detail {

int count_regrasps(const std::vector<PlanSegment>& segments) {
  int transfers_seen = 0;
  int regrasps = 0;
  int pending = 0;
  for (const PlanSegment& seg : segments) {
    if (seg.kind == SegmentKind::Transfer) {
      if (transfers_seen > 0) regrasps += pending;
      pending = 0;
      ++transfers_seen;
    } else {
      ++pending;
    }
  }
  return regrasps;
}

bool same_arm(const Config& a, const Config& b, std::size_t arm) {
  for (std::size_t k = 0; k < a.arms[arm].size(); ++k) {
    if (std::abs(wrap_angle(a.arms[arm][k] - b.arms[arm][k])) > 1e-9) return false;
  }
  return true;
}

bool same_joints(const Config& a, const Config& b) {
  return same_arm(a, b, 0) && same_arm(a, b, 1);
}

Config unwrapped_near(Config c, const Config& ref, const Scene& scene) {
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    for (std::size_t j = 0; j < c.arms[i].size() && j < ref.arms[i].size(); ++j) {
      const bool limited = j < arm.limits.size() && arm.limits[j].limited;
      if (!limited) c.arms[i][j] = nearest_equivalent(c.arms[i][j], ref.arms[i][j]);
    }
  }
  c.object.theta = nearest_equivalent(c.object.theta, ref.object.theta);
  return c;
}

PlanRun::PlanRun(const Scene& scene, const char* planner, PlanContext& context)
    : scene_(scene), context_(context), t0_(context.elapsed_ms()) {
  plan_.scene = scene.name;
  plan_.planner = planner;
  plan_.seed = context.seed();
  plan_.stats["regrasps"] = 0.0;
}

Plan PlanRun::finish(PlanStatus status, std::string message) {
  plan_.status = status;
  plan_.message = std::move(message);
  if (status != PlanStatus::Solved) plan_.segments.clear();
  plan_.stats["time_ms"] = context_.elapsed_ms() - t0_;
  return plan_;
}

Plan PlanRun::stopped(const char* phase) {
  const PlanStatus status = context_.stop_status();
  std::string m;
  if (status == PlanStatus::Cancelled) {
    m = std::string("cancelled during the ") + phase;
  } else {
    m = "the time limit of ";  // by +=: see pose_text in text.cpp
    m += number_text(context_.seconds_allowed());
    m += " s was reached during the ";
    m += phase;
  }
  return finish(status, std::move(m));
}

PlanRun::ArmsOnly PlanRun::transit_arms_only(const Validity& validity,
                                             const TransitSettings& transit) {
  const Pose& p0 = scene_.start.object;
  const Pose& p1 = scene_.goal.object;
  if (!(p0.x == p1.x && p0.y == p1.y && std::abs(wrap_angle(p1.theta - p0.theta)) <= 1e-12)) {
    return ArmsOnly::NotApplicable;
  }
  Config to = scene_.goal;
  to.object = p0;
  const TransitResult r = plan_transit(validity, scene_.start, to, transit, context_);
  plan_.stats["transit_expansions"] = static_cast<double>(r.expanded);
  if (context_.stop_status() != PlanStatus::Solved) return ArmsOnly::Stopped;
  if (!r.found) return ArmsOnly::NotFound;
  PlanSegment seg;
  seg.kind = SegmentKind::TwoArmTransit;
  seg.waypoints = r.waypoints;
  if (seg.waypoints.empty()) seg.waypoints.push_back(scene_.start);
  if (seg.waypoints.size() < 2) seg.waypoints.push_back(seg.waypoints.back());
  plan_.segments.push_back(std::move(seg));
  return ArmsOnly::Found;
}

std::optional<Plan> PlanRun::end_arms_only(const Validity& validity, const TransitSettings& transit,
                                           bool needed) {
  switch (transit_arms_only(validity, transit)) {
    case ArmsOnly::Found:
      return certify();
    case ArmsOnly::Stopped:
      return stopped("transit search");
    case ArmsOnly::NotFound:
      if (needed) {
        return finish(PlanStatus::Failed, "no transit path of the arms to the goal configuration");
      }
      return std::nullopt;
    case ArmsOnly::NotApplicable:
      break;
  }
  return std::nullopt;
}

Plan PlanRun::certify() {
  plan_.stats["regrasps"] = count_regrasps(plan_.segments);
  if (!context_.keep_going(0.95, "check")) return stopped("check");
  const double t_check = context_.elapsed_ms();
  plan_.status = PlanStatus::Solved;
  CheckSettings check_settings;
  check_settings.keep_going = [this] { return context_.keep_going(0.95, "check"); };
  const CheckReport report = check_plan(scene_, plan_, check_settings);
  plan_.stats["check_ms"] = context_.elapsed_ms() - t_check;
  plan_.stats["check_samples"] = static_cast<double>(report.samples);
  if (report.stopped) return stopped("check");
  if (report.valid) return finish(PlanStatus::Solved, "");
  // a planner's own plan that its checker rejects is the core's fault, not a missing path
  std::string m = plan_.planner;
  m += " built a plan that the path checker rejects: ";
  m += report.violations.empty() ? std::string("no reason given")
                                 : report.violations.front().message;
  throw InternalError(m);
}

}  // namespace dualarm::detail
