#include "planner3_search.h"

#include "planner3_connect.h"
#include "planner3_descent.h"
#include "planner3_escapes.h"
#include "planner_run.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace dualarm::planner3 {
namespace {

// Rounds of lazy descents of an escape that would win (run_search), before the last, tested as
// it goes.
constexpr int kLazyRounds = 8;

bool at_goal_pose(const Problem& p, const Chain3Coords& c) {
  return c.ix == p.potential.goal[0] && c.iy == p.potential.goal[1] &&
         c.itheta == p.potential.goal[2];
}

// One escape attempt from the minimum path.back(): a random walk (with the settings' probability)
// or a transit of the kind `hits` chooses, then a down motion, lazy until it would win. True when
// it ends lower than the minimum: `branch` then holds it and `next_hits` its down motion's
// collisions.
bool try_escape(const Problem& p, SearchState& s, const Hits& hits, std::vector<Step>& branch,
                Hits& next_hits) {
  const std::vector<Step>& path = s.route.path;
  const double draw = s.rng.unit();
  if (draw < p.settings.walk_probability) {
    walk(p, s, branch, walk_length(s, p.settings.walk_max_steps), true);
  } else if (!escape_transit(p, s, branch, hits)) {
    return false;
  }
  descend(p, s, branch, next_hits, true);
  if (stopped(s)) return false;
  // The lazy walk's and descent's motions, once the escape would win: a blocked one ends the
  // branch, which descends again (the memo keeps the verdict, so the descent goes another
  // way); the last round tests every motion as it goes.
  for (int round = 1; branch.back().u < path.back().u; ++round) {
    const std::size_t b = first_blocked(p, s, branch);
    if (b == branch.size()) break;
    branch.resize(b);
    next_hits = Hits{};
    descend(p, s, branch, next_hits, round < kLazyRounds);
    if (stopped(s)) return false;
  }
  return branch.back().u < path.back().u;
}

}  // namespace

void Hits::add(const CollisionResult& r) {
  if (r.free) return;
  const BodyRef* link = nullptr;
  const BodyRef* other = nullptr;
  if (r.a.kind == BodyKind::Link) {
    link = &r.a;
    other = &r.b;
  } else if (r.b.kind == BodyKind::Link) {
    link = &r.b;
    other = &r.a;
  }
  if (link == nullptr) return;
  if (other->kind == BodyKind::Link && other->arm != link->arm) {
    ++inter_arm;
  } else if (other->kind == BodyKind::Obstacle) {
    const auto arm = static_cast<std::size_t>(link->arm);
    ++obstacle[arm];
    std::vector<int>& w = which[arm];
    if (std::find(w.begin(), w.end(), other->index) == w.end()) w.push_back(other->index);
  }
}

bool stopped(const SearchState& s) {
  return s.context.stop_status() != PlanStatus::Solved;
}

double progress(const SearchState& s) {
  const std::vector<Step>& path = s.route.path;
  if (path.empty() || !(s.u_start > 0.0)) return 0.0;
  return std::clamp(0.9 * (1.0 - path.back().u / s.u_start), 0.0, 0.9);
}

TransitRun transit_run(const Problem& p, SearchState& s) {
  return {p, s.context, s.rng, progress(s)};
}

ClosedChain motion(const Problem& p, std::array<int, 2> pairing) {
  return {p.scene, p.validity, pairing};
}

Step make_step(const Problem& p, const Chain3Coords& c, const Config& config) {
  Step st;
  st.coords = c;
  st.exact = config;
  st.drawn = motion(p, c.pairing).drawn_back(config);
  st.u = potential_at(p.scene, p.settings, p.grid, p.potential, c, config);
  return st;
}

bool grid_config(const Problem& p, const Chain3Coords& c, const Config& from, Config& out) {
  if (!chain3_config(p.scene, p.grid, c, out)) return false;
  out = detail::unwrapped_near(std::move(out), from, p.scene);
  return true;
}

bool leaves_exactly(const Problem& p, const Step& s) {
  std::vector<Config> scratch{s.exact};
  return motion(p, s.coords.pairing).append(s.exact, scratch);
}

bool run_search(const Problem& p, SearchState& s) {
  std::vector<Step>& path = s.route.path;
  SearchStats& stats = s.stats;
  s.u_start = path.front().u;
  Hits hits;
  descend(p, s, path, hits);
  for (;;) {
    if (stopped(s)) return false;
    ++stats.minima;
    if (at_goal_pose(p, path.back().coords)) {
      if (finish_route(p, s)) return true;
      if (stopped(s)) return false;
    }
    if (stats.minima >= p.settings.max_minima) {
      s.why_not = "no path after " + std::to_string(stats.minima) + " local minima (max_minima)";
      return false;
    }
    bool won = false;
    for (int attempt = 0; attempt < p.settings.escape_attempts && !won; ++attempt) {
      ++stats.escapes_tried;
      std::vector<Step> branch{path.back()};
      Hits next_hits;
      won = try_escape(p, s, hits, branch, next_hits);
      if (stopped(s)) return false;
      if (won) {
        path.insert(path.end(), branch.begin() + 1, branch.end());
        hits = std::move(next_hits);
        ++stats.escapes_won;
      }
    }
    if (won) continue;
    // random backtracking to a configuration of the current path
    ++stats.backtracks;
    const auto b = static_cast<std::size_t>(s.rng.below(path.size()));
    path.resize(b + 1);
    walk(p, s, path, walk_length(s, p.settings.walk_max_steps));
    hits = Hits{};
    descend(p, s, path, hits);
  }
}

}  // namespace dualarm::planner3
