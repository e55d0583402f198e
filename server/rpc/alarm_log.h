#ifndef GYROCOMP_SERVER_RPC_ALARM_LOG_H_
#define GYROCOMP_SERVER_RPC_ALARM_LOG_H_

#include <memory>

#include "server/engine/alarm_hub.h"

namespace gyrocomp {

// Writes every alarm `hub` delivers to the server's log (docs/API.md
// "Monitoring service"): a `compensate.alarm` warning or a
// `compensate.alarm_cleared` info line with the evidence and the registry's
// alarm id, and a `compensate.alarm_not_stored` error line when it could not
// be stored. Logging stops when the handle is destroyed; destroy it before
// the hub.
std::unique_ptr<AlarmHub::Subscription> LogAlarms(AlarmHub& hub);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_ALARM_LOG_H_
