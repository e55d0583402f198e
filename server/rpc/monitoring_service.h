#ifndef GYROCOMP_SERVER_RPC_MONITORING_SERVICE_H_
#define GYROCOMP_SERVER_RPC_MONITORING_SERVICE_H_

#include "gyrocomp/v1/monitoring.grpc.pb.h"
#include "server/rpc/service_context.h"

namespace gyrocomp {

// gyrocomp.v1.Monitoring: the drift alarms of the Compensate streams, from
// the engine's AlarmHub. WatchAlarms streams every later alarm matching the
// serial prefix (this server's, and those other servers on the same
// registry stored: AlarmHub::Scope::kFleet) until the client cancels or the
// server stops; ListAlarms
// answers the registry's. Both need Permission::kWatchAlarms.
//
// Thread-safe.
class MonitoringService final : public v1::Monitoring::CallbackService {
 public:
  explicit MonitoringService(const ServiceContext& services) : services_(services) {}

  grpc::ServerWriteReactor<v1::DriftAlarm>* WatchAlarms(
      grpc::CallbackServerContext* context, const v1::WatchAlarmsRequest* request) override;
  grpc::ServerUnaryReactor* ListAlarms(grpc::CallbackServerContext* context,
                                       const v1::ListAlarmsRequest* request,
                                       v1::ListAlarmsResponse* response) override;

 private:
  ServiceContext services_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_MONITORING_SERVICE_H_
