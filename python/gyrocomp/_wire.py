"""Conversions from Python values to gyrocomp.v1 request messages."""

from __future__ import annotations

import os
import re
from typing import Any, Iterable, Iterator, Mapping, Optional, Union

import numpy as np

from .errors import InvalidArgument
from .records import Batch, Record, as_records
from .v1 import samples_pb2

Selector = Union[int, str, None]

_VERSION_TEXT = re.compile(r"v?([0-9]+)\Z")


def selector_proto(selector: Selector) -> Optional[samples_pb2.VersionSelector]:
    """The VersionSelector of `selector`; None leaves it unset ("production").

    An int is a version; text is read as the CLI reads it: "3" or "v3" a
    version, "latest" the newest version, anything else an alias name.
    InvalidArgument for empty text, a bool, or a version below 1.
    """
    if selector is None:
        return None
    if isinstance(selector, bool) or not isinstance(selector, (int, str)):
        raise InvalidArgument(f"selector: expected a version number or text, got {selector!r}")
    if isinstance(selector, str):
        if selector == "":
            raise InvalidArgument("selector: empty text")
        if selector == "latest":
            return samples_pb2.VersionSelector(latest=True)
        match = _VERSION_TEXT.match(selector)
        if not match:
            return samples_pb2.VersionSelector(alias=selector)
        selector = int(match.group(1))
    if selector < 1:
        raise InvalidArgument(f"selector: version {selector} (versions start at 1)")
    return samples_pb2.VersionSelector(version=selector)


def option_text(value: Any) -> str:
    """A recipe option as the server reads it: true/false, "5,3", shortest float text."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return ",".join(option_text(v) for v in value)
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    return str(value)


def is_single_source(source: Any) -> bool:
    """True for a source that is one item (a record, path, frame, array, mapping)."""
    return isinstance(source, (Record, str, os.PathLike, Mapping, np.ndarray)) or \
        type(source).__module__.startswith("pandas")


def sample_batches(items: Iterable[Any], batch_samples: int) -> Iterator[samples_pb2.SampleBatch]:
    """SampleBatch messages of `items`, each at most `batch_samples` samples long.

    A Batch item keeps its record_index; any other item is converted with
    as_records() and each of its records starts a new record (the index after
    the last one sent). Items are converted lazily, one at a time.
    """
    index = -1
    for item in items:
        for record in as_records(item):
            index = record.record_index if isinstance(record, Batch) else index + 1
            yield from _split(record, index, batch_samples)


def _split(record: Record, index: int, size: int) -> Iterator[samples_pb2.SampleBatch]:
    for start in range(0, len(record), size):
        part = record.slice(start, start + size)
        batch = samples_pb2.SampleBatch(record_index=index, record_name=record.name)
        batch.t_s.extend(part.t_s)
        batch.bias_hz.extend(part.bias_hz)
        batch.intensity_v.extend(part.intensity_v)
        if part.temperature_c is not None:
            batch.temperature_c.extend(part.temperature_c)
        if part.current_ma is not None:
            batch.current_ma.extend(part.current_ma)
        yield batch
