#include "sim/scenario.h"

#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp::sim {

absl::StatusOr<Scenario> ParseScenario(std::string_view name) {
  if (name == "startup") return Scenario::kStartup;
  if (name == "modehop") return Scenario::kModeHop;
  if (name == "current") return Scenario::kCurrentStep;
  return absl::InvalidArgumentError(absl::StrCat("unknown scenario '", std::string(name),
                                                 "': expected one of startup, modehop, current"));
}

std::string_view ScenarioName(Scenario scenario) {
  switch (scenario) {
    case Scenario::kStartup:
      return "startup";
    case Scenario::kModeHop:
      return "modehop";
    case Scenario::kCurrentStep:
      return "current";
  }
  return "unknown";
}

double ScenarioStartS(Scenario scenario) { return scenario == Scenario::kStartup ? 0.0 : 3600.0; }

double ScenarioDefaultDurationS(Scenario scenario) {
  return scenario == Scenario::kStartup ? 600.0 : 3600.0;
}

}  // namespace gyrocomp::sim
