#ifndef GYROCOMP_CORE_METRICS_POOLED_H_
#define GYROCOMP_CORE_METRICS_POOLED_H_

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace gyrocomp {

// The one way figures of several records (or several scored sets) are
// pooled: used by AggregateScores (score.h), training's selection figures
// (core/train/fit.cc) and the reproduction tables. Plain value types.

// after / before of two standard deviations (smaller is better). When
// before is 0 it is 1 if after is 0 too, else +infinity; never NaN.
inline double StdRatio(double after, double before) {
  if (before > 0.0) return after / before;
  return after == 0.0 ? 1.0 : std::numeric_limits<double>::infinity();
}

// Pooled standard deviation sqrt( Σ w_r s_r^2 / Σ w_r ), w_r the degrees of
// freedom (n_r - 1 for a record's sample std, blocks_r - 1 for a
// stability): the within-record spread, so records' different offsets do not
// count.
class PooledStd {
 public:
  void Add(double std_dev, double weight) {
    weighted_sq_ += weight * std_dev * std_dev;
    weight_ += weight;
    any_ = true;
  }
  double Value() const { return weight_ > 0.0 ? std::sqrt(weighted_sq_ / weight_) : 0.0; }
  // nullopt when nothing was added.
  std::optional<double> OptionalValue() const {
    if (!any_) return std::nullopt;
    return Value();
  }
  double weight() const { return weight_; }

 private:
  double weighted_sq_ = 0.0;
  double weight_ = 0.0;
  bool any_ = false;
};

// A std ratio pooled over records: StdRatio(pooled after, pooled before).
class PooledRatio {
 public:
  void Add(double std_before, double std_after, double dof) {
    before_.Add(std_before, dof);
    after_.Add(std_after, dof);
  }
  double before() const { return before_.Value(); }
  double after() const { return after_.Value(); }
  double Ratio() const { return StdRatio(after_.Value(), before_.Value()); }

 private:
  PooledStd before_;
  PooledStd after_;
};

// Root mean square over all terms of all records:
//   sqrt( Σ_r n_r rms_r^2 / Σ_r n_r ), or from raw squares Σ e^2 / Σ n.
class PooledRms {
 public:
  void AddSquare(double e) {
    sum_sq_ += e * e;
    ++count_;
  }
  void AddRms(double rms, std::int64_t count) {
    sum_sq_ += static_cast<double>(count) * rms * rms;
    count_ += count;
  }
  double MeanSquare() const { return count_ > 0 ? sum_sq_ / static_cast<double>(count_) : 0.0; }
  double Value() const { return std::sqrt(MeanSquare()); }
  std::int64_t count() const { return count_; }

 private:
  double sum_sq_ = 0.0;
  std::int64_t count_ = 0;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_POOLED_H_
