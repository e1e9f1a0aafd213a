#pragma once
// Planner 2's segments along the node path the graph search found: each node's transit, moved to
// start where the arms are, then its transfer from its entry to where the next transit leaves,
// and the last transit to the goal. Internal to the core.

#include "dualarm/plan.h"
#include "dualarm/planner2.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"
#include "planner2_graph.h"
#include "planner2_search.h"
#include "search.h"

#include <vector>

namespace dualarm::planner2 {

// What building the segments found.
struct Assembly {
  bool ok = false;
  long transfer_expansions = 0;  // over all transfers
  long components_used = 0;      // nodes on the path
  int failed_node = -1;          // the node whose transfer was not found
  Pose failed_from{};            // the bar's pose at its entry
  long failed_expansions = 0;    // its transfer's cells expanded
};

// The segments along the path of `search`, which reached the goal; each transfer polls `phase`.
Assembly assemble(const Scene& scene, const Validity& validity, const Graph& graph,
                  const GraphSearch& search, const Planner2Settings& settings,
                  detail::PhaseTimer& phase, std::vector<PlanSegment>& segments);

}  // namespace dualarm::planner2
