#include "bench/echo/echo_service.h"

namespace gyrocomp::bench {
namespace {

class EchoReactor : public grpc::ServerBidiReactor<v1::CompensateRequest, v1::CompensateResponse> {
 public:
  EchoReactor() { StartRead(&request_); }

  void OnReadDone(bool ok) override {
    if (!ok) {
      Finish(grpc::Status::OK);
      return;
    }
    if (request_.has_header()) {
      v1::StreamOpened* opened = response_.mutable_opened();
      opened->set_serial(request_.header().serial());
      opened->set_version(1);
      opened->set_resolved_from("echo");
    } else if (request_.has_batch()) {
      // The same proto plumbing as gyrocomp's CompensateReactor, minus the
      // compensation itself.
      const v1::SampleBatch& in = request_.batch();
      v1::CompensatedBatch* out = response_.mutable_batch();
      out->set_record_index(in.record_index());
      out->mutable_t_s()->CopyFrom(in.t_s());
      out->mutable_compensated_bias_hz()->CopyFrom(in.bias_hz());
      out->mutable_predicted_drift_hz()->Resize(in.t_s_size(), 0.0);
    } else {
      Finish(grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                          "CompensateRequest carries neither header nor batch"));
      return;
    }
    StartWrite(&response_);
  }

  void OnWriteDone(bool ok) override {
    if (!ok) {
      Finish(grpc::Status(grpc::StatusCode::CANCELLED, "stream broke"));
      return;
    }
    StartRead(&request_);
  }

  void OnDone() override { delete this; }

 private:
  v1::CompensateRequest request_;
  v1::CompensateResponse response_;
};

}  // namespace

grpc::ServerBidiReactor<v1::CompensateRequest, v1::CompensateResponse>*
EchoCompensationService::Compensate(grpc::CallbackServerContext* /*context*/) {
  return new EchoReactor();
}

}  // namespace gyrocomp::bench
