// TLS, mutual TLS and bearer-token roles against the real server. The
// certificates are made by the test with the openssl command line.

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A CA, a server certificate for localhost/127.0.0.1 and a client
// certificate, all signed by the CA, in `dir`.
bool MakeCertificates(const TempDir& dir) {
  const std::string d = dir.path();
  const std::string key = " -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
  const std::string cmd =
      "cd " + d + " && ( " +
      "openssl req -x509" + key + " -keyout ca.key -out ca.pem -days 2 -subj /CN=gyrocomp-test-ca" +
      " && openssl req" + key + " -keyout server.key -out server.csr -subj /CN=localhost" +
      " && printf 'subjectAltName=DNS:localhost,IP:127.0.0.1\\nextendedKeyUsage=serverAuth\\n' > server.ext" +
      " && openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out server.pem -days 2 -extfile server.ext" +
      " && openssl req" + key + " -keyout client.key -out client.csr -subj /CN=station-7" +
      " && printf 'extendedKeyUsage=clientAuth\\n' > client.ext" +
      " && openssl x509 -req -in client.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out client.pem -days 2 -extfile client.ext" +
      // Expired ones (valid until yesterday) from the same keys, and a
      // second CA that signs a client certificate of its own.
      " && openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out server-expired.pem -days -1 -extfile server.ext" +
      " && cp server.key server-expired.key" +
      " && openssl x509 -req -in client.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out client-expired.pem -days -1 -extfile client.ext" +
      " && cp client.key client-expired.key" +
      " && openssl req -x509" + key + " -keyout other-ca.key -out other-ca.pem -days 2 -subj /CN=stranger-ca" +
      " && openssl x509 -req -in client.csr -CA other-ca.pem -CAkey other-ca.key -CAcreateserial -out client-other.pem -days 2 -extfile client.ext" +
      " && cp client.key client-other.key" +
      " ) > openssl.log 2>&1";
  return std::system(cmd.c_str()) == 0;
}

// A TLS channel trusting `ca` (a file in certs), presenting the client
// certificate `client` (client.pem / client.key, or another prefix) when
// with_client_cert.
std::shared_ptr<grpc::Channel> TlsChannel(const TestServer& server, const TempDir& certs,
                                          bool with_client_cert, const std::string& ca = "ca.pem",
                                          const std::string& client = "client") {
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = Slurp(certs.File(ca));
  if (with_client_cert) {
    ssl.pem_private_key = Slurp(certs.File(client + ".key"));
    ssl.pem_cert_chain = Slurp(certs.File(client + ".pem"));
  }
  grpc::ChannelArguments args;
  args.SetSslTargetNameOverride("localhost");
  return grpc::CreateCustomChannel(server.address(), grpc::SslCredentials(ssl), args);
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
  ASSERT_TRUE(MakeCertificates(dir)) << Slurp(dir.File("openssl.log"));
  ServerOptions options = TestOptions(dir);
  options.tls_cert_path = dir.File("server.pem");
  options.tls_key_path = dir.File("server.key");
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();
  EXPECT_TRUE(ListGyros(TlsChannel(server, dir, false)).ok());
  EXPECT_EQ(ListGyros(server.Channel()).error_code(), grpc::StatusCode::UNAVAILABLE);
}

TEST(TlsTest, MutualTlsRefusesClientsWithoutCertificate) {
  TempDir dir;
  ASSERT_TRUE(MakeCertificates(dir)) << Slurp(dir.File("openssl.log"));
  ServerOptions options = TestOptions(dir);
  options.tls_cert_path = dir.File("server.pem");
  options.tls_key_path = dir.File("server.key");
  options.tls_client_ca_path = dir.File("ca.pem");
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();
  EXPECT_EQ(ListGyros(TlsChannel(server, dir, false)).error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_TRUE(ListGyros(TlsChannel(server, dir, true)).ok());
}

TEST(TlsTest, ClientsRefuseAServerOfAnotherCaOrWithAnExpiredCertificate) {
  TempDir dir;
  ASSERT_TRUE(MakeCertificates(dir)) << Slurp(dir.File("openssl.log"));
  ServerOptions options = TestOptions(dir);
  options.tls_cert_path = dir.File("server.pem");
  options.tls_key_path = dir.File("server.key");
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
  EXPECT_EQ(ListGyros(TlsChannel(expired, dir, false)).error_code(),
            grpc::StatusCode::UNAVAILABLE);
}

TEST(TlsTest, MutualTlsRefusesExpiredAndStrangerClientCertificates) {
  TempDir dir;
  ASSERT_TRUE(MakeCertificates(dir)) << Slurp(dir.File("openssl.log"));
  ServerOptions options = TestOptions(dir);
  options.tls_cert_path = dir.File("server.pem");
  options.tls_key_path = dir.File("server.key");
  options.tls_client_ca_path = dir.File("ca.pem");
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

constexpr char kStation[] = "station-token-0123456789";
constexpr char kNavigation[] = "navigation-token-0123456789";
constexpr char kAdmin[] = "admin-token-0123456789abcdef";

class RoleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_.File("tokens")) << "# token role name\n"
                                       << kStation << " station bench-3\n"
                                       << kNavigation << "\tnavigation nav-1\n\n"
                                       << kAdmin << " admin calib-eng\n";
    ServerOptions options = TestOptions(dir_);
    options.tokens_path = dir_.File("tokens");
    server_ = std::make_unique<TestServer>(options);
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    compensation_ = v1::Compensation::NewStub(server_->Channel());
    registry_ = v1::Registry::NewStub(server_->Channel());
    batches_ = ToBatches(SimRecords("GYRO-R", 2, 1), 600);
  }

  grpc::StatusCode TrainAs(const std::string& token, const std::string& alias = "") {
    v1::TrainSpec spec = LinearSpec("GYRO-R");
    spec.set_set_alias(alias);
    return Train(*compensation_, spec, batches_, token).status.error_code();
  }
  grpc::StatusCode SetAliasAs(const std::string& token) {
    grpc::ClientContext context;
    AddToken(context, token);
    v1::SetAliasRequest request;
    request.set_serial("GYRO-R");
    request.set_alias("production");
    request.set_version(1);
    v1::SetAliasResponse response;
    return registry_->SetAlias(&context, request, &response).error_code();
  }
  grpc::StatusCode ExportAs(const std::string& token, std::string* file = nullptr) {
    grpc::ClientContext context;
    AddToken(context, token);
    v1::ExportModelRequest request;
    request.set_serial("GYRO-R");
    request.mutable_selector()->set_version(1);
    v1::ExportModelResponse response;
    const grpc::Status s = registry_->ExportModel(&context, request, &response);
    if (file != nullptr) *file = response.file();
    return s.error_code();
  }
  grpc::StatusCode ImportAs(const std::string& token, const std::string& file) {
    grpc::ClientContext context;
    AddToken(context, token);
    v1::ImportModelRequest request;
    request.set_serial("GYRO-R");
    request.set_file(file);
    v1::ImportModelResponse response;
    return registry_->ImportModel(&context, request, &response).error_code();
  }
  grpc::StatusCode DeleteAs(const std::string& token, std::int64_t version) {
    grpc::ClientContext context;
    AddToken(context, token);
    v1::DeleteModelRequest request;
    request.set_serial("GYRO-R");
    request.set_version(version);
    v1::DeleteModelResponse response;
    return registry_->DeleteModel(&context, request, &response).error_code();
  }
  grpc::StatusCode CompensateAs(const std::string& token) {
    return Compensate(*compensation_, CompensateRequests(Header("GYRO-R", 1), batches_), token)
        .status.error_code();
  }
  grpc::StatusCode EvaluateAs(const std::string& token) {
    return Evaluate(*compensation_, EvaluateRequests(Header("GYRO-R", 1), batches_), token)
        .status.error_code();
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
  std::unique_ptr<v1::Registry::Stub> registry_;
  std::vector<v1::SampleBatch> batches_;
};

TEST_F(RoleTest, MissingOrWrongTokenIsUnauthenticated) {
  EXPECT_EQ(ListGyros(server_->Channel()).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(ListGyros(server_->Channel(), "not-a-token-at-all-xx").error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  // A prefix of a real token is not that token.
  EXPECT_EQ(ListGyros(server_->Channel(), std::string(kAdmin).substr(0, 20)).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(TrainAs(""), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(CompensateAs("wrong-token-0123456789"), grpc::StatusCode::UNAUTHENTICATED);
  // Metadata that is not "Bearer <token>".
  auto registry = v1::Registry::NewStub(server_->Channel());
  grpc::ClientContext context;
  context.AddMetadata("authorization", std::string("Basic ") + kAdmin);
  v1::ListGyrosResponse response;
  EXPECT_EQ(registry->ListGyros(&context, v1::ListGyrosRequest(), &response).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
}

TEST_F(RoleTest, RoleMatrix) {
  // station: train, compensate, evaluate, read; not aliases, export, delete.
  EXPECT_EQ(TrainAs(kStation), grpc::StatusCode::OK);
  EXPECT_EQ(TrainAs(kStation, "production"), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(TrainAs(kStation, "candidate"), grpc::StatusCode::OK);
  EXPECT_EQ(CompensateAs(kStation), grpc::StatusCode::OK);
  EXPECT_EQ(EvaluateAs(kStation), grpc::StatusCode::OK);
  EXPECT_TRUE(ListGyros(server_->Channel(), kStation).ok());
  EXPECT_EQ(SetAliasAs(kStation), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(ExportAs(kStation), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(DeleteAs(kStation, 1), grpc::StatusCode::PERMISSION_DENIED);

  // navigation: compensate, read, export; not train, evaluate, import.
  EXPECT_EQ(TrainAs(kNavigation), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(EvaluateAs(kNavigation), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(CompensateAs(kNavigation), grpc::StatusCode::OK);
  EXPECT_TRUE(ListGyros(server_->Channel(), kNavigation).ok());
  std::string file;
  EXPECT_EQ(ExportAs(kNavigation, &file), grpc::StatusCode::OK);
  EXPECT_EQ(ImportAs(kNavigation, file), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(SetAliasAs(kNavigation), grpc::StatusCode::PERMISSION_DENIED);

  // admin: everything.
  EXPECT_EQ(TrainAs(kAdmin, "production"), grpc::StatusCode::OK);
  EXPECT_EQ(SetAliasAs(kAdmin), grpc::StatusCode::OK);
  EXPECT_EQ(ImportAs(kAdmin, file), grpc::StatusCode::OK);
  EXPECT_EQ(DeleteAs(kAdmin, 2), grpc::StatusCode::FAILED_PRECONDITION);  // candidate
  EXPECT_EQ(DeleteAs(kAdmin, 3), grpc::StatusCode::OK);  // production moved to 1
  EXPECT_EQ(ExportAs(kAdmin), grpc::StatusCode::OK);
}

TEST_F(RoleTest, AliasHistoryNamesTheToken) {
  ASSERT_EQ(TrainAs(kAdmin, "production"), grpc::StatusCode::OK);
  grpc::ClientContext context;
  AddToken(context, kStation);
  v1::AliasHistoryRequest request;
  request.set_serial("GYRO-R");
  v1::AliasHistoryResponse response;
  ASSERT_TRUE(registry_->AliasHistory(&context, request, &response).ok());
  ASSERT_EQ(response.events_size(), 1);
  EXPECT_EQ(response.events(0).actor(), "calib-eng");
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
