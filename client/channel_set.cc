#include "client/channel_set.h"

#include <algorithm>
#include <random>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "grpcpp/create_channel.h"
#include "grpcpp/security/credentials.h"
#include "grpcpp/support/channel_arguments.h"

namespace gyrocomp {
namespace {

int Millis(absl::Duration d) {
  const std::int64_t ms = absl::ToInt64Milliseconds(d);
  return static_cast<int>(std::clamp<std::int64_t>(ms, 1, 1 << 30));
}

grpc::ChannelArguments MakeArguments(const ClientOptions& options) {
  grpc::ChannelArguments args;
  args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, Millis(options.keepalive.time));
  args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, Millis(options.keepalive.timeout));
  args.SetInt(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS,
              options.keepalive.permit_without_calls ? 1 : 0);
  // Keep pinging on a call that sends no data for a long time (a training
  // the client waits for, a bench paused between records): by default gRPC
  // stops after two pings without data.
  args.SetInt(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  // Reconnect attempts on the same schedule as call retries, so a server
  // that starts late is found by the next retry rather than after gRPC's own
  // default backoff (1 s growing to 120 s).
  args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, Millis(options.retry.initial_backoff));
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS,
              Millis(std::max(options.retry.max_backoff, options.retry.initial_backoff)));
  args.SetMaxReceiveMessageSize(options.max_receive_message_bytes);
  if (options.use_tls && !options.tls_server_name.empty()) {
    args.SetSslTargetNameOverride(options.tls_server_name);
  }
  if (options.round_robin) args.SetLoadBalancingPolicyName("round_robin");
  return args;
}

// "a.b.c.d:port" with nothing else (no scheme, no name).
bool IsIpv4HostPort(const std::string& address) {
  int dots = 0;
  int colons = 0;
  for (char c : address) {
    if (c == '.') {
      ++dots;
    } else if (c == ':') {
      ++colons;
    } else if (c < '0' || c > '9') {
      return false;
    }
  }
  return dots == 3 && colons == 1;
}

// The channel targets: the addresses as given, or with round_robin several
// literal IPv4 addresses joined into one balanced "ipv4:" target, in a
// random order: the first call of a new channel goes to the address that
// connects first, so short-lived clients (a CLI run makes one call) would
// otherwise all start on the first address.
std::vector<std::string> Targets(const ClientOptions& options) {
  const bool joinable =
      options.round_robin && options.addresses.size() > 1 &&
      std::all_of(options.addresses.begin(), options.addresses.end(), IsIpv4HostPort);
  if (!joinable) return options.addresses;
  std::vector<std::string> shuffled = options.addresses;
  std::mt19937 random{std::random_device{}()};
  std::shuffle(shuffled.begin(), shuffled.end(), random);
  return {absl::StrCat("ipv4:", absl::StrJoin(shuffled, ","))};
}

std::shared_ptr<grpc::ChannelCredentials> MakeCredentials(const ClientOptions& options) {
  if (!options.use_tls) return grpc::InsecureChannelCredentials();
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = options.tls_root_certs_pem;
  ssl.pem_cert_chain = options.tls_client_cert_pem;
  ssl.pem_private_key = options.tls_client_key_pem;
  return grpc::SslCredentials(ssl);
}

}  // namespace

absl::StatusOr<std::unique_ptr<ChannelSet>> ChannelSet::Create(const ClientOptions& options) {
  absl::Status valid = ValidateClientOptions(options);
  if (!valid.ok()) return valid;
  std::unique_ptr<ChannelSet> set(new ChannelSet());
  const grpc::ChannelArguments args = MakeArguments(options);
  const std::shared_ptr<grpc::ChannelCredentials> creds = MakeCredentials(options);
  for (const std::string& address : Targets(options)) {
    auto e = std::make_unique<Endpoint>();
    e->address = address;
    e->channel = grpc::CreateCustomChannel(address, creds, args);
    if (e->channel == nullptr) {
      return absl::InvalidArgumentError(absl::StrCat("cannot create a channel to '", address, "'"));
    }
    e->compensation = v1::Compensation::NewStub(e->channel);
    e->registry = v1::Registry::NewStub(e->channel);
    e->monitoring = v1::Monitoring::NewStub(e->channel);
    e->health = grpc::health::v1::Health::NewStub(e->channel);
    set->endpoints_.push_back(std::move(e));
  }
  return set;
}

Endpoint& ChannelSet::FromPreferred(std::size_t k) {
  const std::size_t i = (preferred_.load(std::memory_order_relaxed) + k) % endpoints_.size();
  return *endpoints_[i];
}

void ChannelSet::Prefer(const Endpoint& endpoint) {
  for (std::size_t i = 0; i < endpoints_.size(); ++i) {
    if (endpoints_[i].get() == &endpoint) {
      preferred_.store(i, std::memory_order_relaxed);
      return;
    }
  }
}

absl::StatusOr<Endpoint*> ChannelSet::WaitForReady(absl::Time deadline) {
  // With one address gRPC's own wait is exact; with several, poll their
  // states in turn so the first one up wins.
  const absl::Duration slice =
      endpoints_.size() == 1 ? absl::InfiniteDuration() : absl::Milliseconds(50);
  while (true) {
    grpc_connectivity_state preferred_state = GRPC_CHANNEL_IDLE;
    for (std::size_t k = 0; k < endpoints_.size(); ++k) {
      Endpoint& e = FromPreferred(k);
      const grpc_connectivity_state state = e.channel->GetState(/*try_to_connect=*/true);
      if (state == GRPC_CHANNEL_READY) {
        Prefer(e);
        return &e;
      }
      if (k == 0) preferred_state = state;
    }
    const absl::Time now = absl::Now();
    if (now >= deadline) break;
    // Wait for a change from the state just seen (asking again could see
    // READY already and then wait for READY to end).
    const absl::Time until = std::min(deadline, now + slice);
    FromPreferred(0).channel->WaitForStateChange(preferred_state, absl::ToChronoTime(until));
  }
  return absl::UnavailableError(absl::StrCat("cannot reach gyrocomp-server at ", Describe()));
}

void ChannelSet::PauseWatchingPreferred(absl::Duration pause) {
  const absl::Time until = absl::Now() + pause;
  grpc::Channel& channel = *FromPreferred(0).channel;
  while (true) {
    const grpc_connectivity_state state = channel.GetState(/*try_to_connect=*/true);
    if (state == GRPC_CHANNEL_READY) return;
    if (!channel.WaitForStateChange(state, absl::ToChronoTime(until))) return;
  }
}

std::string ChannelSet::Describe() const {
  std::vector<std::string> names;
  for (const auto& e : endpoints_) names.push_back(e->address);
  return absl::StrJoin(names, ", ");
}

}  // namespace gyrocomp
