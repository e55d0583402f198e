#ifndef GYROCOMP_CORE_TRAIN_FIT_H_
#define GYROCOMP_CORE_TRAIN_FIT_H_

#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/model/model.h"
#include "core/train/recipe.h"
#include "core/train/validation_trace.h"

namespace gyrocomp {

// Progress of a running fit, reported at least once a second while it runs.
struct FitProgress {
  std::string phase;  // "preprocess", "train", "select", "sweep"
  int restart = 0;    // which restart / ensemble member
  int epoch = 0;
  double train_rmse_hz = 0.0;       // per-step RMSE on training samples, Hz
  double validation_rmse_hz = 0.0;  // on validation samples (0 if none)
};

struct FitHooks {
  // Called from the fitting thread; must be cheap.
  std::function<void(const FitProgress&)> on_progress;
  // Polled between epochs; returning true aborts with CANCELLED.
  std::function<bool()> cancelled;
};

// One row of an architecture sweep (SEED-METHOD Table 1).
struct SweepRow {
  std::vector<int> hidden;  // e.g. {5} or {2, 3}
  double train_rmse_hz = 0.0;
  double test_rmse_hz = 0.0;
  double heldout_ratio = 0.0;  // compensated std / raw std on test
};

// One record's held-out score at training time: the figures the report's
// validation_ratio pools, record by record.
struct HeldOutRecordScore {
  std::string name;      // the record's name (its tail's, for a held-out tail)
  int index = 0;         // 0-based position among the scored records
  long num_samples = 0;  // samples scored
  double std_before_hz = 0.0;
  double std_after_hz = 0.0;
  double ratio = 0.0;  // std_after_hz / std_before_hz
};

// What the held-out records of a report are (FitReport::heldout_basis).
inline constexpr char kHeldOutTails[] = "tail";          // each record's held-out tail
inline constexpr char kHeldOutWhole[] = "whole_record";  // leave-one-record-out
inline constexpr char kHeldOutTraining[] = "training";   // no tail was long enough: in-sample

// One candidate of a family selection (family_select.h), as the report
// lists it.
struct CandidateScore {
  std::string recipe;  // the candidate's spec, e.g. "oe:hop_tracking=0"
  // Its leave-one-record-out scores on the live path: the pooled held-out
  // ratio, and the selection score (geometric mean of the records' ratios:
  // every record counts the same, whatever its raw spread).
  double heldout_ratio = 0.0;
  double selection_score = 0.0;
  double worst_record_ratio = 0.0;
  // Worse than no compensation on the held-out records (heldout_ratio or
  // selection_score >= 1): never chosen over one that is not (the rule).
  bool rejected = false;
  double seconds = 0.0;  // wall time of its fit and held-out scoring
};

struct FitReport {
  std::string recipe;
  std::vector<int> layer_sizes;  // of the (first) network, e.g. {3,5,1}
  int ensemble_size = 1;
  int epochs = 0;                   // of the selected member
  double train_rmse_hz = 0.0;       // per-step, Hz
  double validation_rmse_hz = 0.0;  // per-step on held-out samples, Hz
  double validation_ratio = 0.0;    // compensated std ratio on held-out data
  int glitches_replaced = 0;
  int hops_found = 0;     // mode hops in the training records (hop tracking)
  int modes_tracked = 0;  // modes besides the start mode the model knows
  int num_records = 0;
  long num_samples = 0;
  std::string data_fingerprint;  // hex SHA-256 of the raw training data
  // Confidence calibration (core/train/confidence.h), for an ensemble of at
  // least 2: Model::confidence_scale, the share of held-out drift errors
  // within +-1 sigma at that scale (its cross-validated level, at least
  // 68.27 %), and how many held-out samples it was fitted on (the
  // leave-one-record-out live runs when the recipe holds records out
  // whole, else the selection records through the live path).
  double confidence_scale = 0.0;
  double confidence_coverage = 0.0;
  long confidence_samples = 0;
  // validation_ratio record by record, from the same scoring, always on the
  // live path: with records held out whole, each raw record compensated by
  // the chosen members solved without it (heldout_live.h LeaveOneOutLive,
  // as EvaluateModel scores it); otherwise each selection record (held-out
  // tails, or the training records when none could be held out) through the
  // live path and scored as `gyrocomp score` does.
  // The dof-weighted pool of std_before_hz / std_after_hz over these
  // (weights num_samples - 1) is validation_ratio.
  std::string heldout_basis;  // kHeldOutTails, kHeldOutWhole or kHeldOutTraining
  std::vector<HeldOutRecordScore> heldout_records;
  // The first kMaxTracedRecords of heldout_records as the live path ran
  // them, decimated, with their Allan curves (validation_trace.h), from the
  // same runs that gave their scores.
  std::vector<ValidationTrace> validation_traces;
  // Family selection only (Recipe::candidates; empty otherwise): every
  // candidate in the recipe's order, the one stored (its spec; the other
  // fields above are its fit's) and why, in one sentence.
  std::vector<CandidateScore> candidates;
  std::string selected;
  std::string selection_reason;
};

struct FitResult {
  Model model;
  FitReport report;
};

// Trains a model for `serial` on `records` with `recipe`: validates records,
// preprocesses, fits the normaliser on the training records, builds
// features, trains (restarts / ensemble as the recipe says), selects by the
// held-out compensated std ratio and reports per-step RMSE beside it.
// INVALID_ARGUMENT for bad records or too few samples (message names the
// record and sample); CANCELLED when hooks.cancelled() returned true.
// Deterministic: same records and recipe (including its seed) give a
// bit-identical model.
absl::StatusOr<FitResult> Fit(const std::string& serial, const std::vector<Record>& records,
                              const Recipe& recipe, const FitHooks& hooks = {});

// Hex SHA-256 over the raw samples of the records (bit patterns of t_s,
// bias_hz, intensity_v, record boundaries). Independent of names.
std::string FingerprintRecords(const std::vector<Record>& records);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_FIT_H_
