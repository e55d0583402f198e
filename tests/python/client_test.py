"""gyrocomp.Client against the real gyrocomp-server on TCP loopback, with a
real SQLite registry file: train, compensate (whole records, live batches,
shadow), evaluate, the registry calls, and bad input reaching the caller as
the specific exception with the server's code and message."""

import json
import os
import subprocess
import tempfile
import unittest

import numpy as np
import pandas as pd

import gyrocomp
from server_process import ServerProcess, ServerTestCase, binary, simulate

SERIAL = "GYRO-PY-0001"


class ClientTest(ServerTestCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.train_csvs = [simulate(cls.tmp, SERIAL, "startup", 1),
                          simulate(cls.tmp, SERIAL, "modehop", 2)]
        cls.test_csv = simulate(cls.tmp, SERIAL, "startup", 3)
        cls.progress = []
        cls.first = cls.client.train(SERIAL, cls.train_csvs, on_progress=cls.progress.append,
                                     station_id="py-test", notes="client_test",
                                     set_alias="candidate")

    def test_package_and_stubs_come_from_the_install(self):
        import gyrocomp.v1.compensation_pb2 as stubs
        source = os.environ["GYROCOMP_SOURCE_DIR"]
        for module in (gyrocomp, stubs):
            self.assertIn("site-packages", module.__file__)
            self.assertFalse(os.path.realpath(module.__file__).startswith(source + os.sep))

    def test_train_result(self):
        r = self.first
        self.assertEqual((r.serial, r.version, r.alias_set), (SERIAL, 1, "candidate"))
        self.assertEqual((r.num_records, r.num_samples), (2, 600 + 3600))
        self.assertEqual(len(r.data_fingerprint), 64)
        self.assertTrue(r.architecture and r.recipe and r.layer_sizes)
        self.assertGreater(r.heldout_ratio, 0)
        self.assertGreaterEqual(len(self.progress), 1)
        self.assertIsInstance(self.progress[0], gyrocomp.TrainProgress)
        # The default recipe selects among families: every field of it arrives.
        self.assertTrue(r.candidates)
        self.assertIn(r.selected, [c.recipe for c in r.candidates])
        self.assertTrue(r.selection_reason)
        self.assertIsInstance(r.training_score, gyrocomp.RecordScore)
        self.assertEqual(r.training_score.num_samples, 4200)

    def test_every_record_source_sends_the_same_samples(self):
        # The server's SHA-256 of the samples is the same whatever form they had.
        records = gyrocomp.read_csv(self.train_csvs[0])
        [record] = records
        columns = {c: getattr(record, c) for c in gyrocomp.records.CHANNELS}
        structured = np.rec.fromarrays(list(columns.values()), names=list(columns))
        sources = [self.train_csvs[0], record, pd.DataFrame(columns), columns,
                   np.column_stack(list(columns.values())), structured]
        prints = {self.client.train("GYRO-PY-SOURCES", s, recipe="linear").data_fingerprint
                  for s in sources}
        self.assertEqual(len(prints), 1)
        # The C++ CLI, reading the same CSV file itself, agrees.
        cli = subprocess.run(
            [binary("GYROCOMP_CLI"), "train", "--server", self.server.address, "--serial",
             "GYRO-PY-SOURCES", "--recipe", "linear", "--json", self.train_csvs[0]],
            check=True, capture_output=True, text=True)
        self.assertEqual(json.loads(cli.stdout)["data_fingerprint"], prints.pop())

    def test_recipe_options_and_scale_factor(self):
        r = self.client.train("GYRO-PY-OPTIONS", self.train_csvs[0], recipe="paper",
                              recipe_options={"hidden": [3], "max_epochs": 5, "seed": 7,
                                              "deglitch": False},
                              scale_factor_hz_per_deg_per_h=0.77)
        self.assertEqual(r.architecture, "3x3x1")
        self.assertLessEqual(r.epochs, 5)
        self.assertAlmostEqual(self.client.get_scale_factor("GYRO-PY-OPTIONS").hz_per_deg_per_h,
                               0.77)
        event = self.client.set_scale_factor("GYRO-PY-OPTIONS", arcsec_per_pulse=2.0)
        self.assertAlmostEqual(event.to_hz_per_deg_per_h, 0.5)
        with self.assertRaises(gyrocomp.InvalidArgument):
            self.client.set_scale_factor("GYRO-PY-OPTIONS", hz_per_deg_per_h=-1.0)

    def test_compensate_whole_record(self):
        [record] = gyrocomp.read_csv(self.test_csv)
        with self.client.compensate(SERIAL, self.test_csv, selector="candidate") as stream:
            self.assertEqual((stream.info.version, stream.info.resolved_from),
                             (1, "alias candidate"))
            [out] = stream.collect()
        self.assertEqual(len(out), len(record))
        np.testing.assert_array_equal(out.t_s, record.t_s)
        np.testing.assert_array_equal(out.compensated_bias_hz,
                                      record.bias_hz - out.predicted_drift_hz)
        self.assertEqual(out.flags.dtype, np.uint32)
        self.assertTrue(out.flags[0] & gyrocomp.SampleFlag.WARM_UP)
        expected_sigma = len(record) if stream.info.has_confidence else 0
        self.assertEqual(len(out.drift_sigma_hz), expected_sigma)
        ratio = np.std(out.compensated_bias_hz, ddof=1) / np.std(record.bias_hz, ddof=1)
        self.assertLess(ratio, 1.0)

    def test_live_batches_answer_like_the_whole_record(self):
        [record] = gyrocomp.read_csv(self.test_csv)
        whole = self.client.compensate(SERIAL, [record, record], selector=1).collect()

        def bench():  # a live source: small batches, two records
            for index in (0, 1):
                for start in range(0, len(record), 7):
                    part = record.slice(start, start + 7)
                    yield gyrocomp.Batch(part.t_s, part.bias_hz, part.intensity_v,
                                         part.temperature_c, part.current_ma,
                                         record_index=index)

        answers = list(self.client.compensate(SERIAL, bench(), selector="v1"))
        self.assertEqual([len(a) for a in answers[:3]], [7, 7, 7])
        for index in (0, 1):
            live = [a for a in answers if a.record_index == index]
            self.assertEqual(whole[index].record_index, index)
            for name in ("compensated_bias_hz", "predicted_drift_hz", "flags", "drift_sigma_hz"):
                np.testing.assert_array_equal(np.concatenate([getattr(a, name) for a in live]),
                                              getattr(whole[index], name))
        # A single Batch keeps its record index (the first must be 0).
        stray = gyrocomp.Batch(record.t_s, record.bias_hz, record.intensity_v, record_index=1)
        with self.assertRaisesRegex(gyrocomp.InvalidArgument, "record"):
            self.client.compensate(SERIAL, stray, selector=1).collect()

    def test_shadow(self):
        self.client.train(SERIAL, self.train_csvs, recipe="linear")
        stream = self.client.compensate(SERIAL, self.test_csv, selector="candidate",
                                        shadow="latest")
        self.assertEqual(stream.info.shadow_resolved_from, "latest")
        self.assertGreater(stream.info.shadow_version, 1)
        [out] = stream.collect()
        [comparison] = self.client.compare_models(SERIAL, shadow=stream.info.shadow_version)
        self.assertEqual((comparison.primary_version, comparison.shadow_version),
                         (1, stream.info.shadow_version))
        self.assertEqual(comparison.samples, len(out))
        self.assertAlmostEqual(comparison.std_ratio,
                               comparison.shadow_std_hz / comparison.primary_std_hz)
        self.assertEqual(len(comparison.allan.tau_s), len(comparison.allan.num_diffs))
        with self.assertRaises(gyrocomp.InvalidArgument):
            self.client.compensate(SERIAL, self.test_csv, selector=1, shadow=1)

    def test_evaluate(self):
        result = self.client.evaluate(SERIAL, [self.test_csv, self.train_csvs[1]],
                                      selector="candidate")
        self.assertEqual((result.serial, result.version), (SERIAL, 1))
        self.assertEqual([r.name for r in result.records], [self.test_csv, self.train_csvs[1]])
        overall = result.overall
        self.assertEqual(overall.num_samples, 600 + 3600)
        self.assertAlmostEqual(overall.ratio, overall.std_after_hz / overall.std_before_hz)
        self.assertEqual(len(overall.allan.tau_s), len(overall.allan.adev_after_hz))
        self.assertTrue(np.all(np.diff(overall.allan.tau_s) > 0))
        self.assertIsNotNone(overall.stability_100s_before_hz)
        self.assertIsInstance(overall.noise_after.bias_instability.identified, bool)

    def test_registry(self):
        c = self.client
        serial = "GYRO-PY-REG"
        for _ in range(3):
            c.train(serial, self.train_csvs[0], recipe="linear")
        self.assertIn(serial, [g.serial for g in c.list_gyros()])
        self.assertEqual([m.version for m in c.list_models(serial)], [3, 2, 1])
        self.assertEqual(c.list_models(serial)[0].report["num_records"], 1)
        details = c.get_model(serial, "latest", include_model=True)
        self.assertEqual(details.info.version, 3)
        self.assertGreater(len(details.model), 0)
        self.assertEqual(details.info.model_size_bytes, len(details.model))

        # Compare-and-set alias moves.
        self.assertEqual(c.set_alias(serial, "production", 1, expected_version=0).to_version, 1)
        with self.assertRaises(gyrocomp.FailedPrecondition):
            c.set_alias(serial, "production", 2, expected_version=0)
        move = c.set_alias(serial, "production", 2, expected_version=1)
        self.assertEqual((move.from_version, move.to_version), (1, 2))
        self.assertEqual({(a.alias, a.version) for a in c.list_aliases(serial)},
                         {("production", 2)})
        self.assertEqual([(e.from_version, e.to_version) for e in c.alias_history(serial)],
                         [(0, 1), (1, 2)])
        self.assertEqual(c.get_model(serial).info.version, 2)  # production by default
        self.assertEqual(c.get_model(serial).aliases, ("production",))

        # Delete: refused while an alias points at the version.
        with self.assertRaises(gyrocomp.FailedPrecondition):
            c.delete_model(serial, 2)
        c.delete_model(serial, 3)
        with self.assertRaises(gyrocomp.NotFound):
            c.get_model(serial, 3)

        # Export, then import as the next version.
        exported = c.export_model(serial, 1)
        self.assertTrue(exported.file_name.endswith(".gyroexp"))
        with tempfile.TemporaryDirectory() as tmp:
            path = exported.save(tmp)
            imported = c.import_model(serial, path, set_alias="candidate")
        self.assertEqual((imported.info.version, imported.source_version), (4, 1))
        self.assertEqual(imported.info.data_fingerprint, exported.info.data_fingerprint)
        with self.assertRaises(gyrocomp.DataLoss):
            c.import_model(serial, exported.file[:-5] + b"xxxxx")
        with self.assertRaises(gyrocomp.InvalidArgument):
            c.import_model("GYRO-PY-OTHER", exported.file)

    def test_server_info_and_health(self):
        info = self.client.server_info()
        self.assertEqual(info.registry_backend, "sqlite")
        self.assertTrue(info.version)
        self.assertEqual(self.client.check_health(), "SERVING")
        self.assertEqual(self.client.check_health("gyrocomp.v1.Registry"), "SERVING")
        with self.assertRaises(gyrocomp.NotFound):
            self.client.check_health("no.such.Service")


class BadInputTest(ServerTestCase):
    """Each error reaches the caller as its own exception, code and message."""

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.csv = simulate(cls.tmp, SERIAL, "startup", 1)
        [cls.record] = gyrocomp.read_csv(cls.csv)
        cls.client.train(SERIAL, cls.csv, recipe="linear", set_alias="candidate")

    def poisoned(self, sample):
        bias = self.record.bias_hz.copy()
        bias[sample] = np.nan
        return gyrocomp.Record(self.record.t_s, bias, self.record.intensity_v, name="poisoned")

    def test_train_errors(self):
        with self.assertRaises(gyrocomp.InvalidArgument) as caught:
            self.client.train(SERIAL, [self.csv, self.poisoned(17)], recipe="linear")
        self.assertEqual(caught.exception.code.name, "INVALID_ARGUMENT")
        self.assertIn("record 1", caught.exception.message)
        self.assertIn("sample 17", caught.exception.message)
        with self.assertRaises(gyrocomp.NotFound):
            self.client.train(SERIAL, self.csv, recipe="no-such-recipe")
        with self.assertRaises(gyrocomp.InvalidArgument):
            self.client.train("bad serial", self.csv, recipe="linear")
        with self.assertRaises(gyrocomp.InvalidArgument):
            self.client.train(SERIAL, self.csv, recipe="linear",
                              recipe_options={"max_epochs": "lots"})
        with self.assertRaises(gyrocomp.InvalidArgument):  # local: no records at all
            self.client.train(SERIAL, [], recipe="linear")
        self.assertEqual(len(self.client.list_models(SERIAL)), 1)  # nothing half-written

    def test_progress_callback_cancels(self):
        before = len(self.client.list_models(SERIAL))
        with self.assertRaises(gyrocomp.Cancelled):
            self.client.train(SERIAL, self.csv, on_progress=lambda p: False, sweep=True)
        self.assertEqual(len(self.client.list_models(SERIAL)), before)

    def test_compensate_errors(self):
        with self.assertRaises(gyrocomp.NotFound) as caught:
            self.client.compensate("GYRO-PY-NONE", self.csv)
        self.assertIn("GYRO-PY-NONE", caught.exception.message)
        with self.assertRaises(gyrocomp.NotFound):
            self.client.compensate(SERIAL, self.csv)  # no production alias yet
        with self.assertRaises(gyrocomp.InvalidArgument):
            self.client.compensate(SERIAL, self.csv, selector="")
        with self.assertRaises(FileNotFoundError):  # a single source is read at the call
            self.client.compensate(SERIAL, os.path.join(self.tmp, "none.csv"),
                                   selector="candidate")
        stream = self.client.compensate(SERIAL, self.poisoned(250), selector="candidate")
        with self.assertRaises(gyrocomp.InvalidArgument) as caught:
            list(stream)
        self.assertIn("sample 250", caught.exception.message)

    def test_source_exception_ends_the_stream_and_is_raised(self):
        def failing():
            yield gyrocomp.Batch(self.record.t_s[:50], self.record.bias_hz[:50],
                                 self.record.intensity_v[:50])
            raise RuntimeError("bench disconnected")

        stream = self.client.compensate(SERIAL, failing(), selector="candidate")
        self.assertEqual(len(next(stream)), 50)
        with self.assertRaisesRegex(RuntimeError, "bench disconnected"):
            next(stream)

    def test_evaluate_errors(self):
        with self.assertRaises(gyrocomp.NotFound):
            self.client.evaluate(SERIAL, self.csv, selector=9)
        with self.assertRaises(gyrocomp.InvalidArgument) as caught:
            self.client.evaluate(SERIAL, self.poisoned(3), selector="candidate")
        self.assertIn("sample 3", caught.exception.message)

    def test_unreachable_server(self):
        with ServerProcess() as gone:
            address = gone.address
        with gyrocomp.Client(address, connect_timeout_s=0.5, call_timeout_s=0.5) as client:
            with self.assertRaises(gyrocomp.Unavailable):
                client.compensate(SERIAL, self.csv)
            with self.assertRaises(gyrocomp.DeadlineExceeded):
                client.list_gyros()

    def test_bad_options(self):
        with self.assertRaises(gyrocomp.InvalidArgument):
            gyrocomp.Client("")
        with self.assertRaises(gyrocomp.InvalidArgument):
            gyrocomp.Client(self.server.address, batch_samples=0)
        with self.assertRaises(gyrocomp.InvalidArgument):
            gyrocomp.Client(self.server.address, tls_cert=b"x")


if __name__ == "__main__":
    unittest.main()
