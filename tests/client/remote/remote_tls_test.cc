// TLS and mutual TLS between gyrocomp::Client and gyrocomp-server, with a
// throw-away CA made by the openssl command line.

#include <cstdlib>
#include <string>

#include "absl/strings/str_cat.h"
#include "client/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::ServerProcess;
using ::gyrocomp::testing::StatusIs;
using ::gyrocomp::testing::TempDir;

// A CA, a server certificate for 127.0.0.1/localhost and a client
// certificate, all signed by the CA; and an unrelated second CA.
class Pki {
 public:
  Pki() {
    const std::string d = dir_.path();
    const std::string script =
        absl::StrCat("set -e; cd '", d, "';",
                     "openssl req -x509 -newkey rsa:2048 -nodes -keyout ca.key -out ca.pem "
                     "-days 2 -subj /CN=test-ca;",
                     "openssl req -x509 -newkey rsa:2048 -nodes -keyout other.key -out "
                     "other.pem -days 2 -subj /CN=other-ca;",
                     "printf 'subjectAltName=DNS:localhost,IP:127.0.0.1\\n' > san.ext;",
                     "openssl req -newkey rsa:2048 -nodes -keyout server.key -out "
                     "server.csr -subj /CN=localhost;",
                     "openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key "
                     "-CAcreateserial -out server.pem -days 2 -extfile san.ext;",
                     "openssl req -newkey rsa:2048 -nodes -keyout client.key -out "
                     "client.csr -subj /CN=station-1;",
                     "openssl x509 -req -in client.csr -CA ca.pem -CAkey ca.key "
                     "-CAcreateserial -out client.pem -days 2;");
    ok_ = std::system(absl::StrCat("bash -c \"", script, "\" >/dev/null 2>&1").c_str()) == 0;
  }
  bool ok() const { return ok_; }
  std::string File(const std::string& name) const { return dir_.File(name); }

 private:
  TempDir dir_;
  bool ok_ = false;
};

ClientOptions Options(const ServerProcess& server) {
  ClientOptions o;
  o.addresses = {server.address()};
  o.retry.max_attempts = 2;
  o.retry.initial_backoff = absl::Milliseconds(50);
  o.call_deadline = absl::Seconds(10);
  return o;
}

TEST(RemoteTlsTest, MutualTlsNeedsTheRightCaAndAClientCertificate) {
  Pki pki;
  ASSERT_TRUE(pki.ok()) << "openssl failed";
  ServerProcess::Options server_options;
  server_options.extra_args = {"--tls-cert",           pki.File("server.pem"), "--tls-key",
                               pki.File("server.key"), "--tls-client-ca",      pki.File("ca.pem")};
  GYRO_ASSERT_OK_AND_ASSIGN(auto server, ServerProcess::Start(server_options));

  ClientOptions good = Options(*server);
  ASSERT_THAT(
      LoadTlsFiles(pki.File("ca.pem"), pki.File("client.pem"), pki.File("client.key"), &good),
      IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(auto client, Client::Create(good));
  EXPECT_THAT(client->ListGyros(), IsOk());

  // The same through the name on the certificate.
  ClientOptions by_name = good;
  by_name.addresses = {"localhost:" + std::to_string(server->port())};
  GYRO_ASSERT_OK_AND_ASSIGN(auto named, Client::Create(by_name));
  EXPECT_THAT(named->ListGyros(), IsOk());

  ClientOptions no_cert = Options(*server);
  ASSERT_THAT(LoadTlsFiles(pki.File("ca.pem"), "", "", &no_cert), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(auto anonymous, Client::Create(no_cert));
  EXPECT_THAT(anonymous->ListGyros(), StatusIs(absl::StatusCode::kUnavailable));

  ClientOptions wrong_ca = Options(*server);
  ASSERT_THAT(LoadTlsFiles(pki.File("other.pem"), pki.File("client.pem"), pki.File("client.key"),
                           &wrong_ca),
              IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(auto untrusting, Client::Create(wrong_ca));
  EXPECT_THAT(untrusting->ListGyros(), StatusIs(absl::StatusCode::kUnavailable));

  GYRO_ASSERT_OK_AND_ASSIGN(auto plaintext, Client::Create(Options(*server)));
  EXPECT_THAT(plaintext->ListGyros(), StatusIs(absl::StatusCode::kUnavailable));
}

TEST(RemoteTlsTest, ServerNameOverrideChecksTheCertificateName) {
  Pki pki;
  ASSERT_TRUE(pki.ok()) << "openssl failed";
  ServerProcess::Options server_options;
  server_options.extra_args = {"--tls-cert", pki.File("server.pem"), "--tls-key",
                               pki.File("server.key")};
  GYRO_ASSERT_OK_AND_ASSIGN(auto server, ServerProcess::Start(server_options));
  ClientOptions o = Options(*server);
  ASSERT_THAT(LoadTlsFiles(pki.File("ca.pem"), "", "", &o), IsOk());
  o.tls_server_name = "localhost";
  GYRO_ASSERT_OK_AND_ASSIGN(auto client, Client::Create(o));
  EXPECT_THAT(client->ListGyros(), IsOk());
  o.tls_server_name = "some-other-host";
  GYRO_ASSERT_OK_AND_ASSIGN(auto mismatched, Client::Create(o));
  EXPECT_THAT(mismatched->ListGyros(), StatusIs(absl::StatusCode::kUnavailable));
}

}  // namespace
}  // namespace gyrocomp
