"""gyrocomp.Client's drift alarms against the real gyrocomp-server: a gyro
that drifts 40 % more than its model predicts is alarmed to a watch_alarms
stream with its evidence, list_alarms has it under the same id, and a watch
of another prefix and a navigation token see nothing."""

import threading
import unittest

import gyrocomp
from server_process import NAVIGATION, STATION, TOKENS, ServerTestCase, simulate

SERIAL = "AGEING-PY-01"


class AlarmsTest(ServerTestCase):
    tokens = TOKENS

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.station = gyrocomp.Client(cls.server.address, token=STATION)
        train = [simulate(cls.tmp, SERIAL, "startup", seed, duration_s=3600) for seed in (1, 2, 3)]
        cls.station.train(SERIAL, train, set_alias="candidate")
        # An aged gyro: the same start-up with 40 % more of the drift the
        # model predicts for it (its bias-intensity coupling has grown).
        [record] = gyrocomp.read_csv(simulate(cls.tmp, SERIAL, "startup", 7, duration_s=3600))
        [fresh] = cls.station.compensate(SERIAL, record, selector="candidate").collect()
        cls.aged = gyrocomp.Record(t_s=record.t_s, bias_hz=record.bias_hz
                                   + 0.4 * fresh.predicted_drift_hz,
                                   intensity_v=record.intensity_v, name="aged")

    @classmethod
    def tearDownClass(cls):
        cls.station.close()
        super().tearDownClass()

    def watch(self, prefix):
        """A watch read on a thread; returns (watch, alarms list, thread)."""
        watch = self.station.watch_alarms(prefix)
        seen = []
        errors = []

        def read():
            try:
                for alarm in watch:
                    seen.append(alarm)
            except gyrocomp.Error as e:
                errors.append(e)

        thread = threading.Thread(target=read, daemon=True)
        thread.start()
        self.addCleanup(watch.cancel)
        return watch, seen, errors, thread

    def test_aged_gyro_is_alarmed_to_the_watch_and_listed(self):
        watch, seen, errors, thread = self.watch("AGEING-")
        _, other, _, other_thread = self.watch("OTHER-")
        # The watches reach the server before the alarm is raised.
        self.assertEqual(self.station.check_health(), "SERVING")
        threading.Event().wait(0.3)
        [out] = self.station.compensate(SERIAL, self.aged, selector="candidate").collect()
        self.assertEqual(len(out), len(self.aged.t_s))
        for _ in range(200):
            if seen:
                break
            threading.Event().wait(0.05)
        watch.cancel()
        thread.join(10)
        self.assertFalse(errors, errors)
        self.assertGreaterEqual(len(seen), 1)
        alarm = seen[0]
        self.assertIsInstance(alarm, gyrocomp.DriftAlarm)
        self.assertTrue(alarm.raised)
        self.assertEqual((alarm.serial, alarm.version), (SERIAL, 1))
        self.assertGreater(alarm.id, 0)
        self.assertGreater(alarm.gain, alarm.tolerance)
        self.assertGreaterEqual(alarm.z, alarm.threshold)
        self.assertLess(alarm.window_start_t_s, alarm.window_end_t_s)
        self.assertTrue(alarm.peer)

        listed = self.station.list_alarms(SERIAL, limit=10)
        self.assertIn(alarm.id, [a.id for a in listed])
        [same] = [a for a in listed if a.id == alarm.id]
        self.assertEqual(same.gain, alarm.gain)
        self.assertEqual(self.station.list_alarms("OTHER-"), [])
        self.assertEqual(other, [])
        self.assertTrue(other_thread.is_alive())  # open until its cleanup cancels it

    def test_bad_requests_and_roles(self):
        with self.assertRaises(gyrocomp.InvalidArgument) as caught:
            self.station.list_alarms(limit=5000)
        self.assertIn("5000", caught.exception.message)
        with gyrocomp.Client(self.server.address, token=NAVIGATION) as navigation:
            with self.assertRaises(gyrocomp.PermissionDenied):
                navigation.list_alarms()
            with self.assertRaises(gyrocomp.PermissionDenied):
                next(iter(navigation.watch_alarms()))


if __name__ == "__main__":
    unittest.main()
