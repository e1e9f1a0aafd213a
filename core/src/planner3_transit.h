#pragma once
// Planner 3's arm transits: randomized potential field planning (RPP) in the moving arms' joint
// grid, drawn by the aim's wavefronts, and the cheaper searches tried before it (straight motions
// and short grid searches through the transit door). Internal to the core.

#include "dualarm/plan_context.h"
#include "dualarm/random.h"
#include "dualarm/scene.h"
#include "dualarm/transit.h"
#include "planner3_aims.h"
#include "planner3_problem.h"

#include <array>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace dualarm::planner3 {

// Expansions of the grid search that joins a transit's end to its goal configuration.
constexpr long kJoinExpansions = 3'000;

// What a transit runs with besides the problem: the run's context and random generator, and the
// fraction of progress it reports while it runs.
struct TransitRun {
  const Problem& p;
  PlanContext& context;
  Random& rng;
  double progress = 0.0;

  bool stopped() const { return context.stop_status() != PlanStatus::Solved; }
};

// RPP of a transit in the moving arms' joint grid (one or two arms, 3 joints each): down motions
// along the effectors' wavefronts, random walks at their minima; once arrived, the end joined to
// a goal configuration (the one nearest, else those the scan found, nearest first). The waypoints
// begin with `from`. Motions refused because the other arm is in the way are counted into
// `other_arm_hits`.
bool plan_transit_rpp(TransitRun& run, const TransitAim& aim, const Config& from,
                      std::vector<Config>& out, long& other_arm_hits);

// RPP towards one configuration (the scene's start or goal transit): arrived means joined.
bool plan_transit_rpp_to(TransitRun& run, TransitAim& aim, const Config& from, const Config& to,
                         std::vector<Config>& out, long& other_arm_hits);

// plan_transit_rpp_to as a strategy of the transit door: from the problem's `from` to its `to`
// with both arms moving, drawn by the wavefronts of `aim` (towards the effectors at `to`); asked
// after the paper's strategies, for the transit to the scene's goal.
TransitStrategy rpp_strategy(const Problem& p, Random& rng, double progress, TransitAim& aim);

// With transit_shortcuts, a transit from `from` to one of the goals of `aim` (both arms moving)
// made of two one-arm transits, each a grid search over its arm's 3 joints: one arm goes to the
// goal's joints, then the other, or the other way round, to the nearest goals first. Far
// cheaper than a search over the 6 joints together, and enough for the start's grasp, where the
// arms begin apart (the paper plans every transit by RPP).
bool in_turn(TransitRun& run, const TransitAim& aim, const Config& from, std::vector<Config>& out);

// With transit_shortcuts, the straight motions (and a short grid search) of plan_transit from
// `from` to the goals of `aim` nearest it, before any RPP: they cost a few motion checks and
// often suffice (the paper plans every transit by RPP).
bool direct(TransitRun& run, const TransitAim& aim, const Config& from, std::vector<Config>& out);

// direct()'s answers from the search's minima (empty: none found), bounded: forgotten all at
// once when full.
class DirectMemo {
 public:
  const std::vector<Config>* find(const std::string& key) const {
    const auto it = answers_.find(key);
    return it == answers_.end() ? nullptr : &it->second;
  }
  void keep(std::string key, std::vector<Config> answer) {
    if (answers_.size() >= kSize) answers_.clear();
    answers_.emplace(std::move(key), std::move(answer));
  }

 private:
  static constexpr std::size_t kSize = 256;
  std::unordered_map<std::string, std::vector<Config>> answers_;
};

// direct() from a minimum `m` towards the goals of a transit's `aim`, which are a function of m
// and of `which` (-1 for a swap, else the moving arm and the obstacle of a one-arm transit):
// the search comes back to the same minima many times, so the answer is kept in `memo`.
bool direct_from(TransitRun& run, DirectMemo& memo, const Config& m, int which,
                 const TransitAim& aim, std::vector<Config>& out);

}  // namespace dualarm::planner3
