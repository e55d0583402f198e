// The gyrocomp CLI's remote verbs against a real gyrocomp-server: exit codes
// (client/cli/exit_codes.h), --json output, environment variables, and
// `compensate --follow` on a file that grows while it runs.

#include <signal.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "client/client.h"
#include "core/data/csv.h"
#include "core/data/format_double.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "local/local_compensator.h"
#include "nlohmann/json.hpp"
#include "tests/client/remote/cli_runner.h"
#include "tests/client/remote/test_data.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::CliProcess;
using ::gyrocomp::testing::CliResult;
using ::gyrocomp::testing::Env;
using ::gyrocomp::testing::RunCli;
using ::gyrocomp::testing::ServerProcess;
using ::gyrocomp::testing::TempDir;
using ::testing::HasSubstr;

nlohmann::json Json(const CliResult& r) {
  nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << "stdout is not JSON: " << r.out << "\nstderr: " << r.err;
  return j;
}

std::string WriteRecord(const TempDir& dir, const std::string& name, const Record& r) {
  const std::string path = dir.File(name);
  EXPECT_TRUE(WriteCsvFile(path, r).ok());
  return path;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The rows of a CSV text, cells split (header row first).
std::vector<std::vector<std::string>> Rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  for (absl::string_view line : absl::StrSplit(text, '\n', absl::SkipEmpty())) {
    rows.push_back(absl::StrSplit(line, ','));
  }
  return rows;
}

int Column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == name) return static_cast<int>(c);
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

class RemoteCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GYRO_ASSERT_OK_AND_ASSIGN(server_, ServerProcess::Start());
    env_ = {{"GYROCOMP_SERVER", server_->address()}};
  }

  std::unique_ptr<Client> Connect() {
    ClientOptions options;
    options.addresses = {server_->address()};
    auto c = Client::Create(options);
    return c.ok() ? *std::move(c) : nullptr;
  }

  std::unique_ptr<ServerProcess> server_;
  Env env_;
  TempDir dir_;
};

TEST_F(RemoteCliTest, StationWorkflowWithJsonOutput) {
  const std::vector<Record> recs = testing::StartupRecords("GYRO-L1", 3);
  const std::string a = WriteRecord(dir_, "a.csv", recs[0]);
  const std::string b = WriteRecord(dir_, "b.csv", recs[1]);
  const std::string c = WriteRecord(dir_, "c.csv", recs[2]);

  CliResult r = RunCli({"train", "--serial", "GYRO-L1", "--recipe", "linear", "--alias",
                        "candidate", "--station", "bench-1", "--json", a, b},
                       env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = Json(r);
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["serial"], "GYRO-L1");
  EXPECT_EQ(j["alias_set"], "candidate");
  EXPECT_EQ(j["num_records"], 2);

  r = RunCli({"evaluate", "--serial", "GYRO-L1", "--alias", "candidate", "--json", c}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = Json(r);
  EXPECT_EQ(j["version"], 1);
  ASSERT_EQ(j["records"].size(), 1u);
  EXPECT_EQ(j["records"][0]["num_samples"], 600);
  EXPECT_LT(j["overall"]["ratio"].get<double>(), 1.0);

  r = RunCli({"models", "promote", "GYRO-L1", "1", "--expect", "0", "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = Json(r);
  EXPECT_EQ(j["alias"], "production");
  EXPECT_EQ(j["from_version"], nullptr);
  EXPECT_EQ(j["to_version"], 1);

  r = RunCli({"models", "promote", "GYRO-L1", "1", "--expect", "5"}, env_);
  EXPECT_EQ(r.exit_code, 4) << r.err;  // kExitConflict
  EXPECT_THAT(r.err, HasSubstr("gyrocomp: error:"));

  r = RunCli({"models", "list", "GYRO-L1", "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = Json(r);
  ASSERT_EQ(j["models"].size(), 1u);
  EXPECT_EQ(j["models"][0]["station"], "bench-1");
  EXPECT_EQ(j["models"][0]["aliases"].size(), 2u);

  r = RunCli({"models", "show", "GYRO-L1", "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = Json(r);
  EXPECT_EQ(j["version"], 1);
  EXPECT_TRUE(j["report"].is_object());

  r = RunCli({"models", "show", "NO-SUCH-GYRO"}, env_);
  EXPECT_EQ(r.exit_code, 3) << r.err;  // kExitNotFound

  r = RunCli({"models", "history", "GYRO-L1", "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Json(r)["events"].size(), 2u);

  r = RunCli({"gyros", "list", "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = Json(r);
  ASSERT_EQ(j["gyros"].size(), 1u);
  EXPECT_EQ(j["gyros"][0]["serial"], "GYRO-L1");

  const std::string file = dir_.File("l1.gyroexp");
  r = RunCli({"models", "export", "GYRO-L1", "--version", "1", "--out", file, "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Json(r)["bytes"].get<std::size_t>(), ReadText(file).size());
  r = RunCli({"models", "import", "GYRO-L1", file, "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = Json(r);
  EXPECT_EQ(j["model"]["version"], 2);
  EXPECT_EQ(j["source_version"], 1);

  // The CLI spellings push / pull, and push without a serial: the file's.
  const std::string pulled = dir_.File("pulled.gyroexp");
  r = RunCli({"models", "pull", "GYRO-L1", "--version", "2", "--out", pulled}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"models", "push", pulled, "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = Json(r);
  EXPECT_EQ(j["model"]["serial"], "GYRO-L1");
  EXPECT_EQ(j["model"]["version"], 3);
  EXPECT_EQ(j["source_version"], 2);
  r = RunCli({"models", "push", "--serial", "GYRO-OTHER", pulled}, env_);
  EXPECT_EQ(r.exit_code, 2) << r.err;  // the file's serial is GYRO-L1
  EXPECT_THAT(r.err, HasSubstr("GYRO-L1"));
  r = RunCli({"models", "push", dir_.File("nothere.gyroexp")}, env_);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  r = RunCli({"models", "delete", "GYRO-L1", "3"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  r = RunCli({"models", "delete", "GYRO-L1", "1"}, env_);
  EXPECT_EQ(r.exit_code, 4) << r.err;  // aliased
  r = RunCli({"models", "delete", "GYRO-L1", "2", "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Json(r)["deleted_version"], 2);
}

// A model trained offline by `gyrocomp fit` is registered as it is: the
// server stores its recipe and report, and names it a model trained offline.
TEST_F(RemoteCliTest, PushRegistersAModelTrainedOffline) {
  const std::string train = dir_.File("train.csv"), model = dir_.File("fit.gyroexp");
  CliResult r = RunCli(
      {"simulate", "--serial", "GYRO-FIT", "--scenario", "startup", "--seed", "4", "--out", train});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"fit", "--serial", "GYRO-FIT", "--recipe", "lm", "--set", "restarts=1", "--out",
              model, train});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"models", "push", model}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("a model trained offline"));
  r = RunCli({"models", "show", "GYRO-FIT", "--version", "1", "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = Json(r);
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["recipe"], "lm");
  EXPECT_EQ(j["report"]["recipe"], "lm");
}

// The default recipe (auto) selects between families: the client library's
// TrainResult carries every candidate, the one stored and why, and
// `gyrocomp train` prints them (a table and a line) and puts them in --json.
TEST_F(RemoteCliTest, TrainWithTheDefaultRecipeShowsItsFamilySelection) {
  const std::vector<Record> recs = testing::StartupRecords("GYRO-A1", 3);
  std::unique_ptr<Client> client = Connect();
  ASSERT_NE(client, nullptr);
  TrainSpec spec;
  spec.serial = "GYRO-A1";  // no recipe: the server's default
  GYRO_ASSERT_OK_AND_ASSIGN(TrainResult result, client->Train(spec, recs));
  EXPECT_EQ(result.recipe, "auto");
  ASSERT_EQ(result.candidates.size(), 2u);
  EXPECT_EQ(result.candidates[0].recipe, "oe");
  EXPECT_EQ(result.candidates[1].recipe, "oe:hop_tracking=0");
  for (const CandidateScore& c : result.candidates) {
    EXPECT_GT(c.heldout_ratio, 0.0) << c.recipe;
    EXPECT_GT(c.selection_score, 0.0) << c.recipe;
    EXPECT_GE(c.worst_record_ratio, c.selection_score * 0.999) << c.recipe;
  }
  EXPECT_TRUE(result.selected == "oe" || result.selected == "oe:hop_tracking=0") << result.selected;
  EXPECT_THAT(result.selection_reason, HasSubstr(result.selected));

  const std::string a = WriteRecord(dir_, "a.csv", recs[0]);
  const std::string b = WriteRecord(dir_, "b.csv", recs[1]);
  const std::string c = WriteRecord(dir_, "c.csv", recs[2]);
  CliResult r = RunCli({"train", "--serial", "GYRO-A1", "--json", a, b, c}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = Json(r);
  EXPECT_EQ(j["recipe"], "auto");
  ASSERT_EQ(j["candidates"].size(), 2u);
  EXPECT_EQ(j["candidates"][0]["recipe"], "oe");
  EXPECT_EQ(j["candidates"][1]["recipe"], "oe:hop_tracking=0");
  EXPECT_TRUE(j["candidates"][1].contains("worst_record_ratio"));
  EXPECT_TRUE(j["candidates"][1].contains("rejected"));
  // The same records and seed: the same choice, the same reason.
  EXPECT_EQ(j["selected"], result.selected);
  EXPECT_EQ(j["selection_reason"], result.selection_reason);
  EXPECT_DOUBLE_EQ(j["candidates"][0]["selection_score"].get<double>(),
                   result.candidates[0].selection_score);

  r = RunCli({"train", "--serial", "GYRO-A1", a, b, c}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("selection_score"));
  EXPECT_THAT(r.out, HasSubstr("oe:hop_tracking=0"));
  EXPECT_THAT(r.out, HasSubstr("selected " + result.selected + ": " + result.selection_reason));

  // A recipe without family selection shows none.
  r = RunCli({"train", "--serial", "GYRO-A1", "--recipe", "linear", "--json", a, b}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(Json(r).contains("candidates"));
}

TEST_F(RemoteCliTest, CompensateWritesTheServersNumbersExactly) {
  const std::vector<Record> recs = testing::StartupRecords("GYRO-L2", 2);
  std::unique_ptr<Client> client = Connect();
  TrainSpec spec;
  spec.serial = "GYRO-L2";
  spec.recipe = "linear";
  ASSERT_TRUE(client->Train(spec, {recs[0]}).ok());
  const std::string in = WriteRecord(dir_, "in.csv", recs[1]);
  const std::string out = dir_.File("out.csv");

  CliResult r = RunCli({"compensate", "--server", server_->address(), "--serial", "GYRO-L2",
                        "--latest", in, "--out", out, "--batch-samples", "64", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = Json(r);
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["samples"], 600);
  EXPECT_EQ(j["records"], 1);

  auto local = client->FetchLocalCompensator("GYRO-L2", ModelSelector::Latest());
  ASSERT_TRUE(local.ok()) << local.status();
  auto expected = local->CompensateRecord(recs[1]);
  ASSERT_TRUE(expected.ok());
  const auto rows = Rows(ReadText(out));
  ASSERT_EQ(rows.size(), 601u);
  const int col = Column(rows[0], "compensated_bias_hz");
  for (std::size_t i = 0; i < 600; ++i) {
    ASSERT_EQ(rows[i + 1][col], FormatDouble(expected->compensated_bias_hz[i])) << "row " << i;
  }
  // The live path's flags, as `apply` writes them; no sigma without confidence.
  EXPECT_EQ(j["has_confidence"], false);
  EXPECT_EQ(rows[0].back(), "live_flags");
  LocalCompensator::Stream local_stream = local->OpenStream();
  GYRO_ASSERT_OK_AND_ASSIGN(CompensatedBatch want,
                            local_stream.Process(SplitRecord(recs[1], 0, 600)[0]));
  const int flags_col = Column(rows[0], "live_flags");
  for (std::size_t i = 0; i < 600; ++i) {
    ASSERT_EQ(rows[i + 1][flags_col], std::to_string(want.flags[i])) << "row " << i;
  }
  // Without --out the CSV goes to stdout.
  r = RunCli({"compensate", "--serial", "GYRO-L2", "--version", "1", in}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, ReadText(out));
}

// A model with confidence (the default recipe's ensemble) adds each
// answer's 1-sigma, exactly as the library's stream gives it.
TEST_F(RemoteCliTest, CompensateWritesTheConfidenceOfAModelThatHasOne) {
  const std::vector<Record> recs = testing::StartupRecords("GYRO-L4", 3);
  std::unique_ptr<Client> client = Connect();
  TrainSpec spec;
  spec.serial = "GYRO-L4";
  ASSERT_TRUE(client->Train(spec, {recs[0], recs[1]}).ok());
  const std::string in = WriteRecord(dir_, "in.csv", recs[2]);
  const std::string out = dir_.File("out.csv");
  CliResult r =
      RunCli({"compensate", "--serial", "GYRO-L4", "--latest", in, "--out", out, "--json"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Json(r)["has_confidence"], true);

  GYRO_ASSERT_OK_AND_ASSIGN(LocalCompensator local,
                            client->FetchLocalCompensator("GYRO-L4", ModelSelector::Latest()));
  LocalCompensator::Stream local_stream = local.OpenStream();
  GYRO_ASSERT_OK_AND_ASSIGN(CompensatedBatch want,
                            local_stream.Process(SplitRecord(recs[2], 0, 1 << 20)[0]));
  ASSERT_EQ(want.drift_sigma_hz.size(), recs[2].size());
  const auto rows = Rows(ReadText(out));
  ASSERT_EQ(rows.size(), recs[2].size() + 1);
  EXPECT_EQ(rows[0].back(), "drift_sigma_hz");
  const int col = Column(rows[0], "drift_sigma_hz");
  for (std::size_t i = 0; i < recs[2].size(); ++i) {
    ASSERT_EQ(rows[i + 1][col], FormatDouble(want.drift_sigma_hz[i])) << "row " << i;
  }
}

TEST_F(RemoteCliTest, ExitCodesForUsageInputNotFoundAndUnavailable) {
  const std::string good = WriteRecord(dir_, "good.csv", testing::StartupRecords("GYRO-L3", 1)[0]);
  const std::string bad = dir_.File("bad.csv");
  std::ofstream(bad) << "t_s,bias_hz,intensity_v\n0,0.1,2.5\n1,x,2.5\n2,0.1,2.5\n";

  CliResult r = RunCli({"gyros", "list"});  // neither --server nor GYROCOMP_SERVER
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("GYROCOMP_SERVER"));

  r = RunCli({"train", "--serial", "GYRO-L3", bad}, env_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("line 3"));

  r = RunCli({"train", "--serial", "GYRO-L3", dir_.File("missing.csv")}, env_);
  EXPECT_EQ(r.exit_code, 3) << r.err;

  r = RunCli({"compensate", "--serial", "GYRO-NONE", good}, env_);
  EXPECT_EQ(r.exit_code, 3) << r.err;

  r = RunCli({"gyros", "list", "--server",
              "127.0.0.1:" + std::to_string(testing::UnusedLoopbackPort()), "--timeout", "1"});
  EXPECT_EQ(r.exit_code, 5) << r.err;  // kExitUnavailable
  EXPECT_THAT(r.err, HasSubstr("unavailable"));
}

TEST(RemoteCliTokenTest, TokensFromFlagOrEnvironment) {
  ServerProcess::Options options;
  options.tokens_text =
      "station-token-0123456789 station bench-7\n"
      "admin-token-0123456789ab admin alice\n";
  GYRO_ASSERT_OK_AND_ASSIGN(auto server, ServerProcess::Start(options));
  TempDir dir;
  const std::string csv = dir.File("a.csv");
  ASSERT_TRUE(WriteCsvFile(csv, testing::StartupRecords("GYRO-K1", 1)[0]).ok());
  const Env env = {{"GYROCOMP_SERVER", server->address()}};

  CliResult r = RunCli({"gyros", "list"}, env);
  EXPECT_EQ(r.exit_code, 6) << r.err;  // kExitDenied: no token
  r = RunCli({"train", "--serial", "GYRO-K1", "--recipe", "linear", "--token",
              "station-token-0123456789", csv},
             env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"models", "promote", "GYRO-K1", "1", "--token", "station-token-0123456789"}, env);
  EXPECT_EQ(r.exit_code, 6) << r.err;  // a station may not move production
  Env admin = env;
  admin["GYROCOMP_TOKEN"] = "admin-token-0123456789ab";
  r = RunCli({"models", "promote", "GYRO-K1", "1", "--json"}, admin);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Json(r)["actor"], "alice");
}

// Appends `text` to `path` and flushes it to the file system.
void Append(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::app | std::ios::binary);
  out << text;
}

std::string CsvRow(const Record& r, std::size_t i, const std::string& record_id) {
  std::string row;
  AppendDouble(r.t_s[i], &row);
  row += ',';
  AppendDouble(r.bias_hz[i], &row);
  row += ',';
  AppendDouble(r.intensity_v[i], &row);
  row += ',' + record_id + '\n';
  return row;
}

std::size_t LineCount(const std::string& path) {
  const std::string text = ReadText(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST_F(RemoteCliTest, FollowCompensatesAFileWhileABenchWritesIt) {
  const std::vector<Record> recs = testing::StartupRecords("GYRO-F1", 3);
  std::unique_ptr<Client> client = Connect();
  TrainSpec spec;
  spec.serial = "GYRO-F1";
  spec.recipe = "linear";
  ASSERT_TRUE(client->Train(spec, {recs[0]}).ok());
  ASSERT_TRUE(client->SetAlias("GYRO-F1", "production", 1).ok());

  // The bench has written the header and the first rows when we start.
  const std::string in = dir_.File("live.csv");
  const std::string out = dir_.File("live_out.csv");
  Append(in, "t_s,bias_hz,intensity_v,record\n");
  std::size_t written = 0;
  for (; written < 100; ++written) Append(in, CsvRow(recs[1], written, "run-a"));
  CliProcess follow({"compensate", "--serial", "GYRO-F1", in, "--out", out, "--follow", "--poll-s",
                     "0.05", "--idle-timeout-s", "5", "--json"},
                    env_);
  // The rest of record run-a arrives in uneven chunks, one row split across
  // two writes, then record run-b.
  for (std::size_t i = written; i < recs[1].size(); i += 37) {
    std::string chunk;
    for (std::size_t k = i; k < std::min(i + 37, recs[1].size()); ++k)
      chunk += CsvRow(recs[1], k, "run-a");
    const std::size_t half = chunk.size() - 9;
    Append(in, chunk.substr(0, half));
    absl::SleepFor(absl::Milliseconds(20));
    Append(in, chunk.substr(half));
    absl::SleepFor(absl::Milliseconds(20));
  }
  for (std::size_t i = 0; i < recs[2].size(); ++i) Append(in, CsvRow(recs[2], i, "run-b"));
  CliResult r = follow.Wait();  // ends after 5 s without new rows
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = Json(r);
  EXPECT_EQ(j["samples"], 1200);
  EXPECT_EQ(j["records"], 2);

  // Row for row what the model gives each record from its start.
  const auto rows = Rows(ReadText(out));
  ASSERT_EQ(rows.size(), 1201u);
  const int col = Column(rows[0], "compensated_bias_hz");
  const int rec_col = Column(rows[0], "record");
  GYRO_ASSERT_OK_AND_ASSIGN(LocalCompensator local, client->FetchLocalCompensator("GYRO-F1"));
  for (int k = 0; k < 2; ++k) {
    const Record& rec = recs[static_cast<std::size_t>(k) + 1];
    // The CSV round trip is exact, so the local result must match the text.
    GYRO_ASSERT_OK_AND_ASSIGN(Compensation expected, local.CompensateRecord(rec));
    for (std::size_t i = 0; i < rec.size(); ++i) {
      const auto& row = rows[1 + static_cast<std::size_t>(k) * 600 + i];
      ASSERT_EQ(row[rec_col], k == 0 ? "run-a" : "run-b");
      ASSERT_EQ(row[col], FormatDouble(expected.compensated_bias_hz[i]))
          << "record " << k << " row " << i;
    }
  }
}

TEST_F(RemoteCliTest, FollowEndsCleanlyOnInterrupt) {
  const std::vector<Record> recs = testing::StartupRecords("GYRO-F2", 2);
  std::unique_ptr<Client> client = Connect();
  TrainSpec spec;
  spec.serial = "GYRO-F2";
  spec.recipe = "linear";
  ASSERT_TRUE(client->Train(spec, {recs[0]}).ok());
  const std::string in = dir_.File("live.csv");
  const std::string out = dir_.File("live_out.csv");
  Append(in, "t_s,bias_hz,intensity_v,record\n");
  for (std::size_t i = 0; i < 250; ++i) Append(in, CsvRow(recs[1], i, "r"));
  CliProcess follow({"compensate", "--serial", "GYRO-F2", "--latest", in, "--out", out, "--follow",
                     "--poll-s", "0.05"},
                    env_);
  // Wait (bounded) until every row so far is compensated, then interrupt.
  for (int tries = 0; tries < 600 && LineCount(out) < 251; ++tries)
    absl::SleepFor(absl::Milliseconds(50));
  ASSERT_EQ(LineCount(out), 251u);
  follow.Signal(SIGINT);
  CliResult r = follow.Wait();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(LineCount(out), 251u);
}

TEST_F(RemoteCliTest, FollowReportsABadRowWithFileAndLine) {
  const std::string in = dir_.File("live.csv");
  std::unique_ptr<Client> client = Connect();
  TrainSpec spec;
  spec.serial = "GYRO-F3";
  spec.recipe = "linear";
  ASSERT_TRUE(client->Train(spec, testing::StartupRecords("GYRO-F3", 1)).ok());
  Append(in, "t_s,bias_hz,intensity_v\n0,0.1,2.5\n1,0.1,2.6\n2,0.1,oops\n");
  CliResult r = RunCli({"compensate", "--serial", "GYRO-F3", "--latest", in, "--follow", "--poll-s",
                        "0.05", "--idle-timeout-s", "2"},
                       env_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("line 4, column 'intensity_v'"));
}

}  // namespace
}  // namespace gyrocomp
