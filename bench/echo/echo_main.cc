// gyrocomp-echo: the bare gRPC floor for Compensate (echo_service.h).
//
//   build/bench/echo/gyrocomp-echo --listen 127.0.0.1:0 --port-file
//   /tmp/echo.port
//
// Runs until SIGINT or SIGTERM. Plaintext, no auth, no health service: the
// least a gRPC server can do with gyrocomp's messages.

#include <grpcpp/grpcpp.h>

#include <cstdio>
#include <memory>
#include <string>

#include "CLI/CLI.hpp"
#include "bench/echo/echo_service.h"
#include "core/base/file_io.h"
#include "core/base/stop_signals.h"

int main(int argc, char** argv) {
  gyrocomp::StopSignals stop;

  std::string listen = "127.0.0.1:50052";
  std::string port_file;
  CLI::App app{"gyrocomp-echo: Compensate messages answered with no work"};
  app.add_option("--listen", listen, "host:port (port 0 picks a free one)");
  app.add_option("--port-file", port_file, "write the chosen port here once listening");
  CLI11_PARSE(app, argc, argv);

  gyrocomp::bench::EchoCompensationService service;
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(listen, grpc::InsecureServerCredentials(), &port);
  // The same limits and keepalive policy as gyrocomp-server.
  builder.SetMaxReceiveMessageSize(64 * 1024 * 1024);
  builder.SetMaxSendMessageSize(64 * 1024 * 1024);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  builder.RegisterService(&service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (server == nullptr || port == 0) {
    std::fprintf(stderr, "gyrocomp-echo: cannot listen on %s\n", listen.c_str());
    return 1;
  }
  if (!port_file.empty() &&
      !gyrocomp::WriteFileAtomically(port_file, std::to_string(port) + "\n").ok()) {
    std::fprintf(stderr, "gyrocomp-echo: cannot write %s\n", port_file.c_str());
    return 1;
  }
  std::fprintf(stderr, "gyrocomp-echo listening on port %d\n", port);
  stop.Wait();
  server->Shutdown();
  return 0;
}
