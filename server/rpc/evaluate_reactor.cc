#include "server/rpc/evaluate_reactor.h"

#include "server/rpc/proto_convert.h"
#include "server/rpc/stream_call.h"

namespace gyrocomp {
namespace {

// Scoring needs at least one step: three samples.
constexpr std::size_t kMinScoredSamplesPerRecord = 3;

}  // namespace

EvaluateReactor::EvaluateReactor(grpc::CallbackServerContext* context,
                                 const ServiceContext& services, v1::EvaluateResponse* response)
    : call_(context, services, ServerMetrics::Stream::kEvaluate),
      response_(response),
      assembler_(services.engine->options().limits) {
  absl::StatusOr<Caller> caller = call_.Admit(Permission::kEvaluate);
  if (!caller.ok()) {
    End(caller.status());
    return;
  }
  StartRead(&request_);
}

void EvaluateReactor::End(const absl::Status& status) { call_.End(*this, status); }

absl::Status EvaluateReactor::HandleRequest() {
  switch (request_.kind_case()) {
    case v1::EvaluateRequest::kHeader: {
      if (have_header_) return absl::InvalidArgumentError("a second header in one Evaluate stream");
      const v1::StreamHeader& header = request_.header();
      absl::StatusOr<VersionSelection> selection =
          FromProto(header.selector(), header.has_selector());
      if (!selection.ok()) return selection.status();
      absl::StatusOr<ResolvedModel> model =
          call_.services().engine->models().LoadModel(header.serial(), *selection);
      if (!model.ok()) return model.status();
      model_ = *std::move(model);
      absl::StatusOr<double> scale =
          call_.services().engine->models().ScaleFactorHzPerDegPerHour(header.serial());
      if (!scale.ok()) return scale.status();
      scale_factor_hz_per_deg_per_h_ = *scale;
      serial_ = header.serial();
      have_header_ = true;
      return absl::OkStatus();
    }
    case v1::EvaluateRequest::kBatch:
      if (!have_header_) {
        return absl::InvalidArgumentError("sample batch before the header (send the header first)");
      }
      return assembler_.Add(ViewBatch(request_.batch()));
    case v1::EvaluateRequest::KIND_NOT_SET:
      break;
  }
  return absl::InvalidArgumentError("EvaluateRequest carries neither header nor batch");
}

// Scores on the engine's evaluation pool (an Evaluate of many long
// records takes a while); the worker finishes the call.
absl::Status EvaluateReactor::StartScoring() {
  if (!have_header_) return absl::InvalidArgumentError("Evaluate stream ended without a header");
  absl::StatusOr<std::vector<Record>> records =
      std::move(assembler_).Finish(kMinScoredSamplesPerRecord);
  if (!records.ok()) return records.status();
  auto shared = std::make_shared<std::vector<Record>>(*std::move(records));
  return call_.services().engine->evaluations().Run([this, shared] {
    absl::StatusOr<Evaluation> evaluation = EvaluateModel(*model_.model, *shared);
    if (evaluation.ok()) {
      response_->set_serial(serial_);
      response_->set_version(model_.version);
      ToProto(*evaluation, scale_factor_hz_per_deg_per_h_, response_);
    }
    End(evaluation.status());  // this may be deleted from here on
  });
}

void EvaluateReactor::OnReadDone(bool ok) {
  if (!ok) {
    if (call_.context().IsCancelled()) {
      End(absl::CancelledError("Evaluate cancelled by the client"));
      return;
    }
    if (absl::Status s = StartScoring(); !s.ok()) End(s);
    return;
  }
  if (absl::Status s = HandleRequest(); !s.ok()) {
    End(s);
    return;
  }
  StartRead(&request_);
}

}  // namespace gyrocomp
