#pragma once
// What every part of a Planner 3 search reads: the scene, the settings, the closed chain's grid,
// the potentials and the validity seam, constant during the search. Internal to the core.

#include "dualarm/chain3.h"
#include "dualarm/plan.h"
#include "dualarm/planner3.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"
#include "planner3_potential.h"

#include <array>
#include <vector>

namespace dualarm::planner3 {

struct Problem {
  const Scene& scene;
  const Planner3Settings& settings;
  const Chain3Grid& grid;
  const BarPotential& potential;
  const Validity& validity;
};

// A transit found by the search: its kind, the arm of a one-arm transit, the pairing held after.
struct TransitPath {
  SegmentKind kind = SegmentKind::TwoArmTransit;
  int arm = -1;
  std::array<int, 2> pairing{0, 1};
  std::vector<Config> waypoints;
};

// The sum of the joints' distances between a and b, rad.
double joint_travel(const Config& a, const Config& b);

}  // namespace dualarm::planner3
