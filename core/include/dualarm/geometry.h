#pragma once
/// Planar geometry: points, segments, boxes, polygons and exact distances.

#include <Eigen/Core>

#include <span>
#include <vector>

namespace dualarm {

using Vec2 = Eigen::Vector2d;

struct Segment {
  Vec2 a{0.0, 0.0};  // m
  Vec2 b{0.0, 0.0};  // m
};

/// Axis-aligned box, `lo <= hi` on both axes when non-empty.
struct Aabb {
  Vec2 lo{0.0, 0.0};  // m
  Vec2 hi{0.0, 0.0};  // m
};

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

/// The box of a segment grown by `radius` on every side.
Aabb segment_box(const Segment& s, double radius);
/// The box of a point set (a polygon's vertices).
Aabb points_box(std::span<const Vec2> points);
bool boxes_overlap(const Aabb& a, const Aabb& b);

double cross(const Vec2& a, const Vec2& b);
/// Distance from point p to the closed segment s.
double point_segment_distance(const Vec2& p, const Segment& s);
/// Distance between two closed segments (0 when they intersect).
double segment_segment_distance(const Segment& s, const Segment& t);
/// True when the two closed segments share a point.
bool segments_intersect(const Segment& s, const Segment& t);
/// Point-in-polygon test for a simple polygon (either orientation); boundary counts as inside.
bool point_in_polygon(const Vec2& p, std::span<const Vec2> polygon);
/// Distance from segment s to the closed region of a simple polygon: 0 when s touches or lies
/// inside it.
double segment_polygon_distance(const Segment& s, std::span<const Vec2> polygon);
/// True when the closed polygon is simple: at least 3 finite vertices, no vertex repeated by its
/// successor (no zero-length edge), non-zero signed area, no two adjacent edges folding back over
/// each other, and no two non-adjacent edges sharing a point. O(n^2) edge pairs, box-culled.
bool polygon_is_simple(std::span<const Vec2> polygon);
/// Reduces an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace dualarm
