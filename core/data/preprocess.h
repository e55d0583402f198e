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
  //
  // Defaults: a small window estimates MAD poorly and then flags clean
  // samples. Over 60 simulated records (three scenarios, 10 times the default
  // glitch rate, 312000 samples per channel pair): half window 5 / threshold
  // 4 caught 868 of 872 glitches but also replaced 1809 clean samples
  // (0.58 %); half window 15 / threshold 5 caught 866 and replaced 39
  // (0.013 %). On pure Gaussian noise the latter replaces ~0.03 %.
  bool deglitch = true;
  int hampel_half_window = 15;
  double hampel_threshold = 5.0;
  // Block-average every `average_factor` consecutive samples into one (t_s is
  // the block mean). 1 means no averaging; 10 turns 1 s samples into 10 s.
  int average_factor = 1;
};

struct PreprocessReport {
  int bias_replaced = 0;  // samples the Hampel filter replaced
  int intensity_replaced = 0;
};

// Largest accepted hampel_half_window: the filter costs O(n * window), and
// options arrive from the wire.
inline constexpr int kMaxHampelHalfWindow = 1000;

// Hampel filter on one channel in place. Returns how many samples it
// replaced. For each i the window is values[i - h .. i + h] of the *input*
// (clipped at the ends, so it is shorter there; an even-sized window's median
// is the mean of its two middle values); with m its median and
// MAD = median |values[j] - m|, values[i] becomes m when
//   |values[i] - m| > threshold * 1.4826 * MAD
// (1.4826 * MAD estimates sigma for Gaussian noise). A window whose majority
// is one identical value has MAD = 0, so any other value there is replaced.
// REQUIRES: half_window >= 1, threshold > 0, values finite.
int HampelFilter(std::vector<double>& values, int half_window, double threshold);

// Block average: output sample k is the mean of input samples
// [k * factor, (k + 1) * factor) in every channel, t_s included; an
// incomplete trailing block is dropped. Optional channels are averaged when
// present. The name is kept. REQUIRES: factor >= 1.
Record BlockAverage(const Record& record, int factor);

// Deglitch (if enabled; bias_hz and intensity_v only) then average.
// INVALID_ARGUMENT for bad options (half window < 1 or above
// kMaxHampelHalfWindow, threshold not finite or <= 0, factor < 1) and when
// the record has fewer samples than one averaging block. The record is
// assumed valid (ValidateRecord); t_s stays strictly increasing.
// `report`, when given, receives the replacement counts.
absl::StatusOr<Record> Preprocess(const Record& record, const PreprocessOptions& options,
                                  PreprocessReport* report = nullptr);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_PREPROCESS_H_
