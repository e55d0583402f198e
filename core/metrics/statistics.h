#ifndef GYROCOMP_CORE_METRICS_STATISTICS_H_
#define GYROCOMP_CORE_METRICS_STATISTICS_H_

#include <span>
#include <vector>

namespace gyrocomp {

// Basic sample statistics. Pure functions, thread-safe. Inputs are expected
// to be finite; a non-finite input gives a non-finite result. Too few values
// give a quiet NaN (documented per function), never a crash.

// (1/n) Σ x_i. NaN for an empty input.
double Mean(std::span<const double> values);

// Sample (Bessel-corrected) variance, 1/(n-1) Σ (x_i - mean)^2, computed in
// two passes (mean first) so a large common offset does not cancel the
// digits of a small spread. NaN for fewer than 2 values.
double Variance(std::span<const double> values);

// sqrt(Variance(values)): the sample standard deviation (n-1 denominator),
// the "std of bias" the method reports. NaN for fewer than 2 values.
double StdDev(std::span<const double> values);

// 1.4826 * median |x_i - median x|: the standard deviation of Gaussian
// noise, unmoved by the few values that carry a real signal. The median is
// the element of rank n/2 (the upper one for even n). 0 for an empty input.
double RobustStd(std::vector<double> values);

// Root mean square, sqrt((1/n) Σ x_i^2) (not centred). NaN for an empty input.
double Rms(std::span<const double> values);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_STATISTICS_H_
