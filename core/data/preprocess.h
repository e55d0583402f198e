#ifndef GYROCOMP_CORE_DATA_PREPROCESS_H_
#define GYROCOMP_CORE_DATA_PREPROCESS_H_

#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"

namespace gyrocomp {

// Preprocessing applied to training records before the normaliser is fitted,
// and to evaluation records before scoring. Stored with the model so the
// same steps are replayed on new data.
struct PreprocessOptions {
  // Hampel filter on bias_hz and intensity_v: a sample farther than
  // hampel_threshold * 1.4826 * MAD from the median of its centred window of
  // 2 * hampel_half_window + 1 samples is replaced by that median.
  bool deglitch = true;
  int hampel_half_window = 5;
  double hampel_threshold = 4.0;
  // Block-average every `average_factor` consecutive samples into one (t_s is
  // the block mean). 1 means no averaging; 10 turns 1 s samples into 10 s.
  int average_factor = 1;
};

struct PreprocessReport {
  int bias_replaced = 0;       // samples the Hampel filter replaced
  int intensity_replaced = 0;
};

// Hampel filter on one channel in place. Returns how many samples it
// replaced. Window is clipped at the ends. REQUIRES: half_window >= 1.
int HampelFilter(std::vector<double>& values, int half_window, double threshold);

// Block average, dropping an incomplete trailing block. Optional channels
// are averaged when present. REQUIRES: factor >= 1.
Record BlockAverage(const Record& record, int factor);

// Deglitch (if enabled) then average. INVALID_ARGUMENT for bad options
// (half window < 1, threshold <= 0, factor < 1).
absl::StatusOr<Record> Preprocess(const Record& record,
                                  const PreprocessOptions& options,
                                  PreprocessReport* report = nullptr);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_PREPROCESS_H_
