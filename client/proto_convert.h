#ifndef GYROCOMP_CLIENT_PROTO_CONVERT_H_
#define GYROCOMP_CLIENT_PROTO_CONVERT_H_

// Internal to gyrocomp_client: the one place client types and gyrocomp.v1
// messages are converted.

#include <cstddef>
#include <cstdint>

#include "client/evaluate_types.h"
#include "client/model_selector.h"
#include "client/registry_types.h"
#include "client/train_types.h"
#include "core/data/record.h"
#include "gyrocomp/v1/compensation.pb.h"
#include "gyrocomp/v1/registry.pb.h"
#include "gyrocomp/v1/samples.pb.h"
#include "local/sample_batch.h"
#include "proto/convert/sample_batch_proto.h"  // ToProto(SampleBatch), RecordSliceToProto

namespace gyrocomp {

void ToProto(const ModelSelector& selector, v1::VersionSelector* out);
void ToProto(const TrainSpec& spec, v1::TrainSpec* out);

CompensatedBatch FromProto(const v1::CompensatedBatch& batch);
TrainProgress FromProto(const v1::TrainProgress& progress);
TrainResult FromProto(const v1::TrainResult& result);
NoiseTerm FromProto(const v1::NoiseTerm& term);
NoiseCoefficients FromProto(const v1::NoiseCoefficients& coefficients);
EvaluatedRecord FromProto(const v1::RecordScore& score);
EvaluateResult FromProto(const v1::EvaluateResponse& response);
ScaleFactorChange FromProto(const v1::ScaleFactorEvent& event);
ModelComparison FromProto(const v1::ModelComparison& comparison);
ModelInfo FromProto(const v1::ModelInfo& info);
GyroSummary FromProto(const v1::GyroSummary& gyro);
AliasBinding FromProto(const v1::AliasInfo& alias);
AliasMove FromProto(const v1::AliasEvent& event);

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_PROTO_CONVERT_H_
