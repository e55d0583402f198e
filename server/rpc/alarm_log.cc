#include "server/rpc/alarm_log.h"

#include <string>

#include "server/rpc/event_log.h"
#include "spdlog/spdlog.h"

namespace gyrocomp {
namespace {

void Log(const StreamAlarm& alarm) {
  if (!alarm.store_error.empty()) {
    spdlog::error("{}", LogEvent("compensate.alarm_not_stored")
                            .With("serial", alarm.serial)
                            .With("error", alarm.store_error)
                            .line());
  }
  const DriftEvidence& e = alarm.event.evidence;
  const std::string line =
      LogEvent(alarm.event.raised ? "compensate.alarm" : "compensate.alarm_cleared")
          .With("serial", alarm.serial)
          .With("version", alarm.version)
          .With("alarm_id", alarm.id)
          .With("gain", e.gain)
          .With("gain_se", e.gain_se)
          .With("z", e.z)
          .With("tolerance", e.tolerance)
          .With("threshold", e.threshold)
          .With("window_start_t_s", e.window_start_t_s)
          .With("window_end_t_s", e.window_end_t_s)
          .With("blocks", static_cast<std::int64_t>(e.blocks))
          .With("peer", alarm.peer)
          .line();
  if (alarm.event.raised) {
    spdlog::warn("{}", line);
  } else {
    spdlog::info("{}", line);
  }
}

}  // namespace

std::unique_ptr<AlarmHub::Subscription> LogAlarms(AlarmHub& hub) { return hub.Subscribe("", Log); }

}  // namespace gyrocomp
