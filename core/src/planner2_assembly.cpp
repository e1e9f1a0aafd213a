#include "planner2_assembly.h"

#include "dualarm/check.h"
#include "dualarm/kinematics.h"
#include "planner2_transfer.h"
#include "planner_run.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

namespace dualarm::planner2 {
namespace {

using detail::same_arm;
using detail::same_joints;

// Whether arm `arm` of `c` has its effector on its grasp point of `pairing`, as the checker asks
// of a transfer's waypoints (grasp_tolerance).
bool holds(const Scene& scene, const Config& c, std::size_t arm, std::array<int, 2> pairing) {
  const double tol = grasp_tolerance(scene);
  const Vec2 e = effector_point(scene.arms[arm], c.arms[arm]);
  return (e - grasp_point(scene.object, c.object, pairing[arm])).norm() <= 0.5 * tol;
}

// A transit found between `stored_from` and its end, moved to start at `from` (the same joint
// values modulo whole turns): every joint shifted by the turns between them.
std::vector<Config> moved_transit(const std::vector<Config>& w, const Config& from) {
  std::vector<Config> out = w;
  const Config& stored = w.front();
  for (Config& c : out) {
    for (std::size_t a = 0; a < 2; ++a) {
      for (std::size_t k = 0; k < c.arms[a].size(); ++k) {
        const double s = stored.arms[a][k];
        c.arms[a][k] = c.arms[a][k] == s ? from.arms[a][k] : c.arms[a][k] + (from.arms[a][k] - s);
      }
    }
    c.object = from.object;
  }
  out.front() = from;
  return out;
}

// Appends a transit found by the search, moved to start where the arms are: one arm's transit
// when the other holds the bar and the moving arm leaves and regains its grasp point (the spec's
// one_arm_transit); else (to or from an arm off the bar) two arms'.
void add_transit(const Scene& scene, const std::vector<Config>& stored, std::array<int, 2> pairing,
                 Config& arms_now, std::vector<PlanSegment>& segments) {
  std::vector<Config> w = moved_transit(stored, arms_now);
  if (same_joints(w.front(), w.back()) && w.size() <= 2) return;
  PlanSegment seg;
  const bool still0 = same_arm(w.front(), w.back(), 0);
  const bool still1 = same_arm(w.front(), w.back(), 1);
  const std::size_t mover = still0 ? 1 : 0;
  const bool one_arm = (still0 != still1) && holds(scene, w.front(), 1 - mover, pairing) &&
                       holds(scene, w.front(), mover, pairing) &&
                       holds(scene, w.back(), mover, pairing);
  seg.kind = one_arm ? SegmentKind::OneArmTransit : SegmentKind::TwoArmTransit;
  if (seg.kind == SegmentKind::OneArmTransit) {
    seg.arm = static_cast<int>(mover);
    seg.pairing = pairing;
  }
  seg.waypoints = std::move(w);
  arms_now = seg.waypoints.back();
  segments.push_back(std::move(seg));
}

// The node path, start to goal.
std::vector<int> node_path(const GraphSearch& search) {
  std::vector<int> nodes;
  for (int n = search.goal_from; n >= 0;
       n = search.reached[static_cast<std::size_t>(n)]->previous) {
    nodes.push_back(n);
  }
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

}  // namespace

Assembly assemble(const Scene& scene, const Validity& validity, const Graph& graph,
                  const GraphSearch& search, const Planner2Settings& settings,
                  detail::PhaseTimer& phase, std::vector<PlanSegment>& segments) {
  Assembly result;
  const std::vector<int> nodes = node_path(search);
  Config arms_now = scene.start;
  for (std::size_t s = 0; s < nodes.size(); ++s) {
    const int node = nodes[s];
    const Reach& in = *search.reached[static_cast<std::size_t>(node)];
    const int p = graph.grid_of(node);
    const CgraspGrid& grid = graph.grids[static_cast<std::size_t>(p)];
    // a one-arm transit keeps the holding arm on its point: the pairing of both sides
    add_transit(scene, in.transit, grid.pairing, arms_now, segments);
    const bool last = s + 1 == nodes.size();
    const long exit_cell = last ? search.goal_link->from_cell
                                : search.reached[static_cast<std::size_t>(nodes[s + 1])]->from_cell;
    const Config* exit = last ? &search.goal_link->from : nullptr;
    PlanSegment seg;
    seg.kind = SegmentKind::Transfer;
    seg.pairing = grid.pairing;
    seg.waypoints.push_back(arms_now);
    const TransferResult r =
        transfer(scene, chain_of(scene, validity, grid.pairing), grid, in.entry.cell, exit_cell,
                 exit, settings.max_transfer_expansions, phase, seg.waypoints);
    result.transfer_expansions += r.expanded;
    if (!r.found) {
      result.failed_node = node;
      result.failed_from = in.entry.config.object;
      result.failed_expansions = r.expanded;
      return result;
    }
    if (seg.waypoints.size() >= 2) {
      arms_now = seg.waypoints.back();
      segments.push_back(std::move(seg));
    }
  }
  add_transit(scene, search.goal_link->transit,
              graph.grids[static_cast<std::size_t>(graph.grid_of(nodes.back()))].pairing, arms_now,
              segments);
  result.components_used = static_cast<long>(nodes.size());
  result.ok = true;
  return result;
}

}  // namespace dualarm::planner2
