#include "bench/rpc/stream_load.h"

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"

namespace gyrocomp::bench {
namespace {

absl::Status FromGrpc(const grpc::Status& s) {
  return absl::Status(static_cast<absl::StatusCode>(s.error_code()), s.error_message());
}

}  // namespace

absl::StatusOr<std::unique_ptr<StreamLoad>> StreamLoad::Start(
    std::shared_ptr<grpc::Channel> channel, const StreamLoadOptions& options) {
  if (options.batch_samples < 1 || options.window < 1) {
    return absl::InvalidArgumentError("batch_samples and window must be >= 1");
  }
  auto context = std::make_unique<grpc::ClientContext>();
  auto stub = v1::Compensation::NewStub(channel);
  std::unique_ptr<StreamLoad> load(new StreamLoad(options, std::move(context), std::move(stub)));
  load->rw_ = load->stub_->Compensate(load->context_.get());
  v1::CompensateRequest header;
  header.mutable_header()->set_serial(options.serial);
  // The samples come at 1 kHz (WriteLoop) against a 1 s model: a transport
  // benchmark, so the period check is waived.
  header.mutable_header()->set_allow_period_mismatch(true);
  v1::CompensateResponse opened;
  if (!load->rw_->Write(header) || !load->rw_->Read(&opened) || !opened.has_opened()) {
    load->rw_->WritesDone();
    grpc::Status s = load->rw_->Finish();
    load->rw_.reset();
    if (s.ok()) return absl::InternalError("stream closed before StreamOpened");
    return FromGrpc(s);
  }
  StreamLoad* raw = load.get();
  load->reader_ = std::thread([raw] { raw->ReadLoop(); });
  load->writer_ = std::thread([raw] { raw->WriteLoop(); });
  return load;
}

StreamLoad::StreamLoad(const StreamLoadOptions& options,
                       std::unique_ptr<grpc::ClientContext> context,
                       std::unique_ptr<v1::Compensation::Stub> stub)
    : options_(options),
      context_(std::move(context)),
      stub_(std::move(stub)),
      slots_(options.window) {}

StreamLoad::~StreamLoad() {
  if (writer_.joinable() || reader_.joinable()) {
    context_->TryCancel();
    stop_.store(true);
    slots_.release(options_.window);
    if (writer_.joinable()) writer_.join();
    if (reader_.joinable()) reader_.join();
  }
}

void StreamLoad::WriteLoop() {
  // One batch of a smooth 1 kHz intensity and a bias that follows it,
  // built once; each send only moves t_s on by one batch, so the client
  // spends its CPU on gRPC, as the server should.
  v1::CompensateRequest request;
  v1::SampleBatch* batch = request.mutable_batch();
  const int n = options_.batch_samples;
  constexpr double kPeriodS = 1e-3;
  for (int i = 0; i < n; ++i) {
    const double t = kPeriodS * i;
    const double intensity = 2.0 + 0.05 * std::sin(10.0 * t) + 0.01 * std::cos(130.0 * t);
    batch->add_t_s(t);
    batch->add_intensity_v(intensity);
    batch->add_bias_hz(20.0 * (intensity / 2.0 - 1.0));
  }
  double* t_s = batch->mutable_t_s()->mutable_data();
  bool first = true;
  while (!stop_.load()) {
    slots_.acquire();
    if (stop_.load()) break;
    if (!first) {
      for (int i = 0; i < n; ++i) t_s[i] += kPeriodS * n;
    }
    first = false;
    {
      std::lock_guard<std::mutex> lock(sent_mu_);
      sent_at_.push_back(Clock::now());
    }
    if (!rw_->Write(request)) break;
  }
  rw_->WritesDone();
}

void StreamLoad::ReadLoop() {
  v1::CompensateResponse response;
  while (rw_->Read(&response)) {
    const Clock::time_point now = Clock::now();
    Clock::time_point sent;
    {
      std::lock_guard<std::mutex> lock(sent_mu_);
      sent = sent_at_.front();
      sent_at_.pop_front();
    }
    const int n = response.batch().compensated_bias_hz_size();
    if (n != options_.batch_samples && reader_status_.ok()) {
      reader_status_ = absl::InternalError(
          absl::StrCat("answer of ", n, " samples to a batch of ", options_.batch_samples));
    }
    samples_answered_.fetch_add(n);
    if (recording_.load()) {
      round_trips_s_.push_back(std::chrono::duration<double>(now - sent).count());
    }
    slots_.release();
  }
}

absl::Status StreamLoad::Stop() {
  stop_.store(true);
  slots_.release(options_.window);  // wakes a writer waiting for a slot
  writer_.join();
  reader_.join();
  absl::Status status = FromGrpc(rw_->Finish());
  if (!reader_status_.ok()) return reader_status_;
  return status;
}

}  // namespace gyrocomp::bench
