#include "registry/scale_factor_text.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/time.h"

namespace gyrocomp::registry_internal {

absl::Status ValidateScaleFactor(std::optional<double> hz_per_deg_per_h) {
  if (!hz_per_deg_per_h.has_value()) return absl::OkStatus();
  const double v = *hz_per_deg_per_h;
  if (std::isfinite(v) && v > 0.0) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat("scale factor is ", v, " Hz per deg/h; it must be a finite number > 0"));
}

std::string EncodeScaleFactor(std::optional<double> hz_per_deg_per_h) {
  if (!hz_per_deg_per_h.has_value()) return std::string();
  return absl::StrFormat("%.17g", *hz_per_deg_per_h);
}

absl::StatusOr<std::optional<double>> DecodeScaleFactor(const std::string& text,
                                                        const std::string& serial) {
  if (text.empty()) return std::optional<double>();
  double v = 0.0;
  if (!absl::SimpleAtod(text, &v) || !std::isfinite(v) || !(v > 0.0)) {
    return absl::DataLossError(absl::StrCat("gyro \"", serial, "\" has a corrupt scale factor \"",
                                            text, "\" in the registry"));
  }
  return std::optional<double>(v);
}

ScaleFactorEvent ScaleFactorChange(std::int64_t id, const std::string& serial,
                                   std::optional<double> from, std::optional<double> to,
                                   const std::string& actor, std::int64_t now_us) {
  ScaleFactorEvent e;
  e.id = id;
  e.serial = serial;
  e.from_hz_per_deg_per_h = from;
  e.to_hz_per_deg_per_h = to;
  e.actor = actor;
  e.at = absl::FromUnixMicros(now_us);
  return e;
}

}  // namespace gyrocomp::registry_internal
