#ifndef GYROCOMP_REGISTRY_REGISTRY_CHANGE_H_
#define GYROCOMP_REGISTRY_REGISTRY_CHANGE_H_

// Change notifications of a shared registry: what a replica needs to keep
// caches derived from the store (resolved aliases, decoded models) coherent
// with writes made by other replicas.

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"

namespace gyrocomp {

// One committed write. Delivered after the transaction committed.
struct RegistryChange {
  enum class Kind {
    kVersionAdded,    // PutVersion: "latest" may now resolve differently
    kAliasMoved,      // SetAlias or PutVersion with set_alias
    kVersionDeleted,  // DeleteVersion
  };
  Kind kind = Kind::kVersionAdded;
  std::string serial;
  std::string alias;         // kAliasMoved only
  std::int64_t version = 0;  // the new, moved-to or deleted version

  bool operator==(const RegistryChange& other) const = default;
};

// Receives the changes of every registry instance sharing one store.
// Called on the feed's own thread, in commit order; the watched instance's
// own writes are also delivered on the writing thread right after their
// commit (so they may arrive twice, and concurrently with the feed).
// Implementations must be thread-safe and quick (no registry calls).
class RegistryWatcher {
 public:
  virtual ~RegistryWatcher() = default;
  virtual void OnChange(const RegistryChange& change) = 0;
  // live = true: the feed is listening; changes committed from now on will
  // be delivered. live = false: the feed lost its connection; changes may
  // be missed until the next OnFeedState(true), so anything derived from
  // the store must be re-read in between.
  virtual void OnFeedState(bool live) = 0;
};

// The text form carried by the notification: "put SERIAL VERSION",
// "alias SERIAL ALIAS VERSION" or "delete SERIAL VERSION" (serials and
// aliases hold no spaces, see ValidateSerial / ValidateAlias).
std::string EncodeRegistryChange(const RegistryChange& change);
// INVALID_ARGUMENT naming the payload when it is not of that form.
absl::StatusOr<RegistryChange> DecodeRegistryChange(const std::string& text);

}  // namespace gyrocomp

#endif  // GYROCOMP_REGISTRY_REGISTRY_CHANGE_H_
