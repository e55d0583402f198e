// Client::OpenCompensateStream and Client::CompensateRecord.

#include <thread>
#include <utility>

#include "absl/strings/str_cat.h"
#include "client/call_runner.h"
#include "client/channel_set.h"
#include "client/client.h"
#include "client/compensate_call.h"
#include "client/grpc_status.h"
#include "client/proto_convert.h"

namespace gyrocomp {

absl::StatusOr<std::unique_ptr<CompensateStream>> Client::OpenCompensateStream(
    const std::string& serial, const ModelSelector& selector,
    const std::optional<ModelSelector>& shadow) {
  // Opening changes nothing on the server, so it is retried like a read;
  // the stream itself has no deadline (benches stream for hours).
  std::unique_ptr<CompensateStream::Call> call;
  CompensateStreamInfo info;
  absl::Status s = runner_->Idempotent(
      absl::Now() + options_.call_deadline, [&](Endpoint& endpoint) -> absl::Status {
        absl::StatusOr<std::unique_ptr<CompensateStream::Call>> opened = OpenCompensateCall(
            *runner_, endpoint, absl::InfiniteFuture(), serial, selector, &info, shadow);
        if (!opened.ok()) return opened.status();
        call = *std::move(opened);
        return absl::OkStatus();
      });
  if (!s.ok()) return s;
  return std::unique_ptr<CompensateStream>(new CompensateStream(std::move(call), std::move(info)));
}

absl::StatusOr<Compensation> Client::CompensateRecord(const std::string& serial,
                                                      const ModelSelector& selector,
                                                      const Record& record,
                                                      CompensateStreamInfo* info) {
  absl::Status valid = ValidateRecord(record);
  if (!valid.ok()) return valid;
  const std::vector<SampleBatch> batches = SplitRecord(record, 0, options_.batch_samples);
  const absl::Time deadline = absl::Now() + options_.evaluate_deadline;
  Compensation out;
  CompensateStreamInfo opened_info;
  absl::Status s = runner_->Idempotent(deadline, [&](Endpoint& endpoint) -> absl::Status {
    out.compensated_bias_hz.clear();
    out.predicted_drift_hz.clear();
    absl::StatusOr<std::unique_ptr<CompensateStream::Call>> opened =
        OpenCompensateCall(*runner_, endpoint, deadline, serial, selector, &opened_info);
    if (!opened.ok()) return opened.status();
    CompensateStream stream(*std::move(opened), opened_info);
    // Send on a second thread while this one reads, so neither side's flow
    // control window can stall the other on a long record.
    std::thread writer([&stream, &batches] {
      for (const SampleBatch& b : batches) {
        if (!stream.Write(b).ok()) break;
      }
      stream.WritesDone().IgnoreError();
    });
    absl::Status read_status;
    for (const SampleBatch& b : batches) {
      absl::StatusOr<CompensatedBatch> answer = stream.Read();
      if (!answer.ok()) {
        read_status = answer.status();
        if (read_status.code() == absl::StatusCode::kOutOfRange) {
          read_status = absl::InternalError(
              "the Compensate stream ended before every batch was "
              "answered");
        }
        stream.Cancel();
        break;
      }
      if (answer->size() != b.size()) {
        read_status = absl::InternalError(
            absl::StrCat("server answered ", answer->size(), " samples for a batch of ", b.size()));
        stream.Cancel();
        break;
      }
      out.compensated_bias_hz.insert(out.compensated_bias_hz.end(),
                                     answer->compensated_bias_hz.begin(),
                                     answer->compensated_bias_hz.end());
      out.predicted_drift_hz.insert(out.predicted_drift_hz.end(),
                                    answer->predicted_drift_hz.begin(),
                                    answer->predicted_drift_hz.end());
    }
    writer.join();
    const absl::Status finished = stream.Finish();
    return read_status.ok() ? finished : read_status;
  });
  if (!s.ok()) return s;
  if (info != nullptr) *info = opened_info;
  return out;
}

}  // namespace gyrocomp
