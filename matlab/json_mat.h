#ifndef GYROCOMP_MATLAB_JSON_MAT_H_
#define GYROCOMP_MATLAB_JSON_MAT_H_

#include "matlab/mat_value.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::matlab {

// The MATLAB form of a JSON document, so the .mat output of a verb carries
// exactly what its --json output does (same names, same numbers; nothing is
// computed again):
//   object           -> struct; keys made MATLAB names (ToMatName)
//   number           -> double scalar;  true/false -> logical;  string -> char
//   null             -> [] (and NaN inside a numeric column, below)
//   array of numbers (nulls allowed)  -> n x 1 double column
//   array of objects whose values are all numbers or nulls, with the same
//     keys ("a table", e.g. Allan points {tau_s, adev_hz})
//                    -> a struct of n x 1 columns, one per key
//   other array of objects -> n x 1 struct array (missing keys as [])
//   any other array  -> n x 1 cell;  empty array -> []
// Integers above 2^53 lose precision as doubles do.
MatValue JsonToMat(const nlohmann::json& j);

}  // namespace gyrocomp::matlab

#endif  // GYROCOMP_MATLAB_JSON_MAT_H_
