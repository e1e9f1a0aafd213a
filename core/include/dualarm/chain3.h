#pragma once
/// The closed chain of two redundant 3-link arms holding the bar, as a grid: the configuration
/// space of Planner 3 (section 6 of Koga and Latombe), its first layer, not a planner. Arms in the
/// bar's plane ("same" layer), two 3-link arms, joint limits allowed.
///
/// A grasp configuration is named by the bar's pose (x, y, theta), one redundancy parameter per
/// arm, the absolute angle phi of its last link (ik_3link's), each arm's elbow branch (+1, -1) and
/// the grasp pairing: the bar fixes both grasp points, phi fixes each arm's wrist, and the 2-link
/// inverse kinematics of the first two links gives the rest. 5 grid axes: ix, iy at a translational
/// step, itheta and the two phi at an angular step. The grid is never allocated (about 1e10 points
/// at 3 degrees): every point is solved on demand, in double, with dm:: trigonometry.
///
/// What the next layer (randomized potential field down motions, random walks and transit paths
/// on this grid) needs from it: the configuration of a grid point (`chain3_config`), the grid
/// point of a configuration (`chain3_coords_of`, for the start and goal grasps and the ends of
/// transits), the paper's adjacency (`chain3_adjacent`) and the adjacent neighbours of a point
/// (`chain3_neighbours`, without allocation, for down motions and walks), and the cross-sections
/// of C_grasp at a fixed bar pose that the paper scans before a transit to know that its goal
/// region is not empty (`chain3_scan_arm`: 1-D, one arm; `chain3_scan_pair`: 2-D, both arms).
///
/// Choices that are the paper's: 3 degrees per angular axis (120 per turn); adjacency "as in
/// Planner 2" (grid neighbours whose joints differ by a few increments, elbow branches glued where
/// the links are almost aligned); the cross-sections of dimension 1 and 2. Ours: phi as the
/// redundancy parameter (the paper does not say which it used), the translational step (see
/// Chain3Settings), closeness at 3 increments as in cgrasp.h, the scans' order.

#include "dualarm/grasp_grid_options.h"
#include "dualarm/plan.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace dualarm {

// The grid options: theta and each phi; closeness on every joint of both arms; glue at each
// arm's elbow.
struct Chain3Settings : GraspGridOptions {
  // m; 0 chooses half the grasp points' spread times the angular step, so that a step of x or y
  // moves the grasp points about as far as a step of theta does (3 m bar, 3 degrees: 0.0785 m,
  // 127 x 101 points over figure-1's 10 x 8 m).
  double translation_step_m = 0.0;
};

/// A grid point of the closed chain: bar pose indices, each arm's phi index and elbow branch, and
/// the pairing (arm i holds grasp point pairing[i]).
struct Chain3Coords {
  int ix = 0;                        // bar midpoint x = origin.x + (ix + 0.5) * step_m
  int iy = 0;                        // bar midpoint y = origin.y + (iy + 0.5) * step_m
  int itheta = 0;                    // theta = wrap_angle(itheta * step_rad)
  std::array<int, 2> iphi{};         // arm i's last link at wrap_angle(iphi[i] * step_rad)
  std::array<int, 2> elbow{+1, +1};  // ik_3link's branch of each arm: +1 (q2 >= 0) or -1
  std::array<int, 2> pairing{0, 1};  // {0, 1} or {1, 0}

  bool operator==(const Chain3Coords&) const = default;
};

/// The resolved grid of a scene: what Chain3Settings gives once checked.
struct Chain3Grid {
  PlanStatus status = PlanStatus::Failed;  // Solved when usable; InvalidScene with the reason
  std::string message;                     // the reason when not Solved
  int n = 0;                               // angular grid points per turn
  double step_rad = 0.0;
  double step_m = 0.0;    // translational step
  Vec2 origin{0.0, 0.0};  // m, workspace min
  int nx = 0;             // bar midpoint grid points along x (all inside the workspace)
  int ny = 0;             // and along y
  double closeness_rad = 0.0;
  double glue_rad = 0.0;

  /// Grid points of one pairing: nx * ny * n^3 * 4 (elbows).
  double points() const { return 4.0 * nx * ny * static_cast<double>(n) * n * n; }
};

/// Checks the scene and the settings and resolves the grid. A scene that is not "same" layer with
/// two 3-link arms, or settings out of range, give InvalidScene and a message that names the
/// setting, its value and its range.
Chain3Grid make_chain3_grid(const Scene& scene, const Chain3Settings& settings = {});

/// The joints of both arms and the bar's pose at a grid point, without allocation.
struct Chain3Joints {
  Pose object{};
  std::array<std::array<double, 3>, 2> q{};  // rad, per arm, limited joints held (see below)
  std::array<double, 2> elbow_abs{};         // rad, |q2| of each arm's inverse kinematics
  std::array<bool, 2> reached{};             // the arm reaches its grasp point
  std::array<bool, 2> within_limits{};       // and its held joints are within its limits
  bool reachable() const {
    return reached[0] && reached[1] && within_limits[0] && within_limits[1];
  }
};

/// Solves a grid point: the bar pose from the indices, each arm by ik_3link to its grasp point
/// with its phi and elbow; a limited joint is held as the value equal modulo 2 pi nearest the
/// middle of its range (as cgrasp does), others as ik_3link gives them. Returns reachable().
/// `c` must index the grid (asserted).
bool chain3_joints(const Scene& scene, const Chain3Grid& grid, const Chain3Coords& c,
                   Chain3Joints& out);

/// The exact configuration of a grid point: false when an arm cannot reach its grasp point, or
/// reaches it only past a joint limit (joint limits are obstacles in the paper); `out` is set as
/// far as it could be solved all the same.
bool chain3_config(const Scene& scene, const Chain3Grid& grid, const Chain3Coords& c, Config& out);

/// The grid point nearest a grasp configuration with `pairing`: the nearest bar pose indices
/// (clamped to the grid), the nearest phi indices, the elbow of each arm from the sign of its q2.
/// False when `c` does not hold the bar with the pairing (an effector farther than `grasp_tol_m`
/// from its grasp point), has not two 3-link arms, or its bar midpoint lies outside the
/// workspace. Collisions are not tested.
bool chain3_coords_of(const Scene& scene, const Chain3Grid& grid, const Config& c,
                      std::array<int, 2> pairing, Chain3Coords& out, double grasp_tol_m = 1e-6);

/// Whether `c` indexes the grid (every index in range, elbows +-1, a valid pairing).
bool chain3_in_grid(const Chain3Grid& grid, const Chain3Coords& c);

/// The paper's adjacency of two grid points a != b of one pairing: one index +-1 along one of the
/// 5 axes (angles wrap, x and y do not) or none; elbow bits that differ only for arms whose elbow
/// is within the glue (|q2| within glue_rad of 0 or pi) at both points; both reachable; and every
/// joint of both arms within closeness (a limited joint by its held values, an unlimited one
/// modulo 2 pi).
bool chain3_adjacent(const Scene& scene, const Chain3Grid& grid, const Chain3Coords& a,
                     const Chain3Coords& b);

/// The points adjacent to `c` (chain3_adjacent), in a fixed order: axes x, y, theta, phi 1, phi 2,
/// each -1 then +1, then no move; for each, elbows unchanged first, then the glued changes. Fills
/// `out` (cleared; its capacity is kept, so a reused vector allocates nothing after its first 43
/// points). Empty when `c` is not reachable. Collisions are not tested.
void chain3_neighbours(const Scene& scene, const Chain3Grid& grid, const Chain3Coords& c,
                       std::vector<Chain3Coords>& out);

/// A free grasp configuration found by a cross-section scan.
struct Chain3Found {
  std::array<int, 2> iphi{};   // the phi index of each arm scanned (the fixed arm's: -1)
  std::array<int, 2> elbow{};  // the elbow of each arm scanned (the fixed arm's: 0)
  Config config;
};

/// What a cross-section scan found.
struct Chain3Scan {
  std::vector<Chain3Found> found;  // free grasp configurations, in scan order, at most max_found
  long tested = 0;                 // configurations given to Validity::is_free
  long unreachable = 0;      // (phi, elbow) of an arm out of reach or past its limits, not tested
  bool bar_blocked = false;  // the bar collides at this pose: nothing can be free, none tested
  bool complete = false;     // the whole section was scanned (not stopped at max_found)
};

/// The 1-D cross-section of a one-arm transit's goal: at the bar pose of `c`, arm `arm` with its
/// effector on grasp point `grasp_index`, over every grid phi (index 0 to n-1) and both elbows
/// (+1 first), the other arm fixed at its joints in `c`. Each configuration the arm reaches
/// within its limits is tested with Validity::is_free; the free ones are returned in that order.
/// Stops after `max_found` (1: whether one exists, and the first).
Chain3Scan chain3_scan_arm(const Scene& scene, const Validity& validity, const Chain3Grid& grid,
                           const Config& c, int arm, int grasp_index,
                           long max_found = std::numeric_limits<long>::max());

/// The 2-D cross-section of a two-arm transit's goal: at bar pose `pose`, both arms on the grasp
/// points of `pairing`, over every grid phi and both elbows of arm 1 (outer: phi, then elbow +1
/// before -1) and of arm 2 (inner, likewise), tested and returned as chain3_scan_arm does.
Chain3Scan chain3_scan_pair(const Scene& scene, const Validity& validity, const Chain3Grid& grid,
                            const Pose& pose, std::array<int, 2> pairing,
                            long max_found = std::numeric_limits<long>::max());

}  // namespace dualarm
