#ifndef GYROCOMP_CLIENT_CLIENT_H_
#define GYROCOMP_CLIENT_CLIENT_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "client/alarm_types.h"
#include "client/client_options.h"
#include "client/compensate_stream.h"
#include "client/evaluate_types.h"
#include "client/model_selector.h"
#include "client/registry_types.h"
#include "client/serving_status.h"
#include "client/train_types.h"
#include "core/data/record.h"
#include "core/model/compensator.h"
#include "local/local_compensator.h"

namespace gyrocomp {

class ChannelSet;
class CallRunner;

// The C++ client of gyrocomp-server: the Compensation service (Train,
// Compensate, Evaluate) and the Registry service, with absl::Status errors.
//
// Every error is an absl::Status with the server's code and message (see
// FromGrpcStatus); the codes each call can return are listed in
// proto/gyrocomp/v1/*.proto. Client-side failures use the same codes:
// UNAVAILABLE when no server answers, DEADLINE_EXCEEDED when a deadline of
// ClientOptions passes, CANCELLED when the caller cancelled.
//
// Read-only calls (ListGyros, ListModels, GetModel, ListAliases,
// AliasHistory, ExportModel, Evaluate, whole-record CompensateRecord,
// opening a Compensate stream) retry on UNAVAILABLE with backoff across the
// configured addresses (RetryPolicy), and so does GetScaleFactor; Train,
// SetAlias, SetScaleFactor, DeleteModel and ImportModel run once, after waiting up to
// connect_timeout for a reachable server.
//
// Thread safety: a Client is safe to use from many threads at once; calls
// share the channels. Streams are per caller.
class Client {
 public:
  // Validates `options` (INVALID_ARGUMENT, see ValidateClientOptions) and
  // creates the channels. Does not connect: the first call does.
  static absl::StatusOr<std::unique_ptr<Client>> Create(ClientOptions options);
  ~Client();

  const ClientOptions& options() const { return options_; }

  // ------------------------------------------------------- Compensation

  // Trains a new model version from `records` (at least one, each valid per
  // ValidateRecord) and blocks until the server stores it. Records are sent
  // in batches of options().batch_samples samples. Errors: INVALID_ARGUMENT
  // (bad spec or samples, naming record and sample), NOT_FOUND (unknown
  // recipe or parent), RESOURCE_EXHAUSTED (limits, queue full),
  // UNAUTHENTICATED / PERMISSION_DENIED, CANCELLED when a callback returned
  // false (the server then stores nothing), UNAVAILABLE.
  absl::StatusOr<TrainResult> Train(const TrainSpec& spec, const std::vector<Record>& records,
                                    const TrainCallbacks& callbacks = {});

  // Opens a Compensate stream on the selected version. NOT_FOUND for an
  // unknown serial, version or alias. With `shadow` the server also runs
  // that version and records the comparison (CompareModels); the answers
  // are the selected version's. NOT_FOUND for an unknown shadow,
  // INVALID_ARGUMENT when it is the selected version, FAILED_PRECONDITION
  // when its sample period differs.
  absl::StatusOr<std::unique_ptr<CompensateStream>> OpenCompensateStream(
      const std::string& serial, const ModelSelector& selector = {},
      const std::optional<ModelSelector>& shadow = std::nullopt);

  // Compensates one whole record over a stream of its own (a blocking
  // convenience around OpenCompensateStream). `info`, when given, receives
  // the version that served it. INVALID_ARGUMENT for a bad record.
  absl::StatusOr<Compensation> CompensateRecord(const std::string& serial,
                                                const ModelSelector& selector, const Record& record,
                                                CompensateStreamInfo* info = nullptr);

  // Scores the selected version on `records` (each preprocessed with the
  // model's stored preprocessing, like `gyrocomp score`).
  absl::StatusOr<EvaluateResult> Evaluate(const std::string& serial, const ModelSelector& selector,
                                          const std::vector<Record>& records);

  // ------------------------------------------------------------ Registry

  absl::StatusOr<GyroPage> ListGyros(const PageOptions& page = {});
  // Every gyro, following pages.
  absl::StatusOr<std::vector<GyroSummary>> ListAllGyros();
  // Versions of one gyro, newest first. NOT_FOUND for an unknown serial.
  absl::StatusOr<ModelPage> ListModels(const std::string& serial, const PageOptions& page = {});
  absl::StatusOr<std::vector<ModelInfo>> ListAllModels(const std::string& serial);
  // One version's metadata and aliases; with include_model its encoded
  // model too (for LocalCompensator::FromModelBytes).
  absl::StatusOr<ModelDetails> GetModel(const std::string& serial,
                                        const ModelSelector& selector = {},
                                        bool include_model = false);
  // Points `alias` at `version`. With expected_version, only if the alias
  // currently points there (0: must not exist yet), else
  // FAILED_PRECONDITION. Admin only (PERMISSION_DENIED).
  absl::StatusOr<AliasMove> SetAlias(const std::string& serial, const std::string& alias,
                                     std::int64_t version,
                                     std::optional<std::int64_t> expected_version = std::nullopt);
  absl::StatusOr<std::vector<AliasBinding>> ListAliases(const std::string& serial);
  // Moves of `alias` (all aliases when empty), oldest first.
  absl::StatusOr<std::vector<AliasMove>> AliasHistory(const std::string& serial,
                                                      const std::string& alias = "");
  // FAILED_PRECONDITION while an alias points at the version. Admin only.
  absl::Status DeleteModel(const std::string& serial, std::int64_t version);
  absl::StatusOr<ExportedModelFile> ExportModel(const std::string& serial,
                                                const ModelSelector& selector = {});
  // Stores an export file as the next version of `serial`. DATA_LOSS for a
  // corrupt file, INVALID_ARGUMENT when it belongs to another serial. Admin
  // only.
  absl::StatusOr<ImportResult> ImportModel(const std::string& serial, const std::string& file_bytes,
                                           const std::string& set_alias = "");

  // Sets the gyro's scale factor (Hz of beat frequency per deg/h, or the
  // reciprocal arcsec per pulse: give exactly one, the other 0), or clears
  // it with both 0 and clear = true; the change is recorded in its history.
  // INVALID_ARGUMENT for a bad value, NOT_FOUND for an unknown serial.
  // Admin or station.
  absl::StatusOr<ScaleFactorChange> SetScaleFactor(const std::string& serial,
                                                   double hz_per_deg_per_h,
                                                   double arcsec_per_pulse = 0.0,
                                                   bool clear = false);
  // The gyro's scale factor and its history. NOT_FOUND for an unknown
  // serial.
  absl::StatusOr<GyroScaleFactor> GetScaleFactor(const std::string& serial);

  // -------------------------------------------------------------- Alarms

  // The server's latest drift alarms of serials starting with
  // serial_prefix, newest first, at most `limit` (1..1000; 0: 100).
  // Station or admin.
  absl::StatusOr<std::vector<DriftAlarmInfo>> ListAlarms(const std::string& serial_prefix = "",
                                                         int limit = 0);
  // Calls on_alarm for every drift alarm raised or cleared from now on
  // whose serial starts with serial_prefix, until on_alarm returns false,
  // `duration` has passed (both OK) or the stream fails (its status).
  // Station or admin.
  absl::Status WatchAlarms(const std::string& serial_prefix,
                           const std::function<bool(const DriftAlarmInfo&)>& on_alarm,
                           absl::Duration duration = absl::InfiniteDuration());
  // The shadow comparisons Compensate streams accumulated for the gyro (all
  // replicas), only those whose shadow is the version `shadow` selects now
  // when given. NOT_FOUND for an unknown serial or shadow.
  absl::StatusOr<std::vector<ModelComparison>> CompareModels(
      const std::string& serial, const std::optional<ModelSelector>& shadow = std::nullopt);

  // -------------------------------------------------------------- Health

  // The standard health service's Check of `service` (a full service name
  // such as "gyrocomp.v1.Compensation"; empty: the server as a whole),
  // retried on UNAVAILABLE like the read-only calls. Needs no token.
  // NOT_FOUND for a service the server does not know, UNAVAILABLE when no
  // server answers, DEADLINE_EXCEEDED after call_deadline.
  absl::StatusOr<ServingStatus> CheckHealth(const std::string& service = "");

  // GetModel(include_model) then LocalCompensator::FromModelBytes: fetch a
  // model once, compensate offline from then on.
  absl::StatusOr<LocalCompensator> FetchLocalCompensator(const std::string& serial,
                                                         const ModelSelector& selector = {});

 private:
  Client(ClientOptions options, std::unique_ptr<ChannelSet> channels);

  ClientOptions options_;
  std::unique_ptr<ChannelSet> channels_;
  std::unique_ptr<CallRunner> runner_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_CLIENT_H_
