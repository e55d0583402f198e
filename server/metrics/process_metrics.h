#ifndef GYROCOMP_SERVER_METRICS_PROCESS_METRICS_H_
#define GYROCOMP_SERVER_METRICS_PROCESS_METRICS_H_

#include "server/metrics/metric_families.h"

namespace gyrocomp {

// The standard process_* families (as Prometheus' client libraries name
// them), read now from /proc (Linux): process_cpu_seconds_total,
// process_resident_memory_bytes, process_virtual_memory_bytes,
// process_open_fds, process_max_fds, process_start_time_seconds,
// process_threads. A family whose source cannot be read is left without a
// sample.
//
// Thread-safe (reads files only).
void AppendProcessMetrics(MetricFamilies& out);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_METRICS_PROCESS_METRICS_H_
