#include "server/rpc/compensate_reactor.h"

#include <optional>
#include <utility>

#include "core/base/status_macros.h"
#include "server/rpc/client_identity.h"
#include "server/rpc/event_log.h"
#include "server/rpc/proto_convert.h"
#include "server/rpc/stream_call.h"
#include "spdlog/spdlog.h"

namespace gyrocomp {

CompensateReactor::CompensateReactor(grpc::CallbackServerContext* context,
                                     const ServiceContext& services)
    : call_(context, services, ServerMetrics::Stream::kCompensate) {
  absl::StatusOr<Caller> caller = call_.Admit(Permission::kCompensate);
  if (!caller.ok()) {
    End(caller.status());
    return;
  }
  client_ = ClientIdentity(call_.context(), *caller, !call_.services().authorizer->open());
  StartRead(&request_);
}

void CompensateReactor::End(const absl::Status& status) {
  tap_ = OpenStreams::Handle();
  if (!ended_ && session_ != nullptr && session_->alarmed()) {
    call_.services().engine->alarms().StreamEnded(session_->serial());
  }
  ended_ = true;
  // Before the client sees the end: a CompareModels after it counts this stream.
  if (session_ != nullptr) session_->FlushShadow();
  call_.End(*this, status);
}

absl::Status CompensateReactor::HandleRequest() {
  switch (request_.kind_case()) {
    case v1::CompensateRequest::kHeader: {
      if (session_ != nullptr) {
        return absl::InvalidArgumentError("a second header in one Compensate stream");
      }
      const v1::StreamHeader& header = request_.header();
      absl::StatusOr<VersionSelection> selection =
          FromProto(header.selector(), header.has_selector());
      if (!selection.ok()) return selection.status();
      std::optional<VersionSelection> shadow;
      if (header.has_shadow()) {
        absl::StatusOr<VersionSelection> s = FromProto(header.shadow(), true);
        if (!s.ok()) return s.status();
        shadow = *std::move(s);
      }
      absl::StatusOr<std::unique_ptr<CompensationSession>> session =
          call_.services().engine->OpenCompensation(header.serial(), *selection,
                                                    header.allow_period_mismatch(), shadow);
      if (!session.ok()) return session.status();
      absl::StatusOr<double> scale =
          call_.services().engine->models().ScaleFactorHzPerDegPerHour(header.serial());
      if (!scale.ok()) return scale.status();
      session_ = *std::move(session);
      if (call_.services().open_streams != nullptr) {
        tap_ =
            call_.services().open_streams->Open(session_->serial(), session_->version(), client_);
      }
      spdlog::info(
          "{}", LogEvent("compensate.open")
                    .With("serial", session_->serial())
                    .With("version", session_->version())
                    .With("resolved_from", session_->resolved_from())
                    .With("shadow_version", session_->shadow() ? session_->shadow()->version() : 0)
                    .With("peer", call_.context().peer())
                    .line());
      v1::StreamOpened* opened = response_.mutable_opened();
      opened->set_serial(session_->serial());
      opened->set_version(session_->version());
      opened->set_resolved_from(session_->resolved_from());
      opened->set_recipe(session_->model().recipe);
      opened->set_sample_period_s(session_->model().sample_period_s);
      opened->set_scale_factor_hz_per_deg_per_h(*scale);
      opened->set_has_confidence(session_->model().has_confidence());
      if (const ShadowRunner* s = session_->shadow(); s != nullptr) {
        opened->set_shadow_version(s->version());
        opened->set_shadow_resolved_from(s->resolved_from());
      }
      return absl::OkStatus();
    }
    case v1::CompensateRequest::kBatch: {
      if (session_ == nullptr) {
        return absl::InvalidArgumentError("sample batch before the header (send the header first)");
      }
      const v1::SampleBatch& in = request_.batch();
      const SampleBatchView view = ViewBatch(in);
      v1::CompensatedBatch* out = response_.mutable_batch();
      const int n = in.t_s_size();
      out->set_record_index(in.record_index());
      out->mutable_t_s()->CopyFrom(in.t_s());
      out->mutable_compensated_bias_hz()->Resize(n, 0.0);
      out->mutable_predicted_drift_hz()->Resize(n, 0.0);
      out->mutable_flags()->Resize(n, 0);
      const auto size = static_cast<std::size_t>(n);
      std::span<double> sigma;
      if (session_->model().has_confidence()) {
        out->mutable_drift_sigma_hz()->Resize(n, 0.0);
        sigma = {out->mutable_drift_sigma_hz()->mutable_data(), size};
      }
      GYRO_RETURN_IF_ERROR(
          session_->Process(view, {out->mutable_compensated_bias_hz()->mutable_data(), size},
                            {out->mutable_predicted_drift_hz()->mutable_data(), size},
                            {out->mutable_flags()->mutable_data(), size}, sigma));
      call_.services().metrics->AddSamplesCompensated(n);
      PublishAlarms();
      if (tap_) {
        tap_.get()->Publish(view.t_s, view.bias_hz, {out->compensated_bias_hz().data(), size},
                            {out->flags().data(), size}, sigma);
      }
      return absl::OkStatus();
    }
    case v1::CompensateRequest::KIND_NOT_SET:
      break;
  }
  return absl::InvalidArgumentError("CompensateRequest carries neither header nor batch");
}

void CompensateReactor::PublishAlarms() {
  for (const DriftAlarmEvent& event : session_->TakeAlarmEvents()) {
    call_.services().engine->alarms().Publish(session_->serial(), session_->version(), client_,
                                              event);
    if (tap_) tap_.get()->SetAlarmed(event.raised);
  }
}

void CompensateReactor::OnReadDone(bool ok) {
  if (!ok) {
    if (call_.context().IsCancelled()) {
      End(absl::CancelledError("Compensate cancelled by the client"));
    } else if (session_ == nullptr) {
      End(absl::InvalidArgumentError("Compensate stream ended without a header"));
    } else {
      End(absl::OkStatus());
    }
    return;
  }
  if (absl::Status s = HandleRequest(); !s.ok()) {
    End(s);
    return;
  }
  StartWrite(&response_);
}

void CompensateReactor::OnWriteDone(bool ok) {
  if (!ok) {
    End(absl::CancelledError("Compensate stream broke"));
    return;
  }
  StartRead(&request_);
}

}  // namespace gyrocomp
