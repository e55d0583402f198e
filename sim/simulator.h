#ifndef GYROCOMP_SIM_SIMULATOR_H_
#define GYROCOMP_SIM_SIMULATOR_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "sim/gyro_params.h"
#include "sim/profile.h"
#include "sim/scenario.h"

namespace gyrocomp::sim {

// Bench simulator for four-frequency (differential) laser gyros: one call is
// one bench run of one gyro in one scenario. The model and the reasons for
// its numbers are in docs/SIMULATOR.md; the equations are in gyro_params.h,
// gyro_physics.h and schedule.h.
//
// Measured channels (per sample n, period dt):
//   bias_hz[n]      = Q(drift[n] + walk[n] + white[n] + bias glitch)
//   intensity_v[n]  = I[n] + read noise + intensity glitch
//   temperature_c   = block temperature + 0.002 K noise, 0.001 K resolution
//   current_ma      = commanded total current + 0.0002 mA noise, 0.0001 mA
// Q rounds to bias_resolution_hz. white ~ N(0, (σ_w / sqrt(dt))²) (a white
// frequency noise, so its average over 1 s has std σ_w); walk is a random
// walk with increments N(0, q² dt) starting at 0; read noise is
// N(0, σ_I² / dt). All of them scale with noise_scale.
//
// Glitches: isolated single-sample spikes; each sample 1 <= n <= N-2 starts
// one with probability glitch_rate_per_sample, at most one per 20 samples.
// A glitch hits the bias only (45 %), the intensity only (30 %) or both,
// with amplitudes ±U(0.15, 0.6) Hz and ±U(0.3 %, 2 %) of I0.
//
// The hard profile (SimOptions::profile, docs/SIMULATOR.md) adds
//   bias_hz[n]     += flicker[n]                       (sim/flicker.h)
//   intensity_v[n]  = I[n] (1 + γ t_h)(1 + α_T (T_block - T_ref)) + read
//                     noise, then glitch bursts, stuck runs (monitor_faults.h)
// with γ the record's monitor gain drift ±U(0.05, 0.2) %/h and α_T the
// gyro's monitor temperature coefficient; a hop's first sample reads the mix
// of both modes over its gate; and gaps remove samples (t_s then jumps).

struct SimOptions {
  // Record length in seconds; empty means ScenarioDefaultDurationS().
  // The record has floor(duration_s / sample_period_s) samples.
  std::optional<double> duration_s;
  // Sample period, seconds, in [0.01, 10]. 1 s matches the paper's bench.
  double sample_period_s = 1.0;
  // kModeHop only: number of hops; empty draws 3, 4 or 5 from the seed.
  std::optional<int> mode_hops;
  // kCurrentStep only: number of current steps; empty draws 4, 5 or 6.
  std::optional<int> current_steps;
  // Probability that a sample starts a glitch, [0, 0.01]. 1/2000 by default.
  double glitch_rate_per_sample = 5e-4;
  // Multiplies every random noise (white, walk, read, sensors); 0 gives the
  // noise-free record, [0, 100].
  double noise_scale = 1.0;
  // Bias quantum in Hz (the paper's bench resolved 0.0001 Hz); 0 disables
  // quantisation. [0, 0.1].
  double bias_resolution_hz = 1e-4;
  // Which bench (sim/profile.h). Simulate() draws the gyro with
  // ParamsForSerial(serial, profile).
  SimProfile profile = SimProfile::kEasy;
  // kHard kStartup only: the chamber temperature range the start-up's
  // ambient is drawn from, deg C, within [-40, 70]; empty means [-20, 50].
  std::optional<std::pair<double, double>> startup_ambient_c;
};

// The parts the measured bias is made of, and what happened when.
// For every sample n that is not a bias glitch,
//   |record.bias_hz[n] - (drift_hz[n] + random_walk_hz[n] + flicker_hz[n] +
//                         white_noise_hz[n])| <= bias_resolution_hz / 2.
struct GroundTruth {
  // Deterministic response of the bias to the gyro's physical state
  // (intensity, mode, block temperature and heating rate), including the
  // constant null bias: what compensation aims to remove. A model that only
  // sees [I, ΔI, Δ²I] can recover most of it, not all (the thermal terms
  // depend on history the intensity reflects only partly).
  std::vector<double> drift_hz;
  std::vector<double> random_walk_hz;       // bias random walk, unexplained
  std::vector<double> white_noise_hz;       // white bias noise
  std::vector<double> intensity_true_v;     // intensity before read noise/glitch
  std::vector<double> block_temperature_c;  // true block temperature
  std::vector<int> mode;                    // locked longitudinal mode
  // First sample of each mode hop (kModeHop) or current step (kCurrentStep);
  // empty for kStartup.
  std::vector<std::size_t> event_indices;
  std::vector<std::size_t> bias_glitch_indices;       // increasing
  std::vector<std::size_t> intensity_glitch_indices;  // increasing
  // Hard profile (zeros, ones or empty in the easy profile):
  std::vector<double> flicker_hz;                    // flicker bias wander
  std::vector<double> block_rate_k_per_min;          // true heating rate of the block
  std::vector<double> hop_scale;                     // PhysicsInputs::hop_scale per sample
  std::vector<std::size_t> intensity_stuck_indices;  // increasing
  double monitor_gain_drift_per_h = 0.0;             // this record's γ (plus the params')
  std::size_t gaps = 0;                              // acquisition gaps
  std::size_t missing_samples = 0;                   // samples they removed
};

struct SimulatedRecord {
  Record record;  // t_s, bias_hz, intensity_v, temperature_c, current_ma
  GroundTruth truth;
};

// Simulates gyro `serial` (ParamsForSerial) in `scenario`. `seed` selects the
// realisation: the record-specific draws (event times, air temperature, all
// noise) come from (serial, scenario, seed); the gyro itself only from the
// serial. Deterministic: equal arguments give bit-identical results.
// t_s[n] = ScenarioStartS(scenario) + n * sample_period_s.
//
// INVALID_ARGUMENT for: a serial the registry would refuse (ValidateSerial,
// core/base/serial.h); a duration or option outside its documented range; a
// record of fewer than 32 or more than 10,000,000 samples; mode_hops set for a
// scenario other than kModeHop or current_steps set for one other than
// kCurrentStep; an event count outside [0, 20] or too many events for the
// duration (each needs 120 s, plus 240 s margin).
absl::StatusOr<SimulatedRecord> Simulate(const std::string& serial, Scenario scenario,
                                         std::uint64_t seed, const SimOptions& options = {});

// As above with explicit gyro parameters (e.g. ParamsForSerial() output with
// a field changed); params.serial names the record and seeds the noise.
// Parameters are trusted (REQUIRES: positive time constants, I0, voltage and
// nominal current).
absl::StatusOr<SimulatedRecord> SimulateGyro(const GyroParams& params, Scenario scenario,
                                             std::uint64_t seed, const SimOptions& options = {});

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_SIMULATOR_H_
