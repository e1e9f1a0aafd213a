#pragma once
/// The plan options of the angular grids that Planner 2's C_grasp (cgrasp.h) and Planner 3's
/// closed chain (chain3.h) share: one list, X(type, name, default, row, label, doc)
/// (settings_field.h), which both settings structs expand into their fields and the options table
/// into one row each.
///
/// - cells_per_turn: grid points per turn of each angle (paper: 3 degrees, 120).
/// - closeness_increments: the joints may differ by this many increments between adjacent points.
///   The paper says about one; but a step of one angle swings the bar like a lever, so the other
///   arm's joints turn by two or three increments across most of the grid, and one splits free
///   space into dust; three still parts points where a joint jumps by many increments near a
///   singular posture, which closeness guards (docs/decisions.md).
/// - glue_increments: an arm may change elbow branch where its elbow is this near 0 or pi (paper:
///   one increment). The two branches' elbows differ by twice that, so above half of closeness
///   they are not close.

#include "dualarm/settings_field.h"

#include <optional>
#include <string>

#define DUALARM_GRASP_GRID_OPTIONS(X)                                                              \
  X(int, cells_per_turn, 120,                                                                      \
    (integer(8, 200).with_unit("cells per turn").keyed("cgrasp_cells_per_turn")),                  \
    "C_grasp step (cells / turn)", "cells over a full turn of each angle of the grasp grid")       \
  X(double, closeness_increments, 3.0, (number(Sign::Positive, {}, 60.0).with_unit("increments")), \
    "closeness (increments)", "how far the joints may turn between adjacent cells")                \
  X(double, glue_increments, 1.0, (number(Sign::NonNegative, {}, 60.0).with_unit("increments")),   \
    "glue (increments)", "elbow sub-grids are glued where the links are this near aligned")

namespace dualarm {

struct GraspGridOptions {
  DUALARM_GRASP_GRID_OPTIONS(DUALARM_SETTINGS_FIELD)
};

/// A grid's angular steps: its points per turn, and the step, closeness and glue in radians.
struct GraspGridSteps {
  int n = 0;
  double step_rad = 0.0;
  double closeness_rad = 0.0;
  double glue_rad = 0.0;
};

/// The steps of `options`, or nothing with the reason in `why`: cells per turn outside
/// [min_cells, max_cells] (each module's own bounds), closeness not in (0, half a turn], glue not
/// in [0, a quarter turn].
std::optional<GraspGridSteps> grasp_grid_steps(const GraspGridOptions& options, int min_cells,
                                               int max_cells, std::string& why);

}  // namespace dualarm
