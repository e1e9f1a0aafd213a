#include "dualarm/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace dualarm {

namespace {

// Sign of the turn a -> b -> c: +1 left, -1 right, 0 collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double o = cross(b - a, c - a);
  return (o > 0.0) - (o < 0.0);
}

// p is known to be collinear with s; is it within the segment's extent?
bool within_extent(const Segment& s, const Vec2& p) {
  return std::min(s.a.x(), s.b.x()) <= p.x() && p.x() <= std::max(s.a.x(), s.b.x()) &&
         std::min(s.a.y(), s.b.y()) <= p.y() && p.y() <= std::max(s.a.y(), s.b.y());
}

bool on_segment(const Segment& s, const Vec2& p) {
  return orientation(s.a, s.b, p) == 0 && within_extent(s, p);
}

Segment edge(std::span<const Vec2> polygon, std::size_t i) {
  return {polygon[i], polygon[(i + 1) % polygon.size()]};
}

}  // namespace

Aabb segment_box(const Segment& s, double radius) {
  const Vec2 r{radius, radius};
  return {s.a.cwiseMin(s.b) - r, s.a.cwiseMax(s.b) + r};
}

Aabb points_box(std::span<const Vec2> points) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // An empty set gives an inverted box, which overlaps nothing.
  Aabb box{Vec2{inf, inf}, Vec2{-inf, -inf}};
  for (const Vec2& p : points) {
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

bool boxes_overlap(const Aabb& a, const Aabb& b) {
  // Closed boxes: touching counts, because touching bodies collide.
  return a.lo.x() <= b.hi.x() && b.lo.x() <= a.hi.x() && a.lo.y() <= b.hi.y() &&
         b.lo.y() <= a.hi.y();
}

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

namespace {

// The square of point_segment_distance: the root is taken once, of the least square, which is
// the least root (the root rounds correctly, so it keeps the order).
double point_segment_distance_squared(const Vec2& p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return (p - s.a).squaredNorm();
  const double t = std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
  // The clamped ends are the exact end points, so touching an end gives exactly 0.
  if (t == 0.0) return (p - s.a).squaredNorm();
  if (t == 1.0) return (p - s.b).squaredNorm();
  return (p - (s.a + t * d)).squaredNorm();
}

}  // namespace

double point_segment_distance(const Vec2& p, const Segment& s) {
  return std::sqrt(point_segment_distance_squared(p, s));
}

bool segments_intersect(const Segment& s, const Segment& t) {
  const int o1 = orientation(s.a, s.b, t.a);
  const int o2 = orientation(s.a, s.b, t.b);
  const int o3 = orientation(t.a, t.b, s.a);
  const int o4 = orientation(t.a, t.b, s.b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  // Touching and collinear cases; a zero-length segment is collinear with everything, so its
  // single point is tested against the other segment's extent.
  if (o1 == 0 && within_extent(s, t.a)) return true;
  if (o2 == 0 && within_extent(s, t.b)) return true;
  if (o3 == 0 && within_extent(t, s.a)) return true;
  if (o4 == 0 && within_extent(t, s.b)) return true;
  return false;
}

double segment_segment_distance(const Segment& s, const Segment& t) {
  if (segments_intersect(s, t)) return 0.0;
  // Disjoint segments in the plane are nearest at an end point of one of them.
  return std::sqrt(
      std::min({point_segment_distance_squared(s.a, t), point_segment_distance_squared(s.b, t),
                point_segment_distance_squared(t.a, s), point_segment_distance_squared(t.b, s)}));
}

bool point_in_polygon(const Vec2& p, std::span<const Vec2> polygon) {
  const std::size_t n = polygon.size();
  if (n == 0) return false;
  bool inside = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Segment e = edge(polygon, i);
    if (on_segment(e, p)) return true;
    // Ray to +x; an edge counts when it spans p's height half-open, so shared vertices count once.
    const bool a_above = e.a.y() > p.y();
    const bool b_above = e.b.y() > p.y();
    if (a_above == b_above) continue;
    // The crossing lies right of p when p is left of an upward edge or right of a downward one.
    const int o = orientation(e.a, e.b, p);
    if ((b_above && o > 0) || (a_above && o < 0)) inside = !inside;
  }
  return inside;
}

double segment_polygon_distance(const Segment& s, std::span<const Vec2> polygon) {
  if (polygon.empty()) return std::numeric_limits<double>::infinity();
  // A segment that starts inside is either inside or crosses the boundary: distance 0 either way.
  if (point_in_polygon(s.a, polygon)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    best = std::min(best, segment_segment_distance(s, edge(polygon, i)));
    if (best == 0.0) break;
  }
  return best;
}

bool polygon_is_simple(std::span<const Vec2> polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    if (!a.allFinite()) return false;
    if (a == b) return false;  // repeated consecutive vertex: a zero-length edge
    area2 += cross(a, b);
  }
  if (area2 == 0.0) return false;

  std::vector<Aabb> boxes(n);
  for (std::size_t i = 0; i < n; ++i) boxes[i] = segment_box(edge(polygon, i), 0.0);

  for (std::size_t i = 0; i < n; ++i) {
    const Segment ei = edge(polygon, i);
    // Adjacent edges share a vertex; they must not fold back over each other.
    const Segment next = edge(polygon, (i + 1) % n);
    const Vec2 d1 = ei.b - ei.a;
    const Vec2 d2 = next.b - next.a;
    if (cross(d1, d2) == 0.0 && d1.dot(d2) < 0.0) return false;
    // Non-adjacent edges must not share any point.
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // edges n-1 and 0 are adjacent
      if (!boxes_overlap(boxes[i], boxes[j])) continue;
      if (segments_intersect(ei, edge(polygon, j))) return false;
    }
  }
  return true;
}

double wrap_angle(double a) {
  // Within a turn and a half either way, the bits remainder gives, without its cost: remainder
  // subtracts n * 2 pi with n = 0 or +-1 there, and that subtraction is exact (Sterbenz).
  if (a > -kPi && a <= kPi) return a;
  if (a > kPi && a <= 7.0) return a - kTwoPi;
  if (a < -kPi && a >= -7.0) return a + kTwoPi;
  if (a == -kPi) return kPi;
  // remainder is exact and lands in [-pi, pi]; -pi moves to pi.
  double r = std::remainder(a, kTwoPi);
  if (r <= -kPi) r += kTwoPi;
  return r;
}

}  // namespace dualarm
