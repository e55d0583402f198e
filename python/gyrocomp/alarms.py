"""An open WatchAlarms stream: drift alarms as the fleet raises them."""

from __future__ import annotations

from typing import Any, Iterator

import grpc

from .errors import Cancelled, from_rpc_error
from .results import DriftAlarm


class AlarmWatch:
    """Iterates DriftAlarm as the servers raise or clear them.

    Created by Client.watch_alarms(). The stream stays open until cancel()
    (or leaving a ``with`` block), after which iterating stops; a stream the
    server ends raises a gyrocomp.Error (Unavailable when it stops).
    Iterating blocks until the next alarm. Not thread-safe for iteration,
    but cancel() may be called from any thread.
    """

    def __init__(self, call: Any) -> None:
        self._call = call
        self._cancelled = False

    def __iter__(self) -> Iterator[DriftAlarm]:
        return self

    def __next__(self) -> DriftAlarm:
        try:
            return DriftAlarm.from_proto(next(self._call))
        except StopIteration:
            raise
        except grpc.RpcError as e:
            error = from_rpc_error(e)
            if self._cancelled and isinstance(error, Cancelled):
                raise StopIteration from None
            raise error from None

    def cancel(self) -> None:
        """Ends the watch; a blocked iteration stops. Idempotent."""
        self._cancelled = True
        self._call.cancel()

    def __enter__(self) -> "AlarmWatch":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.cancel()
