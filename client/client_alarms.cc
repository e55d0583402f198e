// Client::ListAlarms and Client::WatchAlarms (gyrocomp.v1.Monitoring).

#include <memory>

#include "client/call_runner.h"
#include "client/client.h"
#include "client/grpc_status.h"
#include "gyrocomp/v1/monitoring.grpc.pb.h"

namespace gyrocomp {
namespace {

DriftAlarmInfo FromProto(const v1::DriftAlarm& a) {
  DriftAlarmInfo out;
  out.id = a.id();
  out.at = absl::FromUnixMillis(a.at_unix_ms());
  out.serial = a.serial();
  out.version = a.version();
  out.peer = a.peer();
  out.raised = a.raised();
  DriftEvidence& e = out.evidence;
  e.window_start_t_s = a.window_start_t_s();
  e.window_end_t_s = a.window_end_t_s();
  e.blocks = a.blocks();
  e.gain = a.gain();
  e.gain_se = a.gain_se();
  e.z = a.z();
  e.tolerance = a.tolerance();
  e.threshold = a.threshold();
  e.excitation_hz = a.excitation_hz();
  e.residual_sigma_hz = a.residual_sigma_hz();
  return out;
}

}  // namespace

absl::StatusOr<std::vector<DriftAlarmInfo>> Client::ListAlarms(const std::string& serial_prefix,
                                                               int limit) {
  v1::ListAlarmsRequest request;
  request.set_serial_prefix(serial_prefix);
  request.set_limit(limit);
  v1::ListAlarmsResponse response;
  const absl::Time deadline = absl::Now() + options_.call_deadline;
  absl::Status s = runner_->Idempotent(deadline, [&](Endpoint& endpoint) {
    response.Clear();
    std::unique_ptr<grpc::ClientContext> context = runner_->NewContext(deadline);
    return FromGrpcStatus(endpoint.monitoring->ListAlarms(context.get(), request, &response));
  });
  if (!s.ok()) return s;
  std::vector<DriftAlarmInfo> out;
  for (const v1::DriftAlarm& a : response.alarms()) out.push_back(FromProto(a));
  return out;
}

absl::Status Client::WatchAlarms(const std::string& serial_prefix,
                                 const std::function<bool(const DriftAlarmInfo&)>& on_alarm,
                                 absl::Duration duration) {
  v1::WatchAlarmsRequest request;
  request.set_serial_prefix(serial_prefix);
  const absl::Time deadline =
      duration == absl::InfiniteDuration() ? absl::InfiniteFuture() : absl::Now() + duration;
  bool stopped = false;
  absl::Status s = runner_->Once(deadline, [&](Endpoint& endpoint) {
    std::unique_ptr<grpc::ClientContext> context = runner_->NewContext(deadline);
    std::unique_ptr<grpc::ClientReader<v1::DriftAlarm>> reader =
        endpoint.monitoring->WatchAlarms(context.get(), request);
    v1::DriftAlarm alarm;
    while (reader->Read(&alarm)) {
      if (!on_alarm(FromProto(alarm))) {
        stopped = true;
        context->TryCancel();
        break;
      }
    }
    return FromGrpcStatus(reader->Finish());
  });
  if (stopped) return absl::OkStatus();
  // The watch ran for its whole duration.
  if (absl::IsDeadlineExceeded(s) && duration != absl::InfiniteDuration()) {
    return absl::OkStatus();
  }
  return s;
}

}  // namespace gyrocomp
