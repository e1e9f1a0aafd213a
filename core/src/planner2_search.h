#pragma once
// Planner 2's search of the manipulation graph: breadth first from the nodes holding a grasp of
// the start, each node's successors linked by transits from its jump points, until a node holds a
// grasp of the goal that a transit joins to the goal's arms. Internal to the core.

#include "dualarm/planner2.h"
#include "dualarm/random.h"
#include "dualarm/scene.h"
#include "dualarm/transit.h"
#include "dualarm/validity.h"
#include "planner2_graph.h"
#include "planner2_jump_points.h"
#include "stats_table.h"

#include <optional>
#include <queue>
#include <vector>

namespace dualarm::planner2 {

// What the search counts.
// The jump points found over all pairs of nodes considered, those a transit search started from,
// the transit searches and their expansions, the links found, the nodes expanded.
#define DUALARM_PLANNER2_SEARCH_STATS(X) \
  X(long, jump_points)                   \
  X(long, jump_points_tried)             \
  X(long, transit_searches)              \
  X(long, transit_expansions)            \
  X(long, links)                         \
  X(long, nodes_expanded)

struct SearchCounts {
  DUALARM_PLANNER2_SEARCH_STATS(DUALARM_STAT_FIELD)
};

class GraphSearch {
 public:
  GraphSearch(const Scene& scene, const Validity& validity, const Planner2Settings& settings,
              PlanContext& context, const Graph& graph);

  // Breadth-first search of the manipulation graph; true when the goal is reached.
  bool run();
  long reached_count() const;

  SearchCounts counts;
  std::vector<std::optional<Reach>> reached;  // per node
  std::optional<Reach> goal_link;             // from the node that reached the goal
  int goal_from = -1;
  std::vector<Anchor> start_anchors;
  std::vector<Anchor> goal_anchors;

 private:
  enum class Link { Made, None, Stopped };

  ClosedChain chain(int grid) const;
  std::vector<Anchor> anchors_at(const Pose& pose, const Config& arms) const;
  bool joins_cell(int grid, const Config& c, long cell) const;
  std::optional<std::vector<Config>> transit(const Config& from, const Config& to);
  bool exact_jump(int grid, Config& y) const;
  bool try_goal(int node);
  bool expand(int node);
  std::vector<int> successors(const std::vector<int>& touched) const;
  Link link_first(int node, int target, const Reservoir& r);

  const Scene& scene_;
  const Validity& validity_;
  const Planner2Settings& settings_;
  PlanContext& context_;
  const Graph& graph_;
  Random random_;
  TransitSettings transit_;
  std::queue<int> open_;  // nodes reached, not yet expanded
};

}  // namespace dualarm::planner2
