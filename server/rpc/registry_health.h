#ifndef GYROCOMP_SERVER_RPC_REGISTRY_HEALTH_H_
#define GYROCOMP_SERVER_RPC_REGISTRY_HEALTH_H_

#include <grpcpp/health_check_service_interface.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/status.h"
#include "registry/model_registry.h"

namespace gyrocomp {

// Keeps the grpc.health.v1 statuses of a server ("" and each named
// service) in step with its registry: SERVING while a probe succeeds,
// NOT_SERVING while it fails (PostgreSQL down, an SQLite file that cannot
// be written), so that a load balancer takes a replica that lost its
// registry out of rotation and back in when it returns. The probe runs on
// its own thread every `interval`, and at once after ProbeSoon() (the
// metrics interceptor calls it when a call fails UNAVAILABLE or INTERNAL).
// Each change is logged once (event=health.changed).
//
// Thread-safe.
class RegistryHealth {
 public:
  // `probe` answers OK while the registry can be used (ProbeRegistry).
  // REQUIRES: interval > 0.
  RegistryHealth(std::function<absl::Status()> probe, std::vector<std::string> services,
                 std::chrono::milliseconds interval);
  // Drain().
  ~RegistryHealth();
  RegistryHealth(const RegistryHealth&) = delete;
  RegistryHealth& operator=(const RegistryHealth&) = delete;

  // Probes once now (setting the statuses of `health`, which may be null),
  // then starts the thread. ProbeSoon() may be called before.
  // REQUIRES: called once; health outlives Drain().
  void Start(grpc::HealthCheckServiceInterface* health);
  // Wakes the thread for a probe now; cheap, never blocks on the probe.
  void ProbeSoon();
  // NOT_SERVING from now on (shutting down): stops and joins the thread.
  // Idempotent.
  void Drain();
  // The last probe's answer (false once drained).
  bool registry_up() const;

 private:
  void Run();
  void ProbeAndSet();
  // REQUIRES: mu_ held.
  void SetLocked(bool serving, const absl::Status& why);

  const std::function<absl::Status()> probe_;
  const std::vector<std::string> services_;
  const std::chrono::milliseconds interval_;

  mutable std::mutex mu_;
  std::condition_variable wake_;
  grpc::HealthCheckServiceInterface* health_ = nullptr;  // guarded by mu_
  bool probe_now_ = false;                               // guarded by mu_
  bool drained_ = false;                                 // guarded by mu_
  bool up_ = false;                                      // guarded by mu_
  bool known_ = false;                                   // guarded by mu_: a status was set once
  std::thread thread_;
};

// The health probe of a registry at `location` (as given to --registry):
// ModelRegistry::Size() must answer (one round trip to PostgreSQL, a read of
// the SQLite file), and for an SQLite file the file and its directory must
// be writable (access(2), so a read-only mount or a file whose permissions
// were taken away count as down). UNAVAILABLE naming the registry and the
// reason otherwise.
absl::Status ProbeRegistry(ModelRegistry& registry, const std::string& location);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_REGISTRY_HEALTH_H_
