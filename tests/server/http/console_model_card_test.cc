// The model card's training report through ConsoleApi over a real SQLite
// registry: a version trained now carries its per-record held-out scores
// and validation traces (core/train/report_json.h), drawn as figures, and a
// version stored with an older report without them still loads with the
// report as it was stored.

#include <memory>
#include <string>
#include <vector>

#include "core/model/model_codec.h"
#include "core/train/fit.h"
#include "core/train/report_json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "registry/sqlite_registry.h"
#include "server/engine/engine.h"
#include "server/engine/open_streams.h"
#include "server/http/console_api.h"
#include "sim/fixtures/models.h"
#include "tests/testutil/status_matchers.h"
#include "tests/testutil/temp_dir.h"

namespace gyrocomp {
namespace {

// An old report: the keys every stored report had before the per-record
// held-out scores were added.
constexpr char kOldReport[] =
    R"({"data_fingerprint":"00","ensemble_size":1,"epochs":7,"glitches_replaced":0,)"
    R"("hops_found":0,"layer_sizes":[3,5,1],"modes_tracked":0,"num_records":2,)"
    R"("num_samples":1200,"recipe":"lm","train_rmse_hz":0.001,"validation_ratio":0.5,)"
    R"("validation_rmse_hz":0.002})";

FitReport NewReport() {
  FitReport r;
  r.recipe = "lm";
  r.layer_sizes = {3, 5, 1};
  r.validation_ratio = 0.25;
  r.heldout_basis = kHeldOutTails;
  r.heldout_records = {{.name = "a.csv",
                        .index = 0,
                        .num_samples = 120,
                        .std_before_hz = 0.4,
                        .std_after_hz = 0.1,
                        .ratio = 0.25},
                       {.name = "b.csv",
                        .index = 1,
                        .num_samples = 90,
                        .std_before_hz = 0.2,
                        .std_after_hz = 0.05,
                        .ratio = 0.25}};
  return r;
}

std::int64_t Put(ModelRegistry& registry, const std::string& report_json) {
  Model model = testing::RandomModel({3}, 1, 7);
  model.serial = "CARD-1";
  NewModelVersion v;
  v.serial = "CARD-1";
  v.model_bytes = EncodeModel(model);
  v.recipe = "lm";
  v.report_json = report_json;
  v.data_fingerprint = std::string(64, '0');
  absl::StatusOr<ModelVersionInfo> info = registry.PutVersion(v);
  EXPECT_TRUE(info.ok()) << info.status();
  return info.ok() ? info->version : 0;
}

TEST(ReportJsonTest, HeldOutRecordsAreStoredWithTheirBasis) {
  const nlohmann::json j = nlohmann::json::parse(FitReportToJson(NewReport()));
  EXPECT_EQ(j["heldout_basis"], "tail");
  ASSERT_EQ(j["heldout_records"].size(), 2u);
  const nlohmann::json& b = j["heldout_records"][1];
  EXPECT_EQ(b["name"], "b.csv");
  EXPECT_EQ(b["index"], 1);
  EXPECT_EQ(b["num_samples"], 90);
  EXPECT_EQ(b["std_before_hz"].get<double>(), 0.2);
  EXPECT_EQ(b["std_after_hz"].get<double>(), 0.05);
  EXPECT_EQ(b["ratio"].get<double>(), 0.25);
  EXPECT_EQ(j["validation_ratio"].get<double>(), 0.25);
}

TEST(ReportJsonTest, AFamilySelectionListsEveryCandidateAndTheWinner) {
  FitReport r = NewReport();
  EXPECT_FALSE(nlohmann::json::parse(FitReportToJson(r)).contains("candidates"));
  r.candidates = {{.recipe = "oe",
                   .heldout_ratio = 1.07,
                   .selection_score = 0.9,
                   .worst_record_ratio = 1.4,
                   .rejected = true,
                   .seconds = 0.5},
                  {.recipe = "oe:hop_tracking=0",
                   .heldout_ratio = 0.5,
                   .selection_score = 0.6,
                   .worst_record_ratio = 0.8,
                   .rejected = false,
                   .seconds = 0.4}};
  r.selected = "oe:hop_tracking=0";
  r.selection_reason = "oe:hop_tracking=0 has the lowest selection score";
  const nlohmann::json j = nlohmann::json::parse(FitReportToJson(r));
  ASSERT_EQ(j["candidates"].size(), 2u);
  EXPECT_EQ(j["candidates"][0]["recipe"], "oe");
  EXPECT_EQ(j["candidates"][0]["heldout_ratio"].get<double>(), 1.07);
  EXPECT_EQ(j["candidates"][0]["selection_score"].get<double>(), 0.9);
  EXPECT_EQ(j["candidates"][0]["worst_record_ratio"].get<double>(), 1.4);
  EXPECT_EQ(j["candidates"][0]["rejected"], true);
  EXPECT_EQ(j["candidates"][1]["rejected"], false);
  EXPECT_EQ(j["selected"], "oe:hop_tracking=0");
  EXPECT_EQ(j["selection_reason"], r.selection_reason);
}

TEST(ReportJsonTest, AReportWithoutHeldOutRecordsHasTheOldKeysOnly) {
  FitReport r = NewReport();
  r.heldout_basis.clear();
  r.heldout_records.clear();
  const nlohmann::json j = nlohmann::json::parse(FitReportToJson(r));
  EXPECT_FALSE(j.contains("heldout_basis"));
  EXPECT_FALSE(j.contains("heldout_records"));
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  const nlohmann::json old = nlohmann::json::parse(kOldReport);
  std::vector<std::string> old_keys;
  for (const auto& [key, value] : old.items()) old_keys.push_back(key);
  EXPECT_EQ(keys, old_keys);
}

TEST(ConsoleModelCardTest, NewAndOldReportsBothLoad) {
  testing::TempDir dir;
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> registry,
                            OpenSqliteRegistry(dir.File("r.db")));
  const std::int64_t old_version = Put(*registry, kOldReport);
  const std::int64_t new_version = Put(*registry, FitReportToJson(NewReport()));
  Engine engine(std::move(registry), EngineOptions{});
  OpenStreams streams;
  ConsoleApi api(&engine, &streams);

  GYRO_ASSERT_OK_AND_ASSIGN(nlohmann::json fresh, api.Model("CARD-1", new_version));
  ASSERT_EQ(fresh["report"]["heldout_records"].size(), 2u);
  EXPECT_EQ(fresh["report"]["heldout_records"][0]["name"], "a.csv");
  EXPECT_EQ(fresh["report"]["heldout_basis"], "tail");
  EXPECT_EQ(fresh["info"]["heldout_ratio"].get<double>(), 0.25);

  GYRO_ASSERT_OK_AND_ASSIGN(nlohmann::json old, api.Model("CARD-1", old_version));
  EXPECT_EQ(old["report"], nlohmann::json::parse(kOldReport));
  EXPECT_FALSE(old["report"].contains("heldout_records"));
  EXPECT_EQ(old["info"]["heldout_ratio"].get<double>(), 0.5);
}

}  // namespace
}  // namespace gyrocomp

namespace gyrocomp {
namespace {

// NewReport() with a trace for each held-out record, kept as Fit keeps them.
std::string ReportWithTraces() {
  FitReport r = NewReport();
  for (const HeldOutRecordScore& row : r.heldout_records) {
    std::vector<double> t(static_cast<std::size_t>(row.num_samples)), b(t.size()), d(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      t[i] = static_cast<double>(i);
      d[i] = 0.001 * t[i];
      b[i] = 5.0 + d[i];
    }
    RecordScore score;
    score.adev_before = {{1, 1.0, 0.02, 100}, {2, 2.0, 0.03, 90}};
    score.adev_after = {{1, 1.0, 0.01, 100}, {2, 2.0, 0.007, 90}};
    KeepValidationTrace(static_cast<std::size_t>(row.index), r.heldout_records.size(), row.name, t,
                        b, std::vector<double>(t.size(), 5.0), d, score, &r.validation_traces);
  }
  return FitReportToJson(r);
}

TEST(ConsoleModelCardTest, StoredTracesAreDrawnAndBrokenOnesDoNotStopTheCard) {
  testing::TempDir dir;
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> registry,
                            OpenSqliteRegistry(dir.File("r.db")));
  const std::int64_t with = Put(*registry, ReportWithTraces());
  const std::int64_t old = Put(*registry, kOldReport);
  nlohmann::json broken_report = nlohmann::json::parse(ReportWithTraces());
  broken_report["validation_traces"][1].erase("t_s");
  const std::int64_t broken = Put(*registry, broken_report.dump());
  Engine engine(std::move(registry), EngineOptions{});
  OpenStreams streams;
  ConsoleApi api(&engine, &streams);

  GYRO_ASSERT_OK_AND_ASSIGN(nlohmann::json card, api.Model("CARD-1", with));
  ASSERT_EQ(card["validation_figures"].size(), 2u);
  EXPECT_EQ(card["validation_figures"][1]["name"], "b.csv");
  EXPECT_EQ(card["validation_figures"][0]["points"], 120);  // 120 samples, 250 at most
  EXPECT_THAT(card["validation_figures"][1]["figures"]["bias"].get<std::string>(),
              ::testing::HasSubstr("data-chart=\"trace-bias-1\""));
  EXPECT_FALSE(card.contains("validation_figures_error"));
  // The card's report is the stored one, traces included (as GetModel).
  EXPECT_EQ(card["report"]["validation_traces"].size(), 2u);

  GYRO_ASSERT_OK_AND_ASSIGN(nlohmann::json old_card, api.Model("CARD-1", old));
  EXPECT_TRUE(old_card["validation_figures"].empty());
  EXPECT_FALSE(old_card.contains("validation_figures_error"));
  EXPECT_EQ(old_card["report"], nlohmann::json::parse(kOldReport));

  GYRO_ASSERT_OK_AND_ASSIGN(nlohmann::json broken_card, api.Model("CARD-1", broken));
  EXPECT_TRUE(broken_card["validation_figures"].empty());
  EXPECT_THAT(broken_card["validation_figures_error"].get<std::string>(),
              ::testing::HasSubstr("validation_traces[1].t_s"));
  EXPECT_EQ(broken_card["report"]["recipe"], "lm");
}

}  // namespace
}  // namespace gyrocomp
