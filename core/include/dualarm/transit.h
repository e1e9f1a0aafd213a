#pragma once
/// Transit paths: the arms move with the bar fixed, by best-first search on a grid over the arms'
/// joint space (the 4-D C1 x C2 of the paper for two 2-link arms), with exact off-grid ends.

#include "dualarm/plan_context.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"

#include <array>
#include <vector>

namespace dualarm {

struct TransitSettings {
  double step_rad = 3.0 * kPi / 180.0;     // grid increment of every joint (paper: 3 degrees)
  std::array<bool, 2> moving{true, true};  // which arms move (a one-arm transit moves one)
  long max_expansions = 2'000'000;         // search bound (work done, not time, for determinism)
};

struct TransitResult {
  bool found = false;
  std::vector<Config> waypoints;  // from `from` to `to` exactly; bar pose fixed
  long expanded = 0;              // grid nodes expanded
};

/// Searches a collision-free motion of the arms from `from` to `to` (same bar pose) with
/// `validity` deciding every configuration and motion. Joints without stop wrap, so the path may
/// take either way round; limited joints stay within their limits. Polls `context`.
TransitResult plan_transit(const Validity& validity, const Config& from, const Config& to,
                           const TransitSettings& settings, PlanContext& context);

}  // namespace dualarm
