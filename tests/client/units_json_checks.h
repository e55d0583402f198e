#ifndef GYROCOMP_TESTS_CLIENT_UNITS_JSON_CHECKS_H_
#define GYROCOMP_TESTS_CLIENT_UNITS_JSON_CHECKS_H_

// Checks of the CLI's --units deg_per_h|both JSON (client/cli/noise_output.h)
// shared by the offline (`score`) and remote (`evaluate`, `train`) CLI tests.

#include <string>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::testing {

// Every deg/h figure of one score object is its Hz figure (which stays
// beside it) divided by the scale factor s, in the same double operations
// as core/metrics/units.h: exact, not approximately.
inline void ExpectDegreesPerHourExactly(const nlohmann::json& score, double s) {
  EXPECT_EQ(score["scale_factor_hz_per_deg_per_h"].get<double>(), s);
  for (const char* key : {"std_before", "std_after", "step_rmse"}) {
    EXPECT_EQ(score[std::string(key) + "_deg_per_h"].get<double>(),
              score[std::string(key) + "_hz"].get<double>() / s)
        << key;
  }
  for (const char* key : {"stability_10s_before", "stability_100s_after"}) {
    const nlohmann::json& hz = score[std::string(key) + "_hz"];
    if (hz.is_number()) {
      EXPECT_EQ(score[std::string(key) + "_deg_per_h"].get<double>(), hz.get<double>() / s) << key;
    }
  }
  for (const char* side : {"noise_before", "noise_after"}) {
    const nlohmann::json& n = score[side];
    EXPECT_EQ(n["angle_random_walk"]["value_deg_per_sqrt_h"].get<double>(),
              n["angle_random_walk"]["value_hz_sqrt_s"].get<double>() / (60.0 * s));
    EXPECT_EQ(n["bias_instability"]["value_deg_per_h"].get<double>(),
              n["bias_instability"]["value_hz"].get<double>() / s);
    EXPECT_EQ(n["rate_random_walk"]["value_deg_per_h_per_sqrt_h"].get<double>(),
              60.0 * n["rate_random_walk"]["value_hz_per_sqrt_s"].get<double>() / s);
    EXPECT_EQ(n["rate_ramp"]["value_deg_per_h_per_h"].get<double>(),
              3600.0 * n["rate_ramp"]["value_hz_per_s"].get<double>() / s);
  }
}

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_CLIENT_UNITS_JSON_CHECKS_H_
