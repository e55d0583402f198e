#ifndef GYROCOMP_WEB_EMBEDDED_FILES_H_
#define GYROCOMP_WEB_EMBEDDED_FILES_H_

#include <cstddef>

namespace gyrocomp::web {

// One file of web/, compiled in by cmake/EmbedFiles.cmake (target
// gyrocomp_web_assets). `data` has `size` bytes (plus a trailing 0 that is
// not counted).
struct EmbeddedFile {
  const char* path;  // relative to web/, e.g. "index.html", "js/console.js"
  const unsigned char* data;
  std::size_t size;
};

extern const EmbeddedFile kFiles[];
extern const std::size_t kNumFiles;

}  // namespace gyrocomp::web

#endif  // GYROCOMP_WEB_EMBEDDED_FILES_H_
