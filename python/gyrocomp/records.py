"""Bench records: what Train, Compensate and Evaluate send.

A :class:`Record` is one bench run as numpy float64 columns of equal length:
``t_s`` (seconds, strictly increasing), ``bias_hz``, ``intensity_v`` and the
optional ``temperature_c`` and ``current_ma``. :func:`as_records` turns what a
test station has at hand into a list of records:

* a :class:`Record`;
* a CSV path (``str`` or ``os.PathLike``), read like the C++ CLI reads it
  (:func:`read_csv`);
* a pandas ``DataFrame``, a mapping of column name to values, or a numpy
  structured array, by column name (``t_s``, ``bias_hz``, ``intensity_v``,
  optional ``temperature_c``, ``current_ma``, and ``record`` to split the rows
  into records, like a CSV file's ``record`` column); other columns are
  ignored;
* a 2-D numpy array of 3 to 5 columns in the order t_s, bias_hz,
  intensity_v[, temperature_c[, current_ma]];
* a list or tuple of any of these.

Local checks are about shape (a missing column, columns of different
lengths, an empty record, a value that is not a number): they raise
:class:`gyrocomp.InvalidArgument` naming the source. Values (NaN, t_s order)
are checked by the server, whose InvalidArgument names record and sample;
CSV files are checked fully here, like the CLI does.
"""

from __future__ import annotations

import dataclasses
import os
import re
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np

from .errors import InvalidArgument

REQUIRED = ("t_s", "bias_hz", "intensity_v")
OPTIONAL = ("temperature_c", "current_ma")
CHANNELS = REQUIRED + OPTIONAL


def _column(values: Any, what: str) -> np.ndarray:
    try:
        array = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise InvalidArgument(f"{what}: not numbers ({e})") from None
    if array.ndim != 1:
        raise InvalidArgument(f"{what}: expected one dimension, got shape {array.shape}")
    return array


@dataclasses.dataclass
class Record:
    """One bench run, column by column (every array the same length n >= 1).

    Attributes:
      t_s: sample times, seconds, strictly increasing.
      bias_hz: measured bias (beat-frequency null), Hz.
      intensity_v: light-intensity monitor output, V.
      temperature_c: block temperature, deg C, or None (not measured).
      current_ma: discharge current, mA, or None (not measured).
      name: used in the server's error messages and scores ("" for none).
    """

    t_s: np.ndarray
    bias_hz: np.ndarray
    intensity_v: np.ndarray
    temperature_c: Optional[np.ndarray] = None
    current_ma: Optional[np.ndarray] = None
    name: str = ""

    def __post_init__(self) -> None:
        label = self.name or "record"
        for channel in CHANNELS:
            value = getattr(self, channel)
            if value is None:
                if channel in REQUIRED:
                    raise InvalidArgument(f"{label}: column '{channel}' is missing")
                continue
            setattr(self, channel, _column(value, f"{label}, column '{channel}'"))
        n = len(self.t_s)
        if n == 0:
            raise InvalidArgument(f"{label}: no samples")
        for channel in CHANNELS[1:]:
            value = getattr(self, channel)
            if value is not None and len(value) != n:
                raise InvalidArgument(
                    f"{label}: column '{channel}' has {len(value)} values, t_s has {n}")

    def __len__(self) -> int:
        return len(self.t_s)

    def slice(self, start: int, stop: int) -> "Record":
        """Samples [start, stop) as a record of the same name (views, no copy)."""
        cut = {c: (None if getattr(self, c) is None else getattr(self, c)[start:stop])
               for c in CHANNELS}
        return Record(name=self.name, **cut)


@dataclasses.dataclass
class Batch(Record):
    """A run of consecutive samples of record ``record_index`` of a stream.

    For live compensation, where a record arrives piece by piece: a batch
    with the current record's index continues it, one with the next index
    starts a new record (the compensation state restarts). ``name`` names the
    record on its first batch.
    """

    record_index: int = 0

    def __post_init__(self) -> None:
        super().__post_init__()
        if isinstance(self.record_index, bool) or not isinstance(self.record_index, int) or \
                not 0 <= self.record_index < 2**32:
            raise InvalidArgument(f"batch: record_index {self.record_index!r} is not in "
                                  "0..2^32-1")


Source = Union[Record, str, "os.PathLike[str]", Mapping[str, Any], np.ndarray, Any]


def as_records(source: Union[Source, Sequence[Source]], name: str = "") -> List[Record]:
    """Converts `source` (see the module docstring) into records, in order.

    `name` names records that carry none (``"dataframe"`` etc. when empty).
    Raises InvalidArgument for a shape problem; OSError when a CSV file
    cannot be read.
    """
    if isinstance(source, Record):
        return [source]
    if isinstance(source, (str, os.PathLike)):
        return read_csv(source)
    if isinstance(source, (list, tuple)):
        out: List[Record] = []
        for item in source:
            out.extend(as_records(item, name))
        return out
    if _is_dataframe(source):
        frame_name = name or str(source.attrs.get("name", "")) or "dataframe"
        columns = {str(c): source[c].to_numpy() for c in source.columns}
        return records_from_columns(columns, frame_name, lambda i: f"{frame_name}, row {i}")
    if isinstance(source, np.ndarray) and source.dtype.names:
        columns = {n: source[n] for n in source.dtype.names}
        label = name or "array"
        return records_from_columns(columns, label, lambda i: f"{label}, row {i}")
    if isinstance(source, np.ndarray):
        array = _column_matrix(source, name or "array")
        columns = {CHANNELS[k]: array[:, k] for k in range(array.shape[1])}
        return [Record(name=name, **columns)]
    if isinstance(source, Mapping):
        label = name or "columns"
        return records_from_columns(dict(source), label, lambda i: f"{label}, row {i}")
    raise InvalidArgument(f"cannot make records of a {type(source).__name__}")


def _is_dataframe(obj: Any) -> bool:
    # Not importing pandas: it is optional.
    return type(obj).__module__.startswith("pandas") and hasattr(obj, "columns")


def _column_matrix(source: Any, label: str) -> np.ndarray:
    try:
        array = np.asarray(source, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise InvalidArgument(f"{label}: not numbers ({e})") from None
    if array.ndim != 2 or not 3 <= array.shape[1] <= 5:
        raise InvalidArgument(
            f"{label}: expected shape (n, 3..5) for columns {', '.join(CHANNELS)}; "
            f"got {array.shape}")
    return array


def records_from_columns(columns: Dict[str, Any], label: str,
                         where: Callable[[int], str]) -> List[Record]:
    """Records of named columns, split by an optional ``record`` column.

    Without ``record`` the columns are one record named `label`; with it the
    rows split into records in order of first appearance, named
    ``"<label>#<id>"``, whose rows must be contiguous. `where(i)` locates row
    i in messages (e.g. "file 'a.csv', line 3"). Columns other than the
    channels and ``record`` are ignored.
    """
    for channel in REQUIRED:
        if channel not in columns:
            raise InvalidArgument(f"{label}: column '{channel}' is missing")
    channels = {c: _column(columns[c], f"{label}, column '{c}'")
                for c in CHANNELS if c in columns}
    n = len(channels["t_s"])
    for c, values in channels.items():
        if len(values) != n:
            raise InvalidArgument(f"{label}: column '{c}' has {len(values)} values, t_s has {n}")
    if n == 0:
        raise InvalidArgument(f"{label}: no samples")
    if "record" not in columns:
        return [Record(name=label, **channels)]
    ids = [str(v).strip() for v in columns["record"]]
    if len(ids) != n:
        raise InvalidArgument(f"{label}: column 'record' has {len(ids)} values, t_s has {n}")
    empty = [i for i, v in enumerate(ids) if not v]
    if empty:
        raise InvalidArgument(f"{where(empty[0])}, column 'record': empty record id")
    out: List[Record] = []
    seen = set()
    start = 0
    for i in range(1, n + 1):
        if i < n and ids[i] == ids[start]:
            continue
        seen.add(ids[start])
        out.append(Record(name=f"{label}#{ids[start]}",
                          **{c: v[start:i] for c, v in channels.items()}))
        if i < n and ids[i] in seen:
            raise InvalidArgument(
                f"{where(i)}, column 'record': record '{ids[i]}' reappears "
                "after another record (its rows must be contiguous)")
        start = i
    return out


# ---------------------------------------------------------------- CSV

# A decimal number as std::from_chars reads it, with an optional leading '+'.
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")


def read_csv(path: Union[str, "os.PathLike[str]"], min_rows: int = 3) -> List[Record]:
    """Reads a CSV sample file the way ``gyrocomp`` (core/data/csv.h) does.

    Header row first (a UTF-8 byte order mark before it is skipped), cells
    separated by ``,`` and trimmed of spaces and tabs, columns in any order:
    t_s, bias_hz, intensity_v required; temperature_c, current_ma and record
    optional; others ignored. Without a ``record`` column the file is one
    record named `path`; with one it splits into records named
    ``"<path>#<id>"`` whose rows are contiguous. Every record has at least
    `min_rows` rows.

    Raises InvalidArgument with a message starting "file '<path>', line <n>"
    and naming the column where one is involved (a missing or repeated
    column, a ragged row, an empty, non-numeric or non-finite cell, t_s not
    strictly increasing, a blank line before more rows, no data rows, a
    record too short); OSError (e.g. FileNotFoundError) when the file cannot
    be read.
    """
    source = os.fspath(path)
    with open(source, "rb") as f:
        data = f.read()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InvalidArgument(f"file '{source}': not UTF-8 text ({e})") from None
    return parse_csv(text, source, min_rows)


def parse_csv(text: str, source: str, min_rows: int = 3) -> List[Record]:
    """read_csv() of text already in memory; `source` names it in messages."""
    prefix = f"file '{source}'"
    if text.startswith("\ufeff"):
        text = text[1:]
    lines = text.split("\n")
    lines = [line[:-1] if line.endswith("\r") else line for line in lines]
    while lines and lines[-1] == "":
        lines.pop()
    if not lines or not lines[0].strip(" \t"):
        raise InvalidArgument(f"{prefix}, line 1: no header row")
    header = [cell.strip(" \t") for cell in lines[0].split(",")]
    known = CHANNELS + ("record",)
    index: Dict[str, int] = {}
    for k, name in enumerate(header):
        if name in known:
            if name in index:
                raise InvalidArgument(f"{prefix}, line 1, column '{name}': given twice")
            index[name] = k
    for name in REQUIRED:
        if name not in index:
            raise InvalidArgument(f"{prefix}, line 1: required column '{name}' is missing")
    rows = lines[1:]
    if not rows:
        raise InvalidArgument(f"{prefix}, line 1: no data rows")
    values = {c: np.empty(len(rows)) for c in CHANNELS if c in index}
    ids: List[str] = []
    for r, line in enumerate(rows):
        where = f"{prefix}, line {r + 2}"
        if line.strip(" \t") == "":
            raise InvalidArgument(f"{where}: blank line before more rows")
        cells = line.split(",")
        if len(cells) != len(header):
            raise InvalidArgument(f"{where}: {len(cells)} cells, the header has {len(header)}")
        for c, array in values.items():
            cell = cells[index[c]].strip(" \t")
            array[r] = _parse_number(cell, f"{where}, column '{c}'")
        if "record" in index:
            ids.append(cells[index["record"]].strip(" \t"))
    columns: Dict[str, Any] = dict(values)
    if "record" in index:
        columns["record"] = ids
    records = records_from_columns(columns, source, lambda i: f"{prefix}, line {i + 2}")
    line = 2  # of each record's first row
    for record in records:
        n = len(record)
        bad = np.nonzero(np.diff(record.t_s) <= 0)[0]
        if bad.size:
            raise InvalidArgument(f"{prefix}, line {line + bad[0] + 1}, column 't_s': "
                                  "t_s does not strictly increase")
        if n < max(min_rows, 1):
            raise InvalidArgument(f"{prefix}, line {line + n - 1}: record '{record.name}' has "
                                  f"{n} rows, at least {max(min_rows, 1)} are needed")
        line += n
    return records


def _parse_number(cell: str, where: str) -> float:
    if cell == "":
        raise InvalidArgument(f"{where}: empty cell")
    if not _NUMBER.match(cell):
        raise InvalidArgument(f"{where}: cell '{cell}' is not a number")
    value = float(cell)
    if not np.isfinite(value):
        raise InvalidArgument(f"{where}: cell '{cell}' is out of double range")
    return value
