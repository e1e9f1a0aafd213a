#include "planner2_search.h"

#include "dualarm/kinematics.h"
#include "planner_run.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

namespace dualarm::planner2 {

using detail::same_arm;
using detail::unwrapped_near;

GraphSearch::GraphSearch(const Scene& scene, const Validity& validity,
                         const Planner2Settings& settings, PlanContext& context, const Graph& graph)
    : scene_(scene),
      validity_(validity),
      settings_(settings),
      context_(context),
      graph_(graph),
      random_(derive_seed(context.seed(), 2)) {
  transit_ = detail::transit_settings(settings);
}

ClosedChain GraphSearch::chain(int grid) const {
  return chain_of(scene_, validity_, graph_.grids[static_cast<std::size_t>(grid)].pairing);
}

// The grasp configurations of both pairings at a bar pose that are free, map to a component,
// and join its cell by a free closed motion.
// Nearest first to `arms` (the start's or the goal's arms, which their transits join): the
// paper is silent on the order, and the nearest grasp has the shortest transit.
std::vector<Anchor> GraphSearch::anchors_at(const Pose& pose, const Config& arms) const {
  std::vector<Anchor> out;
  for (int p = 0; p < 2; ++p) {
    const CgraspGrid& grid = graph_.grids[static_cast<std::size_t>(p)];
    for (const GraspConfig& gc : grasp_configurations(scene_, pose, grid.pairing)) {
      Anchor a;
      a.config.object = pose;
      for (std::size_t i = 0; i < 2; ++i) {
        a.config.arms[i] = {held_joint_angle(scene_.arms[i], 0, gc.q[i][0]),
                            held_joint_angle(scene_.arms[i], 1, gc.q[i][1])};
      }
      if (!validity_.is_free(a.config)) continue;
      long cell = -1;
      const int comp = cgrasp_component_of(scene_, validity_, grid, a.config, &cell);
      if (comp < 0 || !joins_cell(p, a.config, cell)) continue;
      a.node = graph_.offset[static_cast<std::size_t>(p)] + comp;
      a.cell = cell;
      out.push_back(std::move(a));
    }
  }
  auto distance = [&](const Anchor& a) {
    double d = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t k = 0; k < 2; ++k) {
        d += std::abs(wrap_angle(a.config.arms[i][k] - arms.arms[i][k]));
      }
    }
    return d;
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const Anchor& a, const Anchor& b) { return distance(a) < distance(b); });
  return out;
}

// Whether the closed motion from an exact configuration to its cell's is free.
bool GraphSearch::joins_cell(int grid, const Config& c, long cell) const {
  Config target;
  if (!cgrasp_config(scene_, graph_.grids[static_cast<std::size_t>(grid)], cell, target)) {
    return false;
  }
  std::vector<Config> scratch{c};
  return chain(grid).append(unwrapped_near(target, c, scene_), scratch);
}

// A transit of the arms that move between `from` and `to`, the bar at from's pose.
std::optional<std::vector<Config>> GraphSearch::transit(const Config& from, const Config& to) {
  TransitSettings t = transit_;
  t.moving = {!same_arm(from, to, 0), !same_arm(from, to, 1)};
  if (!t.moving[0] && !t.moving[1]) return std::vector<Config>{from, from};
  Config target = to;
  for (std::size_t i = 0; i < 2; ++i) {
    if (!t.moving[i]) target.arms[i] = from.arms[i];
  }
  target.object = from.object;
  ++counts.transit_searches;
  const TransitResult r = plan_transit(validity_, from, target, t, context_);
  counts.transit_expansions += r.expanded;
  if (!r.found) return std::nullopt;
  std::vector<Config> w = r.waypoints;
  if (w.size() < 2) w.push_back(w.back());
  return w;
}

// A jump point's arm 2 solved exactly at its bar pose, the solution nearest the scan's (which
// may come from the grid's float table); false when arm 2 cannot reach.
bool GraphSearch::exact_jump(int grid, Config& y) const {
  const Arm& arm2 = scene_.arms[1];
  const int point = graph_.grids[static_cast<std::size_t>(grid)].pairing[1];
  const IkSolutions ik =
      ik_redundant(arm2, grasp_point(scene_.object, y.object, point), Redundancy{});
  if (ik.count == 0) return false;
  const std::array<double, 2> near{wrap_angle(y.arms[1][0]), wrap_angle(y.arms[1][1])};
  const std::array<double, kMaxLinks>& sol = ik.q[nearest_branch(ik, near)];
  y.arms[1] = {held_joint_angle(arm2, 0, sol[0]), held_joint_angle(arm2, 1, sol[1])};
  return true;
}

// Tries the goal from a node just reached; true when it links.
bool GraphSearch::try_goal(int node) {
  for (const Anchor& a : goal_anchors) {
    if (a.node != node) continue;
    if (!context_.keep_going(0.6, "graph search")) return false;
    auto w = transit(a.config, scene_.goal);
    if (!w) continue;
    Reach link;
    link.previous = node;
    link.from = a.config;
    link.from_cell = a.cell;
    link.transit = std::move(*w);
    goal_link = std::move(link);
    goal_from = node;
    ++counts.links;  // the goal's link
    return true;
  }
  return false;
}

bool GraphSearch::run() {
  reached.assign(static_cast<std::size_t>(graph_.components), std::nullopt);
  start_anchors = anchors_at(scene_.start.object, scene_.start);
  goal_anchors = anchors_at(scene_.goal.object, scene_.goal);
  for (const Anchor& a : start_anchors) {
    if (reached[static_cast<std::size_t>(a.node)]) continue;
    if (!context_.keep_going(0.5, "graph search")) return false;
    auto w = transit(scene_.start, a.config);
    if (!w) continue;
    Reach r;
    r.from = scene_.start;
    r.entry = a;
    r.transit = std::move(*w);
    reached[static_cast<std::size_t>(a.node)] = std::move(r);
    ++counts.links;
    if (try_goal(a.node)) return true;
    open_.push(a.node);
  }
  while (!open_.empty()) {
    const int node = open_.front();
    open_.pop();
    ++counts.nodes_expanded;
    if (expand(node)) return true;
    if (context_.stop_status() != PlanStatus::Solved) return false;
  }
  return false;
}

long GraphSearch::reached_count() const {
  return std::count_if(reached.begin(), reached.end(), [](const auto& r) { return r.has_value(); });
}

// Jump points from the cells of `node` to the nodes not yet reached, at most max_jump_points
// per node kept at random (reservoir sampling), then the successors tried in order.
bool GraphSearch::expand(int node) {
  JumpPoints jumps;
  const bool scanned = scan_jump_points(scene_, graph_, node, reached,
                                        static_cast<std::size_t>(settings_.max_jump_points),
                                        random_, context_, jumps);
  counts.jump_points += jumps.count;
  if (!scanned) return false;
  for (const int target : successors(jumps.touched)) {
    const Link link = link_first(node, target, jumps.found[static_cast<std::size_t>(target)]);
    if (link == Link::Stopped) return false;
    if (link == Link::None) continue;
    if (try_goal(target)) return true;
    open_.push(target);
  }
  return false;
}

// The nodes with jump points, in the order they are tried.
std::vector<int> GraphSearch::successors(const std::vector<int>& touched) const {
  std::vector<int> order = touched;
  if (settings_.successor_order == SuccessorOrder::GoalThenSize) {
    std::vector<char> holds_goal(static_cast<std::size_t>(graph_.components), 0);
    for (const Anchor& a : goal_anchors) holds_goal[static_cast<std::size_t>(a.node)] = 1;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const char ga = holds_goal[static_cast<std::size_t>(a)];
      const char gb = holds_goal[static_cast<std::size_t>(b)];
      if (ga != gb) return ga > gb;
      if (graph_.size(a) != graph_.size(b)) return graph_.size(a) > graph_.size(b);
      return a < b;
    });
  } else {
    std::sort(order.begin(), order.end());
  }
  return order;
}

// Links `target` from `node` by the first of its kept jump points whose transit is found.
GraphSearch::Link GraphSearch::link_first(int node, int target, const Reservoir& r) {
  const CgraspGrid& grid = graph_.grids[static_cast<std::size_t>(graph_.grid_of(node))];
  const int q = graph_.grid_of(target);
  for (const JumpPoint& jp : r.kept) {
    if (!context_.keep_going(0.6, "graph search")) return Link::Stopped;
    ++counts.jump_points_tried;
    Anchor to = jp.anchor();
    if (!exact_jump(q, to.config) || !validity_.is_free(to.config) ||
        !joins_cell(q, to.config, to.cell)) {
      continue;
    }
    Config from;
    cgrasp_config(scene_, grid, jp.from_cell, from);
    auto w = transit(from, to.config);
    if (!w) continue;
    Reach link;
    link.previous = node;
    link.from = from;
    link.from_cell = jp.from_cell;
    link.entry = std::move(to);
    link.transit = std::move(*w);
    reached[static_cast<std::size_t>(target)] = std::move(link);
    ++counts.links;
    return Link::Made;
  }
  return Link::None;
}

}  // namespace dualarm::planner2
