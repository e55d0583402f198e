#ifndef GYROCOMP_SERVER_RPC_PROTO_CONVERT_H_
#define GYROCOMP_SERVER_RPC_PROTO_CONVERT_H_

// The one place where gyrocomp.v1 messages and engine/registry types meet.

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "core/live/evaluate.h"
#include "gyrocomp/v1/compensation.pb.h"
#include "gyrocomp/v1/monitoring.pb.h"
#include "gyrocomp/v1/registry.pb.h"
#include "gyrocomp/v1/samples.pb.h"
#include "registry/model_registry.h"
#include "server/engine/engine.h"
#include "server/engine/sample_batch.h"
#include "server/engine/training_job.h"
#include "server/engine/version_selection.h"

namespace gyrocomp {

// A view of the message's columns (valid while the message lives).
SampleBatchView ViewBatch(const v1::SampleBatch& batch);

// Unset selector: the alias "production". INVALID_ARGUMENT for latest=false.
absl::StatusOr<VersionSelection> FromProto(const v1::VersionSelector& selector, bool has_selector);

// The spec as the engine takes it; `actor` is the caller's name.
TrainingSpec FromProto(const v1::TrainSpec& spec, const std::string& actor);

void ToProto(const TrainingJob::Snapshot& snapshot, v1::TrainProgress* out);
void ToProto(const TrainingOutcome& outcome, v1::TrainResult* out);

// Every RecordScore carries the gyro's scale factor (Hz per deg/h; 0 when
// it has none).
void ToProto(const Evaluation& evaluation, double scale_factor_hz_per_deg_per_h,
             v1::EvaluateResponse* out);

void ToProto(const ModelVersionInfo& info, v1::ModelInfo* out);
void ToProto(const GyroInfo& info, v1::GyroSummary* out);
void ToProto(const AliasEvent& event, v1::AliasEvent* out);
void ToProto(const AliasInfo& info, v1::AliasInfo* out);
void ToProto(const ScaleFactorEvent& event, v1::ScaleFactorEvent* out);
void ToProto(const StreamAlarm& alarm, v1::DriftAlarm* out);
// A stored comparison as CompareModels answers it (Summarize).
void ToProto(const ShadowComparison& comparison, v1::ModelComparison* out);

// The value a SetScaleFactorRequest asks for: Hz per deg/h, or nullopt for
// clear. INVALID_ARGUMENT unless exactly one of its three is given, or for a
// value that is not finite and > 0.
absl::StatusOr<std::optional<double>> ScaleFactorFromProto(
    const v1::SetScaleFactorRequest& request);

PageRequest FromProto(const v1::PageRequest& page);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_PROTO_CONVERT_H_
