// Deterministic trigonometry: accurate against the platform's libm, and pinned to exact bits so
// that the native and the wasm builds of this test prove they compute the same numbers.

#include "dualarm/detmath.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace {

std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// A tiny fixed generator for sample angles (its own arithmetic, the same on every platform).
struct Lcg {
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  double next(double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * u;
  }
};

}  // namespace

TEST_CASE("deterministic sin and cos agree with libm to a few ulp", "[detmath]") {
  Lcg lcg;
  double worst = 0.0;
  for (int n = 0; n < 200000; ++n) {
    const double x = lcg.next(-60.0, 60.0);
    double s = 0.0;
    double c = 0.0;
    dualarm::dm::sincos(x, s, c);
    worst = std::max(worst, std::fabs(s - std::sin(x)));
    worst = std::max(worst, std::fabs(c - std::cos(x)));
    REQUIRE(s == dualarm::dm::sin(x));
    REQUIRE(c == dualarm::dm::cos(x));
  }
  CHECK(worst < 1e-15);
}

TEST_CASE("deterministic atan2 and acos agree with libm to a few ulp", "[detmath]") {
  Lcg lcg;
  double worst = 0.0;
  for (int n = 0; n < 200000; ++n) {
    const double y = lcg.next(-5.0, 5.0);
    const double x = lcg.next(-5.0, 5.0);
    worst = std::max(worst, std::fabs(dualarm::dm::atan2(y, x) - std::atan2(y, x)));
    const double u = lcg.next(-1.0, 1.0);
    worst = std::max(worst, std::fabs(dualarm::dm::acos(u) - std::acos(u)));
  }
  CHECK(worst < 4e-15);
}

TEST_CASE("deterministic trigonometry handles the edges", "[detmath]") {
  namespace dm = dualarm::dm;
  CHECK(dm::atan2(0.0, 0.0) == 0.0);
  CHECK(dm::atan2(0.0, -1.0) == Approx(3.141592653589793).margin(1e-16));
  CHECK(dm::atan2(-1e-300, -1.0) == Approx(-3.141592653589793).margin(1e-16));
  CHECK(dm::atan2(1.0, 0.0) == Approx(1.5707963267948966).margin(1e-16));
  CHECK(dm::atan2(-1.0, 0.0) == Approx(-1.5707963267948966).margin(1e-16));
  CHECK(dm::acos(1.5) == 0.0);
  CHECK(dm::acos(-2.0) == Approx(3.141592653589793).margin(1e-16));
  CHECK(dm::sin(0.0) == 0.0);
  CHECK(dm::cos(0.0) == 1.0);
  CHECK(std::isnan(dm::sin(NAN)));
  CHECK(std::isfinite(dm::sin(1e300)));
  CHECK(std::fabs(dm::sin(1e300)) <= 1.0);
  CHECK(dm::hypot(3.0, 4.0) == 5.0);
}

TEST_CASE("deterministic trigonometry gives pinned bits on every build", "[detmath]") {
  // Golden values computed by this implementation; the wasm build runs this same test.
  namespace dm = dualarm::dm;
  Lcg lcg;
  std::uint64_t digest = 1469598103934665603ull;  // FNV-1a over the result bits
  for (int n = 0; n < 10000; ++n) {
    const double x = lcg.next(-20.0, 20.0);
    const double y = lcg.next(-3.0, 3.0);
    for (const double v : {dm::sin(x), dm::cos(x), dm::atan2(y, x), dm::acos(y / 3.0)}) {
      std::uint64_t b = bits(v);
      for (int k = 0; k < 8; ++k) {
        digest ^= (b & 0xffu);
        digest *= 1099511628211ull;
        b >>= 8;
      }
    }
  }
  CHECK(digest == 0xe6444f29dab883f7ull);
}
