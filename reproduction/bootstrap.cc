#include "reproduction/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace gyrocomp {

double Median(std::vector<double> v) {
  const std::size_t n = v.size();
  std::sort(v.begin(), v.end());
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

MedianInterval BootstrapMedian(const std::vector<double>& values, int resamples,
                               std::uint64_t seed) {
  MedianInterval out;
  if (values.empty()) return out;
  out.median = Median(values);
  if (values.size() == 1 || resamples <= 0) {
    out.lo = out.hi = out.median;
    return out;
  }
  std::mt19937_64 engine(seed);
  std::vector<double> medians;
  medians.reserve(static_cast<std::size_t>(resamples));
  std::vector<double> draw(values.size());
  for (int b = 0; b < resamples; ++b) {
    for (double& d : draw) d = values[engine() % values.size()];
    medians.push_back(Median(draw));
  }
  std::sort(medians.begin(), medians.end());
  const auto rank = [&](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(resamples)));
    return medians[std::min<std::size_t>(k == 0 ? 0 : k - 1, medians.size() - 1)];
  };
  out.lo = rank(0.025);
  out.hi = rank(0.975);
  return out;
}

}  // namespace gyrocomp
