#ifndef GYROCOMP_SIM_SCHEDULE_H_
#define GYROCOMP_SIM_SCHEDULE_H_

#include <cstddef>
#include <vector>

#include "sim/gyro_params.h"
#include "sim/profile.h"
#include "sim/rng.h"
#include "sim/scenario.h"

namespace gyrocomp::sim {

// Events keep this far from the record ends and from each other (seconds), so
// every hop or current step has settled context on both sides.
inline constexpr double kEventMarginS = 120.0;

// What the bench does to the gyro, one entry per sample interval
// [t_n, t_n + dt): commanded current, chamber air temperature, locked mode.
struct Schedule {
  std::vector<double> current_ma;
  std::vector<double> ambient_c;
  std::vector<int> mode;
  // First sample index at which each hop / current step is in effect.
  std::vector<std::size_t> event_indices;
  // Hard profile only (empty otherwise). Per sample, the visit's detuning
  // scale (PhysicsInputs::hop_scale). Per hop, the fraction of the gate of
  // its first sample, (t_n - dt, t_n], still spent in the old mode: the hop
  // happens between samples and that sample reads a mix of both modes.
  std::vector<double> hop_scale;
  std::vector<double> event_old_fraction;
};

// What the hard profile changes in a schedule; see BuildSchedule.
struct HardSchedule {
  Rng* rng = nullptr;                   // the hard-only draws
  double startup_ambient_lo_c = -20.0;  // start-up chamber temperature range
  double startup_ambient_hi_c = 50.0;
};

// Event times for `count` events in a record of duration_s: the span
// [kEventMarginS, duration_s - kEventMarginS] is cut into `count` equal slots
// and each event falls uniformly in the middle half of its slot, so events
// are at least half a slot apart. Returned in seconds from the record start,
// increasing. REQUIRES: duration_s >= 2 kEventMarginS + count kEventMarginS.
std::vector<double> SpreadEventTimes(int count, double duration_s, Rng& rng);

// Builds the schedule of one record.
//   ambient: 22 + U(-0.3, 0.3) deg C (a temperature-controlled lab) plus an
//     Ornstein-Uhlenbeck wander (τ 1200 s, stationary std U(0.1, 0.4) K);
//     kModeHop adds the chamber excursion that forces the hops,
//     A sin(2π t/P + φ), A U(0.8, 1.2) K, P U(2400, 4800) s.
//   kModeHop: `event_count` hops of one free spectral range each: from mode 0
//     to neighbour 1 or 2 (equally likely), from a neighbour back to mode 0.
//     The record starts in mode 0.
//   kCurrentStep: `event_count` steps of the total current; each new level is
//     nominal ± U(0.1, 0.25) mA, redrawn until it is at least 0.1 mA from
//     the previous level (the record starts at nominal). The arm difference
//     is held constant, so only the total is modelled.
// `events` draws event times and levels, `ambient` the air temperature.
//
// With `hard` (the hard profile; its draws come from hard->rng, the easy
// streams are drawn exactly as without):
//   kStartup: the chamber holds U(startup_ambient_lo_c, hi) instead of 22 °C;
//   kModeHop: the record starts in mode 0 or, with probability 1/2, in
//     neighbour 1 or 2 (the control hopped before the record began); from a
//     neighbour a hop goes back to mode 0 (probability 0.8) or two free
//     spectral ranges to the other neighbour; every visit to a neighbour has
//     its own detuning scale 1 + U(-hop_size_spread, hop_size_spread); the
//     hop happens at the drawn time, not at a sample (event_old_fraction).
Schedule BuildSchedule(const GyroParams& params, Scenario scenario, std::size_t num_samples,
                       double sample_period_s, int event_count, Rng& events, Rng& ambient,
                       const HardSchedule* hard = nullptr);

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_SCHEDULE_H_
