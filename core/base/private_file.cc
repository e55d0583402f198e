#include "core/base/private_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace gyrocomp {

absl::Status CheckPrivateFileMode(const SecretFile& file) {
  struct stat st {};
  if (::stat(file.path.c_str(), &st) != 0) {
    return absl::NotFoundError(
        absl::StrCat("cannot read ", file.what, " ", file.path, ": ", std::strerror(errno)));
  }
  return CheckPrivateMode(st.st_mode, file);
}

absl::Status CheckPrivateMode(unsigned mode, const SecretFile& file) {
  mode &= 0777;
  if ((mode & 077) == 0) return absl::OkStatus();
  char octal[8];
  std::snprintf(octal, sizeof(octal), "%04o", mode);
  std::string message = absl::StrCat(file.what, " ", file.path, " has mode ", octal,
                                     ": group or others may read or change ", file.secret,
                                     "; make it private with \"chmod 600 ", file.path, "\"");
  if (!file.allow_flag.empty()) {
    absl::StrAppend(&message, " (or start with ", file.allow_flag, " to only warn)");
  }
  return absl::FailedPreconditionError(message);
}

}  // namespace gyrocomp
