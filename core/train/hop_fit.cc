#include "core/train/hop_fit.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/metrics/statistics.h"

namespace gyrocomp {
namespace {

std::vector<double> NormalisedIntensity(const Record& r, const Normaliser& normaliser) {
  std::vector<double> i(r.size());
  for (std::size_t t = 0; t < r.size(); ++t) i[t] = normaliser.NormaliseIntensity(r.intensity_v[t]);
  return i;
}

// Robust noise level of the one-sample steps of samples t >= 2.
double StepNoise(const std::vector<std::vector<double>>& intensities) {
  std::vector<double> d;
  for (const auto& i : intensities) {
    for (std::size_t t = 2; t < i.size(); ++t) d.push_back(i[t] - i[t - 1]);
  }
  return RobustStd(std::move(d));
}

// Hop states each record passes through, the start state included.
std::vector<double> VisitedStates(const std::vector<std::vector<double>>& intensities,
                                  const HopRule& rule, int& hops) {
  std::vector<double> states;
  HopFilter filter(rule);
  HopSample out[2];
  for (const auto& i : intensities) {
    filter.Reset();
    double last = 0.0;
    states.push_back(0.0);
    for (double v : i) {
      filter.Push(v, out);
      if (filter.hop_state() != last) {
        last = filter.hop_state();
        states.push_back(last);
        ++hops;
      }
    }
  }
  return states;
}

}  // namespace

HopModes FindHopModes(const std::vector<Record>& records, const Normaliser& normaliser,
                      const HopFitOptions& options, int* hops_found) {
  if (hops_found != nullptr) *hops_found = 0;
  std::vector<std::vector<double>> intensities;
  for (const Record& r : records) intensities.push_back(NormalisedIntensity(r, normaliser));
  const double noise = StepNoise(intensities);
  HopModes modes;
  if (!(noise > 0.0)) return modes;

  double smallest = INFINITY;
  for (const auto& i : intensities) {
    for (std::size_t t = 2; t + 1 < i.size(); ++t) {
      const double d = i[t] - i[t - 1];
      const double before = i[t - 1] - i[t - 2];
      const double next = i[t + 1] - i[t];
      if (std::fabs(d) >= options.noise_multiple * noise &&
          std::fabs(before) < options.settle_ratio * std::fabs(d) &&
          std::fabs(next) < options.settle_ratio * std::fabs(d)) {
        smallest = std::min(smallest, std::fabs(d));
      }
    }
  }
  if (!std::isfinite(smallest)) return modes;
  modes.rule = {0.5 * smallest, options.settle_ratio};
  modes.tolerance = 0.25 * smallest;

  int hops = 0;
  std::vector<double> states = VisitedStates(intensities, modes.rule, hops);
  if (hops_found != nullptr) *hops_found = hops;
  std::sort(states.begin(), states.end());
  std::size_t first = 0;
  for (std::size_t k = 1; k <= states.size(); ++k) {
    if (k < states.size() && states[k] - states[k - 1] <= modes.tolerance) continue;
    double sum = 0.0;
    for (std::size_t j = first; j < k; ++j) sum += states[j];
    const double level = sum / static_cast<double>(k - first);
    if (std::fabs(level) > modes.tolerance) modes.levels.push_back(level);
    first = k;
  }
  return modes;
}

}  // namespace gyrocomp
