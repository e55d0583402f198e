#ifndef GYROCOMP_CLIENT_SERVING_STATUS_H_
#define GYROCOMP_CLIENT_SERVING_STATUS_H_

namespace gyrocomp {

// What the standard health service (grpc.health.v1) says of a server or of
// one of its services (Client::CheckHealth).
enum class ServingStatus {
  kUnknown,     // the server does not say
  kServing,     // takes calls
  kNotServing,  // up but not taking calls (e.g. shutting down)
};

// "UNKNOWN", "SERVING", "NOT_SERVING": the protocol's own names.
inline const char* ServingStatusName(ServingStatus status) {
  switch (status) {
    case ServingStatus::kServing:
      return "SERVING";
    case ServingStatus::kNotServing:
      return "NOT_SERVING";
    case ServingStatus::kUnknown:
      break;
  }
  return "UNKNOWN";
}

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_SERVING_STATUS_H_
