#ifndef GYROCOMP_CLIENT_CLI_REMOTE_INTERRUPT_H_
#define GYROCOMP_CLIENT_CLI_REMOTE_INTERRUPT_H_

namespace gyrocomp::cli {

// While alive, SIGINT and SIGTERM only set a flag (the previous handlers
// come back on destruction), so a long remote verb can end its call cleanly:
// `train` cancels the training, `compensate --follow` finishes its stream.
// One at a time; not thread-safe to construct.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  // True once a signal arrived in this scope. Async-signal-safe to set,
  // safe to read from any thread.
  static bool Interrupted();
};

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_REMOTE_INTERRUPT_H_
