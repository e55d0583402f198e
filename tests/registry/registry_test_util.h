#ifndef GYROCOMP_TESTS_REGISTRY_REGISTRY_TEST_UTIL_H_
#define GYROCOMP_TESTS_REGISTRY_REGISTRY_TEST_UTIL_H_

// Shared helpers for the registry tests: a scratch directory per test and a
// registry opened on a real SQLite file inside it.

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "registry/sqlite_registry.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {

// A fresh directory under the system temp dir, removed with its contents.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "gyrocomp-registry-XXXXXX")
            .string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      ADD_FAILURE() << "mkdtemp failed for " << pattern;
    }
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string File(const std::string& name) const {
    return (path_ / name).string();
  }

 private:
  std::filesystem::path path_;
};

// A minimal valid version for `serial`.
inline NewModelVersion MakeVersion(const std::string& serial,
                                   const std::string& model_bytes = "model") {
  NewModelVersion v;
  v.serial = serial;
  v.model_bytes = model_bytes;
  v.recipe = "default";
  v.report_json = "{}";
  v.data_fingerprint = std::string(64, 'a');
  v.station = "bench-1";
  v.actor = "tester";
  return v;
}

// Fixture: `registry_` open on scratch_.File("registry.db").
class RegistryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    db_path_ = scratch_.File("registry.db");
    auto opened = OpenSqliteRegistry(db_path_);
    ASSERT_TRUE(opened.ok()) << opened.status();
    registry_ = *std::move(opened);
  }

  // Puts a version and returns its number (0 after a test failure).
  std::int64_t Put(const std::string& serial,
                   const std::string& model_bytes = "model") {
    auto info = registry_->PutVersion(MakeVersion(serial, model_bytes));
    EXPECT_TRUE(info.ok()) << info.status();
    return info.ok() ? info->version : 0;
  }

  ScratchDir scratch_;
  std::string db_path_;
  std::unique_ptr<ModelRegistry> registry_;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_REGISTRY_REGISTRY_TEST_UTIL_H_
