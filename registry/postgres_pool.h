#ifndef GYROCOMP_REGISTRY_POSTGRES_POOL_H_
#define GYROCOMP_REGISTRY_POSTGRES_POOL_H_

// Hands out connections to one PostgreSQL database: an idle one when there
// is one, otherwise a fresh one (with the registry's statements prepared).
// Keeps at most max_idle idle; broken connections are dropped on return.
// Internal to the registry library. Thread-safe.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "registry/postgres_connection.h"

namespace gyrocomp::registry_internal {

class PgPool {
 public:
  // A connection on loan; returns it to the pool when destroyed.
  class Lease {
   public:
    Lease(PgPool* pool, std::unique_ptr<PgConnection> connection)
        : pool_(pool), connection_(std::move(connection)) {}
    Lease(Lease&& other) noexcept = default;
    Lease& operator=(Lease&& other) noexcept = default;
    ~Lease();

    PgConnection& operator*() { return *connection_; }
    PgConnection* operator->() { return connection_.get(); }

   private:
    PgPool* pool_;
    std::unique_ptr<PgConnection> connection_;
  };

  PgPool(std::string conninfo, std::vector<PgStatement> statements, int max_idle);

  // Errors of PgConnection::Connect.
  absl::StatusOr<Lease> Acquire();
  // Closes the idle connections (after the server restarted, say).
  void DropIdle();

 private:
  void Release(std::unique_ptr<PgConnection> connection);

  const std::string conninfo_;
  const std::vector<PgStatement> statements_;
  const std::size_t max_idle_;
  std::mutex mu_;
  std::vector<std::unique_ptr<PgConnection>> idle_;  // guarded by mu_
};

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_POSTGRES_POOL_H_
