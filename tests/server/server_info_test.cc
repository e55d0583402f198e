// gyrocomp.v1.ServerInfo over TCP loopback: the one project version
// (version/version.h), the registry backend and the start time; with a
// tokens file only a valid token may ask.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ctime>

#include "gyrocomp/v1/server_info.grpc.pb.h"
#include "tests/server/test_server.h"
#include "version/version.h"

namespace gyrocomp::testing {
namespace {

TEST(ServerInfoTest, ReportsTheProjectVersionBackendAndStartTime) {
  TempDir dir;
  TestServer server(TestOptions(dir));
  ASSERT_TRUE(server.ok()) << server.start_status();
  auto stub = v1::ServerInfo::NewStub(server.Channel());
  grpc::ClientContext context;
  v1::GetServerInfoResponse response;
  const grpc::Status status = stub->GetServerInfo(&context, {}, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(response.version(), ProjectVersion());
  EXPECT_EQ(response.revision(), GitRevision());
  EXPECT_EQ(response.build_type(), BuildType());
  EXPECT_EQ(response.registry_backend(), "sqlite");
  EXPECT_GT(response.started_at().seconds(), 1500000000);
  EXPECT_LE(response.started_at().seconds(), std::time(nullptr));
}

TEST(ServerInfoTest, NeedsAValidTokenWhenThereIsATokensFile) {
  TempDir dir;
  const std::string token = "server-info-token-0123456789";
  WriteTokensFile(dir.File("tokens"), token + " navigation ins-1\n");
  ServerOptions options = TestOptions(dir);
  options.tokens_path = dir.File("tokens");
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();
  auto stub = v1::ServerInfo::NewStub(server.Channel());
  {
    grpc::ClientContext context;
    v1::GetServerInfoResponse response;
    EXPECT_EQ(stub->GetServerInfo(&context, {}, &response).error_code(),
              grpc::StatusCode::UNAUTHENTICATED);
  }
  grpc::ClientContext context;
  context.AddMetadata("authorization", "Bearer " + token);
  v1::GetServerInfoResponse response;
  EXPECT_TRUE(stub->GetServerInfo(&context, {}, &response).ok());
  EXPECT_EQ(response.version(), ProjectVersion());
}

}  // namespace
}  // namespace gyrocomp::testing
