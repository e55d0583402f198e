#ifndef GYROCOMP_CLIENT_MODEL_SELECTOR_H_
#define GYROCOMP_CLIENT_MODEL_SELECTOR_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"

namespace gyrocomp {

// Which model version of a gyro a call uses: an explicit version number, an
// alias ("production", "candidate", ...) or the newest version. The default
// selector is the alias "production", as on the wire.
class ModelSelector {
 public:
  enum class Kind { kVersion, kAlias, kLatest };

  ModelSelector() : kind_(Kind::kAlias), alias_("production") {}
  // REQUIRES: version >= 1 (the server rejects others with INVALID_ARGUMENT).
  static ModelSelector Version(std::int64_t version);
  static ModelSelector Alias(std::string alias);
  static ModelSelector Latest();
  static ModelSelector Production() { return ModelSelector(); }

  Kind kind() const { return kind_; }
  std::int64_t version() const { return version_; }    // kVersion only
  const std::string& alias() const { return alias_; }  // kAlias only

  // "version 3", "alias production", "latest".
  std::string ToString() const;

  friend bool operator==(const ModelSelector& a, const ModelSelector& b) {
    return a.kind_ == b.kind_ && a.version_ == b.version_ && a.alias_ == b.alias_;
  }

 private:
  Kind kind_;
  std::int64_t version_ = 0;
  std::string alias_;
};

// Parses selector text as people type it: "3" or "v3" is a version,
// "latest" the newest version, anything else an alias name. INVALID_ARGUMENT
// for an empty text, version 0, a negative number or a number out of range.
absl::StatusOr<ModelSelector> ParseModelSelector(const std::string& text);

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_MODEL_SELECTOR_H_
