"""An open Compensate stream: the version serving it and its answers."""

from __future__ import annotations

import threading
from typing import Any, Callable, Dict, Iterable, Iterator, List, Optional, Sequence

import grpc
import numpy as np

from . import _wire
from .errors import Internal, from_rpc_error
from .results import CompensatedBatch, StreamInfo
from .v1 import compensation_pb2


class CompensateStream:
    """Iterates one CompensatedBatch per sent batch, in order.

    Created by Client.compensate(), which returns once the server has opened
    the stream. The requests are read from the source on a gRPC thread while
    the caller iterates, so a live source (a generator waiting for the bench)
    and the answers run concurrently. Iterating raises a gyrocomp.Error for a
    failed stream, or the exception the source raised (after the answers to
    what it had sent).

    Not thread-safe: one consumer iterates. cancel() (or leaving a ``with``
    block) ends the stream early; the server then stops compensating.
    """

    def __init__(self, method: Callable[..., Any], header: compensation_pb2.StreamHeader,
                 items: Iterable[Any], batch_samples: int, timeout_s: Optional[float],
                 metadata: Sequence[tuple]) -> None:
        self._source_error: List[BaseException] = []
        self._lock = threading.Lock()
        self._call = method(self._requests(header, items, batch_samples), timeout=timeout_s,
                            metadata=metadata)
        first = self._next_response()
        if first is None or not first.HasField("opened"):
            self._call.cancel()
            raise Internal("the Compensate stream did not open with StreamOpened")
        self.info: StreamInfo = StreamInfo.from_proto(first.opened)

    def _requests(self, header: compensation_pb2.StreamHeader, items: Iterable[Any],
                  batch_samples: int) -> Iterator[compensation_pb2.CompensateRequest]:
        yield compensation_pb2.CompensateRequest(header=header)
        try:
            for batch in _wire.sample_batches(items, batch_samples):
                yield compensation_pb2.CompensateRequest(batch=batch)
        except Exception as e:  # re-raised to the consumer; the stream half-closes
            with self._lock:
                self._source_error.append(e)

    def _next_response(self) -> Optional[compensation_pb2.CompensateResponse]:
        try:
            return next(self._call)
        except StopIteration:
            return None
        except grpc.RpcError as e:
            raise from_rpc_error(e) from None

    def __iter__(self) -> Iterator[CompensatedBatch]:
        return self

    def __next__(self) -> CompensatedBatch:
        response = self._next_response()
        if response is None:
            with self._lock:
                if self._source_error:
                    raise self._source_error.pop()
            raise StopIteration
        return CompensatedBatch.from_proto(response.batch)

    def collect(self) -> List[CompensatedBatch]:
        """Reads the rest of the stream: one CompensatedBatch per record, concatenated."""
        by_record: Dict[int, List[CompensatedBatch]] = {}
        for batch in self:
            by_record.setdefault(batch.record_index, []).append(batch)
        return [_concatenate(index, parts) for index, parts in by_record.items()]

    def cancel(self) -> None:
        """Ends the stream now; the server stops. Idempotent."""
        self._call.cancel()

    def __enter__(self) -> "CompensateStream":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.cancel()


def _concatenate(index: int, parts: List[CompensatedBatch]) -> CompensatedBatch:
    return CompensatedBatch(
        record_index=index, **{name: np.concatenate([getattr(p, name) for p in parts])
                               for name in ("t_s", "compensated_bias_hz", "predicted_drift_hz",
                                            "flags", "drift_sigma_hz")})
