// Trig: sine, cosine and arctangent of floats from IEEE basic operations in double (+ - * / and
// sqrt), which round the same on x86-64 SSE2 and WebAssembly when nothing is fused
// (-ffp-contract=off), and an argument reduction in integers that is exact for every float.
#include "bodies/trig.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace sandfall::trig {

namespace {

constexpr double kPi = 3.141592653589793116;         // 0x1.921fb54442d18p+1
constexpr double kHalfPi = 1.570796326794896558;     // 0x1.921fb54442d18p+0
constexpr double kQuarterPi = 0.785398163397448279;  // 0x1.921fb54442d18p-1

/// The binary digits of 2/pi after the point, 32 a word, behind one word of zeros so that a
/// window may start up to 32 digits before the point. Computed for this file with Machin's
/// formula in big integers (0.a2f9836e 4e441529 ... in hex).
constexpr uint32_t kTwoOverPi[] = {
    0x00000000, 0xa2f9836e, 0x4e441529, 0xfc2757d1, 0xf534ddc0,
    0xdb629599, 0x3c439041, 0xfe5163ab, 0xdebbc561, 0xb7246e3a,
};

/// Below this, sin and cos are taken of x itself: the series are accurate a little past pi/4.
constexpr float kNoReduction = 0.7853982f;

/// x = r + n * pi/2 with |r| <= pi/4: n mod 4 and r. x = m * 2^e with m a 24-bit integer, so
/// x * 2/pi mod 4 needs only the digits of 2/pi from 2^-(e-1) on (the earlier ones give
/// multiples of 4): 96 of them times m, in 32-bit pieces, leave 62 digits after the point, and
/// no float comes close enough to a multiple of pi/2 to need more.
double Reduce(float x, int& quadrant) {
  uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);  // (no std::bit_cast in the web build's libc++)
  bits &= 0x7fffffffu;
  const uint64_t m = (bits & 0x7fffffu) | 0x800000u;
  const int e = static_cast<int>(bits >> 23) - 127 - 23;
  const int start = e + 30;  // the window's first digit in kTwoOverPi's stream
  const int q = start / 32, s = start % 32;
  uint64_t w[3];
  for (int k = 0; k < 3; ++k) {
    const uint64_t pair = (uint64_t{kTwoOverPi[q + k]} << 32) | kTwoOverPi[q + k + 1];
    w[k] = (pair >> (32 - s)) & 0xffffffffu;
  }
  const uint64_t p2 = m * w[2];
  const uint64_t p1 = m * w[1] + (p2 >> 32);
  const uint64_t p0 = m * w[0] + (p1 >> 32);
  // The product has 94 digits after the point: bits 30-31 of p0 are x*2/pi mod 4.
  quadrant = static_cast<int>((p0 >> 30) & 3);
  int64_t fraction = static_cast<int64_t>(((p0 & 0x3fffffffu) << 32) | (p1 & 0xffffffffu));
  if (fraction >= (int64_t{1} << 61)) {  // past half a quarter turn: nearer the next multiple
    quadrant = (quadrant + 1) & 3;
    fraction -= int64_t{1} << 62;
  }
  return static_cast<double>(fraction) * 0x1p-62 * kHalfPi;
}

/// sin(r) and cos(r) for |r| up to about pi/4, by their Taylor series to r^17 and r^18 (the
/// first term left out is below 2^-53 of the result there).
double SinSeries(double r) {
  const double r2 = r * r;
  double p = 1.0 / 355687428096000.0;
  p = p * r2 - 1.0 / 1307674368000.0;
  p = p * r2 + 1.0 / 6227020800.0;
  p = p * r2 - 1.0 / 39916800.0;
  p = p * r2 + 1.0 / 362880.0;
  p = p * r2 - 1.0 / 5040.0;
  p = p * r2 + 1.0 / 120.0;
  p = p * r2 - 1.0 / 6.0;
  return r + r * r2 * p;
}

double CosSeries(double r) {
  const double r2 = r * r;
  double p = -1.0 / 6402373705728000.0;
  p = p * r2 + 1.0 / 20922789888000.0;
  p = p * r2 - 1.0 / 87178291200.0;
  p = p * r2 + 1.0 / 479001600.0;
  p = p * r2 - 1.0 / 3628800.0;
  p = p * r2 + 1.0 / 40320.0;
  p = p * r2 - 1.0 / 720.0;
  p = p * r2 + 1.0 / 24.0;
  p = p * r2 - 0.5;
  return 1.0 + r2 * p;
}

/// atan(t) for 0 <= t <= 1 (or infinity's reciprocal, 0): past tan(pi/8) by
/// atan(t) = pi/4 + atan((t-1)/(t+1)), then halved once by atan(t) = 2 atan(t/(1+sqrt(1+t^2))),
/// which leaves |u| <= tan(pi/16) for the series to u^23.
double AtanUnit(double t) {
  double base = 0.0;
  if (t > 0.41421356237309503) {
    base = kQuarterPi;
    t = (t - 1.0) / (t + 1.0);
  }
  const double u = t / (1.0 + std::sqrt(1.0 + t * t));
  const double u2 = u * u;
  double p = -1.0 / 23.0;
  p = p * u2 + 1.0 / 21.0;
  p = p * u2 - 1.0 / 19.0;
  p = p * u2 + 1.0 / 17.0;
  p = p * u2 - 1.0 / 15.0;
  p = p * u2 + 1.0 / 13.0;
  p = p * u2 - 1.0 / 11.0;
  p = p * u2 + 1.0 / 9.0;
  p = p * u2 - 1.0 / 7.0;
  p = p * u2 + 1.0 / 5.0;
  p = p * u2 - 1.0 / 3.0;
  return base + 2.0 * (u + u * u2 * p);
}

}  // namespace

float Sin(float x) {
  if (!std::isfinite(x)) return std::numeric_limits<float>::quiet_NaN();
  const float ax = std::fabs(x);
  double v;
  if (ax < kNoReduction) {
    v = SinSeries(ax);
  } else {
    int n;
    const double r = Reduce(ax, n);
    v = (n & 1) ? CosSeries(r) : SinSeries(r);
    if (n & 2) v = -v;
  }
  return std::signbit(x) ? -static_cast<float>(v) : static_cast<float>(v);
}

float Cos(float x) {
  if (!std::isfinite(x)) return std::numeric_limits<float>::quiet_NaN();
  const float ax = std::fabs(x);
  if (ax < kNoReduction) return static_cast<float>(CosSeries(ax));
  int n;
  const double r = Reduce(ax, n);
  double v = (n & 1) ? SinSeries(r) : CosSeries(r);
  if (n == 1 || n == 2) v = -v;
  return static_cast<float>(v);
}

float Atan2(float y, float x) {
  if (std::isnan(x) || std::isnan(y)) return std::numeric_limits<float>::quiet_NaN();
  const double ay = std::fabs(static_cast<double>(y)), ax = std::fabs(static_cast<double>(x));
  double a;
  if (ay == 0.0 && ax == 0.0) {
    a = 0.0;  // atan2(+-0, +0) is +-0 and atan2(+-0, -0) is +-pi, as C says
  } else if (std::isinf(ay) && std::isinf(ax)) {
    a = kQuarterPi;
  } else if (ay > ax) {
    a = kHalfPi - AtanUnit(ax / ay);
  } else {
    a = AtanUnit(ay / ax);
  }
  if (std::signbit(x)) a = kPi - a;
  const float f = static_cast<float>(a);
  return std::signbit(y) ? -f : f;
}

}  // namespace sandfall::trig
