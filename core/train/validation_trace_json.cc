#include "core/train/validation_trace_json.h"

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "core/base/status_macros.h"

namespace gyrocomp {
namespace {

using nlohmann::json;

// The series of a trace, by their JSON names.
struct SeriesField {
  const char* key;
  std::vector<double> ValidationTrace::*member;
};
constexpr SeriesField kPointSeries[] = {
    {"t_s", &ValidationTrace::t_s},
    {"bias_hz", &ValidationTrace::bias_hz},
    {"compensated_bias_hz", &ValidationTrace::compensated_bias_hz},
    {"predicted_drift_hz", &ValidationTrace::predicted_drift_hz}};
constexpr SeriesField kAllanSeries[] = {{"tau_s", &ValidationTrace::tau_s},
                                        {"adev_before_hz", &ValidationTrace::adev_before_hz},
                                        {"adev_after_hz", &ValidationTrace::adev_after_hz}};

absl::Status Bad(std::size_t k, const std::string& key, const std::string& what) {
  return absl::InvalidArgumentError(
      absl::StrCat("validation_traces[", k, "]", key.empty() ? "" : ".", key, ": ", what));
}

// Reads every series of `fields` into `trace`; they must share one length.
template <std::size_t N>
absl::Status ReadSeries(const json& in, std::size_t k, const SeriesField (&fields)[N],
                        ValidationTrace& trace) {
  for (const SeriesField& f : fields) {
    if (!in.contains(f.key) || !in[f.key].is_array()) return Bad(k, f.key, "not an array");
    std::vector<double>& out = trace.*f.member;
    for (const json& v : in[f.key]) {
      if (!v.is_number() || !std::isfinite(v.get<double>())) {
        return Bad(k, f.key, absl::StrCat("entry ", out.size(), " is not a finite number"));
      }
      out.push_back(v.get<double>());
    }
    if (out.size() != (trace.*fields[0].member).size()) {
      return Bad(k, f.key,
                 absl::StrCat(out.size(), " entries, but ", fields[0].key, " has ",
                              (trace.*fields[0].member).size()));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<ValidationTrace> TraceFromJson(const json& in, std::size_t k) {
  if (!in.is_object()) return Bad(k, "", "not an object");
  ValidationTrace t;
  if (!in.contains("name") || !in["name"].is_string()) return Bad(k, "name", "not a string");
  t.name = in["name"].get<std::string>();
  for (const char* key : {"index", "num_samples", "samples_per_point"}) {
    if (!in.contains(key) || !in[key].is_number_integer()) return Bad(k, key, "not an integer");
  }
  t.index = in["index"].get<int>();
  t.num_samples = in["num_samples"].get<std::int64_t>();
  t.samples_per_point = in["samples_per_point"].get<int>();
  GYRO_RETURN_IF_ERROR(ReadSeries(in, k, kPointSeries, t));
  GYRO_RETURN_IF_ERROR(ReadSeries(in, k, kAllanSeries, t));
  return t;
}

}  // namespace

json ValidationTracesToJson(const std::vector<ValidationTrace>& traces) {
  json out = json::array();
  for (const ValidationTrace& t : traces) {
    json row = {{"name", t.name},
                {"index", t.index},
                {"num_samples", t.num_samples},
                {"samples_per_point", t.samples_per_point}};
    for (const SeriesField& f : kPointSeries) row[f.key] = t.*f.member;
    for (const SeriesField& f : kAllanSeries) row[f.key] = t.*f.member;
    out.push_back(std::move(row));
  }
  return out;
}

absl::StatusOr<std::vector<ValidationTrace>> ValidationTracesFromJson(const json& j) {
  if (!j.is_array()) return absl::InvalidArgumentError("validation_traces: not an array");
  std::vector<ValidationTrace> out;
  for (std::size_t k = 0; k < j.size(); ++k) {
    GYRO_ASSIGN_OR_RETURN(ValidationTrace t, TraceFromJson(j[k], k));
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace gyrocomp
