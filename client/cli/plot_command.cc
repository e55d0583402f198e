// gyrocomp plot: SVG (and PNG) figures for test reports, drawn by
// core/plot. See docs/CLI.md.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "client/cli/exit_codes.h"
#include "client/cli/noise_output.h"
#include "client/cli/offline_verbs.h"
#include "client/cli/units_flags.h"
#include "core/base/file_io.h"
#include "core/data/csv.h"
#include "core/live/evaluate.h"
#include "core/metrics/score.h"
#include "core/model/model_file.h"
#include "core/plot/report_figures.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {
namespace {

struct PlotArgs {
  std::vector<std::string> inputs;
  std::string model;
  std::string evaluate_json;
  std::string out_dir = ".";
  bool png = false;
  UnitsFlags units;
};

// A file name stem from a record name ("runs/a.csv#2" -> "a.csv_2").
std::string Stem(const std::string& name) {
  std::string base = std::filesystem::path(name).filename().string();
  std::string out;
  for (char c : base) {
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  }
  return out.empty() ? "record" : out;
}

// The CSV text with column `column` renamed to bias_hz (and bias_hz moved
// out of the way), so ParseCsv reads that column as the bias: the one CSV
// reader serves the extra columns of `compensate --out` / `apply --out`.
absl::StatusOr<std::string> WithColumnAsBias(const std::string& text, const std::string& column,
                                             const std::string& path) {
  const std::size_t eol = text.find('\n');
  const std::string header = text.substr(0, eol);
  std::vector<std::string> cells = absl::StrSplit(header, ',');
  bool found = false;
  for (std::string& cell : cells) {
    std::string name(absl::StripAsciiWhitespace(cell));
    if (!name.empty() && name.back() == '\r') name.pop_back();
    if (name == "bias_hz") cell = "raw_bias_hz.";
    if (name == column) {
      cell = "bias_hz";
      found = true;
    }
  }
  if (!found) {
    return absl::InvalidArgumentError(absl::StrCat(
        "file '", path, "' has no column '", column,
        "': give --model to compensate it, or a file written by compensate --out or apply --out"));
  }
  std::string out = absl::StrJoin(cells, ",");
  if (!header.empty() && header.back() == '\r') out += '\r';
  if (eol != std::string::npos) out += text.substr(eol);
  return out;
}

struct Figures {
  std::string stem;
  std::string name;
  std::vector<std::pair<std::string, std::string>> svgs = {};  // suffix, document
};

// The Allan figures of one record, with the fitted IEEE Std 952 lines of
// both curves: "allan" in Hz when Hz is chosen, "allan-deg_per_h" in deg/h
// when deg/h is (--units both writes both).
void AddAllanFigures(const std::string& name, const std::vector<AllanPoint>& before,
                     const std::vector<AllanPoint>& after, const NoiseCoefficients& fit_before,
                     const NoiseCoefficients& fit_after, const UnitsChoice& units, Figures* f) {
  AllanFigureOptions options{.fit_before = &fit_before, .fit_after = &fit_after};
  if (units.hz) {
    f->svgs.emplace_back(
        "allan", AllanFigureSvg("allan", "Allan deviation: " + name, before, after, options));
  }
  if (units.deg_per_h && units.scale) {
    options.scale = units.scale;
    f->svgs.emplace_back("allan-deg_per_h", AllanFigureSvg("allan", "Allan deviation: " + name,
                                                           before, after, options));
  }
}

Figures TraceFigures(const std::string& name, const RecordTrace& trace, const RecordScore& score,
                     const UnitsChoice& units) {
  Figures f{.stem = Stem(name), .name = name};
  f.svgs.emplace_back("bias", BiasFigureSvg("bias", "Bias: " + name, trace.t_s, trace.bias_hz,
                                            trace.compensated_bias_hz));
  f.svgs.emplace_back("drift", DriftFigureSvg("drift", "Predicted drift: " + name, trace.t_s,
                                              trace.bias_hz, trace.predicted_drift_hz));
  AddAllanFigures(name, score.adev_before, score.adev_after, score.noise_before, score.noise_after,
                  units, &f);
  return f;
}

absl::StatusOr<std::vector<Figures>> FromModel(const PlotArgs& a, const UnitsChoice& units) {
  absl::StatusOr<ModelFile> file = LoadModelFile(a.model);
  if (!file.ok()) return file.status();
  const Model& model = file->model;
  std::vector<Record> records;
  for (const std::string& path : a.inputs) {
    absl::StatusOr<std::vector<Record>> r = ReadCsvFile(path);
    if (!r.ok()) return r.status();
    for (Record& rec : *r) records.push_back(std::move(rec));
  }
  std::vector<RecordTrace> traces;
  absl::StatusOr<Evaluation> evaluation = EvaluateModel(model, records, {}, &traces);
  if (!evaluation.ok()) return evaluation.status();
  std::vector<Figures> out;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    out.push_back(
        TraceFigures(evaluation->records[i].name, traces[i], evaluation->records[i].score, units));
  }
  return out;
}

absl::StatusOr<std::vector<Figures>> FromCompensatedCsv(const PlotArgs& a,
                                                        const UnitsChoice& units) {
  std::vector<Figures> out;
  for (const std::string& path : a.inputs) {
    absl::StatusOr<std::string> text = ReadFile(path);
    if (!text.ok()) return text.status();
    absl::StatusOr<std::vector<Record>> raw = ParseCsv(*text, path);
    if (!raw.ok()) return raw.status();
    std::vector<std::vector<Record>> columns;
    for (const char* column : {"compensated_bias_hz", "predicted_drift_hz"}) {
      absl::StatusOr<std::string> renamed = WithColumnAsBias(*text, column, path);
      if (!renamed.ok()) return renamed.status();
      absl::StatusOr<std::vector<Record>> parsed = ParseCsv(*renamed, path);
      if (!parsed.ok()) return parsed.status();
      columns.push_back(*std::move(parsed));
    }
    for (std::size_t r = 0; r < raw->size(); ++r) {
      const Record& rec = (*raw)[r];
      RecordTrace trace{.t_s = rec.t_s,
                        .bias_hz = rec.bias_hz,
                        .compensated_bias_hz = columns[0][r].bias_hz,
                        .predicted_drift_hz = columns[1][r].bias_hz,
                        .drift_sigma_hz = {}};
      const RecordScore score = ScoreCompensation(
          trace.t_s, trace.bias_hz, trace.compensated_bias_hz, MedianSamplePeriod(rec));
      out.push_back(TraceFigures(rec.name, trace, score, units));
    }
  }
  return out;
}

std::vector<AllanPoint> AllanFromJson(const nlohmann::json& allan, const char* field) {
  std::vector<AllanPoint> points;
  for (const nlohmann::json& p : allan) {
    points.push_back(AllanPoint{.tau_s = p.at("tau_s").get<double>(),
                                .adev_hz = p.at(field).get<double>(),
                                .num_terms = p.value("num_terms", std::int64_t{0})});
  }
  return points;
}

// From `evaluate --json` output: its records' Allan curves and fitted
// terms; the scale factor it printed (with --units deg_per_h or both) unless
// a flag gives one.
absl::StatusOr<std::vector<Figures>> FromEvaluateJson(const PlotArgs& a) {
  absl::StatusOr<std::string> text = ReadFile(a.evaluate_json);
  if (!text.ok()) return text.status();
  std::vector<Figures> out;
  try {
    const nlohmann::json j = nlohmann::json::parse(*text);
    const double printed_scale =
        j.contains("overall") ? j["overall"].value("scale_factor_hz_per_deg_per_h", 0.0) : 0.0;
    absl::StatusOr<UnitsChoice> units = ResolveUnits(a.units, printed_scale);
    if (!units.ok()) return units.status();
    std::vector<nlohmann::json> entries(j.at("records").begin(), j.at("records").end());
    if (j.contains("overall")) {
      nlohmann::json overall = j["overall"];
      overall["name"] = "overall";
      entries.push_back(overall);
    }
    for (const nlohmann::json& rec : entries) {
      const std::string name = rec.value("name", std::string("record"));
      Figures f{.stem = Stem(name), .name = name};
      const NoiseCoefficients before =
          NoiseCoefficientsFromJson(rec.value("noise_before", nlohmann::json()));
      const NoiseCoefficients after =
          NoiseCoefficientsFromJson(rec.value("noise_after", nlohmann::json()));
      AddAllanFigures(name, AllanFromJson(rec.at("allan"), "adev_before_hz"),
                      AllanFromJson(rec.at("allan"), "adev_after_hz"), before, after, *units, &f);
      out.push_back(std::move(f));
    }
  } catch (const nlohmann::json::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(
        "file '", a.evaluate_json, "' is not the output of evaluate --json: ", e.what()));
  }
  return out;
}

bool HaveRasteriser() { return std::system("command -v rsvg-convert >/dev/null 2>&1") == 0; }

int RunPlot(const PlotArgs& a) {
  if (a.evaluate_json.empty() == a.inputs.empty()) {
    return Fail(absl::InvalidArgumentError(
        "give CSV records (with --model, or compensated CSVs) or --evaluate-json, not both"));
  }
  if (a.png && !HaveRasteriser()) {
    return Fail(absl::FailedPreconditionError(
        "--png needs rsvg-convert (Debian package librsvg2-bin); the SVGs need nothing"));
  }
  absl::StatusOr<std::vector<Figures>> figures;
  if (!a.evaluate_json.empty()) {
    figures = FromEvaluateJson(a);
  } else {
    // A model file or a compensated CSV carries no scale factor: only the
    // flags can give one.
    absl::StatusOr<UnitsChoice> units = ResolveUnits(a.units, 0.0);
    if (!units.ok()) return Fail(units.status());
    figures = !a.model.empty() ? FromModel(a, *units) : FromCompensatedCsv(a, *units);
  }
  if (!figures.ok()) return Fail(figures.status());
  std::error_code error;
  std::filesystem::create_directories(a.out_dir, error);
  for (const Figures& f : *figures) {
    for (const auto& [suffix, svg] : f.svgs) {
      const std::string path =
          (std::filesystem::path(a.out_dir) / (f.stem + "-" + suffix + ".svg")).string();
      if (absl::Status s = WriteFileAtomically(path, svg); !s.ok()) return Fail(s);
      std::cout << path << '\n';
      if (!a.png) continue;
      const std::string png = path.substr(0, path.size() - 4) + ".png";
      const std::string command =
          "rsvg-convert --zoom=2 --format=png --output='" + png + "' '" + path + "'";
      if (path.find('\'') != std::string::npos || std::system(command.c_str()) != 0) {
        return Fail(absl::InternalError("rsvg-convert could not write " + png));
      }
      std::cout << png << '\n';
    }
  }
  return kExitOk;
}

}  // namespace

void AddPlotCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "SVG figures: raw vs compensated bias, predicted drift, Allan deviation before and after");
  cmd->add_option("inputs", args->inputs,
                  "CSV records (with --model), or CSVs written by compensate --out / apply --out");
  cmd->add_option("--model", args->model, "model file: compensate the records with it first");
  cmd->add_option("--evaluate-json", args->evaluate_json,
                  "output of `gyrocomp evaluate --json`: Allan figures per record and overall");
  cmd->add_option("--out-dir", args->out_dir, "folder for the figures (default: .)");
  cmd->add_flag("--png", args->png, "also write PNGs (needs rsvg-convert)");
  AddUnitsFlags(cmd, &args->units);
  cmd->callback([args, exit_code] { *exit_code = RunPlot(*args); });
}

}  // namespace gyrocomp::cli
