#ifndef GYROCOMP_TESTS_SERVER_TEST_CERTIFICATES_H_
#define GYROCOMP_TESTS_SERVER_TEST_CERTIFICATES_H_

#include <string>

#include "tests/server/test_server.h"

namespace gyrocomp::testing {

// Makes, with the openssl command line, in `dir`: a CA (ca.pem, ca.key); a
// server certificate for localhost / 127.0.0.1 (server.pem, server.key); a
// client certificate with CN station-7 (client.pem, client.key); expired
// ones from the same keys (server-expired.*, client-expired.*); and a
// second CA (other-ca.pem) with a client certificate of its own
// (client-other.*). False when openssl failed (its output is in
// dir/openssl.log).
bool MakeCertificates(const TempDir& dir);

// The whole file at `path`; empty when it cannot be read.
std::string ReadText(const std::string& path);

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_SERVER_TEST_CERTIFICATES_H_
