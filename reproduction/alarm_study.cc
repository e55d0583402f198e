#include "reproduction/alarm_study.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/base/status_macros.h"
#include "core/live/live_score.h"
#include "core/train/fit.h"
#include "core/train/recipe.h"
#include "sim/ageing.h"
#include "sim/simulator.h"

namespace gyrocomp {
namespace {

constexpr sim::Scenario kScenarios[] = {sim::Scenario::kStartup, sim::Scenario::kModeHop,
                                        sim::Scenario::kCurrentStep};

// What one stream did to its monitor.
struct StreamAlarms {
  int raised = 0;
  double first_s = -1.0;  // stream time of the first raise
  double first_gain = 0.0;
  double max_abs_gain = 0.0;  // over well-excited evaluations
};

// Streams `records` one after the other through the live path and one
// monitor; stream time counts samples at the model's period.
void StreamRecords(const Model& model, const std::vector<Record>& records,
                   const DriftMonitorOptions& options, StreamAlarms* out) {
  DriftMonitor monitor(model.sample_period_s, options);
  double stream_s = 0.0;
  for (const Record& record : records) {
    monitor.StartRecord();
    const LiveRun run = RunLive(model, record);
    for (std::size_t t = 0; t < record.size(); ++t) {
      stream_s += model.sample_period_s;
      const auto event = monitor.Add(record.t_s[t], run.compensation.compensated_bias_hz[t],
                                     run.compensation.predicted_drift_hz[t], run.flags[t]);
      const DriftEvidence& last = monitor.last();
      if (last.blocks > 0 && last.gain_se < 0.05) {
        out->max_abs_gain = std::max(out->max_abs_gain, std::fabs(last.gain));
      }
      if (event && event->raised) {
        if (out->raised++ == 0) {
          out->first_s = stream_s;
          out->first_gain = event->evidence.gain;
        }
      }
    }
  }
  if (out->raised == 0) out->first_gain = monitor.last().gain;
}

absl::StatusOr<Record> Simulated(const sim::GyroParams& params, sim::Scenario scenario,
                                 std::uint64_t seed, double hours, int events) {
  sim::SimOptions o;
  o.duration_s = hours * 3600.0;
  if (scenario == sim::Scenario::kModeHop && events > 0) o.mode_hops = events;
  if (scenario == sim::Scenario::kCurrentStep && events > 0) o.current_steps = events;
  GYRO_ASSIGN_OR_RETURN(sim::SimulatedRecord r, sim::SimulateGyro(params, scenario, seed, o));
  return std::move(r.record);
}

}  // namespace

absl::StatusOr<AlarmStudy> RunAlarmStudy(const AlarmStudyOptions& options,
                                         const std::function<void(const std::string&)>& on_status) {
  AlarmStudy study;
  GYRO_ASSIGN_OR_RETURN(const Recipe recipe, RecipeByName(DefaultRecipeName()));
  for (int g = 1; g <= options.gyros; ++g) {
    AlarmStudyGyro gyro;
    gyro.serial = absl::StrFormat("%s%04d", options.serial_prefix, g);
    const sim::GyroParams healthy = sim::ParamsForSerial(gyro.serial);
    std::vector<Record> train;
    for (sim::Scenario s : kScenarios) {
      for (std::uint64_t seed : {1, 2}) {
        GYRO_ASSIGN_OR_RETURN(sim::SimulatedRecord r, sim::SimulateGyro(healthy, s, seed));
        train.push_back(std::move(r.record));
      }
    }
    GYRO_ASSIGN_OR_RETURN(FitResult fit, Fit(gyro.serial, train, recipe));
    const Model& model = fit.model;

    const std::uint64_t seed = options.first_seed + static_cast<std::uint64_t>(g) * 10;
    std::vector<Record> day;
    const sim::Scenario day_plan[] = {sim::Scenario::kStartup, sim::Scenario::kModeHop,
                                      sim::Scenario::kCurrentStep, sim::Scenario::kModeHop};
    for (std::size_t k = 0; k < std::size(day_plan); ++k) {
      GYRO_ASSIGN_OR_RETURN(Record r,
                            Simulated(healthy, day_plan[k], seed + k, options.healthy_record_hours,
                                      options.healthy_events));
      gyro.healthy_hours += options.healthy_record_hours;
      day.push_back(std::move(r));
    }
    StreamAlarms day_alarms;
    StreamRecords(model, day, options.monitor, &day_alarms);
    gyro.healthy_alarms = day_alarms.raised;
    gyro.healthy_max_abs_gain = day_alarms.max_abs_gain;

    sim::Ageing ageing;
    ageing.coupling_change = options.coupling_change;
    ageing.monitor_gain_drift_per_h = options.monitor_gain_drift_per_h;
    const sim::GyroParams aged = sim::Aged(healthy, ageing);
    for (sim::Scenario s : kScenarios) {
      GYRO_ASSIGN_OR_RETURN(Record r, Simulated(aged, s, seed + 5, options.aged_record_hours, 0));
      StreamAlarms alarms;
      StreamRecords(model, {r}, options.monitor, &alarms);
      AgedStream stream{s, alarms.raised > 0 && alarms.first_s <= options.detect_within_s,
                        alarms.first_s, alarms.first_gain};
      study.aged_detected += stream.detected ? 1 : 0;
      ++study.aged_streams;
      study.aged_detected_by_scenario[static_cast<std::size_t>(s)] += stream.detected ? 1 : 0;
      gyro.aged.push_back(stream);
    }
    study.healthy_alarms += gyro.healthy_alarms;
    study.healthy_hours += gyro.healthy_hours;
    if (on_status) {
      std::string line =
          absl::StrFormat("%s healthy: %d alarms in %.0f h, max |gain| %.3f; aged:", gyro.serial,
                          gyro.healthy_alarms, gyro.healthy_hours, gyro.healthy_max_abs_gain);
      for (const AgedStream& a : gyro.aged) {
        absl::StrAppendFormat(&line, " %s %s (%.0f s, gain %.3f)", sim::ScenarioName(a.scenario),
                              a.detected ? "detected" : "missed", a.detection_s, a.gain);
      }
      on_status(line);
    }
    study.gyros.push_back(std::move(gyro));
  }
  return study;
}

}  // namespace gyrocomp
