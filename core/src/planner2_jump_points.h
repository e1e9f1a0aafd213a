#pragma once
// Planner 2's jump points: configurations of two nodes of the manipulation graph with the same bar
// pose, found from the cells of one node towards the nodes not yet reached, at most a budget per
// target node kept at random (reservoir sampling). Internal to the core.

#include "dualarm/plan_context.h"
#include "dualarm/random.h"
#include "dualarm/scene.h"
#include "planner2_graph.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace dualarm::planner2 {

// Kept without heap memory (no Config): a budget of 100 000 jump points per pair keeps millions,
// and a stop that unwinds the search would spend long freeing their allocations.
struct JumpPoint {
  long from_cell = -1;
  int node = -1;
  long cell = -1;
  Pose pose{};
  std::array<std::array<double, 2>, 2> arms{};  // rad, each arm's joints

  Anchor anchor() const {
    Anchor a;
    a.node = node;
    a.cell = cell;
    a.config.object = pose;
    for (std::size_t i = 0; i < 2; ++i) a.config.arms[i] = {arms[i][0], arms[i][1]};
    return a;
  }
};

struct Reservoir {
  long seen = 0;
  std::vector<JumpPoint> kept;
};

// The jump points found from one node.
struct JumpPoints {
  std::vector<Reservoir> found;  // per target node
  std::vector<int> touched;      // the target nodes, in the order first found
  long count = 0;                // found, kept or not
};

// Scans the cells of `node`, in order, for jump points to the nodes other than it not yet
// `reached`, keeping at most `keep` per target drawn from `random`; false when the context said
// stop (polled every 4096 cells).
bool scan_jump_points(const Scene& scene, const Graph& graph, int node,
                      const std::vector<std::optional<Reach>>& reached, std::size_t keep,
                      Random& random, PlanContext& context, JumpPoints& out);

}  // namespace dualarm::planner2
