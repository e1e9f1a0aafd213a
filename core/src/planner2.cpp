#include "dualarm/planner2.h"

#include "dualarm/cgrasp.h"
#include "dualarm/transit.h"
#include "dualarm/validity.h"
#include "planner2_assembly.h"
#include "planner2_graph.h"
#include "planner2_search.h"
#include "planner2_stats.h"
#include "planner_run.h"
#include "search.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

using planner2::Anchor;
using planner2::Graph;
using planner2::GraphSearch;

using detail::pose_text;

std::optional<std::string> broken_assumption(const Scene& scene) {
  if (scene.arms_layer != ArmsLayer::Same) {
    return std::string(
        "planner 2 needs the arms in the bar's plane (arms_layer \"same\"); this scene has them "
        "above it: use planner 1");
  }
  for (const Arm& arm : scene.arms) {
    if (arm.joints() != 2) {
      return "planner 2 needs two 2-link arms; arm '" + arm.name + "' has " +
             std::to_string(arm.joints()) + " links" +
             (arm.joints() == 3 ? " (redundant arms are planner 3's)" : "");
    }
  }
  return std::nullopt;
}

// The plan options among the settings are the caller's to keep in range
// (api::check_plan_options); the rest are asserted here.
void assert_settings([[maybe_unused]] const Planner2Settings& s) {
  assert(s.max_transfer_expansions >= 1 && s.cgrasp.max_cells >= 1);
}

// Both C_grasp grids, then each node's cells; with grasp points symmetric about the bar's
// middle, the second grid is the first turned. Nullopt when built; else how the run ends.
std::optional<Plan> build_graph(const Scene& scene, const Validity& validity,
                                const Planner2Settings& settings, PlanContext& context,
                                detail::PlanRun& run, Graph& graph, planner2::Stats& stats) {
  const std::array<std::array<int, 2>, 2> pairings{{{0, 1}, {1, 0}}};
  double grid_ms = 0.0;
  double components_ms = 0.0;
  for (std::size_t p = 0; p < 2; ++p) {
    const detail::PhaseTimer build(context, "cgrasp grid");
    graph.grids[p] = p == 1 && cgrasp_pairings_mirror(scene, settings.cgrasp)
                         ? cgrasp_mirrored(graph.grids[0], context)
                         : build_cgrasp(scene, validity, pairings[p], settings.cgrasp, context);
    const CgraspGrid& g = graph.grids[p];
    if (g.status == PlanStatus::InvalidScene) {
      return run.finish(PlanStatus::InvalidScene, g.message);
    }
    if (g.status != PlanStatus::Solved) return run.stopped("C_grasp grid construction");
    // the grid's time is all of the build but the grouping (its memory included)
    grid_ms += build.elapsed_ms() - g.components_ms;
    components_ms += g.components_ms;
    stats.grids[p] = planner2::grid_counts(g);
  }
  const detail::PhaseTimer listing(context, "cgrasp components");
  if (!index_members(graph, context)) return run.stopped("C_grasp grid construction");
  components_ms += listing.elapsed_ms();  // the nodes' cells, listed
  stats.grid_ms = grid_ms;
  stats.components_ms = components_ms;
  stats.components = graph.components;
  return std::nullopt;
}

// The distinct nodes of `anchors`, in order.
std::vector<int> nodes_of(const std::vector<Anchor>& anchors) {
  std::vector<int> nodes;
  for (const Anchor& a : anchors) {
    if (std::find(nodes.begin(), nodes.end(), a.node) == nodes.end()) nodes.push_back(a.node);
  }
  return nodes;
}

// Why the graph search did not reach the goal, for a person.
std::string no_graph_path(const GraphSearch& search, const Graph& graph) {
  const std::vector<int> goal_nodes = nodes_of(search.goal_anchors);
  const std::vector<int> start_nodes = nodes_of(search.start_anchors);
  std::string m = "no path in the manipulation graph: ";
  if (start_nodes.empty()) {
    m += "no free grasp of the bar at its start pose lies in a component of C_grasp";
  } else if (goal_nodes.empty()) {
    m += "no free grasp of the bar at its goal pose lies in a component of C_grasp";
  } else {
    m += "the start reached ";
    m += std::to_string(search.reached_count());
    m += " of ";
    m += std::to_string(graph.components);
    m += " components (its grasps lie in ";
    m += std::to_string(start_nodes.size());
    m += "), the goal's grasps lie in ";
    m += std::to_string(goal_nodes.size());
    m += goal_nodes.size() == 1 ? " component" : " components";
    m += " and the goal was not reached from any";
  }
  return m;
}

// Why a transfer was not found, for a person.
std::string no_transfer(const planner2::Assembly& a) {
  std::string m = "no transfer path inside component ";
  m += std::to_string(a.failed_node);
  m += " from ";
  m += pose_text(a.failed_from);
  m += " after ";
  m += std::to_string(a.failed_expansions);
  m += " expansions";
  return m;
}

Plan run_planner2(const Scene& scene, const Planner2Settings& settings, PlanContext& context,
                  planner2::Stats& stats) {
  detail::PlanRun run(scene, "planner2", context);
  Plan& plan = run.plan();

  if (const auto why = broken_assumption(scene)) return run.finish(PlanStatus::InvalidScene, *why);
  assert_settings(settings);
  if (!context.keep_going(0.0, "cgrasp grid")) return run.stopped("C_grasp grid construction");

  const Validity validity(scene, {}, kPlannerProof);
  // A bar that ends where it starts may need no grasp: first a transit of the arms to their goal;
  // if there is none, the arms may have to carry the bar out of their way and back (the graph).
  const TransitSettings transit = detail::transit_settings(settings);
  if (auto ended = run.end_arms_only(validity, transit, false)) return std::move(*ended);
  Graph graph;
  if (auto ended = build_graph(scene, validity, settings, context, run, graph, stats)) {
    return std::move(*ended);
  }

  detail::PhaseTimer graph_phase(context, "graph search", "graph");
  GraphSearch search(scene, validity, settings, context, graph);
  const bool found = search.run();
  graph_phase.record(plan);
  stats.search = search.counts;
  stats.nodes_reached = static_cast<double>(search.reached_count());
  if (context.stop_status() != PlanStatus::Solved) return run.stopped("graph search");
  if (!found) return run.finish(PlanStatus::Failed, no_graph_path(search, graph));

  // the segments along the node path
  detail::PhaseTimer transfer_phase(context, "transfer search", "transfer");
  const planner2::Assembly built =
      assemble(scene, validity, graph, search, settings, transfer_phase, plan.segments);
  stats.transfer_expansions = static_cast<double>(built.transfer_expansions);
  if (!built.ok) {
    if (context.stop_status() != PlanStatus::Solved) return run.stopped("transfer search");
    return run.finish(PlanStatus::Failed, no_transfer(built));
  }
  transfer_phase.record(plan);
  stats.components_used = static_cast<double>(built.components_used);

  return run.certify();
}

}  // namespace

Plan plan_planner2(const Scene& scene, const Planner2Settings& settings, PlanContext& context) {
  planner2::Stats stats;
  Plan plan = run_planner2(scene, settings, context, stats);
  stats.write(plan);
  return plan;
}

}  // namespace dualarm
