#include "sim/simulator.h"

#include <cmath>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/base/serial.h"
#include "sim/flicker.h"
#include "sim/gyro_physics.h"
#include "sim/monitor_faults.h"
#include "sim/rng.h"
#include "sim/schedule.h"

namespace gyrocomp::sim {
namespace {

constexpr std::size_t kMinSamples = 32;
constexpr std::size_t kMaxSamples = 10'000'000;
constexpr int kMaxEvents = 20;
constexpr std::size_t kMinGlitchGap = 20;

constexpr double kTemperatureNoiseK = 0.002;
constexpr double kTemperatureResolutionK = 0.001;
constexpr double kCurrentNoiseMa = 0.0002;
constexpr double kCurrentResolutionMa = 0.0001;

// Independent random streams of one record. Keeping them apart means, e.g.,
// that noise_scale = 0 leaves event times and air temperature unchanged.
enum Stream : std::uint64_t {
  kEvents = 1,
  kAmbient,
  kWhite,
  kWalk,
  kRead,
  kSensors,
  kGlitches,
  // Hard profile only; the easy streams above are drawn as without them.
  kHardRecord,
  kFlicker,
  kMonitorFaults,
  kGaps,
};

constexpr std::uint64_t kNoiseDomain = 0x6e6f697365736565ULL;

Rng StreamRng(std::uint64_t base, Stream stream) {
  return Rng(Mix64(base + 0x9e3779b97f4a7c15ULL * stream));
}

double Quantise(double value, double quantum) {
  return quantum > 0.0 ? std::round(value / quantum) * quantum : value;
}

bool InRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// Checks the options and resolves the record length and event count.
absl::Status ResolveOptions(Scenario scenario, const SimOptions& o, Rng& events,
                            std::size_t* num_samples, int* event_count) {
  if (!InRange(o.sample_period_s, 0.01, 10.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("sample_period_s is ", o.sample_period_s, "; expected [0.01, 10]"));
  }
  const double duration_s = o.duration_s.value_or(ScenarioDefaultDurationS(scenario));
  if (!std::isfinite(duration_s) || duration_s <= 0.0) {
    return absl::InvalidArgumentError(absl::StrCat("duration_s is ", duration_s, "; expected > 0"));
  }
  const double samples = std::floor(duration_s / o.sample_period_s + 1e-9);
  if (samples < kMinSamples || samples > kMaxSamples) {
    return absl::InvalidArgumentError(absl::StrCat(
        "duration_s ", duration_s, " at sample_period_s ", o.sample_period_s, " gives ", samples,
        " samples; expected [", kMinSamples, ", ", kMaxSamples, "]"));
  }
  if (!InRange(o.glitch_rate_per_sample, 0.0, 0.01)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "glitch_rate_per_sample is ", o.glitch_rate_per_sample, "; expected [0, 0.01]"));
  }
  if (!InRange(o.noise_scale, 0.0, 100.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("noise_scale is ", o.noise_scale, "; expected [0, 100]"));
  }
  if (!InRange(o.bias_resolution_hz, 0.0, 0.1)) {
    return absl::InvalidArgumentError(
        absl::StrCat("bias_resolution_hz is ", o.bias_resolution_hz, "; expected [0, 0.1]"));
  }
  if (o.startup_ambient_c.has_value()) {
    const auto [lo, hi] = *o.startup_ambient_c;
    if (o.profile != SimProfile::kHard || scenario != Scenario::kStartup) {
      return absl::InvalidArgumentError(
          "startup_ambient_c is set but the record is not a hard-profile start-up");
    }
    if (!InRange(lo, -40.0, 70.0) || !InRange(hi, -40.0, 70.0) || lo > hi) {
      return absl::InvalidArgumentError(absl::StrCat("startup_ambient_c is [", lo, ", ", hi,
                                                     "]; expected lo <= hi within [-40, 70]"));
    }
  }
  if (o.mode_hops.has_value() && scenario != Scenario::kModeHop) {
    return absl::InvalidArgumentError(
        absl::StrCat("mode_hops is set but the scenario is ", std::string(ScenarioName(scenario))));
  }
  if (o.current_steps.has_value() && scenario != Scenario::kCurrentStep) {
    return absl::InvalidArgumentError(absl::StrCat("current_steps is set but the scenario is ",
                                                   std::string(ScenarioName(scenario))));
  }

  int count = 0;
  const char* what = "";
  if (scenario == Scenario::kModeHop) {
    // Drawn even when set so that the rest of the event stream does not
    // depend on whether the default was taken.
    const int drawn = 3 + static_cast<int>(events.Index(3));
    count = o.mode_hops.value_or(drawn);
    what = "mode_hops";
  } else if (scenario == Scenario::kCurrentStep) {
    const int drawn = 4 + static_cast<int>(events.Index(3));
    count = o.current_steps.value_or(drawn);
    what = "current_steps";
  }
  if (count < 0 || count > kMaxEvents) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, " is ", count, "; expected [0, ", kMaxEvents, "]"));
  }
  const double record_s = samples * o.sample_period_s;
  const double needed_s = (2.0 + count) * kEventMarginS;
  if (count > 0 && record_s < needed_s) {
    return absl::InvalidArgumentError(absl::StrCat(what, " = ", count,
                                                   " needs a record of at least ", needed_s,
                                                   " s; this one is ", record_s, " s"));
  }
  *num_samples = static_cast<std::size_t>(samples);
  *event_count = count;
  return absl::OkStatus();
}

// Adds isolated spikes to bias_hz and intensity_v and lists where.
void AddGlitches(const GyroParams& params, double rate, Rng& rng, Record& record,
                 GroundTruth& truth) {
  const std::size_t n = record.size();
  std::size_t last = 0;
  bool any = false;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    // Draw for every sample so the stream does not depend on earlier hits.
    const double start = rng.Uniform();
    const double channel = rng.Uniform();
    const double bias_amp_hz = rng.Sign() * rng.Uniform(0.15, 0.6);
    const double intensity_amp_rel = rng.Sign() * rng.Uniform(0.003, 0.02);
    if (start >= rate || (any && i - last < kMinGlitchGap)) continue;
    any = true;
    last = i;
    const bool hits_bias = channel < 0.45 || channel >= 0.75;
    const bool hits_intensity = channel >= 0.45;
    if (hits_bias) {
      record.bias_hz[i] += bias_amp_hz;
      truth.bias_glitch_indices.push_back(i);
    }
    if (hits_intensity) {
      record.intensity_v[i] += intensity_amp_rel * params.intensity_nominal_v;
      truth.intensity_glitch_indices.push_back(i);
    }
  }
}

}  // namespace

absl::StatusOr<SimulatedRecord> Simulate(const std::string& serial, Scenario scenario,
                                         std::uint64_t seed, const SimOptions& options) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  return SimulateGyro(ParamsForSerial(serial, options.profile), scenario, seed, options);
}

absl::StatusOr<SimulatedRecord> SimulateGyro(const GyroParams& params, Scenario scenario,
                                             std::uint64_t seed, const SimOptions& options) {
  if (absl::Status s = ValidateSerial(params.serial); !s.ok()) return s;
  const std::uint64_t base = Mix64(Fnv1a64(params.serial) ^ Mix64(seed) ^
                                   Mix64(kNoiseDomain + static_cast<std::uint64_t>(scenario)));
  Rng events = StreamRng(base, kEvents);
  std::size_t n = 0;
  int event_count = 0;
  if (absl::Status s = ResolveOptions(scenario, options, events, &n, &event_count); !s.ok()) {
    return s;
  }
  const double dt = options.sample_period_s;
  Rng ambient = StreamRng(base, kAmbient);
  const bool hard = options.profile == SimProfile::kHard;
  Rng hard_record = StreamRng(base, kHardRecord);
  HardSchedule hard_schedule{&hard_record};
  if (options.startup_ambient_c.has_value()) {
    hard_schedule.startup_ambient_lo_c = options.startup_ambient_c->first;
    hard_schedule.startup_ambient_hi_c = options.startup_ambient_c->second;
  }
  const Schedule schedule = BuildSchedule(params, scenario, n, dt, event_count, events, ambient,
                                          hard ? &hard_schedule : nullptr);

  const GyroPhysics physics(params);
  const double start_s = ScenarioStartS(scenario);
  PhysicsState state = scenario == Scenario::kStartup
                           ? physics.ColdStart(schedule.ambient_c[0])
                           : physics.WarmSteadyState(schedule.ambient_c[0], start_s);

  SimulatedRecord out;
  Record& rec = out.record;
  GroundTruth& truth = out.truth;
  rec.name =
      absl::StrCat("sim ", params.serial, " ", std::string(ScenarioName(scenario)), " seed ", seed);
  for (auto* v :
       {&rec.t_s, &rec.bias_hz, &rec.intensity_v, &rec.temperature_c, &rec.current_ma,
        &truth.drift_hz, &truth.random_walk_hz, &truth.white_noise_hz, &truth.intensity_true_v,
        &truth.block_temperature_c, &truth.flicker_hz, &truth.block_rate_k_per_min}) {
    v->resize(n);
  }
  truth.hop_scale = schedule.hop_scale.empty() ? std::vector<double>(n, 1.0) : schedule.hop_scale;
  truth.mode = schedule.mode;
  truth.event_indices = schedule.event_indices;

  Rng white = StreamRng(base, kWhite);
  Rng walk = StreamRng(base, kWalk);
  Rng read = StreamRng(base, kRead);
  Rng sensors = StreamRng(base, kSensors);
  const double scale = options.noise_scale;
  // A white frequency noise averaged over dt has std σ_w / sqrt(dt).
  const double white_std_hz = scale * params.white_noise_hz / std::sqrt(dt);
  const double walk_step_hz = scale * params.random_walk_hz_per_sqrt_s * std::sqrt(dt);
  const double read_std_v = scale * params.intensity_read_noise_v / std::sqrt(dt);
  double walk_hz = 0.0;

  // Hard profile: the record's monitor gain drift (sign and size differ
  // between records), the flicker wander, and which samples a hop splits.
  double gain_drift_per_h = params.monitor_gain_drift_per_h;
  if (hard) gain_drift_per_h += hard_record.Sign() * hard_record.Uniform(0.0005, 0.002);
  truth.monitor_gain_drift_per_h = gain_drift_per_h;
  Rng flicker_rng = StreamRng(base, kFlicker);
  FlickerNoise flicker(scale * params.flicker_pole_std_hz, dt, flicker_rng);
  std::size_t next_split = 0;  // into schedule.event_old_fraction

  for (std::size_t i = 0; i < n; ++i) {
    const PhysicsInputs inputs{schedule.current_ma[i], schedule.ambient_c[i], schedule.mode[i],
                               truth.hop_scale[i]};
    Observables o = physics.Observe(state, inputs);
    if (next_split < schedule.event_old_fraction.size() &&
        schedule.event_indices[next_split] == i) {
      // The counter and the monitor integrate over the gate: the fraction f
      // before the hop reads the old mode.
      const double f = schedule.event_old_fraction[next_split++];
      const PhysicsInputs before{inputs.current_ma, inputs.ambient_c, schedule.mode[i - 1],
                                 truth.hop_scale[i - 1]};
      const Observables old = physics.Observe(state, before);
      o.intensity_v = f * old.intensity_v + (1.0 - f) * o.intensity_v;
      o.drift_hz = f * old.drift_hz + (1.0 - f) * o.drift_hz;
    }
    rec.t_s[i] = start_s + static_cast<double>(i) * dt;
    truth.drift_hz[i] = o.drift_hz;
    truth.random_walk_hz[i] = walk_hz;
    truth.white_noise_hz[i] = white_std_hz * white.Normal();
    truth.intensity_true_v[i] = o.intensity_v;
    truth.block_temperature_c[i] = state.block_c;
    truth.block_rate_k_per_min[i] = o.block_rate_k_per_min;

    if (hard) {
      truth.flicker_hz[i] = flicker.Next(flicker_rng);
      rec.bias_hz[i] = truth.drift_hz[i] + truth.random_walk_hz[i] + truth.flicker_hz[i] +
                       truth.white_noise_hz[i];
    } else {
      rec.bias_hz[i] = truth.drift_hz[i] + truth.random_walk_hz[i] + truth.white_noise_hz[i];
    }
    const double monitor_gain = 1.0 + gain_drift_per_h * static_cast<double>(i) * dt / 3600.0;
    if (hard) {
      // The photodiode sits on the block: its gain follows the block's
      // temperature against the warm reference.
      const double tempco =
          1.0 + params.monitor_tempco_per_k * (state.block_c - physics.block_reference_c());
      rec.intensity_v[i] = o.intensity_v * monitor_gain * tempco + read_std_v * read.Normal();
    } else {
      rec.intensity_v[i] = o.intensity_v * monitor_gain + read_std_v * read.Normal();
    }
    rec.temperature_c[i] = Quantise(state.block_c + scale * kTemperatureNoiseK * sensors.Normal(),
                                    kTemperatureResolutionK);
    rec.current_ma[i] = Quantise(
        schedule.current_ma[i] + scale * kCurrentNoiseMa * sensors.Normal(), kCurrentResolutionMa);

    walk_hz += walk_step_hz * walk.Normal();
    physics.Advance(inputs, dt, state);
  }

  Rng glitches = StreamRng(base, kGlitches);
  AddGlitches(params, options.glitch_rate_per_sample, glitches, rec, truth);
  if (hard) {
    Rng faults = StreamRng(base, kMonitorFaults);
    AddMonitorFaults(params, faults, rec, truth);
  }
  for (double& b : rec.bias_hz) b = Quantise(b, options.bias_resolution_hz);
  if (hard) {
    Rng gaps = StreamRng(base, kGaps);
    AddGaps(dt, gaps, rec, truth);
  }
  return out;
}

}  // namespace gyrocomp::sim
