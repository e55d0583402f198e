#include "client/compensate_stream.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "client/compensate_call.h"
#include "client/grpc_status.h"
#include "client/proto_convert.h"

namespace gyrocomp {
namespace {

// Ends the call once and keeps its status. A stream whose server went
// away (UNAVAILABLE after it was open) says so plainly and how to go on.
const absl::Status& FinishCall(CompensateStream::Call& call) {
  if (!call.finished) {
    call.final_status = FromGrpcStatus(call.rw->Finish());
    call.finished = true;
    if (absl::IsUnavailable(call.final_status) && !call.address.empty()) {
      call.final_status = absl::UnavailableError(absl::StrCat(
          "the Compensate stream to gyrocomp-server ", call.address,
          " broke (the server stopped or the connection was lost: ", call.final_status.message(),
          "); batches answered so far are valid, the unanswered ones were "
          "not compensated. Open a new stream (the client moves to another "
          "reachable server) and resume from the first record not answered "
          "in full, as record 0 of the new stream."));
    }
  }
  return call.final_status;
}

}  // namespace

absl::StatusOr<std::unique_ptr<CompensateStream::Call>> OpenCompensateCall(
    const CallRunner& runner, Endpoint& endpoint, absl::Time deadline, const std::string& serial,
    const ModelSelector& selector, CompensateStreamInfo* info,
    const std::optional<ModelSelector>& shadow) {
  auto call = std::make_unique<CompensateStream::Call>();
  call->context = runner.NewContext(deadline);
  call->rw = endpoint.compensation->Compensate(call->context.get());
  v1::CompensateRequest header;
  header.mutable_header()->set_serial(serial);
  ToProto(selector, header.mutable_header()->mutable_selector());
  if (shadow.has_value()) ToProto(*shadow, header.mutable_header()->mutable_shadow());
  // A failed write means the call is already over; Finish says why.
  if (!call->rw->Write(header) || !call->rw->Read(&call->response)) {
    call->rw->WritesDone();
    absl::Status s = FinishCall(*call);
    if (s.ok()) s = absl::InternalError("server closed the Compensate stream without opening it");
    return s;
  }
  if (!call->response.has_opened()) {
    call->context->TryCancel();
    FinishCall(*call);
    return absl::InternalError("server answered the Compensate header with a batch");
  }
  const v1::StreamOpened& opened = call->response.opened();
  info->serial = opened.serial();
  info->version = opened.version();
  info->resolved_from = opened.resolved_from();
  info->recipe = opened.recipe();
  info->sample_period_s = opened.sample_period_s();
  info->scale_factor_hz_per_deg_per_h = opened.scale_factor_hz_per_deg_per_h();
  info->has_confidence = opened.has_confidence();
  info->shadow_version = opened.shadow_version();
  info->shadow_resolved_from = opened.shadow_resolved_from();
  call->address = endpoint.address;
  return call;
}

CompensateStream::CompensateStream(std::unique_ptr<Call> call, CompensateStreamInfo info)
    : call_(std::move(call)), info_(std::move(info)) {}

CompensateStream::~CompensateStream() {
  if (call_ != nullptr && !call_->finished) {
    call_->context->TryCancel();
    FinishCall(*call_);
  }
}

absl::Status CompensateStream::Write(const SampleBatch& batch) {
  if (call_->writes_done) {
    return absl::FailedPreconditionError("Write() after WritesDone() on a Compensate stream");
  }
  call_->request.Clear();
  ToProto(batch, call_->request.mutable_batch());
  if (!call_->rw->Write(call_->request)) {
    return absl::AbortedError(
        "the Compensate stream is closed; Read() or Finish() returns the "
        "reason");
  }
  return absl::OkStatus();
}

absl::Status CompensateStream::WritesDone() {
  if (call_->writes_done) return absl::OkStatus();
  call_->writes_done = true;
  call_->rw->WritesDone();
  return absl::OkStatus();
}

absl::StatusOr<CompensatedBatch> CompensateStream::Read() {
  if (call_->finished) {
    if (!call_->final_status.ok()) return call_->final_status;
    return absl::OutOfRangeError("the Compensate stream has ended");
  }
  if (!call_->rw->Read(&call_->response)) {
    const absl::Status& s = FinishCall(*call_);
    if (!s.ok()) return s;
    return absl::OutOfRangeError("the Compensate stream has ended");
  }
  if (!call_->response.has_batch()) {
    call_->context->TryCancel();
    FinishCall(*call_);
    call_->final_status = absl::InternalError("server sent a second StreamOpened");
    return call_->final_status;
  }
  return FromProto(call_->response.batch());
}

absl::StatusOr<CompensatedBatch> CompensateStream::Process(const SampleBatch& batch) {
  absl::Status written = Write(batch);
  if (!written.ok() && written.code() != absl::StatusCode::kAborted) return written;
  if (!written.ok()) {
    // The server has closed the stream: drain what it sent and report why.
    absl::Status s = Finish();
    if (s.ok()) s = absl::InternalError("the Compensate stream ended before answering a batch");
    return s;
  }
  absl::StatusOr<CompensatedBatch> answer = Read();
  if (!answer.ok() && answer.status().code() == absl::StatusCode::kOutOfRange) {
    return absl::InternalError("the Compensate stream ended before answering a batch");
  }
  if (answer.ok() && answer->size() != batch.size()) {
    return absl::InternalError(
        absl::StrCat("server answered ", answer->size(), " samples for a batch of ", batch.size()));
  }
  return answer;
}

absl::Status CompensateStream::Finish() {
  if (!call_->finished) {
    WritesDone().IgnoreError();
    while (call_->rw->Read(&call_->response)) {
    }
  }
  return FinishCall(*call_);
}

void CompensateStream::Cancel() { call_->context->TryCancel(); }

}  // namespace gyrocomp
