#pragma once
// Planner 3's search over the closed chain's grid: the data one search run owns (its path, the
// transits on it, what it has learnt, its counters) and the RPP loop over it (the paper's,
// background 2.6). Its parts: planner3_descent (down motions and walks), planner3_escapes (the
// transits at a minimum), planner3_connect (the start's grasp and the goal's release). Internal
// to the core.

#include "dualarm/chain3.h"
#include "dualarm/closed_chain.h"
#include "dualarm/plan_context.h"
#include "dualarm/random.h"
#include "dualarm/validity.h"
#include "planner3_memo.h"
#include "planner3_problem.h"
#include "planner3_stats.h"
#include "planner3_transit.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace dualarm::planner3 {

// A configuration of the search's path and how it was reached from the one before it.
struct Step {
  Chain3Coords coords;
  Config exact;  // a grid point's configuration, or the end of a transit
  Config drawn;  // exact drawn back: its form as a transfer waypoint
  double u = 0.0;
  int transit = -1;      // the transit (index into Route::transits) that led here, or -1: a step
  bool on_grid = false;  // exact is the grid point's own configuration (a step of the grid)
  // a step of a walk taken before its motion was tested (see walk): `from_index` is its place
  // among the adjacent points of the step before it
  bool unchecked = false;
  std::size_t from_index = 0;
};

// Collisions met by a down motion: what chooses the kind of transit at its minimum.
struct Hits {
  long inter_arm = 0;
  long reach = 0;                         // bar moves refused at the minimum for reach or stops
  std::array<long, 2> obstacle{0, 0};     // per arm
  std::array<std::vector<int>, 2> which;  // per arm, the obstacles it hit (distinct, in order)

  void add(const CollisionResult& r);
};

// What the search found: from the scene's start to its goal.
struct Route {
  std::vector<Step> path;
  std::vector<TransitPath> transits;
  TransitPath start_transit;  // from the scene's start to path[0] (empty when it holds the bar)
  TransitPath goal_transit;   // from the goal pose to the scene's goal
  Config goal_pose_config;    // the configuration at the exact goal pose the transfer ends on
};

// What one search run owns besides the problem.
struct SearchState {
  SearchState(const Problem& p, PlanContext& run_context)
      : context(run_context), rng(derive_seed(run_context.seed(), 3)), memo(p.grid) {}

  PlanContext& context;
  Random rng;
  GridMemo memo;
  DirectMemo direct_memo;
  SearchStats stats;
  std::string why_not;   // the last reason the search gave up on something, for the message
  double u_start = 0.0;  // the potential where the search began, the scale of its progress
  Route route;
};

bool stopped(const SearchState& s);

// The fraction of the potential's descent so far, reported to the context (at most 0.9).
double progress(const SearchState& s);

// A transit's run within the search, reporting its current progress.
TransitRun transit_run(const Problem& p, SearchState& s);

// The closed chain's motions of one pairing, every waypoint solved exactly
// (ChainHalfway::BarLed).
ClosedChain motion(const Problem& p, std::array<int, 2> pairing);

// Grid point `c` at configuration `config`, with its drawn-back form and potential.
Step make_step(const Problem& p, const Chain3Coords& c, const Config& config);

// The grid point's configuration, unwrapped near `from`; false when not reachable.
bool grid_config(const Problem& p, const Chain3Coords& c, const Config& from, Config& out);

// Whether a transfer can begin at `s` exactly: its first motion, to s drawn back, is free.
bool leaves_exactly(const Problem& p, const Step& s);

// RPP over the closed chain's grid from route.path (begun by begin_route): true when the path's
// last point is the goal pose and finish_route has joined the goal.
bool run_search(const Problem& p, SearchState& s);

}  // namespace dualarm::planner3
