#ifndef GYROCOMP_MATLAB_MODEL_MAT_H_
#define GYROCOMP_MATLAB_MODEL_MAT_H_

#include "core/model/model.h"
#include "matlab/mat_value.h"

namespace gyrocomp::matlab {

// Everything of a trained model (core/model/model.h) that turns measured
// intensity into predicted drift, as a MATLAB struct (docs/MATLAB.md,
// matlab/gyrocomp_drift.m evaluates it):
//   serial, recipe                     char
//   sample_period_s                    the period the model runs at
//   normaliser.{bias_min_hz, bias_max_hz, intensity_min_v, intensity_max_v}
//   anchored                           logical: member k's step is
//                                      f_k(u, du, d2u) - f_k(u, 0, 0)
//   members                            n x 1 struct array, one per ensemble
//                                      member: layer_sizes (1 x L), W and b
//                                      (L-1 x 1 cells: W{l} is
//                                      layer_sizes(l+1) x layer_sizes(l), b{l}
//                                      a column; tanh on every layer but the
//                                      last, which is linear), params (the
//                                      flat vector as the model file stores
//                                      it: W{1}(:), b{1}, W{2}(:), ...)
//   hops.{enabled, jump_threshold, settle_ratio, tolerance, levels}
//                                      mode-hop tracking (HopModes; levels a
//                                      column; jump_threshold Inf when off)
//   mode_offset, mode_slope            columns, normalised bias units: the
//                                      level of mode m is offset(m) + slope(m) u
//   confidence_scale                   0: no confidence
//   preprocess.{deglitch, hampel_half_window, hampel_threshold,
//               average_factor}        the training records' preprocessing
MatValue ModelToMat(const Model& model);

}  // namespace gyrocomp::matlab

#endif  // GYROCOMP_MATLAB_MODEL_MAT_H_
