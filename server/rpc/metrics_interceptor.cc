#include "server/rpc/metrics_interceptor.h"

#include <grpcpp/server_context.h>

#include <chrono>
#include <string>

#include "absl/status/status.h"
#include "server/rpc/event_log.h"
#include "spdlog/spdlog.h"

namespace gyrocomp {
namespace {

using grpc::experimental::InterceptionHookPoints;

class MetricsInterceptor : public grpc::experimental::Interceptor {
 public:
  explicit MetricsInterceptor(grpc::experimental::ServerRpcInfo* info, ServerMetrics* metrics)
      : info_(info),
        method_(metrics->ForMethod(info->method())),
        start_(std::chrono::steady_clock::now()) {
    method_.in_flight.fetch_add(1, std::memory_order_relaxed);
  }

  ~MetricsInterceptor() override {
    if (!recorded_) Record(static_cast<int>(grpc::StatusCode::CANCELLED));
    method_.in_flight.fetch_sub(1, std::memory_order_relaxed);
  }

  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::PRE_SEND_STATUS)) {
      Record(static_cast<int>(methods->GetSendStatus().error_code()));
    }
    methods->Proceed();
  }

 private:
  void Record(int code) {
    recorded_ = true;
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    method_.calls.Add(code);
    method_.latency_s.Observe(elapsed_s);
    const bool unary = info_->type() == grpc::experimental::ServerRpcInfo::Type::UNARY;
    const spdlog::level::level_enum level =
        unary && code == 0 ? spdlog::level::debug : spdlog::level::info;
    if (!spdlog::should_log(level)) return;
    const std::string line =
        LogEvent("rpc.end")
            .With("method", info_->method())
            .With("peer", info_->server_context()->peer())
            .With("code", absl::StatusCodeToString(static_cast<absl::StatusCode>(code)))
            .With("duration_s", elapsed_s)
            .line();
    spdlog::log(level, "{}", line);
  }

  grpc::experimental::ServerRpcInfo* const info_;
  ServerMetrics::Method& method_;
  const std::chrono::steady_clock::time_point start_;
  bool recorded_ = false;
};

}  // namespace

grpc::experimental::Interceptor* MetricsInterceptorFactory::CreateServerInterceptor(
    grpc::experimental::ServerRpcInfo* info) {
  return new MetricsInterceptor(info, metrics_);
}

}  // namespace gyrocomp
