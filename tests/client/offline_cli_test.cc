// The offline verbs of the real `gyrocomp` binary: simulate, fit, apply,
// score, sweep; their JSON keys, error messages and exit codes.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/model/model_file.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/client/units_json_checks.h"

namespace gyrocomp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

struct CliRun {
  int exit_code;
  std::string out;  // stdout and stderr
};

// The first line of `text` that starts with `first_word`.
std::string Line(const std::string& text, const std::string& first_word) {
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t eol = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, eol - at);
    if (line.compare(0, first_word.size(), first_word) == 0) return line;
    at = eol + 1;
  }
  return "";
}

// Whitespace-separated words.
std::vector<std::string> Words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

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

// --units on `score`: Hz by default, deg/h only with a scale factor (the
// flags', exactly 1 / arcsec_per_pulse), every deg/h figure the Hz one
// divided by it in the same double operations as core/metrics/units.h.
TEST_F(OfflineCliTest, ScoreUnitsConvertExactlyAndRefuseDegreesWithoutAScaleFactor) {
  Simulate("current", 1, "train.csv");
  Simulate("current", 1001, "test.csv");
  ASSERT_EQ(Gyro("fit --serial CLI-1 --recipe lm --set restarts=1 --out m.gcm train.csv").exit_code,
            0);
  const auto json = [&](const std::string& flags) {
    const CliRun r = Gyro("score --model m.gcm test.csv --json " + flags, false);
    EXPECT_EQ(r.exit_code, 0) << flags << ": " << r.out;
    return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
  };
  const nlohmann::json hz = json("");
  ASSERT_FALSE(hz.is_null());
  EXPECT_EQ(json("--units hz"), hz);
  EXPECT_FALSE(hz["overall"].contains("std_before_deg_per_h"));
  EXPECT_FALSE(hz["overall"].contains("scale_factor_hz_per_deg_per_h"));
  EXPECT_FALSE(hz["overall"]["noise_before"]["angle_random_walk"].contains("value_deg_per_sqrt_h"));

  // deg/h without a scale factor: refused, exit 2, saying how to give one.
  for (const char* units : {"deg_per_h", "both"}) {
    const CliRun r = Gyro(std::string("score --model m.gcm test.csv --json --units ") + units);
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_THAT(r.out, HasSubstr("needs the gyro's scale factor"));
    EXPECT_THAT(r.out, HasSubstr("--scale-factor"));
    EXPECT_THAT(r.out, Not(HasSubstr("std_before")));  // nothing half-written
  }
  // Both forms at once, or a non-positive one: refused too.
  EXPECT_EQ(
      Gyro("score --model m.gcm test.csv --units both --scale-factor 2 --arcsec-per-pulse 0.5")
          .exit_code,
      2);
  EXPECT_EQ(Gyro("score --model m.gcm test.csv --units both --scale-factor -3").exit_code, 2);

  for (const auto& [flag, s] : std::vector<std::pair<std::string, double>>{
           {"--arcsec-per-pulse 0.5", 2.0}, {"--scale-factor 3.7", 3.7}}) {
    for (const char* units : {"deg_per_h", "both"}) {
      const nlohmann::json deg = json(std::string("--units ") + units + " " + flag);
      ASSERT_FALSE(deg.is_null());
      for (const nlohmann::json* part : {&deg["overall"], &deg["records"][0]}) {
        const nlohmann::json& d = *part;
        const nlohmann::json& h = part == &deg["overall"] ? hz["overall"] : hz["records"][0];
        testing::ExpectDegreesPerHourExactly(d, s);
        // The Hz keys stay, unchanged.
        EXPECT_EQ(d["std_before_hz"], h["std_before_hz"]);
        EXPECT_EQ(d["noise_after"]["angle_random_walk"]["value_hz_sqrt_s"],
                  h["noise_after"]["angle_random_walk"]["value_hz_sqrt_s"]);
        EXPECT_TRUE(d["stability_10s_before_deg_per_h"].is_number()) << flag;
        const nlohmann::json& point = d["adev_before"][0];
        EXPECT_EQ(point["adev_deg_per_h"].get<double>(), point["adev_hz"].get<double>() / s);
      }
    }
  }

  // Tables: Hz columns, deg/h columns, or both; the noise table's units.
  const CliRun table_hz = Gyro("score --model m.gcm test.csv --units hz");
  ASSERT_EQ(table_hz.exit_code, 0) << table_hz.out;
  EXPECT_THAT(table_hz.out, HasSubstr("std_before_hz"));
  EXPECT_THAT(table_hz.out, Not(HasSubstr("deg_h")));
  EXPECT_THAT(table_hz.out, Not(HasSubstr("deg/h")));
  const CliRun table_deg =
      Gyro("score --model m.gcm test.csv --units deg_per_h --scale-factor 3.7");
  ASSERT_EQ(table_deg.exit_code, 0) << table_deg.out;
  EXPECT_THAT(table_deg.out, HasSubstr("std_before_deg_h"));
  EXPECT_THAT(table_deg.out, Not(HasSubstr("std_before_hz")));
  EXPECT_THAT(table_deg.out, HasSubstr("deg/sqrt(h)"));
  EXPECT_THAT(table_deg.out, HasSubstr("scale factor 3.7 Hz per deg/h"));
  const CliRun table_both =
      Gyro("score --model m.gcm test.csv --units both --arcsec-per-pulse 0.5");
  ASSERT_EQ(table_both.exit_code, 0) << table_both.out;
  EXPECT_THAT(table_both.out, HasSubstr("std_before_hz"));
  EXPECT_THAT(table_both.out, HasSubstr("std_before_deg_h"));
  EXPECT_THAT(table_both.out, HasSubstr("Hz*sqrt(s)"));
  EXPECT_THAT(table_both.out, HasSubstr("deg/sqrt(h)"));
  EXPECT_THAT(table_both.out, HasSubstr("(0.5 arcsec/pulse)"));
  // The overall row's std_before in deg/h is the Hz one / 2, to the table's
  // 4 significant digits.
  const std::vector<std::string> header = Words(Line(table_both.out, "record"));
  const std::vector<std::string> overall = Words(Line(table_both.out, "overall"));
  const auto cell = [&](const std::string& column) {
    for (std::size_t c = 0; c < header.size() && c < overall.size(); ++c) {
      if (header[c] == column) return std::stod(overall[c]);
    }
    ADD_FAILURE() << "no column " << column;
    return 0.0;
  };
  const double std_hz = hz["overall"]["std_before_hz"].get<double>();
  EXPECT_NEAR(cell("std_before_hz"), std_hz, 1e-3 * std_hz);
  EXPECT_NEAR(cell("std_before_deg_h"), std_hz / 2.0, 1e-3 * std_hz / 2.0);
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The files differ only in their created_at: the models are bit-identical.
TEST_F(OfflineCliTest, FitIsDeterministic) {
  Simulate("modehop", 3, "train.csv");
  ASSERT_EQ(Gyro("fit --serial CLI-1 --recipe lm --set restarts=2 --out a.gcm train.csv").exit_code,
            0);
  ASSERT_EQ(Gyro("fit --serial CLI-1 --recipe lm --set restarts=2 --out b.gcm train.csv").exit_code,
            0);
  absl::StatusOr<ModelFile> a = DecodeModelFile(ReadBytes(dir_ / "a.gcm"));
  absl::StatusOr<ModelFile> b = DecodeModelFile(ReadBytes(dir_ / "b.gcm"));
  ASSERT_TRUE(a.ok() && b.ok()) << a.status() << b.status();
  EXPECT_FALSE(a->file.model_bytes.empty());
  EXPECT_EQ(a->file.model_bytes, b->file.model_bytes);
  EXPECT_EQ(a->file.report_json, b->file.report_json);
}

// `fit` writes the one portable model file (serial, recipe, report,
// fingerprint), and a bare model file of an older `fit` still applies,
// with the same output.
TEST_F(OfflineCliTest, FitWritesThePortableFileAndOldModelFilesStillApply) {
  Simulate("startup", 1, "train.csv");
  Simulate("startup", 1001, "test.csv");
  const CliRun fit =
      Gyro("fit --serial CLI-1 --recipe lm --set restarts=1 --out m.gyroexp train.csv --json");
  ASSERT_EQ(fit.exit_code, 0) << fit.out;
  const std::string bytes = ReadBytes(dir_ / "m.gyroexp");
  ASSERT_EQ(bytes.substr(0, 8), std::string("GYROEXP\0", 8));
  absl::StatusOr<ModelFile> file = DecodeModelFile(bytes);
  ASSERT_TRUE(file.ok()) << file.status();
  EXPECT_EQ(file->file.serial, "CLI-1");
  EXPECT_EQ(file->file.recipe, "lm");
  EXPECT_EQ(file->file.version, 0);
  const nlohmann::json report = nlohmann::json::parse(file->file.report_json);
  EXPECT_EQ(report["recipe"], "lm");
  EXPECT_EQ(file->file.data_fingerprint, report["data_fingerprint"]);

  std::ofstream(dir_ / "old.gcm", std::ios::binary) << file->file.model_bytes;
  ASSERT_EQ(Gyro("apply --model m.gyroexp test.csv --out new.csv").exit_code, 0);
  ASSERT_EQ(Gyro("apply --model old.gcm test.csv --out old.csv").exit_code, 0);
  EXPECT_EQ(ReadBytes(dir_ / "new.csv"), ReadBytes(dir_ / "old.csv"));
  EXPECT_FALSE(ReadBytes(dir_ / "new.csv").empty());

  const CliRun bad = Gyro("apply --model train.csv test.csv --out x.csv");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.out, HasSubstr("train.csv"));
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
  EXPECT_EQ(Gyro("simulate --serial X --scenario startup --profile medium --out x.csv").exit_code,
            2);
}

// --profile easy is the default simulator byte for byte; hard is another
// bench, and its records (gaps, stuck monitor) go through fit and apply.
TEST_F(OfflineCliTest, SimulateProfiles) {
  const auto read = [&](const std::string& name) {
    std::ifstream in(dir_ / name);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  ASSERT_EQ(Gyro("simulate --serial CLI-2 --scenario modehop --seed 3 --out a.csv").exit_code, 0);
  ASSERT_EQ(Gyro("simulate --serial CLI-2 --scenario modehop --seed 3 --profile easy --out b.csv")
                .exit_code,
            0);
  ASSERT_EQ(Gyro("simulate --serial CLI-2 --scenario modehop --seed 3 --profile hard --out c.csv")
                .exit_code,
            0);
  EXPECT_EQ(read("a.csv"), read("b.csv"));
  EXPECT_NE(read("a.csv"), read("c.csv"));
  ASSERT_EQ(Gyro("simulate --serial CLI-2 --scenario current --seed 4 --profile hard --out d.csv")
                .exit_code,
            0);
  const CliRun fit = Gyro("fit --serial CLI-2 --recipe linear --out m.gcm c.csv d.csv");
  ASSERT_EQ(fit.exit_code, 0) << fit.out;
  const CliRun apply = Gyro("apply --model m.gcm c.csv --out out.csv");
  EXPECT_EQ(apply.exit_code, 0) << apply.out;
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
  // The fitted IEEE Std 952 lines: the score's identified terms, two points
  // each (score --json gives the same fits).
  const nlohmann::json scored =
      nlohmann::json::parse(Gyro("score --model m.gcm test.csv --json", false).out);
  nlohmann::json fitted = nlohmann::json::object();
  for (const char* side : {"before", "after"}) {
    for (const auto& [term, letter] :
         std::vector<std::pair<std::string, std::string>>{{"angle_random_walk", "N"},
                                                          {"bias_instability", "B"},
                                                          {"rate_random_walk", "K"},
                                                          {"rate_ramp", "R"}}) {
      if (scored["records"][0][std::string("noise_") + side][term]["identified"].get<bool>()) {
        fitted[std::string("fit-") + side + "-" + letter] = 2;
      }
    }
  }
  ASSERT_FALSE(fitted.empty());
  nlohmann::json expected_series = fitted;
  expected_series["before"] = allan["series"]["before"];
  expected_series["after"] = allan["series"]["after"];
  EXPECT_EQ(allan["series"], expected_series);
  EXPECT_FALSE(fs::exists(dir_ / "figs" / "test.csv-allan-deg_per_h.svg"));

  // In deg/h: with a scale factor only, as its own file.
  const CliRun refused = Gyro("plot --model m.gcm test.csv --out-dir figs3 --units deg_per_h");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.out, HasSubstr("needs the gyro's scale factor"));
  EXPECT_FALSE(fs::exists(dir_ / "figs3"));
  const CliRun deg =
      Gyro("plot --model m.gcm test.csv --out-dir figs3 --units deg_per_h --arcsec-per-pulse 0.5",
           false);
  ASSERT_EQ(deg.exit_code, 0) << deg.out;
  EXPECT_FALSE(fs::exists(dir_ / "figs3" / "test.csv-allan.svg"));
  const nlohmann::json allan_deg = SvgStructure(dir_ / "figs3" / "test.csv-allan-deg_per_h.svg");
  EXPECT_EQ(allan_deg["labels"],
            nlohmann::json({"averaging time tau (s)", "Allan deviation (\u00b0/h)"}));
  EXPECT_EQ(allan_deg["series"], allan["series"]);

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
  EXPECT_EQ(Gyro("plot --evaluate-json eval.json --out-dir g --units both").exit_code, 2);

  // With the fits and the scale factor `evaluate --units both --json` prints.
  std::ofstream(dir_ / "fits.json") << R"({"serial":"S","version":1,"records":[],
    "overall":{"name":"overall","scale_factor_hz_per_deg_per_h":2,
      "allan":[{"tau_s":1,"adev_before_hz":0.1,"adev_after_hz":0.01},
               {"tau_s":4,"adev_before_hz":0.05,"adev_after_hz":0.005}],
      "noise_before":{"angle_random_walk":{"identified":true,"value_hz_sqrt_s":0.1,
        "relative_uncertainty":0.1,"tau_min_s":1,"tau_max_s":4,"num_points":3},
        "rate_ramp":{"identified":false,"value_hz_per_s":0.2}},
      "noise_after":{"bias_instability":{"identified":true,"value_hz":0.01,
        "relative_uncertainty":0.2,"tau_min_s":2,"tau_max_s":4,"num_points":2}}}})";
  const CliRun both = Gyro("plot --evaluate-json fits.json --out-dir h --units both", false);
  ASSERT_EQ(both.exit_code, 0) << both.out;
  const nlohmann::json lines =
      nlohmann::json({{"after", 2}, {"before", 2}, {"fit-after-B", 2}, {"fit-before-N", 2}});
  EXPECT_EQ(SvgStructure(dir_ / "h" / "overall-allan.svg")["series"], lines);
  const nlohmann::json deg = SvgStructure(dir_ / "h" / "overall-allan-deg_per_h.svg");
  EXPECT_EQ(deg["series"], lines);
  EXPECT_EQ(deg["labels"][1], "Allan deviation (\u00b0/h)");
  // N = 0.1 Hz·√s at S = 2 Hz per deg/h: 0.1 / (60 · 2) deg/√h in the legend.
  std::ifstream svg(dir_ / "h" / "overall-allan-deg_per_h.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_THAT(text, HasSubstr(">N before: 0.000833 \u00b0/\u221ah</text>"));
  EXPECT_THAT(text, HasSubstr(">B after: 0.005 \u00b0/h</text>"));
  std::ofstream(dir_ / "bad.json") << "{\"records\": 3}";
  EXPECT_EQ(Gyro("plot --evaluate-json bad.json").exit_code, 2);
}

}  // namespace
}  // namespace gyrocomp
