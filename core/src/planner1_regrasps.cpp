#include "planner1_regrasps.h"

#include <algorithm>
#include <array>
#include <cstddef>

namespace dualarm::planner1 {

std::vector<Run> runs_to_ends(const std::vector<TypeMask>& continues) {
  const int steps = static_cast<int>(continues.size());
  // reach[i][t]: how many steps from pose i type t continues
  std::vector<std::array<int, kTypes>> reach(static_cast<std::size_t>(steps) + 1);
  reach[static_cast<std::size_t>(steps)].fill(0);
  for (int i = steps - 1; i >= 0; --i) {
    for (int t = 0; t < kTypes; ++t) {
      const std::size_t ii = static_cast<std::size_t>(i);
      const std::size_t ti = static_cast<std::size_t>(t);
      reach[ii][ti] = has_type(continues[ii], t) ? 1 + reach[ii + 1][ti] : 0;
    }
  }
  std::vector<Run> runs;
  int at = 0;
  while (at < steps) {
    int best = -1;
    int best_len = 0;
    for (int t = 0; t < kTypes; ++t) {
      const int len = reach[static_cast<std::size_t>(at)][static_cast<std::size_t>(t)];
      if (len > best_len) {
        best = t;
        best_len = len;
      }
    }
    if (best < 0) return {};  // a step no type continues: not a path of the search
    runs.push_back({best, at, at + best_len});
    at += best_len;
  }
  return runs;
}

std::vector<Run> runs_with_room(const ArmsModel& m, const std::vector<TypeMask>& continues,
                                const std::vector<GraspSet>& sets,
                                const std::vector<Switch>& forbidden) {
  const std::size_t steps = continues.size();
  auto allowed = [&](int pose, int from, int to) {
    return std::find(forbidden.begin(), forbidden.end(), Switch{pose, from, to}) == forbidden.end();
  };
  struct Cost {
    int regrasps = 0;
    double narrowness = 0.0;  // summed over the regrasps
    int previous = -1;        // the type on the step before, -1 for the first step
    bool reached = false;
  };
  auto better = [](const Cost& a, const Cost& b) {
    if (!b.reached) return a.reached;
    if (!a.reached) return false;
    if (a.regrasps != b.regrasps) return a.regrasps < b.regrasps;
    return a.narrowness < b.narrowness;
  };
  // best[i][t]: steps 0..i, with step i held by type t
  std::vector<std::array<Cost, kTypes>> best(steps);
  for (int t = 0; t < kTypes; ++t) {
    if (has_type(continues[0], t) && allowed(0, -1, t)) {
      best[0][static_cast<std::size_t>(t)] = {0, 0.0, -1, true};
    }
  }
  for (std::size_t i = 1; i < steps; ++i) {
    const GraspSet& at = sets[i];  // the pose between steps i-1 and i
    for (int t = 0; t < kTypes; ++t) {
      if (!has_type(continues[i], t)) continue;
      const std::size_t ti = static_cast<std::size_t>(t);
      Cost& cell = best[i][ti];
      // keeping the type first, so that a tie keeps it; then the others in type order
      if (best[i - 1][ti].reached)
        cell = {best[i - 1][ti].regrasps, best[i - 1][ti].narrowness, t, true};
      for (int u = 0; u < kTypes; ++u) {
        const std::size_t ui = static_cast<std::size_t>(u);
        if (u == t || !best[i - 1][ui].reached || !allowed(static_cast<int>(i), u, t)) continue;
        const double room = std::max(std::min(at.clearance[ti], at.clearance[ui]), 1e-3);
        const double cost = (1.0 + types_apart(m, at, u, t)) / room;
        const Cost c{best[i - 1][ui].regrasps + 1, best[i - 1][ui].narrowness + cost, u, true};
        if (better(c, cell)) cell = c;
      }
    }
  }
  int type = -1;
  for (int t = 0; t < kTypes; ++t) {
    const Cost& c = best[steps - 1][static_cast<std::size_t>(t)];
    if (!allowed(static_cast<int>(steps), t, -1)) continue;
    if (c.reached && (type < 0 || better(c, best[steps - 1][static_cast<std::size_t>(type)]))) {
      type = t;
    }
  }
  if (type < 0) return {};
  // back from the last step, one run per stretch of one type
  std::vector<Run> runs;
  int end = static_cast<int>(steps);
  for (int i = static_cast<int>(steps) - 1; i >= 0; --i) {
    const int previous = best[static_cast<std::size_t>(i)][static_cast<std::size_t>(type)].previous;
    if (previous != type) {
      runs.push_back({type, i, end});
      end = i;
      type = previous;
    }
  }
  std::reverse(runs.begin(), runs.end());
  return runs;
}

}  // namespace dualarm::planner1
