#pragma once
// Planner 3's smoothing (paper: all subpaths, after the search): random shortcuts of each
// transit and transfer, and the plan's segments built from the smoothed route. Internal to the
// core.

#include "dualarm/closed_chain.h"
#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/random.h"
#include "dualarm/validity.h"
#include "planner3_search.h"
#include "planner3_stats.h"

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace dualarm::planner3 {

// The shortcuts (i, j) refused since the path last changed. A shortcut's test depends only on its
// two ends, so a pair drawn again is refused without testing it again: the same plan, without
// testing, say, a three-point path's one shortcut once per trial.
class RefusedShortcuts {
 public:
  bool has(std::size_t i, std::size_t j) const {
    return std::find(pairs_.begin(), pairs_.end(), std::pair{i, j}) != pairs_.end();
  }
  void add(std::size_t i, std::size_t j) { pairs_.emplace_back(i, j); }
  void clear() { pairs_.clear(); }

 private:
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
};

// Random shortcuts of a path: `free(i, j)` replaces the points between i and j by the shortcut
// when it is possible.
// A stop of the context ends the trials early (the caller asks the context afterwards).
template <typename Free>
void smooth_path(std::vector<Config>& w, int trials, Random& rng, PlanContext& context,
                 const Free& free) {
  RefusedShortcuts refused;
  for (int t = 0; t < trials && w.size() > 2; ++t) {
    if (!context.keep_going(0.92, "smoothing")) return;
    const auto i = static_cast<std::size_t>(rng.below(w.size() - 2));
    const auto j = i + 2 + static_cast<std::size_t>(rng.below(w.size() - i - 2));
    if (refused.has(i, j)) continue;
    if (!free(i, j)) {
      refused.add(i, j);
      continue;
    }
    w.erase(w.begin() + static_cast<std::ptrdiff_t>(i) + 1,
            w.begin() + static_cast<std::ptrdiff_t>(j));
    refused.clear();
  }
}

// Random shortcuts of a transit: a straight motion between two of its waypoints replaces those
// between when free.
void smooth_transit(const Validity& validity, std::vector<Config>& w, int trials, Random& rng,
                    PlanContext& context);

// Random shortcuts of a transfer's points (exact configurations of one pairing): the closed
// chain's motion between two of them replaces the points between when it is possible.
void smooth_transfer(const ClosedChain& m, std::vector<Config>& pts, int trials, Random& rng,
                     PlanContext& context);

// The transfer's waypoints through `pts` (exact, one pairing): exact at both ends, drawn back
// between, densified by the closed chain.
bool transfer_waypoints(const ClosedChain& m, const std::vector<Config>& pts,
                        std::vector<Config>& out);

// The plan's segments from the route, each subpath smoothed (the settings' trials each, the
// context's seed's own generator): false when a smoothed transfer could not be rebuilt. The caller
// asks the context whether it stopped the smoothing.
bool smoothed_segments(const Problem& p, Route& route, PlanContext& context, Plan& plan,
                       SmoothingStats& stats);

}  // namespace dualarm::planner3
