#pragma once
// Planner 1's bar search: best first on the potential U over the free cells of the C_obj grid,
// a neighbour accepted only when a grasp type continues to it, from the cells joined to the exact
// start pose to a cell joined to the exact goal pose. Internal to the core.

#include "dualarm/bar_grid.h"
#include "dualarm/planner1.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"
#include "planner1_grasps.h"
#include "planner1_potential.h"
#include "search.h"

#include <vector>

namespace dualarm::planner1 {

struct CellRef {
  int i = 0;
  int j = 0;
  int k = 0;
};

// The grid cells around an off-grid pose: the corners of its grid box, nearest first (in grid
// steps), ties by cell index.
std::vector<CellRef> surrounding_cells(const BarGrid& g, const Pose& p);

// A cell's pose with theta = k dtheta moved by whole turns to be nearest to `theta_ref`.
Pose cell_pose(const BarGrid& g, const CellRef& c, double theta_ref);

// Everything the bar search returns.
struct BarPath {
  std::vector<Pose> poses;      // exact start, cells..., exact goal (theta unwrapped)
  std::vector<GraspSet> sets;   // their grasp sets, computed as the search did
  std::vector<TypeMask> joins;  // types continuing start -> first cell and last cell -> goal
  long expanded = 0;
  long accepted = 0;
};

enum class SearchEnd { Found, Exhausted, Bounded, Stopped };

// What the search reads; it polls `phase` at fractions from fraction_from to fraction_to.
struct BarSearch {
  const Scene& scene;
  const Planner1Settings& settings;
  const BarGrid& grid;
  const BarPotential& potential;
  const ArmsModel& arms;
  const Validity& validity;
  detail::PhaseTimer& phase;
  double fraction_from = 0.0;
  double fraction_to = 1.0;
};

// The paper's bar search: best first on U from the cells joined to the start, a free neighbour
// accepted only when a type associated with the current cell continues to it; accepted cells
// take all their types (or, without regrasps, only those continuing), and the search stops at a
// cell joined to the goal.
SearchEnd search_bar_path(const BarSearch& s, BarPath& out);

}  // namespace dualarm::planner1
