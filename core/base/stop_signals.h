#ifndef GYROCOMP_CORE_BASE_STOP_SIGNALS_H_
#define GYROCOMP_CORE_BASE_STOP_SIGNALS_H_

#include <signal.h>

namespace gyrocomp {

// SIGINT and SIGTERM as a long-running program's stop request, taken by its
// main thread alone: construct it first in main(), before any thread
// exists, so every thread inherits the blocked mask; then Wait() where the
// program should stop.
class StopSignals {
 public:
  // Blocks SIGINT and SIGTERM in the calling thread (pthread_sigmask), and
  // so in every thread it starts from now on.
  StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // Waits until SIGINT or SIGTERM arrives (sigwait); returns which.
  int Wait();

 private:
  sigset_t signals_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_BASE_STOP_SIGNALS_H_
