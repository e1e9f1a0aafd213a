#pragma once
/// Random scenes of Planner 3's kind, from a seed: the arms and bar of figure-1 (two 3-link arms
/// in the bar's plane, a 3 m bar) in its 10 x 8 m workspace, with 1 to 4 random axis-aligned
/// rectangular obstacles and a random start and goal at which the arms hold the bar in a free
/// grasp configuration. For benchmarks and tests of the randomized planner over many scenes, not
/// for the paper's figures. Every draw goes through random.h, so a seed gives the same scene on
/// every platform, natively and in wasm.

#include "dualarm/scene.h"

#include <cstdint>
#include <string>

namespace dualarm {

struct SceneGenSettings {
  int min_obstacles = 1;
  int max_obstacles = 4;
  double min_obstacle_size_m = 0.6;  // each side of a rectangle, drawn uniformly in [min, max]
  double max_obstacle_size_m = 1.8;
  // The grasp points' distance beyond the bar's ends, figure-1's: its grippers hold end caps 5 cm
  // beyond the bar (0 would hold the bar at its ends).
  double grasp_beyond_ends_m = 0.05;
  double base_clearance_m = 1.0;  // the least distance from an obstacle to either arm's base
  double min_travel_m = 2.0;      // the least distance between the bar's start and goal midpoints
  int obstacle_tries = 20;        // rectangles drawn for each obstacle before the draw fails
  int pose_tries = 40;            // bar poses drawn for the start, then for the goal, per draw
  int max_draws = 100;            // draws (obstacles, then start and goal) before giving up
};

/// "random-<seed>-<k>".
std::string generated_scene_name(std::uint64_t seed, int k);

/// Scene `k` (k >= 1) of `seed`: obstacles, then a start and a goal pose of the bar inside the
/// workspace and clear of the obstacles, each held by the first free grasp configuration that
/// chain3_scan_pair finds there, pairing {0, 1} tried before {1, 0}. A rectangle too near a base
/// is drawn again (settings.obstacle_tries); a draw that fails (no such rectangle, no pose with a
/// free grasp) is followed by the next draw of the same stream; after settings.max_draws,
/// std::runtime_error names the scene and what failed most. Positions are rounded to 0.01 m and
/// angles of the bar to 0.001 rad, so that the files read well; the arms' joints are exactly those
/// of the grasp found. The scene is valid (read_scene(write_scene(scene)) has no error) and start
/// and goal are collision-free.
Scene generate_scene(std::uint64_t seed, int k, const SceneGenSettings& settings = {});

/// How `add_clutter` scatters its obstacles.
struct ClutterSettings {
  int obstacles = 1000;  // obstacles of the scene, its own included (the scene format's limit)
  int vertices = 1000;   // of each polygon, a regular one (the scene format's limit)
  double radius_m = 0.05;
  std::uint64_t seed = 1;
};

/// `base` with regular polygons added up to settings.obstacles in all, for the worst case of the
/// scene format (1000 obstacles of 1000 vertices): too large for a scene file (16 MiB), so tests
/// and benchmarks build it in memory. The polygons sit on a lattice over the workspace four times
/// as fine as they are many, its sites taken in an order drawn from the seed; a polygon that would
/// touch the start or the goal configuration, or leave the workspace, is not added. The scene is
/// valid and its start and goal are collision-free. Throws std::invalid_argument for settings out
/// of the format's bounds.
Scene add_clutter(Scene base, const ClutterSettings& settings = {});

}  // namespace dualarm
