#include "server/rpc/monitoring_service.h"

#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include "absl/strings/str_cat.h"
#include "server/rpc/proto_convert.h"
#include "server/rpc/status_mapping.h"

namespace gyrocomp {
namespace {

// One WatchAlarms call: alarms arrive from the hub's writer thread (this
// server's and, through the registry, the other replicas') and go out one
// write at a time, in order.
class WatchAlarmsReactor final : public grpc::ServerWriteReactor<v1::DriftAlarm> {
 public:
  void Start(AlarmHub& hub, const std::string& prefix) {
    // Every server's alarms on the registry this one shares (replicas).
    subscription_ = hub.Subscribe(
        prefix, [this](const StreamAlarm& a) { Enqueue(a); }, AlarmHub::Scope::kFleet);
  }

  void Refuse(const absl::Status& status) {
    std::lock_guard<std::mutex> lock(mu_);
    FinishLocked(ToGrpcStatus(status));
  }

  void OnWriteDone(bool ok) override {
    std::lock_guard<std::mutex> lock(mu_);
    writing_ = false;
    if (!ok) {
      FinishLocked(grpc::Status(grpc::StatusCode::CANCELLED, "WatchAlarms stream broke"));
      return;
    }
    queue_.pop_front();
    if (finish_pending_) {
      FinishLocked(finish_status_);
    } else {
      WriteNextLocked();
    }
  }

  void OnCancel() override {
    std::lock_guard<std::mutex> lock(mu_);
    const grpc::Status cancelled(grpc::StatusCode::CANCELLED, "WatchAlarms cancelled");
    if (writing_) {
      finish_pending_ = true;
      finish_status_ = cancelled;
    } else {
      FinishLocked(cancelled);
    }
  }

  void OnDone() override {
    subscription_.reset();  // waits for a callback that is running
    delete this;
  }

 private:
  void Enqueue(const StreamAlarm& alarm) {
    std::lock_guard<std::mutex> lock(mu_);
    if (finished_) return;
    ToProto(alarm, &queue_.emplace_back());
    WriteNextLocked();
  }
  void WriteNextLocked() {
    if (writing_ || finished_ || queue_.empty()) return;
    writing_ = true;
    StartWrite(&queue_.front());
  }
  void FinishLocked(const grpc::Status& status) {
    if (finished_) return;
    finished_ = true;
    Finish(status);
  }

  std::mutex mu_;
  std::deque<v1::DriftAlarm> queue_;  // front: the write in flight
  bool writing_ = false;
  bool finished_ = false;
  bool finish_pending_ = false;
  grpc::Status finish_status_;
  std::unique_ptr<AlarmHub::Subscription> subscription_;
};

}  // namespace

grpc::ServerWriteReactor<v1::DriftAlarm>* MonitoringService::WatchAlarms(
    grpc::CallbackServerContext* context, const v1::WatchAlarmsRequest* request) {
  auto* reactor = new WatchAlarmsReactor();
  absl::StatusOr<Caller> caller = services_.authorizer->Check(*context, Permission::kWatchAlarms);
  if (caller.ok()) {
    reactor->Start(services_.engine->alarms(), request->serial_prefix());
  } else {
    reactor->Refuse(caller.status());
  }
  return reactor;
}

grpc::ServerUnaryReactor* MonitoringService::ListAlarms(grpc::CallbackServerContext* context,
                                                        const v1::ListAlarmsRequest* request,
                                                        v1::ListAlarmsResponse* response) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  absl::StatusOr<Caller> caller = services_.authorizer->Check(*context, Permission::kWatchAlarms);
  absl::Status status = caller.status();
  if (status.ok() && (request->limit() < 0 || request->limit() > 1000)) {
    status = absl::InvalidArgumentError(
        absl::StrCat("ListAlarms limit ", request->limit(), " is outside 0..1000"));
  }
  if (status.ok()) {
    absl::StatusOr<std::vector<StreamAlarm>> alarms = services_.engine->alarms().Recent(
        request->serial_prefix(), request->limit() == 0 ? 100 : request->limit());
    status = alarms.status();
    if (alarms.ok()) {
      for (const StreamAlarm& a : *alarms) ToProto(a, response->add_alarms());
    }
  }
  reactor->Finish(ToGrpcStatus(status));
  return reactor;
}

}  // namespace gyrocomp
