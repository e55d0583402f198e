#ifndef GYROCOMP_TESTS_TESTUTIL_SCENARIO_RECORDS_H_
#define GYROCOMP_TESTS_TESTUTIL_SCENARIO_RECORDS_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/data/record.h"
#include "sim/simulator.h"

namespace gyrocomp::testing {

// One easy-bench record of each scenario (start-up, mode hop, current
// steps) of `serial` at `seed`, `duration_s` long, named after its
// scenario: a small training set that has every kind of event.
inline std::vector<Record> ScenarioRecords(const std::string& serial, std::uint64_t seed,
                                           double duration_s) {
  sim::SimOptions o;
  o.duration_s = duration_s;
  std::vector<Record> out;
  for (sim::Scenario s :
       {sim::Scenario::kStartup, sim::Scenario::kModeHop, sim::Scenario::kCurrentStep}) {
    sim::SimulatedRecord r = sim::Simulate(serial, s, seed, o).value();
    r.record.name = std::string(sim::ScenarioName(s));
    out.push_back(std::move(r.record));
  }
  return out;
}

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_SCENARIO_RECORDS_H_
