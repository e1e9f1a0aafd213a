#include "planner3_escapes.h"

#include "dualarm/geometry.h"

#include <utility>

namespace dualarm::planner3 {
namespace {

// A two-arm transit from `m` (holding the bar with its pairing) to a grasp of the other pairing.
bool swap_transit(const Problem& p, SearchState& s, const Step& m, TransitPath& t,
                  Chain3Coords& end_coords) {
  const std::array<int, 2> to{m.coords.pairing[1], m.coords.pairing[0]};
  const Chain3Scan scan = chain3_scan_pair(p.scene, p.validity, p.grid, m.exact.object, to);
  if (scan.found.empty()) {
    ++s.stats.transit_no_goal;
    s.why_not = "a grasp swap's goal region is empty";
    return false;
  }
  const TransitAim aim = grasp_aim(p, m.exact.object, to, scan);
  long other = 0;
  TransitRun run = transit_run(p, s);
  if (!direct_from(run, s.direct_memo, m.exact, -1, aim, t.waypoints) &&
      !plan_transit_rpp(run, aim, m.exact, t.waypoints, other)) {
    ++s.stats.transit_failures;
    s.why_not = "a grasp swap's transit was not found";
    return false;
  }
  t.kind = SegmentKind::TwoArmTransit;
  t.pairing = to;
  return chain3_coords_of(p.scene, p.grid, t.waypoints.back(), to, end_coords,
                          grasp_tolerance(p.scene));
}

// A one-arm transit of `arm` around one of the obstacles it hit, chosen at random (barrier_aim).
bool one_arm_transit(const Problem& p, SearchState& s, const Step& m, std::size_t arm,
                     const std::vector<int>& hit, TransitPath& t, Chain3Coords& end_coords) {
  if (hit.empty()) {
    ++s.stats.transit_no_obstacle;
    s.why_not = "no obstacle was hit to go around";
    return false;
  }
  const int obstacle = hit[static_cast<std::size_t>(s.rng.below(hit.size()))];
  const std::array<int, 2> pairing = m.coords.pairing;
  const Vec2 g = grasp_point(p.scene.object, m.exact.object, pairing[arm]);
  TransitAim aim;
  switch (barrier_aim(p, m.exact, arm, g, obstacle, aim)) {
    case BarrierAim::Drawn:
      break;
    case BarrierAim::NoRoom:
      ++s.stats.transit_failures;
      s.why_not = "an obstacle touches the grasp point: no room for a barrier";
      return false;
    case BarrierAim::Unbounded:
      ++s.stats.transit_failures;
      s.why_not = "the barrier does not bound the arm's side";
      return false;
  }
  // the goal region exists: the 1-D cross-section, on the far side of the barrier
  const Chain3Scan scan =
      chain3_scan_arm(p.scene, p.validity, p.grid, m.exact, static_cast<int>(arm), pairing[arm]);
  for (const Chain3Found& f : scan.found) {
    if (in_goal_sector(p, aim, f.config)) aim.goals.push_back(f.config);
  }
  if (aim.goals.empty()) {
    ++s.stats.transit_no_goal;
    s.why_not = "a one-arm transit's goal region (beyond its barrier) is empty";
    return false;
  }
  long other = 0;
  TransitRun run = transit_run(p, s);
  if (!direct_from(run, s.direct_memo, m.exact, static_cast<int>(arm) * 1024 + obstacle, aim,
                   t.waypoints) &&
      !plan_transit_rpp(run, aim, m.exact, t.waypoints, other)) {
    ++s.stats.transit_failures;
    if (other > 0) ++s.stats.one_arm_blocked_by_other;
    s.why_not = "a one-arm transit around its barrier was not found";
    return false;
  }
  t.kind = SegmentKind::OneArmTransit;
  t.arm = static_cast<int>(arm);
  t.pairing = pairing;
  return chain3_coords_of(p.scene, p.grid, t.waypoints.back(), pairing, end_coords,
                          grasp_tolerance(p.scene));
}

}  // namespace

bool escape_transit(const Problem& p, SearchState& s, std::vector<Step>& branch, const Hits& hits) {
  SearchStats& stats = s.stats;
  ++stats.transit_attempts;
  const Step m = branch.back();
  TransitPath t;
  Chain3Coords end;
  bool ok = false;
  const long obstacles = hits.obstacle[0] + hits.obstacle[1];
  const long swap_votes = hits.inter_arm + (p.settings.reach_votes_swap ? hits.reach : 0);
  const std::size_t arm = hits.obstacle[1] > hits.obstacle[0] ? 1 : 0;
  const bool swap = swap_votes > obstacles;
  const long aimless = stats.transit_no_goal + stats.transit_no_obstacle;
  ok =
      swap ? swap_transit(p, s, m, t, end) : one_arm_transit(p, s, m, arm, hits.which[arm], t, end);
  if (!ok && p.settings.transit_fallback && !stopped(s) &&
      stats.transit_no_goal + stats.transit_no_obstacle > aimless) {
    // the chosen kind had nothing to aim at: the other kind
    ++stats.transit_fallbacks;
    ok = swap ? one_arm_transit(p, s, m, arm, hits.which[arm], t, end)
              : swap_transit(p, s, m, t, end);
  }
  if (!ok) return false;
  // the transfer before it ends exactly at m, the one after it begins exactly at its end
  std::vector<Config> scratch{m.drawn};
  if (!motion(p, m.coords.pairing).append(m.exact, scratch, ChainEnd::Exact)) return false;
  Step st;
  st.coords = end;
  st.exact = t.waypoints.back();
  st.drawn = motion(p, end.pairing).drawn_back(st.exact);
  if (!leaves_exactly(p, st)) return false;
  st.u = potential_at(p.scene, p.settings, p.grid, p.potential, end, st.exact);
  st.transit = static_cast<int>(s.route.transits.size());
  s.route.transits.push_back(std::move(t));
  branch.push_back(std::move(st));
  return true;
}

}  // namespace dualarm::planner3
