#pragma once
/// Trigonometry that gives the same bits natively and in WebAssembly: built only from IEEE 754
/// +, -, *, / and sqrt (each correctly rounded everywhere), unlike the platforms' libm, which may
/// differ in the last bit and so make the same scene plan differently in the browser.
/// Accurate to a few ulp for |x| < 1e6; larger arguments stay finite and deterministic.

namespace dualarm::dm {

double sin(double x);
double cos(double x);
/// sin and cos of one angle with one range reduction.
void sincos(double x, double& s, double& c);
/// In (-pi, pi]; atan2(0, 0) = 0.
double atan2(double y, double x);
/// In [0, pi]; x is clamped to [-1, 1].
double acos(double x);
/// sqrt(x*x + y*y) without the platform's hypot (whose rounding differs between libms).
double hypot(double x, double y);

}  // namespace dualarm::dm
