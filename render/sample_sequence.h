#pragma once
// The ray tracer's sample sequences: each pixel has its own scrambled (0,2)-sequence per
// pair of dimensions, so that any aligned run of 2^m of its samples (four per pass, then
// eight, sixteen...) is stratified over each pair, while the pairs of one sample are
// decorrelated from one another. Everything is a function of (pixel, seed, sample index,
// dimension) alone: which thread draws a sample never changes it. Inline and branch-free, so
// that the tracer's loops over a packet of samples vectorise.

#include <cstdint>

namespace render::sampling {

/// A 32-bit integer hash (good avalanche, cheap).
inline std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

inline std::uint32_t reverseBits(std::uint32_t x) {
  x = (x << 16) | (x >> 16);
  x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
  x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
  x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
  return ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
}

/// The second dimension of Sobol's sequence, a byte of the index at a time (the sequence is
/// linear over bits, so the bytes' images XOR together). With the van der Corput sequence
/// (the index's reversed bits) as the first, it is a (0,2)-sequence: every aligned run of
/// 2^m points has one point in each of the 2^m elementary intervals of the unit square, of
/// any shape.
struct Sobol2 {
  std::uint32_t byte[4][256] = {};
  constexpr Sobol2() {
    for (int b = 0; b < 4; ++b)
      for (std::uint32_t x = 0; x < 256; ++x) {
        std::uint32_t r = 0, v = 1u << 31, k = x << (8 * b);
        for (; k; k >>= 1, v ^= v >> 1)
          if (k & 1) r ^= v;
        byte[b][x] = r;
      }
  }
  constexpr std::uint32_t operator()(std::uint32_t k) const {
    return byte[0][k & 255] ^ byte[1][(k >> 8) & 255] ^ byte[2][(k >> 16) & 255] ^ byte[3][k >> 24];
  }
};
inline constexpr Sobol2 sobol2{};

/// A nested uniform (Owen) scramble by hashing (Burley, "Practical Hash-based Owen
/// Scrambling", JCGT 2020, after Laine and Karras): on the reversed bits, each bit is
/// flipped by a hash of the bits below it, so a point set keeps every elementary interval
/// of its net while losing the lattice's regularity.
inline std::uint32_t laineKarras(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}
inline std::uint32_t owenScramble(std::uint32_t x, std::uint32_t seed) { return reverseBits(laineKarras(reverseBits(x), seed)); }

/// A 32-bit fraction as a float in [0, 1).
inline float unitFloat(std::uint32_t bits) { return float(bits >> 8) * (1.0f / 16777216.0f); }

/// The key of a pixel's sequences for a render's seed.
inline std::uint32_t pixelKey(std::uint32_t pixel, std::uint32_t seed) { return pixel * 9781u + hash(seed); }

struct UnitPair {
  float u, v;
};

/// Sample k's point in pair `dimension` of the pixel with key `key`. The index is
/// Owen-scrambled with a seed of its own per pair (aligned runs of indices stay aligned
/// runs, so stratification survives, and the pairs are decorrelated); each coordinate is
/// Owen-scrambled too. The van der Corput coordinate of an index is its reversed bits, so its
/// scramble needs no reversal at all.
inline UnitPair sequencePoint(std::uint32_t key, std::uint32_t k, std::uint32_t dimension) {
  const std::uint32_t h = hash(key ^ hash(dimension * 0x68bc21ebu + 0x2e5be93u));
  const std::uint32_t index = owenScramble(k, h);
  return {unitFloat(reverseBits(laineKarras(index, h ^ 0xa511e9b3u))), unitFloat(owenScramble(sobol2(index), h ^ 0x63d83595u))};
}

}  // namespace render::sampling
