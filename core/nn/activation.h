#ifndef GYROCOMP_CORE_NN_ACTIVATION_H_
#define GYROCOMP_CORE_NN_ACTIVATION_H_

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace gyrocomp {

// The hidden-layer activation (MATLAB tansig), written out so that
//   * the single-sample and the batched forward pass agree bit for bit (the
//     same inline function runs in both; the compiler may vectorise it but
//     every lane performs the same IEEE-754 operations in the same order),
//   * the result does not depend on the C library (std::tanh differs between
//     libm implementations and does not vectorise),
//   * it is accurate to a few ulp (max relative error 3.7e-16 against long
//     double tanhl over 2.4e7 points in [0, 22] and down to 1e-18). It is
//     monotone except for 1-ulp steps back where the range reduction below
//     switches k (about 2 % of consecutive doubles next to those points).
//
// Math. For a = |z| clamped to 18.3:
//   tanh(a) = (e^{2a} - 1) / (e^{2a} + 1) = m / (m + 2),  m = expm1(2a).
// Writing it through expm1 avoids the cancellation of 1 - 2/(e^{2a}+1) near 0.
// expm1(y), y = 2a in [0, 36.6]:
//   y = k ln2 + r, k = round(y / ln2) in [0, 53], |r| <= ~ln2/2;
//   k ln2 is subtracted in two parts (Cody-Waite: ln2_hi has 33 significant
//   bits, so k * ln2_hi is exact);
//   expm1(r) = r + r^2 (1/2! + r/3! + ... + r^11/13!)   (Taylor, degree 13;
//   the truncation error r^14/14! is < 1.2e-17 relative for |r| <= 0.35);
//   expm1(y) = 2^k expm1(r) + (2^k - 1), where 2^k is built from k's bits
//   and 2^k - 1 is exact (k <= 53). For k = 0 this is expm1(r) itself.
// Why 18.3: with k <= 53, m < 2^54 is a multiple of its ulp <= 2, so m + 2
// is exact and the quotient is correctly rounded; for larger k the rounding
// of m + 2 would make the result flicker between 1 and 1 - 2^-53.
// tanh(18.3) = 1 - 2.6e-16, which rounds to 1 - 2^-52; that is the value
// returned for every |z| >= 18.3 (true tanh rounds to 1 from 19.06 on, so
// the error there is at most 2^-52 = 2.2e-16).
// Sign: tanh is odd, tanh(z) = copysign(tanh(|z|), z).
//
// Derivative, used by backpropagation: d tanh(z)/dz = 1 - tanh(z)^2 = 1 - a^2
// where a is the activation already computed in the forward pass.
//
// Thread safety: pure function.
inline double Tanh(double z) {
  constexpr double kInvLn2 = 0x1.71547652b82fep0;   // 1 / ln 2
  constexpr double kLn2Hi = 0x1.62e42feep-1;        // ln 2, leading 33 bits
  constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;  // ln 2 - kLn2Hi
  constexpr double kRoundShift = 0x1.8p52;          // 1.5 * 2^52
  constexpr double kClamp = 18.3;

  // |z| clamped to 18.3. The bound is written as kClamp + 0 * z, not as a
  // constant: with a constant bound the compiler splits the loop into a
  // saturated branch and cannot vectorise it. The extra term is 0 for finite
  // z and NaN for NaN or +-inf, so non-finite input gives NaN (the data layer
  // rejects non-finite samples; NaN keeps such a fault visible downstream
  // instead of saturating silently).
  const double a = std::min(std::fabs(z), kClamp + 0.0 * z);
  const double y = 2.0 * a;  // exact

  // k = round-to-nearest(y / ln2): adding 1.5 * 2^52 leaves k in the low
  // mantissa bits of t, and t - 1.5 * 2^52 is k as a double.
  const double t = y * kInvLn2 + kRoundShift;
  const double k = t - kRoundShift;
  const double r = (y - k * kLn2Hi) - k * kLn2Lo;

  // Taylor coefficients 1/n!, n = 2..13 (rounded once, at compile time).
  constexpr double c2 = 1.0 / 2.0;
  constexpr double c3 = 1.0 / 6.0;
  constexpr double c4 = 1.0 / 24.0;
  constexpr double c5 = 1.0 / 120.0;
  constexpr double c6 = 1.0 / 720.0;
  constexpr double c7 = 1.0 / 5040.0;
  constexpr double c8 = 1.0 / 40320.0;
  constexpr double c9 = 1.0 / 362880.0;
  constexpr double c10 = 1.0 / 3628800.0;
  constexpr double c11 = 1.0 / 39916800.0;
  constexpr double c12 = 1.0 / 479001600.0;
  constexpr double c13 = 1.0 / 6227020800.0;
  // Estrin's scheme (short dependency chains; the batched loop is latency
  // bound with Horner's 12-deep chain):
  //   q(r) = c2 + c3 r + ... + c13 r^11
  //        = [(c2 + c3 r) + (c4 + c5 r) r^2] + [(c6 + c7 r) + (c8 + c9 r) r^2]
  //        r^4
  //          + [(c10 + c11 r) + (c12 + c13 r) r^2] r^8
  const double r2 = r * r;
  const double r4 = r2 * r2;
  const double r8 = r4 * r4;
  const double p0 = (c2 + c3 * r) + (c4 + c5 * r) * r2;
  const double p1 = (c6 + c7 * r) + (c8 + c9 * r) * r2;
  const double p2 = (c10 + c11 * r) + (c12 + c13 * r) * r2;
  const double q = (p0 + p1 * r4) + p2 * r8;
  const double expm1_r = r + r2 * q;

  // 2^k from the integer in t's low bits: the biased exponent k + 1023
  // shifted into place (bits above the 12 exponent/sign bits fall off).
  const std::uint64_t t_bits = std::bit_cast<std::uint64_t>(t);
  const double two_k = std::bit_cast<double>((t_bits + 1023u) << 52);

  const double m = two_k * expm1_r + (two_k - 1.0);  // expm1(y)
  const double tanh_a = m / (m + 2.0);
  return std::copysign(tanh_a, z);
}

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_NN_ACTIVATION_H_
