#include "planner1_bar_search.h"

#include "dualarm/detmath.h"
#include "dualarm/kinematics.h"
#include "planner1_cell_tables.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace dualarm::planner1 {
namespace {

// One accepted cell of the bar search.
struct Node {
  std::int32_t i = 0;
  std::int32_t j = 0;
  std::int32_t k = 0;
  std::int32_t parent = -1;  // node index; -1 for a cell joined to the exact start pose
  TypeMask types = 0;        // the types associated with the cell
};

// The 6 neighbours of a cell, in a fixed order: +x, -x, +y, -y, +theta, -theta (theta wraps).
constexpr std::array<std::array<int, 3>, 6> kSteps{
    {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

// One run of the search: the grid's orientations, the cells accepted, the queue on U (ties: the
// first pushed) and the grasp sets of the exact start and goal.
class BarSearcher {
 public:
  explicit BarSearcher(const BarSearch& s);
  SearchEnd run(BarPath& out);

 private:
  Vec2 centre(int i, int j) const {
    return Vec2{g_.origin.x() + (i + 0.5) * g_.dx, g_.origin.y() + (j + 0.5) * g_.dy};
  }
  void cell_set(const Node& n, GraspSet& set) const {
    compute_grasp_set(s_.arms, centre(n.i, n.j), cos_k_[static_cast<std::size_t>(n.k)],
                      sin_k_[static_cast<std::size_t>(n.k)], set);
  }
  double cell_u(const Node& n) const {
    return potential_at(s_.potential, centre(n.i, n.j), cos_k_[static_cast<std::size_t>(n.k)],
                        sin_k_[static_cast<std::size_t>(n.k)]);
  }
  bool accept(const Node& n, GraspSet& set);
  void add_roots();
  SearchEnd expand_all(BarPath& out);
  bool expand(std::int32_t id);
  void trace(BarPath& out);

  const BarSearch& s_;
  const BarGrid& g_;
  const Pose& start_;
  const Pose& goal_;
  std::vector<double> cos_k_;  // cos and sin of every grid orientation
  std::vector<double> sin_k_;
  GraspSet start_set_;
  GraspSet goal_set_;
  // With regrasps a cell is accepted once, with all its types; without, once per type, since
  // each type reaching it continues differently.
  CellTypes visited_;
  bool regrasps_ = true;
  std::vector<std::int64_t> goal_cells_;  // the cells that may join the goal
  std::vector<Node> nodes_;
  std::vector<TypeMask> root_joins_;  // per root node, the types joining it to the start
  detail::BestFirstQueue<double, std::int32_t> open_;
  std::int32_t goal_node_ = -1;
  TypeMask goal_join_ = 0;
  GraspSet current_;
  GraspSet next_;
  GraspCache cache_;
};

BarSearcher::BarSearcher(const BarSearch& s)
    : s_(s),
      g_(s.grid),
      start_(s.scene.start.object),
      goal_(s.scene.goal.object),
      visited_(s.phase),
      regrasps_(s.settings.allow_regrasps) {
  const int nt = g_.spec.ntheta;
  cos_k_.resize(static_cast<std::size_t>(nt));
  sin_k_.resize(static_cast<std::size_t>(nt));
  for (int k = 0; k < nt; ++k) {
    dm::sincos(k * g_.dtheta, sin_k_[static_cast<std::size_t>(k)],
               cos_k_[static_cast<std::size_t>(k)]);
  }
  compute_grasp_set(s_.arms, start_, start_set_);
  compute_grasp_set(s_.arms, goal_, goal_set_);
  for (const CellRef& c : surrounding_cells(g_, goal_)) {
    goal_cells_.push_back(g_.index(c.i, c.j, c.k));
  }
  nodes_.reserve(1u << 14);
}

// Accepts a cell: marks it, queues it, and tells whether it ends the search at the goal.
bool BarSearcher::accept(const Node& n, GraspSet& set) {
  const std::int64_t cell = g_.index(n.i, n.j, n.k);
  visited_.add(cell, regrasps_ ? TypeMask{0xFF} : n.types);
  const std::int32_t id = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back(n);
  open_.push(cell_u(n), id);
  if (std::find(goal_cells_.begin(), goal_cells_.end(), cell) == goal_cells_.end()) return false;
  const Pose pc = g_.pose(n.i, n.j, n.k);
  const Pose pg{goal_.x, goal_.y, nearest_equivalent(goal_.theta, pc.theta)};
  const TypeMask join = joining_types(s_.arms, s_.validity, set, pc, goal_set_, pg, n.types);
  if (join == 0) return false;
  goal_node_ = id;
  goal_join_ = join;
  return true;
}

// The roots: the free cells around the start that the start joins.
void BarSearcher::add_roots() {
  for (const CellRef& c : surrounding_cells(g_, start_)) {
    if (!g_.is_free(c.i, c.j, c.k)) continue;
    Node n{c.i, c.j, c.k, -1, 0};
    cell_set(n, next_);
    const Pose pc = cell_pose(g_, c, start_.theta);
    const TypeMask join =
        joining_types(s_.arms, s_.validity, start_set_, start_, next_, pc, start_set_.present);
    if (join == 0) continue;
    n.types = regrasps_ ? next_.reach : join;
    root_joins_.push_back(join);
    if (accept(n, next_)) break;
  }
}

// Pops the least U until a cell joined to the goal is accepted; progress runs as U falls.
SearchEnd BarSearcher::expand_all(BarPath& out) {
  const double u_start = open_.empty() ? 1.0 : std::max(1.0, open_.top().priority);
  while (!open_.empty()) {
    const auto top = open_.pop();
    const double fraction = std::clamp(1.0 - top.priority / u_start, 0.0, 1.0);
    if (!s_.phase.keep_going(s_.fraction_from + (s_.fraction_to - s_.fraction_from) * fraction)) {
      return SearchEnd::Stopped;
    }
    if (out.expanded >= s_.settings.max_bar_expansions) return SearchEnd::Bounded;
    ++out.expanded;
    if (expand(top.item)) return SearchEnd::Found;
  }
  return SearchEnd::Exhausted;
}

// Tests the neighbours of node `id`; true when one accepted ends the search.
bool BarSearcher::expand(std::int32_t id) {
  const Node cur = nodes_[static_cast<std::size_t>(id)];
  const std::int64_t cur_cell = g_.index(cur.i, cur.j, cur.k);
  current_ = cache_.get(cur_cell, [&](GraspSet& set) { cell_set(cur, set); });
  bool found = false;
  const int nx = g_.spec.nx;
  const int ny = g_.spec.ny;
  const int nt = g_.spec.ntheta;
  const std::uint8_t* free = g_.free.data();
  for (const auto& d : kSteps) {
    const int i = cur.i + d[0];
    const int j = cur.j + d[1];
    if (i < 0 || i >= nx || j < 0 || j >= ny) continue;
    const int k = detail::wrapped_index(cur.k + d[2], nt);
    const std::int64_t at = g_.index(i, j, k);
    if (free[static_cast<std::size_t>(at)] == 0) continue;
    const TypeMask seen = visited_.get(at);
    if (seen == 0xFF) continue;
    Node n{i, j, k, id, 0};
    GraspSet& near = cache_.get(at, [&](GraspSet& set) { cell_set(n, set); });
    const TypeMask cont =
        continuing_types(s_.arms, current_, near, static_cast<TypeMask>(cur.types & ~seen));
    if (cont == 0) continue;
    // with regrasps: all the types the arms reach; presence is settled when tested
    n.types = regrasps_ ? near.reach : cont;
    if (accept(n, near)) {
      found = true;
      break;
    }
  }
  cache_.put(cur_cell, current_);  // with the clearances its tests computed
  return found;
}

// The path by parents, from the exact start through the cells to the exact goal.
void BarSearcher::trace(BarPath& out) {
  std::vector<std::int32_t> chain;
  for (std::int32_t id = goal_node_; id >= 0; id = nodes_[static_cast<std::size_t>(id)].parent) {
    chain.push_back(id);
  }
  std::reverse(chain.begin(), chain.end());
  const std::int32_t root = chain.front();
  out.poses.clear();
  out.sets.clear();
  out.poses.push_back(start_);
  out.sets.push_back(start_set_);
  double theta = start_.theta;
  for (std::int32_t id : chain) {
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    const Pose p = cell_pose(g_, CellRef{n.i, n.j, n.k}, theta);
    theta = p.theta;
    out.poses.push_back(p);
    cell_set(n, next_);
    out.sets.push_back(next_);
  }
  out.poses.push_back(Pose{goal_.x, goal_.y, nearest_equivalent(goal_.theta, theta)});
  out.sets.push_back(goal_set_);
  out.joins = {root_joins_[static_cast<std::size_t>(root)], goal_join_};
}

SearchEnd BarSearcher::run(BarPath& out) {
  if (present_types(s_.arms, start_set_, 0xFF) == 0 ||
      present_types(s_.arms, goal_set_, 0xFF) == 0) {
    return SearchEnd::Exhausted;
  }
  add_roots();
  const SearchEnd end = goal_node_ >= 0 ? SearchEnd::Found : expand_all(out);
  out.accepted = static_cast<long>(visited_.size());
  if (end != SearchEnd::Found) return end;
  trace(out);
  return SearchEnd::Found;
}

}  // namespace

std::vector<CellRef> surrounding_cells(const BarGrid& g, const Pose& p) {
  const double fx = (p.x - g.origin.x()) / g.dx - 0.5;
  const double fy = (p.y - g.origin.y()) / g.dy - 0.5;
  const double th = p.theta - kTwoPi * std::floor(p.theta / kTwoPi);  // [0, 2 pi]
  const double fk = th / g.dtheta;
  const int i0 = static_cast<int>(std::floor(fx));
  const int j0 = static_cast<int>(std::floor(fy));
  const int k0 = static_cast<int>(std::floor(fk));
  struct Candidate {
    double d2 = 0.0;
    std::int64_t index = 0;
    CellRef c{};
  };
  std::vector<Candidate> found;
  for (int di = 0; di < 2; ++di) {
    for (int dj = 0; dj < 2; ++dj) {
      for (int dk = 0; dk < 2; ++dk) {
        const int i = std::clamp(i0 + di, 0, g.spec.nx - 1);
        const int j = std::clamp(j0 + dj, 0, g.spec.ny - 1);
        const int k = detail::wrapped_index(k0 + dk, g.spec.ntheta);
        const double ex = fx - i;
        const double ey = fy - j;
        const double ek = fk - (k0 + dk);
        const Candidate cand{ex * ex + ey * ey + ek * ek, g.index(i, j, k), CellRef{i, j, k}};
        const bool seen = std::any_of(found.begin(), found.end(),
                                      [&](const Candidate& f) { return f.index == cand.index; });
        if (!seen) found.push_back(cand);
      }
    }
  }
  std::sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) {
    if (a.d2 != b.d2) return a.d2 < b.d2;
    return a.index < b.index;
  });
  std::vector<CellRef> out;
  out.reserve(found.size());
  for (const Candidate& f : found) out.push_back(f.c);
  return out;
}

Pose cell_pose(const BarGrid& g, const CellRef& c, double theta_ref) {
  Pose p = g.pose(c.i, c.j, c.k);
  p.theta = nearest_equivalent(p.theta, theta_ref);
  return p;
}

SearchEnd search_bar_path(const BarSearch& s, BarPath& out) {
  BarSearcher searcher(s);
  return searcher.run(out);
}

}  // namespace dualarm::planner1
