#ifndef GYROCOMP_CLIENT_CLI_NOISE_OUTPUT_H_
#define GYROCOMP_CLIENT_CLI_NOISE_OUTPUT_H_

#include <optional>
#include <ostream>
#include <string>

#include "client/cli/units_flags.h"
#include "core/metrics/noise_json.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {

// The before/after table an engineer pastes into a test report: one row per
// figure and unit system chosen (Hz and/or deg/h), each coefficient with its
// ±1σ relative uncertainty and the tau range it was read on, or "not
// identifiable".
void PrintNoiseTable(std::ostream& out, const std::string& title, const NoiseSummary& s,
                     const UnitsChoice& units);

// gyrocomp::AddNoiseJson (core/metrics/noise_json.h) with the deg/h values
// when `units` asks for them.
void AddNoiseJson(const NoiseSummary& s, const UnitsChoice& units, nlohmann::json* out);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_NOISE_OUTPUT_H_
