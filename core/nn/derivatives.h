#ifndef GYROCOMP_CORE_NN_DERIVATIVES_H_
#define GYROCOMP_CORE_NN_DERIVATIVES_H_

#include "Eigen/Core"
#include "core/nn/network.h"

namespace gyrocomp {

// Error measures of a network's first output on a data set and their
// derivatives with respect to the flat parameter vector (layout in
// network.h), computed by backpropagation over blocks of samples.
//
// Notation: x is num_inputs x N (one column per sample), y has N entries,
// yhat_i = net.Forward(x.col(i)) (bit-identical), residual e_i = yhat_i - y_i,
// J is the N x P Jacobian J(i, p) = d e_i / d p = d yhat_i / d p.
//
// Every function REQUIRES x.rows() == net.num_inputs(), y.size() == x.cols()
// (where y is taken) and N >= 1; shapes are validated by the trainers'
// factories, not here. Results are deterministic: the same inputs give the
// same bits (fixed block size and summation order, no threads).
//
// Thread safety: reentrant; each call owns its workspace.

// mse = (1/N) sum_i e_i^2.
double MeanSquaredError(const Network& net, const Eigen::MatrixXd& x,
                        const Eigen::VectorXd& y);

// Returns mse as above and sets *gradient (resized to P) to
//   d mse / d p = (2/N) J' e.
double MeanSquaredErrorGradient(const Network& net, const Eigen::MatrixXd& x,
                                const Eigen::VectorXd& y,
                                Eigen::VectorXd* gradient);

// The full N x P Jacobian J of the residuals (equivalently of the outputs).
Eigen::MatrixXd ResidualJacobian(const Network& net, const Eigen::MatrixXd& x);

// The Gauss-Newton pieces Levenberg-Marquardt needs, accumulated block by
// block without materialising J: *jtj = J'J (P x P, both triangles filled),
// *jte = J'e (P). Returns sse = sum_i e_i^2.
double NormalEquations(const Network& net, const Eigen::MatrixXd& x,
                       const Eigen::VectorXd& y, Eigen::MatrixXd* jtj,
                       Eigen::VectorXd* jte);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_NN_DERIVATIVES_H_
