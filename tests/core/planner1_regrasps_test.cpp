// Where Planner 1 regrasps: the paper's longest runs, and the roomiest places for the same number
// of regrasps, with the switches found impossible left out.

#include "planner1_regrasps.h"

#include <catch2/catch.hpp>

#include <vector>

namespace dualarm::planner1 {
namespace {

// A set whose types all have the same elbow and grasp points, so they are no distance apart.
GraspSet flat_set() {
  GraspSet set;
  set.grasp.fill(Vec2::Zero());
  for (auto& arm : set.elbow) {
    for (auto& point : arm) point.fill(Vec2::Zero());
  }
  return set;
}

bool same_runs(const std::vector<Run>& a, const std::vector<Run>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].type != b[i].type || a[i].from != b[i].from || a[i].to != b[i].to) return false;
  }
  return true;
}

TEST_CASE("the paper's runs take the type that continues farthest, then again from its end",
          "[planner1]") {
  CHECK(same_runs(runs_to_ends({0b11, 0b11, 0b10, 0b10}), {{1, 0, 4}}));
  CHECK(same_runs(runs_to_ends({0b01, 0b01, 0b10}), {{0, 0, 2}, {1, 2, 3}}));
  CHECK(runs_to_ends({0b01, 0b00, 0b01}).empty());
}

TEST_CASE("the roomiest runs regrasp where the arms have room, and elsewhere when forbidden",
          "[planner1]") {
  ArmsModel m;
  m.l1 = {1.0, 1.0};
  m.l2 = {1.0, 1.0};
  // types 0 and 1: type 0 on step 0, either on step 1, type 1 on step 2
  const std::vector<TypeMask> continues{0b01, 0b11, 0b10};
  std::vector<GraspSet> sets(4, flat_set());
  sets[1].clearance[0] = sets[1].clearance[1] = 0.01;  // m, narrow
  sets[2].clearance[0] = sets[2].clearance[1] = 0.5;   // m, roomy
  CHECK(same_runs(runs_with_room(m, continues, sets, {}), {{0, 0, 2}, {1, 2, 3}}));
  CHECK(same_runs(runs_with_room(m, continues, sets, {Switch{2, 0, 1}}), {{0, 0, 1}, {1, 1, 3}}));
  CHECK(runs_with_room(m, continues, sets, {Switch{2, 0, 1}, Switch{1, 0, 1}}).empty());
}

}  // namespace
}  // namespace dualarm::planner1
