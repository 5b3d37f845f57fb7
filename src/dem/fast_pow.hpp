#pragma once
// x^p on four or eight lanes at once, for the super-quadric shape function's |y_i / a_i|^(n-1) over
// the three body axes of one grain (or of both grains of a pair): one vector log2 and one vector
// exp2 instead of three (six) scalar calls of each. V is Lanes or Lanes8 (lanes.hpp).
//
// Accuracy: both kernels are polynomials good to about 1 ulp on their reduced ranges (log2:
// mantissa in [sqrt(1/2), sqrt(2)], atanh series to s^23; exp2: fraction in [-1/2, 1/2], Taylor
// to degree 13). x^p = 2^(p log2 x) then carries a relative error of about |p log2 x| * 2e-16,
// the same as exp(p log x) with the C library's functions.
#include "dem/lanes.hpp"

namespace drumroll::dem {

// log2 of normal positive x (zero or denormal lanes give a finite value below -1022).
template <class V>
inline V log2_lanes(V x) {
  using Bits = decltype(x < x);
  constexpr double kSqrt2 = 1.41421356237309504880;
  constexpr double kInvLn2 = 1.44269504088896340736;
  const Bits bits = __builtin_bit_cast(Bits, x);
  Bits exponent = ((bits >> 52) & 0x7ff) - 1023;
  const Bits mantissa_bits = (bits & 0x000fffffffffffffLL) | 0x3ff0000000000000LL;
  V m = __builtin_bit_cast(V, mantissa_bits);  // in [1, 2)
  const Bits high = m > kSqrt2;                // -1 where true
  m = high ? m * 0.5 : m;
  exponent -= high;
  // ln m = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.1716: the series' 12th term is < 1e-18.
  // Estrin's scheme: the polynomial's dependency chain is 4 multiply-adds deep, not 11.
  const V s = (m - 1.0) / (m + 1.0);
  const V z = s * s, z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const V p01 = 2.0 / 3 + z * (2.0 / 5), p23 = 2.0 / 7 + z * (2.0 / 9);
  const V p45 = 2.0 / 11 + z * (2.0 / 13), p67 = 2.0 / 15 + z * (2.0 / 17);
  const V p89 = 2.0 / 19 + z * (2.0 / 21), p10 = V{} + 2.0 / 23;
  const V p = (p01 + z2 * p23) + z4 * (p45 + z2 * p67) + z8 * (p89 + z2 * p10);
  const V ln_m = 2.0 * s + s * z * p;
  return __builtin_convertvector(exponent, V) + ln_m * kInvLn2;
}

// 2^t; lanes below -1022 give 0 (they would be denormal), lanes above 1023 give 2^1023.
template <class V>
inline V exp2_lanes(V t) {
  using Bits = decltype(t < t);
  constexpr double kLn2 = 0.69314718055994530942;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const Bits underflow = t < -1022.0;
  t = t > 1023.0 ? V{} + 1023.0 : t;
  t = underflow ? V{} : t;
  const V shifted = t + kRound;
  const V k = shifted - kRound;  // nearest integer
  const V r = (t - k) * kLn2;    // |r| <= ln2 / 2
  // e^r to degree 13 (the first omitted term is < 2e-17 relative), by Estrin's scheme.
  const V r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const V c01 = 1.0 + r, c23 = 0.5 + r * (1.0 / 6), c45 = 1.0 / 24 + r * (1.0 / 120);
  const V c67 = 1.0 / 720 + r * (1.0 / 5040), c89 = 1.0 / 40320 + r * (1.0 / 362880);
  const V c1011 = 1.0 / 3628800 + r * (1.0 / 39916800), c1213 = 1.0 / 479001600 + r * (1.0 / 6227020800.0);
  const V p = (c01 + r2 * c23) + r4 * (c45 + r2 * c67) + r8 * ((c89 + r2 * c1011) + r4 * c1213);
  const Bits k_bits = __builtin_bit_cast(Bits, shifted) - 0x4338000000000000LL;  // k
  const Bits scale_bits = (k_bits + 1023) << 52;
  const V result = p * __builtin_bit_cast(V, scale_bits);
  return underflow ? V{} : result;
}

// x^p for x >= 0 (per lane); lanes with x below 1e-300 give 0, which is right for p > 0. A
// negative p is fine where x^p stays in exp2's range (the support point's sum^(-1/n), sum >= 1).
template <class V>
inline V pow_lanes(V x, V p) {
  const auto tiny = x < 1e-300;
  const V r = exp2_lanes(p * log2_lanes(x));
  return tiny ? V{} : r;
}

}  // namespace drumroll::dem
