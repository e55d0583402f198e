"""gyrocomp.Client against a gyrocomp-server with a tokens file: the bearer
token reaches the server, and a missing, unknown or under-privileged token is
Unauthenticated / PermissionDenied with the server's message."""

import unittest

import gyrocomp
from server_process import ADMIN, NAVIGATION, STATION, TOKENS, ServerTestCase, simulate

SERIAL = "GYRO-PY-TOKENS"


class TokensTest(ServerTestCase):
    tokens = TOKENS

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.csv = simulate(cls.tmp, SERIAL, "startup", 1)

    def client_with(self, token):
        client = gyrocomp.Client(self.server.address, token=token)
        self.addCleanup(client.close)
        return client

    def test_missing_or_unknown_token(self):
        for token in (None, "not-a-token-0123456789abcdef"):
            with self.assertRaises(gyrocomp.Unauthenticated) as caught:
                self.client_with(token).list_gyros()
            self.assertEqual(caught.exception.code.name, "UNAUTHENTICATED")
            self.assertTrue(caught.exception.message)
        # Health needs no token.
        self.assertEqual(self.client_with(None).check_health(), "SERVING")

    def test_roles(self):
        station, navigation, admin = (self.client_with(t) for t in (STATION, NAVIGATION, ADMIN))
        result = station.train(SERIAL, self.csv, recipe="linear", set_alias="candidate")
        with self.assertRaises(gyrocomp.PermissionDenied):
            station.train(SERIAL, self.csv, recipe="linear", set_alias="production")
        with self.assertRaises(gyrocomp.PermissionDenied):
            station.set_alias(SERIAL, "production", result.version)
        with self.assertRaises(gyrocomp.PermissionDenied):
            navigation.train(SERIAL, self.csv, recipe="linear")
        with self.assertRaises(gyrocomp.PermissionDenied):
            navigation.delete_model(SERIAL, result.version)

        admin.set_alias(SERIAL, "production", result.version)
        self.assertEqual(admin.alias_history(SERIAL, "production")[-1].actor, "calibration")
        [out] = navigation.compensate(SERIAL, self.csv).collect()
        self.assertEqual(len(out), 600)
        self.assertTrue(navigation.export_model(SERIAL).file)


if __name__ == "__main__":
    unittest.main()
