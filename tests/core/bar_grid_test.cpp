// The bar's C_obj grid: cell geometry, and occupancy that agrees cell for cell with the exact
// collision test on scenes built to catch every kind of boundary.

#include "support.h"

#include "dualarm/bar_grid.h"
#include "dualarm/collision.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace dualarm;
using Catch::Matchers::WithinAbs;

Obstacle polygon(const char* name, std::vector<Vec2> points) {
  Obstacle o;
  o.name = name;
  o.polygon = std::move(points);
  o.box = points_box(o.polygon);
  return o;
}

Scene bar_scene(Aabb workspace, double length, double radius, std::vector<Obstacle> obstacles) {
  Scene s;
  s.workspace = workspace;
  s.arms_layer = ArmsLayer::Above;
  s.object.length = length;
  s.object.radius = radius;
  s.object.grasp_points = {Vec2{-0.5 * length, 0.0}, Vec2{0.5 * length, 0.0}};
  s.obstacles = std::move(obstacles);
  return s;
}

// A U open upwards: non-convex, with a pocket narrower than the bar.
Obstacle u_shape() {
  return polygon("u", {{2.0, 2.0},
                       {7.0, 2.0},
                       {7.0, 6.0},
                       {6.0, 6.0},
                       {6.0, 3.0},
                       {3.0, 3.0},
                       {3.0, 6.0},
                       {2.0, 6.0}});
}

struct Case {
  const char* name;
  Scene scene;
  BarGridSpec spec;
};

// Every coordinate is a multiple of a quarter cell, so that bars touch obstacles and walls exactly
// at cell centres: the cases the bands around interval ends exist for.
std::vector<Case> cases() {
  std::vector<Case> c;
  const Aabb ten{{0.0, 0.0}, {10.0, 10.0}};
  c.push_back({"non-convex polygon, radius > 0", bar_scene(ten, 2.0, 0.1, {u_shape()}), {}});
  c.push_back({"margin > 0", bar_scene(ten, 2.0, 0.05, {u_shape()}), {}});
  c.back().spec.margin_m = 0.2;
  c.push_back({"bar longer than the obstacles",
               bar_scene(ten, 6.0, 0.02,
                         {polygon("triangle", {{4.0, 4.0}, {5.0, 4.2}, {4.3, 5.1}}),
                          polygon("sliver", {{7.0, 1.0}, {7.4, 1.0}, {7.4, 2.5}})}),
               {}});
  // 8 m over 32 cells: centres at 0.125 + 0.25 i. The bar's end plus its radius reaches
  // 0.75 + 0.125 from the midpoint, so horizontal and upright bars touch the walls and the block
  // at cell centres.
  c.push_back({"bar touching walls and obstacles at cell centres",
               bar_scene({{0.0, 0.0}, {8.0, 8.0}}, 1.5, 0.125,
                         {polygon("block", {{3.0, 3.0}, {5.0, 3.0}, {5.0, 5.0}, {3.0, 5.0}})}),
               {}});
  c.push_back(
      {"thin bar with a non-convex polygon and a block it fits in",
       bar_scene(ten, 1.0, 0.0,
                 {u_shape(), polygon("block", {{6.5, 7.0}, {9.5, 7.0}, {9.5, 9.5}, {6.5, 9.5}})}),
       {}});
  c.push_back({"thick bar inside a large block",
               bar_scene(ten, 1.5, 0.3,
                         {polygon("block", {{1.0, 1.0}, {8.0, 1.0}, {8.0, 7.0}, {1.0, 7.0}})}),
               {}});
  c.push_back({"offset workspace, obstacles past the wall, rectangular grid",
               bar_scene({{-3.0, 1.0}, {5.0, 5.0}}, 1.25, 0.0625,
                         {polygon("over the wall", {{-4.0, 2.0}, {-1.0, 2.0}, {-2.0, 3.0}}),
                          polygon("diamond", {{2.0, 1.5}, {3.0, 2.5}, {2.0, 3.5}, {1.0, 2.5}})}),
               {}});
  for (Case& x : c) {
    x.spec.nx = 32;
    x.spec.ny = 32;
    x.spec.ntheta = 24;
  }
  c[6].spec.ny = 16;
  c[6].spec.ntheta = 40;
  return c;
}

// Cells where the grid and the exact test disagree; counts the free cells too.
long disagreements(const Scene& scene, const BarGrid& g, long step, long& free_cells,
                   long& tested) {
  const CollisionModel model = make_collision_model(scene);
  long bad = 0;
  free_cells = 0;
  tested = 0;
  const long n = static_cast<long>(g.free.size());
  for (long idx = 0; idx < n; idx += step) {
    const int i = static_cast<int>(idx % g.spec.nx);
    const int j = static_cast<int>((idx / g.spec.nx) % g.spec.ny);
    const int k = static_cast<int>(idx / (static_cast<long>(g.spec.nx) * g.spec.ny));
    const bool exact = check_bar_collision(model, g.pose(i, j, k), g.spec.margin_m).free;
    ++tested;
    if (exact) ++free_cells;
    if (g.is_free(i, j, k) != exact) {
      if (bad < 5)
        UNSCOPED_INFO("cell " << i << ", " << j << ", " << k << ": exact free " << exact);
      ++bad;
    }
  }
  return bad;
}

// A small local generator (splitmix64), uniform in [0, 1), so random scenes are the same
// everywhere.
double next_unit(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// Star-shaped polygons around random centres; half the scenes snap every vertex, the bar's length
// and radius to quarter cells, where bars touch edges and vertices exactly at cell centres.
Case random_case(std::uint64_t seed) {
  std::uint64_t state = seed;
  const bool snap = next_unit(state) < 0.5;
  Case c{"random", {}, {32, 28, snap ? 24 : 17, 0.0}};
  const double length =
      snap ? 0.25 * std::floor(1.0 + 16.0 * next_unit(state)) : 0.3 + 5.0 * next_unit(state);
  const double pick = next_unit(state);
  const double radius = pick < 0.3   ? 0.0
                        : pick < 0.4 ? 1e-12
                        : snap       ? 0.125 * std::floor(4.0 * next_unit(state))
                                     : 0.4 * next_unit(state);
  std::vector<Obstacle> obstacles;
  const int count = 1 + static_cast<int>(3.0 * next_unit(state));
  for (int o = 0; o < count; ++o) {
    const Vec2 centre{8.0 * next_unit(state), -1.0 + 7.0 * next_unit(state)};
    const int n = 3 + static_cast<int>(7.0 * next_unit(state));
    std::vector<Vec2> points;
    for (int v = 0; v < n; ++v) {
      const double angle = (v + 0.8 * next_unit(state)) * kTwoPi / n;
      const double reach = 0.3 + 2.5 * next_unit(state);
      Vec2 p = centre + reach * Vec2{std::cos(angle), std::sin(angle)};
      if (snap) p = Vec2{std::round(4.0 * p.x()), std::round(4.0 * p.y())} / 4.0;
      points.push_back(p);
    }
    if (polygon_is_simple(points)) obstacles.push_back(polygon("star", points));
  }
  c.scene = bar_scene({{0.0, -1.0}, {8.0, 6.0}}, length, radius, obstacles);
  if (next_unit(state) < 0.3) c.spec.margin_m = 0.1 * next_unit(state);
  return c;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

Scene bundled(const char* name) {
  const std::filesystem::path path =
      std::filesystem::path(DUALARM_SOURCE_DIR) / "scenes" / (std::string(name) + ".json");
  return parse_scene(read_text(path));
}

}  // namespace

TEST_CASE("bar grid cells have their poses at the centres and theta at multiples of the step",
          "[bar_grid]") {
  BarGrid g;
  g.spec = {4, 2, 8, 0.0};
  g.origin = {-1.0, 2.0};
  g.dx = 0.5;
  g.dy = 1.0;
  g.dtheta = kTwoPi / 8;
  CHECK(g.index(3, 1, 7) == 4 * 2 * 8 - 1);
  CHECK(g.index(1, 0, 1) == 9);
  const Pose p = g.pose(3, 1, 2);
  CHECK_THAT(p.x, WithinAbs(0.75, 1e-15));
  CHECK_THAT(p.y, WithinAbs(3.5, 1e-15));
  CHECK_THAT(p.theta, WithinAbs(0.5 * kPi, 1e-15));
}

TEST_CASE("the cell of a pose is the one holding its point and nearest to its angle",
          "[bar_grid]") {
  const Scene s = bar_scene({{-1.0, 2.0}, {3.0, 6.0}}, 1.0, 0.0, {});
  const BarGrid g = build_bar_grid(s, {8, 4, 12, 0.0});
  for (int k = 0; k < 12; ++k) {
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 8; ++i) {
        int a = -1;
        int b = -1;
        int c = -1;
        g.cell_of(g.pose(i, j, k), a, b, c);
        CHECK((a == i && b == j && c == k));
      }
    }
  }
  struct Probe {
    Pose pose;
    int i;
    int j;
    int k;
  };
  const double step = kTwoPi / 12;
  const Probe probe = GENERATE_COPY(
      Probe{{-0.99, 5.99, 0.49 * step}, 0, 3, 0}, Probe{{0.2, 3.1, 0.51 * step}, 2, 1, 1},
      Probe{{-9.0, 60.0, -0.49 * step}, 0, 3, 0}, Probe{{99.0, -3.0, -0.51 * step}, 7, 0, 11},
      Probe{{1.0, 4.0, kTwoPi * 3 + 5.0 * step}, 4, 2, 5}, Probe{{1.0, 4.0, kPi}, 4, 2, 6},
      Probe{{1.0, 4.0, -kPi}, 4, 2, 6}, Probe{{1.0, 4.0, -11.6 * step}, 4, 2, 0});
  int a = -1;
  int b = -1;
  int c = -1;
  g.cell_of(probe.pose, a, b, c);
  CHECK(a == probe.i);
  CHECK(b == probe.j);
  CHECK(c == probe.k);
}

TEST_CASE("the bar test alone agrees with the bar pairs of the full collision query",
          "[bar_grid]") {
  Scene s = bar_scene({{0.0, 0.0}, {10.0, 10.0}}, 2.0, 0.1, {u_shape()});
  for (int a = 0; a < 2; ++a) {
    s.arms[static_cast<std::size_t>(a)].links = {0.5, 0.5};
    s.arms[static_cast<std::size_t>(a)].base = {a == 0 ? 0.5 : 9.5, 9.5};
  }
  Config c;
  c.arms = {std::vector<double>{0.0, 0.0}, std::vector<double>{kPi, 0.0}};
  const CollisionModel model = make_collision_model(s);
  int hits = 0;
  for (int n = 0; n < 400; ++n) {
    c.object = {0.3 + 0.024 * n, 0.2 + 0.0233 * n, 0.05 * n};
    const CollisionResult full = check_collision(model, c);
    const CollisionResult bar = check_bar_collision(model, c.object);
    INFO("pose " << c.object.x << ", " << c.object.y << ", " << c.object.theta);
    CHECK(bar.free == full.free);
    if (!bar.free) {
      ++hits;
      CHECK(bar.a.kind == BodyKind::Bar);
      CHECK(full.b.kind == bar.b.kind);
      CHECK(full.b.index == bar.b.index);
    }
  }
  CHECK(hits > 50);
  CHECK(hits < 350);
  // The margin grows the radius: 0.3 m from the wall is free with 0.1 + 0.15, not with 0.1 + 0.25.
  const Pose near_wall{5.0, 9.7, 0.0};
  CHECK(check_bar_collision(model, near_wall, 0.15).free);
  CHECK_FALSE(check_bar_collision(model, near_wall, 0.25).free);
  CHECK(check_bar_collision(model, near_wall, 0.25).b.kind == BodyKind::Wall);
}

TEST_CASE("every cell of the bar grid agrees with the exact test on hard scenes", "[bar_grid]") {
  for (const Case& c : cases()) {
    INFO(c.name);
    const BarGrid g = build_bar_grid(c.scene, c.spec);
    REQUIRE(g.free.size() == static_cast<std::size_t>(c.spec.nx * c.spec.ny * c.spec.ntheta));
    long free_cells = 0;
    long tested = 0;
    CHECK(disagreements(c.scene, g, 1, free_cells, tested) == 0);
    // Not a vacuous case: both kinds of cells occur.
    CHECK(free_cells > tested / 20);
    CHECK(free_cells < tested - tested / 20);
  }
}

TEST_CASE("every cell of the bar grid agrees with the exact test on random scenes", "[bar_grid]") {
  long exact_checks = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Case c = random_case(seed);
    INFO("seed " << seed);
    const BarGrid g = build_bar_grid(c.scene, c.spec);
    exact_checks += g.exact_checks;
    long free_cells = 0;
    long tested = 0;
    CHECK(disagreements(c.scene, g, 1, free_cells, tested) == 0);
  }
  // Snapped scenes touch at cell centres, so the bands are exercised.
  CHECK(exact_checks > 0);
}

TEST_CASE("cells touching at their centres are settled by the exact test", "[bar_grid]") {
  const Case c = cases()[3];
  const BarGrid g = build_bar_grid(c.scene, c.spec);
  CHECK(g.exact_checks > 0);
  // Horizontal bar (k = 0) in row 16 (y = 4.125): its end touches the left wall at i = 3 and the
  // block's left side at i = 8; touching collides with both.
  CHECK_FALSE(g.is_free(2, 16, 0));
  CHECK_FALSE(g.is_free(3, 16, 0));
  CHECK(g.is_free(4, 16, 0));
  CHECK(g.is_free(7, 16, 0));
  CHECK_FALSE(g.is_free(8, 16, 0));
}

TEST_CASE("the bar grid of the figure scenes agrees with the exact test at full resolution",
          "[bar_grid]") {
  const char* name = GENERATE("figure-2", "figure-3");
  INFO(name);
  const Scene s = bundled(name);
  const BarGrid g = build_bar_grid(s, {});
  REQUIRE(g.free.size() == std::size_t{128} * 128 * 120);
  long free_cells = 0;
  long tested = 0;
  // Every 7th cell: a sample that crosses every row, column and slice.
  CHECK(disagreements(s, g, 7, free_cells, tested) == 0);
  CHECK(free_cells > tested / 10);
  CHECK(free_cells < tested - tested / 10);
  // The intervals decide nearly every cell: the exact test settles only the band cells.
  CHECK(g.exact_checks < static_cast<long>(g.free.size() / 1000));
}

TEST_CASE("a margin blocks the cells within it of an obstacle", "[bar_grid]") {
  const Scene s = bar_scene({{0.0, 0.0}, {10.0, 10.0}}, 2.0, 0.05, {u_shape()});
  const BarGrid plain = build_bar_grid(s, {32, 32, 24, 0.0});
  const BarGrid grown = build_bar_grid(s, {32, 32, 24, 0.3});
  long plain_free = 0;
  long grown_free = 0;
  for (std::size_t n = 0; n < plain.free.size(); ++n) {
    // Growing the bar never frees a cell.
    if (plain.free[n] == 0) CHECK(grown.free[n] == 0);
    plain_free += plain.free[n];
    grown_free += grown.free[n];
  }
  CHECK(grown_free < plain_free);
}

TEST_CASE("square cells of a given size stop short of the workspace and agree with the exact test",
          "[bar_grid]") {
  const Scene s = bundled("figure-1");
  BarGridSpec spec{50, 40, 24, 0.0};
  spec.cell_m = 0.17;  // 8.5 x 6.8 m of figure-1's 10 x 8
  const BarGrid g = build_bar_grid(s, spec);
  CHECK(g.dx == 0.17);
  CHECK(g.dy == 0.17);
  CHECK_THAT(g.pose(49, 39, 0).x, WithinAbs(0.17 * 49.5, 1e-12));
  CHECK_THAT(g.pose(49, 39, 0).y, WithinAbs(0.17 * 39.5, 1e-12));
  long free_cells = 0;
  long tested = 0;
  CHECK(disagreements(s, g, 1, free_cells, tested) == 0);
  CHECK(free_cells > tested / 10);
  CHECK(free_cells < tested - tested / 10);
}

TEST_CASE("the bar grid asks keep_going every few thousand rows of work, inside a slice too",
          "[bar_grid]") {
  // 200 polygons, most of 1000 vertices: a slice sweeps 200 000 edges, each over a row or more,
  // so a poll every 4096 rows of work comes 50 times a slice where one poll per slice came once
  const Scene scene = test::cluttered("scenes/figure-2", 200, 1000);
  REQUIRE(scene.obstacles.size() == 200);
  BarGridSpec spec;
  spec.nx = 32;
  spec.ny = 32;
  spec.ntheta = 4;
  long calls = 0;
  const BarGrid all = build_bar_grid(scene, spec, [&] { return ++calls > 0; });
  REQUIRE_FALSE(all.stopped);
  CHECK(calls >= spec.ntheta * test::edge_count(scene) / 4096);
  // polling leaves every cell as it was
  const BarGrid plain = build_bar_grid(scene, spec);
  CHECK(plain.free.size() == all.free.size());
  CHECK(std::equal(plain.free.begin(), plain.free.end(), all.free.begin()));
  CHECK(plain.exact_checks == all.exact_checks);
  // a stop at the third call comes within the first slice: fewer exact tests than a slice has
  long asked = 0;
  const BarGrid stopped = build_bar_grid(scene, spec, [&] { return ++asked < 3; });
  CHECK(stopped.stopped);
  CHECK(asked == 3);
}
