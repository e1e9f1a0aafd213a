#include "planner2_graph.h"

namespace dualarm::planner2 {

ClosedChain chain_of(const Scene& scene, const Validity& validity, std::array<int, 2> pairing) {
  ClosedChainSettings settings;
  settings.halfway = ChainHalfway::ArmLed;
  return {scene, validity, pairing, settings};
}

bool index_members(Graph& g, PlanContext& context) {
  g.offset = {0, static_cast<int>(g.grids[0].component_sizes.size())};
  g.components = g.offset[1] + static_cast<int>(g.grids[1].component_sizes.size());
  g.member_start.assign(static_cast<std::size_t>(g.components) + 1, 0);
  for (int p = 0; p < 2; ++p) {
    const std::vector<long>& sizes = g.grids[static_cast<std::size_t>(p)].component_sizes;
    for (std::size_t c = 0; c < sizes.size(); ++c) {
      g.member_start[static_cast<std::size_t>(g.offset[static_cast<std::size_t>(p)]) + c + 1] =
          sizes[c];
    }
  }
  for (std::size_t n = 0; n < static_cast<std::size_t>(g.components); ++n) {
    g.member_start[n + 1] += g.member_start[n];
  }
  g.members.assign(static_cast<std::size_t>(g.member_start.back()), 0);
  std::vector<long> fill(g.member_start.begin(), g.member_start.end() - 1);
  // in cell order, row by row of psi, with the rows' stored places computed once
  for (int p = 0; p < 2; ++p) {
    const CgraspGrid& grid = g.grids[static_cast<std::size_t>(p)];
    const long n = grid.n;
    std::vector<long> shifted(static_cast<std::size_t>(n));
    for (long k = 0; k < n; ++k) shifted[static_cast<std::size_t>(k)] = grid.stored(k);
    const CgraspCells& cells = *grid.data;
    const int offset = g.offset[static_cast<std::size_t>(p)];
    for (long row = 0; row < grid.cells(); row += n) {
      if ((row / n) % 512 == 0 && !context.keep_going(1.0, "cgrasp components")) return false;
      for (long k = 0; k < n; ++k) {
        const std::int32_t c = cells.component_at(row + shifted[static_cast<std::size_t>(k)]);
        if (c < 0) continue;
        const std::size_t node = static_cast<std::size_t>(offset + c);
        g.members[static_cast<std::size_t>(fill[node]++)] = row + k;
      }
    }
  }
  return true;
}

}  // namespace dualarm::planner2
