#pragma once
// Private to sim/lidar: standard normal range noise for a column's rays, a pure function of
// (generator, ray number). Box-Muller in single precision on one 64-bit draw per pair of rays,
// with its own branch-free log and sincos so that the loop over a column vectorises: the
// libm calls cost as much as the ray casting they decorate.

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "core/random.h"

namespace jointsim::sim::lidar_detail {

/// ln(x) for normal positive x: x = m 2^e, m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s) with
/// s = (m - 1) / (m + 1), |s| < 0.172, by its series to s^9 (relative error < 1e-7).
inline float LogPositive(float x) {
  uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const uint32_t mantissa = bits & 0x007FFFFFu;
  // 1 when 1.mantissa > sqrt(2) (mantissa > 0x3504F3), computed without a branch: the choice
  // is a coin toss per draw, and a mispredicted branch costs more than this whole function.
  const uint32_t high = (mantissa + 0x004AFB0Cu) >> 23;
  const int exponent = static_cast<int>(bits >> 23) - 127 + static_cast<int>(high);
  const uint32_t m_bits = mantissa | ((127u - high) << 23);  // m in [sqrt(1/2), sqrt(2))
  float m;
  std::memcpy(&m, &m_bits, sizeof m);
  const float s = (m - 1.0f) / (m + 1.0f);
  const float s2 = s * s;
  const float series =
      s *
      (2.0f + s2 * (2.0f / 3.0f + s2 * (2.0f / 5.0f + s2 * (2.0f / 7.0f + s2 * (2.0f / 9.0f)))));
  return static_cast<float>(exponent) * 0.693147181f + series;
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

/// Box-Muller from one 64-bit draw: its top 24 bits give u1 in (0, 1], bits 16..39 u2 in [0, 1);
/// the pair's cosine and sine normal, scaled.
inline void BoxMullerPair(int32_t top, int32_t low, float* cos_normal, float* sin_normal) {
  const float u1 = (static_cast<float>(top) + 1.0f) * 0x1.0p-24f;  // (0, 1]
  const float u2 = static_cast<float>(low) * 0x1.0p-24f;           // [0, 1)
  const float radius = __builtin_sqrtf(-2.0f * LogPositive(u1));
  float s, c;
  SinCosTurns(u2, &s, &c);
  *cos_normal = radius * c;
  *sin_normal = radius * s;
}

/// Standard normals for rays [first_ray, first_ray + count): out[k] belongs to ray first_ray + k.
/// Rays 2j and 2j + 1 take the cosine and the sine of pair j's Box-Muller transform, so any
/// ray's value depends on its number only. `out` must hold count + 1 floats.
/// The 64-bit hashes are drawn first, scalar (SSE2 has no 64-bit multiply); the transform then
/// runs over whole arrays, which the compiler vectorises four pairs at a time with the same
/// IEEE operations, so the values are the scalar ones bit for bit.
inline void FillStandardNormals(const core::CounterRng& rng, uint64_t first_ray, int count,
                                float* out) {
  constexpr int kChunk = 32;  // pairs per pass
  const uint64_t first_pair = first_ray >> 1;
  const int pairs =
      static_cast<int>(((first_ray + static_cast<uint64_t>(count) + 1) >> 1) - first_pair);
  const int skip = static_cast<int>(first_ray & 1);  // 1: the first pair's cosine is not ours
  for (int j0 = 0; j0 < pairs; j0 += kChunk) {
    const int n = std::min(kChunk, pairs - j0);
    alignas(32) int32_t top[kChunk], low[kChunk];
    for (int k = 0; k < n; ++k) {
      const uint64_t bits = rng.Bits(first_pair + static_cast<uint64_t>(j0 + k));
      top[k] = static_cast<int32_t>(bits >> 40);
      low[k] = static_cast<int32_t>((bits >> 16) & 0xFFFFFFu);
    }
    alignas(32) float cos_normal[kChunk], sin_normal[kChunk];
    for (int k = 0; k < n; ++k) BoxMullerPair(top[k], low[k], &cos_normal[k], &sin_normal[k]);
    // Pair j0 + k's values go to out[2 (j0 + k) - skip] and the next; index -1 is not ours.
    const int base = 2 * j0 - skip;
    for (int k = 0; k < n; ++k) {
      if (base + 2 * k >= 0) out[base + 2 * k] = cos_normal[k];
      out[base + 2 * k + 1] = sin_normal[k];
    }
  }
}

}  // namespace jointsim::sim::lidar_detail
