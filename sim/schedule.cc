#include "sim/schedule.h"

#include <cmath>
#include <numbers>

#include "sim/gyro_physics.h"

namespace gyrocomp::sim {
namespace {

constexpr double kAmbientTauS = 1200.0;

std::size_t IndexForTime(double t_s, double sample_period_s, std::size_t num_samples) {
  const auto index = static_cast<std::size_t>(std::ceil(t_s / sample_period_s));
  return index < num_samples ? index : num_samples - 1;
}

// The hard profile's mode sequence (BuildSchedule's header).
void HardModeHops(const GyroParams& params, std::size_t num_samples, double sample_period_s,
                  const std::vector<double>& times, Rng& events, Rng& hard, Schedule& s) {
  s.hop_scale.assign(num_samples, 1.0);
  const auto visit_scale = [&](int mode) {
    return mode == 0 ? 1.0 : 1.0 + hard.Uniform(-params.hop_size_spread, params.hop_size_spread);
  };
  int mode = hard.Uniform() < 0.5 ? 0 : 1 + static_cast<int>(hard.Index(2));
  double scale = visit_scale(mode);
  std::size_t next = 0;
  for (std::size_t n = 0; n < num_samples; ++n) {
    if (next < s.event_indices.size() && n == s.event_indices[next]) {
      if (mode == 0) {
        mode = 1 + static_cast<int>(events.Index(2));
      } else {
        mode = hard.Uniform() < 0.8 ? 0 : 3 - mode;
      }
      scale = visit_scale(mode);
      // The gate of sample n is (t_n - dt, t_n]; the hop at t_h is in it.
      const double gate_start_s = (static_cast<double>(n) - 1.0) * sample_period_s;
      const double f = (times[next] - gate_start_s) / sample_period_s;
      s.event_old_fraction.push_back(f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f));
      ++next;
    }
    s.mode[n] = mode;
    s.hop_scale[n] = scale;
  }
}

}  // namespace

std::vector<double> SpreadEventTimes(int count, double duration_s, Rng& rng) {
  std::vector<double> times;
  if (count <= 0) return times;
  const double span_s = duration_s - 2.0 * kEventMarginS;
  const double slot_s = span_s / count;
  times.reserve(count);
  for (int k = 0; k < count; ++k) {
    times.push_back(kEventMarginS + slot_s * (k + rng.Uniform(0.25, 0.75)));
  }
  return times;
}

Schedule BuildSchedule(const GyroParams& params, Scenario scenario, std::size_t num_samples,
                       double sample_period_s, int event_count, Rng& events, Rng& ambient,
                       const HardSchedule* hard) {
  Schedule s;
  s.current_ma.assign(num_samples, params.current_nominal_ma);
  s.mode.assign(num_samples, 0);
  s.ambient_c.assign(num_samples, 0.0);

  // Air temperature: mean + OU wander (+ forcing excursion for mode hops).
  // OU exact step: w' = a w + σ sqrt(1 - a²) ξ with a = e^{-dt/τ}.
  double mean_c = kReferenceAmbientC + ambient.Uniform(-0.3, 0.3);
  if (hard != nullptr && scenario == Scenario::kStartup) {
    mean_c = hard->rng->Uniform(hard->startup_ambient_lo_c, hard->startup_ambient_hi_c);
  }
  const double wander_std_k = ambient.Uniform(0.1, 0.4);
  const double a = std::exp(-sample_period_s / kAmbientTauS);
  const double innovation_k = wander_std_k * std::sqrt(1.0 - a * a);
  double excursion_k = 0.0, period_s = 1.0, phase = 0.0;
  if (scenario == Scenario::kModeHop) {
    excursion_k = ambient.Uniform(0.8, 1.2);
    period_s = ambient.Uniform(2400.0, 4800.0);
    phase = ambient.Uniform(0.0, 2.0 * std::numbers::pi);
  }
  double wander_k = wander_std_k * ambient.Normal();
  for (std::size_t n = 0; n < num_samples; ++n) {
    const double t_s = static_cast<double>(n) * sample_period_s;
    s.ambient_c[n] =
        mean_c + wander_k + excursion_k * std::sin(2.0 * std::numbers::pi * t_s / period_s + phase);
    wander_k = a * wander_k + innovation_k * ambient.Normal();
  }

  const double duration_s = static_cast<double>(num_samples) * sample_period_s;
  const std::vector<double> times = SpreadEventTimes(event_count, duration_s, events);
  for (const double t_s : times) {
    s.event_indices.push_back(IndexForTime(t_s, sample_period_s, num_samples));
  }

  if (scenario == Scenario::kModeHop && hard != nullptr) {
    HardModeHops(params, num_samples, sample_period_s, times, events, *hard->rng, s);
  } else if (scenario == Scenario::kModeHop) {
    int mode = 0;
    std::size_t next = 0;
    for (std::size_t n = 0; n < num_samples; ++n) {
      if (next < s.event_indices.size() && n == s.event_indices[next]) {
        // A hop moves one free spectral range: from mode 0 to either
        // neighbour, from a neighbour back to mode 0.
        mode = mode == 0 ? 1 + static_cast<int>(events.Index(2)) : 0;
        ++next;
      }
      s.mode[n] = mode;
    }
  } else if (scenario == Scenario::kCurrentStep) {
    double offset_ma = 0.0;
    std::size_t next = 0;
    for (std::size_t n = 0; n < num_samples; ++n) {
      if (next < s.event_indices.size() && n == s.event_indices[next]) {
        // New offset ±U(0.1, 0.25) mA at least 0.1 mA from the last one
        // (rejection; the opposite sign always qualifies, so this ends).
        double candidate_ma = events.Sign() * events.Uniform(0.1, 0.25);
        while (std::fabs(candidate_ma - offset_ma) < 0.1) {
          candidate_ma = events.Sign() * events.Uniform(0.1, 0.25);
        }
        offset_ma = candidate_ma;
        ++next;
      }
      s.current_ma[n] = params.current_nominal_ma + offset_ma;
    }
  }
  return s;
}

}  // namespace gyrocomp::sim
