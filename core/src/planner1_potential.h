#pragma once
// Planner 1's potential U over the bar grid: the NF1 functions of the bar's control points A and
// B towards their goal positions, combined by the arbitration function. Internal to the core.

#include "dualarm/geometry.h"
#include "dualarm/planner1.h"
#include "dualarm/scene.h"
#include "dualarm/workspace_potential.h"
#include "search.h"

#include <cstdint>
#include <vector>

namespace dualarm::planner1 {

struct BarPotential {
  WorkspaceGrid grid{};
  std::vector<std::int32_t> va;
  std::vector<std::int32_t> vb;
  double unreached = 0.0;  // the value standing for kUnreached: explored last, not excluded
  double half_length = 0.0;
  ArbitrationOptions arbitration{};
};

// U of the grid's resolution in x and y; false when `phase` said stop.
bool build_bar_potential(const Scene& scene, const Planner1Settings& settings,
                         detail::PhaseTimer& phase, BarPotential& out);

// U at the bar pose with midpoint `mid` and direction (c, s) = (cos, sin) of its angle.
double potential_at(const BarPotential& p, const Vec2& mid, double c, double s);

}  // namespace dualarm::planner1
