#ifndef GYROCOMP_LOCAL_LOCAL_COMPENSATOR_H_
#define GYROCOMP_LOCAL_LOCAL_COMPENSATOR_H_

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/live/live_compensator.h"
#include "core/live/record_cursor.h"
#include "core/model/compensator.h"
#include "core/model/model.h"
#include "local/model_info.h"
#include "local/sample_batch.h"

namespace gyrocomp {

// Compensates in-process with one model and no network: the way navigation
// software runs offline. Load a model once, from a model file
// (`gyrocomp fit`, `gyrocomp models export`, Client::ExportModel) or from the model bytes of
// Client::GetModel(..., include_model = true), then compensate records or
// live sample streams.
//
// It runs the same core code as gyrocomp-server's Compensate stream (the
// live path, core/live/live_compensator.h: intensity glitch and stuck-value
// guard, gap bridging, compensation; the batch checks of
// core/live/record_cursor.h), so for the same model and samples its output
// is bit-identical to the server's and to `gyrocomp score`'s;
// CompensateRecord() equals the stream fed the whole record.
//
// Thread safety: a LocalCompensator is immutable and may be shared by any
// number of threads; each thread opens its own Stream. Copies share the
// model.
class LocalCompensator {
 public:
  // Reads and verifies a model file (core/model/model_file.h: what
  // `gyrocomp fit` and `gyrocomp models export` write, and the bare model
  // files older `fit` builds wrote). NOT_FOUND /
  // PERMISSION_DENIED naming the path when it cannot be read; DATA_LOSS for
  // a truncated or corrupt file (checksum, metadata, model digest, model
  // bytes); FAILED_PRECONDITION for a format version this build does not
  // know.
  static absl::StatusOr<LocalCompensator> LoadExportFile(const std::string& path);
  // The same from the file's bytes (e.g. ExportedModelFile::file_bytes).
  static absl::StatusOr<LocalCompensator> FromExportFile(std::string_view file_bytes);
  // From encoded model bytes (core model codec) and the metadata that came
  // with them; DATA_LOSS / FAILED_PRECONDITION as DecodeModel. When
  // info.serial is empty it is taken from the model.
  static absl::StatusOr<LocalCompensator> FromModelBytes(std::string_view model_bytes,
                                                         ModelInfo info = {});

  // Registry metadata of the loaded version (serial, version, recipe, ...).
  const ModelInfo& info() const { return info_; }
  const Model& model() const { return *model_; }
  std::shared_ptr<const Model> shared_model() const { return model_; }

  // Compensates one whole record (a new record: drift starts at zero).
  // INVALID_ARGUMENT naming the record and sample when the record fails
  // ValidateRecord (empty, ragged, NaN/Inf, t_s not increasing).
  absl::StatusOr<Compensation> CompensateRecord(const Record& record) const;

  // A live stream with the server stream's rules: batches of record 0, 1,
  // 2, ... in order (SampleBatch); a batch with the next record index resets
  // the state. O(1) state; Process() allocates only to grow `out`.
  //
  // Not thread-safe: one per stream.
  class Stream {
   public:
    // Compensates `batch` into `out` (resized to the batch). On error
    // nothing is consumed and the stream stays where it was:
    // INVALID_ARGUMENT naming record and sample for a record index that is
    // neither the current nor the next one, an empty batch, columns of
    // different lengths, NaN/Inf, or t_s not strictly increasing within the
    // record (across batches too); FAILED_PRECONDITION for a record at
    // another sample period than the model's (unless the stream was opened
    // with allow_period_mismatch).
    absl::Status Process(const SampleBatch& batch, CompensatedBatch* out);
    absl::StatusOr<CompensatedBatch> Process(const SampleBatch& batch);

    // The per-sample path for callers that check their own samples: starts
    // a new record, or compensates the next sample of the current one (the
    // live path, so t_s is needed for gaps). flags and drift_sigma_hz, when
    // not null, get the sample's flag word and confidence (0 for a model
    // without). Never fails, never allocates.
    // REQUIRES: values finite, t_s increasing within the record.
    void StartRecord();
    StreamingCompensator::Output Step(double t_s, double bias_hz, double intensity_v,
                                      std::uint32_t* flags = nullptr,
                                      double* drift_sigma_hz = nullptr);

    // Index of the current record, -1 before the first batch.
    std::int64_t record_index() const { return record_index_; }

   private:
    friend class LocalCompensator;
    Stream(std::shared_ptr<const Model> model, bool allow_period_mismatch);

    std::unique_ptr<LiveCompensator> live_;  // large fixed buffers
    RecordCursor cursor_;
    std::int64_t record_index_ = -1;
  };
  // allow_period_mismatch: as the Compensate header's field.
  Stream OpenStream(bool allow_period_mismatch = false) const {
    return Stream(model_, allow_period_mismatch);
  }

 private:
  LocalCompensator(std::shared_ptr<const Model> model, ModelInfo info)
      : model_(std::move(model)), info_(std::move(info)) {}

  std::shared_ptr<const Model> model_;
  ModelInfo info_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_LOCAL_LOCAL_COMPENSATOR_H_
