#ifndef GYROCOMP_TESTS_TESTUTIL_MODELS_H_
#define GYROCOMP_TESTS_TESTUTIL_MODELS_H_

// Small hand-made models and records for tests that need "some model".

#include <cmath>
#include <cstdint>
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

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_MODELS_H_
