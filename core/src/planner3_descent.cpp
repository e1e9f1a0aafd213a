#include "planner3_descent.h"

#include "search.h"

#include <algorithm>
#include <utility>

namespace dualarm::planner3 {
namespace {

// The first collision of a grid point's configuration `c`, kept in `known` (when not null)
// with whether `c` is within the joints' limits.
CollisionResult collision_of(const Problem& p, const Config& c, GridMemo::Point* known) {
  const CollisionResult r = p.validity.first_collision(c);
  if (known != nullptr) {
    known->collision_known = true;
    known->collision = r;
    known->within_limits = within_joint_limits(p.scene, c);
  }
  return r;
}

// Whether the transfer step from `at` to its k-th adjacent point, whose configuration is `to`,
// is free: the memo's verdict when `at` is a grid point's own configuration, else tested (and
// kept when it is).
bool step_is_free(const Problem& p, SearchState& s, const Step& at, std::size_t k, const Config& to,
                  std::vector<Config>& scratch) {
  signed char* known = at.on_grid ? s.memo.step(at.coords, k) : nullptr;
  if (known != nullptr && *known >= 0) return *known == 1;
  const bool free = motion(p, at.coords.pairing).step_free(at.drawn, to, scratch);
  if (known != nullptr) *known = free ? 1 : 0;
  return free;
}

// The step to `to`, the k-th adjacent point of the step before it, at its configuration `c`.
Step grid_step(const Problem& p, const Chain3Coords& to, std::size_t k, const Config& c) {
  Step st = make_step(p, to, c);
  st.on_grid = true;
  st.from_index = k;
  return st;
}

// The adjacent points of `c`: the memo's, else computed into `own`.
const std::vector<Chain3Coords>& neighbours(const Problem& p, SearchState& s, const Chain3Coords& c,
                                            std::vector<Chain3Coords>& own) {
  if (const std::vector<Chain3Coords>* known = s.memo.neighbours(p.scene, p.grid, c)) {
    return *known;
  }
  chain3_neighbours(p.scene, p.grid, c, own);
  return own;
}

// The transfer step from branch.back() to its k-th adjacent point `to`, whose configuration `c`
// is free: appended when the motion is.
bool take_step(const Problem& p, SearchState& s, std::vector<Step>& branch, const Chain3Coords& to,
               std::size_t k, const Config& c, std::vector<Config>& scratch) {
  if (!step_is_free(p, s, branch.back(), k, c, scratch)) return false;
  branch.push_back(grid_step(p, to, k, c));
  return true;
}

// The bar moves from `at` (its last links' angles and elbows kept) that would lower the bar's
// potential but that an arm cannot follow, out of reach or past a joint stop.
void count_reach(const Problem& p, const Step& at, Hits& hits) {
  const double u = bar_potential_at(p.scene, p.grid, p.potential, at.coords);
  Chain3Joints j;
  for (int axis = 0; axis < 3; ++axis) {
    for (const int d : {-1, 1}) {
      Chain3Coords n = at.coords;
      if (axis == 0) n.ix += d;
      if (axis == 1) n.iy += d;
      if (axis == 2) n.itheta = detail::wrapped_index(n.itheta + d, p.grid.n);
      if (!chain3_in_grid(p.grid, n) || !(bar_potential_at(p.scene, p.grid, p.potential, n) < u)) {
        continue;
      }
      if (!chain3_joints(p.scene, p.grid, n, j)) ++hits.reach;
    }
  }
}

// Scratch of a down motion, kept over its steps.
struct DescentScratch {
  std::vector<Chain3Coords> own;
  std::vector<std::pair<double, std::size_t>> order;
  std::vector<Config> scratch;
  std::vector<Config> configs;
  std::vector<char> solved;
};

// The adjacent points of `at` lower than it, with their potentials, into d.order (lowest first);
// d.configs[k] holds the configurations solved on the way (d.solved[k]).
void lower_neighbours(const Problem& p, SearchState& s, const Step& at,
                      const std::vector<Chain3Coords>& next, DescentScratch& d) {
  d.order.clear();
  d.configs.resize(next.size());
  d.solved.assign(next.size(), 0);
  for (std::size_t k = 0; k < next.size(); ++k) {
    GridMemo::Point* known = s.memo.point(next[k]);
    if (known != nullptr && known->potential_known) {
      if (known->u < at.u) d.order.emplace_back(known->u, k);
      continue;
    }
    if (!grid_config(p, next[k], at.exact, d.configs[k])) continue;
    d.solved[k] = 1;
    const double u = potential_at(p.scene, p.settings, p.grid, p.potential, next[k], d.configs[k]);
    if (known != nullptr) {
      known->potential_known = true;
      known->u = u;
    }
    if (u < at.u) d.order.emplace_back(u, k);
  }
  std::stable_sort(d.order.begin(), d.order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
}

// One step of a down motion: to the lowest of d.order whose point is free (and, unless lazy,
// whose motion is); false when there is none.
bool step_down(const Problem& p, SearchState& s, std::vector<Step>& branch,
               const std::vector<Chain3Coords>& next, Hits& hits, bool lazy, DescentScratch& d) {
  const Step& at = branch.back();
  for (const auto& [u, k] : d.order) {
    GridMemo::Point* known = s.memo.point(next[k]);
    if (known != nullptr && known->collision_known && !known->collision.free) {
      hits.add(known->collision);
      continue;
    }
    Config& c = d.configs[k];
    if (d.solved[k] == 0 && !grid_config(p, next[k], at.exact, c)) continue;
    if (known == nullptr || !known->collision_known) {
      const CollisionResult r = collision_of(p, c, known);
      if (!r.free) {
        hits.add(r);
        continue;
      }
    }
    if (lazy && at.on_grid) {
      // the memo's verdict when known; else the motion is left untested (see walk)
      const signed char* verdict = s.memo.step(at.coords, k);
      if (verdict != nullptr && *verdict == 0) continue;
      Step st = grid_step(p, next[k], k, c);
      st.unchecked = verdict == nullptr || *verdict < 0;
      branch.push_back(std::move(st));
    } else if (!take_step(p, s, branch, next[k], k, c, d.scratch)) {
      continue;
    }
    ++s.stats.down_steps;
    return true;
  }
  return false;
}

}  // namespace

void descend(const Problem& p, SearchState& s, std::vector<Step>& branch, Hits& hits, bool lazy) {
  DescentScratch d;
  for (;;) {
    if (!s.context.keep_going(progress(s), "transfer search")) return;
    s.memo.bound();
    const std::vector<Chain3Coords>& next = neighbours(p, s, branch.back().coords, d.own);
    lower_neighbours(p, s, branch.back(), next, d);
    if (!step_down(p, s, branch, next, hits, lazy, d)) {
      count_reach(p, branch.back(), hits);
      return;
    }
  }
}

std::size_t first_blocked(const Problem& p, SearchState& s, std::vector<Step>& branch) {
  std::vector<Config> scratch;
  for (std::size_t i = 1; i < branch.size(); ++i) {
    Step& st = branch[i];
    if (!st.unchecked) continue;
    if (!step_is_free(p, s, branch[i - 1], st.from_index, st.exact, scratch)) return i;
    st.unchecked = false;
  }
  return branch.size();
}

void walk(const Problem& p, SearchState& s, std::vector<Step>& branch, int steps, bool lazy) {
  ++s.stats.random_walks;
  std::vector<Chain3Coords> own;
  std::vector<Config> scratch;
  for (int t = 0; t < steps; ++t) {
    if (!s.context.keep_going(progress(s), "transfer search")) return;
    s.memo.bound();
    const Step& at = branch.back();
    const std::vector<Chain3Coords>& next = neighbours(p, s, at.coords, own);
    if (next.empty()) return;
    const auto k = static_cast<std::size_t>(s.rng.below(next.size()));
    GridMemo::Point* known = s.memo.point(next[k]);
    if (known != nullptr && known->collision_known &&
        !(known->collision.free && known->within_limits)) {
      continue;
    }
    Config c;
    if (!grid_config(p, next[k], at.exact, c)) continue;
    if (known == nullptr || !known->collision_known) {
      const CollisionResult r = collision_of(p, c, known);
      if (!(r.free && within_joint_limits(p.scene, c))) continue;
    }
    if (lazy) {
      Step st = grid_step(p, next[k], k, c);
      st.unchecked = true;
      branch.push_back(std::move(st));
      continue;
    }
    take_step(p, s, branch, next[k], k, c, scratch);
  }
}

int walk_length(SearchState& s, int max_steps) {
  return 1 + static_cast<int>(s.rng.below(static_cast<std::uint64_t>(max_steps)));
}

}  // namespace dualarm::planner3
