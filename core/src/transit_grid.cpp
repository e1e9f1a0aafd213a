// The paper's transit strategy: best-first search on a grid over the moving arms' joint space.

#include "dualarm/transit.h"

#include "search.h"
#include "transit_node_table.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

using detail::NodeState;
using detail::NodeTable;

// The grid: each moving joint runs from its `from` value in steps of step_rad.
struct Grid {
  const TransitProblem& p;
  // wrapping joints: a full turn is `period` steps when the step divides 2 pi, so that nodes a
  // turn apart are one node; otherwise offsets stay within a turn either way
  int period = 0;
  bool period_exact = false;
};

Grid grid_of(const TransitProblem& p) {
  Grid g{p, 0, false};
  const double turns = kTwoPi / p.settings.step_rad;
  g.period = static_cast<int>(std::ceil(turns - 1e-9));
  g.period_exact = std::abs(turns - std::round(turns)) <= 1e-9 * turns;
  if (g.period_exact) g.period = static_cast<int>(std::round(turns));
  return g;
}

double node_value(const TransitJoint& g, int offset, double step) {
  return g.from + static_cast<double>(offset) * step;
}

void set_node(const Grid& grid, const int* offsets, Config& c) {
  for (std::size_t j = 0; j < grid.p.joints.size(); ++j) {
    const TransitJoint& g = grid.p.joints[j];
    c.arms[g.arm][g.index] = node_value(g, offsets[j], grid.p.settings.step_rad);
  }
}

// rad, a joint's share of the paper's simple distance function: its distance to the target,
// modulo 2 pi on a wrapping joint. Rounds by truncation, not std::round (a libm call in the
// hottest loop); the two differ only where both ways round are equally far.
double distance_term(const TransitJoint& g, double v) {
  const double d = v - g.to;
  if (g.limited) return std::abs(d);
  const double turns = d / kTwoPi;
  const double k =
      static_cast<double>(static_cast<std::int64_t>(turns + (turns >= 0.0 ? 0.5 : -0.5)));
  return std::abs(d - k * kTwoPi);
}

bool within_one_step(const Grid& grid, const Config& c) {
  for (const TransitJoint& g : grid.p.joints) {
    if (!(distance_term(g, c.arms[g.arm][g.index]) <= grid.p.settings.step_rad)) return false;
  }
  return true;
}

// Whether joint j's offset is on the grid: within the limits of a limited joint, within a turn
// either way on a wrapping joint whose turn is not a whole number of steps (one that is wraps
// onto itself in the node table).
bool on_grid(const Grid& grid, std::size_t j, int offset) {
  const TransitJoint& g = grid.p.joints[j];
  if (g.limited) {
    const double v = node_value(g, offset, grid.p.settings.step_rad);
    return g.lo <= v && v <= g.hi;
  }
  return grid.period_exact || (offset >= -grid.period && offset <= grid.period);
}

std::vector<Config> path_to(const Grid& grid, const NodeTable& table, int last) {
  std::vector<int> chain;
  for (int n = last; n >= 0; n = table.parent(static_cast<std::size_t>(n))) chain.push_back(n);
  std::vector<Config> out;
  out.reserve(chain.size());
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    Config c = grid.p.from;
    set_node(grid, table.offsets(static_cast<std::size_t>(*it)), c);
    out.push_back(std::move(c));
  }
  return out;
}

// The grid step taken from a to b: (joint + 1) times its sign.
int step_of(const Grid& grid, const Config& a, const Config& b) {
  for (std::size_t j = 0; j < grid.p.joints.size(); ++j) {
    const TransitJoint& g = grid.p.joints[j];
    const double d = b.arms[g.arm][g.index] - a.arms[g.arm][g.index];
    if (d != 0.0) return (d > 0.0 ? 1 : -1) * static_cast<int>(j + 1);
  }
  return 0;
}

// Runs of one grid step in one direction become one straight motion, kept only if the validity
// seam accepts that motion too (its samples are not those of the steps it replaces).
std::vector<Config> merge_collinear(const Grid& grid, std::vector<Config> nodes) {
  if (nodes.size() < 3) return nodes;
  std::vector<Config> out;
  out.push_back(nodes[0]);
  std::size_t start = 0;
  while (start + 1 < nodes.size()) {
    const int dir = step_of(grid, nodes[start], nodes[start + 1]);
    std::size_t end = start + 1;
    while (end + 1 < nodes.size() && step_of(grid, nodes[end], nodes[end + 1]) == dir) ++end;
    if (end - start >= 2 && grid.p.validity.is_interior_free(nodes[start], nodes[end])) {
      out.push_back(nodes[end]);
    } else {
      for (std::size_t k = start + 1; k <= end; ++k) out.push_back(nodes[k]);
    }
    start = end;
  }
  return out;
}

// One run of the search: the node table, the queue, and scratch reused by every expansion.
struct Search {
  Grid grid;
  const Validity& validity;
  std::size_t m;  // moving joints
  NodeTable table;
  // best first: lowest priority, ties to the node inserted first (the lower id)
  detail::BestFirstQueue<double, int> open;
  Config here;   // the node being expanded or reached
  Config other;  // a neighbour of it
  std::vector<int> offsets;
  std::vector<double> terms;

  explicit Search(const TransitProblem& p)
      : grid(grid_of(p)),
        validity(p.validity),
        m(p.joints.size()),
        table(wrapping(grid), grid.period),
        here(p.from),
        other(p.from),
        offsets(m),
        terms(m) {
    std::vector<int> zero(m, 0);
    table.insert(zero.data(), -1);
    table.set(0, NodeState::Closed, -1);
    table.set_clearance(0, validity.probe_arms(p.from).clearance);
    open.push(0.0, 0, 0);
  }

  static std::vector<char> wrapping(const Grid& grid) {
    std::vector<char> wraps(grid.p.joints.size());
    for (std::size_t j = 0; j < wraps.size(); ++j) {
      wraps[j] = !grid.p.joints[j].limited && grid.period_exact;
    }
    return wraps;
  }

  // Is the motion from reached node n (its configuration in `other`) to `here` free?
  bool joined(int n, double here_clearance) const {
    return validity.proves_motion_free(other, table.clearance(static_cast<std::size_t>(n)), here,
                                       here_clearance) ||
           validity.is_interior_free(other, here);
  }

  // Makes a pending node `u` (its configuration in `here`) reached or not: free, and joined by a
  // free motion to its parent or, failing that, to another expanded neighbour (first in joint
  // order), as an eager search that tested every motion when it was generated would have it.
  // The bar's pose is from's, free, so probe_arms decides.
  bool reach(int u) {
    const std::size_t uu = static_cast<std::size_t>(u);
    const ArmsProbe probe = validity.probe_arms(here);
    if (!probe.free) {
      table.set(uu, NodeState::Blocked, -1);
      return false;
    }
    table.set_clearance(uu, probe.clearance);
    const int first = table.parent(uu);
    set_node(grid, table.offsets(static_cast<std::size_t>(first)), other);
    if (joined(first, probe.clearance)) {
      table.set(uu, NodeState::Closed, first);
      return true;
    }
    for (std::size_t j = 0; j < m; ++j) {
      for (int dir = -1; dir <= 1; dir += 2) {
        offsets.assign(table.offsets(uu), table.offsets(uu) + m);
        offsets[j] += dir;
        if (!on_grid(grid, j, offsets[j])) continue;
        const int n = table.find(offsets.data());
        if (n < 0 || n == first || table.state(static_cast<std::size_t>(n)) != NodeState::Closed) {
          continue;
        }
        // a neighbour reached a turn away is not one step from here in joint values
        const int* at = table.offsets(static_cast<std::size_t>(n));
        if (!std::equal(at, at + m, offsets.begin())) continue;
        set_node(grid, offsets.data(), other);
        if (joined(n, probe.clearance)) {
          table.set(uu, NodeState::Closed, n);
          return true;
        }
      }
    }
    table.set(uu, NodeState::Refused, -1);
    return false;
  }

  // The path through node u (in `here`) to the goal, when u is within one step of it and the
  // goal is joined from it. Node 0's goal test is the straight motion, straight_transit's.
  bool join_goal(int u, std::vector<Config>& waypoints) {
    if (u == 0 || !within_one_step(grid, here)) return false;
    const Config goal = transit_goal_near(grid.p, here);
    const ArmsProbe at_goal = validity.probe_arms(goal);
    if (!at_goal.free ||
        !(validity.proves_motion_free(here, table.clearance(static_cast<std::size_t>(u)), goal,
                                      at_goal.clearance) ||
          validity.is_interior_free(here, goal))) {
      return false;
    }
    waypoints = merge_collinear(grid, path_to(grid, table, u));
    waypoints.push_back(goal);
    return true;
  }

  // Queues u's 2m neighbours, one step either way on each joint, untested, by the paper's simple
  // distance function: the sum of the joints' terms, in steps.
  void push_neighbours(int u) {
    const double step = grid.p.settings.step_rad;
    double total = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      const TransitJoint& g = grid.p.joints[j];
      terms[j] = distance_term(g, here.arms[g.arm][g.index]);
      total += terms[j];
    }
    for (std::size_t j = 0; j < m; ++j) {
      const TransitJoint& g = grid.p.joints[j];
      for (int dir = -1; dir <= 1; dir += 2) {
        // copied each time: an insertion may move the table's storage
        const std::size_t uu = static_cast<std::size_t>(u);
        offsets.assign(table.offsets(uu), table.offsets(uu) + m);
        offsets[j] += dir;
        if (!on_grid(grid, j, offsets[j])) continue;
        int n = table.find(offsets.data());
        if (n >= 0 && table.state(static_cast<std::size_t>(n)) != NodeState::Refused) continue;
        if (n < 0) {
          n = table.insert(offsets.data(), u);
        } else {
          // a node refused before may be joined from this one, with the values seen from here
          table.set_offsets(static_cast<std::size_t>(n), offsets.data());
          table.set(static_cast<std::size_t>(n), NodeState::Pending, u);
        }
        const double term = distance_term(g, node_value(g, offsets[j], step));
        open.push((total - terms[j] + term) / step, static_cast<std::uint64_t>(n), n);
      }
    }
  }
};

}  // namespace

bool grid_transit(const TransitProblem& problem, PlanContext& context, TransitResult& result) {
  if (problem.joints.empty()) return false;
  const long max_expansions = problem.settings.max_expansions;
  const double budget = static_cast<double>(std::max(1L, max_expansions));
  Search s(problem);
  long expanded = 0;
  bool found = false;
  while (!s.open.empty() && expanded < max_expansions) {
    if (!context.keep_going(static_cast<double>(expanded) / budget, "transit")) break;
    const int u = s.open.pop().item;
    set_node(s.grid, s.table.offsets(static_cast<std::size_t>(u)), s.here);
    if (u != 0 && !s.reach(u)) continue;
    ++expanded;
    if (s.join_goal(u, result.waypoints)) {
      found = true;
      break;
    }
    s.push_neighbours(u);
  }
  result.expanded += expanded;
  return found;
}

}  // namespace dualarm
