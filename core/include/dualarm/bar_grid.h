#pragma once
/// The bar's configuration space C_obj as a regular grid nx x ny x ntheta, with the collision
/// status of the bar (against obstacles and walls) at every cell.

#include "dualarm/large_buffer.h"
#include "dualarm/scene.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace dualarm {

struct BarGridSpec {
  int nx = 128;
  int ny = 128;
  int ntheta = 120;       // theta wraps: cell k has theta = k * 2 pi / ntheta
  double margin_m = 0.0;  // m, added to the bar's radius for the occupancy (a safety margin)
  // m; > 0: square cells of this size from the workspace's min (nx, ny of them, which may stop
  // short of its max), for a grid that must agree with another one; 0 divides the workspace
  double cell_m = 0.0;
};

/// Cell (i, j, k): pose x = min.x + (i + 0.5) dx, y = min.y + (j + 0.5) dy, theta = k dtheta.
struct BarGrid {
  BarGridSpec spec{};
  Vec2 origin{0.0, 0.0};           // m, workspace min
  double dx = 0.0;                 // m
  double dy = 0.0;                 // m
  double dtheta = 0.0;             // rad
  LargeBuffer<std::uint8_t> free;  // 1 where the bar (radius + margin) is free, index() order
  long exact_checks = 0;           // cells settled by the exact test (the rest by the intervals)
  bool stopped = false;            // keep_going said stop: `free` holds fewer slices, or none

  std::int64_t index(int i, int j, int k) const {
    return (static_cast<std::int64_t>(k) * spec.ny + j) * spec.nx + i;
  }
  Pose pose(int i, int j, int k) const;
  bool is_free(int i, int j, int k) const {
    return free[static_cast<std::size_t>(index(i, j, k))] != 0;
  }
  /// The cell nearest to a pose (theta reduced modulo 2 pi), clamped to the grid.
  void cell_of(const Pose& p, int& i, int& j, int& k) const;
};

/// Builds the occupancy slice by slice: for each orientation and row, the x-intervals where the
/// bar meets an obstacle or a wall, computed exactly; cells near an interval end are settled by
/// the exact collision test (Validity::is_bar_free), so every cell agrees with the exact model at
/// its pose. `keep_going`, when given, is asked before each slice and after every few thousand
/// rows or exact tests within one (a millisecond or two of work); false stops the build.
BarGrid build_bar_grid(const Scene& scene, const BarGridSpec& spec,
                       const std::function<bool()>& keep_going = {});

}  // namespace dualarm
