#include "client/cli/tokens_file.h"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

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
  std::string hex;
  for (unsigned char b : bytes) absl::StrAppend(&hex, absl::Hex(b, absl::kZeroPad2));
  return hex;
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
  if ((st.st_mode & 077) != 0) {
    ::close(fd);
    char octal[8];
    std::snprintf(octal, sizeof(octal), "%04o", static_cast<unsigned>(st.st_mode & 0777));
    return absl::FailedPreconditionError(absl::StrCat("tokens file ", path, " has mode ", octal,
                                                      ": group or others may read it; \"chmod 600 ",
                                                      path, "\" first"));
  }
  return fd;
}

}  // namespace

absl::StatusOr<std::string> AddTokenToFile(const std::string& path, const std::string& role,
                                           const std::string& name) {
  if (role != "station" && role != "navigation" && role != "admin") {
    return absl::InvalidArgumentError(
        absl::StrCat("unknown role \"", role, "\" (station, navigation or admin)"));
  }
  if (absl::Status s = CheckName(name); !s.ok()) return s;
  bool created = false;
  absl::StatusOr<int> fd = OpenPrivate(path, &created);
  if (!fd.ok()) return fd.status();
  std::string existing;
  if (!created) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    existing = text.str();
    for (absl::string_view line : absl::StrSplit(existing, '\n')) {
      line = absl::StripAsciiWhitespace(line);
      if (line.empty() || line[0] == '#') continue;
      std::vector<absl::string_view> fields =
          absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
      if (fields.size() == 3 && fields[2] == name) {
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
