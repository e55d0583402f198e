#include "server/engine/alarm_evidence.h"

#include <cstddef>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "core/data/format_double.h"

namespace gyrocomp {
namespace {

// Every field, in DriftEvidence's order.
struct Field {
  const char* key;
  double DriftEvidence::*number;  // null for blocks
};
constexpr Field kFields[] = {
    {"window_start_t_s", &DriftEvidence::window_start_t_s},
    {"window_end_t_s", &DriftEvidence::window_end_t_s},
    {"blocks", nullptr},
    {"gain", &DriftEvidence::gain},
    {"gain_se", &DriftEvidence::gain_se},
    {"z", &DriftEvidence::z},
    {"tolerance", &DriftEvidence::tolerance},
    {"threshold", &DriftEvidence::threshold},
    {"excitation_hz", &DriftEvidence::excitation_hz},
    {"residual_sigma_hz", &DriftEvidence::residual_sigma_hz},
};

}  // namespace

std::string EncodeEvidence(const DriftEvidence& evidence) {
  std::string out;
  for (const Field& f : kFields) {
    if (!out.empty()) out += ' ';
    absl::StrAppend(&out, f.key, "=");
    if (f.number == nullptr) {
      absl::StrAppend(&out, evidence.blocks);
    } else {
      AppendDouble(evidence.*f.number, &out);
    }
  }
  return out;
}

absl::StatusOr<DriftEvidence> DecodeEvidence(const std::string& text) {
  DriftEvidence e;
  for (absl::string_view pair : absl::StrSplit(text, ' ', absl::SkipEmpty())) {
    const std::pair<absl::string_view, absl::string_view> kv = absl::StrSplit(pair, '=');
    double value = 0.0;
    if (kv.first.empty() || !absl::SimpleAtod(kv.second, &value)) {
      return absl::DataLossError(absl::StrCat("alarm evidence \"", pair, "\" is not key=number"));
    }
    for (const Field& f : kFields) {
      if (kv.first != f.key) continue;
      if (f.number == nullptr) {
        e.blocks = static_cast<int>(value);
      } else {
        e.*f.number = value;
      }
    }
  }
  return e;
}

}  // namespace gyrocomp
