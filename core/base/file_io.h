#ifndef GYROCOMP_CORE_BASE_FILE_IO_H_
#define GYROCOMP_CORE_BASE_FILE_IO_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace gyrocomp {

// Whole-file reading and writing: the one home for "read this file into a
// string" in the tree. Bytes are read and written as they are (binary).

// The whole file at `path`. NOT_FOUND when it does not exist,
// PERMISSION_DENIED when it may not be read, UNAVAILABLE when it cannot be
// opened for another reason (message "cannot open 'PATH': <reason>");
// DATA_LOSS when reading fails part way ("error reading 'PATH'").
absl::StatusOr<std::string> ReadFile(const std::string& path);

// Writes "<path>.tmp" then renames it over `path`, so a reader never sees
// half a file. PERMISSION_DENIED when the file cannot be created or
// renamed, RESOURCE_EXHAUSTED when writing fails (disk full); the ".tmp"
// file is removed on failure.
absl::Status WriteFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_BASE_FILE_IO_H_
