"""Errors of the gyrocomp client: one exception class per gRPC status code.

Every failed call raises an :class:`Error` carrying the status code and the
server's message unchanged, e.g. ``InvalidArgument`` with "record 2, sample
118: intensity_v is NaN". Catch :class:`Error` for every failure, or a
subclass for one code. Client-side failures use the same codes: a bad local
record or CSV file is :class:`InvalidArgument` (also a ``ValueError``), no
reachable server :class:`Unavailable`, a passed deadline
:class:`DeadlineExceeded`, a training the progress callback stopped
:class:`Cancelled`.
"""

from __future__ import annotations

from typing import Dict, Optional, Type

import grpc


class Error(Exception):
    """A failed gyrocomp call.

    Attributes:
      code: the gRPC status code (``grpc.StatusCode``).
      message: the server's (or the client's) message, verbatim.
    """

    code: grpc.StatusCode = grpc.StatusCode.UNKNOWN

    def __init__(self, message: str, code: Optional[grpc.StatusCode] = None) -> None:
        super().__init__(message)
        if code is not None:
            self.code = code
        self.message = message

    def __str__(self) -> str:
        return f"{self.code.name}: {self.message}"


class Cancelled(Error):
    code = grpc.StatusCode.CANCELLED


class InvalidArgument(Error, ValueError):
    code = grpc.StatusCode.INVALID_ARGUMENT


class DeadlineExceeded(Error, TimeoutError):
    code = grpc.StatusCode.DEADLINE_EXCEEDED


class NotFound(Error, LookupError):
    code = grpc.StatusCode.NOT_FOUND


class AlreadyExists(Error):
    code = grpc.StatusCode.ALREADY_EXISTS


class PermissionDenied(Error):
    code = grpc.StatusCode.PERMISSION_DENIED


class ResourceExhausted(Error):
    code = grpc.StatusCode.RESOURCE_EXHAUSTED


class FailedPrecondition(Error):
    code = grpc.StatusCode.FAILED_PRECONDITION


class Aborted(Error):
    code = grpc.StatusCode.ABORTED


class Internal(Error):
    code = grpc.StatusCode.INTERNAL


class Unavailable(Error, ConnectionError):
    code = grpc.StatusCode.UNAVAILABLE


class DataLoss(Error):
    code = grpc.StatusCode.DATA_LOSS


class Unauthenticated(Error):
    code = grpc.StatusCode.UNAUTHENTICATED


_BY_CODE: Dict[grpc.StatusCode, Type[Error]] = {
    cls.code: cls
    for cls in (Cancelled, InvalidArgument, DeadlineExceeded, NotFound, AlreadyExists,
                PermissionDenied, ResourceExhausted, FailedPrecondition, Aborted, Internal,
                Unavailable, DataLoss, Unauthenticated)
}


def error_for(code: grpc.StatusCode, message: str) -> Error:
    """The Error subclass of `code` (plain Error for the others), with `message`."""
    cls = _BY_CODE.get(code)
    return cls(message) if cls is not None else Error(message, code)


def from_rpc_error(error: grpc.RpcError) -> Error:
    """Converts a grpc.RpcError (a grpc.Call) into the matching Error."""
    code = error.code() if hasattr(error, "code") else grpc.StatusCode.UNKNOWN
    details = error.details() if hasattr(error, "details") else str(error)
    return error_for(code or grpc.StatusCode.UNKNOWN, details or "")
