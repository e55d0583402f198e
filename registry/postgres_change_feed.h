#ifndef GYROCOMP_REGISTRY_POSTGRES_CHANGE_FEED_H_
#define GYROCOMP_REGISTRY_POSTGRES_CHANGE_FEED_H_

// The PostgreSQL registry's change feed: one thread with its own
// connection that LISTENs on the registry's channel and hands each
// notification (sent by the writers inside their transactions, so only
// committed changes arrive, in commit order) to a RegistryWatcher. When the
// connection breaks it reports OnFeedState(false), reconnects with backoff
// (0.1 s doubling to 2 s) and reports OnFeedState(true) once listening
// again. Internal to the registry library.

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "registry/registry_change.h"

namespace gyrocomp::registry_internal {

class PgChangeFeed {
 public:
  // Starts the thread. REQUIRES: watcher outlives the feed.
  PgChangeFeed(std::string conninfo, RegistryWatcher* watcher);
  // Stops and joins the thread (within about 0.1 s).
  ~PgChangeFeed();
  PgChangeFeed(const PgChangeFeed&) = delete;
  PgChangeFeed& operator=(const PgChangeFeed&) = delete;

 private:
  void Run();

  const std::string conninfo_;
  RegistryWatcher* const watcher_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: starts after the members above exist
};

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_POSTGRES_CHANGE_FEED_H_
