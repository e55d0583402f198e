#include "client/cli/tokens_file.h"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "core/base/file_io.h"
#include "core/base/tokens_file.h"

namespace gyrocomp::cli {
namespace {

constexpr int kTokenBytes = 16;

absl::Status Errno(absl::string_view what, const std::string& path) {
  const int e = errno;
  const std::string message = absl::StrCat(what, " ", path, ": ", std::strerror(e));
  return e == ENOENT ? absl::NotFoundError(message) : absl::UnavailableError(message);
}

absl::StatusOr<std::string> RandomToken() {
  unsigned char bytes[kTokenBytes];
  std::size_t got = 0;
  while (got < sizeof(bytes)) {
    const ssize_t n = ::getrandom(bytes + got, sizeof(bytes) - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return absl::UnavailableError("cannot read the kernel's random source");
    got += static_cast<std::size_t>(n);
  }
  return absl::BytesToHexString(
      absl::string_view(reinterpret_cast<const char*>(bytes), sizeof(bytes)));
}

absl::Status CheckName(const std::string& name) {
  if (name.empty()) return absl::InvalidArgumentError("the name is empty");
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= ' ' || u == 0x7f) {
      return absl::InvalidArgumentError(
          absl::StrCat("name \"", absl::CEscape(name), "\" has a space or control character"));
    }
  }
  return absl::OkStatus();
}

// Opens the tokens file for appending, creating it 0600 when missing, and
// checks that only its owner may use it.
absl::StatusOr<int> OpenPrivate(const std::string& path, bool* created) {
  int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  *created = fd >= 0;
  if (fd < 0 && errno == EEXIST) fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return Errno("cannot open tokens file", path);
  struct stat st {};
  if (*created && ::fchmod(fd, 0600) != 0) {  // the umask may have cleared bits
    absl::Status s = Errno("cannot set mode 0600 on", path);
    ::close(fd);
    return s;
  }
  if (::fstat(fd, &st) != 0) {
    absl::Status s = Errno("cannot stat", path);
    ::close(fd);
    return s;
  }
  if (absl::Status mode = CheckPrivateMode(st.st_mode, TokensFileSecret(path, "")); !mode.ok()) {
    ::close(fd);
    return mode;
  }
  return fd;
}

}  // namespace

absl::StatusOr<std::string> AddTokenToFile(const std::string& path, const std::string& role,
                                           const std::string& name) {
  if (!IsTokenRole(role)) {
    return absl::InvalidArgumentError(
        absl::StrCat("unknown role \"", role, "\" (", kTokenRoles, ")"));
  }
  if (absl::Status s = CheckName(name); !s.ok()) return s;
  bool created = false;
  absl::StatusOr<int> fd = OpenPrivate(path, &created);
  if (!fd.ok()) return fd.status();
  std::string existing;
  if (!created) {
    existing = ReadFile(path).value_or("");
    for (const TokensFileLine& line : SplitTokensFile(existing)) {
      if (line.fields.size() == 3 && line.fields[2] == name) {
        ::close(*fd);
        return absl::InvalidArgumentError(absl::StrCat("name \"", name, "\" is already in ", path));
      }
    }
  }
  absl::StatusOr<std::string> token = RandomToken();
  if (!token.ok()) {
    ::close(*fd);
    return token.status();
  }
  // A last line without its newline must not run into the new one.
  const char* separator = !existing.empty() && existing.back() != '\n' ? "\n" : "";
  const std::string line = absl::StrCat(separator, *token, " ", role, " ", name, "\n");
  const bool written = ::write(*fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  absl::Status s = written ? absl::OkStatus() : Errno("cannot write", path);
  if (::close(*fd) != 0 && s.ok()) s = Errno("cannot write", path);
  if (!s.ok()) return s;
  return token;
}

}  // namespace gyrocomp::cli
