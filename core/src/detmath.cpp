#include "dualarm/detmath.h"

#include <array>
#include <cmath>
#include <cstddef>

namespace dualarm::dm {
namespace {

// pi/2 split in three parts of 33 bits each (Cody-Waite), so k * part is exact for |k| < 2^20.
constexpr double kPio2Hi = 1.57079632673412561417e+00;
constexpr double kPio2Mid = 6.07710050630396597660e-11;
constexpr double kPio2Lo = 2.02226624871116645580e-21;
constexpr double kTwoOverPi = 6.36619772367581382433e-01;
constexpr double kPi = 3.14159265358979311600e+00;
constexpr double kPio2 = 1.57079632679489655800e+00;

// 1/n! for n = 0 to 20.
constexpr std::array<double, 21> kInverseFactorial{
    1.0,
    1.0,
    1.0 / 2.0,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5040.0,
    1.0 / 40320.0,
    1.0 / 362880.0,
    1.0 / 3628800.0,
    1.0 / 39916800.0,
    1.0 / 479001600.0,
    1.0 / 6227020800.0,
    1.0 / 87178291200.0,
    1.0 / 1307674368000.0,
    1.0 / 20922789888000.0,
    1.0 / 355687428096000.0,
    1.0 / 6402373705728000.0,
    1.0 / 121645100408832000.0,
    1.0 / 2432902008176640000.0,
};

// Taylor kernels on [-pi/4, pi/4] (the first omitted term is below 1e-19): Horner's rule over the
// terms (-1)^(n/2) / n! for n = top, top - 2, ..., bottom, in powers of z = r^2.
double series(std::size_t top, std::size_t bottom, double z) {
  const auto term = [](std::size_t n) {
    return (n / 2) % 2 == 0 ? kInverseFactorial[n] : -kInverseFactorial[n];
  };
  double p = term(top);
  for (std::size_t n = top - 2; n >= bottom; n -= 2) p = p * z + term(n);
  return p;
}

double sin_kernel(double r) {
  const double z = r * r;
  return r + r * z * series(19, 3, z);
}

double cos_kernel(double r) {
  const double z = r * r;
  return 1.0 - 0.5 * z + z * z * series(20, 4, z);
}

// atan(i / 8), i = 0..8, correctly rounded (computed to 60 digits).
constexpr std::array<double, 9> kAtanEighths = {
    0.0,
    0x1.fd5ba9aac2f6ep-4,
    0x1.f5b75f92c80ddp-3,
    0x1.6f61941e4def1p-2,
    0x1.dac670561bb4fp-2,
    0x1.1e00babdefeb4p-1,
    0x1.4978fa3269ee1p-1,
    0x1.700a7c5784634p-1,
    0x1.921fb54442d18p-1,
};

// atan on [-1/16, 1/16] by its series; 9 terms leave less than 1e-21.
double atan_kernel(double u) {
  const double z = u * u;
  double p = 1.0 / 17.0;
  p = p * z - 1.0 / 15.0;
  p = p * z + 1.0 / 13.0;
  p = p * z - 1.0 / 11.0;
  p = p * z + 1.0 / 9.0;
  p = p * z - 1.0 / 7.0;
  p = p * z + 1.0 / 5.0;
  p = p * z - 1.0 / 3.0;
  return u + u * z * p;
}

// atan on [0, 1]: from the nearest eighth c, atan t = atan c + atan((t - c) / (1 + t c)), the
// second argument within 1/16 (t - c is exact there, by Sterbenz, and t c too, c being dyadic).
double atan_unit(double t) {
  const int i = static_cast<int>(t * 8.0 + 0.5);
  const double c = 0.125 * static_cast<double>(i);
  return kAtanEighths[static_cast<std::size_t>(i)] + atan_kernel((t - c) / (1.0 + t * c));
}

}  // namespace

void sincos(double x, double& s, double& c) {
  if (!std::isfinite(x)) {
    s = c = x - x;  // NaN
    return;
  }
  // Past 1e9 the three-part reduction loses its exactness; fmod is exact, so the result stays
  // deterministic and bounded there, if not accurate.
  if (std::fabs(x) > 1e9) x = std::fmod(x, 2.0 * kPi);
  const double k = std::round(x * kTwoOverPi);
  const double r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  const double sr = sin_kernel(r);
  const double cr = cos_kernel(r);
  // the quadrant k mod 4 by its two low bits, selected without branches (angles fall in every
  // quadrant, so branches are mispredicted): odd quadrants swap, 2 and 3 negate the sine, 1 and 2
  // the cosine
  const auto q = static_cast<unsigned>(static_cast<long long>(k) & 3);
  const double s0 = (q & 1U) != 0 ? cr : sr;
  const double c0 = (q & 1U) != 0 ? sr : cr;
  s = (q & 2U) != 0 ? -s0 : s0;
  c = ((q + 1U) & 2U) != 0 ? -c0 : c0;
}

double sin(double x) {
  double s = 0.0;
  double c = 0.0;
  sincos(x, s, c);
  return s;
}

double cos(double x) {
  double s = 0.0;
  double c = 0.0;
  sincos(x, s, c);
  return c;
}

double atan2(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return x + y;
  if (y == 0.0 && x == 0.0) return 0.0;
  const double ax = std::fabs(x);
  const double ay = std::fabs(y);
  // atan of ay/ax in [0, pi/2], from the atan of a ratio in [0, 1].
  const double a = ay <= ax ? atan_unit(ay / ax) : kPio2 - atan_unit(ax / ay);
  const double b = x < 0.0 ? kPi - a : a;
  return y < 0.0 ? -b : b;
}

double acos(double x) {
  if (std::isnan(x)) return x;
  if (x >= 1.0) return 0.0;
  if (x <= -1.0) return kPi;
  return atan2(std::sqrt((1.0 - x) * (1.0 + x)), x);
}

double hypot(double x, double y) {
  return std::sqrt(x * x + y * y);
}

}  // namespace dualarm::dm
