// The closed chain of two 3-link arms (Planner 3's first layer): grid points solved and found
// again, the grasp they make and its limits, the adjacency (symmetric, irreflexive, mostly held
// in free space, refused where a joint jumps, glued elbows), the cross-section scans against
// Validity (a constructed free grasp found, none where the bar cannot be grasped), settings
// refused with their message, and the same results twice.

#include "support.h"

#include "dualarm/chain3.h"

#include "dualarm/collision.h"
#include "dualarm/kinematics.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace dualarm {
namespace {

using test::read_repo_file;
using test::TestRandom;

Scene scene_file(const std::string& path) {
  return parse_scene(read_repo_file(path));
}

Chain3Grid grid_of(const Scene& scene, const Chain3Settings& settings = {}) {
  Chain3Grid g = make_chain3_grid(scene, settings);
  INFO(g.message);
  REQUIRE(g.status == PlanStatus::Solved);
  return g;
}

int pick(TestRandom& r, int n) {
  return std::min(n - 1, static_cast<int>(r.uniform(0.0, static_cast<double>(n))));
}

Chain3Coords random_point(TestRandom& r, const Chain3Grid& g) {
  Chain3Coords c;
  c.ix = pick(r, g.nx);
  c.iy = pick(r, g.ny);
  c.itheta = pick(r, g.n);
  c.iphi = {pick(r, g.n), pick(r, g.n)};
  c.elbow = {pick(r, 2) == 0 ? +1 : -1, pick(r, 2) == 0 ? +1 : -1};
  c.pairing = pick(r, 2) == 0 ? std::array<int, 2>{0, 1} : std::array<int, 2>{1, 0};
  return c;
}

// A reachable grid point, drawn at random.
Chain3Coords reachable_point(TestRandom& r, const Scene& scene, const Chain3Grid& g) {
  Config c;
  for (int tries = 0; tries < 100000; ++tries) {
    const Chain3Coords p = random_point(r, g);
    if (chain3_config(scene, g, p, c)) return p;
  }
  FAIL("no reachable grid point drawn");
  return {};
}

// The largest joint difference between two solved points (limited joints plainly, others modulo
// 2 pi), in rad: the test's own measure of a jump.
double largest_joint_change(const Scene& scene, const Chain3Joints& a, const Chain3Joints& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const bool limited = scene.arms[i].limits[j].limited;
      const double d = a.q[i][j] - b.q[i][j];
      m = std::max(m, std::abs(limited ? d : std::remainder(d, kTwoPi)));
    }
  }
  return m;
}

// Every grid neighbour candidate of p: one index +-1 on one axis or none, any elbows, p excluded.
std::vector<Chain3Coords> candidates(const Chain3Grid& g, const Chain3Coords& p) {
  std::vector<Chain3Coords> out;
  for (int axis = 0; axis < 6; ++axis) {
    for (const int delta : {-1, +1}) {
      if (axis == 5 && delta == +1) continue;
      Chain3Coords d = p;
      if (axis == 0) d.ix += delta;
      if (axis == 1) d.iy += delta;
      if (axis == 2) d.itheta = (d.itheta + delta + g.n) % g.n;
      if (axis == 3) d.iphi[0] = (d.iphi[0] + delta + g.n) % g.n;
      if (axis == 4) d.iphi[1] = (d.iphi[1] + delta + g.n) % g.n;
      if (d.ix < 0 || d.ix >= g.nx || d.iy < 0 || d.iy >= g.ny) continue;
      for (const int e0 : {+1, -1}) {
        for (const int e1 : {+1, -1}) {
          Chain3Coords e = d;
          e.elbow = {e0, e1};
          if (!(e == p)) out.push_back(e);
        }
      }
    }
  }
  return out;
}

// The test's own enumeration of one arm's grid phis to a target: held joints within limits, in
// the scans' order (phi ascending, elbow +1 then -1).
struct ArmEntry {
  int k = 0;
  int elbow = 1;
  std::array<double, 3> q{};
};
std::vector<ArmEntry> enumerate_arm(const Arm& arm, const Vec2& target, const Chain3Grid& g) {
  std::vector<ArmEntry> out;
  for (int k = 0; k < g.n; ++k) {
    const Ik3Result ik = ik_3link(arm, target, wrap_angle(k * g.step_rad));
    if (ik.count == 0) continue;
    for (std::size_t b = 0; b < 2; ++b) {
      ArmEntry e{k, b == 0 ? +1 : -1, ik.solutions[b]};
      bool ok = true;
      for (std::size_t j = 0; j < 3; ++j) {
        const JointLimit& l = arm.limits[j];
        if (!l.limited) continue;
        e.q[j] = nearest_equivalent(e.q[j], 0.5 * (l.lo + l.hi));
        ok = ok && l.lo <= e.q[j] && e.q[j] <= l.hi;
      }
      if (ok) out.push_back(e);
    }
  }
  return out;
}

void require_same_arm(const std::vector<double>& a, const std::array<double, 3>& b) {
  REQUIRE(a.size() == 3);
  for (std::size_t j = 0; j < 3; ++j) REQUIRE_THAT(a[j], Catch::Matchers::WithinAbs(b[j], 1e-12));
}

}  // namespace

TEST_CASE("chain3 grid points hold the bar within the limits and map back to themselves",
          "[chain3]") {
  const std::string path = GENERATE(as<std::string>(), "scenes/figure-1.json",
                                    "scenes/figure-5.json", "tests/data/scenes/p3-free.json");
  INFO(path);
  const Scene scene = scene_file(path);
  const Chain3Grid g = grid_of(scene);
  CHECK(g.n == 120);
  // automatic: half the grasp points' spread times the angular step (figure-1 and figure-5 hold
  // the bar 5 cm beyond its ends)
  const double half_spread =
      0.5 * (scene.object.grasp_points[1] - scene.object.grasp_points[0]).norm();
  CHECK_THAT(g.step_m, Catch::Matchers::WithinRel(half_spread * kTwoPi / 120.0, 1e-12));
  CHECK(g.nx == static_cast<int>(std::floor(10.0 / g.step_m)));
  CHECK(g.ny == static_cast<int>(std::floor(8.0 / g.step_m)));
  TestRandom r{42};
  int reachable = 0;
  int out_of_reach = 0;
  int past_limits = 0;
  for (int t = 0; t < 4000; ++t) {
    const Chain3Coords p = random_point(r, g);
    Chain3Joints j;
    Config c;
    const bool ok = chain3_joints(scene, g, p, j);
    REQUIRE(chain3_config(scene, g, p, c) == ok);
    // the bar pose is the grid's
    REQUIRE_THAT(c.object.x,
                 Catch::Matchers::WithinAbs(g.origin.x() + (p.ix + 0.5) * g.step_m, 1e-12));
    REQUIRE(scene.workspace.lo.x() < c.object.x);
    REQUIRE(c.object.x < scene.workspace.hi.x());
    REQUIRE(scene.workspace.lo.y() < c.object.y);
    REQUIRE(c.object.y < scene.workspace.hi.y());
    if (!ok) {
      for (std::size_t a = 0; a < 2; ++a) {
        if (j.reached[a]) continue;
        // out of reach: the wrist (grasp point less the last link at phi) is off the annulus
        const Arm& arm = scene.arms[a];
        const double phi = p.iphi[a] * g.step_rad;
        const Vec2 wrist = grasp_point(scene.object, c.object, p.pairing[a]) -
                           arm.links[2] * Vec2{std::cos(phi), std::sin(phi)};
        const double d = (wrist - arm.base).norm();
        CHECK((d < std::abs(arm.links[0] - arm.links[1]) + 1e-9 ||
               d > arm.links[0] + arm.links[1] - 1e-9));
      }
      if (j.reached[0] && j.reached[1]) {
        ++past_limits;
        CHECK_FALSE(within_joint_limits(scene, c));
      } else {
        ++out_of_reach;
      }
      continue;
    }
    ++reachable;
    CHECK(within_joint_limits(scene, c));
    for (std::size_t a = 0; a < 2; ++a) {
      const Vec2 e = effector_point(scene.arms[a], c.arms[a]);
      const Vec2 gp = grasp_point(scene.object, c.object, p.pairing[a]);
      if (!((e - gp).norm() <= 1e-9))
        FAIL("arm " << a << " off its grasp point by " << (e - gp).norm());
      // the last link at the grid's phi, the elbow on the grid's branch
      const double phi = c.arms[a][0] + c.arms[a][1] + c.arms[a][2];
      CHECK(std::abs(std::remainder(phi - p.iphi[a] * g.step_rad, kTwoPi)) < 1e-12);
      CHECK(c.arms[a][1] * p.elbow[a] >= 0.0);
    }
    Chain3Coords back;
    REQUIRE(chain3_coords_of(scene, g, c, p.pairing, back));
    CHECK(back == p);
    // moved by less than half a step on every axis, the same point
    Config near = c;
    near.object.x += 0.3 * g.step_m;
    near.object.y -= 0.3 * g.step_m;
    near.object.theta += 0.3 * g.step_rad;
    bool moved_ok = true;
    for (std::size_t a = 0; a < 2 && moved_ok; ++a) {
      const Ik3Result ik =
          ik_3link(scene.arms[a], grasp_point(scene.object, near.object, p.pairing[a]),
                   p.iphi[a] * g.step_rad - 0.3 * g.step_rad);
      moved_ok = ik.count > 0;
      if (moved_ok)
        near.arms[a].assign(ik.solutions[p.elbow[a] > 0 ? 0 : 1].begin(),
                            ik.solutions[p.elbow[a] > 0 ? 0 : 1].end());
    }
    if (moved_ok) {
      Chain3Coords moved;
      REQUIRE(chain3_coords_of(scene, g, near, p.pairing, moved));
      CHECK(moved == p);
    }
    // not holding the bar, or with the other pairing: no grid point
    Config loose = c;
    loose.object.x += 0.01;
    CHECK_FALSE(chain3_coords_of(scene, g, loose, p.pairing, back));
    const std::array<int, 2> other{p.pairing[1], p.pairing[0]};
    CHECK_FALSE(chain3_coords_of(scene, g, c, other, back));
  }
  INFO("reachable " << reachable << " out of reach " << out_of_reach << " past limits "
                    << past_limits);
  CHECK(reachable > 100);
  CHECK(out_of_reach > 100);
  const bool limited = scene.arms[0].limits[0].limited;
  CHECK((limited ? past_limits > 100 : past_limits == 0));
}

TEST_CASE("chain3 adjacency is symmetric, holds in free space and fails where a joint jumps",
          "[chain3]") {
  const std::string path =
      GENERATE(as<std::string>(), "scenes/figure-1.json", "tests/data/scenes/p3-free.json");
  INFO(path);
  const Scene scene = scene_file(path);
  const Chain3Grid g = grid_of(scene);
  TestRandom r{7};
  std::vector<Chain3Coords> listed;
  long held = 0;
  long refused = 0;
  long jumps_refused = 0;
  for (int t = 0; t < 300; ++t) {
    const Chain3Coords p = reachable_point(r, scene, g);
    CHECK_FALSE(chain3_adjacent(scene, g, p, p));
    chain3_neighbours(scene, g, p, listed);
    Chain3Joints jp;
    REQUIRE(chain3_joints(scene, g, p, jp));
    for (const Chain3Coords& q : candidates(g, p)) {
      const bool ab = chain3_adjacent(scene, g, p, q);
      CHECK(ab == chain3_adjacent(scene, g, q, p));
      // chain3_neighbours lists exactly the adjacent candidates
      CHECK(ab == (std::find(listed.begin(), listed.end(), q) != listed.end()));
      Chain3Joints jq;
      const bool reachable = chain3_joints(scene, g, q, jq);
      if (q.elbow != p.elbow) {
        // an elbow changes only in the glue of both points
        if (ab) {
          for (std::size_t a = 0; a < 2; ++a) {
            if (q.elbow[a] == p.elbow[a]) continue;
            for (const double e : {jp.elbow_abs[a], jq.elbow_abs[a]}) {
              CHECK((e <= g.glue_rad + 1e-9 || e >= kPi - g.glue_rad - 1e-9));
            }
          }
        }
        continue;
      }
      if (!reachable) {
        CHECK_FALSE(ab);
        continue;
      }
      const double change = largest_joint_change(scene, jp, jq);
      CHECK(ab == (change <= g.closeness_rad + 1e-9));
      if (ab) {
        ++held;
      } else {
        ++refused;
        // a jump: near a singular posture of one of the arms
        if (std::min(jp.elbow_abs[0], jp.elbow_abs[1]) < 0.35 ||
            std::max(jp.elbow_abs[0], jp.elbow_abs[1]) > kPi - 0.35) {
          ++jumps_refused;
        }
      }
    }
    CHECK(listed.size() <= 43);
  }
  INFO("held " << held << " refused " << refused << " near singular " << jumps_refused);
  // most reachable neighbours with the same elbows are adjacent; most refusals are at singular
  // postures
  CHECK(held > 9 * refused);
  CHECK(refused > 0);
  CHECK(jumps_refused * 2 > refused);
  // two steps apart is never adjacent
  const Chain3Coords p = reachable_point(r, scene, g);
  Chain3Coords two = p;
  two.itheta = (two.itheta + 2) % g.n;
  CHECK_FALSE(chain3_adjacent(scene, g, p, two));
  Chain3Coords diagonal = p;
  diagonal.itheta = (diagonal.itheta + 1) % g.n;
  diagonal.iphi[0] = (diagonal.iphi[0] + 1) % g.n;
  CHECK_FALSE(chain3_adjacent(scene, g, p, diagonal));
  Chain3Coords other = p;
  other.pairing = {p.pairing[1], p.pairing[0]};
  CHECK_FALSE(chain3_adjacent(scene, g, p, other));
}

TEST_CASE("chain3 refuses a joint jump next to a stretched arm and glues its elbows there",
          "[chain3]") {
  const Scene scene = scene_file("tests/data/scenes/p3-free.json");
  Chain3Settings wide;
  // glued points drawn often enough; at most half of closeness, so that the two branches, whose
  // elbows differ by twice |q2|, are close
  wide.glue_increments = 1.5;
  const Chain3Grid g = grid_of(scene, wide);
  TestRandom r{11};
  std::vector<Chain3Coords> listed;
  int glued_points = 0;
  int glued_links = 0;
  int near_stretched = 0;
  int jump_refused = 0;
  for (int t = 0; t < 200000 && (glued_points < 20 || near_stretched < 20); ++t) {
    const Chain3Coords p = random_point(r, g);
    Chain3Joints j;
    if (!chain3_joints(scene, g, p, j)) continue;
    const double e = j.elbow_abs[0];
    if (e <= g.glue_rad) {
      ++glued_points;
      Chain3Coords flipped = p;
      flipped.elbow[0] = -p.elbow[0];
      // the two branches of a nearly stretched arm are alike: glued
      if (chain3_adjacent(scene, g, p, flipped)) ++glued_links;
      chain3_neighbours(scene, g, p, listed);
      CHECK(chain3_adjacent(scene, g, p, flipped) ==
            (std::find(listed.begin(), listed.end(), flipped) != listed.end()));
    } else if (e < 4.0 * g.step_rad) {
      // just outside the glue: a step of the bar along arm 1's reach swings its elbow by far
      // more than closeness, or out of reach
      ++near_stretched;
      Chain3Coords flipped = p;
      flipped.elbow[0] = -p.elbow[0];
      CHECK_FALSE(chain3_adjacent(scene, g, p, flipped));
      for (const int d : {-1, +1}) {
        for (int axis = 0; axis < 2; ++axis) {
          Chain3Coords q = p;
          (axis == 0 ? q.ix : q.iy) += d;
          if (!chain3_in_grid(g, q)) continue;
          Chain3Joints jq;
          if (!chain3_joints(scene, g, q, jq)) continue;
          if (largest_joint_change(scene, j, jq) > g.closeness_rad + 1e-9) {
            CHECK_FALSE(chain3_adjacent(scene, g, p, q));
            ++jump_refused;
          }
        }
      }
    }
  }
  INFO("glued " << glued_points << " linked " << glued_links << " near stretched " << near_stretched
                << " jumps refused " << jump_refused);
  REQUIRE(glued_points >= 20);
  REQUIRE(near_stretched >= 20);
  CHECK(glued_links * 10 >= glued_points * 9);
  CHECK(jump_refused >= near_stretched / 2);
  // without glue, elbows never change
  Chain3Settings unglued;
  unglued.glue_increments = 0.0;
  const Chain3Grid u = grid_of(scene, unglued);
  for (int t = 0; t < 200; ++t) {
    const Chain3Coords p = reachable_point(r, scene, u);
    chain3_neighbours(scene, u, p, listed);
    for (const Chain3Coords& q : listed) CHECK(q.elbow == p.elbow);
  }
}

TEST_CASE("chain3 cross-sections agree with Validity and find a constructed free grasp",
          "[chain3]") {
  const Scene scene = scene_file("scenes/figure-1.json");
  const Validity validity(scene);
  const Chain3Grid g = grid_of(scene);
  const Pose pose{4.6, 3.0, 0.2};
  const std::array<int, 2> pairing{0, 1};
  // the test's own grid of both arms at this pose
  std::array<std::vector<ArmEntry>, 2> arms;
  for (std::size_t a = 0; a < 2; ++a) {
    arms[a] = enumerate_arm(scene.arms[a], grasp_point(scene.object, pose, pairing[a]), g);
    REQUIRE_FALSE(arms[a].empty());
  }
  std::vector<Config> expected;
  for (const ArmEntry& e0 : arms[0]) {
    for (const ArmEntry& e1 : arms[1]) {
      Config c;
      c.object = pose;
      c.arms = {std::vector<double>(e0.q.begin(), e0.q.end()),
                std::vector<double>(e1.q.begin(), e1.q.end())};
      if (validity.is_free(c)) expected.push_back(c);
    }
  }
  // a free grasp exists here
  REQUIRE_FALSE(expected.empty());
  const Chain3Scan all = chain3_scan_pair(scene, validity, g, pose, pairing);
  CHECK(all.complete);
  CHECK_FALSE(all.bar_blocked);
  CHECK(all.tested == static_cast<long>(arms[0].size() * arms[1].size()));
  CHECK(all.unreachable == 4L * g.n - static_cast<long>(arms[0].size() + arms[1].size()));
  REQUIRE(all.found.size() == expected.size());
  for (std::size_t f = 0; f < expected.size(); ++f) {
    const Chain3Found& got = all.found[f];
    for (std::size_t a = 0; a < 2; ++a) {
      require_same_arm(got.config.arms[a],
                       {expected[f].arms[a][0], expected[f].arms[a][1], expected[f].arms[a][2]});
    }
    // the reported grid point is the configuration's
    Chain3Coords p;
    p.iphi = got.iphi;
    p.elbow = got.elbow;
    p.pairing = pairing;
    Chain3Coords back;
    REQUIRE(chain3_coords_of(scene, g, got.config, pairing, back));
    CHECK(back.iphi == got.iphi);
    CHECK(back.elbow == got.elbow);
  }
  // with a bound: the first only, the same
  const Chain3Scan first = chain3_scan_pair(scene, validity, g, pose, pairing, 1);
  REQUIRE(first.found.size() == 1);
  CHECK_FALSE(first.complete);
  CHECK(first.found[0].config.arms == all.found[0].config.arms);
  CHECK(first.tested <= all.tested);

  // the 1-D section: arm 2 fixed at a free grasp, arm 1 scanned over its grasp point
  const Config held = expected[expected.size() / 2];
  for (std::size_t a = 0; a < 2; ++a) {
    const Chain3Scan one =
        chain3_scan_arm(scene, validity, g, held, static_cast<int>(a), pairing[a]);
    CHECK(one.complete);
    CHECK(one.tested == static_cast<long>(arms[a].size()));
    std::vector<std::vector<double>> want;
    for (const ArmEntry& e : arms[a]) {
      Config c = held;
      c.arms[a].assign(e.q.begin(), e.q.end());
      if (validity.is_free(c)) want.push_back(c.arms[a]);
    }
    REQUIRE(one.found.size() == want.size());
    bool has_held = false;
    for (std::size_t f = 0; f < want.size(); ++f) {
      CHECK(one.found[f].config.arms[a] == want[f]);
      CHECK(one.found[f].config.arms[1 - a] == held.arms[1 - a]);  // the other arm fixed
      CHECK(one.found[f].iphi[1 - a] == -1);
      if (one.found[f].config.arms[a] == held.arms[a]) has_held = true;
    }
    CHECK(has_held);  // the grasp it started from is one of them
  }
}

TEST_CASE("chain3 scans the bar turned by half a turn with the other pairing alike", "[chain3]") {
  // grasp points symmetric about the bar's middle: the pose turned by pi puts grasp point 1
  // where grasp point 0 was, so pairing {1, 0} there grasps as {0, 1} here
  const Scene scene = scene_file("scenes/figure-1.json");
  const Validity validity(scene);
  const Chain3Grid g = grid_of(scene);
  const Pose pose{4.6, 3.0, 0.2};
  const Pose turned{pose.x, pose.y, pose.theta - kPi};
  const Chain3Scan a = chain3_scan_pair(scene, validity, g, pose, {0, 1});
  const Chain3Scan b = chain3_scan_pair(scene, validity, g, turned, {1, 0});
  REQUIRE(a.found.size() > 100);
  // the same configurations but for a few on a boundary, whose bits differ
  const long differ =
      std::abs(static_cast<long>(a.found.size()) - static_cast<long>(b.found.size()));
  CHECK(differ <= static_cast<long>(a.found.size()) / 100);
  CHECK(a.tested == b.tested);
  // the position of a found configuration in the scan order
  auto key = [&](const Chain3Found& f) {
    auto digit = [](int elbow) { return elbow > 0 ? 0L : 1L; };
    return ((f.iphi[0] * 2L + digit(f.elbow[0])) * g.n + f.iphi[1]) * 2L + digit(f.elbow[1]);
  };
  std::size_t j = 0;
  long matched = 0;
  for (const Chain3Found& f : a.found) {
    while (j < b.found.size() && key(b.found[j]) < key(f)) ++j;
    if (j == b.found.size()) break;
    if (b.found[j].iphi != f.iphi || b.found[j].elbow != f.elbow) continue;
    for (std::size_t arm = 0; arm < 2; ++arm) {
      for (std::size_t q = 0; q < 3; ++q) {
        CHECK_THAT(b.found[j].config.arms[arm][q],
                   Catch::Matchers::WithinAbs(f.config.arms[arm][q], 1e-9));
      }
    }
    ++matched;
  }
  CHECK(matched * 100 >= 99 * static_cast<long>(a.found.size()));
  // a midpoint outside the workspace has no grid point
  Config outside = a.found.front().config;
  Chain3Coords p;
  REQUIRE(chain3_coords_of(scene, g, outside, {0, 1}, p));
  outside.object.x += 20.0;
  Scene shifted = scene;  // the same arms 20 m to the right hold it
  for (Arm& arm : shifted.arms) arm.base.x() += 20.0;
  CHECK_FALSE(chain3_coords_of(shifted, g, outside, {0, 1}, p));
}

TEST_CASE("chain3 cross-sections find nothing where the bar cannot be grasped", "[chain3]") {
  const Scene scene = scene_file("scenes/figure-1.json");
  const Validity validity(scene);
  const Chain3Grid g = grid_of(scene);
  // out of the left arm's reach (6.3 m from its base): nothing reached, nothing tested
  const Pose far{1.6, 7.5, 0.0};
  const Chain3Scan out = chain3_scan_pair(scene, validity, g, far, {0, 1});
  CHECK(out.found.empty());
  CHECK(out.tested == 0);
  CHECK(out.complete);
  Config c;
  c.object = far;
  c.arms = scene.start.arms;
  const Chain3Scan one = chain3_scan_arm(scene, validity, g, c, 0, 0);
  CHECK(one.found.empty());
  CHECK(one.tested == 0);
  CHECK(one.unreachable == 2L * g.n);

  // a grasp point inside an obstacle: the bar itself collides, nothing is free
  Scene boxed = scene;
  const Pose pose{4.6, 3.0, 0.0};
  const Vec2 a = grasp_point(scene.object, pose, 0);
  boxed.obstacles.push_back(
      {"box",
       {a + Vec2{-0.2, -0.2}, a + Vec2{0.2, -0.2}, a + Vec2{0.2, 0.2}, a + Vec2{-0.2, 0.2}},
       {}});
  boxed.obstacles.back().box = points_box(boxed.obstacles.back().polygon);
  const Validity boxed_validity(boxed);
  const Chain3Scan blocked = chain3_scan_pair(boxed, boxed_validity, g, pose, {0, 1});
  CHECK(blocked.bar_blocked);
  CHECK(blocked.found.empty());
  CHECK(chain3_scan_pair(scene, validity, g, pose, {0, 1}, 1).found.size() == 1);

  // a wall across the workspace between the bases and the bar: every grasp is reached and
  // tested, none is free
  Scene walled = scene;
  walled.obstacles = {
      {"wall", {Vec2{0.0, 1.4}, Vec2{10.0, 1.4}, Vec2{10.0, 1.5}, Vec2{0.0, 1.5}}, {}}};
  walled.obstacles.back().box = points_box(walled.obstacles.back().polygon);
  const Validity walled_validity(walled);
  const Chain3Scan none = chain3_scan_pair(walled, walled_validity, g, pose, {0, 1});
  CHECK_FALSE(none.bar_blocked);
  CHECK(none.tested > 1000);
  CHECK(none.found.empty());
  CHECK(none.complete);
}

TEST_CASE("chain3 refuses scenes and settings it cannot grid", "[chain3]") {
  const Scene scene = scene_file("scenes/figure-1.json");
  auto refused = [&](const Scene& s, const Chain3Settings& settings, const std::string& word) {
    const Chain3Grid g = make_chain3_grid(s, settings);
    INFO(g.message);
    CHECK(g.status == PlanStatus::InvalidScene);
    CHECK(g.message.find(word) != std::string::npos);
  };
  Scene above = scene;
  above.arms_layer = ArmsLayer::Above;
  refused(above, {}, "arms_layer");
  refused(scene_file("tests/data/scenes/p2-free.json"), {}, "3-link");
  Chain3Settings s;
  s.cells_per_turn = 4;
  refused(scene, s, "cells_per_turn must be between 8 and 3600, not 4");
  s = {};
  s.cells_per_turn = 100000;
  refused(scene, s, "cells_per_turn");
  s = {};
  s.translation_step_m = -0.1;
  refused(scene, s, "translation_step_m");
  s.translation_step_m = 9.0;  // more than the workspace's 8 m side
  refused(scene, s, "not 9");
  s.translation_step_m = std::nan("");
  refused(scene, s, "translation_step_m");
  s = {};
  s.closeness_increments = 0.0;
  refused(scene, s, "closeness_increments");
  s.closeness_increments = 61.0;
  refused(scene, s, "closeness_increments");
  s = {};
  s.glue_increments = -1.0;
  refused(scene, s, "glue_increments");
  s.glue_increments = std::numeric_limits<double>::infinity();
  refused(scene, s, "glue_increments");
  // in range: accepted, the step as given
  s = {};
  s.translation_step_m = 0.1;
  s.cells_per_turn = 360;
  const Chain3Grid g = make_chain3_grid(scene, s);
  CHECK(g.status == PlanStatus::Solved);
  CHECK(g.step_m == 0.1);
  CHECK(g.nx == 100);
  CHECK(g.ny == 80);
  CHECK(g.n == 360);
}

TEST_CASE("chain3 gives the same results twice", "[chain3]") {
  const Scene scene = scene_file("scenes/figure-5.json");
  const Validity validity(scene);
  auto run = [&]() {
    const Chain3Grid g = grid_of(scene);
    TestRandom r{2026};
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the bits of what is computed
    auto mix = [&](std::uint64_t v) {
      for (int b = 0; b < 8; ++b) {
        h ^= (v >> (8 * b)) & 0xffu;
        h *= 1099511628211ull;
      }
    };
    auto mix_double = [&](double d) {
      std::uint64_t v = 0;
      std::memcpy(&v, &d, sizeof v);
      mix(v);
    };
    std::vector<Chain3Coords> listed;
    for (int t = 0; t < 50; ++t) {
      const Chain3Coords p = reachable_point(r, scene, g);
      Config c;
      REQUIRE(chain3_config(scene, g, p, c));
      for (const auto& arm : c.arms)
        for (const double q : arm) mix_double(q);
      chain3_neighbours(scene, g, p, listed);
      mix(listed.size());
      for (const Chain3Coords& q : listed) {
        mix(static_cast<std::uint64_t>(q.ix * 7 + q.iy * 131 + q.itheta * 1031 + q.iphi[0] * 8191 +
                                       q.iphi[1] * 65537 + q.elbow[0] * 3 + q.elbow[1] * 5));
      }
    }
    const Chain3Scan scan = chain3_scan_pair(scene, validity, g, {5.0, 2.5, 0.0}, {0, 1});
    mix(scan.found.size());
    mix(static_cast<std::uint64_t>(scan.tested));
    for (const Chain3Found& f : scan.found) {
      for (const auto& arm : f.config.arms)
        for (const double q : arm) mix_double(q);
    }
    return h;
  };
  const std::uint64_t a = run();
  const std::uint64_t b = run();
  INFO("digest " << a);
  CHECK(a == b);
}

}  // namespace dualarm
