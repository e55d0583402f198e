// Client::Train and Client::Evaluate: the client-streaming calls that upload
// whole records.

#include <atomic>
#include <mutex>
#include <thread>

#include "absl/strings/str_cat.h"
#include "client/call_runner.h"
#include "client/channel_set.h"
#include "client/client.h"
#include "client/grpc_status.h"
#include "client/proto_convert.h"

namespace gyrocomp {
namespace {

absl::Status CheckRecords(const std::vector<Record>& records, const char* call) {
  if (records.empty()) return absl::InvalidArgumentError(absl::StrCat(call, ": no records given"));
  for (std::size_t i = 0; i < records.size(); ++i) {
    absl::Status s = ValidateRecord(records[i]);
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

std::int64_t TotalSamples(const std::vector<Record>& records) {
  std::int64_t n = 0;
  for (const Record& r : records) n += static_cast<std::int64_t>(r.size());
  return n;
}

// Calls `write` with each batch of every record in stream order; stops and
// returns false as soon as `write` does.
template <typename WriteFn>
bool ForEachBatch(const std::vector<Record>& records, int batch_samples, WriteFn write) {
  const std::size_t step = static_cast<std::size_t>(batch_samples);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const Record& r = records[i];
    for (std::size_t begin = 0; begin < r.size(); begin += step) {
      const std::size_t end = std::min(r.size(), begin + step);
      if (!write(static_cast<std::uint32_t>(i), r, begin, end)) return false;
    }
  }
  return true;
}

}  // namespace

absl::StatusOr<TrainResult> Client::Train(const TrainSpec& spec, const std::vector<Record>& records,
                                          const TrainCallbacks& callbacks) {
  absl::Status valid = CheckRecords(records, "Train");
  if (!valid.ok()) return valid;
  const absl::Time deadline = options_.train_deadline == absl::InfiniteDuration()
                                  ? absl::InfiniteFuture()
                                  : absl::Now() + options_.train_deadline;
  TrainResult result;
  bool cancelled = false;
  absl::Status s = runner_->Once(deadline, [&](Endpoint& endpoint) -> absl::Status {
    std::unique_ptr<grpc::ClientContext> context = runner_->NewContext(deadline);
    auto rw = endpoint.compensation->Train(context.get());
    std::mutex callback_mu;  // callbacks are never called concurrently
    std::atomic<bool> cancel{false};
    auto stop = [&] {
      cancel = true;
      context->TryCancel();
    };

    std::thread writer([&] {
      v1::TrainRequest request;
      ToProto(spec, request.mutable_spec());
      if (!rw->Write(request)) return;
      UploadProgress up;
      up.total_records = static_cast<int>(records.size());
      up.total_samples = TotalSamples(records);
      const bool sent = ForEachBatch(
          records, options_.batch_samples,
          [&](std::uint32_t index, const Record& r, std::size_t begin, std::size_t end) {
            if (cancel) return false;
            request.Clear();
            RecordSliceToProto(r, index, begin, end, request.mutable_batch());
            if (!rw->Write(request)) return false;
            if (begin == 0) up.records_sent = static_cast<int>(index) + 1;
            up.samples_sent += static_cast<std::int64_t>(end - begin);
            if (callbacks.on_upload) {
              std::lock_guard<std::mutex> lock(callback_mu);
              if (!callbacks.on_upload(up)) {
                stop();
                return false;
              }
            }
            return true;
          });
      rw->WritesDone();
      if (sent && callbacks.on_upload) {
        up.done = true;
        std::lock_guard<std::mutex> lock(callback_mu);
        if (!callbacks.on_upload(up)) stop();
      }
    });

    bool have_result = false;
    v1::TrainResponse response;
    while (rw->Read(&response)) {
      if (response.has_result()) {
        result = FromProto(response.result());
        have_result = true;
      } else if (response.has_progress() && callbacks.on_progress) {
        std::lock_guard<std::mutex> lock(callback_mu);
        if (!callbacks.on_progress(FromProto(response.progress()))) stop();
      }
    }
    writer.join();
    const absl::Status finished = FromGrpcStatus(rw->Finish());
    cancelled = cancel;
    if (cancelled) return absl::CancelledError("training cancelled; the server stores nothing");
    if (!finished.ok()) return finished;
    if (!have_result) return absl::InternalError("server ended Train without a result");
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return result;
}

absl::StatusOr<EvaluateResult> Client::Evaluate(const std::string& serial,
                                                const ModelSelector& selector,
                                                const std::vector<Record>& records) {
  absl::Status valid = CheckRecords(records, "Evaluate");
  if (!valid.ok()) return valid;
  const absl::Time deadline = absl::Now() + options_.evaluate_deadline;
  v1::EvaluateResponse response;
  absl::Status s = runner_->Idempotent(deadline, [&](Endpoint& endpoint) -> absl::Status {
    response.Clear();
    std::unique_ptr<grpc::ClientContext> context = runner_->NewContext(deadline);
    auto writer = endpoint.compensation->Evaluate(context.get(), &response);
    v1::EvaluateRequest request;
    request.mutable_header()->set_serial(serial);
    ToProto(selector, request.mutable_header()->mutable_selector());
    if (writer->Write(request)) {
      ForEachBatch(records, options_.batch_samples,
                   [&](std::uint32_t index, const Record& r, std::size_t begin, std::size_t end) {
                     request.Clear();
                     RecordSliceToProto(r, index, begin, end, request.mutable_batch());
                     return writer->Write(request);
                   });
    }
    writer->WritesDone();
    return FromGrpcStatus(writer->Finish());
  });
  if (!s.ok()) return s;
  return FromProto(response);
}

}  // namespace gyrocomp
