// The bar search's tables of cells: the types accepted per cell, kept as the table grows, and the
// grasp sets computed only on a miss.

#include "planner1_cell_tables.h"

#include <catch2/catch.hpp>

#include <cstdint>

namespace dualarm::planner1 {
namespace {

TEST_CASE("the cell table merges the types of a cell and keeps every cell as it grows",
          "[planner1]") {
  PlanContext context(1, 60.0);
  detail::PhaseTimer phase(context, "bar search");
  CellTypes table(phase);
  CHECK(table.get(7) == 0);
  table.add(7, 0b0001);
  table.add(7, 0b0100);
  CHECK(table.get(7) == 0b0101);
  for (std::int64_t cell = 100; cell < 20'100; ++cell) {
    table.add(cell, static_cast<TypeMask>(1u << (cell % 8)));
  }
  CHECK(table.size() == 20'001);
  CHECK(table.get(7) == 0b0101);
  CHECK(table.get(20'099) == static_cast<TypeMask>(1u << (20'099 % 8)));
  CHECK(table.get(50) == 0);
}

TEST_CASE("the grasp cache computes a cell's set on a miss only", "[planner1]") {
  GraspCache cache;
  int computed = 0;
  auto compute = [&](GraspSet& set) {
    ++computed;
    set.reach = 0b11;
  };
  CHECK(cache.get(42, compute).reach == 0b11);
  CHECK(cache.get(42, compute).reach == 0b11);
  CHECK(computed == 1);
  GraspSet known;
  known.grasp.fill(Vec2::Zero());
  for (auto& arm : known.elbow) {
    for (auto& point : arm) point.fill(Vec2::Zero());
  }
  known.reach = 0b1000;
  cache.put(43, known);
  CHECK(cache.get(43, compute).reach == 0b1000);
  CHECK(computed == 1);
}

}  // namespace
}  // namespace dualarm::planner1
