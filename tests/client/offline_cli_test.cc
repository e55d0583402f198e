// The offline verbs of the real `gyrocomp` binary: simulate, fit, apply,
// score, sweep; their JSON keys, error messages and exit codes.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"

namespace gyrocomp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct CliRun {
  int exit_code;
  std::string out;  // stdout and stderr
};

class OfflineCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* build = std::getenv("GYROCOMP_BUILD_DIR");
    ASSERT_NE(build, nullptr);
    cli_ = fs::path(build) / "client" / "gyrocomp";
    dir_ = fs::temp_directory_path() /
           ("gyrocomp_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun Gyro(const std::string& args, bool with_stderr = true) {
    const std::string cmd = "cd '" + dir_.string() + "' && '" + cli_.string() + "' " + args +
                            (with_stderr ? " 2>&1" : " 2>/dev/null");
    FILE* pipe = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf;
    while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
  }

  void Simulate(const std::string& scenario, int seed, const std::string& out) {
    const CliRun r = Gyro("simulate --serial CLI-1 --scenario " + scenario + " --seed " +
                          std::to_string(seed) + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.out;
  }

  fs::path cli_;
  fs::path dir_;
};

TEST_F(OfflineCliTest, SimulateFitApplyScoreRoundTrip) {
  Simulate("current", 1, "train.csv");
  Simulate("current", 1001, "test.csv");
  CliRun fit =
      Gyro("fit --serial CLI-1 --recipe lm --set restarts=2 --out m.gcm train.csv --json", false);
  ASSERT_EQ(fit.exit_code, 0) << fit.out;
  const auto report = nlohmann::json::parse(fit.out);
  EXPECT_EQ(report["recipe"], "lm");
  EXPECT_EQ(report["layer_sizes"], nlohmann::json({3, 5, 1}));
  EXPECT_EQ(report["data_fingerprint"].get<std::string>().size(), 64u);

  CliRun apply = Gyro("apply --model m.gcm test.csv --out out.csv");
  ASSERT_EQ(apply.exit_code, 0) << apply.out;
  std::ifstream csv(dir_ / "out.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_THAT(header, HasSubstr("compensated_bias_hz,predicted_drift_hz"));

  CliRun score = Gyro("score --model m.gcm test.csv --json", false);
  ASSERT_EQ(score.exit_code, 0) << score.out;
  const auto j = nlohmann::json::parse(score.out);
  ASSERT_EQ(j["records"].size(), 1u);
  EXPECT_EQ(j["records"][0]["name"], "test.csv");
  for (const char* key :
       {"std_before_hz", "std_after_hz", "ratio", "step_rmse_hz", "stability_10s_before_hz",
        "stability_10s_after_hz", "stability_100s_before_hz", "stability_100s_after_hz",
        "adev_before", "adev_after"}) {
    EXPECT_TRUE(j["overall"].contains(key)) << key;
    EXPECT_TRUE(j["records"][0].contains(key)) << key;
  }
  // Compensation with a trained model must beat doing nothing on this bench.
  EXPECT_LT(j["overall"]["ratio"].get<double>(), 1.0);
  EXPECT_EQ(j["overall"]["adev_before"][0]["tau_s"], 1.0);

  CliRun table = Gyro("score --model m.gcm test.csv");
  EXPECT_EQ(table.exit_code, 0);
  EXPECT_THAT(table.out, HasSubstr("overall"));
  EXPECT_THAT(table.out, HasSubstr("Allan"));
}

TEST_F(OfflineCliTest, FitIsDeterministic) {
  Simulate("modehop", 3, "train.csv");
  ASSERT_EQ(Gyro("fit --serial CLI-1 --recipe lm --set restarts=2 --out a.gcm train.csv").exit_code,
            0);
  ASSERT_EQ(Gyro("fit --serial CLI-1 --recipe lm --set restarts=2 --out b.gcm train.csv").exit_code,
            0);
  std::ifstream a(dir_ / "a.gcm", std::ios::binary), b(dir_ / "b.gcm", std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(a)), {});
  const std::string sb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_FALSE(sa.empty());
  EXPECT_EQ(sa, sb);
}

TEST_F(OfflineCliTest, BadCsvNamesFileLineAndColumnWithExitCode2) {
  std::ofstream(dir_ / "bad.csv") << "t_s,bias_hz,intensity_v\n0,1,2\n1,abc,2\n2,1,2\n";
  const CliRun r = Gyro("fit --serial CLI-1 --out m.gcm bad.csv");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("bad.csv"));
  EXPECT_THAT(r.out, HasSubstr("line 3"));
  EXPECT_THAT(r.out, HasSubstr("bias_hz"));
}

TEST_F(OfflineCliTest, MissingFilesAndUnknownRecipesAreNotFound) {
  EXPECT_EQ(Gyro("fit --serial CLI-1 --out m.gcm nothere.csv").exit_code, 3);
  Simulate("startup", 1, "train.csv");
  const CliRun r = Gyro("fit --serial CLI-1 --recipe nosuch --out m.gcm train.csv");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_THAT(r.out, HasSubstr("unknown recipe 'nosuch'"));
  EXPECT_EQ(Gyro("score --model nothere.gcm train.csv").exit_code, 3);
}

TEST_F(OfflineCliTest, CorruptModelFileIsBadInput) {
  Simulate("startup", 1, "train.csv");
  std::ofstream(dir_ / "junk.gcm") << "GYROMDL\0 this is not a model";
  const CliRun r = Gyro("score --model junk.gcm train.csv");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("junk.gcm"));
}

TEST_F(OfflineCliTest, BadRecipeOptionAndUsageErrors) {
  Simulate("startup", 1, "train.csv");
  const CliRun r = Gyro("fit --serial CLI-1 --set restarts=0 --out m.gcm train.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("restarts"));
  EXPECT_EQ(Gyro("fit --out m.gcm train.csv").exit_code, 1);  // --serial missing
  EXPECT_EQ(Gyro("simulate --serial X --scenario nope --out x.csv").exit_code, 2);
}

// The structure of an SVG written by `gyrocomp plot`, read with Python's
// XML parser (which also proves it is well-formed XML): chart key, series
// keys with their point counts, axis scales and the text of the labels.
nlohmann::json SvgStructure(const fs::path& svg) {
  const std::string script =
      "import json,sys,xml.etree.ElementTree as E\n"
      "n='{http://www.w3.org/2000/svg}'\n"
      "r=E.parse(sys.argv[1]).getroot()\n"
      "print(json.dumps({'root':r.tag,'chart':r.get('data-chart'),"
      "'series':{g.get('data-series'):int(g.get('data-points')) for g in r.iter(n+'g') "
      "if g.get('data-series')},"
      "'axes':{g.get('data-axis'):g.get('data-scale') for g in r.iter(n+'g') if "
      "g.get('data-axis')},"
      "'labels':[t.text for t in r.iter(n+'text') if t.get('class')=='label']}))\n";
  const std::string cmd =
      "/usr/bin/python3 -c \"$(cat <<'PY'\n" + script + "PY\n)\" '" + svg.string() + "'";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  if (pclose(pipe) != 0) return nullptr;
  return nlohmann::json::parse(out);
}

TEST_F(OfflineCliTest, PlotWritesBiasDriftAndAllanFigures) {
  Simulate("current", 1, "train.csv");
  Simulate("current", 1001, "test.csv");
  ASSERT_EQ(Gyro("fit --serial CLI-1 --recipe lm --set restarts=1 --out m.gcm train.csv").exit_code,
            0);
  const CliRun plot = Gyro("plot --model m.gcm test.csv --out-dir figs", false);
  ASSERT_EQ(plot.exit_code, 0) << plot.out;
  EXPECT_THAT(plot.out, HasSubstr("figs/test.csv-bias.svg"));

  const nlohmann::json bias = SvgStructure(dir_ / "figs" / "test.csv-bias.svg");
  ASSERT_FALSE(bias.is_null());
  EXPECT_EQ(bias["root"], "{http://www.w3.org/2000/svg}svg");
  EXPECT_EQ(bias["chart"], "bias");
  ASSERT_TRUE(bias["series"].contains("raw"));
  ASSERT_TRUE(bias["series"].contains("compensated"));
  EXPECT_GT(bias["series"]["raw"].get<int>(), 100);
  EXPECT_EQ(bias["series"]["raw"], bias["series"]["compensated"]);
  EXPECT_EQ(bias["axes"], nlohmann::json({{"x", "linear"}, {"y", "linear"}}));
  EXPECT_EQ(bias["labels"], nlohmann::json({"time t (s)", "bias (Hz)"}));

  const nlohmann::json drift = SvgStructure(dir_ / "figs" / "test.csv-drift.svg");
  EXPECT_TRUE(drift["series"].contains("drift"));
  EXPECT_TRUE(drift["series"].contains("raw-offset"));

  const nlohmann::json allan = SvgStructure(dir_ / "figs" / "test.csv-allan.svg");
  EXPECT_EQ(allan["axes"], nlohmann::json({{"x", "log"}, {"y", "log"}}));
  EXPECT_EQ(allan["labels"], nlohmann::json({"averaging time tau (s)", "Allan deviation (Hz)"}));
  EXPECT_GT(allan["series"]["before"].get<int>(), 3);
  EXPECT_EQ(allan["series"]["before"], allan["series"]["after"]);

  // The same figures from an `apply --out` file, without the model.
  ASSERT_EQ(Gyro("apply --model m.gcm test.csv --out out.csv").exit_code, 0);
  const CliRun again = Gyro("plot out.csv --out-dir figs2", false);
  ASSERT_EQ(again.exit_code, 0) << again.out;
  const nlohmann::json bias2 = SvgStructure(dir_ / "figs2" / "out.csv-bias.svg");
  EXPECT_EQ(bias2["series"], bias["series"]);

  // A CSV without the compensated columns and no model is bad input.
  const CliRun bad = Gyro("plot test.csv");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.out, HasSubstr("compensated_bias_hz"));
}

TEST_F(OfflineCliTest, PlotReadsEvaluateJson) {
  std::ofstream(dir_ / "eval.json") << R"({"serial":"S","version":1,
    "records":[{"name":"r1.csv","allan":[{"tau_s":1,"adev_before_hz":0.1,"adev_after_hz":0.01},
                                        {"tau_s":2,"adev_before_hz":0.08,"adev_after_hz":0.009}]}],
    "overall":{"name":"overall","allan":[{"tau_s":1,"adev_before_hz":0.1,"adev_after_hz":0.01}]}})";
  const CliRun plot = Gyro("plot --evaluate-json eval.json --out-dir f", false);
  ASSERT_EQ(plot.exit_code, 0) << plot.out;
  const nlohmann::json r1 = SvgStructure(dir_ / "f" / "r1.csv-allan.svg");
  EXPECT_EQ(r1["series"], nlohmann::json({{"after", 2}, {"before", 2}}));
  EXPECT_FALSE(SvgStructure(dir_ / "f" / "overall-allan.svg").is_null());
  std::ofstream(dir_ / "bad.json") << "{\"records\": 3}";
  EXPECT_EQ(Gyro("plot --evaluate-json bad.json").exit_code, 2);
}

}  // namespace
}  // namespace gyrocomp
