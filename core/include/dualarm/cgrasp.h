#pragma once
/// C_grasp for one grasp pairing, discretised as in section 5 of Koga and Latombe (Planner 2):
/// the first layer of Planner 2, not a planner. Arms in the bar's plane ("same" layer), two 2-link
/// arms, joint limits allowed. A 3-D grid over arm 1's joint angles (q1, q2) and the passive angle
/// psi at arm 1's contact with the bar (the bar's direction less arm 1's last link's direction):
/// each cell fixes arm 1 and the bar, and arm 2 takes its two inverse-kinematics solutions for the
/// other grasp point, one sub-grid per elbow branch (+1, -1). The sub-grids are glued where arm 2's
/// links are almost aligned. Every cell is tested by Validity (the checker's exact collision model
/// and joint limits). Free cells are grouped into connected components by union-find with the
/// paper's adjacency: axis neighbours (angles wrap) in one sub-grid, or across the glue, whose
/// arm-2 joint angles are close (grasp_grid_options.h).
///
/// What the next layer (the manipulation graph: components as nodes, links by jump points and
/// 4-D transit searches; transfer paths by best-first search inside a component) needs from this:
/// the component of every cell (`component`), their sizes, each cell's configuration
/// (`cgrasp_config`), the adjacency (`cgrasp_adjacent`, to search a component's cells), and the
/// component a given configuration falls in (`cgrasp_component_of`, for the start, the goal and
/// the ends of transit paths). Jump points are configurations of two components with one bar pose:
/// the next layer solves the arms' inverse kinematics at a cell's bar pose and maps the results.
///
/// Settings that are the paper's choices: 3 degrees per axis (120 cells per turn), the glue at one
/// increment. Closeness is the paper's measure (arm 2's joint angles, in increments) at 3 rather
/// than its "about one" (see grasp_grid_options.h). The cell bound is this project's.

#include "dualarm/grasp_grid_options.h"
#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dualarm {

// The grid options: the angles q1, q2 and psi; closeness on arm 2's joints; glue at its elbow.
struct CgraspSettings : GraspGridOptions {
  long max_cells = 16'000'000;  // bound on 2 n^3 cells for n per turn, the work and the memory
};

enum class CellState : std::uint8_t { Unreachable, Blocked, Free };

/// The cells of a grid, shared with the grid of pairing {1, 0} when it is the mirror of {0, 1}'s.
/// Only the state is kept per cell; the rest per free cell (components) or per base cell with a
/// free cell (arm 2's angles), found by rank over a bit per cell: a few bytes a cell in all, so
/// that a grid of millions of cells is quick to allocate and stays in cache.
struct CgraspCells {
  std::vector<CellState> state;  // per cell
  // free cells: a bit each, and the number of free cells before each block of 64
  std::vector<std::uint64_t> free_bits;
  std::vector<std::uint32_t> free_rank;
  std::vector<std::int32_t> free_component;  // per free cell, in cell order
  // base cells (i, j, k) with a free cell in either sub-grid, likewise
  std::vector<std::uint64_t> base_bits;
  std::vector<std::uint32_t> base_rank;
  std::vector<float> arm2;  // per such base cell: arm 2's q1 (elbow +1), q1 (elbow -1), |q2|

  /// The number of set bits before `index`.
  static std::uint32_t rank(const std::vector<std::uint64_t>& bits,
                            const std::vector<std::uint32_t>& ranks, long index) {
    const std::size_t block = static_cast<std::size_t>(index >> 6);
    const std::uint64_t below = bits[block] & ((std::uint64_t{1} << (index & 63)) - 1);
    return ranks[block] + ones(below);
  }
  /// Set bits of x, in a dozen operations: std::popcount calls a library routine on x86-64
  /// builds without a popcnt instruction (the default target).
  static std::uint32_t ones(std::uint64_t x) {
    x = x - ((x >> 1) & 0x5555555555555555ULL);
    x = (x & 0x3333333333333333ULL) + ((x >> 2) & 0x3333333333333333ULL);
    x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0FULL;
    return static_cast<std::uint32_t>((x * 0x0101010101010101ULL) >> 56);
  }
  std::int32_t component_at(long stored) const {
    if (state[static_cast<std::size_t>(stored)] != CellState::Free) return -1;
    return free_component[rank(free_bits, free_rank, stored)];
  }
  /// Arm 2's value `m` (0, 1: q1 of each elbow; 2: |q2|) at a base cell with a free cell.
  float arm2_at(long stored_base, int m) const {
    return arm2[3 * static_cast<std::size_t>(rank(base_bits, base_rank, stored_base)) +
                static_cast<std::size_t>(m)];
  }
};

/// The grid of one pairing. Cell index: ((branch * n + i) * n + j) * n + k, branch 0 for arm 2's
/// elbow +1 and 1 for elbow -1; i, j, k index q1, q2, psi at the angle wrap_angle(index * step).
struct CgraspGrid {
  PlanStatus status = PlanStatus::Failed;  // Solved when complete; else why it is not
  std::string message;                     // the reason when not Solved
  std::array<int, 2> pairing{0, 1};        // arm i holds grasp point pairing[i]
  int n = 0;                               // cells per axis
  double step = 0.0;                       // rad
  double closeness_rad = 0.0;
  double glue_rad = 0.0;
  std::shared_ptr<const CgraspCells> data;  // the cells, stored with psi's index shifted
  int psi_shift = 0;                        // cell k is stored at k + psi_shift (mod n)
  std::vector<long> component_sizes;  // per component; ids in order of their first stored cell
  // counts and phase times
  long free_cells = 0;
  long blocked_cells = 0;
  long unreachable_cells = 0;
  long collision_checks = 0;
  double grid_ms = 0.0;
  double components_ms = 0.0;

  long cells() const { return 2L * n * n * n; }
  long index(int branch, int i, int j, int k) const {
    return ((static_cast<long>(branch) * n + i) * n + j) * n + k;
  }
  /// Where a cell (or a base cell: psi's index is the last digit of both) is stored.
  long stored(long cell) const {
    if (psi_shift == 0) return cell;
    const long k = cell % n;
    return cell - k + (k + psi_shift) % n;
  }
  CellState state(long cell) const { return data->state[static_cast<std::size_t>(stored(cell))]; }
  /// The component of a cell, -1 when it is not free.
  std::int32_t component(long cell) const { return data->component_at(stored(cell)); }
  /// Arm 2's wrapped joint angles at a free cell, as stored (float).
  std::array<double, 2> arm2_angles(long cell) const;
  /// Arm 2's |q2| at a base cell with a free cell (float).
  double arm2_elbow(long base) const { return data->arm2_at(stored(base), 2); }
};

/// Builds the grid of `pairing` ({0,1} or {1,0}) for `scene` with `validity` (of that scene).
/// Scenes other than "same" layer with two 2-link arms, a bad pairing or bad settings give
/// InvalidScene with the reason. Polls `context` every (q1, q2) slice and every plane of the
/// component sweep; when it stops, the status is its stop_status and the grid is incomplete.
CgraspGrid build_cgrasp(const Scene& scene, const Validity& validity, std::array<int, 2> pairing,
                        const CgraspSettings& settings, PlanContext& context);

/// Whether the grid of pairing {1, 0} is the grid of {0, 1} turned by half a turn of the passive
/// angle: the grasp points are symmetric about the bar's middle (p1 = -p0) and the cells per turn
/// even, so that arm 1 holding one point with passive angle psi puts the bar's segment where
/// holding the other with psi + pi does, and arm 2 on the same world point.
bool cgrasp_pairings_mirror(const Scene& scene, const CgraspSettings& settings);

/// The grid of pairing {1, 0} from that of {0, 1} when cgrasp_pairings_mirror holds: its cells
/// are the other's, shared, with psi's index shifted by n / 2, and its components the other's
/// (the same ids). No cell is tested again (collision_checks 0) and nothing is copied.
CgraspGrid cgrasp_mirrored(const CgraspGrid& grid01, PlanContext& context);

/// The configuration of a cell, computed in double: arm 1 at the grid angles (for a limited joint,
/// the value equivalent modulo 2 pi nearest the middle of its range), the bar from the passive
/// angle, arm 2 from its inverse kinematics (likewise). False when arm 2 cannot reach (arm 1 and
/// the bar are set all the same).
bool cgrasp_config(const Scene& scene, const CgraspGrid& grid, long cell, Config& out);

/// What cgrasp_cell_pose keeps between the cells of one (q1, q2) slice: arm 1's kinematics.
struct CgraspSliceCache {
  long slice = -1;               // cell / n of the slice cached
  std::array<double, 2> arm1{};  // rad, arm 1's joints as held
  Vec2 effector{0.0, 0.0};       // m, arm 1's effector
};

/// Arm 1's joints and the bar's pose of a cell as cgrasp_config computes them (the same bits),
/// with the sine and cosine of the bar's angle; arm 2 is not solved. For scans over many cells,
/// in order, of one slice after another.
Pose cgrasp_cell_pose(const Scene& scene, const CgraspGrid& grid, long cell,
                      CgraspSliceCache& cache, double& sin_theta, double& cos_theta);

/// The paper's adjacency of two free cells a != b: grid neighbours along one axis (or the same
/// base cell), in one sub-grid or both in the glue, arm 2's joints within closeness.
bool cgrasp_adjacent(const CgraspGrid& grid, long a, long b);

/// The component a grasp configuration of the grid's pairing falls in: the free cell nearest to
/// it (among the cells around its angles, in either sub-grid, arm 2's joints within closeness of
/// its own), -1 when `c` does not hold the bar with the pairing (within `grasp_tol_m`), is not
/// free, or no such cell is free. Sets `*cell` to that cell when given.
int cgrasp_component_of(const Scene& scene, const Validity& validity, const CgraspGrid& grid,
                        const Config& c, long* cell = nullptr, double grasp_tol_m = 1e-6);

/// The free cell at the grid angles nearest arm 1's (q1, q2) and the passive angle `psi`, in the
/// sub-grid whose arm-2 joints are within closeness of `arm2` (elbow +1 first); -1 when neither
/// is. Nothing is tested: cheap enough to map many configurations (jump points), whose caller
/// tests the one it uses.
long cgrasp_cell_at(const CgraspGrid& grid, const std::array<double, 2>& arm1, double psi,
                    const std::array<double, 2>& arm2);
/// cgrasp_cell_at in two steps, for a caller trying several arm-2 solutions at one arm 1: the
/// base cell (i, j, k) nearest arm 1 and psi (-1 when the grid is not complete), then the free
/// cell of that base whose arm 2 is within closeness of `arm2` (-1 when none, or base < 0).
long cgrasp_base_at(const CgraspGrid& grid, const std::array<double, 2>& arm1, double psi);
long cgrasp_cell_at_base(const CgraspGrid& grid, long base, const std::array<double, 2>& arm2);

}  // namespace dualarm
