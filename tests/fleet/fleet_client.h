#ifndef GYROCOMP_TESTS_FLEET_FLEET_CLIENT_H_
#define GYROCOMP_TESTS_FLEET_FLEET_CLIENT_H_

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "client/client.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {

// A client of the fleet's replicas at `addresses` (round-robin over them
// when asked, else the first that answers), with a connect timeout long
// enough for replicas that have just started; batch_samples 0 keeps the
// client's default. Records a test failure and returns null when the
// client cannot be made.
inline std::unique_ptr<Client> FleetClient(std::vector<std::string> addresses,
                                           bool round_robin = false, int batch_samples = 0) {
  ClientOptions options;
  options.addresses = std::move(addresses);
  options.round_robin = round_robin;
  options.connect_timeout = absl::Seconds(20);
  if (batch_samples > 0) options.batch_samples = batch_samples;
  absl::StatusOr<std::unique_ptr<Client>> client = Client::Create(options);
  EXPECT_THAT(client, IsOk());
  return client.ok() ? *std::move(client) : nullptr;
}

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_FLEET_FLEET_CLIENT_H_
