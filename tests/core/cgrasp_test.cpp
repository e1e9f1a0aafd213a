// C_grasp grids and their connected components (Planner 2's first layer): every cell's verdict
// against Validity, cells grasped, components that the geometry separates (the chain of arms and
// bar passes over a block or under it, never from one to the other), an obstacle out of reach
// that changes nothing, cancellation and the time limit, determinism, and configurations mapped
// to their component.

#include "support.h"

#include "dualarm/cgrasp.h"

#include "dualarm/kinematics.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace dualarm {
namespace {

using test::read_repo_file;

Scene test_scene(const std::string& name) {
  return parse_scene(read_repo_file("tests/data/scenes/" + name + ".json"));
}

CgraspSettings coarse(int cells = 36) {
  CgraspSettings s;
  s.cells_per_turn = cells;  // 10 degrees: fast, and the wasm build runs the same tests
  return s;
}

CgraspGrid build(const Scene& scene, const Validity& validity, std::array<int, 2> pairing,
                 const CgraspSettings& settings = coarse()) {
  PlanContext context(1, 60.0);
  return build_cgrasp(scene, validity, pairing, settings, context);
}

Config config_of(const Scene& scene, const CgraspGrid& g, long cell) {
  Config c;
  REQUIRE(cgrasp_config(scene, g, cell, c));
  return c;
}

// Winding number of the closed chain base 1, elbow 1, effector 1, effector 2, elbow 2, base 2
// (and back along the bases' line) around p: the block inside the loop (chain over it) or not.
int winding(const Scene& scene, const Config& c, const Vec2& p) {
  const ArmPoints a = forward_kinematics(scene.arms[0], c.arms[0]);
  const ArmPoints b = forward_kinematics(scene.arms[1], c.arms[1]);
  const std::vector<Vec2> loop{a.p[0], a.p[1], a.p[2], b.p[2], b.p[1], b.p[0]};
  double turn = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 u = loop[i] - p;
    const Vec2 v = loop[(i + 1) % loop.size()] - p;
    turn += std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  }
  return static_cast<int>(std::lround(turn / kTwoPi));
}

}  // namespace

TEST_CASE("cgrasp cells agree with Validity and hold the bar", "[cgrasp]") {
  const std::string name = GENERATE(as<std::string>(), "p2-free", "p2-block");
  const Scene scene = test_scene(name);
  const Validity validity(scene);
  for (const std::array<int, 2> pairing : {std::array<int, 2>{0, 1}, std::array<int, 2>{1, 0}}) {
    const CgraspGrid g = build(scene, validity, pairing);
    INFO(name << " pairing " << pairing[0] << pairing[1] << ": " << g.message);
    REQUIRE(g.status == PlanStatus::Solved);
    REQUIRE(g.n == 36);
    REQUIRE(g.cells() == 2L * 36 * 36 * 36);
    CHECK(g.free_cells + g.blocked_cells + g.unreachable_cells == g.cells());
    CHECK(g.free_cells > 500);
    CHECK(g.unreachable_cells > 0);
    CHECK(g.collision_checks > 0);
    long sum = 0;
    for (const long z : g.component_sizes) sum += z;
    CHECK(sum == g.free_cells);
    long checked_blocked = 0;
    for (long cell = 0; cell < g.cells(); ++cell) {
      const CellState s = g.state(cell);
      Config c;
      const bool reachable = cgrasp_config(scene, g, cell, c);
      if (s == CellState::Unreachable) {
        CHECK_FALSE(reachable);
        continue;
      }
      if (!reachable) {
        // only a slice where arm 1 is past a limit is blocked before arm 2 is solved
        CHECK(s == CellState::Blocked);
        const std::vector<JointLimit>& l = scene.arms[0].limits;
        const bool past = (l[0].limited && !(l[0].lo <= c.arms[0][0] && c.arms[0][0] <= l[0].hi)) ||
                          (l[1].limited && !(l[1].lo <= c.arms[0][1] && c.arms[0][1] <= l[1].hi));
        if (!past) FAIL("cell " << cell << " is blocked and arm 2 cannot reach it");
        ++checked_blocked;
        continue;
      }
      if (s == CellState::Blocked) {
        if (!validity.is_free(c))
          ++checked_blocked;
        else
          FAIL("cell " << cell << " is blocked but Validity finds it free");
        continue;
      }
      if (!validity.is_free(c)) FAIL("cell " << cell << " is free but Validity finds it blocked");
      REQUIRE(g.component(cell) >= 0);
      for (std::size_t a = 0; a < 2; ++a) {
        const Vec2 e = effector_point(scene.arms[a], c.arms[a]);
        const Vec2 gp = grasp_point(scene.object, c.object, pairing[a]);
        if (!((e - gp).norm() <= 1e-9))
          FAIL("cell " << cell << " arm " << a << " off by " << (e - gp).norm());
      }
    }
    CHECK(checked_blocked == g.blocked_cells);
    // free space is mostly one piece; the rest are slivers at joint limits and singularities (the
    // block splits it, see below)
    long largest = 0;
    for (const long z : g.component_sizes) largest = std::max(largest, z);
    if (name == "p2-free") CHECK(largest > g.free_cells / 2);
  }
}

TEST_CASE("cgrasp keeps the chain over a block apart from the chain under it", "[cgrasp]") {
  const Scene free_scene = test_scene("p2-free");
  const Scene scene = test_scene("p2-block");
  const Validity free_validity(free_scene);
  const Validity validity(scene);
  const CgraspGrid open = build(free_scene, free_validity, {0, 1});
  const CgraspGrid g = build(scene, validity, {0, 1});
  REQUIRE(open.status == PlanStatus::Solved);
  REQUIRE(g.status == PlanStatus::Solved);
  const Vec2 centre{5.0, 2.6};
  // Geometry: the loop's winding number around the block changes only if the chain crosses it,
  // so it is the same all over a component. Adjacency that jumped the block would break this.
  std::vector<int> winding_of(g.component_sizes.size(), 99);
  std::array<long, 2> cells_by_class{};  // over (winding != 0), under
  long over = -1;
  long under = -1;
  for (long cell = 0; cell < g.cells(); ++cell) {
    const int comp = g.component(cell);
    if (comp < 0) continue;
    // every cell free with the block is free without it
    REQUIRE(open.state(cell) == CellState::Free);
    const int w = winding(scene, config_of(scene, g, cell), centre);
    int& known = winding_of[static_cast<std::size_t>(comp)];
    if (known == 99) known = w;
    if (known != w) FAIL("component " << comp << " holds windings " << known << " and " << w);
    ++cells_by_class[w != 0 ? 0 : 1];
    const long size = g.component_sizes[static_cast<std::size_t>(comp)];
    long& pick = w != 0 ? over : under;
    if (pick < 0 || size > g.component_sizes[static_cast<std::size_t>(g.component(pick))])
      pick = cell;
  }
  // Both classes exist, so at least two components; the largest of each differ with the block
  // and are one component without it.
  REQUIRE(cells_by_class[0] > 0);
  REQUIRE(cells_by_class[1] > 0);
  REQUIRE(over >= 0);
  REQUIRE(under >= 0);
  CHECK(g.component(over) != g.component(under));
  CHECK(open.component(over) == open.component(under));
  CHECK(g.free_cells < open.free_cells);
  // The scene's start holds the bar over the block; a grasp of the bar under it, between the
  // block and the shoulders, falls in another component, with the winding of its class.
  const int start_component = cgrasp_component_of(scene, validity, g, scene.start);
  REQUIRE(start_component >= 0);
  CHECK(winding_of[static_cast<std::size_t>(start_component)] != 0);
  const Pose low{5.0, 1.8, 0.0};
  int under_component = -1;
  for (const GraspConfig& gc : grasp_configurations(scene, low, {0, 1})) {
    Config c;
    c.object = low;
    c.arms = {std::vector<double>{gc.q[0][0], gc.q[0][1]},
              std::vector<double>{gc.q[1][0], gc.q[1][1]}};
    if (!validity.is_free(c)) continue;
    CHECK(winding(scene, c, centre) == 0);
    under_component = cgrasp_component_of(scene, validity, g, c);
    if (under_component >= 0) break;
  }
  REQUIRE(under_component >= 0);
  CHECK(winding_of[static_cast<std::size_t>(under_component)] == 0);
  CHECK(under_component != start_component);
}

TEST_CASE("cgrasp ignores an obstacle out of everything's reach", "[cgrasp]") {
  const Scene base = test_scene("p2-free");
  Scene scene = base;
  scene.obstacles.push_back(
      {"far", {Vec2{9.6, 7.6}, Vec2{9.9, 7.6}, Vec2{9.9, 7.9}, Vec2{9.6, 7.9}}, {}});
  const Validity base_validity(base);
  const Validity validity(scene);
  const CgraspGrid a = build(base, base_validity, {0, 1});
  const CgraspGrid b = build(scene, validity, {0, 1});
  REQUIRE(b.status == PlanStatus::Solved);
  CHECK(a.data->state == b.data->state);
  CHECK(a.data->free_component == b.data->free_component);
  CHECK(a.component_sizes == b.component_sizes);
}

TEST_CASE("cgrasp gives the same grid twice", "[cgrasp]") {
  const Scene scene = test_scene("p2-block");
  const Validity validity(scene);
  const CgraspGrid a = build(scene, validity, {1, 0});
  const CgraspGrid b = build(scene, validity, {1, 0});
  REQUIRE(a.status == PlanStatus::Solved);
  CHECK(a.data->state == b.data->state);
  CHECK(a.data->free_component == b.data->free_component);
  CHECK(a.component_sizes == b.component_sizes);
  CHECK(a.data->arm2 == b.data->arm2);
  CHECK(a.collision_checks == b.collision_checks);
}

TEST_CASE("cgrasp honours cancellation and the time limit", "[cgrasp]") {
  const Scene scene = test_scene("p2-free");
  const Validity validity(scene);
  int calls = 0;
  PlanContext cancelled(1, 60.0, [&](double, std::string_view) { return ++calls < 3; });
  cancelled.report_interval_s = 0.0;
  const CgraspGrid c = build_cgrasp(scene, validity, {0, 1}, coarse(), cancelled);
  CHECK(c.status == PlanStatus::Cancelled);
  CHECK(calls == 3);
  CHECK_FALSE(c.message.empty());
  PlanContext late(1, 0.0);
  const CgraspGrid t = build_cgrasp(scene, validity, {0, 1}, coarse(), late);
  CHECK(t.status == PlanStatus::Timeout);
  CHECK(cgrasp_component_of(scene, validity, t, scene.start) == -1);
}

TEST_CASE("cgrasp refuses what it cannot grid", "[cgrasp]") {
  const Scene scene = test_scene("p2-free");
  const Validity validity(scene);
  Scene above = scene;
  above.arms_layer = ArmsLayer::Above;
  const Validity above_validity(above);
  CHECK(build(above, above_validity, {0, 1}).status == PlanStatus::InvalidScene);
  CgraspSettings bad = coarse(2);
  const CgraspGrid g = build(scene, validity, {0, 1}, bad);
  CHECK(g.status == PlanStatus::InvalidScene);
  CHECK(g.message.find("cells_per_turn") != std::string::npos);
  CHECK(build(scene, validity, {1, 1}).status == PlanStatus::InvalidScene);
  CgraspSettings huge = coarse(400);
  CHECK(build(scene, validity, {0, 1}, huge).message.find("max_cells") != std::string::npos);
  CgraspSettings vast = coarse(900);  // 1.46e9 cells: within a 32-bit long, beyond 2^30
  vast.max_cells = std::numeric_limits<long>::max();
  CHECK(build(scene, validity, {0, 1}, vast).message.find("indexed") != std::string::npos);
  CgraspSettings loose = coarse();
  loose.closeness_increments = std::nan("");
  CHECK(build(scene, validity, {0, 1}, loose).status == PlanStatus::InvalidScene);
  // the closed chain's bounds too (grasp_grid_options.h): 36 cells per turn, half a turn is 18
  loose.closeness_increments = 18.5;
  CHECK(build(scene, validity, {0, 1}, loose).message ==
        "closeness_increments must be > 0 and at most half a turn (18 increments), not 18.5");
  loose.closeness_increments = 18.0;
  loose.glue_increments = -1.0;
  CHECK(build(scene, validity, {0, 1}, loose).message.find("glue_increments") != std::string::npos);
}

TEST_CASE("cgrasp maps a grasp configuration to its component", "[cgrasp]") {
  const Scene scene = test_scene("p2-block");
  const Validity validity(scene);
  const CgraspGrid g = build(scene, validity, {0, 1});
  REQUIRE(g.status == PlanStatus::Solved);
  int mapped = 0;
  for (long cell = 0; cell < g.cells(); cell += 7) {
    const int comp = g.component(cell);
    if (comp < 0) continue;
    // a grasp configuration off the grid: arm 1 and the passive angle moved by a third of a step
    Config c = config_of(scene, g, cell);
    const double d = g.step / 3.0;
    c.arms[0][0] += d;
    c.arms[0][1] -= d;
    const Vec2 e = effector_point(scene.arms[0], c.arms[0]);
    const double theta = c.object.theta + d * 0.5;
    const Vec2 gp = scene.object.grasp_points[0];
    c.object = {e.x() - (std::cos(theta) * gp.x() - std::sin(theta) * gp.y()),
                e.y() - (std::sin(theta) * gp.x() + std::cos(theta) * gp.y()), theta};
    const Ik2Result ik = ik_2link(scene.arms[1].base, scene.arms[1].links[0],
                                  scene.arms[1].links[1], grasp_point(scene.object, c.object, 1));
    if (ik.count == 0) continue;
    const Ik2& s = ik.solutions[cell < g.cells() / 2 ? 0 : 1];
    c.arms[1] = {nearest_equivalent(s.q1, c.arms[1][0]), nearest_equivalent(s.q2, c.arms[1][1])};
    if (!validity.is_free(c)) continue;
    long found = -1;
    const int got = cgrasp_component_of(scene, validity, g, c, &found);
    if (got < 0) continue;  // no free cell near enough with arm 2 alike: allowed, counted below
    ++mapped;
    INFO("cell " << cell << " found " << found);
    CHECK(g.state(found) == CellState::Free);
    CHECK(got == g.component(found));
    if (found == cell) CHECK(got == comp);
    // exactly on the grid, a cell maps to itself
    long self = -1;
    CHECK(cgrasp_component_of(scene, validity, g, config_of(scene, g, cell), &self) == comp);
    CHECK(self == cell);
  }
  CHECK(mapped > 20);
  // not holding the bar: no component
  Config loose = config_of(scene, g, 0);
  loose.object.x += 0.01;
  CHECK(cgrasp_component_of(scene, validity, g, loose) == -1);
}

}  // namespace dualarm

namespace dualarm {

TEST_CASE("cgrasp glues arm 2's elbow branches where its links align", "[cgrasp]") {
  const Scene scene = test_scene("p2-free");
  const Validity validity(scene);
  // Components holding cells of both sub-grids, and the adjacent pairs across them.
  auto spanning = [&](const CgraspGrid& g, long& glued_pairs) {
    const long half = g.cells() / 2;
    std::vector<int> seen(g.component_sizes.size(), 0);
    glued_pairs = 0;
    for (long cell = 0; cell < g.cells(); ++cell) {
      const int comp = g.component(cell);
      if (comp < 0) continue;
      seen[static_cast<std::size_t>(comp)] |= cell < half ? 1 : 2;
      if (cell < half && cgrasp_adjacent(g, cell, cell + half)) {
        ++glued_pairs;
        // glued only where arm 2 is almost straight or folded, and the two are alike
        const std::array<double, 2> a = g.arm2_angles(cell);
        const std::array<double, 2> b = g.arm2_angles(cell + half);
        CHECK((std::abs(a[1]) <= g.glue_rad + 1e-6 || std::abs(a[1]) >= kPi - g.glue_rad - 1e-6));
        CHECK(std::abs(wrap_angle(a[0] - b[0])) <= g.closeness_rad + 1e-6);
      }
    }
    return std::count(seen.begin(), seen.end(), 3);
  };
  long glued = 0;
  const CgraspGrid g = build(scene, validity, {0, 1});
  CHECK(spanning(g, glued) >= 1);
  CHECK(glued > 0);
  CgraspSettings unglued = coarse();
  unglued.glue_increments = 0.0;
  const CgraspGrid u = build(scene, validity, {0, 1}, unglued);
  CHECK(spanning(u, glued) == 0);
  CHECK(glued == 0);
  CHECK(u.component_sizes.size() > g.component_sizes.size());
  // the adjacency is the grid's: not between cells two steps apart, nor a cell and itself
  for (long cell = 0; cell < g.cells(); ++cell) {
    if (g.component(cell) < 0) continue;
    CHECK_FALSE(cgrasp_adjacent(g, cell, cell));
    const long two_on = (cell / g.n) * g.n + (cell % g.n + 2) % g.n;
    CHECK_FALSE(cgrasp_adjacent(g, cell, two_on));
  }
}

}  // namespace dualarm

namespace dualarm {

// The same cells and components natively and in wasm: a digest of the grid, recorded once.
TEST_CASE("cgrasp grid digest", "[cgrasp]") {
  const Scene scene = test_scene("p2-block");
  const Validity validity(scene);
  const CgraspGrid g = build(scene, validity, {0, 1});
  REQUIRE(g.status == PlanStatus::Solved);
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  auto mix = [&](std::uint64_t v) {
    for (int b = 0; b < 8; ++b) {
      h ^= (v >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  for (long cell = 0; cell < g.cells(); ++cell) {
    mix(static_cast<std::uint64_t>(g.state(cell)));
    mix(static_cast<std::uint64_t>(static_cast<std::int64_t>(g.component(cell))));
  }
  INFO("free " << g.free_cells << " components " << g.component_sizes.size() << " digest " << h);
  // (recorded again when the gripper's exempt tip grew from 1e-6 m to the gripper length)
  CHECK(g.free_cells == 1832);
  CHECK(g.component_sizes.size() == 95);
  CHECK(h == 14532378297475853145ull);
}

}  // namespace dualarm

namespace dualarm {

TEST_CASE("cgrasp turns the first pairing's grid into the second's for symmetric grasp points",
          "[cgrasp]") {
  const Scene scene = test_scene("p2-block");
  const Validity validity(scene);
  REQUIRE(cgrasp_pairings_mirror(scene, coarse()));
  CHECK_FALSE(cgrasp_pairings_mirror(scene, coarse(35)));  // psi + pi is not a cell
  Scene offset = scene;
  offset.object.grasp_points[1] = {0.5, 0.0};  // not symmetric about the middle
  CHECK_FALSE(cgrasp_pairings_mirror(offset, coarse()));

  PlanContext context;
  const CgraspGrid built = build(scene, validity, {1, 0});
  const CgraspGrid mirrored = cgrasp_mirrored(build(scene, validity, {0, 1}), context);
  REQUIRE(mirrored.status == PlanStatus::Solved);
  CHECK(mirrored.pairing == std::array<int, 2>{1, 0});
  CHECK(mirrored.collision_checks == 0);
  // The same physical configurations: the states agree but for cells on a boundary, where the
  // two computations of one pose differ in the last bits.
  long differ = 0;
  for (long c = 0; c < built.cells(); ++c) {
    const CellState a = built.state(c);
    const CellState b = mirrored.state(c);
    if (a != b) {
      ++differ;
      continue;
    }
    if (a != CellState::Free) continue;
    const std::array<double, 2> qa = built.arm2_angles(c);
    const std::array<double, 2> qb = mirrored.arm2_angles(c);
    CHECK(std::abs(wrap_angle(qa[0] - qb[0])) < 1e-5);
    CHECK(std::abs(qa[1] - qb[1]) < 1e-5);
  }
  CHECK(differ <= built.free_cells / 1000);
  // and the mirrored cells hold the bar with the second pairing, as cgrasp_config computes them
  long tested = 0;
  for (long c = 0; c < mirrored.cells(); c += 97) {
    if (mirrored.state(c) != CellState::Free) continue;
    Config config;
    REQUIRE(cgrasp_config(scene, mirrored, c, config));
    for (std::size_t a = 0; a < 2; ++a) {
      const Vec2 e = effector_point(scene.arms[a], config.arms[a]);
      CHECK((e - grasp_point(scene.object, config.object, mirrored.pairing[a])).norm() < 1e-9);
    }
    ++tested;
  }
  CHECK(tested > 10);
  // components: the same partition up to those boundary cells
  std::vector<long> a = built.component_sizes;
  std::vector<long> b = mirrored.component_sizes;
  std::sort(a.rbegin(), a.rend());
  std::sort(b.rbegin(), b.rend());
  REQUIRE_FALSE(a.empty());
  REQUIRE_FALSE(b.empty());
  CHECK(std::abs(a.front() - b.front()) <= differ + 1);
  long sum = 0;
  for (const long s : b) sum += s;
  CHECK(sum == mirrored.free_cells);
}

}  // namespace dualarm
