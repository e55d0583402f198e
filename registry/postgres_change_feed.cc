#include "registry/postgres_change_feed.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <utility>

#include "absl/status/statusor.h"
#include "registry/postgres_connection.h"
#include "registry/postgres_schema.h"

namespace gyrocomp::registry_internal {
namespace {

constexpr int kPollMs = 100;

// Waits up to kPollMs for input on the connection's socket. False when the
// connection broke.
bool WaitForInput(PGconn* conn) {
  pollfd fd{PQsocket(conn), POLLIN, 0};
  if (fd.fd < 0) return false;
  const int ready = ::poll(&fd, 1, kPollMs);
  if (ready < 0) return errno == EINTR;
  if (ready == 0) return true;
  return PQconsumeInput(conn) == 1;
}

}  // namespace

PgChangeFeed::PgChangeFeed(std::string conninfo, RegistryWatcher* watcher)
    : conninfo_(std::move(conninfo)), watcher_(watcher), thread_([this] { Run(); }) {}

PgChangeFeed::~PgChangeFeed() {
  stop_ = true;
  thread_.join();
}

void PgChangeFeed::Run() {
  auto backoff = std::chrono::milliseconds(100);
  bool reported_live = false;
  while (!stop_) {
    absl::StatusOr<std::unique_ptr<PgConnection>> connection = PgConnection::Connect(conninfo_, {});
    if (connection.ok()) {
      const std::string listen = std::string("LISTEN ") + kChangeChannel;
      if ((*connection)->Exec(listen.c_str(), "listen").ok()) {
        backoff = std::chrono::milliseconds(100);
        watcher_->OnFeedState(true);
        reported_live = true;
        PGconn* conn = (*connection)->raw();
        while (!stop_ && WaitForInput(conn)) {
          while (PGnotify* note = PQnotifies(conn)) {
            absl::StatusOr<RegistryChange> change = DecodeRegistryChange(note->extra);
            PQfreemem(note);
            if (change.ok()) watcher_->OnChange(*change);
          }
        }
      }
    }
    if (stop_) break;
    if (reported_live) {
      watcher_->OnFeedState(false);
      reported_live = false;
    }
    // Sleep in short steps so a stop request is honoured quickly.
    const auto until = std::chrono::steady_clock::now() + backoff;
    while (!stop_ && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    backoff = std::min(backoff * 2, std::chrono::milliseconds(2000));
  }
}

}  // namespace gyrocomp::registry_internal
