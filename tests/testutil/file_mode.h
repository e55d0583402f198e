#ifndef GYROCOMP_TESTS_TESTUTIL_FILE_MODE_H_
#define GYROCOMP_TESTS_TESTUTIL_FILE_MODE_H_

// The permission bits of a file, for tests of the modes gyrocomp creates
// files with.

#include <sys/stat.h>

#include <string>

#include "gtest/gtest.h"

namespace gyrocomp::testing {

// st_mode & 0777 of `path`; a failed stat is a test failure (and 0).
inline mode_t FileMode(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
  return st.st_mode & 0777;
}

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_FILE_MODE_H_
