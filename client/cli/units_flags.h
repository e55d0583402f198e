#ifndef GYROCOMP_CLIENT_CLI_UNITS_FLAGS_H_
#define GYROCOMP_CLIENT_CLI_UNITS_FLAGS_H_

#include <optional>
#include <string>

#include "CLI/CLI.hpp"
#include "absl/status/statusor.h"
#include "core/metrics/units.h"

namespace gyrocomp::cli {

// --units hz|deg_per_h|both and the scale factor overrides of the verbs that
// print scores (score, evaluate).
struct UnitsFlags {
  std::string units = "hz";       // default: Hz of beat frequency only
  double scale_factor = 0.0;      // --scale-factor, Hz per deg/h; 0 = unset
  double arcsec_per_pulse = 0.0;  // --arcsec-per-pulse; 0 = unset
};

void AddUnitsFlags(CLI::App* cmd, UnitsFlags* flags);
// Only --units (for verbs whose --scale-factor means something else, like
// train's, which stores it).
void AddUnitsOption(CLI::App* cmd, UnitsFlags* flags);

// What to print: Hz figures, deg/h figures (with the scale factor), or both.
struct UnitsChoice {
  bool hz = true;
  bool deg_per_h = false;
  std::optional<ScaleFactor> scale;  // set whenever one is known
};

// The scale factor is the flag's when given, else `registry_hz_per_deg_per_h`
// (> 0 when the registry holds one for the gyro), else none.
// INVALID_ARGUMENT when both override flags are given, a value is not
// positive, --units is not one of the three, or deg/h is asked for without
// a scale factor (the message says how to give one).
absl::StatusOr<UnitsChoice> ResolveUnits(const UnitsFlags& flags, double registry_hz_per_deg_per_h);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_UNITS_FLAGS_H_
