"""gyrocomp.records without a server: CSV files as the C++ CLI reads them,
DataFrames, mappings and arrays, and the local errors (InvalidArgument naming
file, line and column)."""

import os
import tempfile
import unittest

import numpy as np
import pandas as pd

import gyrocomp

CSV = "t_s,bias_hz,intensity_v\n0,0.5,2.0\n1,0.6,2.1\n2,0.7,2.2\n"


class CsvTest(unittest.TestCase):
    def assertInvalid(self, text, message, min_rows=3):
        with self.assertRaises(gyrocomp.InvalidArgument) as caught:
            gyrocomp.parse_csv(text, "a.csv", min_rows)
        self.assertEqual(caught.exception.message, message)
        self.assertEqual(caught.exception.code.name, "INVALID_ARGUMENT")

    def test_reads_required_and_optional_columns_in_any_order(self):
        text = ("\ufeff extra , intensity_v,t_s ,bias_hz,current_ma,temperature_c\r\n"
                "x,2.0,0,+0.5,1.5,22\r\n y ,2.1,1,0.6,1.5,22.5\r\nz,2.2,2,7e-1,1.4,23\r\n\r\n")
        [record] = gyrocomp.parse_csv(text, "a.csv")
        self.assertEqual(record.name, "a.csv")
        np.testing.assert_array_equal(record.t_s, [0, 1, 2])
        np.testing.assert_array_equal(record.bias_hz, [0.5, 0.6, 0.7])
        np.testing.assert_array_equal(record.intensity_v, [2.0, 2.1, 2.2])
        np.testing.assert_array_equal(record.temperature_c, [22, 22.5, 23])
        np.testing.assert_array_equal(record.current_ma, [1.5, 1.5, 1.4])

    def test_record_column_splits_records_in_order(self):
        text = "t_s,bias_hz,intensity_v,record\n" + "".join(
            f"{t},0.{t},2,{rid}\n" for rid, ts in (("b", range(3)), ("a", range(4)))
            for t in ts)
        records = gyrocomp.parse_csv(text, "a.csv")
        self.assertEqual([r.name for r in records], ["a.csv#b", "a.csv#a"])
        self.assertEqual([len(r) for r in records], [3, 4])
        self.assertIsNone(records[0].temperature_c)

    def test_errors_name_line_and_column(self):
        split = "t_s,bias_hz,intensity_v,record\n0,1,2,a\n1,1,2,b\n2,1,2,a\n"
        cases = [
            ("", 3, "file 'a.csv', line 1: no header row"),
            ("t_s,bias_hz\n0,1\n", 3,
             "file 'a.csv', line 1: required column 'intensity_v' is missing"),
            ("t_s,bias_hz,intensity_v,t_s\n", 3, "file 'a.csv', line 1, column 't_s': given twice"),
            ("t_s,bias_hz,intensity_v\n", 3, "file 'a.csv', line 1: no data rows"),
            (CSV.replace("0.6,2.1", "0.6"), 3, "file 'a.csv', line 3: 2 cells, the header has 3"),
            (CSV.replace("0.6", "x"), 3,
             "file 'a.csv', line 3, column 'bias_hz': cell 'x' is not a number"),
            (CSV.replace("0.6", "nan"), 3,
             "file 'a.csv', line 3, column 'bias_hz': cell 'nan' is not a number"),
            (CSV.replace("0.6", "1e999"), 3,
             "file 'a.csv', line 3, column 'bias_hz': cell '1e999' is out of double range"),
            (CSV.replace("0.6", ""), 3, "file 'a.csv', line 3, column 'bias_hz': empty cell"),
            (CSV.replace("2,0.7", "1,0.7"), 3,
             "file 'a.csv', line 4, column 't_s': t_s does not strictly increase"),
            (CSV.replace("\n1,", "\n\n1,"), 3, "file 'a.csv', line 3: blank line before more rows"),
            (CSV, 4, "file 'a.csv', line 4: record 'a.csv' has 3 rows, at least 4 are needed"),
            (split, 1, "file 'a.csv', line 4, column 'record': record 'a' reappears after "
             "another record (its rows must be contiguous)"),
        ]
        for text, min_rows, message in cases:
            with self.subTest(message=message):
                self.assertInvalid(text, message, min_rows)

    def test_read_csv_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "run.csv")
            with open(path, "w") as f:
                f.write(CSV)
            [record] = gyrocomp.read_csv(path)
            self.assertEqual(record.name, path)
            with self.assertRaises(FileNotFoundError):
                gyrocomp.read_csv(os.path.join(tmp, "missing.csv"))


class AsRecordsTest(unittest.TestCase):
    def test_sources_give_the_same_record(self):
        [expected] = gyrocomp.parse_csv(CSV, "a.csv")
        columns = {"t_s": [0, 1, 2], "bias_hz": [0.5, 0.6, 0.7], "intensity_v": [2.0, 2.1, 2.2]}
        structured = np.array(list(zip(*columns.values())),
                              dtype=[("t_s", "f8"), ("bias_hz", "f8"), ("intensity_v", "f8")])
        sources = [columns, pd.DataFrame(columns), structured,
                   np.array(list(zip(*columns.values()))), expected]
        for source in sources:
            [record] = gyrocomp.as_records(source)
            for channel in ("t_s", "bias_hz", "intensity_v"):
                np.testing.assert_array_equal(getattr(record, channel),
                                              getattr(expected, channel))

    def test_dataframe_record_column_and_lists(self):
        frame = pd.DataFrame({"t_s": [0, 1, 2, 0, 1], "bias_hz": [1.0] * 5,
                              "intensity_v": [2.0] * 5, "record": [7, 7, 7, 8, 8],
                              "comment": ["x"] * 5})
        frame.attrs["name"] = "bench"
        records = gyrocomp.as_records([frame, gyrocomp.parse_csv(CSV, "a.csv")])
        self.assertEqual([r.name for r in records], ["bench#7", "bench#8", "a.csv"])
        self.assertEqual([len(r) for r in records], [3, 2, 3])

    def test_shape_errors(self):
        with self.assertRaisesRegex(gyrocomp.InvalidArgument, "column 'intensity_v' is missing"):
            gyrocomp.as_records(pd.DataFrame({"t_s": [0.0], "bias_hz": [1.0]}))
        with self.assertRaisesRegex(gyrocomp.InvalidArgument, "'bias_hz' has 1 values, t_s has 2"):
            gyrocomp.Record(t_s=[0, 1], bias_hz=[1], intensity_v=[2, 2])
        with self.assertRaisesRegex(gyrocomp.InvalidArgument, r"shape \(n, 3..5\)"):
            gyrocomp.as_records(np.zeros((4, 2)))
        with self.assertRaisesRegex(gyrocomp.InvalidArgument, "no samples"):
            gyrocomp.Record(t_s=[], bias_hz=[], intensity_v=[])
        with self.assertRaisesRegex(gyrocomp.InvalidArgument, "not numbers"):
            gyrocomp.Record(t_s=["a"], bias_hz=[1], intensity_v=[2])
        with self.assertRaisesRegex(gyrocomp.InvalidArgument, "record_index -1"):
            gyrocomp.Batch(t_s=[0], bias_hz=[1], intensity_v=[2], record_index=-1)
        self.assertIsInstance(gyrocomp.InvalidArgument("x"), ValueError)


if __name__ == "__main__":
    unittest.main()
