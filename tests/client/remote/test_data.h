#ifndef GYROCOMP_TESTS_CLIENT_REMOTE_TEST_DATA_H_
#define GYROCOMP_TESTS_CLIENT_REMOTE_TEST_DATA_H_

// Simulated bench records for the client's end-to-end tests.

#include <cstdint>
#include <string>
#include <vector>

#include "core/data/record.h"
#include "sim/simulator.h"

namespace gyrocomp::testing {

// `count` start-up records of gyro `serial` (seeds 1..count), 600 s at 1 s.
inline std::vector<Record> StartupRecords(const std::string& serial, int count,
                                          std::uint64_t first_seed = 1) {
  std::vector<Record> records;
  for (int k = 0; k < count; ++k) {
    auto sim =
        sim::Simulate(serial, sim::Scenario::kStartup, first_seed + static_cast<std::uint64_t>(k));
    if (!sim.ok()) return {};
    sim->record.name =
        serial + "-startup-" + std::to_string(first_seed + static_cast<std::uint64_t>(k));
    records.push_back(std::move(sim->record));
  }
  return records;
}

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_CLIENT_REMOTE_TEST_DATA_H_
