#include "client/cli/remote_csv_output.h"

#include <string>

#include "core/data/format_double.h"

namespace gyrocomp::cli {

CompensatedCsvWriter::CompensatedCsvWriter(std::ostream* out, Columns columns)
    : out_(out), columns_(columns) {}

void CompensatedCsvWriter::Write(const SampleBatch& input, const CompensatedBatch& answer) {
  std::string text;
  if (!header_written_) {
    text = "t_s,bias_hz,intensity_v";
    if (columns_.temperature) text += ",temperature_c";
    if (columns_.current) text += ",current_ma";
    if (columns_.record) text += ",record";
    text += ",compensated_bias_hz,predicted_drift_hz,live_flags";
    text += columns_.sigma ? ",drift_sigma_hz\n" : "\n";
    header_written_ = true;
  }
  if (static_cast<std::int64_t>(input.record_index) != record_index_) {
    record_index_ = input.record_index;
    record_name_ = input.record_name;
  }
  for (std::size_t i = 0; i < input.size(); ++i) {
    AppendDouble(input.t_s[i], &text);
    text += ',';
    AppendDouble(input.bias_hz[i], &text);
    text += ',';
    AppendDouble(input.intensity_v[i], &text);
    if (columns_.temperature) {
      text += ',';
      AppendDouble(input.temperature_c[i], &text);
    }
    if (columns_.current) {
      text += ',';
      AppendDouble(input.current_ma[i], &text);
    }
    if (columns_.record) {
      text += ',';
      text += record_name_;
    }
    text += ',';
    AppendDouble(answer.compensated_bias_hz[i], &text);
    text += ',';
    AppendDouble(answer.predicted_drift_hz[i], &text);
    text += ',';
    text += std::to_string(i < answer.flags.size() ? answer.flags[i] : 0u);
    if (columns_.sigma) {
      text += ',';
      AppendDouble(answer.drift_sigma_hz[i], &text);
    }
    text += '\n';
  }
  out_->write(text.data(), static_cast<std::streamsize>(text.size()));
  out_->flush();
}

}  // namespace gyrocomp::cli
