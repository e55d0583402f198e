// TLS and mutual TLS against the real server, with certificates the test
// makes with the openssl command line (tests/server/test_certificates.h).
// Roles: role_matrix_test.cc.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tests/server/test_certificates.h"
#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// A TLS channel trusting `ca` (a file in certs), presenting the client
// certificate `client` (client.pem / client.key, or another prefix) when
// with_client_cert.
std::shared_ptr<grpc::Channel> TlsChannel(const TestServer& server, const TempDir& certs,
                                          bool with_client_cert, const std::string& ca = "ca.pem",
                                          const std::string& client = "client") {
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = ReadText(certs.File(ca));
  if (with_client_cert) {
    ssl.pem_private_key = ReadText(certs.File(client + ".key"));
    ssl.pem_cert_chain = ReadText(certs.File(client + ".pem"));
  }
  grpc::ChannelArguments args;
  args.SetSslTargetNameOverride("localhost");
  return grpc::CreateCustomChannel(server.address(), grpc::SslCredentials(ssl), args);
}

// A test server with server.pem / server.key of `dir`, requiring client
// certificates signed by ca.pem when `mutual`.
ServerOptions TlsOptions(const TempDir& dir, bool mutual) {
  ServerOptions options = TestOptions(dir);
  options.tls_cert_path = dir.File("server.pem");
  options.tls_key_path = dir.File("server.key");
  if (mutual) options.tls_client_ca_path = dir.File("ca.pem");
  return options;
}

grpc::Status ListGyros(const std::shared_ptr<grpc::Channel>& channel,
                       const std::string& token = "") {
  auto registry = v1::Registry::NewStub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  AddToken(context, token);
  v1::ListGyrosResponse response;
  return registry->ListGyros(&context, v1::ListGyrosRequest(), &response);
}

TEST(TlsTest, TlsServesTlsClientsOnly) {
  TempDir dir;
  ASSERT_TRUE(MakeCertificates(dir)) << ReadText(dir.File("openssl.log"));
  ServerOptions options = TlsOptions(dir, /*mutual=*/false);
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();
  EXPECT_TRUE(ListGyros(TlsChannel(server, dir, false)).ok());
  EXPECT_EQ(ListGyros(server.Channel()).error_code(), grpc::StatusCode::UNAVAILABLE);
}

TEST(TlsTest, RefusesAKeyGroupOrOthersMayReadUnlessToldToWarn) {
  TempDir dir;
  ASSERT_TRUE(MakeCertificates(dir)) << ReadText(dir.File("openssl.log"));
  ServerOptions options = TlsOptions(dir, /*mutual=*/false);
  for (mode_t mode : {0640, 0604, 0644}) {
    ASSERT_EQ(::chmod(options.tls_key_path.c_str(), mode), 0);
    char octal[8];
    std::snprintf(octal, sizeof(octal), "%04o", static_cast<unsigned>(mode));
    TestServer refused(options);
    EXPECT_EQ(refused.start_status().code(), absl::StatusCode::kFailedPrecondition) << octal;
    EXPECT_THAT(std::string(refused.start_status().message()),
                AllOf(HasSubstr("TLS key"), HasSubstr(options.tls_key_path), HasSubstr(octal),
                      HasSubstr("chmod 600"), HasSubstr("--allow-readable-tls-key")));
  }
  options.allow_readable_tls_key = true;
  TestServer warned(options);
  ASSERT_TRUE(warned.ok()) << warned.start_status();
  EXPECT_TRUE(ListGyros(TlsChannel(warned, dir, false)).ok());
  // Private again: served without being told.
  ASSERT_EQ(::chmod(options.tls_key_path.c_str(), 0400), 0);
  options.allow_readable_tls_key = false;
  TestServer private_key(options);
  ASSERT_TRUE(private_key.ok()) << private_key.start_status();
  EXPECT_TRUE(ListGyros(TlsChannel(private_key, dir, false)).ok());
}

TEST(TlsTest, MutualTlsRefusesClientsWithoutCertificate) {
  TempDir dir;
  ASSERT_TRUE(MakeCertificates(dir)) << ReadText(dir.File("openssl.log"));
  ServerOptions options = TlsOptions(dir, /*mutual=*/true);
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();
  EXPECT_EQ(ListGyros(TlsChannel(server, dir, false)).error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_TRUE(ListGyros(TlsChannel(server, dir, true)).ok());
}

TEST(TlsTest, ClientsRefuseAServerOfAnotherCaOrWithAnExpiredCertificate) {
  TempDir dir;
  ASSERT_TRUE(MakeCertificates(dir)) << ReadText(dir.File("openssl.log"));
  ServerOptions options = TlsOptions(dir, /*mutual=*/false);
  {
    TestServer server(options);
    ASSERT_TRUE(server.ok()) << server.start_status();
    // A client that trusts another CA does not accept this server.
    EXPECT_EQ(ListGyros(TlsChannel(server, dir, false, "other-ca.pem")).error_code(),
              grpc::StatusCode::UNAVAILABLE);
  }
  options.tls_cert_path = dir.File("server-expired.pem");
  options.tls_key_path = dir.File("server-expired.key");
  TestServer expired(options);
  ASSERT_TRUE(expired.ok()) << expired.start_status();
  EXPECT_EQ(ListGyros(TlsChannel(expired, dir, false)).error_code(), grpc::StatusCode::UNAVAILABLE);
}

TEST(TlsTest, MutualTlsRefusesExpiredAndStrangerClientCertificates) {
  TempDir dir;
  ASSERT_TRUE(MakeCertificates(dir)) << ReadText(dir.File("openssl.log"));
  ServerOptions options = TlsOptions(dir, /*mutual=*/true);
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();
  EXPECT_EQ(ListGyros(TlsChannel(server, dir, true, "ca.pem", "client-expired")).error_code(),
            grpc::StatusCode::UNAVAILABLE);
  EXPECT_EQ(ListGyros(TlsChannel(server, dir, true, "ca.pem", "client-other")).error_code(),
            grpc::StatusCode::UNAVAILABLE);
  EXPECT_TRUE(ListGyros(TlsChannel(server, dir, true)).ok());
}

TEST(TlsTest, MissingCertificateFileIsNotFound) {
  TempDir dir;
  ServerOptions options = TestOptions(dir);
  options.tls_cert_path = dir.File("nope.pem");
  options.tls_key_path = dir.File("nope.key");
  TestServer server(options);
  EXPECT_EQ(server.start_status().code(), absl::StatusCode::kNotFound);
}

TEST(TlsTest, MutualTlsClientsWithoutTokensAreCountedByCertificateName) {
  TempDir dir;
  ASSERT_TRUE(MakeCertificates(dir)) << ReadText(dir.File("openssl.log"));
  ServerOptions options = TlsOptions(dir, /*mutual=*/true);
  options.max_streams_per_client = 1;
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();
  auto first = v1::Compensation::NewStub(TlsChannel(server, dir, true));
  const std::vector<v1::SampleBatch> batches = RecordsToBatches(SimRecords("GYRO-CN", 1, 5), 300);
  ASSERT_TRUE(Train(*first, LinearSpec("GYRO-CN"), batches).status.ok());
  grpc::ClientContext open_context;
  auto open = first->Compensate(&open_context);
  v1::CompensateRequest header;
  *header.mutable_header() = Header("GYRO-CN", 1);
  v1::CompensateResponse opened;
  ASSERT_TRUE(open->Write(header) && open->Read(&opened));
  // The same certificate on another connection is the same client.
  auto second = v1::Compensation::NewStub(TlsChannel(server, dir, true));
  CompensateCall refused = Compensate(*second, CompensateRequests(Header("GYRO-CN", 1), batches));
  EXPECT_EQ(refused.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(refused.status.error_message(), AllOf(HasSubstr("certificate \"station-7\""),
                                                    HasSubstr("max-streams-per-client = 1")));
  open->WritesDone();
  EXPECT_TRUE(open->Finish().ok());
  EXPECT_TRUE(Compensate(*second, CompensateRequests(Header("GYRO-CN", 1), batches)).status.ok());
}

TEST(OpenModeTest, RefusesToStartWithoutTokensOffLoopback) {
  TempDir dir;
  ServerOptions options = TestOptions(dir);
  options.listen = "0.0.0.0:0";
  TestServer server(options);
  EXPECT_EQ(server.start_status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(server.start_status().message()), HasSubstr("tokens"));
}

}  // namespace
}  // namespace gyrocomp::testing
