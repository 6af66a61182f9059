#pragma once
// Private to sim/lidar: standard normal range noise for a column's rays, a pure function of
// (generator, ray number). Box-Muller in single precision on one 64-bit draw per pair of rays,
// with float_math.h's branch-free log and sincos so that the loop over a column vectorises: the
// libm calls cost as much as the ray casting they decorate.

#include <algorithm>
#include <cstdint>

#include "core/random.h"
#include "sim/lidar/float_math.h"

namespace jointsim::sim::lidar_detail {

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
