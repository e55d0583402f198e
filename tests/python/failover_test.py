"""gyrocomp.Client over several addresses ("ipv4:a:p,b:p", gRPC's pick_first):
with the first server down it works through the second, and when the server
it is talking to stops or crashes, the next calls go to the other one. Two real
gyrocomp-server processes on TCP loopback, each with its own SQLite registry,
so which one answered shows in what it lists."""

import socket
import tempfile
import threading
import unittest

import gyrocomp
from server_process import ServerProcess, simulate

ON_A = "GYRO-PY-FAIL-A"
ON_B = "GYRO-PY-FAIL-B"


def dead_port() -> int:
    """A loopback port nothing listens on (bound once, then released)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def port_of(server: ServerProcess) -> str:
    return server.address.rsplit(":", 1)[1]


class FailoverTest(unittest.TestCase):
    def setUp(self):
        scratch = tempfile.TemporaryDirectory()
        self.addCleanup(scratch.cleanup)
        self.tmp = scratch.name
        self.a = ServerProcess()
        self.addCleanup(self.a.stop)
        self.b = ServerProcess()
        self.addCleanup(self.b.stop)
        self.record = simulate(self.tmp, ON_B, "startup", 7, duration_s=600)
        for server, serial in ((self.a, ON_A), (self.b, ON_B)):
            with gyrocomp.Client(server.address) as one:
                one.train(serial, [simulate(self.tmp, serial, "startup", 1, duration_s=600)],
                          recipe="linear", set_alias="production")

    def serials(self, client: gyrocomp.Client):
        return [g.serial for g in client.list_gyros()]

    def test_a_dead_first_address_is_passed_over(self):
        target = f"ipv4:127.0.0.1:{dead_port()},127.0.0.1:{port_of(self.b)}"
        with gyrocomp.Client(target, connect_timeout_s=10) as client:
            self.assertEqual(self.serials(client), [ON_B])
            [out] = client.compensate(ON_B, self.record).collect()
            self.assertEqual(len(out.compensated_bias_hz), 600)

    def check_move(self, end_a) -> None:
        target = f"ipv4:127.0.0.1:{port_of(self.a)},127.0.0.1:{port_of(self.b)}"
        with gyrocomp.Client(target, connect_timeout_s=10, call_timeout_s=20) as client:
            self.assertEqual(self.serials(client), [ON_A])  # the first address answers
            end_a()
            # The next read-only call reaches B.
            self.assertEqual(self.serials(client), [ON_B])
            # A new stream opens on B, and B's model answers it in full.
            with client.compensate(ON_B, self.record) as stream:
                self.assertEqual(stream.info.serial, ON_B)
                [out] = stream.collect()
            self.assertEqual(len(out.compensated_bias_hz), 600)

    def test_calls_move_to_the_other_server_when_one_stops(self):
        self.check_move(self.a.stop)

    def test_calls_move_to_the_other_server_when_one_crashes(self):
        self.check_move(self.a.kill)

    def test_a_stream_on_the_crashed_server_ends_with_unavailable(self):
        [record] = gyrocomp.read_csv(self.record)
        crashed = threading.Event()

        def bench():
            yield record
            crashed.wait(timeout=30)
            yield record

        target = f"ipv4:127.0.0.1:{port_of(self.a)},127.0.0.1:{port_of(self.b)}"
        with gyrocomp.Client(target, connect_timeout_s=10) as client:
            stream = client.compensate(ON_A, bench())
            answers = iter(stream)
            self.assertEqual(next(answers).record_index, 0)
            self.a.kill()
            crashed.set()
            with self.assertRaises(gyrocomp.Unavailable):
                for _ in answers:
                    pass
            # The caller reopens it, on B now.
            [out] = client.compensate(ON_B, record).collect()
            self.assertEqual(len(out.compensated_bias_hz), 600)


if __name__ == "__main__":
    unittest.main()
