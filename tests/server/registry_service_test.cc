// The Registry service over TCP loopback: listing and paging, aliases with
// compare-and-set and history, delete rules, export and import.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/model/export_file.h"
#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

class RegistryServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<TestServer>(TestOptions(dir_));
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    compensation_ = v1::Compensation::NewStub(server_->Channel());
    registry_ = v1::Registry::NewStub(server_->Channel());
  }

  void TrainVersion(const std::string& serial, std::uint64_t seed) {
    TrainCall call = Train(*compensation_, LinearSpec(serial),
                           RecordsToBatches(SimRecords(serial, 2, seed), 600));
    ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  }

  grpc::Status SetAlias(const std::string& serial, const std::string& alias, std::int64_t version,
                        std::optional<std::int64_t> expected = std::nullopt) {
    grpc::ClientContext context;
    v1::SetAliasRequest request;
    request.set_serial(serial);
    request.set_alias(alias);
    request.set_version(version);
    if (expected.has_value()) request.mutable_expected_version()->set_value(*expected);
    v1::SetAliasResponse response;
    return registry_->SetAlias(&context, request, &response);
  }

  grpc::Status Delete(const std::string& serial, std::int64_t version) {
    grpc::ClientContext context;
    v1::DeleteModelRequest request;
    request.set_serial(serial);
    request.set_version(version);
    v1::DeleteModelResponse response;
    return registry_->DeleteModel(&context, request, &response);
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
  std::unique_ptr<v1::Registry::Stub> registry_;
};

TEST_F(RegistryServiceTest, ListGyrosAndModelsWithPaging) {
  for (const char* serial : {"GYRO-L1", "GYRO-L2", "GYRO-L3"}) TrainVersion(serial, 1);
  TrainVersion("GYRO-L2", 2);
  TrainVersion("GYRO-L2", 3);

  std::vector<std::string> serials;
  std::string token;
  int pages = 0;
  do {
    grpc::ClientContext context;
    v1::ListGyrosRequest request;
    request.mutable_page()->set_page_size(2);
    request.mutable_page()->set_page_token(token);
    v1::ListGyrosResponse response;
    ASSERT_TRUE(registry_->ListGyros(&context, request, &response).ok());
    for (const v1::GyroSummary& g : response.gyros()) serials.push_back(g.serial());
    token = response.next_page_token();
    ++pages;
  } while (!token.empty() && pages < 10);
  EXPECT_EQ(serials, (std::vector<std::string>{"GYRO-L1", "GYRO-L2", "GYRO-L3"}));
  EXPECT_EQ(pages, 2);

  grpc::ClientContext context;
  v1::ListModelsRequest request;
  request.set_serial("GYRO-L2");
  v1::ListModelsResponse response;
  ASSERT_TRUE(registry_->ListModels(&context, request, &response).ok());
  ASSERT_EQ(response.models_size(), 3);
  EXPECT_EQ(response.models(0).version(), 3);  // newest first
  EXPECT_EQ(response.models(2).version(), 1);
  EXPECT_EQ(response.models(0).recipe(), "linear");
  EXPECT_EQ(response.models(0).station(), "bench-test");
  EXPECT_THAT(response.models(0).report_json(), HasSubstr("\"train_rmse_hz\""));
  EXPECT_GT(response.models(0).created_at().seconds(), 0);
}

// GetModel goes through the model cache: asking again for a version does
// not read it from the registry (the cache's miss count stays), while a new
// version and alias moves are still seen at once (with SQLite the selector
// and the aliases are read on every call; versions are immutable).
TEST_F(RegistryServiceTest, GetModelIsServedFromTheModelCacheAndSeesAliasMoves) {
  TrainVersion("GYRO-G", 1);
  struct Got {
    grpc::Status status;
    v1::GetModelResponse response;
  };
  const auto get = [&](auto select, bool include_model = true) {
    grpc::ClientContext context;
    v1::GetModelRequest request;
    request.set_serial("GYRO-G");
    select(request.mutable_selector());
    request.set_include_model(include_model);
    Got got;
    got.status = registry_->GetModel(&context, request, &got.response);
    return got;
  };
  const auto version = [](std::int64_t v) {
    return [v](v1::VersionSelector* s) { s->set_version(v); };
  };
  const auto alias = [](const char* a) { return [a](v1::VersionSelector* s) { s->set_alias(a); }; };
  const auto latest = [](v1::VersionSelector* s) { s->set_latest(true); };
  const auto stats = [&] { return server_->server().engine().models().cache_stats(); };

  const ModelCache::Stats before = stats();
  const Got first = get(version(1));
  ASSERT_TRUE(first.status.ok()) << first.status.error_message();
  EXPECT_FALSE(first.response.model().empty());
  EXPECT_EQ(stats().misses, before.misses + 1);
  const Got second = get(version(1));
  ASSERT_TRUE(second.status.ok());
  EXPECT_EQ(second.response.model(), first.response.model());
  EXPECT_EQ(second.response.info().SerializeAsString(), first.response.info().SerializeAsString());
  EXPECT_EQ(stats().misses, before.misses + 1);  // not read again
  EXPECT_EQ(stats().hits, before.hits + 1);
  const Got info_only = get(version(1), false);
  ASSERT_TRUE(info_only.status.ok());
  EXPECT_TRUE(info_only.response.model().empty());
  EXPECT_EQ(info_only.response.info().version(), 1);
  EXPECT_EQ(stats().misses, before.misses + 1);

  // A new version is the latest at once; an alias move is seen at once,
  // also in the aliases of a cached version.
  TrainVersion("GYRO-G", 2);
  EXPECT_EQ(get(latest).response.info().version(), 2);
  ASSERT_TRUE(SetAlias("GYRO-G", "production", 1).ok());
  Got production = get(alias("production"));
  EXPECT_EQ(production.response.info().version(), 1);
  EXPECT_THAT(production.response.aliases(), ::testing::Contains("production"));
  ASSERT_TRUE(SetAlias("GYRO-G", "production", 2, 1).ok());
  production = get(alias("production"));
  EXPECT_EQ(production.response.info().version(), 2);
  EXPECT_THAT(get(version(1)).response.aliases(),
              ::testing::Not(::testing::Contains("production")));
  // A deleted version is gone, not served from the cache.
  ASSERT_TRUE(Delete("GYRO-G", 1).ok());
  EXPECT_EQ(get(version(1)).status.error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(RegistryServiceTest, AliasCompareAndSetAndHistory) {
  TrainVersion("GYRO-A", 1);
  TrainVersion("GYRO-A", 2);
  EXPECT_TRUE(SetAlias("GYRO-A", "production", 1, 0).ok());  // 0: must not exist
  const grpc::Status stale = SetAlias("GYRO-A", "production", 2, 0);
  EXPECT_EQ(stale.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_TRUE(SetAlias("GYRO-A", "production", 2, 1).ok());
  EXPECT_EQ(SetAlias("GYRO-A", "production", 1, 1).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(SetAlias("GYRO-A", "production", 9).error_code(), grpc::StatusCode::NOT_FOUND);

  grpc::ClientContext context;
  v1::AliasHistoryRequest request;
  request.set_serial("GYRO-A");
  request.set_alias("production");
  v1::AliasHistoryResponse response;
  ASSERT_TRUE(registry_->AliasHistory(&context, request, &response).ok());
  ASSERT_EQ(response.events_size(), 2);
  EXPECT_EQ(response.events(0).from_version(), 0);
  EXPECT_EQ(response.events(0).to_version(), 1);
  EXPECT_EQ(response.events(1).from_version(), 1);
  EXPECT_EQ(response.events(1).to_version(), 2);
  EXPECT_EQ(response.events(1).actor(), "anonymous");

  grpc::ClientContext get_context;
  v1::GetModelRequest get;
  get.set_serial("GYRO-A");  // default selector: production
  v1::GetModelResponse got;
  ASSERT_TRUE(registry_->GetModel(&get_context, get, &got).ok());
  EXPECT_EQ(got.info().version(), 2);
  EXPECT_TRUE(got.model().empty());
  EXPECT_THAT(got.aliases(), ::testing::ElementsAre("production"));
}

TEST_F(RegistryServiceTest, DeleteIsRefusedWhileAliased) {
  TrainVersion("GYRO-D", 1);
  TrainVersion("GYRO-D", 2);
  ASSERT_TRUE(SetAlias("GYRO-D", "production", 1).ok());
  // Warm the cache with version 1 and 2.
  ASSERT_TRUE(Compensate(*compensation_, CompensateRequests(Header("GYRO-D", 2), {})).status.ok());
  EXPECT_EQ(Delete("GYRO-D", 1).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_TRUE(Delete("GYRO-D", 2).ok());
  EXPECT_EQ(Delete("GYRO-D", 2).error_code(), grpc::StatusCode::NOT_FOUND);
  // The deleted version is gone for streams too (dropped from the cache).
  EXPECT_EQ(
      Compensate(*compensation_, CompensateRequests(Header("GYRO-D", 2), {})).status.error_code(),
      grpc::StatusCode::NOT_FOUND);
  TrainVersion("GYRO-D", 3);  // numbers are never reused
  grpc::ClientContext context;
  v1::ListModelsRequest request;
  request.set_serial("GYRO-D");
  v1::ListModelsResponse response;
  ASSERT_TRUE(registry_->ListModels(&context, request, &response).ok());
  ASSERT_EQ(response.models_size(), 2);
  EXPECT_EQ(response.models(0).version(), 3);
}

TEST_F(RegistryServiceTest, ExportThenImportIntoAnotherRegistry) {
  TrainVersion("GYRO-X", 1);
  grpc::ClientContext context;
  v1::ExportModelRequest request;
  request.set_serial("GYRO-X");
  request.mutable_selector()->set_latest(true);
  v1::ExportModelResponse exported;
  ASSERT_TRUE(registry_->ExportModel(&context, request, &exported).ok());
  EXPECT_EQ(exported.file_name(), "GYRO-X_v1.gyroexp");
  absl::StatusOr<ExportedModel> decoded = DecodeExportFile(exported.file());
  ASSERT_TRUE(decoded.ok()) << decoded.status();
  EXPECT_EQ(decoded->serial, "GYRO-X");
  EXPECT_EQ(decoded->version, 1);

  TempDir other_dir;
  TestServer other(TestOptions(other_dir));
  ASSERT_TRUE(other.ok());
  auto other_registry = v1::Registry::NewStub(other.Channel());
  auto other_compensation = v1::Compensation::NewStub(other.Channel());
  grpc::ClientContext import_context;
  v1::ImportModelRequest import;
  import.set_serial("GYRO-X");
  import.set_file(exported.file());
  import.set_set_alias("production");
  v1::ImportModelResponse imported;
  ASSERT_TRUE(other_registry->ImportModel(&import_context, import, &imported).ok());
  EXPECT_EQ(imported.info().version(), 1);
  EXPECT_EQ(imported.source_version(), 1);
  EXPECT_EQ(imported.info().data_fingerprint(), exported.info().data_fingerprint());

  // Both servers compensate the same data identically.
  const std::vector<v1::SampleBatch> batches = RecordsToBatches(SimRecords("GYRO-X", 1, 77), 300);
  CompensateCall here =
      Compensate(*compensation_, CompensateRequests(Header("GYRO-X", 1), batches));
  CompensateCall there =
      Compensate(*other_compensation, CompensateRequests(Header("GYRO-X"), batches));
  ASSERT_TRUE(here.status.ok());
  ASSERT_TRUE(there.status.ok()) << there.status.error_message();
  ASSERT_EQ(here.batches.size(), there.batches.size());
  for (std::size_t b = 0; b < here.batches.size(); ++b) {
    EXPECT_EQ(here.batches[b].SerializeAsString(), there.batches[b].SerializeAsString());
  }
}

}  // namespace
}  // namespace gyrocomp::testing
