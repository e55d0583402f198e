#include "version/version.h"

namespace gyrocomp {

std::string VersionLine(const std::string& program) {
  return program + " " + ProjectVersion() + " (git " + GitRevision() + ", " + BuildType() + ")";
}

}  // namespace gyrocomp
