#pragma once
/// Workspace bitmaps and NF1 wavefront potentials for control points, and their arbitration into
/// one configuration-space potential (background notes 2.2 and 2.4).

#include "dualarm/scene.h"
#include "dualarm/settings_field.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace dualarm {

/// A regular nx x ny grid over the workspace rectangle; cell (i, j) has its centre at
/// min + ((i + 0.5) dx, (j + 0.5) dy).
struct WorkspaceGrid {
  int nx = 128;
  int ny = 128;
  Vec2 origin{0.0, 0.0};  // m, workspace min
  double dx = 0.0;        // m
  double dy = 0.0;        // m

  int index(int i, int j) const { return j * nx + i; }
  Vec2 centre(int i, int j) const;
  /// The cell holding point p, clamped to the grid.
  void cell_of(const Vec2& p, int& i, int& j) const;
};

WorkspaceGrid make_workspace_grid(const Scene& scene, int nx, int ny);

/// Free cells for a disc of `radius` metres at the cell centre: inside the workspace and clear of
/// every obstacle (exact distance tests, boxes culled). 1 free, 0 blocked. `keep_going`, when
/// given, is asked after every few thousand box tests or 64 polygon edges (well under a
/// millisecond); when it says stop, the bitmap comes back empty.
std::vector<std::uint8_t> point_free_bitmap(const Scene& scene, const WorkspaceGrid& grid,
                                            double radius,
                                            const std::function<bool()>& keep_going = {});

constexpr std::int32_t kUnreached = INT32_MAX;

/// NF1: breadth-first wavefront over 4-neighbours of the free cells from `goal`; the value is the
/// L1 geodesic distance in cells, kUnreached where the goal cannot be reached. A blocked goal cell
/// starts the wave from the nearest free cell instead (by BFS over all cells).
std::vector<std::int32_t> nf1(const WorkspaceGrid& grid, const std::vector<std::uint8_t>& free,
                              const Vec2& goal);

/// The wavefront's value in the cell holding `at` (clamped to the grid), with `unreached` standing
/// for kUnreached: a control point's potential as the planners read it.
inline double nf1_value(const WorkspaceGrid& grid, const std::vector<std::int32_t>& wave,
                        const Vec2& at, double unreached) {
  int i = 0;
  int j = 0;
  grid.cell_of(at, i, j);
  const std::int32_t v = wave[static_cast<std::size_t>(grid.index(i, j))];
  return v == kUnreached ? unreached : static_cast<double>(v);
}

enum class Arbitration {
  MinPlusMax,  // min_j V_j + epsilon * max_j V_j: one control point leads, the others follow
  Sum,         // sum_j V_j: simple, but the points compete and make more local minima
};

// The plan options of the arbitration, which Planners 1 and 3 hold, one row each:
// X(type, name, default, row, label, doc) (settings_field.h).
#define DUALARM_ARBITRATION_OPTIONS(X)                                                            \
  X(Arbitration, rule, Arbitration::MinPlusMax, (choice(kArbitrationNames).keyed("arbitration")), \
    "arbitration", "how the potentials of the bar's two ends combine")                            \
  X(double, epsilon, 0.1, (number(Sign::NonNegative, {}, 1.0).keyed("arbitration_epsilon")),      \
    "epsilon", "the weight of the trailing end in min_plus_max")

struct ArbitrationOptions {
  DUALARM_ARBITRATION_OPTIONS(DUALARM_SETTINGS_FIELD)
};

/// Combines the control points' potentials (kUnreached stays unreachable: returns +infinity).
double arbitrate(const ArbitrationOptions& how, double va, double vb);

}  // namespace dualarm
