// A full disk under the registry: the real server on a registry in a small
// tmpfs. With the disk filled, a training (which has to write) fails with
// RESOURCE_EXHAUSTED or UNAVAILABLE, Compensate (which only reads) goes on,
// the store stays intact, and once space returns the next training works.
// Mounting needs root (as in CI); elsewhere the test is skipped and says so.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "registry/sqlite_registry.h"
#include "tests/server/test_server.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

// A tmpfs of `size` mounted on a fresh directory; unmounted on
// destruction.
class SmallDisk {
 public:
  SmallDisk(const TempDir& dir, const std::string& size) : path_(dir.File("disk")) {
    std::filesystem::create_directory(path_);
    const std::string options = "size=" + size + ",mode=0700";
    if (mount("tmpfs", path_.c_str(), "tmpfs", 0, options.c_str()) == 0) {
      mounted_ = true;
    } else {
      error_ = std::strerror(errno);
    }
  }
  ~SmallDisk() {
    if (mounted_) umount2(path_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

  // Writes zeros to `name` until the disk is full.
  void Fill(const std::string& name) const {
    std::ofstream out(File(name), std::ios::binary);
    const std::string block(4096, '\0');
    while (out.write(block.data(), static_cast<std::streamsize>(block.size()))) {
    }
  }

 private:
  std::string path_;
  bool mounted_ = false;
  std::string error_;
};

TEST(DiskFullTest, FailingWritesAreResourceExhaustedAndTheServerRecovers) {
  TempDir dir;
  SmallDisk disk(dir, "4m");
  if (!disk.mounted()) {
    GTEST_SKIP() << "cannot mount a tmpfs here (" << disk.error()
                 << "); this test needs root, as CI has";
  }
  const std::string registry = disk.File("registry.db");
  const std::vector<v1::SampleBatch> batches = RecordsToBatches(SimRecords("FULL-1", 2, 4), 300);
  ServerProcess server(dir, "full", {}, registry);
  ASSERT_TRUE(server.running()) << "see " << dir.path();
  auto compensation = v1::Compensation::NewStub(server.Channel());
  TrainCall first = Train(*compensation, LinearSpec("FULL-1"), batches);
  ASSERT_TRUE(first.status.ok()) << first.status.error_message();

  disk.Fill("filler");
  int refused = 0;
  for (int seed = 2; seed <= 6; ++seed) {
    v1::TrainSpec spec = LinearSpec("FULL-1");
    (*spec.mutable_recipe_options())["seed"] = std::to_string(seed);
    spec.set_notes(std::string(4000, 'n'));  // a page of its own
    TrainCall call = Train(*compensation, spec, batches);
    if (call.status.ok()) continue;  // it fitted into pages SQLite already had
    ++refused;
    EXPECT_TRUE(call.status.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED ||
                call.status.error_code() == grpc::StatusCode::UNAVAILABLE)
        << call.status.error_code() << ": " << call.status.error_message();
  }
  EXPECT_GT(refused, 0) << "the full disk never refused a write";
  // Reads go on.
  CompensateCall read = Compensate(*compensation, CompensateRequests(Header("FULL-1", 1), batches));
  EXPECT_TRUE(read.status.ok()) << read.status.error_message();

  // Space returns: the same server stores again.
  std::filesystem::remove(disk.File("filler"));
  v1::TrainSpec spec = LinearSpec("FULL-1");
  (*spec.mutable_recipe_options())["seed"] = "99";
  TrainCall recovered = Train(*compensation, spec, batches);
  ASSERT_TRUE(recovered.status.ok()) << recovered.status.error_message();
  server.Kill(SIGTERM);

  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> store, OpenSqliteRegistry(registry));
  EXPECT_TRUE(store->CheckIntegrity().ok());
  GYRO_ASSERT_OK_AND_ASSIGN(Page<ModelVersionInfo> models, store->ListModels("FULL-1", {}));
  // Version 1, the trainings that fitted, and the one after recovery;
  // numbered without gaps.
  ASSERT_EQ(models.items.size(), static_cast<std::size_t>(recovered.result.version()));
  EXPECT_EQ(models.items.front().data_fingerprint, recovered.result.data_fingerprint());
  for (const ModelVersionInfo& info : models.items) {
    EXPECT_TRUE(store->GetVersion("FULL-1", info.version, true).ok());
  }
}

}  // namespace
}  // namespace gyrocomp::testing
