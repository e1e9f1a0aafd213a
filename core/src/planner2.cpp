#include "dualarm/planner2.h"

#include "dualarm/check.h"
#include "dualarm/closed_chain.h"
#include "dualarm/detmath.h"
#include "dualarm/kinematics.h"
#include "dualarm/random.h"
#include "dualarm/transit.h"
#include "dualarm/validity.h"
#include "planner_run.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <queue>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

using detail::pose_text;

std::optional<std::string> broken_assumption(const Scene& scene) {
  if (scene.arms_layer != ArmsLayer::Same) {
    return std::string(
        "planner 2 needs the arms in the bar's plane (arms_layer \"same\"); this scene has them "
        "above it: use planner 1");
  }
  for (const Arm& arm : scene.arms) {
    if (arm.joints() != 2) {
      return "planner 2 needs two 2-link arms; arm '" + arm.name + "' has " +
             std::to_string(arm.joints()) + " links" +
             (arm.joints() == 3 ? " (redundant arms are planner 3's)" : "");
    }
  }
  return std::nullopt;
}

std::optional<std::string> bad_settings(const Planner2Settings& s) {
  if (s.max_jump_points < 1) return std::string("max_jump_points must be at least 1");
  if (!(s.transit_step_rad > 0.0 && s.transit_step_rad <= kPi / 4.0)) {
    return std::string("transit_step_rad must be in (0, pi/4]");
  }
  if (s.transit_max_expansions < 1) return std::string("transit_max_expansions must be >= 1");
  if (s.max_transfer_expansions < 1) return std::string("max_transfer_expansions must be >= 1");
  return std::nullopt;
}

using detail::same_arm;
using detail::same_joints;
using detail::unwrapped_near;

// The closed chain of one pairing, its halfway configurations led by an arm as the grid's cells
// are (ChainHalfway::ArmLed).
ClosedChain chain_of(const Scene& scene, const Validity& validity, std::array<int, 2> pairing) {
  ClosedChainSettings settings;
  settings.halfway = ChainHalfway::ArmLed;
  return {scene, validity, pairing, settings};
}

// Node ids of the manipulation graph: the components of grid 0, then those of grid 1.
struct Graph {
  std::array<CgraspGrid, 2> grids;
  std::array<int, 2> offset{0, 0};
  int components = 0;
  std::vector<long> members;       // free cells ordered by node
  std::vector<long> member_start;  // per node, into members; one more at the end

  int grid_of(int node) const { return node >= offset[1] ? 1 : 0; }
  int node_of(int grid, long cell) const {
    const std::int32_t c = grids[static_cast<std::size_t>(grid)].component(cell);
    return c < 0 ? -1 : offset[static_cast<std::size_t>(grid)] + c;
  }
  long size(int node) const {
    return member_start[static_cast<std::size_t>(node) + 1] -
           member_start[static_cast<std::size_t>(node)];
  }
};

// False when the context said stop (polled every 512 rows of psi, some 60 000 cells).
bool index_members(Graph& g, PlanContext& context) {
  g.offset = {0, static_cast<int>(g.grids[0].component_sizes.size())};
  g.components = g.offset[1] + static_cast<int>(g.grids[1].component_sizes.size());
  g.member_start.assign(static_cast<std::size_t>(g.components) + 1, 0);
  for (int p = 0; p < 2; ++p) {
    const std::vector<long>& sizes = g.grids[static_cast<std::size_t>(p)].component_sizes;
    for (std::size_t c = 0; c < sizes.size(); ++c) {
      g.member_start[static_cast<std::size_t>(g.offset[static_cast<std::size_t>(p)]) + c + 1] =
          sizes[c];
    }
  }
  for (std::size_t n = 0; n < static_cast<std::size_t>(g.components); ++n) {
    g.member_start[n + 1] += g.member_start[n];
  }
  g.members.assign(static_cast<std::size_t>(g.member_start.back()), 0);
  std::vector<long> fill(g.member_start.begin(), g.member_start.end() - 1);
  // in cell order, row by row of psi, with the rows' stored places computed once
  for (int p = 0; p < 2; ++p) {
    const CgraspGrid& grid = g.grids[static_cast<std::size_t>(p)];
    const long n = grid.n;
    std::vector<long> shifted(static_cast<std::size_t>(n));
    for (long k = 0; k < n; ++k) shifted[static_cast<std::size_t>(k)] = grid.stored(k);
    const CgraspCells& cells = *grid.data;
    const int offset = g.offset[static_cast<std::size_t>(p)];
    for (long row = 0; row < grid.cells(); row += n) {
      if ((row / n) % 512 == 0 && !context.keep_going(1.0, "cgrasp components")) return false;
      for (long k = 0; k < n; ++k) {
        const std::int32_t c = cells.component_at(row + shifted[static_cast<std::size_t>(k)]);
        if (c < 0) continue;
        const std::size_t node = static_cast<std::size_t>(offset + c);
        g.members[static_cast<std::size_t>(fill[node]++)] = row + k;
      }
    }
  }
  return true;
}

// A grasp configuration of a component, off the grid or on it, and the cell it is joined to.
struct Anchor {
  int node = -1;
  long cell = -1;
  Config config;  // exact: the effectors on their grasp points
};

// How a node was reached: a transit from `from` (a configuration of the node before) to the
// node's entry configuration.
struct Reach {
  int previous = -1;  // -1: the start
  Config from;        // the configuration the transit leaves (a cell's, or the start's)
  long from_cell = -1;
  Anchor entry;
  std::vector<Config> transit;  // its waypoints, from `from` to the entry
};

// Kept without heap memory (no Config): a budget of 100 000 jump points per pair keeps millions,
// and their allocations alone, freed when a stop unwinds the search, took a second.
struct JumpPoint {
  long from_cell = -1;
  int node = -1;
  long cell = -1;
  Pose pose{};
  std::array<std::array<double, 2>, 2> arms{};  // rad, each arm's joints

  Anchor anchor() const {
    Anchor a;
    a.node = node;
    a.cell = cell;
    a.config.object = pose;
    for (std::size_t i = 0; i < 2; ++i) a.config.arms[i] = {arms[i][0], arms[i][1]};
    return a;
  }
};

struct Reservoir {
  long seen = 0;
  std::vector<JumpPoint> kept;
};

struct Stats {
  long jump_points = 0;        // found, over all pairs of nodes considered
  long jump_points_tried = 0;  // transit searches started from a jump point
  long transit_searches = 0;
  long transit_expansions = 0;
  long transfer_expansions = 0;
  long links = 0;
  long nodes_expanded = 0;
};

class Search {
 public:
  Search(const Scene& scene, const Validity& validity, const Planner2Settings& settings,
         PlanContext& context, Graph& graph)
      : scene_(scene),
        validity_(validity),
        settings_(settings),
        context_(context),
        graph_(graph),
        random_(derive_seed(context.seed(), 2)) {
    transit_ = detail::transit_settings(settings.transit_step_rad, settings.transit_max_expansions,
                                        settings.transit_shortcuts);
  }

  Stats stats;
  std::vector<std::optional<Reach>> reached;  // per node
  std::optional<Reach> goal_link;             // from the node that reached the goal
  int goal_from = -1;
  std::vector<Anchor> start_anchors;
  std::vector<Anchor> goal_anchors;

  ClosedChain chain(int grid) const {
    return chain_of(scene_, validity_, graph_.grids[static_cast<std::size_t>(grid)].pairing);
  }

  // The grasp configurations of both pairings at a bar pose that are free, map to a component,
  // and join its cell by a free closed motion.
  // Nearest first to `arms` (the start's or the goal's arms, which their transits join): the
  // paper is silent on the order, and the nearest grasp has the shortest transit.
  std::vector<Anchor> anchors_at(const Pose& pose, const Config& arms) const {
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
  bool joins_cell(int grid, const Config& c, long cell) const {
    Config target;
    if (!cgrasp_config(scene_, graph_.grids[static_cast<std::size_t>(grid)], cell, target)) {
      return false;
    }
    std::vector<Config> scratch{c};
    return chain(grid).append(unwrapped_near(target, c, scene_), scratch);
  }

  std::optional<std::vector<Config>> transit(const Config& from, const Config& to) {
    TransitSettings t = transit_;
    t.moving = {!same_arm(from, to, 0), !same_arm(from, to, 1)};
    if (!t.moving[0] && !t.moving[1]) return std::vector<Config>{from, from};
    Config target = to;
    for (std::size_t i = 0; i < 2; ++i) {
      if (!t.moving[i]) target.arms[i] = from.arms[i];
    }
    target.object = from.object;
    ++stats.transit_searches;
    const TransitResult r = plan_transit(validity_, from, target, t, context_);
    stats.transit_expansions += r.expanded;
    if (!r.found) return std::nullopt;
    std::vector<Config> w = r.waypoints;
    if (w.size() < 2) w.push_back(w.back());
    return w;
  }

  // A jump point's arm 2 solved exactly at its bar pose, the solution nearest the scan's (which
  // may come from the grid's float table); false when arm 2 cannot reach.
  bool exact_jump(int grid, Config& y) const {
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
  bool try_goal(int node) {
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
      return true;
    }
    return false;
  }

  // Breadth-first search of the manipulation graph; true when the goal is reached.
  bool run() {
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
      ++stats.links;
      if (try_goal(a.node)) return true;
      open_.push(a.node);
    }
    while (!open_.empty()) {
      const int node = open_.front();
      open_.pop();
      ++stats.nodes_expanded;
      if (expand(node)) return true;
      if (context_.stop_status() != PlanStatus::Solved) return false;
    }
    return false;
  }

  long reached_count() const {
    return std::count_if(reached.begin(), reached.end(),
                         [](const auto& r) { return r.has_value(); });
  }

 private:
  // Jump points from the cells of `node` to the nodes not yet reached, at most max_jump_points
  // per node kept at random (reservoir sampling), then the successors tried in order.
  bool expand(int node) {
    const int p = graph_.grid_of(node);
    const CgraspGrid& grid = graph_.grids[static_cast<std::size_t>(p)];
    std::vector<Reservoir> found(static_cast<std::size_t>(graph_.components));
    std::vector<int> touched;
    const std::size_t keep = static_cast<std::size_t>(settings_.max_jump_points);
    auto offer = [&](int target, long from_cell, long cell, const std::array<double, 2>& arm1,
                     const std::array<double, 2>& arm2, const Pose& pose) {
      Reservoir& r = found[static_cast<std::size_t>(target)];
      if (r.seen == 0) touched.push_back(target);
      ++r.seen;
      ++stats.jump_points;
      std::size_t slot = r.kept.size();
      if (r.kept.size() >= keep) {
        const std::uint64_t j = random_.below(static_cast<std::uint64_t>(r.seen));
        if (j >= keep) return;
        slot = static_cast<std::size_t>(j);
      }
      JumpPoint jp;
      jp.from_cell = from_cell;
      jp.node = target;
      jp.cell = cell;
      jp.pose = pose;
      for (std::size_t i = 0; i < 2; ++i) {
        const std::array<double, 2>& q = i == 0 ? arm1 : arm2;
        jp.arms[i] = {held_joint_angle(scene_.arms[i], 0, q[0]),
                      held_joint_angle(scene_.arms[i], 1, q[1])};
      }
      if (slot == r.kept.size()) {
        r.kept.push_back(jp);
      } else {
        r.kept[slot] = jp;
      }
    };

    const long first = graph_.member_start[static_cast<std::size_t>(node)];
    const long last = graph_.member_start[static_cast<std::size_t>(node) + 1];
    const long base_cells = static_cast<long>(grid.n) * grid.n * grid.n;
    CgraspSliceCache slice;
    double dir1 = 0.0;  // direction of arm 1's effector from its base, per slice
    long dir1_slice = -1;
    for (long m = first; m < last; ++m) {
      if (((m - first) & 4095) == 0 && !context_.keep_going(0.6, "jump points")) return false;
      const long cell = graph_.members[static_cast<std::size_t>(m)];
      double st = 0.0;
      double ct = 0.0;
      const Pose pose = cgrasp_cell_pose(scene_, grid, cell, slice, st, ct);
      if (dir1_slice != slice.slice) {
        const Vec2 v = slice.effector - scene_.arms[0].base;
        dir1 = dm::atan2(v.y(), v.x());
        dir1_slice = slice.slice;
      }
      // grasp points in the world, and both arms' solutions to each: arm 1's other posture at
      // the point it holds mirrors the cell's about the line from its base; the rest by inverse
      // kinematics
      const std::array<Vec2, 2> gp{grasp_point(scene_.object, pose, 0, st, ct),
                                   grasp_point(scene_.object, pose, 1, st, ct)};
      std::array<std::array<std::array<std::array<double, 2>, 2>, 2>, 2> sol{};  // [arm][pt][e]
      std::array<std::array<bool, 2>, 2> reach{};
      {
        const std::size_t held = static_cast<std::size_t>(grid.pairing[0]);
        const std::array<double, 2> q{wrap_angle(slice.arm1[0]), wrap_angle(slice.arm1[1])};
        sol[0][held] = {q, std::array<double, 2>{wrap_angle(2.0 * dir1 - q[0]), -q[1]}};
        reach[0][held] = true;
      }
      {
        // arm 2 at the point it holds: both branches from the grid's table (float); a jump point
        // kept has its arm 2 solved exactly when it is tried (exact_jump)
        const std::size_t held = static_cast<std::size_t>(grid.pairing[1]);
        const std::array<double, 2> own = grid.arm2_angles(cell);
        const std::array<double, 2> twin_q =
            grid.arm2_angles(cell < base_cells ? cell + base_cells : cell - base_cells);
        const bool plus = cell < base_cells;
        sol[1][held] = {plus ? own : twin_q, plus ? twin_q : own};
        reach[1][held] = true;
      }
      for (std::size_t a = 0; a < 2; ++a) {
        const Arm& arm = scene_.arms[a];
        for (std::size_t pt = 0; pt < 2; ++pt) {
          if (pt == static_cast<std::size_t>(grid.pairing[a])) continue;  // above
          const Ik2Result ik = ik_2link(arm.base, arm.links[0], arm.links[1], gp[pt]);
          reach[a][pt] = ik.count > 0;
          for (std::size_t e = 0; e < 2; ++e) {
            sol[a][pt][e] = {ik.solutions[e].q1, ik.solutions[e].q2};
          }
        }
      }
      for (int q = 0; q < 2; ++q) {
        const CgraspGrid& other = graph_.grids[static_cast<std::size_t>(q)];
        const std::size_t pt1 = static_cast<std::size_t>(other.pairing[0]);
        const std::size_t pt2 = static_cast<std::size_t>(other.pairing[1]);
        if (!reach[0][pt1] || !reach[1][pt2]) continue;
        // in the cell's own grid, arm 1 as the cell has it (e1 = 0) leaves only arm 2's other
        // branch, the other cell of its base, found below without inverse kinematics
        for (std::size_t e1 = q == p ? 1 : 0; e1 < 2; ++e1) {
          const std::array<double, 2>& a1 = sol[0][pt1][e1];
          const double psi = wrap_angle(pose.theta - a1[0] - a1[1]);
          const long target_base = cgrasp_base_at(other, a1, psi);
          for (std::size_t e2 = 0; e2 < 2; ++e2) {
            const std::array<double, 2>& a2 = sol[1][pt2][e2];
            const long target_cell = cgrasp_cell_at_base(other, target_base, a2);
            if (target_cell < 0) continue;
            const int target = graph_.node_of(q, target_cell);
            if (target == node || reached[static_cast<std::size_t>(target)]) continue;
            offer(target, cell, target_cell, a1, a2, pose);
          }
        }
      }
      const long twin = cell < base_cells ? cell + base_cells : cell - base_cells;
      if (grid.state(twin) == CellState::Free) {
        const int target = graph_.node_of(p, twin);
        if (target != node && !reached[static_cast<std::size_t>(target)]) {
          Config t;
          cgrasp_config(scene_, grid, twin, t);
          offer(target, cell, twin, {t.arms[0][0], t.arms[0][1]}, {t.arms[1][0], t.arms[1][1]},
                t.object);
        }
      }
    }

    // successors in order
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
    for (const int target : order) {
      const Reservoir& r = found[static_cast<std::size_t>(target)];
      const int q = graph_.grid_of(target);
      for (const JumpPoint& jp : r.kept) {
        if (!context_.keep_going(0.6, "graph search")) return false;
        ++stats.jump_points_tried;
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
        ++stats.links;
        if (try_goal(target)) return true;
        open_.push(target);
        break;
      }
    }
    return false;
  }

  const Scene& scene_;
  const Validity& validity_;
  const Planner2Settings& settings_;
  PlanContext& context_;
  Graph& graph_;
  Random random_;
  TransitSettings transit_;
  std::queue<int> open_;  // nodes reached, not yet expanded
};

// Wrapped distance in grid steps between two cells' (q1, q2, psi), plus one for a change of
// sub-grid: the best-first search's "simple distance function".
long cell_distance(const CgraspGrid& g, long a, long b) {
  const long n = g.n;
  long d = (a / (n * n * n)) != (b / (n * n * n)) ? 1 : 0;
  for (int axis = 0; axis < 3; ++axis) {
    const long da = a % n;
    const long db = b % n;
    const long diff = std::abs(da - db);
    d += std::min(diff, n - diff);
    a /= n;
    b /= n;
  }
  return d;
}

// The neighbours of a cell a transfer may step to: along each axis both ways, in either
// sub-grid, and the other sub-grid's cell of the same base (cgrasp_adjacent decides).
void neighbours(const CgraspGrid& g, long cell, std::vector<long>& out) {
  out.clear();
  const long n = g.n;
  const long base_cells = n * n * n;
  const long base = cell % base_cells;
  const long k = base % n;
  const long j = (base / n) % n;
  const long i = base / (n * n);
  out.push_back(cell < base_cells ? cell + base_cells : cell - base_cells);
  for (int axis = 0; axis < 3; ++axis) {
    for (int dir = -1; dir <= 1; dir += 2) {
      long ii = i;
      long jj = j;
      long kk = k;
      long& v = axis == 0 ? ii : (axis == 1 ? jj : kk);
      v = (v + dir + n) % n;
      const long nb = (ii * n + jj) * n + kk;
      out.push_back(nb);
      out.push_back(nb + base_cells);
    }
  }
}

struct TransferResult {
  bool found = false;
  long expanded = 0;      // cells expanded, over all rounds
  long rounds = 0;        // searches: one more for each step found blocked
  long steps_tested = 0;  // closed motions between cells tested
};

// A path of cells of one component from the cell of `out.back()` (whose exact configuration is
// already the last waypoint) to `exit_cell`, then on to `exit` when given (an exact configuration
// off the grid). Best-first search by the grid distance over the cells' adjacency, lazily: the
// steps are taken as free until the path is found, then each is tested as a closed motion (see
// ClosedChain); the first blocked step is struck out and the search runs again. Most steps between
// adjacent free cells are free, so few are tested.
TransferResult transfer(const Scene& scene, const ClosedChain& chain, const CgraspGrid& grid,
                        long entry_cell, long exit_cell, const Config* exit, long max_expansions,
                        PlanContext& context, std::vector<Config>& out) {
  TransferResult result;
  struct Entry {
    long priority;
    long order;
    long cell;
    long parent;  // -1: the entry configuration
    bool operator>(const Entry& o) const {
      return priority != o.priority ? priority > o.priority : order > o.order;
    }
  };
  const Config entry = out.back();
  std::set<std::pair<long, long>> blocked;  // steps (from, to) found not free
  std::set<std::pair<long, long>> good;     // and found free
  std::vector<long> next;
  std::vector<Config> scratch;
  // Tests the step from `from` (a configuration, at cell `a`, -1 for the entry) to cell `b`.
  auto step_free = [&](long a, long b, const Config& from, Config& reached) {
    cgrasp_config(scene, grid, b, reached);
    reached = unwrapped_near(reached, from, scene);
    if (good.count({a, b}) != 0) return true;
    ++result.steps_tested;
    if (chain.step_free(from, reached, scratch)) {
      good.insert({a, b});
      return true;
    }
    blocked.insert({a, b});
    return false;
  };
  for (;;) {
    ++result.rounds;
    std::unordered_map<long, long> parent;  // cell -> the cell it was reached from (-1: entry)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    long pushes = 0;
    open.push({cell_distance(grid, entry_cell, exit_cell), pushes++, entry_cell, -1});
    bool reached = false;
    while (!open.empty()) {
      if (!context.keep_going(0.9, "transfer search")) return result;
      const Entry e = open.top();
      open.pop();
      if (parent.count(e.cell) != 0) continue;
      if (result.expanded >= max_expansions) return result;
      ++result.expanded;
      parent.emplace(e.cell, e.parent);
      if (e.cell == exit_cell) {
        reached = true;
        break;
      }
      neighbours(grid, e.cell, next);
      for (const long nb : next) {
        if (parent.count(nb) != 0 || blocked.count({e.cell, nb}) != 0 ||
            !cgrasp_adjacent(grid, e.cell, nb)) {
          continue;
        }
        open.push({cell_distance(grid, nb, exit_cell), pushes++, nb, e.cell});
      }
    }
    if (!reached) return result;
    std::vector<long> cells;
    for (long c = exit_cell; c >= 0; c = parent.at(c)) cells.push_back(c);
    std::reverse(cells.begin(), cells.end());
    // test the steps in order; the first blocked one is struck out
    bool all_free = true;
    Config from = entry;
    long at = -1;
    for (const long c : cells) {
      // each step is a closed motion tested: a path of hundreds takes milliseconds
      if (!context.keep_going(0.9, "transfer search")) return result;
      Config to;
      if (!step_free(at, c, from, to)) {
        if (at < 0) return result;  // the entry's own cell cannot be reached
        all_free = false;
        break;
      }
      from = std::move(to);
      at = c;
    }
    if (!all_free) continue;
    // the last waypoint exact, where a transit starts
    for (std::size_t m = 0; m < cells.size(); ++m) {
      if (!context.keep_going(0.9, "transfer search")) return result;
      Config to;
      cgrasp_config(scene, grid, cells[m], to);
      const bool end = exit == nullptr && m + 1 == cells.size();
      const ChainEnd last = end ? ChainEnd::Exact : ChainEnd::DrawnBack;
      if (!chain.append(unwrapped_near(to, out.back(), scene), out, last)) return result;
    }
    if (exit != nullptr &&
        !chain.append(unwrapped_near(*exit, out.back(), scene), out, ChainEnd::Exact)) {
      return result;
    }
    result.found = true;
    return result;
  }
}

// Whether arm `arm` of `c` has its effector on its grasp point of `pairing`, as the checker asks
// of a transfer's waypoints (grasp_tolerance).
bool holds(const Scene& scene, const Config& c, std::size_t arm, std::array<int, 2> pairing) {
  const double tol = grasp_tolerance(scene);
  const Vec2 e = effector_point(scene.arms[arm], c.arms[arm]);
  return (e - grasp_point(scene.object, c.object, pairing[arm])).norm() <= 0.5 * tol;
}

// A transit found between `stored_from` and its end, moved to start at `from` (the same joint
// values modulo whole turns): every joint shifted by the turns between them.
std::vector<Config> moved_transit(const std::vector<Config>& w, const Config& from) {
  std::vector<Config> out = w;
  const Config& stored = w.front();
  for (Config& c : out) {
    for (std::size_t a = 0; a < 2; ++a) {
      for (std::size_t k = 0; k < c.arms[a].size(); ++k) {
        const double s = stored.arms[a][k];
        c.arms[a][k] = c.arms[a][k] == s ? from.arms[a][k] : c.arms[a][k] + (from.arms[a][k] - s);
      }
    }
    c.object = from.object;
  }
  out.front() = from;
  return out;
}

}  // namespace

Plan plan_planner2(const Scene& scene, const Planner2Settings& settings, PlanContext& context) {
  detail::PlanRun run(scene, "planner2", context);
  Plan& plan = run.plan();

  if (const auto why = broken_assumption(scene)) return run.finish(PlanStatus::InvalidScene, *why);
  if (const auto why = bad_settings(settings)) return run.finish(PlanStatus::Failed, *why);
  if (!context.keep_going(0.0, "cgrasp grid")) return run.stopped("C_grasp grid construction");

  const Validity validity(scene, {}, kPlannerProof);
  // A bar that ends where it starts may need no grasp: first a transit of the arms to their goal;
  // if there is none, the arms may have to carry the bar out of their way and back (the graph).
  switch (run.transit_arms_only(
      validity, detail::transit_settings(settings.transit_step_rad, settings.transit_max_expansions,
                                         settings.transit_shortcuts))) {
    case detail::PlanRun::ArmsOnly::Found:
      return run.certify();
    case detail::PlanRun::ArmsOnly::Stopped:
      return run.stopped("transit search");
    case detail::PlanRun::ArmsOnly::NotFound:
    case detail::PlanRun::ArmsOnly::NotApplicable:
      break;
  }
  Graph graph;
  const std::array<std::array<int, 2>, 2> pairings{{{0, 1}, {1, 0}}};
  double grid_ms = 0.0;
  double components_ms = 0.0;
  for (std::size_t p = 0; p < 2; ++p) {
    // with grasp points symmetric about the bar's middle, the second grid is the first turned
    const double t_build = context.elapsed_ms();
    graph.grids[p] = p == 1 && cgrasp_pairings_mirror(scene, settings.cgrasp)
                         ? cgrasp_mirrored(graph.grids[0], context)
                         : build_cgrasp(scene, validity, pairings[p], settings.cgrasp, context);
    const CgraspGrid& g = graph.grids[p];
    if (g.status == PlanStatus::InvalidScene)
      return run.finish(PlanStatus::InvalidScene, g.message);
    if (g.status != PlanStatus::Solved) return run.stopped("C_grasp grid construction");
    // the grid's time is all of the build but the grouping (its memory included)
    grid_ms += context.elapsed_ms() - t_build - g.components_ms;
    components_ms += g.components_ms;
    const std::string key = p == 0 ? "p01" : "p10";
    plan.stats["components_" + key] = static_cast<double>(g.component_sizes.size());
    plan.stats["free_cells_" + key] = static_cast<double>(g.free_cells);
    plan.stats["largest_component_" + key] =
        g.component_sizes.empty() ? 0.0
                                  : static_cast<double>(*std::max_element(g.component_sizes.begin(),
                                                                          g.component_sizes.end()));
    plan.stats["collision_checks_" + key] = static_cast<double>(g.collision_checks);
  }
  const double t_index = context.elapsed_ms();
  if (!index_members(graph, context)) return run.stopped("C_grasp grid construction");
  components_ms += context.elapsed_ms() - t_index;  // the nodes' cells, listed
  plan.stats["grid_ms"] = grid_ms;
  plan.stats["components_ms"] = components_ms;
  plan.stats["components"] = graph.components;

  const double t_graph = context.elapsed_ms();
  Search search(scene, validity, settings, context, graph);
  const bool found = search.run();
  plan.stats["graph_ms"] = context.elapsed_ms() - t_graph;
  plan.stats["nodes_reached"] = static_cast<double>(search.reached_count());
  plan.stats["nodes_expanded"] = static_cast<double>(search.stats.nodes_expanded);
  plan.stats["links"] = static_cast<double>(search.stats.links + (found ? 1 : 0));
  plan.stats["jump_points"] = static_cast<double>(search.stats.jump_points);
  plan.stats["jump_points_tried"] = static_cast<double>(search.stats.jump_points_tried);
  plan.stats["transit_searches"] = static_cast<double>(search.stats.transit_searches);
  plan.stats["transit_expansions"] = static_cast<double>(search.stats.transit_expansions);
  if (context.stop_status() != PlanStatus::Solved) return run.stopped("graph search");
  if (!found) {
    std::vector<int> goal_nodes;
    for (const Anchor& a : search.goal_anchors) {
      if (std::find(goal_nodes.begin(), goal_nodes.end(), a.node) == goal_nodes.end()) {
        goal_nodes.push_back(a.node);
      }
    }
    std::vector<int> start_nodes;
    for (const Anchor& a : search.start_anchors) {
      if (std::find(start_nodes.begin(), start_nodes.end(), a.node) == start_nodes.end()) {
        start_nodes.push_back(a.node);
      }
    }
    std::string m = "no path in the manipulation graph: ";
    if (start_nodes.empty()) {
      m += "no free grasp of the bar at its start pose lies in a component of C_grasp";
    } else if (goal_nodes.empty()) {
      m += "no free grasp of the bar at its goal pose lies in a component of C_grasp";
    } else {
      m += "the start reached ";
      m += std::to_string(search.reached_count());
      m += " of ";
      m += std::to_string(graph.components);
      m += " components (its grasps lie in ";
      m += std::to_string(start_nodes.size());
      m += "), the goal's grasps lie in ";
      m += std::to_string(goal_nodes.size());
      m += goal_nodes.size() == 1 ? " component" : " components";
      m += " and the goal was not reached from any";
    }
    return run.finish(PlanStatus::Failed, m);
  }

  // The node path, start to goal, then the segments.
  std::vector<int> nodes;
  for (int n = search.goal_from; n >= 0;
       n = search.reached[static_cast<std::size_t>(n)]->previous) {
    nodes.push_back(n);
  }
  std::reverse(nodes.begin(), nodes.end());
  const double t_transfer = context.elapsed_ms();
  long transfer_expansions = 0;
  Config arms_now = scene.start;
  auto add_transit = [&](const std::vector<Config>& stored, std::array<int, 2> pairing) {
    std::vector<Config> w = moved_transit(stored, arms_now);
    if (same_joints(w.front(), w.back()) && w.size() <= 2) return;
    PlanSegment seg;
    const bool still0 = same_arm(w.front(), w.back(), 0);
    const bool still1 = same_arm(w.front(), w.back(), 1);
    // one arm's transit when the other holds the bar and the moving arm leaves and regains its
    // grasp point: the spec's one_arm_transit; else (to or from an arm off the bar) two arms'
    const std::size_t mover = still0 ? 1 : 0;
    const bool one_arm = (still0 != still1) && holds(scene, w.front(), 1 - mover, pairing) &&
                         holds(scene, w.front(), mover, pairing) &&
                         holds(scene, w.back(), mover, pairing);
    seg.kind = one_arm ? SegmentKind::OneArmTransit : SegmentKind::TwoArmTransit;
    if (seg.kind == SegmentKind::OneArmTransit) {
      seg.arm = static_cast<int>(mover);
      seg.pairing = pairing;
    }
    seg.waypoints = std::move(w);
    arms_now = seg.waypoints.back();
    plan.segments.push_back(std::move(seg));
  };
  for (std::size_t s = 0; s < nodes.size(); ++s) {
    const int node = nodes[s];
    const Reach& in = *search.reached[static_cast<std::size_t>(node)];
    const int p = graph.grid_of(node);
    const CgraspGrid& grid = graph.grids[static_cast<std::size_t>(p)];
    // a one-arm transit keeps the holding arm on its point: the pairing of both sides
    add_transit(in.transit, grid.pairing);
    const bool last = s + 1 == nodes.size();
    const long exit_cell = last ? search.goal_link->from_cell
                                : search.reached[static_cast<std::size_t>(nodes[s + 1])]->from_cell;
    const Config* exit = last ? &search.goal_link->from : nullptr;
    PlanSegment seg;
    seg.kind = SegmentKind::Transfer;
    seg.pairing = grid.pairing;
    seg.waypoints.push_back(arms_now);
    const TransferResult r =
        transfer(scene, chain_of(scene, validity, grid.pairing), grid, in.entry.cell, exit_cell,
                 exit, settings.max_transfer_expansions, context, seg.waypoints);
    transfer_expansions += r.expanded;
    if (!r.found) {
      plan.stats["transfer_expansions"] = static_cast<double>(transfer_expansions);
      if (context.stop_status() != PlanStatus::Solved) return run.stopped("transfer search");
      std::string m = "no transfer path inside component ";
      m += std::to_string(node);
      m += " from ";
      m += pose_text(in.entry.config.object);
      m += " after ";
      m += std::to_string(r.expanded);
      m += " expansions";
      return run.finish(PlanStatus::Failed, m);
    }
    if (seg.waypoints.size() >= 2) {
      arms_now = seg.waypoints.back();
      plan.segments.push_back(std::move(seg));
    }
  }
  add_transit(search.goal_link->transit,
              graph.grids[static_cast<std::size_t>(graph.grid_of(nodes.back()))].pairing);
  plan.stats["transfer_ms"] = context.elapsed_ms() - t_transfer;
  plan.stats["transfer_expansions"] = static_cast<double>(transfer_expansions);
  plan.stats["components_used"] = static_cast<double>(nodes.size());

  return run.certify();
}

}  // namespace dualarm
