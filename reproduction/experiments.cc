#include "reproduction/experiments.h"

#include "absl/strings/str_cat.h"

namespace gyrocomp {
namespace {

constexpr std::pair<double, double> kTrainingStartupC = {5.0, 35.0};
constexpr std::pair<double, double> kColdTestC = {-20.0, 5.0};
constexpr std::pair<double, double> kHotTestC = {35.0, 50.0};

}  // namespace

std::vector<Experiment> Experiments(sim::SimProfile profile) {
  std::vector<Experiment> out = {{"startup", sim::Scenario::kStartup, 0},
                                 {"modehop", sim::Scenario::kModeHop, 0},
                                 {"current", sim::Scenario::kCurrentStep, 0}};
  if (profile == sim::SimProfile::kHard) {
    out.push_back({"startup-disjoint", sim::Scenario::kStartup, 1});
  }
  return out;
}

int TrainingSets(sim::SimProfile profile) { return profile == sim::SimProfile::kHard ? 2 : 1; }

sim::SimOptions TrainingOptions(sim::SimProfile profile, sim::Scenario scenario, int training_set) {
  sim::SimOptions o;
  o.profile = profile;
  if (training_set == 1 && scenario == sim::Scenario::kStartup) {
    o.startup_ambient_c = kTrainingStartupC;
  }
  return o;
}

sim::SimOptions TestOptions(sim::SimProfile profile, const Experiment& experiment, int k) {
  sim::SimOptions o;
  o.profile = profile;
  if (experiment.training_set == 1 && experiment.scenario == sim::Scenario::kStartup) {
    o.startup_ambient_c = k % 2 == 0 ? kColdTestC : kHotTestC;
  }
  return o;
}

std::vector<std::string> HardSerials(int count) {
  std::vector<std::string> out;
  for (int k = 1; k <= count; ++k) out.push_back(absl::StrCat("DILAG-", 2000 + k));
  return out;
}

}  // namespace gyrocomp
