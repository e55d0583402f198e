#ifndef GYROCOMP_CLIENT_TRAIN_TYPES_H_
#define GYROCOMP_CLIENT_TRAIN_TYPES_H_

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "client/evaluate_types.h"
#include "core/train/fit.h"

namespace gyrocomp {

// What to train (gyrocomp.v1.TrainSpec): sent once before the records.
struct TrainSpec {
  std::string serial;  // 1..64 printable ASCII characters, no spaces
  // Recipe preset ("paper", "linear", ...); empty: the server's default.
  std::string recipe;
  // Recipe field overrides as decimal text, e.g. {"max_epochs", "200"},
  // {"hidden", "5"}, {"seed", "7"}; see compensation.proto for the keys.
  std::map<std::string, std::string> recipe_options;
  std::string station_id;  // test station that recorded the data
  std::string notes;       // stored verbatim with the version
  // Alias to point at the new version on success ("candidate"); empty: none.
  // "production" needs the admin role.
  std::string set_alias;
  std::int64_t parent_version = 0;  // lineage only; 0 means none
  // The gyro's scale factor, stored with the version: Hz of beat frequency
  // per deg/h, or arcsec per pulse. At most one; 0 and 0 keep the gyro's.
  double scale_factor_hz_per_deg_per_h = 0.0;
  double arcsec_per_pulse = 0.0;
};

// Client-side upload progress, reported as batches are handed to gRPC.
struct UploadProgress {
  int records_sent = 0;  // records begun so far
  int total_records = 0;
  std::int64_t samples_sent = 0;
  std::int64_t total_samples = 0;
  bool done = false;  // every batch sent and the stream half-closed
};

// Server-side progress (gyrocomp.v1.TrainProgress), at least once a second
// while the server trains.
struct TrainProgress {
  std::string phase;                // "queued", "preprocess", "train", "select", "sweep", "store"
  int restart = 0;                  // restart or ensemble member training (0-based)
  int epoch = 0;                    // epoch of the current member
  double train_rmse_hz = 0.0;       // per-step RMSE on training samples, Hz
  double validation_rmse_hz = 0.0;  // the same on held-out samples (0: none yet)
  double elapsed_s = 0.0;           // since the server received the last record
};

// The outcome of a successful training (gyrocomp.v1.TrainResult).
struct TrainResult {
  std::string serial;
  std::int64_t version = 0;      // the new version
  std::vector<int> layer_sizes;  // e.g. {3, 5, 1}
  std::string architecture;      // e.g. "3x5x1"
  std::string recipe;
  int ensemble_size = 1;
  int epochs = 0;
  double train_rmse_hz = 0.0;    // per-step, training samples, Hz
  double test_rmse_hz = 0.0;     // per-step, held-out samples, Hz
  double heldout_ratio = 0.0;    // compensated / raw std on held-out data
  std::vector<SweepRow> sweep;   // empty when no sweep ran
  std::string data_fingerprint;  // hex SHA-256 of the raw samples
  int num_records = 0;
  std::int64_t num_samples = 0;
  int glitches_replaced = 0;
  int hops_found = 0;     // mode hops in the training records
  int modes_tracked = 0;  // modes besides the start mode the model tracks
  // Confidence calibration (TrainResult.confidence_*): 0 scale = none.
  double confidence_scale = 0.0;
  double confidence_coverage = 0.0;
  long confidence_samples = 0;
  std::string alias_set;   // empty when none
  double elapsed_s = 0.0;  // server-side training time, s
  // Family selection only (the default recipe `auto`; empty otherwise):
  // every candidate's held-out scores in the recipe's order (seconds is
  // not sent and stays 0), the spec of the one stored, and why.
  std::vector<CandidateScore> candidates;
  std::string selected;
  std::string selection_reason;
  // The stored model scored on all its training records, pooled, with the
  // noise coefficients and the gyro's scale factor (in-sample: the after
  // figures are optimistic); absent when the server did not score them.
  std::optional<EvaluatedRecord> training_score;
};

// Progress callbacks of Client::Train. Either may be empty. They are never
// called concurrently (the client serialises them), but upload progress
// comes from a sending thread and server progress from the calling thread.
// Returning false cancels the call: Train then returns CANCELLED and the
// server stores nothing.
struct TrainCallbacks {
  std::function<bool(const UploadProgress&)> on_upload;
  std::function<bool(const TrainProgress&)> on_progress;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_TRAIN_TYPES_H_
