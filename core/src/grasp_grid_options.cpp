#include "dualarm/grasp_grid_options.h"

#include "dualarm/geometry.h"
#include "text.h"

#include <cmath>

namespace dualarm {

std::optional<GraspGridSteps> grasp_grid_steps(const GraspGridOptions& options, int min_cells,
                                               int max_cells, std::string& why) {
  const int n = options.cells_per_turn;
  if (n < min_cells || n > max_cells) {
    why = "cells_per_turn must be between " + std::to_string(min_cells) + " and " +
          std::to_string(max_cells) + ", not " + std::to_string(n);
    return std::nullopt;
  }
  const double half_turn = 0.5 * n;
  const double closeness = options.closeness_increments;
  if (!(std::isfinite(closeness) && closeness > 0.0 && closeness <= half_turn)) {
    why = "closeness_increments must be > 0 and at most half a turn (" +
          detail::number_text(half_turn) + " increments), not " + detail::number_text(closeness);
    return std::nullopt;
  }
  const double glue = options.glue_increments;
  if (!(std::isfinite(glue) && glue >= 0.0 && glue <= 0.25 * n)) {
    why = "glue_increments must be >= 0 and at most a quarter turn (" +
          detail::number_text(0.25 * n) + " increments), not " + detail::number_text(glue);
    return std::nullopt;
  }
  const double step = kTwoPi / n;
  return GraspGridSteps{n, step, closeness * step, glue * step};
}

}  // namespace dualarm
