#include "tests/server/test_certificates.h"

#include <cstdlib>

#include "core/base/file_io.h"

namespace gyrocomp::testing {

bool MakeCertificates(const TempDir& dir) {
  const std::string d = dir.path();
  const std::string key = " -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
  const std::string cmd =
      "cd " + d + " && ( " + "openssl req -x509" + key +
      " -keyout ca.key -out ca.pem -days 2 -subj /CN=gyrocomp-test-ca" + " && openssl req" + key +
      " -keyout server.key -out server.csr -subj /CN=localhost" +
      " && printf 'subjectAltName=DNS:localhost,IP:127.0.0.1\\nextendedKeyUsage=serverAuth\\n' > "
      "server.ext" +
      " && openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out "
      "server.pem -days 2 -extfile server.ext" +
      " && openssl req" + key + " -keyout client.key -out client.csr -subj /CN=station-7" +
      " && printf 'extendedKeyUsage=clientAuth\\n' > client.ext" +
      " && openssl x509 -req -in client.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out "
      "client.pem -days 2 -extfile client.ext" +
      // Expired ones (valid until yesterday) from the same keys, and a
      // second CA that signs a client certificate of its own.
      " && openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out "
      "server-expired.pem -days -1 -extfile server.ext" +
      " && cp server.key server-expired.key" +
      " && openssl x509 -req -in client.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out "
      "client-expired.pem -days -1 -extfile client.ext" +
      " && cp client.key client-expired.key" + " && openssl req -x509" + key +
      " -keyout other-ca.key -out other-ca.pem -days 2 -subj /CN=stranger-ca" +
      " && openssl x509 -req -in client.csr -CA other-ca.pem -CAkey other-ca.key -CAcreateserial "
      "-out client-other.pem -days 2 -extfile client.ext" +
      " && cp client.key client-other.key" + " ) > openssl.log 2>&1";
  return std::system(cmd.c_str()) == 0;
}

std::string ReadText(const std::string& path) { return ReadFile(path).value_or(""); }

}  // namespace gyrocomp::testing
