#include "client/cli/units_flags.h"

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp::cli {

void AddUnitsOption(CLI::App* cmd, UnitsFlags* flags) {
  cmd->add_option("--units", flags->units,
                  "rate units of the tables and JSON: hz, deg_per_h (needs a "
                  "scale factor) or both")
      ->check(CLI::IsMember({"hz", "deg_per_h", "both"}));
}

void AddUnitsFlags(CLI::App* cmd, UnitsFlags* flags) {
  AddUnitsOption(cmd, flags);
  cmd->add_option("--scale-factor", flags->scale_factor,
                  "gyro scale factor, Hz of beat frequency per deg/h (overrides "
                  "the registry's)");
  cmd->add_option("--arcsec-per-pulse", flags->arcsec_per_pulse,
                  "gyro scale factor as arcsec per pulse (1 / Hz per deg/h)");
}

absl::StatusOr<UnitsChoice> ResolveUnits(const UnitsFlags& flags,
                                         double registry_hz_per_deg_per_h) {
  UnitsChoice choice;
  if (flags.units == "hz") {
    choice.hz = true;
  } else if (flags.units == "deg_per_h") {
    choice.hz = false;
    choice.deg_per_h = true;
  } else if (flags.units == "both") {
    choice.deg_per_h = true;
  } else {
    return absl::InvalidArgumentError(
        absl::StrCat("--units is \"", flags.units, "\", must be hz, deg_per_h or both"));
  }
  absl::StatusOr<std::optional<ScaleFactor>> given =
      ScaleFactorFromEitherForm(flags.scale_factor, flags.arcsec_per_pulse);
  if (!given.ok()) return given.status();
  if (given->has_value()) {
    choice.scale = **given;
  } else if (registry_hz_per_deg_per_h > 0.0) {
    absl::StatusOr<ScaleFactor> s = ScaleFactor::FromHzPerDegPerHour(registry_hz_per_deg_per_h);
    if (!s.ok()) return s.status();
    choice.scale = *s;
  }
  if (choice.deg_per_h && !choice.scale.has_value()) {
    return absl::InvalidArgumentError(
        "--units " + flags.units +
        " needs the gyro's scale factor, and none is known: store it in the "
        "registry (gyrocomp gyros set-scale-factor, or gyrocomp train "
        "--scale-factor) or pass --scale-factor HZ_PER_DEG_PER_H or "
        "--arcsec-per-pulse ARCSEC");
  }
  return choice;
}

}  // namespace gyrocomp::cli
