#include "client/cli/remote_interrupt.h"

#include <signal.h>

#include <atomic>

namespace gyrocomp::cli {
namespace {

std::atomic<bool> g_interrupted{false};
struct sigaction g_old_int;
struct sigaction g_old_term;

void OnSignal(int) { g_interrupted.store(true); }

}  // namespace

InterruptScope::InterruptScope() {
  g_interrupted.store(false);
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

bool InterruptScope::Interrupted() { return g_interrupted.load(); }

}  // namespace gyrocomp::cli
