#ifndef GYROCOMP_SERVER_ENGINE_VERSION_SELECTION_H_
#define GYROCOMP_SERVER_ENGINE_VERSION_SELECTION_H_

#include <cstdint>
#include <string>

namespace gyrocomp {

// Which version of a gyro's models a call wants. The default is the alias
// "production".
struct VersionSelection {
  enum class Kind { kAlias, kVersion, kLatest };
  Kind kind = Kind::kAlias;
  std::int64_t version = 0;          // for kVersion
  std::string alias = "production";  // for kAlias

  static VersionSelection Alias(std::string name) {
    VersionSelection s;
    s.alias = std::move(name);
    return s;
  }
  static VersionSelection Version(std::int64_t v) {
    VersionSelection s;
    s.kind = Kind::kVersion;
    s.version = v;
    return s;
  }
  static VersionSelection Latest() {
    VersionSelection s;
    s.kind = Kind::kLatest;
    return s;
  }
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_VERSION_SELECTION_H_
