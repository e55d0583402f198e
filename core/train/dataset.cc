#include "core/train/dataset.h"

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"

namespace gyrocomp {

absl::StatusOr<Dataset> Dataset::Create(Eigen::MatrixXd x, Eigen::VectorXd y) {
  if (x.cols() != y.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("dataset has ", x.cols(), " input columns but ", y.size(), " targets"));
  }
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i]) || !x.col(i).allFinite()) {
      return absl::InvalidArgumentError(absl::StrCat("dataset sample ", i, " is not finite"));
    }
  }
  return Dataset{std::move(x), std::move(y)};
}

absl::StatusOr<Dataset> Dataset::FromFeatures(const FeatureSet& features) {
  const std::size_t n = features.y.size();
  if (features.x.size() != static_cast<std::size_t>(kNumFeatures) * n) {
    return absl::InvalidArgumentError(absl::StrCat("feature set has ", features.x.size(),
                                                   " input values for ", n, " targets; expected ",
                                                   kNumFeatures, " per target"));
  }
  const Eigen::Index cols = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd x = Eigen::Map<const Eigen::MatrixXd>(features.x.data(), kNumFeatures, cols);
  Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(features.y.data(), cols);
  return Create(std::move(x), std::move(y));
}

absl::Status ValidateDatasetShape(const Dataset& data, int num_inputs, Eigen::Index min_samples,
                                  absl::string_view role) {
  if (data.x.cols() != data.y.size()) {
    return absl::InvalidArgumentError(absl::StrCat(
        role, " has ", data.x.cols(), " input columns but ", data.y.size(), " targets"));
  }
  if (data.num_samples() > 0 && data.x.rows() != num_inputs) {
    return absl::InvalidArgumentError(absl::StrCat(
        role, " has ", data.x.rows(), " inputs per sample; the network takes ", num_inputs));
  }
  if (data.num_samples() < min_samples) {
    return absl::InvalidArgumentError(absl::StrCat(
        role, " has ", data.num_samples(), " samples; at least ", min_samples, " are needed"));
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
