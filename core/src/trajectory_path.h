#pragma once
// The path a segment is timed along: the vector of both arms' joints and the bar's pose, the plan's
// waypoints joined by lines and their corners blended by circular arcs (Kunz and Stilman 2012).
// Internal to the core (core/src/trajectory*.cpp).

#include "dualarm/scene.h"

#include <cmath>
#include <cstddef>
#include <vector>

namespace dualarm::timing {

using Vec = std::vector<double>;

inline double dot(const Vec& a, const Vec& b) {
  double d = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) d += a[j] * b[j];
  return d;
}

inline double norm(const Vec& a) {
  return std::sqrt(dot(a, a));
}

inline Vec minus(const Vec& a, const Vec& b) {
  Vec d(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) d[j] = a[j] - b[j];
  return d;
}

inline Vec scaled(const Vec& a, double k) {
  Vec d(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) d[j] = a[j] * k;
  return d;
}

// The path vector of a configuration: arm 0's joints, arm 1's, then the bar's x, y, theta.
inline Vec to_vec(const Config& c) {
  Vec v;
  v.reserve(c.arms[0].size() + c.arms[1].size() + 3);
  for (const auto& q : c.arms) v.insert(v.end(), q.begin(), q.end());
  v.push_back(c.object.x);
  v.push_back(c.object.y);
  v.push_back(c.object.theta);
  return v;
}

inline void from_vec(const Vec& v, Config& c) {
  std::size_t j = 0;
  for (auto& q : c.arms) {
    for (double& x : q) x = v[j++];
  }
  c.object = {v[j], v[j + 1], v[j + 2]};
}

// One piece of the blended path: a straight line from `a` to `b`, or an arc that leaves `a` along
// `d` and turns towards `n` (unit, perpendicular to d) with radius r.
struct Piece {
  bool arc = false;
  double s0 = 0.0;      // arc length at its start
  double length = 0.0;  // its arc length
  Vec a, b;             // line: ends; arc: a is its start
  Vec d;                // unit direction (line), tangent at the start (arc)
  Vec n;                // arc: unit normal towards the centre
  double radius = 0.0;
  bool stop_after = false;  // ds/dt = 0 where it ends
};

struct Path {
  std::vector<Piece> pieces;
  double length = 0.0;
  // each interior corner: the plan's waypoint index and where the path passes it (the arc's middle)
  std::vector<std::size_t> corner_waypoint;
  std::vector<double> corner_s;
  // whether its arc is as long as the deviation allows (so that halving it narrows the arc)
  std::vector<char> corner_arc;
};

// q(s), q'(s), q''(s) on one piece, s measured from the piece's start.
void evaluate(const Piece& p, double s, Vec& q, Vec& dq, Vec& ddq);

// The waypoints' polyline with each interior corner blended by a circular arc (Kunz and Stilman
// 2012) that leaves it by at most deviation[i] at waypoint i, repeated waypoints dropped.
Path build_path(const std::vector<Vec>& waypoints, const std::vector<double>& deviation);

}  // namespace dualarm::timing
