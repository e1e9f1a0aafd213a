#include "dualarm/cgrasp.h"

#include "dualarm/detmath.h"
#include "dualarm/kinematics.h"
#include "search.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

// rad, slack on the closeness and glue bounds for the float storage of arm 2's angles
constexpr double kAngleSlack = 1e-6;

// Largest grid: cell indices (and 1.5 times them, in the arm-2 table) fit a 32-bit long.
constexpr double kMaxCells = 1073741824.0;  // 2^30
// The passes over every cell poll the context once per 65536 cells (well under a millisecond).
constexpr long kCellsPerPoll = 65535;  // a mask: polls where (cell & mask) == 0

struct CellCoords {
  int branch = 0;
  int i = 0;
  int j = 0;
  int k = 0;
};

CellCoords decode(const CgraspGrid& g, long cell) {
  CellCoords c;
  const long n = g.n;
  c.k = static_cast<int>(cell % n);
  cell /= n;
  c.j = static_cast<int>(cell % n);
  cell /= n;
  c.i = static_cast<int>(cell % n);
  c.branch = static_cast<int>(cell / n);
  return c;
}

double grid_angle(const CgraspGrid& g, int index) {
  return wrap_angle(static_cast<double>(index) * g.step);
}

// The bar pose with grasp point `g` on `effector` and direction theta.
// `s` and `c` get sin and cos of theta, for the bar's other points at that pose.
Pose bar_pose(const Bar& bar, int g, const Vec2& effector, double theta, double& s, double& c) {
  const Vec2& p = bar.grasp_points[static_cast<std::size_t>(g)];
  dm::sincos(theta, s, c);
  return {effector.x() - (c * p.x() - s * p.y()), effector.y() - (s * p.x() + c * p.y()), theta};
}

using detail::wrapped_index;

int nearest_index(const CgraspGrid& g, double a) {
  return wrapped_index(static_cast<int>(std::lround(wrap_angle(a) / g.step)), g.n);
}

bool in_glue(const CgraspGrid& g, long base) {
  const double c = g.arm2_elbow(base);
  return c <= g.glue_rad + kAngleSlack || c >= kPi - g.glue_rad - kAngleSlack;
}

bool arm2_close(const CgraspGrid& g, const std::array<double, 2>& a,
                const std::array<double, 2>& b) {
  const double bound = g.closeness_rad + kAngleSlack;
  return std::abs(wrap_angle(a[0] - b[0])) <= bound && std::abs(wrap_angle(a[1] - b[1])) <= bound;
}

// Adjacency of two free cells already known to be neighbours (or one base cell's two branches).
bool close_and_glued(const CgraspGrid& g, long a, long b) {
  const long base_cells = static_cast<long>(g.n) * g.n * g.n;
  const long base_a = a % base_cells;
  const long base_b = b % base_cells;
  if (a / base_cells != b / base_cells && !(in_glue(g, base_a) && in_glue(g, base_b))) {
    return false;
  }
  return arm2_close(g, g.arm2_angles(a), g.arm2_angles(b));
}

int find_root(std::vector<std::int32_t>& parent, std::int32_t x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    const std::int32_t up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    parent[static_cast<std::size_t>(x)] = up;  // path halving
    x = up;
  }
  return x;
}

void unite(std::vector<std::int32_t>& parent, std::int32_t a, std::int32_t b) {
  const std::int32_t ra = find_root(parent, a);
  const std::int32_t rb = find_root(parent, b);
  if (ra == rb) return;
  // the smaller index becomes the root: the same forest on every run
  parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
}

CgraspGrid refuse(CgraspGrid g, std::string message) {
  g.status = PlanStatus::InvalidScene;
  g.message = std::move(message);
  return g;
}

// Why the scene or the settings cannot have a C_grasp grid, if they cannot; else its steps.
std::optional<std::string> unusable(const Scene& scene, std::array<int, 2> pairing,
                                    const CgraspSettings& settings, GraspGridSteps& steps) {
  if (scene.arms_layer != ArmsLayer::Same) {
    return "C_grasp needs the arms in the bar's plane (arms_layer \"same\")";
  }
  for (const Arm& arm : scene.arms) {
    if (arm.joints() != 2) {
      return "C_grasp needs two 2-link arms; arm '" + arm.name + "' has " +
             std::to_string(arm.joints()) + " links";
    }
  }
  if (!(pairing == std::array<int, 2>{0, 1} || pairing == std::array<int, 2>{1, 0})) {
    return "grasp pairing must be {0, 1} or {1, 0}";
  }
  std::string why;
  const std::optional<GraspGridSteps> s = grasp_grid_steps(settings, 4, 4096, why);
  if (!s) return why;
  const double n3 = 2.0 * std::pow(static_cast<double>(s->n), 3.0);
  if (!(n3 <= static_cast<double>(settings.max_cells))) {
    return "a C_grasp grid of " + std::to_string(s->n) +
           " cells per turn has more than max_cells (" + std::to_string(settings.max_cells) +
           ") cells";
  }
  // 1.5 * cells must index the arm-2 table with a 32-bit long (wasm), whatever max_cells says
  if (n3 > kMaxCells) {
    return "a C_grasp grid of " + std::to_string(s->n) +
           " cells per turn has more cells than can be indexed (2^30)";
  }
  steps = *s;
  return std::nullopt;
}

// False, with the grid's status saying so, when the context says stop.
bool keep_going(CgraspGrid& g, PlanContext& context, double fraction, const char* phase,
                const char* message) {
  if (context.keep_going(fraction, phase)) return true;
  g.status = context.stop_status();
  g.message = message;
  return false;
}

constexpr const char* kStoppedTesting = "stopped while testing the C_grasp cells";
constexpr const char* kStoppedGrouping = "stopped while grouping the C_grasp cells";

// Tests the cells of the grid being built, slice by slice: a slice (i, j) is arm 1's joint
// angles, its cells k the bar's angle psi, each with arm 2's two IK branches.
struct CellTester {
  const Scene& scene;
  const Validity& validity;
  const CgraspGrid& g;
  CgraspCells& d;
  std::array<int, 2> pairing;
  long base_cells = 0;
  std::array<ArmPoints, 2> points{};
  // ik_2link's reach, with its default tolerance
  double reach_inner = 0.0;
  double reach_outer = 0.0;

  void mark_unreachable(long base) {
    d.state[static_cast<std::size_t>(base)] = CellState::Unreachable;
    d.state[static_cast<std::size_t>(base_cells + base)] = CellState::Unreachable;
  }

  void test_slice(int i, int j, long& collision_checks) {
    const Arm& arm1 = scene.arms[0];
    const int n = g.n;
    const std::array<double, 2> q1{held_joint_angle(arm1, 0, grid_angle(g, i)),
                                   held_joint_angle(arm1, 1, grid_angle(g, j))};
    if (!joints_within_limits(arm1, q1)) return;  // the slice stays blocked
    forward_kinematics(arm1, q1, points[0]);      // shared by the whole slice
    const double phi = q1[0] + q1[1];
    // Arm 1 against the wall and the obstacles does not depend on psi or arm 2: tested once
    // for the slice, which is blocked without further tests when it collides.
    const bool arm1_blocked = !validity.is_arm_clear_of_scene(0, points[0]);
    for (int k = 0; k < n; ++k) {
      const long base = (static_cast<long>(i) * n + j) * n + k;
      test_cell(base, phi + grid_angle(g, k), arm1_blocked, collision_checks);
    }
  }

  // The cell `base` of both branches, the bar at angle theta.
  void test_cell(long base, double theta, bool arm1_blocked, long& collision_checks) {
    const Arm& arm2 = scene.arms[1];
    // one sine and cosine of the bar's angle serve its pose, its axis and arm 2's target
    double st = 0.0;
    double ct = 0.0;
    const Pose pose = bar_pose(scene.object, pairing[0], points[0].effector(), theta, st, ct);
    const Vec2 target = grasp_point(scene.object, pose, pairing[1], st, ct);
    // ik_2link's own test of reach, before its trigonometry: a cell out of reach is
    // unreachable, one whose arm 1 or bar collides is blocked without solving arm 2
    const double reach = (target - arm2.base).norm();
    if (!(reach >= reach_inner && reach <= reach_outer)) {
      mark_unreachable(base);
      return;
    }
    // the bar's own pairs, once for both branches
    const Segment axis = bar_segment(scene.object, pose, st, ct);
    if (arm1_blocked || !validity.is_bar_free(axis)) return;
    const Ik2Result ik = ik_2link(arm2.base, arm2.links[0], arm2.links[1], target);
    if (ik.count == 0) {  // not after the test above; kept for safety
      mark_unreachable(base);
      return;
    }
    bool any_free = false;
    for (int b = 0; b < 2; ++b) {
      const Ik2& s = ik.solutions[static_cast<std::size_t>(b)];
      const std::array<double, 2> q2{held_joint_angle(arm2, 0, s.q1),
                                     held_joint_angle(arm2, 1, s.q2)};
      if (!joints_within_limits(arm2, q2)) continue;
      forward_kinematics(arm2, q2, points[1]);
      ++collision_checks;
      if (validity.are_arms_free(points, axis, true)) {
        d.state[static_cast<std::size_t>(b * base_cells + base)] = CellState::Free;
        any_free = true;
      }
    }
    if (any_free) {  // bases come in increasing order: the arm-2 table stays in rank order
      d.base_bits[static_cast<std::size_t>(base >> 6)] |= std::uint64_t{1} << (base & 63);
      d.arm2.push_back(static_cast<float>(ik.solutions[0].q1));
      d.arm2.push_back(static_cast<float>(ik.solutions[1].q1));
      d.arm2.push_back(static_cast<float>(ik.solutions[0].q2));
    }
  }
};

// Every cell's state, and the bases with a free cell (their arm-2 angles stored in order).
bool test_cells(const Scene& scene, const Validity& validity, std::array<int, 2> pairing,
                CgraspGrid& g, CgraspCells& d, PlanContext& context) {
  const int n = g.n;
  const long base_cells = static_cast<long>(n) * n * n;
  d.state.assign(static_cast<std::size_t>(2 * base_cells), CellState::Blocked);
  d.base_bits.assign(static_cast<std::size_t>((base_cells + 63) / 64), 0);
  const Arm& arm2 = scene.arms[1];
  CellTester tester{scene,
                    validity,
                    g,
                    d,
                    pairing,
                    base_cells,
                    {},
                    std::abs(arm2.links[0] - arm2.links[1]) - 1e-12,
                    arm2.links[0] + arm2.links[1] + 1e-12};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double fraction = 0.8 * static_cast<double>(i * n + j) / static_cast<double>(n * n);
      if (!keep_going(g, context, fraction, "cgrasp grid", kStoppedTesting)) return false;
      tester.test_slice(i, j, g.collision_checks);
    }
  }
  return true;
}

// The ranks of the bits, block by block.
std::vector<std::uint32_t> block_ranks(const std::vector<std::uint64_t>& bits) {
  std::vector<std::uint32_t> rank(bits.size(), 0);
  for (std::size_t b = 1; b < bits.size(); ++b) {
    rank[b] = rank[b - 1] + CgraspCells::ones(bits[b - 1]);
  }
  return rank;
}

// The ranks of the bases, the bits of the free cells and their ranks, and the cells' counts.
bool index_cells(CgraspGrid& g, CgraspCells& d, PlanContext& context) {
  const long cells = static_cast<long>(d.state.size());
  d.base_rank = block_ranks(d.base_bits);
  d.free_bits.assign(static_cast<std::size_t>((cells + 63) / 64), 0);
  for (long c = 0; c < cells; ++c) {
    if ((c & kCellsPerPoll) == 0 && !keep_going(g, context, 0.8, "cgrasp grid", kStoppedTesting)) {
      return false;
    }
    if (d.state[static_cast<std::size_t>(c)] == CellState::Free) {
      d.free_bits[static_cast<std::size_t>(c >> 6)] |= std::uint64_t{1} << (c & 63);
    }
  }
  d.free_rank = block_ranks(d.free_bits);
  for (const CellState s : d.state) {
    if (s == CellState::Free) ++g.free_cells;
    if (s == CellState::Blocked) ++g.blocked_cells;
    if (s == CellState::Unreachable) ++g.unreachable_cells;
  }
  return true;
}

// Union-find over the free cells, each joined to its +1 neighbour along every axis (in both
// sub-grids) and, from branch 0, to its own base cell in branch 1.
// The forest is over the free cells alone, numbered in cell order (their rank): the smaller
// number becomes the root, so a component's root is its first cell, as over all cells.
bool join_neighbours(CgraspGrid& g, const CgraspCells& d, std::vector<std::int32_t>& parent,
                     PlanContext& context) {
  const int n = g.n;
  const long base_cells = static_cast<long>(n) * n * n;
  auto is_free = [&](long c) { return d.state[static_cast<std::size_t>(c)] == CellState::Free; };
  auto number = [&](long c) {
    return static_cast<std::int32_t>(CgraspCells::rank(d.free_bits, d.free_rank, c));
  };
  auto join = [&](long a, long c) { unite(parent, number(a), number(c)); };
  // Arm 2's angles of a cell from its base cell and branch, and whether it is in the glue: the
  // same as close_and_glued, with the indices known (no divisions in the loop).
  auto angles = [&](long base, int branch) {
    const double q1 = d.arm2_at(base, branch);
    const double c = d.arm2_at(base, 2);
    return std::array<double, 2>{q1, branch == 1 ? -c : c};
  };
  for (int b = 0; b < 2; ++b) {
    for (int i = 0; i < n; ++i) {
      const double fraction = 0.8 + 0.2 * static_cast<double>(b * n + i) / (2.0 * n);
      if (!keep_going(g, context, fraction, "cgrasp components", kStoppedGrouping)) return false;
      for (int j = 0; j < n; ++j) {
        for (int k = 0; k < n; ++k) {
          const long base_a = (static_cast<long>(i) * n + j) * n + k;
          const long a = b * base_cells + base_a;
          if (!is_free(a)) continue;
          const std::array<double, 2> qa = angles(base_a, b);
          const bool glue_a = in_glue(g, base_a);
          const std::array<long, 3> next{
              (static_cast<long>(wrapped_index(i + 1, n)) * n + j) * n + k,
              (static_cast<long>(i) * n + wrapped_index(j + 1, n)) * n + k,
              (static_cast<long>(i) * n + j) * n + wrapped_index(k + 1, n)};
          for (const long base_c : next) {
            for (int nb = 0; nb < 2; ++nb) {
              const long c = nb * base_cells + base_c;
              if (c == a || !is_free(c)) continue;
              if (nb != b && !(glue_a && in_glue(g, base_c))) continue;
              if (arm2_close(g, qa, angles(base_c, nb))) {
                join(a, c);
              }
            }
          }
          if (b == 0 && glue_a) {
            const long c = base_cells + base_a;
            if (is_free(c) && arm2_close(g, qa, angles(base_a, 1))) {
              join(a, c);
            }
          }
        }
      }
    }
  }
  return true;
}

// The free cells' components, with ids in order of each component's first cell.
bool group_components(CgraspGrid& g, CgraspCells& d, PlanContext& context) {
  const std::int32_t free_count = static_cast<std::int32_t>(g.free_cells);
  std::vector<std::int32_t> parent(static_cast<std::size_t>(free_count));
  for (std::int32_t x = 0; x < free_count; ++x) parent[static_cast<std::size_t>(x)] = x;
  if (!join_neighbours(g, d, parent, context)) return false;
  std::vector<std::int32_t> label(static_cast<std::size_t>(free_count), -1);
  d.free_component.assign(static_cast<std::size_t>(free_count), -1);
  for (std::int32_t x = 0; x < free_count; ++x) {  // the free cells in cell order
    if ((x & kCellsPerPoll) == 0 &&
        !keep_going(g, context, 1.0, "cgrasp components", kStoppedGrouping)) {
      return false;
    }
    std::int32_t& root = label[static_cast<std::size_t>(find_root(parent, x))];
    if (root < 0) {
      root = static_cast<std::int32_t>(g.component_sizes.size());
      g.component_sizes.push_back(0);
    }
    d.free_component[static_cast<std::size_t>(x)] = root;
    ++g.component_sizes[static_cast<std::size_t>(root)];
  }
  return true;
}

}  // namespace

std::array<double, 2> CgraspGrid::arm2_angles(long cell) const {
  const long base_cells = static_cast<long>(n) * n * n;
  const long base = stored(cell % base_cells);
  const bool minus = cell >= base_cells;
  const std::size_t at =
      3 * static_cast<std::size_t>(CgraspCells::rank(data->base_bits, data->base_rank, base));
  const double q1 = data->arm2[at + (minus ? 1 : 0)];
  const double c = data->arm2[at + 2];
  return {q1, minus ? -c : c};
}

CgraspGrid build_cgrasp(const Scene& scene, const Validity& validity, std::array<int, 2> pairing,
                        const CgraspSettings& settings, PlanContext& context) {
  CgraspGrid g;
  g.pairing = pairing;
  GraspGridSteps steps;
  if (const auto why = unusable(scene, pairing, settings, steps)) return refuse(g, *why);
  assert(validity.scene == &scene);

  g.n = steps.n;
  g.step = steps.step_rad;
  g.closeness_rad = steps.closeness_rad;
  g.glue_rad = steps.glue_rad;
  auto storage = std::make_shared<CgraspCells>();
  CgraspCells& d = *storage;
  g.data = storage;  // read through g as it fills (psi_shift is 0)

  const double t0 = context.elapsed_ms();
  if (!test_cells(scene, validity, pairing, g, d, context)) return g;
  if (!index_cells(g, d, context)) return g;
  const double t1 = context.elapsed_ms();
  g.grid_ms = t1 - t0;

  if (!group_components(g, d, context)) return g;
  g.components_ms = context.elapsed_ms() - t1;
  g.status = PlanStatus::Solved;
  return g;
}

bool cgrasp_pairings_mirror(const Scene& scene, const CgraspSettings& settings) {
  const Vec2& p0 = scene.object.grasp_points[0];
  const Vec2& p1 = scene.object.grasp_points[1];
  return settings.cells_per_turn % 2 == 0 && p1.x() == -p0.x() && p1.y() == -p0.y();
}

CgraspGrid cgrasp_mirrored(const CgraspGrid& grid01, PlanContext& context) {
  CgraspGrid g = grid01;  // shares the cells
  (void)context;
  g.pairing = {1, 0};
  g.psi_shift = (grid01.psi_shift + grid01.n / 2) % std::max(grid01.n, 1);
  g.collision_checks = 0;
  g.grid_ms = 0.0;
  g.components_ms = 0.0;
  return g;
}

Pose cgrasp_cell_pose(const Scene& scene, const CgraspGrid& grid, long cell,
                      CgraspSliceCache& cache, double& s, double& c) {
  assert(cell >= 0 && cell < grid.cells());
  const CellCoords at = decode(grid, cell);
  const long slice = cell / grid.n;
  if (cache.slice != slice) {
    const Arm& arm1 = scene.arms[0];
    cache.arm1 = {held_joint_angle(arm1, 0, grid_angle(grid, at.i)),
                  held_joint_angle(arm1, 1, grid_angle(grid, at.j))};
    cache.effector = forward_kinematics(arm1, cache.arm1).effector();
    cache.slice = slice;
  }
  return bar_pose(scene.object, grid.pairing[0], cache.effector,
                  cache.arm1[0] + cache.arm1[1] + grid_angle(grid, at.k), s, c);
}

bool cgrasp_config(const Scene& scene, const CgraspGrid& grid, long cell, Config& out) {
  CgraspSliceCache cache;
  double s = 0.0;
  double c = 0.0;
  out.object = cgrasp_cell_pose(scene, grid, cell, cache, s, c);
  out.arms[0] = {cache.arm1[0], cache.arm1[1]};
  const Arm& arm2 = scene.arms[1];
  const Ik2Result ik = ik_2link(arm2.base, arm2.links[0], arm2.links[1],
                                grasp_point(scene.object, out.object, grid.pairing[1], s, c));
  if (ik.count == 0) return false;
  const long branch = cell / (static_cast<long>(grid.n) * grid.n * grid.n);
  const Ik2& sol = ik.solutions[static_cast<std::size_t>(branch)];
  out.arms[1] = {held_joint_angle(arm2, 0, sol.q1), held_joint_angle(arm2, 1, sol.q2)};
  return true;
}

bool cgrasp_adjacent(const CgraspGrid& grid, long a, long b) {
  if (a == b || a < 0 || b < 0 || a >= grid.cells() || b >= grid.cells()) return false;
  if (grid.state(a) != CellState::Free || grid.state(b) != CellState::Free) {
    return false;
  }
  const CellCoords x = decode(grid, a);
  const CellCoords y = decode(grid, b);
  const std::array<int, 3> dx{x.i, x.j, x.k};
  const std::array<int, 3> dy{y.i, y.j, y.k};
  int moved = 0;
  for (std::size_t m = 0; m < 3; ++m) {
    if (dx[m] == dy[m]) continue;
    const bool step =
        wrapped_index(dx[m] + 1, grid.n) == dy[m] || wrapped_index(dy[m] + 1, grid.n) == dx[m];
    if (!step) return false;
    ++moved;
  }
  if (moved > 1 || (moved == 0 && x.branch == y.branch)) return false;
  return close_and_glued(grid, a, b);
}

long cgrasp_base_at(const CgraspGrid& grid, const std::array<double, 2>& arm1, double psi) {
  if (grid.status != PlanStatus::Solved) return -1;
  return grid.index(0, nearest_index(grid, arm1[0]), nearest_index(grid, arm1[1]),
                    nearest_index(grid, psi));
}

long cgrasp_cell_at_base(const CgraspGrid& grid, long base, const std::array<double, 2>& arm2) {
  if (base < 0) return -1;
  const long base_cells = static_cast<long>(grid.n) * grid.n * grid.n;
  const std::array<double, 2> own{wrap_angle(arm2[0]), wrap_angle(arm2[1])};
  for (int b = 0; b < 2; ++b) {
    const long id = b * base_cells + base;
    if (grid.state(id) != CellState::Free) continue;
    if (arm2_close(grid, own, grid.arm2_angles(id))) return id;
  }
  return -1;
}

long cgrasp_cell_at(const CgraspGrid& grid, const std::array<double, 2>& arm1, double psi,
                    const std::array<double, 2>& arm2) {
  return cgrasp_cell_at_base(grid, cgrasp_base_at(grid, arm1, psi), arm2);
}

int cgrasp_component_of(const Scene& scene, const Validity& validity, const CgraspGrid& grid,
                        const Config& c, long* cell, double grasp_tol_m) {
  if (grid.status != PlanStatus::Solved) return -1;
  if (c.arms[0].size() != 2 || c.arms[1].size() != 2) return -1;
  for (std::size_t a = 0; a < 2; ++a) {
    const Vec2 e = effector_point(scene.arms[a], c.arms[a]);
    const Vec2 gp = grasp_point(scene.object, c.object, grid.pairing[a]);
    if (!((e - gp).norm() <= grasp_tol_m)) return -1;
  }
  if (!validity.is_free(c)) return -1;
  const double q1 = c.arms[0][0];
  const double q2 = c.arms[0][1];
  const double psi = c.object.theta - q1 - q2;
  const std::array<double, 2> own{wrap_angle(c.arms[1][0]), wrap_angle(c.arms[1][1])};
  const std::array<double, 3> angles{q1, q2, psi};
  std::array<int, 3> centre{};
  for (std::size_t m = 0; m < 3; ++m) centre[m] = nearest_index(grid, angles[m]);
  long best = -1;
  double best_distance = 0.0;
  for (int b = 0; b < 2; ++b) {
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        for (int dk = -1; dk <= 1; ++dk) {
          const std::array<int, 3> idx{wrapped_index(centre[0] + di, grid.n),
                                       wrapped_index(centre[1] + dj, grid.n),
                                       wrapped_index(centre[2] + dk, grid.n)};
          const long id = grid.index(b, idx[0], idx[1], idx[2]);
          if (grid.state(id) != CellState::Free) continue;
          const std::array<double, 2> other = grid.arm2_angles(id);
          if (!arm2_close(grid, own, other)) continue;
          double d =
              std::abs(wrap_angle(own[0] - other[0])) + std::abs(wrap_angle(own[1] - other[1]));
          for (std::size_t m = 0; m < 3; ++m) {
            d += std::abs(wrap_angle(angles[m] - grid_angle(grid, idx[m])));
          }
          if (best < 0 || d < best_distance || (d == best_distance && id < best)) {
            best = id;
            best_distance = d;
          }
        }
      }
    }
  }
  if (best < 0) return -1;
  if (cell != nullptr) *cell = best;
  return grid.component(best);
}

}  // namespace dualarm
