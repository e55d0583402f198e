// The listening port is the server's alone: gRPC's SO_REUSEPORT is off, so
// a second server on a port in use fails to start instead of silently
// taking a share of the first one's clients.

#include <gtest/gtest.h>

#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

TEST(ListenTest, ASecondServerOnAPortInUseIsRefused) {
  TempDir first_dir;
  TempDir second_dir;
  TestServer first(TestOptions(first_dir));
  ASSERT_TRUE(first.ok()) << first.start_status();
  ServerOptions options = TestOptions(second_dir);
  options.listen = first.address();
  TestServer second(options);
  EXPECT_EQ(second.start_status().code(), absl::StatusCode::kUnavailable) << second.start_status();
  EXPECT_NE(std::string(second.start_status().message()).find(first.address()), std::string::npos);
  // Every call still reaches the first server.
  auto registry = v1::Registry::NewStub(first.Channel());
  for (int i = 0; i < 8; ++i) {
    grpc::ClientContext context;
    v1::ListGyrosResponse response;
    EXPECT_TRUE(registry->ListGyros(&context, v1::ListGyrosRequest(), &response).ok());
  }
}

}  // namespace
}  // namespace gyrocomp::testing
