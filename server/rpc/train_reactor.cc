#include "server/rpc/train_reactor.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "server/rpc/event_log.h"
#include "server/rpc/proto_convert.h"
#include "server/rpc/stream_call.h"
#include "spdlog/spdlog.h"

namespace gyrocomp {
namespace {

// Training records need the three samples one feature vector takes.
constexpr std::size_t kMinTrainingSamplesPerRecord = 3;
constexpr char kProductionAlias[] = "production";

}  // namespace

TrainReactor::TrainReactor(grpc::CallbackServerContext* context, const ServiceContext& services)
    : context_(context),
      services_(services),
      open_stream_(services.metrics, ServerMetrics::Stream::kTrain),
      assembler_(services.engine->options().limits) {
  absl::StatusOr<Caller> caller = AdmitStream(services_, *context_, Permission::kTrain, &slot_);
  if (!caller.ok()) {
    std::lock_guard<std::mutex> lock(mu_);
    FinishLocked(caller.status());
    return;
  }
  caller_ = *std::move(caller);
  StartRead(&request_);
}

absl::Status TrainReactor::HandleRequest() {
  switch (request_.kind_case()) {
    case v1::TrainRequest::kSpec: {
      if (have_spec_) return absl::InvalidArgumentError("a second spec in one Train stream");
      spec_ = FromProto(request_.spec(), caller_.name);
      if (spec_.set_alias == kProductionAlias && !RoleAllows(caller_.role, Permission::kSetAlias)) {
        return absl::PermissionDeniedError(
            absl::StrCat("token \"", caller_.name, "\" has role ", RoleName(caller_.role),
                         ", which may not set the alias production"));
      }
      if (absl::Status s = services_.engine->training().CheckSpec(spec_); !s.ok()) return s;
      have_spec_ = true;
      return absl::OkStatus();
    }
    case v1::TrainRequest::kBatch:
      if (!have_spec_) {
        return absl::InvalidArgumentError("sample batch before the spec (send the spec first)");
      }
      return assembler_.Add(ViewBatch(request_.batch()));
    case v1::TrainRequest::KIND_NOT_SET:
      break;
  }
  return absl::InvalidArgumentError("TrainRequest carries neither spec nor batch");
}

void TrainReactor::OnReadDone(bool ok) {
  if (ok) {
    if (absl::Status s = HandleRequest(); !s.ok()) {
      std::lock_guard<std::mutex> lock(mu_);
      FinishLocked(s);
      return;
    }
    StartRead(&request_);
    return;
  }
  // The client half-closed (or the call broke).
  std::lock_guard<std::mutex> lock(mu_);
  if (cancelled_ || context_->IsCancelled()) {
    FinishLocked(absl::CancelledError("Train cancelled by the client"));
    return;
  }
  if (absl::Status s = StartJob(); !s.ok()) {
    FinishLocked(s);
    return;
  }
  PumpLocked();
  ArmTimerLocked();
}

absl::Status TrainReactor::StartJob() {
  if (!have_spec_) return absl::InvalidArgumentError("Train stream ended without a spec");
  absl::StatusOr<std::vector<Record>> records =
      std::move(assembler_).Finish(kMinTrainingSamplesPerRecord);
  if (!records.ok()) return records.status();
  spdlog::info("{}", LogEvent("train.start")
                         .With("serial", spec_.serial)
                         .With("records", static_cast<std::int64_t>(records->size()))
                         .With("samples", static_cast<std::int64_t>(assembler_.total_samples()))
                         .With("recipe", spec_.recipe_name)
                         .With("station", spec_.station_id)
                         .With("caller", caller_.name)
                         .With("peer", context_->peer())
                         .line());
  absl::StatusOr<std::shared_ptr<TrainingJob>> job =
      services_.engine->training().Start(spec_, *std::move(records));
  if (!job.ok()) return job.status();
  job_ = *std::move(job);
  return absl::OkStatus();
}

void TrainReactor::ArmTimerLocked() {
  // A fresh alarm per tick: an alarm is not re-armed from its own callback.
  alarm_ = std::make_unique<grpc::Alarm>();
  timer_pending_ = true;
  alarm_->Set(std::chrono::system_clock::now() + services_.poll_interval,
              [this](bool ok) { OnTimer(ok); });
}

void TrainReactor::OnTimer(bool ok) {
  std::unique_lock<std::mutex> lock(mu_);
  timer_pending_ = false;
  if (done_) {
    lock.unlock();
    delete this;
    return;
  }
  if (finished_) return;
  (void)ok;  // alarms are never cancelled; each one fires
  PumpLocked();
  if (!finished_) ArmTimerLocked();
}

// Sends what is due: the result once the job is done and one progress report
// has gone out, otherwise progress when the last one is older than
// progress_interval. One write at a time.
void TrainReactor::PumpLocked() {
  if (finished_ || write_in_flight_ || job_ == nullptr) return;
  // Every call sees at least one progress report (queued, or how far it got)
  // before its result, however fast the job was.
  const bool progress_sent = last_progress_.time_since_epoch().count() != 0;
  if (job_->done() && progress_sent) {
    const absl::StatusOr<TrainingOutcome>& outcome = job_->outcome();
    if (!outcome.ok()) {
      spdlog::warn("{}", LogEvent("train.failed")
                             .With("serial", spec_.serial)
                             .With("station", spec_.station_id)
                             .With("code", absl::StatusCodeToString(outcome.status().code()))
                             .With("message", std::string(outcome.status().message()))
                             .line());
      FinishLocked(outcome.status());
      return;
    }
    spdlog::info("{}", LogEvent("train.stored")
                           .With("serial", outcome->info.serial)
                           .With("version", outcome->info.version)
                           .With("alias", outcome->alias_set)
                           .With("station", spec_.station_id)
                           .With("elapsed_s", outcome->elapsed_s)
                           .line());
    response_.Clear();
    ToProto(*outcome, response_.mutable_result());
    write_in_flight_ = true;
    finished_ = true;
    slot_.Release();
    StartWriteAndFinish(&response_, grpc::WriteOptions(), grpc::Status::OK);
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (progress_sent && now - last_progress_ < services_.progress_interval) {
    return;
  }
  last_progress_ = now;
  response_.Clear();
  ToProto(job_->snapshot(), response_.mutable_progress());
  write_in_flight_ = true;
  StartWrite(&response_);
}

void TrainReactor::OnWriteDone(bool ok) {
  std::lock_guard<std::mutex> lock(mu_);
  write_in_flight_ = false;
  if (finished_) return;
  if (!ok) {
    // The client went away: stop the training; nothing gets stored.
    if (job_ != nullptr) job_->Cancel();
    FinishLocked(absl::CancelledError("Train stream broke while sending progress"));
    return;
  }
  PumpLocked();
}

void TrainReactor::OnCancel() {
  std::lock_guard<std::mutex> lock(mu_);
  cancelled_ = true;
  if (job_ != nullptr) {
    spdlog::info("{}", LogEvent("train.cancelled").With("serial", spec_.serial).line());
    job_->Cancel();
  }
}

void TrainReactor::FinishLocked(const absl::Status& status) {
  if (finished_) return;
  finished_ = true;
  EndStream(*this, slot_, status);
}

void TrainReactor::OnDone() {
  std::unique_lock<std::mutex> lock(mu_);
  done_ = true;
  if (job_ != nullptr) job_->Cancel();  // no-op once it is done
  // The server may be destroyed before a pending timer fires: nothing that
  // points into it (the metrics, the engine's job) is kept past this call.
  open_stream_.Close();
  job_.reset();
  // A pending timer fires within poll_interval and deletes this then. It is
  // not cancelled here: its callback takes mu_, which is held.
  if (timer_pending_) return;
  lock.unlock();
  delete this;
}

}  // namespace gyrocomp
