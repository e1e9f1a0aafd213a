// The cells Planner 1's bar search joins to an exact pose: the corners of its grid box, nearest
// first, theta wrapping and the walls clamping.

#include "planner1_bar_search.h"

#include <catch2/catch.hpp>

#include <vector>

namespace dualarm::planner1 {
namespace {

BarGrid small_grid() {
  BarGrid g;
  g.spec.nx = 10;
  g.spec.ny = 10;
  g.spec.ntheta = 12;
  g.dx = 0.1;
  g.dy = 0.1;
  g.dtheta = kTwoPi / 12;
  return g;
}

TEST_CASE("the cells around a pose are its grid box's corners, nearest first", "[planner1]") {
  const BarGrid g = small_grid();
  const std::vector<CellRef> cells = surrounding_cells(g, Pose{0.35, 0.45, 0.0});
  REQUIRE(cells.size() == 8);
  CHECK(cells.front().i == 3);
  CHECK(cells.front().j == 4);
  CHECK(cells.front().k == 0);
}

TEST_CASE("the cells around a pose wrap in theta and stop at the walls", "[planner1]") {
  const BarGrid g = small_grid();
  // just below a full turn: the nearest orientation is cell 0, the next cell 11
  const std::vector<CellRef> turn = surrounding_cells(g, Pose{0.35, 0.45, -0.01});
  REQUIRE(turn.size() == 8);
  CHECK(turn.front().k == 0);
  for (const CellRef& c : turn) CHECK((c.k == 0 || c.k == 11));
  // at the workspace's corner the box's cells outside the grid fold onto the wall's
  const std::vector<CellRef> corner = surrounding_cells(g, Pose{0.0, 0.0, 0.0});
  CHECK(corner.size() == 2);
  const Pose p = cell_pose(g, CellRef{0, 0, 11}, 0.0);
  CHECK(p.theta == Approx(-g.dtheta));
}

}  // namespace
}  // namespace dualarm::planner1
