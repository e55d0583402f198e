#ifndef GYROCOMP_CORE_NN_NETWORK_H_
#define GYROCOMP_CORE_NN_NETWORK_H_

#include <cstdint>
#include <span>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"

namespace gyrocomp {

// A fully-connected feed-forward network: tanh on every hidden layer, linear
// output (MATLAB tansig/purelin). layer_sizes = {inputs, hidden..., outputs};
// {3, 5, 1} is the paper's 3x5x1, {3, 1} is plain multivariate linear
// regression.
//
// Parameters live in one flat vector so trainers can treat them as a point
// in R^n. Layout, layer by layer l = 1..L: W_l (rows = size[l], cols =
// size[l-1], column-major) followed by b_l (size[l]). The model codec stores
// exactly this vector.
//
// Thread safety: const methods may be called concurrently; a Network shared
// as const between streams needs no lock.
class Network {
 public:
  // Widest layer Forward() handles without allocating.
  static constexpr int kMaxWidth = 64;

  // REQUIRES nothing; returns INVALID_ARGUMENT for fewer than 2 layers, a
  // size < 1 or > kMaxWidth. Parameters are zero.
  static absl::StatusOr<Network> Create(std::vector<int> layer_sizes);

  // Create() then every weight and bias drawn from U(-1, 1) with a
  // deterministic generator seeded by `seed` (same seed, same weights on
  // every platform).
  static absl::StatusOr<Network> CreateRandom(std::vector<int> layer_sizes, std::uint64_t seed);

  const std::vector<int>& layer_sizes() const { return layer_sizes_; }
  int num_inputs() const { return layer_sizes_.front(); }
  int num_outputs() const { return layer_sizes_.back(); }
  int num_params() const { return static_cast<int>(params_.size()); }

  const Eigen::VectorXd& params() const { return params_; }
  // REQUIRES: p.size() == num_params().
  void set_params(const Eigen::VectorXd& p);

  // One sample, first output. Does not allocate (stack buffers of
  // kMaxWidth). REQUIRES: x.size() == num_inputs().
  double Forward(std::span<const double> x) const;

  // Whole batch: x is num_inputs x n (one column per sample); returns the
  // first output for each column. Bit-identical to calling Forward() per
  // column.
  Eigen::VectorXd ForwardBatch(const Eigen::MatrixXd& x) const;

 private:
  explicit Network(std::vector<int> layer_sizes);

  std::vector<int> layer_sizes_;
  Eigen::VectorXd params_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_NN_NETWORK_H_
