// Planner 1's stats write what their phases counted, under their names, and nothing else.

#include "planner1_stats.h"

#include <catch2/catch.hpp>

namespace dualarm::planner1 {
namespace {

TEST_CASE("planner 1's stats write only the counts their phases set", "[planner1]") {
  Stats stats;
  stats.cells_expanded = 12.0;
  Plan plan;
  stats.write(plan);
  CHECK(plan.stats.at("cells_expanded") == 12.0);
  CHECK(plan.stats.count("bar_path_cells") == 0);
  stats.bar_path_cells = 3.0;
  stats.transit_expansions = 40.0;
  stats.grasp_placements = 1.0;
  stats.write(plan);
  CHECK(plan.stats.at("bar_path_cells") == 3.0);
  CHECK(plan.stats.at("transit_expansions") == 40.0);
  CHECK(plan.stats.at("grasp_placements") == 1.0);
  CHECK(plan.stats.size() == 4);
}

}  // namespace
}  // namespace dualarm::planner1
