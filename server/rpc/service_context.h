#ifndef GYROCOMP_SERVER_RPC_SERVICE_CONTEXT_H_
#define GYROCOMP_SERVER_RPC_SERVICE_CONTEXT_H_

#include <chrono>

#include "server/engine/client_stream_quota.h"
#include "server/engine/engine.h"
#include "server/engine/open_streams.h"
#include "server/rpc/auth.h"
#include "server/rpc/server_metrics.h"

namespace gyrocomp {

// What every service class and reactor needs: the engine, the authoriser
// and a few RPC-level settings. Owned by GyrocompServer; outlives every
// call.
struct ServiceContext {
  Engine* engine = nullptr;
  const Authorizer* authorizer = nullptr;
  ServerMetrics* metrics = nullptr;
  // Streams open per client (Train, Compensate, Evaluate together).
  ClientStreamQuota* stream_quota = nullptr;
  // Compensate streams register here for the console's Live page; may be
  // null (no tap).
  OpenStreams* open_streams = nullptr;
  // How often a Train stream looks at its job (progress goes out at least
  // every progress_interval).
  std::chrono::milliseconds poll_interval{100};
  std::chrono::milliseconds progress_interval{500};
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_SERVICE_CONTEXT_H_
