#ifndef GYROCOMP_CORE_TRAIN_DATASET_H_
#define GYROCOMP_CORE_TRAIN_DATASET_H_

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/data/features.h"

namespace gyrocomp {

// Input/target pairs in the shape the trainers consume: one column of x per
// sample (for gyro models x is kNumFeatures x N: [Ī_t, ΔĪ_t, Δ²Ī_t]) and the
// target y_t (Δb̄_t). An empty Dataset (N = 0) is valid; as a validation set
// it means "no validation".
//
// Thread safety: a plain value; const access from many threads is safe.
struct Dataset {
  Eigen::MatrixXd x;  // num_inputs x N
  Eigen::VectorXd y;  // N

  Eigen::Index num_samples() const { return y.size(); }
  bool empty() const { return y.size() == 0; }

  // INVALID_ARGUMENT when x.cols() != y.size() or a value is not finite (the
  // message names the sample index).
  static absl::StatusOr<Dataset> Create(Eigen::MatrixXd x, Eigen::VectorXd y);

  // Copies MakeFeatures() output. INVALID_ARGUMENT when
  // features.x.size() != kNumFeatures * features.y.size() or a value is not
  // finite.
  static absl::StatusOr<Dataset> FromFeatures(const FeatureSet& features);
};

// Checks a Dataset that did not come from a factory (the fields are public):
// shape, x.rows() == num_inputs, and at least min_samples samples.
// INVALID_ARGUMENT naming `role` ("training set", "validation set") otherwise.
absl::Status ValidateDatasetShape(const Dataset& data, int num_inputs, Eigen::Index min_samples,
                                  absl::string_view role);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_DATASET_H_
