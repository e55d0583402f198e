#ifndef GYROCOMP_TESTS_TESTUTIL_TEMP_DIR_H_
#define GYROCOMP_TESTS_TESTUTIL_TEMP_DIR_H_

#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace gyrocomp::testing {

// A fresh directory under the system temp dir ("gyrocomp-test-XXXXXX"),
// removed with its contents on destruction. Aborts the test binary when
// no directory can be made.
class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "gyrocomp-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_TEMP_DIR_H_
