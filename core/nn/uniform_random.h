#ifndef GYROCOMP_CORE_NN_UNIFORM_RANDOM_H_
#define GYROCOMP_CORE_NN_UNIFORM_RANDOM_H_

#include <cstdint>

namespace gyrocomp {

// A small deterministic random source for weight initialisation: SplitMix64
// (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
// 2014) with a uniform mapping written here. Only integer arithmetic and
// exact floating-point operations are used, so the same seed gives the same
// numbers on every platform and compiler (unlike
// std::uniform_real_distribution, whose algorithm is implementation-defined).
//
// Thread safety: not thread-safe; use one instance per thread.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  // Next 64 uniformly distributed bits.
  std::uint64_t NextBits() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  // Uniform on the open interval (-1, 1): with m the top 52 bits,
  //   u = (2m + 1 - 2^52) / 2^52,
  // i.e. the 2^52 midpoints of an even grid over (-1, 1), symmetric about 0.
  // Every step is exact in double (2m + 1 < 2^53).
  double NextSymmetricUnit() {
    const std::uint64_t m = NextBits() >> 12;
    return (static_cast<double>(2 * m + 1) - 0x1p52) * 0x1p-52;
  }

 private:
  std::uint64_t state_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_NN_UNIFORM_RANDOM_H_
