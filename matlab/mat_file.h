#ifndef GYROCOMP_MATLAB_MAT_FILE_H_
#define GYROCOMP_MATLAB_MAT_FILE_H_

#include <string>

#include "absl/status/status.h"
#include "matlab/mat_value.h"

namespace gyrocomp::matlab {

// Writes a MATLAB .mat file (level 5, the format MATLAB's load(), GNU
// Octave's load() and scipy.io.loadmat read; uncompressed, because Octave
// 7.3 (bookworm) fails on matio's zlib-compressed variables with "invalid
// element type") through libmatio: every field of `variables` becomes one top-level variable of
// that name, so `S = load(path)` gives S.<field>. The one place the tree
// calls matio.
//
// Written as "<path>.tmp" and renamed over `path`, so a reader never sees
// half a file. Errors name the file:
//   INVALID_ARGUMENT   `variables` is not a struct, or a variable or field
//                      name anywhere in it is not a MATLAB name (IsMatName);
//                      nothing is written;
//   PERMISSION_DENIED  the file cannot be created or renamed into place;
//   RESOURCE_EXHAUSTED a variable cannot be written (disk full).
// The ".tmp" file is removed on failure.
//
// Thread safety: one call per path at a time.
absl::Status WriteMatFile(const std::string& path, const MatValue& variables);

}  // namespace gyrocomp::matlab

#endif  // GYROCOMP_MATLAB_MAT_FILE_H_
