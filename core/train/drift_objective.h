#ifndef GYROCOMP_CORE_TRAIN_DRIFT_OBJECTIVE_H_
#define GYROCOMP_CORE_TRAIN_DRIFT_OBJECTIVE_H_

#include <cmath>
#include <vector>

#include "Eigen/Core"
#include "core/nn/network.h"

namespace gyrocomp {

struct DriftRecord;  // drift_refine.h

// The drift objective of drift_refine.h, evaluated and linearised. Shared by
// the refinement (Levenberg-Marquardt) and its tests (finite-difference
// check of the Jacobian).

// Σ (v_i - mean v)².
double CentredEnergy(const Eigen::VectorXd& v);

// Centred compensated residual of one record: e_t = ρ_t - mean(ρ),
// ρ_t = b̄_t - Σ_{k=2..t} ŷ_k, ŷ the network step (anchored: f(x) - f(still)).
Eigen::VectorXd CentredResidual(const Network& net, const DriftRecord& record, bool anchored);

// Σ_r w_r Σ_t e_t² (residual) and Σ_r w_r Σ_t (b̄_t - mean b̄)² (raw): their
// quotient is the weighted mean of the records' squared compensated ratios.
struct DriftSpread {
  double residual = 0.0;
  double raw = 0.0;
  double Ratio() const { return raw > 0 ? std::sqrt(residual / raw) : 1.0; }
};
DriftSpread EvaluateDrift(const Network& net, const std::vector<DriftRecord>& records,
                          bool anchored);

// G'WG (into gtg, P x P) and G'We (into gte), G the centred cumulative
// Jacobian ∂e/∂p of every record stacked. The gradient of
// EvaluateDrift().residual with respect to the parameters is 2 G'We.
void DriftNormalSystem(const Network& net, const std::vector<DriftRecord>& records, bool anchored,
                       Eigen::MatrixXd* gtg, Eigen::VectorXd* gte);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_DRIFT_OBJECTIVE_H_
