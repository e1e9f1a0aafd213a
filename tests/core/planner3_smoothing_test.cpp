// Planner 3's smoothing: random shortcuts replace the points between two ends when the shortcut
// is possible, never otherwise, and a refused pair is not asked again until the path changes.

#include "planner3_smoothing.h"

#include <catch2/catch.hpp>

#include <cstddef>
#include <set>
#include <utility>
#include <vector>

namespace dualarm::planner3 {
namespace {

// A path of n one-arm configurations whose only joint goes 0, 1, ..., n - 1.
std::vector<Config> ramp(int n) {
  std::vector<Config> w(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    w[static_cast<std::size_t>(k)].arms = {std::vector<double>{static_cast<double>(k)},
                                           std::vector<double>{}};
  }
  return w;
}

}  // namespace

TEST_CASE("travel sums the joints' distances over a path", "[planner3][smoothing]") {
  std::vector<Config> w = ramp(4);
  w[3].arms[0][0] = 1.0;  // 0, 1, 2, 1
  CHECK_THAT(path_travel(w), Catch::Matchers::WithinAbs(3.0, 1e-12));
}

TEST_CASE("smoothing with every shortcut free leaves the path's two ends",
          "[planner3][smoothing]") {
  std::vector<Config> w = ramp(10);
  Random rng(7);
  PlanContext context(1, 10.0);
  smooth_path(w, 100, rng, context, [](std::size_t, std::size_t) { return true; });
  REQUIRE(w.size() == 2);
  CHECK(w.front().arms[0][0] == 0.0);
  CHECK(w.back().arms[0][0] == 9.0);
}

TEST_CASE("smoothing keeps a path no shortcut of which is free, asking each pair once",
          "[planner3][smoothing]") {
  std::vector<Config> w = ramp(6);
  Random rng(7);
  PlanContext context(1, 10.0);
  std::set<std::pair<std::size_t, std::size_t>> asked;
  int asks = 0;
  smooth_path(w, 200, rng, context, [&](std::size_t i, std::size_t j) {
    ++asks;
    asked.emplace(i, j);
    return false;
  });
  CHECK(w.size() == 6);
  CHECK(asks == static_cast<int>(asked.size()));
  // pairs (i, j) with j >= i + 2 among 6 points: 4 + 3 + 2 + 1
  CHECK(asked.size() <= 10);
}

TEST_CASE("refused shortcuts are remembered until cleared", "[planner3][smoothing]") {
  RefusedShortcuts refused;
  refused.add(1, 3);
  CHECK(refused.has(1, 3));
  CHECK_FALSE(refused.has(3, 1));
  refused.clear();
  CHECK_FALSE(refused.has(1, 3));
}

}  // namespace dualarm::planner3
