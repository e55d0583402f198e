#include "core/train/linear_fit.h"

#include <cmath>
#include <utility>

#include "Eigen/QR"
#include "absl/strings/str_cat.h"
#include "core/nn/derivatives.h"
#include "core/train/objective.h"
#include "core/train/trainer_checks.h"

namespace gyrocomp {

absl::StatusOr<Network> FitLinear(const Dataset& data, double weight_decay) {
  if (!(weight_decay >= 0.0) || !std::isfinite(weight_decay)) {
    return OptionError("weight_decay", weight_decay, ">= 0");
  }
  const int num_inputs = static_cast<int>(data.x.rows());
  absl::StatusOr<Network> net = Network::Create({num_inputs, 1});
  if (!net.ok()) return net.status();
  const int p = net->num_params();  // num_inputs weights + 1 bias
  if (absl::Status s = ValidateDatasetShape(data, num_inputs, p, "data set"); !s.ok()) {
    return s;
  }

  // Design matrix A = [x' 1] (N x P), plus ridge rows sqrt(N wd / P) I:
  // |A p - y|^2 + N wd/P |p|^2 = N perf(p).
  const Eigen::Index n = data.num_samples();
  const Eigen::Index ridge_rows = weight_decay > 0.0 ? p : 0;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + ridge_rows, p);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + ridge_rows);
  a.topLeftCorner(n, num_inputs) = data.x.transpose();
  a.col(num_inputs).head(n).setOnes();
  b.head(n) = data.y;
  if (ridge_rows > 0) {
    a.bottomRows(p).diagonal().setConstant(std::sqrt(static_cast<double>(n) * weight_decay / p));
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < p) {
    return absl::InvalidArgumentError(absl::StrCat(
        "linear fit: the ", num_inputs, " inputs and the constant are linearly dependent (rank ",
        qr.rank(), " < ", p, "); a constant or duplicated input cannot be fitted"));
  }
  // Flat layout of a {num_inputs, 1} network: W (1 x num_inputs), then b —
  // exactly the order of the design matrix columns.
  net->set_params(qr.solve(b));
  return net;
}

absl::StatusOr<TrainerResult> TrainLinear(const Dataset& train, const Dataset* validation,
                                          double weight_decay) {
  absl::StatusOr<Network> net = FitLinear(train, weight_decay);
  if (!net.ok()) return net.status();
  if (absl::Status s = CheckTrainerInputs(*net, train, validation); !s.ok()) {
    return s;
  }
  const bool has_validation = validation != nullptr && !validation->empty();
  const double train_perf = Perf(*net, train, weight_decay);
  const double validation_perf =
      has_validation ? MeanSquaredError(*net, validation->x, validation->y) : 0.0;
  Eigen::VectorXd gradient;
  PerfGradient(*net, train, weight_decay, &gradient);
  return TrainerResult{
      .network = *std::move(net),
      .stop_reason = StopReason::kClosedForm,
      .epochs = 0,
      .best_epoch = 0,
      .train_perf = train_perf,
      .validation_perf = validation_perf,
      .has_validation = has_validation,
      .gradient_norm = gradient.norm(),
  };
}

}  // namespace gyrocomp
