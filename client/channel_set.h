#ifndef GYROCOMP_CLIENT_CHANNEL_SET_H_
#define GYROCOMP_CLIENT_CHANNEL_SET_H_

// Internal to gyrocomp_client: the gRPC channels of a Client.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "client/client_options.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "grpcpp/channel.h"
#include "gyrocomp/v1/compensation.grpc.pb.h"
#include "gyrocomp/v1/monitoring.grpc.pb.h"
#include "gyrocomp/v1/registry.grpc.pb.h"

namespace gyrocomp {

// One server address with its channel and stubs.
struct Endpoint {
  std::string address;
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<v1::Compensation::Stub> compensation;
  std::unique_ptr<v1::Registry::Stub> registry;
  std::unique_ptr<v1::Monitoring::Stub> monitoring;
  std::unique_ptr<grpc::health::v1::Health::Stub> health;
};

// The channels of every configured address (one each, created lazily
// connecting) and which one is preferred: the one that answered last.
// Channel arguments set keepalive (KeepaliveOptions), reconnect backoff in
// step with the RetryPolicy, and the receive size limit.
//
// Thread-safe: stubs and channels are; the preferred index is atomic.
class ChannelSet {
 public:
  // INVALID_ARGUMENT for options ValidateClientOptions rejects.
  static absl::StatusOr<std::unique_ptr<ChannelSet>> Create(const ClientOptions& options);

  std::size_t size() const { return endpoints_.size(); }
  // The k-th endpoint counted from the preferred one (k = 0 is preferred).
  Endpoint& FromPreferred(std::size_t k);
  // Remembers `endpoint` as the preferred one.
  void Prefer(const Endpoint& endpoint);

  // Waits until some endpoint's channel is READY, starting with the
  // preferred one and asking each to connect, and prefers that one.
  // UNAVAILABLE naming the addresses when none is by `deadline`.
  absl::StatusOr<Endpoint*> WaitForReady(absl::Time deadline);

  // Spends `pause` watching the preferred endpoint's channel, asking it to
  // connect, and returns early once it is READY. Better than sleeping: a
  // sync gRPC client only drives connection attempts while some thread
  // waits on the channel (otherwise only a 5 s backup poller does).
  void PauseWatchingPreferred(absl::Duration pause);

  // "127.0.0.1:50051" or "a:1, b:2" for messages.
  std::string Describe() const;

 private:
  ChannelSet() = default;

  std::vector<std::unique_ptr<Endpoint>> endpoints_;
  std::atomic<std::size_t> preferred_{0};
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_CHANNEL_SET_H_
