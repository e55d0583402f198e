#ifndef GYROCOMP_REGISTRY_SCALE_FACTOR_TEXT_H_
#define GYROCOMP_REGISTRY_SCALE_FACTOR_TEXT_H_

// How both backends keep a gyro's scale factor: as decimal text of 17
// significant digits (which reads back as the same double, bit for bit),
// the empty text for "none". Text keeps the stored value readable in the
// database and lets the SQLite <-> PostgreSQL migration copy it as bytes.
// Internal to the registry library.

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "registry/model_registry.h"

namespace gyrocomp::registry_internal {

// OK for nullopt (clear) or a finite value > 0; INVALID_ARGUMENT naming the
// value otherwise.
absl::Status ValidateScaleFactor(std::optional<double> hz_per_deg_per_h);

// "" for nullopt, else "%.17g".
std::string EncodeScaleFactor(std::optional<double> hz_per_deg_per_h);
// The inverse; DATA_LOSS naming the serial when the text is not a positive
// finite number.
absl::StatusOr<std::optional<double>> DecodeScaleFactor(const std::string& text,
                                                        const std::string& serial);

// The history row of a scale factor change, as SetScaleFactor returns it.
ScaleFactorEvent ScaleFactorChange(std::int64_t id, const std::string& serial,
                                   std::optional<double> from, std::optional<double> to,
                                   const std::string& actor, std::int64_t now_us);

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_SCALE_FACTOR_TEXT_H_
