#ifndef GYROCOMP_SIM_RNG_H_
#define GYROCOMP_SIM_RNG_H_

#include <cstdint>
#include <random>
#include <string_view>

namespace gyrocomp::sim {

// 64-bit FNV-1a hash of a byte string. Used to turn a gyro serial into the
// seed of its parameter draws: the same serial is always the same gyro.
std::uint64_t Fnv1a64(std::string_view bytes);

// SplitMix64 finaliser: a bijective 64-bit mix, used to derive independent
// seeds from (serial hash, noise seed, scenario, stream id).
std::uint64_t Mix64(std::uint64_t x);

// A random stream with a fully specified output sequence.
//
// std::mt19937_64's output for a given seed is fixed by the C++ standard, but
// std::uniform_real_distribution / std::normal_distribution are
// implementation-defined, so the transforms here are our own:
//   Uniform():  (u64 >> 11) * 2^-53, in [0, 1)
//   Normal():   Box-Muller on (1 - Uniform(), Uniform()); the second value of
//               each pair is cached and returned by the next call.
// Same seed -> same sequence on one platform (it relies on std::log, std::cos
// and std::sqrt from the platform's libm). Not thread-safe; one per thread.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t NextU64() { return engine_(); }
  double Uniform();                      // [0, 1)
  double Uniform(double lo, double hi);  // [lo, hi)
  double Normal();                       // mean 0, std 1
  // Uniform integer in [0, n). REQUIRES: n >= 1. Uses rejection so that every
  // value is exactly equally likely.
  std::uint64_t Index(std::uint64_t n);
  // +1 or -1 with equal probability.
  double Sign() { return (NextU64() >> 63) != 0 ? 1.0 : -1.0; }

 private:
  std::mt19937_64 engine_;
  bool has_cached_normal_ = false;
  double cached_normal_ = 0.0;
};

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_RNG_H_
