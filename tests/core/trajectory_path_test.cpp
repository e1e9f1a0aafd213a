// The blended path and its time law, on small paths whose answers are known in closed form.

#include "trajectory_path.h"
#include "trajectory_profile.h"

#include "dualarm/geometry.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace dualarm::timing {
namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

double distance(const Vec& a, const Vec& b) {
  return norm(minus(a, b));
}

Vec at(const Path& path, double s) {
  for (const Piece& p : path.pieces) {
    if (s <= p.s0 + p.length) {
      Vec q;
      Vec dq;
      Vec ddq;
      evaluate(p, s - p.s0, q, dq, ddq);
      return q;
    }
  }
  return {};
}

}  // namespace

TEST_CASE("a right-angle corner is blended by an arc that passes it at the deviation",
          "[trajectory]") {
  const std::vector<Vec> waypoints{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
  const Path path = build_path(waypoints, {0.1, 0.1, 0.1});
  REQUIRE(path.pieces.size() == 3);
  CHECK_FALSE(path.pieces[0].arc);
  CHECK(path.pieces[1].arc);
  CHECK_FALSE(path.pieces[2].arc);
  // l = delta sin(a/2) / (1 - cos(a/2)) = 0.1 (1 + sqrt 2), and the radius l / tan(a/2) = l
  const double l = 0.1 * (1.0 + std::sqrt(2.0));
  CHECK_THAT(path.pieces[1].radius, WithinRel(l, 1e-12));
  CHECK_THAT(path.length, WithinRel(2.0 - 2.0 * l + l * kPi / 2.0, 1e-12));
  REQUIRE(path.corner_s.size() == 1);
  CHECK(path.corner_waypoint[0] == 1);
  CHECK(path.corner_arc[0] == 1);
  CHECK_THAT(distance(at(path, path.corner_s[0]), waypoints[1]), WithinAbs(0.1, 1e-12));
}

TEST_CASE("a corner without deviation, and a reversal, are stops; repeated waypoints are dropped",
          "[trajectory]") {
  const Path stop = build_path({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}, {0.0, 0.0, 0.0});
  REQUIRE(stop.pieces.size() == 2);
  CHECK(stop.pieces[0].stop_after);
  CHECK(stop.corner_arc[0] == 0);

  const Path back = build_path({{0.0, 0.0}, {1.0, 0.0}, {0.5, 0.0}}, {0.1, 0.1, 0.1});
  REQUIRE(back.pieces.size() == 2);
  CHECK(back.pieces[0].stop_after);
  CHECK_THAT(back.length, WithinRel(1.5, 1e-15));

  const Path repeated = build_path({{0.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}}, {0.1, 0.1, 0.1});
  REQUIRE(repeated.pieces.size() == 1);
  CHECK(repeated.corner_s.empty());
  CHECK(build_path({{1.0, 1.0}, {1.0, 1.0}}, {0.1, 0.1}).pieces.empty());
}

TEST_CASE("the time law of a straight line is bang-bang, or with a cruise at the velocity limit",
          "[trajectory]") {
  // one joint and a second coordinate that the limits do not bind, as the bar's are
  const Limits lim{{1.0}, {2.0}};
  // a = 2, v = 1: a line of 0.25 never reaches v (t = 2 sqrt(L / a)); one of 2 cruises (L/v + v/a)
  const Profile short_law = time_law(build_path({{0.0, 0.0}, {0.25, 0.0}}, {0.0, 0.0}), lim);
  CHECK_THAT(short_law.duration, WithinRel(2.0 * std::sqrt(0.25 / 2.0), 1e-6));
  const Profile long_law = time_law(build_path({{0.0, 0.0}, {2.0, 0.0}}, {0.0, 0.0}), lim);
  CHECK_THAT(long_law.duration, WithinRel(2.0 / 1.0 + 1.0 / 2.0, 1e-6));
  CHECK(long_law.stops.front() == 0);
  CHECK(long_law.stops.back() + 1 == long_law.s.size());
  CHECK(long_law.x.front() == 0.0);
  CHECK(long_law.x.back() == 0.0);
}

}  // namespace dualarm::timing
