#ifndef GYROCOMP_SERVER_ENGINE_CLIENT_STREAM_QUOTA_H_
#define GYROCOMP_SERVER_ENGINE_CLIENT_STREAM_QUOTA_H_

#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include "absl/status/statusor.h"

namespace gyrocomp {

// The most streams (Train, Compensate and Evaluate calls together) one
// client may have open at a time, so that one client cannot take every
// thread, buffer and training slot of the server. A client is whatever
// identity string the caller gives (server/rpc/client_identity.h decides:
// the token's name, else the client certificate's CN, else the peer's
// address).
//
// Thread-safe. A Slot must not outlive the quota that issued it.
class ClientStreamQuota {
 public:
  // One open stream of one client, counted from Acquire until Release() or
  // destruction, whichever comes first. Movable, not copyable.
  class Slot {
   public:
    Slot() = default;
    ~Slot() { Release(); }
    Slot(Slot&& other) noexcept;
    Slot& operator=(Slot&& other) noexcept;
    Slot(const Slot&) = delete;
    Slot& operator=(const Slot&) = delete;

    // Gives the slot back (no-op when it holds none). Idempotent.
    void Release();
    bool held() const { return quota_ != nullptr; }

   private:
    friend class ClientStreamQuota;
    Slot(ClientStreamQuota* quota, std::string client)
        : quota_(quota), client_(std::move(client)) {}
    ClientStreamQuota* quota_ = nullptr;
    std::string client_;
  };

  // REQUIRES: max_streams_per_client >= 1.
  explicit ClientStreamQuota(std::int64_t max_streams_per_client)
      : max_streams_per_client_(max_streams_per_client) {}

  // A slot for one more stream of `client`. RESOURCE_EXHAUSTED naming the
  // client, the limit's setting and its value when the client already has
  // max_streams_per_client open.
  absl::StatusOr<Slot> Acquire(const std::string& client);

  // Streams `client` has open now.
  std::int64_t open(const std::string& client) const;
  std::int64_t max_streams_per_client() const { return max_streams_per_client_; }

 private:
  void Release(const std::string& client);

  const std::int64_t max_streams_per_client_;
  mutable std::mutex mu_;
  std::map<std::string, std::int64_t> open_;  // only clients with open > 0
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_CLIENT_STREAM_QUOTA_H_
