// Exact distances, point-in-polygon, simplicity and angle wrapping.

#include "support.h"

#include "dualarm/geometry.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace dualarm;
using Catch::Matchers::WithinAbs;
using test::TestRandom;

const std::vector<Vec2> kSquare{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
// A U open to the top: the notch is x in (1, 2), y in (1, 3).
const std::vector<Vec2> kU{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};

std::vector<Vec2> reversed(std::vector<Vec2> v) {
  return {v.rbegin(), v.rend()};
}

}  // namespace

TEST_CASE("point to segment distance handles interiors, ends and zero-length segments",
          "[geometry]") {
  const Segment s{{0, 0}, {4, 0}};
  CHECK(point_segment_distance({2, 3}, s) == 3.0);
  CHECK(point_segment_distance({7, 4}, s) == 5.0);
  CHECK(point_segment_distance({-3, -4}, s) == 5.0);
  CHECK(point_segment_distance({1, 0}, s) == 0.0);
  const Segment dot{{1, 1}, {1, 1}};
  CHECK(point_segment_distance({4, 5}, dot) == 5.0);
  CHECK(point_segment_distance({1, 1}, dot) == 0.0);
}

TEST_CASE("segment distance is zero for crossing, touching and overlapping segments",
          "[geometry]") {
  CHECK(segment_segment_distance({{0, 0}, {2, 2}}, {{0, 2}, {2, 0}}) == 0.0);  // crossing
  CHECK(segment_segment_distance({{0, 0}, {2, 0}}, {{1, 0}, {1, 5}}) == 0.0);  // T touch
  CHECK(segment_segment_distance({{0, 0}, {2, 0}}, {{2, 0}, {3, 1}}) == 0.0);  // shared end
  CHECK(segment_segment_distance({{0, 0}, {2, 0}}, {{1, 0}, {5, 0}}) == 0.0);  // collinear overlap
  CHECK(segment_segment_distance({{1, 1}, {1, 1}}, {{0, 0}, {2, 2}}) == 0.0);  // point on segment
  CHECK(segments_intersect({{0, 0}, {2, 2}}, {{0, 2}, {2, 0}}));
  CHECK_FALSE(segments_intersect({{0, 0}, {2, 0}}, {{3, 0}, {5, 0}}));
}

TEST_CASE("segment distance measures the gap between disjoint segments", "[geometry]") {
  CHECK(segment_segment_distance({{0, 0}, {2, 0}}, {{0, 1}, {2, 1}}) == 1.0);  // parallel
  CHECK(segment_segment_distance({{0, 0}, {2, 0}}, {{3, 0}, {5, 0}}) == 1.0);  // collinear
  CHECK(segment_segment_distance({{0, 0}, {2, 0}}, {{1, 1}, {1, 3}}) == 1.0);  // T near miss
  CHECK(segment_segment_distance({{0, 0}, {0, 0}}, {{3, 4}, {3, 4}}) == 5.0);  // two points
  CHECK(segment_segment_distance({{0, 0}, {2, 0}}, {{3, 1}, {4, 5}}) == std::sqrt(2.0));
  CHECK_FALSE(segments_intersect({{0, 0}, {2, 0}}, {{1, 1e-9}, {1, 3}}));
  CHECK(segment_segment_distance({{0, 0}, {2, 0}}, {{1, 1e-9}, {1, 3}}) > 0.0);
}

TEST_CASE("segments crossing at awkward angles are at distance exactly zero", "[geometry]") {
  TestRandom rng{42};
  for (int i = 0; i < 2000; ++i) {
    // Two segments through a common point c, each extending on both sides of it.
    const Vec2 c{rng.uniform(-10, 10), rng.uniform(-10, 10)};
    const double a1 = rng.uniform(0, kPi);
    const double a2 = a1 + rng.uniform(0.01, kPi - 0.01);
    const Vec2 d1{std::cos(a1), std::sin(a1)};
    const Vec2 d2{std::cos(a2), std::sin(a2)};
    const Segment s{c - rng.uniform(0.1, 3) * d1, c + rng.uniform(0.1, 3) * d1};
    const Segment t{c - rng.uniform(0.1, 3) * d2, c + rng.uniform(0.1, 3) * d2};
    INFO("case " << i);
    REQUIRE(segment_segment_distance(s, t) == 0.0);
  }
}

TEST_CASE("boxes overlap when they touch and an empty point set's box overlaps nothing",
          "[geometry]") {
  const Aabb a{{0, 0}, {1, 1}};
  CHECK(boxes_overlap(a, {{1, 1}, {2, 2}}));
  CHECK_FALSE(boxes_overlap(a, {{1.0 + 1e-12, 0}, {2, 1}}));
  const Aabb grown = segment_box({{1, 3}, {-1, 2}}, 0.5);
  CHECK(grown.lo == Vec2{-1.5, 1.5});
  CHECK(grown.hi == Vec2{1.5, 3.5});
  const Aabb box = points_box(kU);
  CHECK(box.lo == Vec2{0, 0});
  CHECK(box.hi == Vec2{3, 3});
  const Aabb empty = points_box({});
  CHECK_FALSE(boxes_overlap(empty, {{-1e300, -1e300}, {1e300, 1e300}}));
}

TEST_CASE("point in polygon counts the boundary as inside, in either orientation", "[geometry]") {
  for (const auto& poly : {kSquare, reversed(kSquare)}) {
    CHECK(point_in_polygon({1, 1}, poly));
    CHECK(point_in_polygon({2, 1}, poly));  // on an edge
    CHECK(point_in_polygon({0, 0}, poly));  // on a vertex
    CHECK_FALSE(point_in_polygon({2.0 + 1e-12, 1}, poly));
    CHECK_FALSE(point_in_polygon({-1, 0}, poly));  // level with a horizontal edge
    CHECK_FALSE(point_in_polygon({3, 2}, poly));
  }
  CHECK_FALSE(point_in_polygon({0, 0}, std::vector<Vec2>{}));
}

TEST_CASE("point in polygon follows the notch of a non-convex polygon", "[geometry]") {
  for (const auto& poly : {kU, reversed(kU)}) {
    CHECK(point_in_polygon({0.5, 2}, poly));
    CHECK(point_in_polygon({2.5, 2}, poly));
    CHECK(point_in_polygon({1.5, 0.5}, poly));
    CHECK_FALSE(point_in_polygon({1.5, 2}, poly));   // in the notch
    CHECK(point_in_polygon({1.5, 1}, poly));         // on the notch floor
    CHECK_FALSE(point_in_polygon({-0.5, 1}, poly));  // level with the notch's vertices
    CHECK_FALSE(point_in_polygon({-0.5, 3}, poly));  // level with the top edges
  }
}

TEST_CASE("segment to polygon distance is zero inside, touching or crossing", "[geometry]") {
  CHECK(segment_polygon_distance({{0.2, 0.2}, {0.8, 2.8}}, kU) == 0.0);  // inside an arm of the U
  CHECK(segment_polygon_distance({{0.5, 0.5}, {2.5, 0.5}}, kU) == 0.0);  // inside along the base
  CHECK(segment_polygon_distance({{1.5, 2}, {5, 2}}, kU) == 0.0);        // crosses the right arm
  CHECK(segment_polygon_distance({{3, 5}, {3, 3}}, kU) == 0.0);          // touches a corner
  CHECK(segment_polygon_distance({{-5, -5}, {5, 5}}, kSquare) == 0.0);   // passes through
}

TEST_CASE("segment to polygon distance measures gaps, also inside a notch", "[geometry]") {
  CHECK(segment_polygon_distance({{1.5, 1.5}, {1.5, 2.5}}, kU) == 0.5);  // floats in the notch
  CHECK(segment_polygon_distance({{4, 0}, {4, 3}}, kU) == 1.0);
  CHECK(segment_polygon_distance({{3, 4}, {5, 4}}, kSquare) == std::sqrt(5.0));
  CHECK(segment_polygon_distance({{0, 0}, {1, 1}}, std::vector<Vec2>{}) == INFINITY);
}

TEST_CASE("simple polygons are accepted in either orientation, convex or not", "[geometry]") {
  CHECK(polygon_is_simple(kSquare));
  CHECK(polygon_is_simple(reversed(kSquare)));
  CHECK(polygon_is_simple(kU));
  CHECK(polygon_is_simple(reversed(kU)));
  // A vertex in the middle of a straight edge is still simple.
  CHECK(polygon_is_simple(std::vector<Vec2>{{0, 0}, {1, 0}, {2, 0}, {2, 1}}));
}

TEST_CASE("self-touching, repeated-vertex and zero-area polygons are not simple", "[geometry]") {
  const std::vector<std::vector<Vec2>> bad{
      {{0, 0}, {2, 2}, {2, 0}, {0, 2}},                          // bow tie
      {{0, 0}, {2, 0}, {2, 0}, {2, 2}},                          // repeated consecutive vertex
      {{0, 0}, {2, 0}, {2, 2}, {0, 0}},                          // last repeats first
      {{0, 0}, {1, 0}, {2, 0}},                                  // collinear, zero area
      {{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, 3}, {1, 2}, {0, 2}},  // spike folding back
      {{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}},                  // vertex touching an edge
      {{0, 0}, {1, 1}},                                          // too few vertices
      {{0, 0}, {1, 0}, {NAN, 1}},                                // not finite
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    INFO("polygon " << i);
    CHECK_FALSE(polygon_is_simple(bad[i]));
  }
}

TEST_CASE("a 1000-vertex star is simple and one crossing edge spoils it", "[geometry]") {
  std::vector<Vec2> star;
  for (int i = 0; i < 1000; ++i) {
    const double a = kTwoPi * i / 1000.0;
    const double r = i % 2 == 0 ? 10.0 : 7.0;
    star.push_back({r * std::cos(a), r * std::sin(a)});
  }
  CHECK(polygon_is_simple(star));
  star[500] = {20.0, 0.0};  // pulls a vertex across the far side
  CHECK_FALSE(polygon_is_simple(star));
}

TEST_CASE("wrap_angle reduces to the half-open interval (-pi, pi]", "[geometry]") {
  CHECK(wrap_angle(kPi) == kPi);
  CHECK(wrap_angle(-kPi) == kPi);
  CHECK(wrap_angle(0.0) == 0.0);
  CHECK_THAT(wrap_angle(3.0 * kPi), WithinAbs(kPi, 1e-12));
  CHECK_THAT(wrap_angle(-1.5 * kPi), WithinAbs(0.5 * kPi, 1e-12));
  CHECK_THAT(wrap_angle(0.5 + 6.0 * kTwoPi), WithinAbs(0.5, 1e-12));
  CHECK_THAT(wrap_angle(-0.5 - 3.0 * kTwoPi), WithinAbs(-0.5, 1e-12));
  TestRandom rng{7};
  for (int i = 0; i < 1000; ++i) {
    const double a = rng.uniform(-100, 100);
    const double w = wrap_angle(a);
    REQUIRE(w > -kPi);
    REQUIRE(w <= kPi);
    REQUIRE_THAT(std::remainder(a - w, kTwoPi), WithinAbs(0.0, 1e-12));
  }
}
