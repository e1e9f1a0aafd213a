#pragma once
/// Transits: the arms move from one configuration to another with the bar fixed. One door,
/// plan_transit, behind which strategies answer the same TransitProblem in turn until one finds a
/// path: the straight motion, straight shortcuts, and the paper's best-first search on a grid over
/// the moving arms' joint space (the 4-D C1 x C2 of the paper for two 2-link arms) with exact
/// off-grid ends. Another strategy (a potential-guided search, a sampling-based planner) is one
/// more TransitStrategy behind the same door.

#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/settings_field.h"
#include "dualarm/validity.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace dualarm {

// The plan options of transits, which every planner holds, one row each: X(type, name, default,
// row, label, doc) (settings_field.h), in two lists for the options table's order. step_rad is
// the grid increment of every joint (paper: 3 degrees). shortcuts tries, before the grid, straight
// motions with joints either way round and the arms together or in turn (the paper: the grid
// search alone; these cost a few motion checks and often suffice).
#define DUALARM_TRANSIT_STEP_OPTION(X)                                                 \
  X(double, step_rad, 3.0 * kPi / 180.0,                                               \
    (number(Sign::Any, 0.5, 30.0).in_degrees("transit_step_deg")), "transit step (°)", \
    "the increment of the arms' joint grid of transits")
#define DUALARM_TRANSIT_SHORTCUTS_OPTION(X)                                                       \
  X(bool, shortcuts, true, (kind(Kind::Boolean).keyed("transit_shortcuts")), "transit shortcuts", \
    "straight motions of the arms tried before a transit's search")

struct TransitOptions {
  DUALARM_TRANSIT_STEP_OPTION(DUALARM_SETTINGS_FIELD)
  DUALARM_TRANSIT_SHORTCUTS_OPTION(DUALARM_SETTINGS_FIELD)
};

struct TransitSettings : TransitOptions {
  std::array<bool, 2> moving{true, true};  // which arms move (a one-arm transit moves one)
  long max_expansions = 2'000'000;         // search bound (work done, not time, for determinism)
};

/// The settings of a transit with `options`, both arms moving, bounded by `max_expansions`.
TransitSettings transit_settings(const TransitOptions& options, long max_expansions);

/// The waypoints begin with `from` exactly and end with the configuration reached: `to` on every
/// limited joint and on the arm that does not move, and `to` plus whole turns on the joints
/// without stop, where the path takes the way round it found. A caller continues from that last
/// waypoint (plan segments join exactly), not from `to`.
struct TransitResult {
  bool found = false;
  std::vector<Config> waypoints;  // straight motions between them are free; bar pose fixed
  long expanded = 0;              // grid nodes expanded
};

/// One joint a transit moves: its stops and its two ends.
struct TransitJoint {
  std::size_t arm = 0;
  std::size_t index = 0;  // of the joint in its arm
  bool limited = false;
  double lo = 0.0;    // rad
  double hi = 0.0;    // rad
  double from = 0.0;  // rad
  double to = 0.0;    // rad, the target as given
};

/// The question every strategy answers: move the arms settings.moving names from `from` to `to`
/// (same bar pose, and the same values on an arm that does not move), `validity` deciding every
/// configuration and motion. Both ends are free when a strategy is asked.
struct TransitProblem {
  const Validity& validity;
  const Config& from;
  const Config& to;
  const TransitSettings& settings;
  std::vector<TransitJoint> joints;  // the moving joints, arm 0's first, each arm's in order
};

TransitProblem transit_problem(const Validity& validity, const Config& from, const Config& to,
                               const TransitSettings& settings);

/// `to` with each moving joint without stop moved by whole turns to the equivalent nearest its
/// value in `near`, so that the straight motion near -> result takes the short way round.
Config transit_goal_near(const TransitProblem& problem, const Config& near);

/// A way of answering a TransitProblem: true when it found a path, with result.waypoints as
/// TransitResult says; it adds the grid nodes it expanded to result.expanded either way. One that
/// polls the context and is stopped returns false.
using TransitStrategy = std::function<bool(const TransitProblem&, PlanContext&, TransitResult&)>;

/// The straight motion, the short way round on the joints without stop.
bool straight_transit(const TransitProblem& problem, PlanContext& context, TransitResult& result);

/// With settings.shortcuts: straight motions with the wrapping joints either way round, both arms
/// together or one after the other (at most 3 x 2^4 motions, far cheaper than a grid search).
bool shortcut_transit(const TransitProblem& problem, PlanContext& context, TransitResult& result);

/// The paper's grid search: best-first from `from` + n * step_rad of the moving joints, by the sum
/// of the joints' distances to `to`, ties to the earlier node; a node is tested (free, and a free
/// motion from an expanded neighbour) when it is first popped, and the goal is joined from a node
/// within one step of it. Collinear grid steps are merged where the merged motion is free too.
/// Joints without stop wrap, so the path may take either way round; limited joints stay within
/// their limits. Polls `context` every expansion; false when it stops the search, when
/// max_expansions are spent and when no path exists on the grid. It asks straight_transit's
/// question only at nodes other than `from`: run it after straight_transit.
bool grid_transit(const TransitProblem& problem, PlanContext& context, TransitResult& result);

/// The sampling strategy's bounds. The paper is silent; RRT-Connect's usual choices.
struct RrtSettings {
  long max_samples = 20'000;    // samples drawn before it gives up: work, not time
  double range_fraction = 0.2;  // the longest extension, of the joint space's extent (OMPL's 0.2)
  int shortcut_trials = 100;    // random partial shortcuts of the path found
};

/// Bidirectional RRT (RRT-Connect, Kuffner and LaValle) in the moving joints' space: a tree from
/// each end, each extension a straight motion of at most the range that Validity proves free,
/// joints with stops sampled within them and joints without stop wrapping (the path may take
/// either way round). Each sample extends one tree towards it, then the other tree towards the
/// new node until it is reached or blocked; the trees swap roles every sample. The path found is
/// shortened greedily (from each waypoint, the farthest later one its straight motion reaches),
/// then by random partial shortcuts (two points on two of its motions joined straight when that
/// is shorter in joint travel).
/// The same problem, settings and seed give the same path on every platform. Polls `context` at
/// every sample; false when the samples are spent, the context stops it or an end is not free.
bool rrt_transit(const TransitProblem& problem, const RrtSettings& settings, std::uint64_t seed,
                 PlanContext& context, TransitResult& result);
/// rrt_transit as a strategy behind the door, drawing from `seed` at every question.
TransitStrategy rrt_strategy(std::uint64_t seed, const RrtSettings& settings = {});

/// Searches a collision-free motion of the arms from `from` to `to` with the paper's strategies in
/// turn: straight_transit, shortcut_transit (with settings.shortcuts), grid_transit. found =
/// false when none finds a path, when the context stops the search (its stop_status says why), and
/// at once (0 expanded) when `from` or `to` is not free.
TransitResult plan_transit(const Validity& validity, const Config& from, const Config& to,
                           const TransitSettings& settings, PlanContext& context);

/// The same door with other strategies, asked in turn until one finds a path.
TransitResult plan_transit(const Validity& validity, const Config& from, const Config& to,
                           const TransitSettings& settings,
                           std::span<const TransitStrategy> strategies, PlanContext& context);

}  // namespace dualarm
