#include "planner3_smoothing.h"

namespace dualarm::planner3 {
namespace {

// Builds the plan's segments along the route, smoothing each subpath as it goes.
struct SegmentBuilder {
  const Problem& p;
  PlanContext& context;
  Plan& plan;
  SmoothingStats& stats;
  Random rng;

  void add_transit(TransitPath t) {
    stats.before += path_travel(t.waypoints);
    smooth_transit(p.validity, t.waypoints, p.settings.smoothing_trials, rng, context);
    stats.after += path_travel(t.waypoints);
    PlanSegment seg;
    seg.kind = t.kind;
    seg.arm = t.kind == SegmentKind::OneArmTransit ? t.arm : -1;
    seg.pairing = t.pairing;
    seg.waypoints = std::move(t.waypoints);
    if (seg.waypoints.size() < 2) seg.waypoints.push_back(seg.waypoints.back());
    plan.segments.push_back(std::move(seg));
  }

  bool add_transfer(std::vector<Config> pts, std::array<int, 2> pairing) {
    if (pts.size() < 2) return true;
    const ClosedChain m{p.scene, p.validity, pairing};
    stats.before += path_travel(pts);
    smooth_transfer(m, pts, p.settings.smoothing_trials, rng, context);
    stats.after += path_travel(pts);
    PlanSegment seg;
    seg.kind = SegmentKind::Transfer;
    seg.pairing = pairing;
    if (!transfer_waypoints(m, pts, seg.waypoints)) return false;
    plan.segments.push_back(std::move(seg));
    return true;
  }
};

}  // namespace

void smooth_transit(const Validity& validity, std::vector<Config>& w, int trials, Random& rng,
                    PlanContext& context) {
  smooth_path(w, trials, rng, context,
              [&](std::size_t i, std::size_t j) { return validity.is_motion_free(w[i], w[j]); });
}

void smooth_transfer(const ClosedChain& m, std::vector<Config>& pts, int trials, Random& rng,
                     PlanContext& context) {
  std::vector<Config> scratch;
  smooth_path(pts, trials, rng, context, [&](std::size_t i, std::size_t j) {
    return m.step_free(m.drawn_back(pts[i]), pts[j], scratch);
  });
}

bool transfer_waypoints(const ClosedChain& m, const std::vector<Config>& pts,
                        std::vector<Config>& out) {
  out.assign(1, pts.front());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (!m.append(pts[k], out)) return false;
  }
  return m.append(pts.back(), out, ChainEnd::Exact);
}

bool smoothed_segments(const Problem& p, Route& route, PlanContext& context, Plan& plan,
                       SmoothingStats& stats) {
  SegmentBuilder b{p, context, plan, stats, Random(derive_seed(context.seed(), 4))};
  if (route.start_transit.waypoints.size() >= 2) b.add_transit(route.start_transit);
  std::vector<Config> pts;
  std::array<int, 2> pairing = route.path.front().coords.pairing;
  bool ok = true;
  for (const Step& s : route.path) {
    if (s.transit >= 0) {
      ok = ok && b.add_transfer(pts, pairing);
      TransitPath& t = route.transits[static_cast<std::size_t>(s.transit)];
      (t.kind == SegmentKind::OneArmTransit ? stats.transits_one_arm : stats.transits_two_arm) += 1;
      b.add_transit(t);
      pts.clear();
      pairing = s.coords.pairing;
    }
    pts.push_back(s.exact);
  }
  pts.push_back(route.goal_pose_config);
  ok = ok && b.add_transfer(pts, pairing);
  b.add_transit(route.goal_transit);
  return ok;
}

}  // namespace dualarm::planner3
