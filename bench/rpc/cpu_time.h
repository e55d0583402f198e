#ifndef GYROCOMP_BENCH_RPC_CPU_TIME_H_
#define GYROCOMP_BENCH_RPC_CPU_TIME_H_

#include <sys/types.h>

namespace gyrocomp::bench {

// User + system CPU seconds used so far by this process (getrusage).
double SelfCpuSeconds();

// User + system CPU seconds used so far by process `pid`, from
// /proc/<pid>/stat (clock-tick resolution, 10 ms); -1 when it cannot be read.
double ProcessCpuSeconds(pid_t pid);

// Resident set size of process `pid` in KiB (/proc/<pid>/status VmRSS);
// -1 when it cannot be read.
long ProcessRssKib(pid_t pid);

}  // namespace gyrocomp::bench

#endif  // GYROCOMP_BENCH_RPC_CPU_TIME_H_
