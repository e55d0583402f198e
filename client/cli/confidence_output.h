#ifndef GYROCOMP_CLIENT_CLI_CONFIDENCE_OUTPUT_H_
#define GYROCOMP_CLIENT_CLI_CONFIDENCE_OUTPUT_H_

#include <string>

namespace gyrocomp::cli {

// The line `fit` and `train` print about a model's confidence calibration,
// ending in a newline; empty when the model gives no confidence (scale 0).
std::string ConfidenceLine(double scale, double coverage, long samples);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_CONFIDENCE_OUTPUT_H_
