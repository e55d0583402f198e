#ifndef GYROCOMP_SIM_SCENARIO_H_
#define GYROCOMP_SIM_SCENARIO_H_

#include <string_view>

#include "absl/status/statusor.h"

namespace gyrocomp::sim {

// The three bench events of the method (docs/SIMULATOR.md):
//   kStartup      ignition of a cold gyro; record starts at ignition (t_s = 0)
//   kModeHop      warm gyro (record starts 1 h after ignition) with forced
//                 longitudinal-mode hops
//   kCurrentStep  warm gyro, discharge current stepped up and down (arm
//                 difference held constant): the stand-in for a temperature
//                 shock
enum class Scenario { kStartup, kModeHop, kCurrentStep };

// "startup", "modehop", "current" (exact, lower case). INVALID_ARGUMENT
// naming the accepted spellings otherwise.
absl::StatusOr<Scenario> ParseScenario(std::string_view name);

// The spelling ParseScenario accepts.
std::string_view ScenarioName(Scenario scenario);

// Seconds since ignition of the first sample: 0 for kStartup, 3600 for the
// warm scenarios.
double ScenarioStartS(Scenario scenario);

// Default record length: 600 s for kStartup (the paper's "first ~10 min"),
// 3600 s for kModeHop and kCurrentStep (room for several events each).
double ScenarioDefaultDurationS(Scenario scenario);

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_SCENARIO_H_
