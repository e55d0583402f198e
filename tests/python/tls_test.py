"""gyrocomp.Client over TLS to a gyrocomp-server with a certificate: tls_ca
as a path or PEM bytes, tls_server_name, and the handshakes that must fail."""

import os
import subprocess
import tempfile
import unittest

import gyrocomp
from server_process import ServerProcess, simulate

SERIAL = "GYRO-PY-TLS"


class TlsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.certs = tempfile.TemporaryDirectory()
        cls.addClassCleanup(cls.certs.cleanup)
        d = cls.certs.name
        cls.cert, key = os.path.join(d, "server.pem"), os.path.join(d, "server.key")
        # A self-signed certificate (its own root) for the name gyro.lab only.
        subprocess.run(["openssl", "req", "-x509", "-newkey", "ec", "-pkeyopt",
                        "ec_paramgen_curve:prime256v1", "-nodes", "-keyout", key, "-out",
                        cls.cert, "-days", "2", "-subj", "/CN=gyro.lab", "-addext",
                        "subjectAltName=DNS:gyro.lab"], check=True, capture_output=True)
        os.chmod(key, 0o600)
        cls.server = ServerProcess(extra_args=["--tls-cert", cls.cert, "--tls-key", key])
        cls.addClassCleanup(cls.server.stop)
        cls.csv = simulate(d, SERIAL, "startup", 1)

    def test_trusted_certificate(self):
        with open(self.cert, "rb") as f:
            pem = f.read()
        for ca in (self.cert, pem):
            with gyrocomp.Client(self.server.address, tls_ca=ca,
                                 tls_server_name="gyro.lab") as client:
                self.assertEqual(client.check_health(), "SERVING")
        with gyrocomp.Client(self.server.address, tls_ca=self.cert,
                             tls_server_name="gyro.lab") as client:
            result = client.train(SERIAL, self.csv, recipe="linear", set_alias="candidate")
            [out] = client.compensate(SERIAL, self.csv, selector="candidate").collect()
            self.assertEqual((result.version, len(out)), (1, 600))

    def test_failed_handshakes(self):
        # Wrong name, no trusted root, plaintext against TLS: no server answers.
        for options in ({"tls_ca": self.cert}, {"tls_server_name": "gyro.lab"}, {}):
            with self.subTest(options=options):
                with gyrocomp.Client(self.server.address, connect_timeout_s=1,
                                     **options) as client:
                    with self.assertRaises(gyrocomp.Unavailable):
                        client.compensate(SERIAL, self.csv)

    def test_unreadable_ca_file(self):
        with self.assertRaisesRegex(gyrocomp.InvalidArgument, "tls_ca: cannot read"):
            gyrocomp.Client(self.server.address, tls_ca=os.path.join(self.certs.name, "none"))


if __name__ == "__main__":
    unittest.main()
