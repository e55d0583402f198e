// gyrocomp::Client's Registry calls against a real gyrocomp-server:
// versions, aliases with compare-and-set, history, delete, export/import,
// and bearer-token roles.

#include <string>
#include <vector>

#include "client/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/client/remote/test_data.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::ServerProcess;
using ::gyrocomp::testing::StatusIs;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::unique_ptr<Client> Connect(const ServerProcess& server, const std::string& token = "") {
  ClientOptions options;
  options.addresses = {server.address()};
  options.token = token;
  auto client = Client::Create(options);
  return client.ok() ? *std::move(client) : nullptr;
}

absl::StatusOr<TrainResult> TrainLinear(Client& client, const std::string& serial,
                                        std::uint64_t seed, std::int64_t parent = 0) {
  TrainSpec spec;
  spec.serial = serial;
  spec.recipe = "linear";
  spec.station_id = "bench-3";
  spec.parent_version = parent;
  return client.Train(spec, testing::StartupRecords(serial, 1, seed));
}

TEST(RemoteRegistryTest, VersionsAliasesHistoryAndDelete) {
  GYRO_ASSERT_OK_AND_ASSIGN(auto server, ServerProcess::Start());
  std::unique_ptr<Client> client = Connect(*server);
  ASSERT_NE(client, nullptr);
  GYRO_ASSERT_OK_AND_ASSIGN(auto gyros, client->ListAllGyros());
  EXPECT_TRUE(gyros.empty());

  ASSERT_THAT(TrainLinear(*client, "GYRO-R1", 1), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(TrainResult v2, TrainLinear(*client, "GYRO-R1", 2, /*parent=*/1));
  EXPECT_EQ(v2.version, 2);
  ASSERT_THAT(TrainLinear(*client, "GYRO-R2", 3), IsOk());

  GYRO_ASSERT_OK_AND_ASSIGN(gyros, client->ListAllGyros());
  ASSERT_EQ(gyros.size(), 2u);
  EXPECT_EQ(gyros[0].serial, "GYRO-R1");
  EXPECT_EQ(gyros[0].num_versions, 2);
  EXPECT_EQ(gyros[0].latest_version, 2);
  EXPECT_EQ(gyros[1].serial, "GYRO-R2");

  // Paging: one model per page, newest first.
  PageOptions page;
  page.page_size = 1;
  GYRO_ASSERT_OK_AND_ASSIGN(ModelPage first, client->ListModels("GYRO-R1", page));
  ASSERT_EQ(first.models.size(), 1u);
  EXPECT_EQ(first.models[0].version, 2);
  EXPECT_EQ(first.models[0].parent_version, 1);
  EXPECT_EQ(first.models[0].station, "bench-3");
  ASSERT_FALSE(first.next_page_token.empty());
  page.page_token = first.next_page_token;
  GYRO_ASSERT_OK_AND_ASSIGN(ModelPage second, client->ListModels("GYRO-R1", page));
  ASSERT_EQ(second.models.size(), 1u);
  EXPECT_EQ(second.models[0].version, 1);
  GYRO_ASSERT_OK_AND_ASSIGN(auto all, client->ListAllModels("GYRO-R1"));
  ASSERT_EQ(all.size(), 2u);
  EXPECT_THAT(client->ListModels("NO-SUCH"), StatusIs(absl::StatusCode::kNotFound));

  // Aliases with compare-and-set.
  GYRO_ASSERT_OK_AND_ASSIGN(AliasMove created,
                            client->SetAlias("GYRO-R1", "production", 1, /*expected=*/0));
  EXPECT_EQ(created.from_version, 0);
  EXPECT_EQ(created.to_version, 1);
  EXPECT_THAT(client->SetAlias("GYRO-R1", "production", 2, /*expected=*/0),
              StatusIs(absl::StatusCode::kFailedPrecondition));
  GYRO_ASSERT_OK_AND_ASSIGN(AliasMove promoted,
                            client->SetAlias("GYRO-R1", "production", 2, /*expected=*/1));
  EXPECT_EQ(promoted.from_version, 1);
  EXPECT_EQ(promoted.to_version, 2);
  EXPECT_GT(promoted.id, created.id);
  ASSERT_THAT(client->SetAlias("GYRO-R1", "candidate", 1), IsOk());
  EXPECT_THAT(client->SetAlias("GYRO-R1", "candidate", 9), StatusIs(absl::StatusCode::kNotFound));

  GYRO_ASSERT_OK_AND_ASSIGN(auto aliases, client->ListAliases("GYRO-R1"));
  ASSERT_EQ(aliases.size(), 2u);
  GYRO_ASSERT_OK_AND_ASSIGN(ModelDetails production, client->GetModel("GYRO-R1"));
  EXPECT_EQ(production.info.version, 2);
  EXPECT_THAT(production.aliases, ElementsAre("production"));

  GYRO_ASSERT_OK_AND_ASSIGN(auto history, client->AliasHistory("GYRO-R1", "production"));
  ASSERT_EQ(history.size(), 2u);
  EXPECT_EQ(history[0].to_version, 1);
  EXPECT_EQ(history[1].from_version, 1);
  EXPECT_EQ(history[1].to_version, 2);
  EXPECT_EQ(history[1].actor, "anonymous");
  GYRO_ASSERT_OK_AND_ASSIGN(auto every, client->AliasHistory("GYRO-R1"));
  EXPECT_EQ(every.size(), 3u);

  // Delete: refused while aliased, then allowed.
  EXPECT_THAT(client->DeleteModel("GYRO-R1", 2), StatusIs(absl::StatusCode::kFailedPrecondition));
  ASSERT_THAT(client->SetAlias("GYRO-R1", "candidate", 2), IsOk());
  ASSERT_THAT(client->DeleteModel("GYRO-R1", 1), IsOk());
  EXPECT_THAT(client->GetModel("GYRO-R1", ModelSelector::Version(1)),
              StatusIs(absl::StatusCode::kNotFound));
  EXPECT_THAT(client->DeleteModel("GYRO-R1", 1), StatusIs(absl::StatusCode::kNotFound));
}

TEST(RemoteRegistryTest, ExportImportMovesAModelBetweenRegistries) {
  GYRO_ASSERT_OK_AND_ASSIGN(auto source, ServerProcess::Start());
  GYRO_ASSERT_OK_AND_ASSIGN(auto target, ServerProcess::Start());
  std::unique_ptr<Client> from = Connect(*source);
  std::unique_ptr<Client> to = Connect(*target);
  ASSERT_THAT(TrainLinear(*from, "GYRO-X1", 1), IsOk());
  ASSERT_THAT(TrainLinear(*from, "GYRO-X1", 2), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(ExportedModelFile file,
                            from->ExportModel("GYRO-X1", ModelSelector::Version(2)));
  EXPECT_EQ(file.info.version, 2);

  EXPECT_THAT(to->ImportModel("GYRO-OTHER", file.file_bytes),
              StatusIs(absl::StatusCode::kInvalidArgument));
  std::string corrupt = file.file_bytes;
  corrupt[corrupt.size() / 2] ^= 0x01;
  EXPECT_THAT(to->ImportModel("GYRO-X1", corrupt), StatusIs(absl::StatusCode::kDataLoss));

  GYRO_ASSERT_OK_AND_ASSIGN(ImportResult imported,
                            to->ImportModel("GYRO-X1", file.file_bytes, "production"));
  EXPECT_EQ(imported.info.version, 1);
  EXPECT_EQ(imported.source_version, 2);
  GYRO_ASSERT_OK_AND_ASSIGN(ModelDetails a,
                            from->GetModel("GYRO-X1", ModelSelector::Version(2), true));
  GYRO_ASSERT_OK_AND_ASSIGN(ModelDetails b,
                            to->GetModel("GYRO-X1", ModelSelector::Production(), true));
  EXPECT_EQ(a.model_bytes, b.model_bytes);
  EXPECT_FALSE(a.model_bytes.empty());
  EXPECT_EQ(a.info.data_fingerprint, b.info.data_fingerprint);
}

constexpr char kTokens[] =
    "# test tokens\n"
    "station-token-0123456789 station bench-7\n"
    "nav-token-0123456789abcd navigation nav-1\n"
    "admin-token-0123456789ab admin alice\n";

TEST(RemoteRegistryTest, TokensAndRolesComeBackAsStatusCodes) {
  ServerProcess::Options options;
  options.tokens_text = kTokens;
  GYRO_ASSERT_OK_AND_ASSIGN(auto server, ServerProcess::Start(options));
  std::unique_ptr<Client> none = Connect(*server);
  std::unique_ptr<Client> wrong = Connect(*server, "not-a-known-token-at-all");
  std::unique_ptr<Client> station = Connect(*server, "station-token-0123456789");
  std::unique_ptr<Client> nav = Connect(*server, "nav-token-0123456789abcd");
  std::unique_ptr<Client> admin = Connect(*server, "admin-token-0123456789ab");

  EXPECT_THAT(none->ListGyros(), StatusIs(absl::StatusCode::kUnauthenticated));
  EXPECT_THAT(wrong->ListGyros(), StatusIs(absl::StatusCode::kUnauthenticated));
  ASSERT_THAT(TrainLinear(*station, "GYRO-T1", 1), IsOk());
  EXPECT_THAT(TrainLinear(*nav, "GYRO-T1", 2), StatusIs(absl::StatusCode::kPermissionDenied));
  EXPECT_THAT(station->SetAlias("GYRO-T1", "production", 1),
              StatusIs(absl::StatusCode::kPermissionDenied, HasSubstr("station")));
  GYRO_ASSERT_OK_AND_ASSIGN(AliasMove move, admin->SetAlias("GYRO-T1", "production", 1));
  EXPECT_EQ(move.actor, "alice");
  // Navigation computers fetch and export models to run offline.
  GYRO_ASSERT_OK_AND_ASSIGN(ExportedModelFile file, nav->ExportModel("GYRO-T1"));
  EXPECT_FALSE(file.file_bytes.empty());
  EXPECT_THAT(nav->FetchLocalCompensator("GYRO-T1"), IsOk());
  EXPECT_THAT(nav->DeleteModel("GYRO-T1", 1), StatusIs(absl::StatusCode::kPermissionDenied));
}

}  // namespace
}  // namespace gyrocomp
