#include "matlab/model_mat.h"

#include <vector>

namespace gyrocomp::matlab {
namespace {

MatValue MemberToMat(const Network& net) {
  const std::vector<int>& sizes = net.layer_sizes();
  const Eigen::VectorXd& p = net.params();
  std::vector<MatValue> weights, biases;
  Eigen::Index at = 0;
  // Network's layout: layer by layer, W_l (size[l] x size[l-1],
  // column-major) then b_l.
  for (std::size_t l = 1; l < sizes.size(); ++l) {
    const auto rows = static_cast<std::size_t>(sizes[l]);
    const auto cols = static_cast<std::size_t>(sizes[l - 1]);
    std::vector<double> w(p.data() + at, p.data() + at + static_cast<Eigen::Index>(rows * cols));
    at += static_cast<Eigen::Index>(rows * cols);
    std::vector<double> b(p.data() + at, p.data() + at + static_cast<Eigen::Index>(rows));
    at += static_cast<Eigen::Index>(rows);
    weights.push_back(MatValue::Matrix(std::move(w), rows, cols));
    biases.push_back(MatValue::Column(std::move(b)));
  }
  std::vector<double> layer_sizes(sizes.begin(), sizes.end());
  const std::size_t num_layers = layer_sizes.size();
  return MatValue::Struct()
      .Set("layer_sizes", MatValue::Matrix(std::move(layer_sizes), 1, num_layers))
      .Set("W", MatValue::Cell(std::move(weights)))
      .Set("b", MatValue::Cell(std::move(biases)))
      .Set("params", MatValue::Column(std::vector<double>(p.data(), p.data() + p.size())));
}

}  // namespace

MatValue ModelToMat(const Model& model) {
  std::vector<MatValue> members;
  for (const Network& net : model.ensemble) members.push_back(MemberToMat(net));
  const Normaliser& n = model.normaliser;
  const HopModes& h = model.hops;
  const PreprocessOptions& pre = model.preprocess;
  return MatValue::Struct()
      .Set("serial", MatValue::Text(model.serial))
      .Set("recipe", MatValue::Text(model.recipe))
      .Set("sample_period_s", MatValue::Scalar(model.sample_period_s))
      .Set("normaliser", MatValue::Struct()
                             .Set("bias_min_hz", MatValue::Scalar(n.bias_min_hz))
                             .Set("bias_max_hz", MatValue::Scalar(n.bias_max_hz))
                             .Set("intensity_min_v", MatValue::Scalar(n.intensity_min_v))
                             .Set("intensity_max_v", MatValue::Scalar(n.intensity_max_v)))
      .Set("anchored", MatValue::Logical(model.anchored))
      .Set("members", MatValue::StructArray(std::move(members)))
      .Set("hops", MatValue::Struct()
                       .Set("enabled", MatValue::Logical(h.enabled()))
                       .Set("jump_threshold", MatValue::Scalar(h.rule.jump_threshold))
                       .Set("settle_ratio", MatValue::Scalar(h.rule.settle_ratio))
                       .Set("tolerance", MatValue::Scalar(h.tolerance))
                       .Set("levels", MatValue::Column(h.levels)))
      .Set("mode_offset", MatValue::Column(model.mode_offset))
      .Set("mode_slope", MatValue::Column(model.mode_slope))
      .Set("confidence_scale", MatValue::Scalar(model.confidence_scale))
      .Set("preprocess", MatValue::Struct()
                             .Set("deglitch", MatValue::Logical(pre.deglitch))
                             .Set("hampel_half_window", MatValue::Scalar(pre.hampel_half_window))
                             .Set("hampel_threshold", MatValue::Scalar(pre.hampel_threshold))
                             .Set("average_factor", MatValue::Scalar(pre.average_factor)));
}

}  // namespace gyrocomp::matlab
