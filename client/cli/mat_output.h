#ifndef GYROCOMP_CLIENT_CLI_MAT_OUTPUT_H_
#define GYROCOMP_CLIENT_CLI_MAT_OUTPUT_H_

// The CLI's `--format mat` outputs (docs/MATLAB.md): every file holds a
// `gyrocomp` struct saying what wrote it, then the verb's variables.

#include <string>

#include "CLI/CLI.hpp"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "matlab/mat_value.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {

// Adds `--format` with `choices` (the first is the default) to `cmd`.
void AddFormatOption(CLI::App* cmd, std::string* format, const std::vector<std::string>& choices,
                     const std::string& help);

// Writes `variables` (a struct: each field one variable) to `path`, after a
// variable `gyrocomp` = {file_format: "gyrocomp-mat", file_version: 1,
// verb, program_version}. matlab::WriteMatFile's errors.
absl::Status WriteVerbMat(const std::string& path, const std::string& verb,
                          const matlab::MatValue& variables);

// `--format mat` writes to --out and only then: INVALID_ARGUMENT when one is
// given without the other.
absl::Status CheckMatOut(const std::string& format, const std::string& out);

// A verb's --json document as one variable (matlab::JsonToMat).
absl::Status WriteJsonMat(const std::string& path, const std::string& verb,
                          const std::string& variable, const nlohmann::json& document);

// The .gyroexp bytes of `models export` as a .mat file's variables:
// model (matlab::ModelToMat) and registry (serial, version, recipe,
// created_at, data_fingerprint, station, notes, parent_version and
// scale_factor_hz_per_deg_per_h ([] when absent), report: the training
// report's JSON as a struct). DecodeModelFile's errors.
absl::StatusOr<matlab::MatValue> ExportFileMat(const std::string& file_bytes);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_MAT_OUTPUT_H_
