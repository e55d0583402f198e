// Shadow candidates end to end: the real gyrocomp-server and the real
// gyrocomp CLI over TCP loopback. A stream on a poor production version,
// shadowed by a better candidate, answers exactly as without the shadow,
// and `gyrocomp models compare` ranks the candidate ahead.

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "client/client.h"
#include "core/data/csv.h"
#include "core/model/export_file.h"
#include "core/model/model_codec.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "sim/fixtures/models.h"
#include "tests/client/remote/cli_runner.h"
#include "tests/client/remote/test_data.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::CliResult;
using ::gyrocomp::testing::RunCli;
using ::gyrocomp::testing::ServerProcess;
using ::gyrocomp::testing::TempDir;
using ::testing::HasSubstr;

constexpr char kSerial[] = "GYRO-SHADOW";

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class ShadowCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GYRO_ASSERT_OK_AND_ASSIGN(server_, ServerProcess::Start());
    ClientOptions options;
    options.addresses = {server_->address()};
    GYRO_ASSERT_OK_AND_ASSIGN(client_, Client::Create(options));
    // Version 1, production: random weights, a deliberately poor model.
    Model poor = testing::RandomModel({3}, 1, 7);
    poor.serial = kSerial;
    ExportedModel file;
    file.serial = kSerial;
    file.version = 1;
    file.recipe = "random";
    file.report_json = "{}";
    file.data_fingerprint = std::string(64, '0');
    file.model_bytes = EncodeModel(poor);
    ASSERT_THAT(client_->ImportModel(kSerial, EncodeExportFile(file), "production"),
                testing::IsOk());
    // Version 2, candidate: trained on the gyro's own records.
    TrainSpec spec;
    spec.serial = kSerial;
    spec.recipe = "linear";
    spec.set_alias = "candidate";
    ASSERT_THAT(client_->Train(spec, testing::StartupRecords(kSerial, 2)), testing::IsOk());
    // A fresh record of the same gyro.
    input_ = dir_.File("fresh.csv");
    ASSERT_THAT(WriteCsvFile(input_, testing::StartupRecords(kSerial, 1, 11)[0]), testing::IsOk());
  }

  CliResult Compensate(const std::vector<std::string>& extra, const std::string& out) {
    std::vector<std::string> args = {
        "compensate", "--server", server_->address(), "--serial", kSerial, input_, "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunCli(args);
  }

  std::unique_ptr<ServerProcess> server_;
  std::unique_ptr<Client> client_;
  TempDir dir_;
  std::string input_;
};

TEST_F(ShadowCliTest, ABetterCandidateShowsAheadInModelsCompare) {
  CliResult plain = Compensate({}, dir_.File("plain.csv"));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  CliResult shadowed = Compensate({"--shadow", "candidate"}, dir_.File("shadowed.csv"));
  ASSERT_EQ(shadowed.exit_code, 0) << shadowed.err;
  // The answers are the primary's, byte for byte.
  EXPECT_EQ(ReadText(dir_.File("shadowed.csv")), ReadText(dir_.File("plain.csv")));

  CliResult r = RunCli({"models", "compare", "--server", server_->address(), kSerial, "--shadow",
                        "candidate", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  ASSERT_EQ(j["comparisons"].size(), 1u) << r.out;
  const nlohmann::json& c = j["comparisons"][0];
  EXPECT_EQ(c["primary_version"], 1);
  EXPECT_EQ(c["shadow_version"], 2);
  EXPECT_EQ(c["samples"], 600);
  EXPECT_LT(c["shadow_std_hz"].get<double>(), c["primary_std_hz"].get<double>());
  EXPECT_LT(c["std_ratio"].get<double>(), 1.0);
  EXPECT_TRUE(c["shadow_ahead"].get<bool>());
  ASSERT_FALSE(c["allan"].empty());
  EXPECT_EQ(c["allan"][0]["tau_s"], 1.0);

  // A second stream adds to the same comparison; --json names the shadow.
  CliResult again = Compensate({"--shadow", "2", "--json"}, dir_.File("again.csv"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  nlohmann::json opened = nlohmann::json::parse(again.out, nullptr, false);
  ASSERT_FALSE(opened.is_discarded()) << again.out;
  EXPECT_EQ(opened["version"], 1);
  EXPECT_EQ(opened["shadow_version"], 2);
  EXPECT_EQ(opened["shadow_resolved_from"], "version 2");
  r = RunCli(
      {"models", "compare", "--server", server_->address(), kSerial, "--shadow-version", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("version 1 (primary) vs version 2 (shadow), 1200 samples, "
                               "shadow ahead"));
  EXPECT_THAT(r.out, HasSubstr("std_hz"));
  EXPECT_THAT(r.out, HasSubstr("flagged"));
  // Through the client library as well.
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<ModelComparison> list, client_->CompareModels(kSerial));
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].summary.samples, 1200);
}

TEST_F(ShadowCliTest, BadShadowsAreRefusedAtStreamOpen) {
  CliResult r = Compensate({"--shadow", "nosuchalias"}, dir_.File("a.csv"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("nosuchalias"));
  r = Compensate({"--shadow", "production"}, dir_.File("b.csv"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("another version"));
  r = RunCli({"models", "compare", "--server", server_->address(), kSerial, "--shadow", "x9"});
  EXPECT_NE(r.exit_code, 0);
  r = RunCli({"models", "compare", "--server", server_->address(), kSerial});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("no shadow comparisons yet"));
}

}  // namespace
}  // namespace gyrocomp
