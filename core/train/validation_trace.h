#ifndef GYROCOMP_CORE_TRAIN_VALIDATION_TRACE_H_
#define GYROCOMP_CORE_TRAIN_VALIDATION_TRACE_H_

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/metrics/score.h"

namespace gyrocomp {

// What one held-out record looked like at training time, small enough to
// keep in the training report (FitReport::validation_traces) so the model
// card can plot it without the data: the series the held-out score was
// computed from, decimated, and that score's Allan curves.
//
// Series (all the same length, points <= TracePointsPerRecord(...)): the
// record's n samples cut into consecutive blocks of k =
// ceil(n / max_points) samples (the last block may be shorter), and per
// block the mean, summed in sample order and divided by the block's count,
// of
//   t_s                  the sample times, s,
//   bias_hz              the bias the live path was fed (the record as
//                        scored: the preprocessed held-out tail, or the raw
//                        record held out whole), Hz,
//   compensated_bias_hz  what the live path answered for it (RunLive, the
//                        Compensate stream's output, before the scoring
//                        deglitch), Hz,
//   predicted_drift_hz   the live path's predicted drift D_t, Hz,
// each mean then rounded to kTraceDigits significant digits (RoundForTrace)
// so the report stores exactly these numbers. A block mean keeps the drift
// and a mode hop's step (spread over one block) and averages the white
// noise away; the std of the samples is the held-out table's.
// Allan curves: the held-out score's overlapping Allan deviation
// (RecordScore::adev_before / adev_after: on the scoring-deglitched series
// of the whole record, octave taus), tau_s and the two deviations in Hz,
// rounded the same way.
struct ValidationTrace {
  std::string name;              // as the record's HeldOutRecordScore
  int index = 0;                 // as the record's HeldOutRecordScore
  std::int64_t num_samples = 0;  // n: samples of the scored record
  int samples_per_point = 1;     // k
  std::vector<double> t_s;
  std::vector<double> bias_hz;
  std::vector<double> compensated_bias_hz;
  std::vector<double> predicted_drift_hz;
  std::vector<double> tau_s;
  std::vector<double> adev_before_hz;
  std::vector<double> adev_after_hz;
};

// The bounds that keep a report small: the first kMaxTracedRecords held-out
// records are traced (the others are in the held-out table only), each with
// at most kMaxTracePointsPerRecord points and all of them together with at
// most kTracePointBudget.
inline constexpr int kMaxTracedRecords = 8;
inline constexpr int kMaxTracePointsPerRecord = 250;
inline constexpr int kTracePointBudget = 1000;
inline constexpr int kTraceDigits = 7;

// Points per record when `scored_records` records are scored:
// min(kMaxTracePointsPerRecord, kTracePointBudget / traced) with traced =
// min(scored_records, kMaxTracedRecords) (at least 1).
int TracePointsPerRecord(std::size_t scored_records);

// v rounded to kTraceDigits significant digits (the nearest double to its
// shortest decimal form, so JSON holds it exactly); non-finite values as
// they are.
double RoundForTrace(double v);

// Appends the trace of scored record `index` (0-based, of
// `scored_records`) to *traces when index < kMaxTracedRecords; nothing
// when traces is null. The four spans are the record's samples and the
// live path's outputs (same length n >= 1), `score` its held-out score.
void KeepValidationTrace(std::size_t index, std::size_t scored_records, const std::string& name,
                         std::span<const double> t_s, std::span<const double> bias_hz,
                         std::span<const double> compensated_bias_hz,
                         std::span<const double> predicted_drift_hz, const RecordScore& score,
                         std::vector<ValidationTrace>* traces);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_VALIDATION_TRACE_H_
