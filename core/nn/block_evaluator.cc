#include "core/nn/block_evaluator.h"

#include <cassert>
#include <cstddef>

#include "core/nn/activation.h"
#include "core/nn/target_clones.h"

namespace gyrocomp {
namespace {
// Signed and pointer-sized, so lane offsets like k * kB never overflow int.
constexpr std::ptrdiff_t kB = BlockEvaluator::kBlockSize;

// One dense layer on a block: out(j, s) = act(b_j + sum_k W(j,k) in(k, s)).
struct LayerArgs {
  const double* w;   // W, n_out x n_in column-major
  const double* b;   // b, n_out
  const double* in;  // n_in rows of kB lanes
  double* out;       // n_out rows of kB lanes
  int n_out;
  bool hidden;  // tanh if true, identity (output layer) if false
};

// Per lane, exactly the operations of Network::Forward:
//   z = b_j; z += W(j,0) a_0; z += W(j,1) a_1; ...; a = tanh(z) if hidden.
// With the input width a compile-time constant the k loop unrolls, z stays in
// a register and the s loop vectorises.
template <int kNumIn>
[[gnu::always_inline]] inline void DenseLayerFixed(const LayerArgs& args) {
  for (int j = 0; j < args.n_out; ++j) {
    double wj[kNumIn];
    for (int k = 0; k < kNumIn; ++k) wj[k] = args.w[j + k * args.n_out];
    const double bj = args.b[j];
    double* o = args.out + j * kB;
    if (args.hidden) {
      for (int s = 0; s < kB; ++s) {
        double z = bj;
        for (int k = 0; k < kNumIn; ++k) z += wj[k] * args.in[k * kB + s];
        o[s] = Tanh(z);
      }
    } else {
      for (int s = 0; s < kB; ++s) {
        double z = bj;
        for (int k = 0; k < kNumIn; ++k) z += wj[k] * args.in[k * kB + s];
        o[s] = z;
      }
    }
  }
}

// Same operations for any width: one pass over the lanes per input, the
// partial sums kept in the output row.
[[gnu::always_inline]] inline void DenseLayerAnyWidth(const LayerArgs& args, int n_in) {
  for (int j = 0; j < args.n_out; ++j) {
    double* o = args.out + j * kB;
    const double bj = args.b[j];
    for (int s = 0; s < kB; ++s) o[s] = bj;
    for (int k = 0; k < n_in; ++k) {
      const double wjk = args.w[j + k * args.n_out];
      const double* a = args.in + k * kB;
      for (int s = 0; s < kB; ++s) o[s] += wjk * a[s];
    }
    if (args.hidden) {
      for (int s = 0; s < kB; ++s) o[s] = Tanh(o[s]);
    }
  }
}

}  // namespace

BlockEvaluator::BlockEvaluator(const Network& net)
    : net_(&net), num_layers_(static_cast<int>(net.layer_sizes().size()) - 1) {
  const std::vector<int>& sizes = net.layer_sizes();
  row_offset_.assign(num_layers_ + 2, 0);
  param_offset_.assign(num_layers_ + 1, 0);
  for (int l = 0; l <= num_layers_; ++l) {
    row_offset_[l + 1] = row_offset_[l] + sizes[l];
  }
  for (int l = 1; l < num_layers_; ++l) {
    param_offset_[l + 1] = param_offset_[l] + sizes[l] * sizes[l - 1] + sizes[l];
  }
  const std::size_t cells = static_cast<std::size_t>(row_offset_[num_layers_ + 1]) * kB;
  activations_.assign(cells, 0.0);
}

void BlockEvaluator::Bind(const Network& net) {
  assert(net.layer_sizes() == net_->layer_sizes());
  net_ = &net;
}

// Cloned for AVX-512, AVX2 and the baseline (core/nn/target_clones.h); the
// results are bit-identical whichever clone runs (tests/core/nn checks it on
// the CPU it runs on).
GYROCOMP_NN_CLONES void BlockEvaluator::ForwardLanes(const Eigen::MatrixXd& x, Eigen::Index first,
                                                     int count) {
  assert(x.rows() == net_->num_inputs());
  assert(count > 0 && count <= kB && first + count <= x.cols());
  const std::vector<int>& sizes = net_->layer_sizes();
  const int num_inputs = sizes[0];

  // Transpose the block into lanes: input k of sample s -> row k, lane s.
  double* in0 = Activations(0);
  const double* src = x.data() + first * num_inputs;
  for (int s = 0; s < count; ++s) {
    for (int k = 0; k < num_inputs; ++k) in0[k * kB + s] = src[k];
    src += num_inputs;
  }

  const double* params = net_->params().data();
  for (int l = 1; l <= num_layers_; ++l) {
    const int n_in = sizes[l - 1];
    const double* w = params + param_offset_[l];
    const LayerArgs args{.w = w,
                         .b = w + static_cast<std::ptrdiff_t>(sizes[l]) * n_in,
                         .in = Activations(l - 1),
                         .out = Activations(l),
                         .n_out = sizes[l],
                         .hidden = l < num_layers_};
    switch (n_in) {
      case 1:
        DenseLayerFixed<1>(args);
        break;
      case 2:
        DenseLayerFixed<2>(args);
        break;
      case 3:
        DenseLayerFixed<3>(args);
        break;
      case 4:
        DenseLayerFixed<4>(args);
        break;
      case 5:
        DenseLayerFixed<5>(args);
        break;
      case 6:
        DenseLayerFixed<6>(args);
        break;
      case 7:
        DenseLayerFixed<7>(args);
        break;
      case 8:
        DenseLayerFixed<8>(args);
        break;
      default:
        DenseLayerAnyWidth(args, n_in);
        break;
    }
  }
}

void BlockEvaluator::Forward(const Eigen::MatrixXd& x, Eigen::Index first, int count) {
  ForwardLanes(x, first, count);
}

void BlockEvaluator::OutputJacobian(Eigen::MatrixXd* jacobian) {
  assert(jacobian->rows() == kB && jacobian->cols() == net_->num_params());
  const std::vector<int>& sizes = net_->layer_sizes();
  const double* params = net_->params().data();
  double* jac = jacobian->data();  // column p holds d yhat / d p per lane
  if (deltas_.empty()) deltas_.assign(activations_.size(), 0.0);

  // Seed: d yhat_0 / d z_L = e_0 (the output layer is linear).
  {
    double* d = Deltas(num_layers_);
    for (int j = 0; j < sizes[num_layers_]; ++j) {
      const double v = j == 0 ? 1.0 : 0.0;
      for (int s = 0; s < kB; ++s) d[j * kB + s] = v;
    }
  }
  for (int l = num_layers_; l >= 1; --l) {
    const int n_in = sizes[l - 1];
    const int n_out = sizes[l];
    const int w_offset = param_offset_[l];
    const int b_offset = w_offset + n_out * n_in;
    const double* in = Activations(l - 1);
    const double* d = Deltas(l);

    // d yhat / d W_l(j,k) = delta_l(j) a_{l-1}(k),
    // d yhat / d b_l(j)   = delta_l(j).
    for (int k = 0; k < n_in; ++k) {
      const double* a = in + k * kB;
      for (int j = 0; j < n_out; ++j) {
        const double* dj = d + j * kB;
        double* col = jac + static_cast<Eigen::Index>(w_offset + j + k * n_out) * kB;
        for (int s = 0; s < kB; ++s) col[s] = dj[s] * a[s];
      }
    }
    for (int j = 0; j < n_out; ++j) {
      const double* dj = d + j * kB;
      double* col = jac + static_cast<Eigen::Index>(b_offset + j) * kB;
      for (int s = 0; s < kB; ++s) col[s] = dj[s];
    }

    if (l == 1) break;
    // Back through tanh, since d tanh(z)/dz = 1 - a^2:
    //   delta_{l-1}(k) = (sum_j W_l(j,k) delta_l(j)) (1 - a_{l-1}(k)^2).
    const double* w = params + w_offset;
    double* d_prev = Deltas(l - 1);
    for (int k = 0; k < n_in; ++k) {
      double* dk = d_prev + k * kB;
      const double* a = in + k * kB;
      const double w0k = w[static_cast<std::ptrdiff_t>(k) * n_out];
      for (int s = 0; s < kB; ++s) dk[s] = w0k * d[s];
      for (int j = 1; j < n_out; ++j) {
        const double wjk = w[j + k * n_out];
        const double* dj = d + j * kB;
        for (int s = 0; s < kB; ++s) dk[s] += wjk * dj[s];
      }
      for (int s = 0; s < kB; ++s) dk[s] *= 1.0 - a[s] * a[s];
    }
  }
}

}  // namespace gyrocomp
