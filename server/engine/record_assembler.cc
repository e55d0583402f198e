#include "server/engine/record_assembler.h"

#include <utility>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp {
namespace {

void Append(std::vector<double>& to, std::span<const double> from) {
  to.insert(to.end(), from.begin(), from.end());
}

}  // namespace

RecordAssembler::RecordAssembler(const StreamLimits& limits)
    : cursor_(limits, /*limit_total_samples=*/true) {}

absl::Status RecordAssembler::Add(const SampleBatchView& batch) {
  StreamCursor::Step step;
  if (absl::Status s = cursor_.Accept(batch, &step); !s.ok()) return s;
  if (step.starts_record) {
    Record r;
    r.name = batch.record_name.empty() ? absl::StrCat("record ", batch.record_index)
                                       : std::string(batch.record_name);
    records_.push_back(std::move(r));
  }
  Record& r = records_.back();
  // A record keeps an optional channel only when every batch carried it;
  // a channel that appears or disappears mid-record is a shape error.
  const bool first_batch = step.first_sample == 0;
  auto check_optional = [&](std::span<const double> col, const std::vector<double>& have,
                            const char* field) -> absl::Status {
    if (first_batch) return absl::OkStatus();
    if (col.empty() != have.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat(cursor_.RecordLabel(), ", sample ", step.first_sample, ": ", field,
                       col.empty() ? " stops" : " starts", " in the middle of the record"));
    }
    return absl::OkStatus();
  };
  if (absl::Status s = check_optional(batch.temperature_c, r.temperature_c, "temperature_c");
      !s.ok()) {
    return s;
  }
  if (absl::Status s = check_optional(batch.current_ma, r.current_ma, "current_ma"); !s.ok()) {
    return s;
  }
  Append(r.t_s, batch.t_s);
  Append(r.bias_hz, batch.bias_hz);
  Append(r.intensity_v, batch.intensity_v);
  Append(r.temperature_c, batch.temperature_c);
  Append(r.current_ma, batch.current_ma);
  return absl::OkStatus();
}

absl::StatusOr<std::vector<Record>> RecordAssembler::Finish(std::size_t min_samples_per_record) && {
  if (records_.empty()) {
    return absl::InvalidArgumentError("the stream carried no records (no sample batches)");
  }
  for (std::size_t k = 0; k < records_.size(); ++k) {
    if (records_[k].size() < min_samples_per_record) {
      return absl::InvalidArgumentError(absl::StrCat(
          "record ", k, " (\"", absl::CHexEscape(records_[k].name), "\"): ", records_[k].size(),
          " samples; at least ", min_samples_per_record, " needed"));
    }
  }
  return std::move(records_);
}

}  // namespace gyrocomp
