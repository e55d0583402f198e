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
using grpc::experimental::ServerRpcInfo;

// go-grpc-prometheus' names of the call types.
const char* TypeName(ServerRpcInfo::Type type) {
  switch (type) {
    case ServerRpcInfo::Type::UNARY:
      return "unary";
    case ServerRpcInfo::Type::CLIENT_STREAMING:
      return "client_stream";
    case ServerRpcInfo::Type::SERVER_STREAMING:
      return "server_stream";
    case ServerRpcInfo::Type::BIDI_STREAMING:
      return "bidi_stream";
  }
  return "unknown";
}

class MetricsInterceptor : public grpc::experimental::Interceptor {
 public:
  MetricsInterceptor(ServerRpcInfo* info, ServerMetrics* metrics,
                     const std::function<void()>* on_server_error)
      : info_(info),
        method_(metrics->ForMethod(info->method(), TypeName(info->type()))),
        on_server_error_(on_server_error),
        start_(std::chrono::steady_clock::now()) {
    method_.Started();
    method_.in_flight().Increment();
  }

  ~MetricsInterceptor() override {
    if (!recorded_) Record(static_cast<int>(grpc::StatusCode::CANCELLED));
    method_.in_flight().Decrement();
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
    method_.Handled(code, elapsed_s);
    if ((code == static_cast<int>(grpc::StatusCode::UNAVAILABLE) ||
         code == static_cast<int>(grpc::StatusCode::INTERNAL)) &&
        *on_server_error_) {
      (*on_server_error_)();
    }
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

  ServerRpcInfo* const info_;
  ServerMetrics::Method& method_;
  const std::function<void()>* const on_server_error_;
  const std::chrono::steady_clock::time_point start_;
  bool recorded_ = false;
};

}  // namespace

grpc::experimental::Interceptor* MetricsInterceptorFactory::CreateServerInterceptor(
    grpc::experimental::ServerRpcInfo* info) {
  return new MetricsInterceptor(info, metrics_, &on_server_error_);
}

}  // namespace gyrocomp
