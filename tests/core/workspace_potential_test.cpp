// Workspace bitmaps, NF1 wavefronts on hand-drawn bitmaps, and the arbitration of two potentials.

#include "support.h"

#include "dualarm/workspace_potential.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace dualarm;
using Catch::Matchers::WithinAbs;

// A bitmap drawn as text, top row first: '#' blocked, anything else free; cells are 1 m wide.
struct Drawing {
  WorkspaceGrid grid;
  std::vector<std::uint8_t> free;
};

Drawing draw(const std::vector<std::string>& rows) {
  Drawing d;
  d.grid.nx = static_cast<int>(rows.front().size());
  d.grid.ny = static_cast<int>(rows.size());
  d.grid.dx = 1.0;
  d.grid.dy = 1.0;
  d.free.assign(static_cast<std::size_t>(d.grid.nx) * d.grid.ny, 0);
  for (int j = 0; j < d.grid.ny; ++j) {
    const std::string& row = rows[static_cast<std::size_t>(d.grid.ny - 1 - j)];
    for (int i = 0; i < d.grid.nx; ++i) {
      d.free[static_cast<std::size_t>(d.grid.index(i, j))] =
          row[static_cast<std::size_t>(i)] == '#' ? 0 : 1;
    }
  }
  return d;
}

std::int32_t at(const Drawing& d, const std::vector<std::int32_t>& v, int i, int j) {
  return v[static_cast<std::size_t>(d.grid.index(i, j))];
}

Scene square_scene() {
  Scene s;
  s.workspace = {{0.0, 0.0}, {10.0, 10.0}};
  Obstacle o;
  o.name = "block";
  o.polygon = {{2.0, 2.0}, {3.0, 2.0}, {3.0, 3.0}, {2.0, 3.0}};
  o.box = points_box(o.polygon);
  s.obstacles.push_back(o);
  return s;
}

constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

// A small local generator (splitmix64), so that the random bitmap is the same everywhere.
std::uint64_t next_random(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

TEST_CASE("the workspace grid covers the workspace and clamps points to its cells", "[potential]") {
  Scene s = square_scene();
  s.workspace = {{-1.0, 2.0}, {3.0, 4.0}};
  const WorkspaceGrid g = make_workspace_grid(s, 8, 4);
  CHECK(g.nx == 8);
  CHECK(g.ny == 4);
  CHECK_THAT(g.dx, WithinAbs(0.5, 1e-15));
  CHECK_THAT(g.dy, WithinAbs(0.5, 1e-15));
  CHECK_THAT(g.centre(0, 0).x(), WithinAbs(-0.75, 1e-15));
  CHECK_THAT(g.centre(7, 3).y(), WithinAbs(3.75, 1e-15));
  int i = -1;
  int j = -1;
  g.cell_of({0.1, 2.9}, i, j);
  CHECK(i == 2);
  CHECK(j == 1);
  g.cell_of({-50.0, 1e300}, i, j);
  CHECK(i == 0);
  CHECK(j == 3);
  g.cell_of({std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}, i,
            j);
  CHECK(i == 7);
  CHECK(j == 0);
}

TEST_CASE("a disc is blocked when it touches an obstacle and free when it touches the wall",
          "[potential]") {
  const Scene s = square_scene();
  const WorkspaceGrid g = make_workspace_grid(s, 10, 10);
  struct Probe {
    int i;
    int j;
    double radius;
    bool free;
  };
  // Cell centres are at .5: (1, 2) is 0.5 m left of the block, (1, 1) sqrt(0.5) m from its corner,
  // (0, 5) 0.5 m from the wall.
  const Probe probe =
      GENERATE(Probe{1, 2, 0.49, true}, Probe{1, 2, 0.5, false}, Probe{1, 1, 0.70, true},
               Probe{1, 1, 0.71, false}, Probe{2, 2, 0.0, false}, Probe{0, 5, 0.5, true},
               Probe{0, 5, 0.51, false}, Probe{9, 9, 0.5, true});
  INFO("cell " << probe.i << ", " << probe.j << " radius " << probe.radius);
  const std::vector<std::uint8_t> free = point_free_bitmap(s, g, probe.radius);
  CHECK((free[static_cast<std::size_t>(g.index(probe.i, probe.j))] != 0) == probe.free);
}

TEST_CASE("point_free_bitmap blocks exactly the cells within reach of the obstacle",
          "[potential]") {
  const Scene s = square_scene();
  const WorkspaceGrid g = make_workspace_grid(s, 10, 10);
  const std::vector<std::uint8_t> free = point_free_bitmap(s, g, 0.6);
  int blocked = 0;
  for (std::uint8_t f : free) blocked += f == 0 ? 1 : 0;
  // The block's cell, its 4 side neighbours (0.5 m away), and the 36 wall cells; the diagonal
  // neighbours are 0.71 m from the corners.
  CHECK(blocked == 1 + 4 + 36);
}

TEST_CASE("point_free_bitmap asks keep_going every few thousand box tests and stops on its word",
          "[potential]") {
  // 1000 polygons of 1000 vertices: every cell tests 1000 boxes, many a polygon's 1000 edges
  const Scene s = test::cluttered("scenes/figure-2", 1000, 1000);
  const WorkspaceGrid g = make_workspace_grid(s, 64, 64);
  long calls = 0;
  const std::vector<std::uint8_t> polled =
      point_free_bitmap(s, g, 0.05, [&] { return ++calls > 0; });
  // a unit is 64 box tests: 64 x 64 cells x 1000 boxes / 64 / 4096 units a poll
  CHECK(calls >= 64L * 64L * 1000L / 64L / 4096L);
  CHECK(polled == point_free_bitmap(s, g, 0.05));
  long asked = 0;
  CHECK(point_free_bitmap(s, g, 0.05, [&] { return ++asked < 2; }).empty());
  CHECK(asked == 2);
}

TEST_CASE("nf1 values go around a wall through its gap", "[potential]") {
  const Drawing d = draw({
      "G..#...",
      "...#...",
      "...#...",
      "...#...",
      ".......",
  });
  const std::vector<std::int32_t> v = nf1(d.grid, d.free, d.grid.centre(0, 4));
  for (int j = 0; j < d.grid.ny; ++j) {
    for (int i = 0; i < d.grid.nx; ++i) {
      INFO("cell " << i << ", " << j);
      if (i == 3 && j > 0) {
        CHECK(at(d, v, i, j) == kUnreached);
      } else if (i < 3 || j == 0) {
        // Left of the wall and along the gap row the straight L1 distance is a shortest path.
        CHECK(at(d, v, i, j) == i + (4 - j));
      } else {
        // Right of the wall, through the gap cell (3, 0), which is 7 from the goal.
        CHECK(at(d, v, i, j) == 7 + (i - 3) + j);
      }
    }
  }
  CHECK(at(d, v, 6, 4) == 14);
}

TEST_CASE("nf1 leaves cells that cannot reach the goal unreached", "[potential]") {
  const Drawing d = draw({
      "......",
      ".####.",
      ".#..#.",
      ".####.",
      "......",
  });
  const std::vector<std::int32_t> v = nf1(d.grid, d.free, d.grid.centre(0, 0));
  CHECK(at(d, v, 0, 0) == 0);
  CHECK(at(d, v, 5, 4) == 9);
  CHECK(at(d, v, 2, 2) == kUnreached);
  CHECK(at(d, v, 3, 2) == kUnreached);
  CHECK(at(d, v, 1, 1) == kUnreached);
}

TEST_CASE("nf1 from a blocked goal starts at the nearest free cell", "[potential]") {
  const Drawing d = draw({
      ".....",
      ".###.",
      ".###.",
      ".###.",
      ".....",
  });
  // The goal lies in the centre cell, nearer the right side: two rings out, the four side-middle
  // cells are equally far by L1, and (4, 2) has the nearest centre.
  const std::vector<std::int32_t> v = nf1(d.grid, d.free, {2.9, 2.5});
  CHECK(at(d, v, 4, 2) == 0);
  CHECK(at(d, v, 0, 2) == 8);
  CHECK(at(d, v, 2, 2) == kUnreached);
  // On an exact tie, the lowest index wins: (2, 0) is below (0, 2), (4, 2) and (2, 4).
  const std::vector<std::int32_t> tie = nf1(d.grid, d.free, {2.5, 2.5});
  CHECK(at(d, tie, 2, 0) == 0);
  CHECK(at(d, tie, 2, 4) == 8);
}

TEST_CASE("nf1 on a bitmap with no free cell reaches nothing", "[potential]") {
  const Drawing d = draw({"###", "###"});
  const std::vector<std::int32_t> v = nf1(d.grid, d.free, {1.5, 0.5});
  for (std::int32_t x : v) CHECK(x == kUnreached);
}

TEST_CASE("nf1 has no local minimum over the cells that reach the goal", "[potential]") {
  std::uint64_t state = GENERATE(1u, 2u, 3u);
  Drawing d;
  d.grid.nx = 41;
  d.grid.ny = 29;
  d.grid.dx = 0.25;
  d.grid.dy = 0.5;
  d.grid.origin = {-3.0, 1.0};
  d.free.resize(static_cast<std::size_t>(d.grid.nx) * d.grid.ny);
  for (std::uint8_t& f : d.free) f = next_random(state) % 10 < 3 ? 0 : 1;
  const Vec2 goal = d.grid.centre(20, 14);
  const std::vector<std::int32_t> v = nf1(d.grid, d.free, goal);
  int reached = 0;
  for (int j = 0; j < d.grid.ny; ++j) {
    for (int i = 0; i < d.grid.nx; ++i) {
      const std::int32_t x = at(d, v, i, j);
      if (x == kUnreached) {
        continue;
      }
      ++reached;
      REQUIRE(d.free[static_cast<std::size_t>(d.grid.index(i, j))] != 0);
      bool lower = false;
      for (const auto& step : kSteps) {
        const int ni = i + step[0];
        const int nj = j + step[1];
        if (ni < 0 || nj < 0 || ni >= d.grid.nx || nj >= d.grid.ny) continue;
        const std::int32_t y = at(d, v, ni, nj);
        if (y == kUnreached) {
          // A free neighbour of a reached cell is reached too.
          CHECK(d.free[static_cast<std::size_t>(d.grid.index(ni, nj))] == 0);
          continue;
        }
        CHECK(std::abs(y - x) <= 1);
        lower = lower || y == x - 1;
      }
      INFO("cell " << i << ", " << j << " value " << x);
      CHECK((x == 0 || lower));
    }
  }
  CHECK(reached > 100);
}

TEST_CASE("arbitration leads with the nearer point or sums, and keeps unreachable unreachable",
          "[potential]") {
  CHECK_THAT(arbitrate({Arbitration::MinPlusMax, 0.1}, 3.0, 10.0), WithinAbs(4.0, 1e-12));
  CHECK_THAT(arbitrate({Arbitration::MinPlusMax, 0.1}, 10.0, 3.0), WithinAbs(4.0, 1e-12));
  CHECK_THAT(arbitrate({Arbitration::MinPlusMax, 0.5}, 2.0, 2.0), WithinAbs(3.0, 1e-12));
  CHECK_THAT(arbitrate({Arbitration::Sum, 0.1}, 3.0, 10.0), WithinAbs(13.0, 1e-12));
  CHECK(arbitrate({Arbitration::MinPlusMax, 0.0}, 0.0, 0.0) == 0.0);
  const Arbitration rule = GENERATE(Arbitration::MinPlusMax, Arbitration::Sum);
  CHECK(std::isinf(arbitrate({rule, 0.1}, kUnreached, 3.0)));
  CHECK(std::isinf(arbitrate({rule, 0.1}, 3.0, kUnreached)));
  CHECK(arbitrate({rule, 0.1}, 3.0, kUnreached) > 0.0);
}
