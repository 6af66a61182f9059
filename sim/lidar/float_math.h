#pragma once
// Private to sim/lidar: single-precision log, exp and sincos without branches or libm calls, so
// that the loops over a column's rays (range noise, the weather model) vectorise. Each is a pure
// function of its argument, so every thread and every instruction set gives the same bits.
// LogPositive and ExpNonPositive take a float or eight (GCC's vector extension, lowered to the
// target's registers: one AVX2 register, two SSE2 ones), by the same operations lane by lane.

#include <cstdint>
#include <cstring>

// GCC notes that passing eight-lane vectors by value without AVX differs from the AVX calling
// convention. These functions are inline and every translation unit is built with the same
// flags (the AVX2 code inlines them), so no call crosses the two conventions.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace jointsim::sim::lidar_detail {

using Floats8 = float __attribute__((vector_size(32)));
using Ints8 = int32_t __attribute__((vector_size(32)));
using Uints8 = uint32_t __attribute__((vector_size(32)));

/// The integer types beside a float type: 32-bit, as many lanes.
template <class F>
struct LaneTypes;
template <>
struct LaneTypes<float> {
  using Int = int32_t;
  using Uint = uint32_t;
};
template <>
struct LaneTypes<Floats8> {
  using Int = Ints8;
  using Uint = Uints8;
};

template <class To, class From>
inline To BitCast(const From& from) {
  static_assert(sizeof(To) == sizeof(From));
  To to;
  std::memcpy(&to, &from, sizeof to);
  return to;
}
inline int32_t ToSigned(uint32_t x) { return static_cast<int32_t>(x); }  // x < 2^31
inline Ints8 ToSigned(Uints8 x) { return reinterpret_cast<Ints8&>(x); }
inline uint32_t ToUnsigned(int32_t x) { return static_cast<uint32_t>(x); }
inline Uints8 ToUnsigned(Ints8 x) { return reinterpret_cast<Uints8&>(x); }
inline float ToFloat(int32_t x) { return static_cast<float>(x); }
inline Floats8 ToFloat(Ints8 x) { return __builtin_convertvector(x, Floats8); }
inline int32_t Truncate(float x) { return static_cast<int32_t>(x); }  // towards zero
inline Ints8 Truncate(Floats8 x) { return __builtin_convertvector(x, Ints8); }

/// ln(x) for normal positive x: x = m 2^e, m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s) with
/// s = (m - 1) / (m + 1), |s| < 0.172, by its series to s^9 (relative error < 1e-7).
template <class F>
inline F LogPositive(F x) {
  using Uint = typename LaneTypes<F>::Uint;
  const Uint bits = BitCast<Uint>(x);
  const Uint mantissa = bits & 0x007FFFFFu;
  // 1 when 1.mantissa > sqrt(2) (mantissa > 0x3504F3), computed without a branch: the choice
  // is a coin toss per draw, and a mispredicted branch costs more than this whole function.
  const Uint high = (mantissa + 0x004AFB0Cu) >> 23;
  const auto exponent = ToSigned(bits >> 23) - 127 + ToSigned(high);
  const Uint m_bits = mantissa | ((127u - high) << 23);  // m in [sqrt(1/2), sqrt(2))
  const F m = BitCast<F>(m_bits);
  const F s = (m - 1.0f) / (m + 1.0f);
  const F s2 = s * s;
  const F series =
      s *
      (2.0f + s2 * (2.0f / 3.0f + s2 * (2.0f / 5.0f + s2 * (2.0f / 7.0f + s2 * (2.0f / 9.0f)))));
  return ToFloat(exponent) * 0.693147181f + series;
}

/// sin and cos of 2 pi t for t in [0, 1): quadrant, then Taylor series on [0, pi/2) to x^11
/// and x^12 (absolute error < 1e-7).
inline void SinCosTurns(float t, float* sin_out, float* cos_out) {
  const float q = 4.0f * t;
  const int quadrant = static_cast<int>(q);  // 0..3
  const float x = (q - static_cast<float>(quadrant)) * 1.57079633f;
  const float x2 = x * x;
  const float s =
      x * (1.0f + x2 * (-1.0f / 6 +
                        x2 * (1.0f / 120 + x2 * (-1.0f / 5040 +
                                                 x2 * (1.0f / 362880 + x2 * (-1.0f / 39916800))))));
  const float c =
      1.0f +
      x2 * (-0.5f + x2 * (1.0f / 24 + x2 * (-1.0f / 720 +
                                            x2 * (1.0f / 40320 + x2 * (-1.0f / 3628800 +
                                                                       x2 * (1.0f / 479001600))))));
  // Rotate (cos x, sin x) by quadrant * 90 degrees: swap on odd quadrants, then sign flips
  // (sin < 0 in quadrants 2, 3; cos < 0 in 1, 2), all as bit operations.
  const uint32_t odd = static_cast<uint32_t>(quadrant) & 1u;
  uint32_t s_bits, c_bits;
  std::memcpy(&s_bits, &s, sizeof s_bits);
  std::memcpy(&c_bits, &c, sizeof c_bits);
  const uint32_t swap = (s_bits ^ c_bits) & (0u - odd);
  uint32_t sin_bits = s_bits ^ swap, cos_bits = c_bits ^ swap;
  sin_bits ^= (static_cast<uint32_t>(quadrant) >> 1) << 31;
  cos_bits ^= ((static_cast<uint32_t>(quadrant) ^ (static_cast<uint32_t>(quadrant) >> 1)) & 1u)
              << 31;
  std::memcpy(sin_out, &sin_bits, sizeof sin_bits);
  std::memcpy(cos_out, &cos_bits, sizeof cos_bits);
}

/// e^x for x <= 0, x clamped at -87 (e^-87 = 1.6e-38, the smallest normal float's order):
/// x log2(e) = n + f with n the nearest integer, |f| <= 1/2, then 2^f by its Taylor series in
/// f ln 2 to the 7th power and 2^n in the exponent bits: relative error below
/// 2.5e-7 + 1.2e-7 |x| (the rounding of x log2 e to a float grows with |x|; 1e-5 at -87).
template <class F>
inline F ExpNonPositive(F x) {
  using Uint = typename LaneTypes<F>::Uint;
  const F floor = F{} - 87.0f;  // -87 in every lane
  x = x < -87.0f ? floor : x;
  const F t = x * 1.44269504f;
  // t <= 0, so truncating t - 1/2 towards zero is its ceiling: the integer nearest to t.
  const auto n = Truncate(t - 0.5f);
  const F f = (t - ToFloat(n)) * 0.693147181f;  // in [-ln2 / 2, ln2 / 2]
  const F p =
      1.0f +
      f * (1.0f + f * (0.5f + f * (1.0f / 6 +
                                   f * (1.0f / 24 +
                                        f * (1.0f / 120 + f * (1.0f / 720 + f * (1.0f / 5040)))))));
  const Uint scale_bits = ToUnsigned(n + 127) << 23;
  return p * BitCast<F>(scale_bits);
}

}  // namespace jointsim::sim::lidar_detail

#pragma GCC diagnostic pop
