#ifndef GYROCOMP_VERSION_VERSION_H_
#define GYROCOMP_VERSION_VERSION_H_

#include <string>

namespace gyrocomp {

// The one version of gyrocomp, reported by `gyrocomp-server --version`,
// `gyrocomp --version`, the gyrocomp_build_info metric, the ServerInfo RPC
// and the container image's labels. Captured when CMake configures the
// build (version/CMakeLists.txt); thread-safe (constants).

// CMake's project(VERSION), e.g. "0.1.0".
const char* ProjectVersion();
// `git describe --tags --always --dirty` of the sources at configure time,
// e.g. "ecfd40c" or "v0.1.0-3-gecfd40c-dirty"; "unknown" without git.
const char* GitRevision();
// CMAKE_BUILD_TYPE, e.g. "Release".
const char* BuildType();

// One line for --version: "<program> <version> (git <revision>, <type>)",
// e.g. "gyrocomp-server 0.1.0 (git ecfd40c, Release)".
std::string VersionLine(const std::string& program);

}  // namespace gyrocomp

#endif  // GYROCOMP_VERSION_VERSION_H_
