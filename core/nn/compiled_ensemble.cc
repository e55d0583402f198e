#include "core/nn/compiled_ensemble.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>

#include "core/nn/activation.h"
#include "core/nn/target_clones.h"

namespace gyrocomp {
namespace {

constexpr std::ptrdiff_t kB = CompiledEnsemble::kBlockSize;
constexpr double kMinU = CompiledEnsemble::kStillMinU;
constexpr double kMaxU = CompiledEnsemble::kStillMaxU;
constexpr double kInvH = CompiledEnsemble::kStillCellsPerUnit;  // 1 / h, a power of 2
constexpr double kH = 1.0 / kInvH;
// max over z of |d^6 tanh(z) / dz^6| = max over t in [-1, 1] of
// |-272 t + 1232 t^3 - 1680 t^5 + 720 t^7| = 52.266 (rounded up).
constexpr double kMaxTanh6 = 52.27;

// The quintic Hermite basis on a cell, t in [0, 1]:
//   F(t) = F0 H0 + F1 H1 + (h F'0) G0 + (h F'1) G1 + (h^2 F''0) K0 + (h^2 F''1) K1,
//   H0 = (1-t)^3 (1 + 3t + 6t^2),  H1 = t^3 (10 - 15t + 6t^2),
//   G0 = t (1-t)^3 (1 + 3t),       G1 = t^3 (1-t) (3t - 4),
//   K0 = t^2 (1-t)^3 / 2,          K1 = t^3 (1-t)^2 / 2.
struct Basis {
  double h0, h1, g0, g1, k0, k1;
};

[[gnu::always_inline]] inline Basis BasisAt(double t) {
  const double s = 1.0 - t;
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double s2 = s * s;
  const double s3 = s2 * s;
  return {.h0 = s3 * ((1.0 + 3.0 * t) + 6.0 * t2),
          .h1 = t3 * ((10.0 - 15.0 * t) + 6.0 * t2),
          .g0 = (t * s3) * (1.0 + 3.0 * t),
          .g1 = (t3 * s) * (3.0 * t - 4.0),
          .k0 = 0.5 * (t2 * s3),
          .k1 = 0.5 * (t3 * s2)};
}

// n0, n1: [F, h F', h^2 F''] at the cell's left and right node.
[[gnu::always_inline]] inline double Interpolate(const double* n0, const double* n1,
                                                 const Basis& q) {
  return ((n0[0] * q.h0 + n1[0] * q.h1) + (n0[1] * q.g0 + n1[1] * q.g1)) +
         (n0[2] * q.k0 + n1[2] * q.k1);
}

[[gnu::always_inline]] inline bool InTable(double u) { return u >= kMinU && u < kMaxU; }

// The cell of u and the position t in it; u outside the table is taken as
// kMinU (its value is not used).
[[gnu::always_inline]] inline int CellOf(double u, int num_cells, double* t) {
  const double x = (InTable(u) ? u : kMinU) - kMinU;
  const double scaled = x * kInvH;  // exact scaling by a power of 2
  const int i = std::min(static_cast<int>(scaled), num_cells - 1);
  *t = scaled - static_cast<double>(i);
  return i;
}

// Network::Forward's first-layer sum for one unit, in its order:
// z = b; z += w0 u; z += w1 du; z += w2 d2u.
[[gnu::always_inline]] inline double UnitSum(double b, double w0, double w1, double w2, double u,
                                             double du, double d2u) {
  double z = b;
  z += w0 * u;
  z += w1 * du;
  z += w2 * d2u;
  return z;
}

// The still pass at the nodes u_i = kMinU + i h, with its first two
// derivatives:
//   F = c + sum_j v_j T_j, T_j = tanh(a_j), a_j = b_j + w0_j u,
//   F' = sum_j v_j w0_j (1 - T_j^2),
//   F'' = sum_j v_j w0_j^2 (-2 T_j (1 - T_j^2)).
// F is summed exactly as Still()'s exact branch sums it, so a node's value
// equals the exact still pass there. The loops over the nodes vectorise
// (cloned like StepLanes).
struct MemberUnits {
  const double *b, *w0, *w1, *w2, *v;  // the unit arrays
  int first, last;                     // the member's units: [first, last)
  double c;                            // its output bias
};

GYROCOMP_NN_CLONES void StillNodes(const MemberUnits& m, int nodes, double* f, double* d1,
                                   double* d2) {
  for (int i = 0; i < nodes; ++i) {
    f[i] = m.c;
    d1[i] = 0.0;
    d2[i] = 0.0;
  }
  for (int j = m.first; j < m.last; ++j) {
    const double b = m.b[j], w0 = m.w0[j], w1 = m.w1[j], w2 = m.w2[j], v = m.v[j];
    for (int i = 0; i < nodes; ++i) {
      const double u = kMinU + static_cast<double>(i) * kH;  // exact
      const double t = Tanh(UnitSum(b, w0, w1, w2, u, 0.0, 0.0));
      const double dt = 1.0 - t * t;
      f[i] += v * t;
      d1[i] += v * w0 * dt;
      d2[i] += v * w0 * w0 * (-2.0 * t * dt);
    }
  }
}

}  // namespace

std::unique_ptr<const CompiledEnsemble> CompiledEnsemble::Create(
    const std::vector<Network>& members) {
  if (members.empty()) return nullptr;
  for (const Network& net : members) {
    const std::vector<int>& sizes = net.layer_sizes();
    if (sizes.size() != 3 || sizes[0] != 3 || sizes[2] != 1) return nullptr;
  }
  std::unique_ptr<CompiledEnsemble> e(new CompiledEnsemble());
  e->member_units_.push_back(0);
  // Flat parameters of {3, H, 1}: W1 (H x 3, column-major), b1 (H),
  // W2 (1 x H), b2.
  for (const Network& net : members) {
    const int h = net.layer_sizes()[1];
    const double* p = net.params().data();
    for (int j = 0; j < h; ++j) {
      e->w0_.push_back(p[j]);
      e->w1_.push_back(p[j + h]);
      e->w2_.push_back(p[j + 2 * h]);
      e->b_.push_back(p[3 * h + j]);
      e->v_.push_back(p[4 * h + j]);
    }
    e->c_.push_back(p[5 * h]);
    e->member_units_.push_back(static_cast<int>(e->v_.size()));
  }

  // The table: F, h F', h^2 F'' of every member at every node.
  const int members_count = e->num_members();
  e->num_cells_ = static_cast<int>((kMaxU - kMinU) * kInvH);
  const int nodes = e->num_cells_ + 1;
  e->table_.assign(static_cast<std::size_t>(nodes) * members_count * 3, 0.0);
  std::vector<double> f(static_cast<std::size_t>(nodes)), d1(f.size()), d2(f.size());
  for (int k = 0; k < members_count; ++k) {
    const MemberUnits units{.b = e->b_.data(),
                            .w0 = e->w0_.data(),
                            .w1 = e->w1_.data(),
                            .w2 = e->w2_.data(),
                            .v = e->v_.data(),
                            .first = e->member_units_[k],
                            .last = e->member_units_[k + 1],
                            .c = e->c_[k]};
    StillNodes(units, nodes, f.data(), d1.data(), d2.data());
    for (int i = 0; i < nodes; ++i) {
      double* node = &e->table_[(static_cast<std::size_t>(i) * members_count + k) * 3];
      node[0] = f[i];
      node[1] = kH * d1[i];
      node[2] = kH * kH * d2[i];
    }
  }

  // The stated bound (header): interpolation plus rounding, largest member.
  for (int k = 0; k < members_count; ++k) {
    double sixth = 0.0;
    double magnitude = std::fabs(e->c_[k]);
    for (int j = e->member_units_[k]; j < e->member_units_[k + 1]; ++j) {
      sixth += std::fabs(e->v_[j]) * std::pow(std::fabs(e->w0_[j]), 6) * kMaxTanh6;
      magnitude += std::fabs(e->v_[j]);
    }
    const double interpolation = std::pow(kH, 6) / 46080.0 * sixth;
    const double rounding = 64.0 * 0x1p-53 * magnitude;
    e->step_error_bound_ = std::max(e->step_error_bound_, interpolation + rounding);
  }
  return e;
}

double CompiledEnsemble::Still(int k, double u) const {
  if (!InTable(u)) {
    double f = c_[k];
    for (int j = member_units_[k]; j < member_units_[k + 1]; ++j) {
      f += v_[j] * Tanh(UnitSum(b_[j], w0_[j], w1_[j], w2_[j], u, 0.0, 0.0));
    }
    return f;
  }
  double t;
  const int i = CellOf(u, num_cells_, &t);
  const std::size_t members_count = static_cast<std::size_t>(num_members());
  const double* n0 = &table_[(static_cast<std::size_t>(i) * members_count + k) * 3];
  return Interpolate(n0, n0 + 3 * members_count, BasisAt(t));
}

double CompiledEnsemble::Step(const double x[3], double* member_steps) const {
  const int members_count = num_members();
  double sum = 0.0;
  for (int k = 0; k < members_count; ++k) {
    double moving = c_[k];
    for (int j = member_units_[k]; j < member_units_[k + 1]; ++j) {
      moving += v_[j] * Tanh(UnitSum(b_[j], w0_[j], w1_[j], w2_[j], x[0], x[1], x[2]));
    }
    const double step = moving - Still(k, x[0]);
    if (member_steps != nullptr) member_steps[k] = step;
    sum += step;
  }
  return sum / static_cast<double>(members_count);
}

// Per lane, the operations of Step() in the same order.
GYROCOMP_NN_CLONES void CompiledEnsemble::StepLanes(const double* x, int count, double* step,
                                                    double* member_steps) const {
  assert(count > 0 && count <= kB);
  double u[kB];
  double du[kB];
  double d2u[kB];
  for (int s = 0; s < kB; ++s) {
    const bool valid = s < count;
    u[s] = valid ? x[3 * s] : 0.5;
    du[s] = valid ? x[3 * s + 1] : 0.0;
    d2u[s] = valid ? x[3 * s + 2] : 0.0;
  }
  // The still pass's cell and basis per lane.
  int cell[kB];
  double q_h0[kB], q_h1[kB], q_g0[kB], q_g1[kB], q_k0[kB], q_k1[kB];
  bool any_outside = false;
  for (int s = 0; s < kB; ++s) {
    double t;
    cell[s] = CellOf(u[s], num_cells_, &t);
    const Basis q = BasisAt(t);
    q_h0[s] = q.h0;
    q_h1[s] = q.h1;
    q_g0[s] = q.g0;
    q_g1[s] = q.g1;
    q_k0[s] = q.k0;
    q_k1[s] = q.k1;
    any_outside |= !InTable(u[s]);
  }

  const int members_count = num_members();
  const std::ptrdiff_t node_stride = static_cast<std::ptrdiff_t>(members_count) * 3;
  for (int s = 0; s < kB; ++s) step[s] = 0.0;
  double exact[kB] = {};
  for (int k = 0; k < members_count; ++k) {
    double* m = member_steps + k * kB;
    const double ck = c_[k];
    for (int s = 0; s < kB; ++s) m[s] = ck;
    for (int j = member_units_[k]; j < member_units_[k + 1]; ++j) {
      const double b = b_[j], w0 = w0_[j], w1 = w1_[j], w2 = w2_[j], v = v_[j];
      for (int s = 0; s < kB; ++s) m[s] += v * Tanh(UnitSum(b, w0, w1, w2, u[s], du[s], d2u[s]));
    }
    if (any_outside) {
      // Still()'s exact branch for the lanes outside the table.
      for (int s = 0; s < kB; ++s) exact[s] = ck;
      for (int j = member_units_[k]; j < member_units_[k + 1]; ++j) {
        const double b = b_[j], w0 = w0_[j], w1 = w1_[j], w2 = w2_[j], v = v_[j];
        for (int s = 0; s < kB; ++s) {
          exact[s] += v * Tanh(UnitSum(b, w0, w1, w2, u[s], 0.0, 0.0));
        }
      }
    }
    const double* nodes = table_.data() + static_cast<std::ptrdiff_t>(k) * 3;
    for (int s = 0; s < kB; ++s) {
      const double* n0 = nodes + cell[s] * node_stride;
      const double* n1 = n0 + node_stride;
      const Basis q{
          .h0 = q_h0[s], .h1 = q_h1[s], .g0 = q_g0[s], .g1 = q_g1[s], .k0 = q_k0[s], .k1 = q_k1[s]};
      const double tabulated = Interpolate(n0, n1, q);
      const double still = (any_outside && !InTable(u[s])) ? exact[s] : tabulated;
      m[s] = m[s] - still;
      step[s] += m[s];
    }
  }
  const double members = static_cast<double>(members_count);
  for (int s = 0; s < kB; ++s) step[s] /= members;
}

// Defined after StepLanes: clang makes a function multiversioned only
// before its first use.
void CompiledEnsemble::StepBlock(const double* x, int count, double* step,
                                 double* member_steps) const {
  StepLanes(x, count, step, member_steps);
}

}  // namespace gyrocomp
