#pragma once
// What every part of a Planner 3 search reads: the scene, the settings, the closed chain's grid,
// the potentials and the validity seam, constant during the search. Internal to the core.

#include "dualarm/chain3.h"
#include "dualarm/kinematics.h"
#include "dualarm/plan.h"
#include "dualarm/planner3.h"
#include "dualarm/scene.h"
#include "dualarm/transit.h"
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

// A transit on Planner 3's joint grid bounded by `max_expansions`, trying straight motions first
// whatever the transit options say: the joins and the transit to the scene's goal always do.
inline TransitSettings join_settings(const Planner3Settings& s, long max_expansions) {
  return transit_settings({s.transit.step_rad, true}, max_expansions);
}

}  // namespace dualarm::planner3
