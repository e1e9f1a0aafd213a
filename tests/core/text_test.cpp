#include "text.h"

#include "dualarm/geometry.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace dualarm;

TEST_CASE("number_text prints six significant digits, as %.6g", "[text]") {
  CHECK(detail::number_text(60.0) == "60");
  CHECK(detail::number_text(0.25) == "0.25");
  CHECK(detail::number_text(1e-6) == "1e-06");
  CHECK(detail::number_text(1.0 / 3.0) == "0.333333");
  CHECK(detail::number_text(-1234567.0) == "-1.23457e+06");
  CHECK(detail::number_text(std::numeric_limits<double>::infinity()) == "inf");
}

TEST_CASE("pose_text gives the bar's position in metres and its angle in degrees", "[text]") {
  CHECK(detail::pose_text(Pose{1.5, -2.0, kPi / 2.0}) == "(1.5, -2, 90 deg)");
  CHECK(detail::pose_text(Pose{0.0, 0.0, 0.0}) == "(0, 0, 0 deg)");
}
