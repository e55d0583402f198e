#include "server/rpc/client_identity.h"

#include <grpc/grpc_security_constants.h>
#include <grpcpp/security/auth_context.h>

#include "absl/strings/str_cat.h"

namespace gyrocomp {

std::string PeerHost(const std::string& peer) {
  const std::size_t colon = peer.rfind(':');
  if (colon == std::string::npos) return peer;
  const std::size_t scheme = peer.find(':');
  const std::size_t bracket = peer.rfind(']');
  // "ipv4:HOST" has one colon (the scheme's), "[...]" ends before the port.
  if (colon == scheme) return peer;
  if (bracket != std::string::npos && colon < bracket) return peer;
  return peer.substr(0, colon);
}

std::string ClientIdentity(const grpc::ServerContextBase& context, const Caller& caller,
                           bool authenticated) {
  if (authenticated) return absl::StrCat("token \"", caller.name, "\"");
  const std::shared_ptr<const grpc::AuthContext> auth = context.auth_context();
  if (auth != nullptr && auth->IsPeerAuthenticated()) {
    for (const grpc::string_ref& cn : auth->FindPropertyValues(GRPC_X509_CN_PROPERTY_NAME)) {
      return absl::StrCat("certificate \"", std::string(cn.data(), cn.size()), "\"");
    }
  }
  return absl::StrCat("peer ", PeerHost(context.peer()));
}

absl::StatusOr<ClientStreamQuota::Slot> AcquireStreamSlot(const ServiceContext& services,
                                                          const grpc::ServerContextBase& context,
                                                          const Caller& caller) {
  return services.stream_quota->Acquire(
      ClientIdentity(context, caller, !services.authorizer->open()));
}

}  // namespace gyrocomp
