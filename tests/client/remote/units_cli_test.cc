// --units hz|deg_per_h|both on the remote verbs that print scores (train's
// training score, evaluate) against a real gyrocomp-server: the registry's
// scale factor or the flags' override, exact conversions in JSON, the
// tables' columns, and the refusal of deg/h for a gyro without one.

#include <string>
#include <vector>

#include "core/data/csv.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/client/remote/cli_runner.h"
#include "tests/client/remote/test_data.h"
#include "tests/client/units_json_checks.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using testing::CliResult;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunCli;

// stdout as JSON (null when it is not).
nlohmann::json Json(const CliResult& r) {
  if (nlohmann::json::accept(r.out)) return nlohmann::json::parse(r.out);
  ADD_FAILURE() << "not JSON: " << r.out << "\nstderr: " << r.err;
  return nullptr;
}

class UnitsCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GYRO_ASSERT_OK_AND_ASSIGN(server_, testing::ServerProcess::Start());
    env_ = {{"GYROCOMP_SERVER", server_->address()}};
    const std::vector<Record> recs = testing::StartupRecords("GYRO-U1", 3);
    ASSERT_EQ(recs.size(), 3u);
    const char* names[] = {"r0.csv", "r1.csv", "r2.csv"};
    for (std::size_t k = 0; k < recs.size(); ++k) {
      files_.push_back(dir_.File(names[k]));
      ASSERT_TRUE(WriteCsvFile(files_.back(), recs[k]).ok());
    }
  }

  CliResult Evaluate(const std::vector<std::string>& flags) {
    std::vector<std::string> args = {"evaluate", "--serial", "GYRO-U1", files_[2]};
    args.insert(args.end(), flags.begin(), flags.end());
    return RunCli(args, env_);
  }

  std::unique_ptr<testing::ServerProcess> server_;
  testing::Env env_;
  testing::TempDir dir_;
  std::vector<std::string> files_;
};

TEST_F(UnitsCliTest, TheRegistrysScaleFactorOrTheFlagsConvertExactly) {
  // Trained with 0.5 arcsec per pulse: the registry stores S = 2 Hz per deg/h.
  CliResult r =
      RunCli({"train", "--serial", "GYRO-U1", "--recipe", "linear", "--alias", "production",
              "--arcsec-per-pulse", "0.5", "--units", "both", "--json", files_[0], files_[1]},
             env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = Json(r);
  ASSERT_TRUE(j.contains("training_score")) << r.out;
  testing::ExpectDegreesPerHourExactly(j["training_score"], 2.0);

  r = Evaluate({"--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json hz = Json(r);
  EXPECT_FALSE(hz["overall"].contains("std_before_deg_per_h"));
  EXPECT_FALSE(hz["records"][0]["allan"][0].contains("adev_before_deg_per_h"));

  for (const char* units : {"deg_per_h", "both"}) {
    r = Evaluate({"--json", "--units", units});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    j = Json(r);
    testing::ExpectDegreesPerHourExactly(j["overall"], 2.0);
    testing::ExpectDegreesPerHourExactly(j["records"][0], 2.0);
    EXPECT_EQ(j["overall"]["std_before_hz"], hz["overall"]["std_before_hz"]);
    const nlohmann::json& point = j["records"][0]["allan"][0];
    EXPECT_EQ(point["adev_before_deg_per_h"].get<double>(),
              point["adev_before_hz"].get<double>() / 2.0);
  }
  // A flag overrides the registry's.
  r = Evaluate({"--json", "--units", "deg_per_h", "--scale-factor", "3.7"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  testing::ExpectDegreesPerHourExactly(Json(r)["overall"], 3.7);

  // Tables.
  r = Evaluate({"--units", "both"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("std_before_hz"));
  EXPECT_THAT(r.out, HasSubstr("std_before_deg_h"));
  EXPECT_THAT(r.out, HasSubstr("deg/sqrt(h)"));
  EXPECT_THAT(r.out, HasSubstr("scale factor 2 Hz per deg/h (0.5 arcsec/pulse)"));
  r = Evaluate({"--units", "deg_per_h"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("std_before_deg_h"));
  EXPECT_THAT(r.out, Not(HasSubstr("std_before_hz")));
  r = Evaluate({});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("std_before_hz"));
  EXPECT_THAT(r.out, Not(HasSubstr("deg_h")));
}

TEST_F(UnitsCliTest, DegreesPerHourWithoutAScaleFactorAreRefused) {
  CliResult r = RunCli({"train", "--serial", "GYRO-U1", "--recipe", "linear", "--alias",
                        "production", "--json", files_[0], files_[1]},
                       env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* units : {"deg_per_h", "both"}) {
    for (bool json : {true, false}) {
      std::vector<std::string> flags = {"--units", units};
      if (json) flags.push_back("--json");
      r = Evaluate(flags);
      EXPECT_EQ(r.exit_code, 2) << units << r.err;  // kExitBadInput
      EXPECT_THAT(r.err, HasSubstr("needs the gyro's scale factor"));
      EXPECT_THAT(r.err, HasSubstr("gyrocomp gyros set-scale-factor"));
      EXPECT_EQ(r.out, "");  // nothing half-written
    }
  }
  // Hz needs none.
  r = Evaluate({"--json", "--units", "hz"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // Set, it works; cleared, it is refused again.
  r = RunCli({"gyros", "set-scale-factor", "GYRO-U1", "--hz-per-deg-per-h", "4"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = Evaluate({"--json", "--units", "deg_per_h"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  testing::ExpectDegreesPerHourExactly(Json(r)["overall"], 4.0);
  r = RunCli({"gyros", "set-scale-factor", "GYRO-U1", "--clear"}, env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = Evaluate({"--units", "deg_per_h"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("needs the gyro's scale factor"));
  // Train's --units: the version is stored, the score shown in Hz with a
  // warning rather than failing the call.
  r = RunCli({"train", "--serial", "GYRO-U1", "--recipe", "linear", "--units", "deg_per_h",
              "--json", files_[0]},
             env_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("showing Hz"));
  EXPECT_FALSE(Json(r)["training_score"].contains("std_before_deg_per_h"));
}

}  // namespace
}  // namespace gyrocomp
