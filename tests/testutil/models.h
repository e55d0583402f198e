#ifndef GYROCOMP_TESTS_TESTUTIL_MODELS_H_
#define GYROCOMP_TESTS_TESTUTIL_MODELS_H_

// Small hand-made models and records for tests that need "some model".

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/data/record.h"
#include "core/model/model.h"

namespace gyrocomp::testing {

// A random-weight model with the given hidden layers and ensemble size.
inline Model RandomModel(std::vector<int> hidden, int members, std::uint64_t seed) {
  Model m;
  m.serial = "TEST-0001";
  m.recipe = "test";
  m.normaliser = {-0.3, 0.7, 1.9, 2.1};
  std::vector<int> sizes = {3};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(1);
  for (int k = 0; k < members; ++k) {
    m.ensemble.push_back(*Network::CreateRandom(sizes, seed + static_cast<std::uint64_t>(k)));
  }
  return m;
}

// A smooth synthetic record: intensity wanders, bias follows it.
inline Record SmoothRecord(int n, double phase = 0.0) {
  Record r;
  r.name = "smooth";
  for (int t = 0; t < n; ++t) {
    const double i = 2.0 + 0.05 * std::sin(0.01 * t + phase) + 0.01 * std::cos(0.13 * t);
    r.t_s.push_back(t);
    r.intensity_v.push_back(i);
    r.bias_hz.push_back(20.0 * (i / 2.0 - 1.0) + 0.001 * std::sin(1.7 * t));
  }
  return r;
}

// RandomModel with hop tracking: hops of at least 0.02 in normalised
// intensity, and two modes besides the start mode at hop states -0.05 and
// +0.05 with their own offsets and slopes.
inline Model HopModel(std::vector<int> hidden, int members, std::uint64_t seed) {
  Model m = RandomModel(std::move(hidden), members, seed);
  m.hops.rule = {0.02, 0.3};
  m.hops.tolerance = 0.0125;
  m.hops.levels = {-0.05, 0.05};
  m.mode_offset = {0.05, -0.03};
  m.mode_slope = {-0.4, 0.7};
  return m;
}

// A slowly wandering record (steps of at most 0.0026 in HopModel's
// normaliser, whose intensity span is 0.2 V) with mode hops of 0.01 V
// (0.05 normalised): down one mode for a while, back, up one mode, back,
// and a one-sample intensity glitch.
inline Record HoppingRecord(int n) {
  Record r;
  r.name = "hopping";
  for (int t = 0; t < n; ++t) {
    const int phase = 5 * t / n;  // 0 start mode, 1 down, 2 start, 3 up, 4 start
    double i = 2.0 + 0.05 * std::sin(0.01 * t) + 0.0001 * std::cos(0.13 * t);
    if (phase == 1) i -= 0.01;
    if (phase == 3) i += 0.01;
    r.t_s.push_back(t);
    r.intensity_v.push_back(i);
    r.bias_hz.push_back(20.0 * (i / 2.0 - 1.0) + 0.001 * std::sin(1.7 * t));
  }
  r.intensity_v[static_cast<std::size_t>(n / 2 + 7)] += 0.02;
  return r;
}

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_MODELS_H_
