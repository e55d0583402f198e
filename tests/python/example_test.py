"""python/examples/station.py, the example docs/PYTHON.md shows, runs against
the real server with the installed package and does what it says."""

import os
import subprocess
import sys
import tempfile
import unittest

from server_process import ServerProcess, simulate

SERIAL = "GYRO-PY-EXAMPLE"


class StationExampleTest(unittest.TestCase):
    def test_station_example(self):
        with ServerProcess() as server, tempfile.TemporaryDirectory() as tmp:
            training = [simulate(tmp, SERIAL, "startup", 1), simulate(tmp, SERIAL, "modehop", 2),
                        simulate(tmp, SERIAL, "current", 3)]
            live = simulate(tmp, SERIAL, "startup", 4)
            run = subprocess.run(
                [sys.executable, os.path.join(os.environ["GYROCOMP_EXAMPLES"], "station.py"),
                 "--server", server.address, "--serial", SERIAL, "--live", live, *training],
                capture_output=True, text=True, timeout=300)
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertIn(f"trained {SERIAL} version 1", run.stdout)
            self.assertIn("compensating with version 1 (alias candidate)", run.stdout)
            self.assertIn("compensated 600 samples", run.stdout)
            self.assertIn("evaluated: std", run.stdout)

            # A failure prints the code and the server's message, exit status 1.
            run = subprocess.run(
                [sys.executable, os.path.join(os.environ["GYROCOMP_EXAMPLES"], "station.py"),
                 "--server", server.address, "--serial", "bad serial", "--live", live,
                 training[0]], capture_output=True, text=True, timeout=300)
            self.assertEqual(run.returncode, 1)
            self.assertIn("station: INVALID_ARGUMENT: ", run.stderr)


if __name__ == "__main__":
    unittest.main()
