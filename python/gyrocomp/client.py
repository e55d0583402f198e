"""The client of gyrocomp-server: Compensation and Registry calls over gRPC."""

from __future__ import annotations

import json
import os
from typing import Any, Callable, Dict, Iterator, List, Mapping, Optional, Union

import grpc

from . import _wire
from .errors import Cancelled, Internal, InvalidArgument, Unavailable, from_rpc_error
from .records import as_records
from .alarms import AlarmWatch
from .results import (AliasEvent, AliasInfo, DriftAlarm, EvaluateResult, ExportedModel,
                      GyroSummary, ImportResult, ModelComparison, ModelDetails, ModelInfo,
                      ScaleFactor, ScaleFactorEvent, ServerInfo, TrainProgress, TrainResult)
from .stream import CompensateStream
from .v1 import (compensation_pb2, compensation_pb2_grpc, monitoring_pb2, monitoring_pb2_grpc,
                 registry_pb2, registry_pb2_grpc, server_info_pb2, server_info_pb2_grpc)

Selector = _wire.Selector
PathOrPem = Union[str, bytes, "os.PathLike[str]"]

# The calls that change nothing and may be repeated when the server is
# UNAVAILABLE (client/client_options.h, RetryPolicy).
_RETRIED = {
    "gyrocomp.v1.Registry": ("ListGyros", "ListModels", "GetModel", "ListAliases",
                             "AliasHistory", "ExportModel", "GetScaleFactor", "CompareModels"),
    "gyrocomp.v1.ServerInfo": ("GetServerInfo",),
    "gyrocomp.v1.Monitoring": ("ListAlarms",),
    "grpc.health.v1.Health": ("Check",),
}

_HEALTH = {0: "UNKNOWN", 1: "SERVING", 2: "NOT_SERVING", 3: "SERVICE_UNKNOWN"}


def _pem(value: Optional[PathOrPem], what: str) -> Optional[bytes]:
    """PEM bytes as given, or read from a path (str or PathLike)."""
    if value is None or isinstance(value, bytes):
        return value
    try:
        with open(os.fspath(value), "rb") as f:
            return f.read()
    except OSError as e:
        raise InvalidArgument(f"{what}: cannot read '{os.fspath(value)}': {e.strerror}") from None


def _positive(value: Optional[float], name: str, allow_none: bool = False) -> None:
    if value is None and allow_none:
        return
    if value is None or not value > 0:
        raise InvalidArgument(f"{name} must be > 0, got {value!r}")


class Client:
    """A connection to one gyrocomp-server (or a gRPC target of several).

    Errors: every call raises a :class:`gyrocomp.Error` subclass carrying the
    server's status code and message (the codes each call can return are in
    proto/gyrocomp/v1/*.proto); no reachable server within
    `connect_timeout_s` is Unavailable for Train, Compensate and Evaluate,
    and DeadlineExceeded for a unary call after call_timeout_s.

    Read-only calls (list_*, get_model, alias_history, export_model,
    get_scale_factor, server_info, check_health) are retried by gRPC on
    UNAVAILABLE, `retry_attempts` attempts in all with backoff from 0.25 s up
    to 5 s; calls that change the registry and Train run once.

    Thread safety: one Client may be used from several threads at once;
    each stream belongs to its caller. Use it as a context manager, or call
    close(), to release the channel.
    """

    def __init__(self, address: str, token: Optional[str] = None, *,
                 tls_ca: Optional[PathOrPem] = None, tls_cert: Optional[PathOrPem] = None,
                 tls_key: Optional[PathOrPem] = None, tls: bool = False,
                 tls_server_name: str = "", call_timeout_s: float = 30.0,
                 evaluate_timeout_s: float = 1800.0, train_timeout_s: Optional[float] = None,
                 connect_timeout_s: float = 20.0, retry_attempts: int = 5,
                 keepalive_time_s: float = 330.0, keepalive_timeout_s: float = 10.0,
                 batch_samples: int = 8192,
                 max_receive_message_bytes: int = 64 << 20) -> None:
        """Creates the channel; does not connect (the first call does).

        Args:
          address: gRPC target, e.g. "127.0.0.1:50051", "dns:///gyro.lab:50051",
            "ipv4:10.0.0.1:50051,10.0.0.2:50051", "unix:/run/gyrocomp.sock".
          token: bearer token sent as "authorization: Bearer <token>" on every
            call; None sends none.
          tls_ca: PEM roots that sign the server's certificate (a path or the
            PEM bytes). Any tls_* argument, or tls=True, makes the channel TLS
            (tls=True alone: the system's roots); otherwise it is plaintext.
          tls_cert, tls_key: client certificate chain and key for mutual TLS;
            both or neither.
          tls_server_name: name to check the server certificate against
            instead of the address's host.
          call_timeout_s: deadline of each unary call, retries included.
          evaluate_timeout_s: deadline of an Evaluate call.
          train_timeout_s: deadline of a Train call; None: none (stop it from
            on_progress instead).
          connect_timeout_s: how long Train, Compensate and Evaluate wait for a
            server to answer before they fail with Unavailable (unary calls
            wait for one up to their own deadline, call_timeout_s).
          retry_attempts: attempts of a read-only call on UNAVAILABLE (1: no
            retries; gRPC caps it at 5).
          keepalive_time_s, keepalive_timeout_s: HTTP/2 pings while a call is
            open, so a dead peer is noticed within time + timeout (the
            default respects the server's 5-minute ping policy).
          batch_samples: samples per SampleBatch message when records are split.
          max_receive_message_bytes: largest response accepted.

        Raises InvalidArgument for a bad option (empty address, a
        non-positive timeout or size, only one of tls_cert and tls_key, an
        unreadable PEM file).
        """
        if not address:
            raise InvalidArgument("address is empty")
        for name, value in (("call_timeout_s", call_timeout_s),
                            ("evaluate_timeout_s", evaluate_timeout_s),
                            ("connect_timeout_s", connect_timeout_s),
                            ("keepalive_time_s", keepalive_time_s),
                            ("keepalive_timeout_s", keepalive_timeout_s),
                            ("batch_samples", batch_samples),
                            ("max_receive_message_bytes", max_receive_message_bytes),
                            ("retry_attempts", retry_attempts)):
            _positive(value, name)
        _positive(train_timeout_s, "train_timeout_s", allow_none=True)
        if (tls_cert is None) != (tls_key is None):
            raise InvalidArgument("tls_cert and tls_key: give both or neither")
        self.address = address
        self._metadata = (("authorization", f"Bearer {token}"),) if token else ()
        self._call_timeout_s = call_timeout_s
        self._evaluate_timeout_s = evaluate_timeout_s
        self._train_timeout_s = train_timeout_s
        self._connect_timeout_s = connect_timeout_s
        self.batch_samples = int(batch_samples)

        options: List[tuple] = [
            ("grpc.keepalive_time_ms", int(keepalive_time_s * 1000)),
            ("grpc.keepalive_timeout_ms", int(keepalive_timeout_s * 1000)),
            ("grpc.keepalive_permit_without_calls", 0),
            ("grpc.http2.max_pings_without_data", 0),
            ("grpc.max_receive_message_length", int(max_receive_message_bytes)),
            ("grpc.enable_retries", 1),
            ("grpc.service_config", self._service_config(retry_attempts)),
        ]
        if tls_server_name:
            options.append(("grpc.ssl_target_name_override", tls_server_name))
        if tls or tls_ca is not None or tls_cert is not None or tls_server_name:
            credentials = grpc.ssl_channel_credentials(
                root_certificates=_pem(tls_ca, "tls_ca"),
                private_key=_pem(tls_key, "tls_key"),
                certificate_chain=_pem(tls_cert, "tls_cert"))
            self._channel = grpc.secure_channel(address, credentials, options=options)
        else:
            self._channel = grpc.insecure_channel(address, options=options)
        self._compensation = compensation_pb2_grpc.CompensationStub(self._channel)
        self._registry = registry_pb2_grpc.RegistryStub(self._channel)
        self._server_info = server_info_pb2_grpc.ServerInfoStub(self._channel)
        self._monitoring = monitoring_pb2_grpc.MonitoringStub(self._channel)
        self._health = self._channel.unary_unary(
            "/grpc.health.v1.Health/Check", request_serializer=_health_request,
            response_deserializer=_health_status)

    @staticmethod
    def _service_config(attempts: int) -> str:
        policy = {"maxAttempts": max(2, min(attempts, 5)), "initialBackoff": "0.25s",
                  "maxBackoff": "5s", "backoffMultiplier": 2,
                  "retryableStatusCodes": ["UNAVAILABLE"]}
        names = [{"service": s, "method": m} for s, methods in _RETRIED.items() for m in methods]
        config: Dict[str, Any] = {"methodConfig": [{"name": names}]}
        if attempts > 1:
            config["methodConfig"][0]["retryPolicy"] = policy
        return json.dumps(config)

    # ---------------------------------------------------------- lifetime

    def close(self) -> None:
        """Closes the channel; open streams fail with Cancelled."""
        self._channel.close()

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def _wait_connected(self) -> None:
        """Waits up to connect_timeout_s for a server to answer (before a stream).

        A health check that waits for the channel to become ready: any
        answer, even an error, means a server is there. (Not
        grpc.channel_ready_future: its polling thread outlives it and fails
        noisily when the channel is closed right after.)
        """
        try:
            self._health("", timeout=self._connect_timeout_s, wait_for_ready=True)
        except grpc.RpcError as e:
            if e.code() in (grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.DEADLINE_EXCEEDED):
                raise Unavailable(f"no gyrocomp-server reachable at {self.address} within "
                                  f"{self._connect_timeout_s:g} s: {e.details()}") from None

    def _unary(self, method: Callable[..., Any], request: Any) -> Any:
        # wait_for_ready: a call made while the server is not reachable (yet)
        # waits for it until its deadline instead of failing at once.
        try:
            return method(request, timeout=self._call_timeout_s, metadata=self._metadata,
                          wait_for_ready=True)
        except grpc.RpcError as e:
            raise from_rpc_error(e) from None

    # ------------------------------------------------------ Compensation

    def train(self, serial: str, records: Any,
              on_progress: Optional[Callable[[TrainProgress], Optional[bool]]] = None, *,
              recipe: str = "", recipe_options: Optional[Mapping[str, Any]] = None,
              station_id: str = "", notes: str = "", set_alias: str = "",
              parent_version: int = 0, sweep: bool = False,
              scale_factor_hz_per_deg_per_h: float = 0.0,
              arcsec_per_pulse: float = 0.0) -> TrainResult:
        """Trains and stores a new model version of `serial`; blocks until stored.

        `records` is anything gyrocomp.as_records() takes (records, CSV
        paths, DataFrames, arrays, or a list of them); they are converted
        before the call and sent in batches of batch_samples samples. The
        keyword arguments are the TrainSpec fields (proto/gyrocomp/v1/
        compensation.proto); recipe_options values may be numbers, bools or
        lists (hidden=[5, 3]) and are sent as the text the server reads.

        `on_progress` is called with each TrainProgress (at least once a
        second, on the calling thread); returning False cancels the training
        (the server then stores nothing) and raises Cancelled.

        Raises InvalidArgument (bad spec or samples, the message naming
        record and sample), NotFound (unknown recipe or parent version),
        ResourceExhausted (a limit, or the training queue is full),
        Unauthenticated / PermissionDenied, Unavailable, DeadlineExceeded.
        """
        converted = as_records(records)
        if not converted:
            raise InvalidArgument("train: no records")
        spec = compensation_pb2.TrainSpec(
            serial=serial, recipe=recipe, station_id=station_id, notes=notes,
            set_alias=set_alias, parent_version=parent_version, sweep=sweep,
            scale_factor_hz_per_deg_per_h=scale_factor_hz_per_deg_per_h,
            arcsec_per_pulse=arcsec_per_pulse,
            recipe_options={k: _wire.option_text(v) for k, v in (recipe_options or {}).items()})

        def requests() -> Iterator[compensation_pb2.TrainRequest]:
            yield compensation_pb2.TrainRequest(spec=spec)
            for batch in _wire.sample_batches(converted, self.batch_samples):
                yield compensation_pb2.TrainRequest(batch=batch)

        self._wait_connected()
        call = self._compensation.Train(requests(), timeout=self._train_timeout_s,
                                        metadata=self._metadata)
        result: Optional[TrainResult] = None
        finished = False
        try:
            for response in call:
                if response.HasField("result"):
                    result = TrainResult.from_proto(response.result)
                elif on_progress is not None and \
                        on_progress(TrainProgress.from_proto(response.progress)) is False:
                    raise Cancelled("training cancelled by on_progress; nothing was stored")
            finished = True
        except grpc.RpcError as e:
            raise from_rpc_error(e) from None
        finally:
            if not finished:
                call.cancel()
        if result is None:
            raise Internal("the Train stream ended without a result")
        return result

    def compensate(self, serial: str, source: Any, selector: Selector = None,
                   shadow: Selector = None, *, allow_period_mismatch: bool = False,
                   timeout_s: Optional[float] = None) -> CompensateStream:
        """Opens a Compensate stream on the selected version and sends `source`.

        `selector` picks the version (None: alias "production"; an int a
        version; text as the CLI reads it: "3", "latest", an alias). `shadow`
        runs a second version beside it whose comparison the server records
        (Registry.CompareModels); the answers stay the selected version's.

        `source` is one record-like item (a Record, CSV path, DataFrame,
        array) or an iterable of items, read lazily as the stream sends: a
        gyrocomp.Batch continues (same record_index) or starts (next index)
        a record, any other item starts new records. A generator that yields
        Batches as the bench produces them compensates live. `timeout_s` is
        the deadline of the whole stream (None: none).

        Returns once the server has opened the stream (stream.info says which
        version serves it); iterate the stream for one CompensatedBatch per
        sent batch, same length and order. Raises NotFound (unknown serial,
        version or alias, or shadow), InvalidArgument (shadow is the selected
        version), FailedPrecondition (sample periods differ), Unavailable;
        InvalidArgument for a single source that is no record. Errors of the
        samples (InvalidArgument naming record and sample) are raised by the
        iteration, as is any exception an iterable `source` raises (after the
        batches it had sent are answered).
        """
        header = compensation_pb2.StreamHeader(serial=serial,
                                               allow_period_mismatch=allow_period_mismatch)
        primary = _wire.selector_proto(selector)
        if primary is not None:
            header.selector.CopyFrom(primary)
        second = _wire.selector_proto(shadow)
        if second is not None:
            header.shadow.CopyFrom(second)
        # One record-like item is converted now, so its local errors raise here.
        items = as_records(source) if _wire.is_single_source(source) else source
        self._wait_connected()
        return CompensateStream(self._compensation.Compensate, header, items,
                                self.batch_samples, timeout_s, self._metadata)

    def evaluate(self, serial: str, records: Any, selector: Selector = None) -> EvaluateResult:
        """Scores the selected version on `records` (anything as_records() takes).

        Each record is preprocessed with the model's stored preprocessing,
        compensated and scored like `gyrocomp score` does. Raises NotFound,
        InvalidArgument (bad samples, naming record and sample),
        ResourceExhausted, Unavailable, DeadlineExceeded (evaluate_timeout_s).
        """
        converted = as_records(records)
        if not converted:
            raise InvalidArgument("evaluate: no records")
        header = compensation_pb2.StreamHeader(serial=serial)
        chosen = _wire.selector_proto(selector)
        if chosen is not None:
            header.selector.CopyFrom(chosen)

        def requests() -> Iterator[compensation_pb2.EvaluateRequest]:
            yield compensation_pb2.EvaluateRequest(header=header)
            for batch in _wire.sample_batches(converted, self.batch_samples):
                yield compensation_pb2.EvaluateRequest(batch=batch)

        self._wait_connected()
        try:
            response = self._compensation.Evaluate(requests(), timeout=self._evaluate_timeout_s,
                                                   metadata=self._metadata)
        except grpc.RpcError as e:
            raise from_rpc_error(e) from None
        return EvaluateResult.from_proto(response)

    # ---------------------------------------------------------- Registry

    def _pages(self, method: Callable[..., Any], request: Any, items: str) -> List[Any]:
        out: List[Any] = []
        while True:
            response = self._unary(method, request)
            out.extend(getattr(response, items))
            if not response.next_page_token:
                return out
            request.page.page_token = response.next_page_token

    def list_gyros(self) -> List[GyroSummary]:
        """Every gyro with at least one version, by serial (all pages)."""
        gyros = self._pages(self._registry.ListGyros, registry_pb2.ListGyrosRequest(), "gyros")
        return [GyroSummary.from_proto(g) for g in gyros]

    def list_models(self, serial: str) -> List[ModelInfo]:
        """The versions of `serial`, newest first (all pages). NotFound for an unknown serial."""
        models = self._pages(self._registry.ListModels,
                             registry_pb2.ListModelsRequest(serial=serial), "models")
        return [ModelInfo.from_proto(m) for m in models]

    def get_model(self, serial: str, selector: Selector = None,
                  include_model: bool = False) -> ModelDetails:
        """One version's metadata and aliases; its encoded model with include_model."""
        request = registry_pb2.GetModelRequest(serial=serial, include_model=include_model)
        chosen = _wire.selector_proto(selector)
        if chosen is not None:
            request.selector.CopyFrom(chosen)
        response = self._unary(self._registry.GetModel, request)
        return ModelDetails(info=ModelInfo.from_proto(response.info),
                            aliases=tuple(response.aliases), model=response.model)

    def set_alias(self, serial: str, alias: str, version: int,
                  expected_version: Optional[int] = None) -> AliasEvent:
        """Points `alias` at `version`; returns the move.

        With expected_version (compare-and-set) only if the alias points
        there now (0: it must not exist yet), else FailedPrecondition.
        NotFound for an unknown version; PermissionDenied without the admin
        role.
        """
        request = registry_pb2.SetAliasRequest(serial=serial, alias=alias, version=version)
        if expected_version is not None:
            request.expected_version.value = expected_version
        return AliasEvent.from_proto(self._unary(self._registry.SetAlias, request).event)

    def list_aliases(self, serial: str) -> List[AliasInfo]:
        """The aliases of `serial` and where they point."""
        response = self._unary(self._registry.ListAliases,
                               registry_pb2.ListAliasesRequest(serial=serial))
        return [AliasInfo.from_proto(a) for a in response.aliases]

    def alias_history(self, serial: str, alias: str = "") -> List[AliasEvent]:
        """Every move of `alias` (all aliases when empty), oldest first."""
        response = self._unary(self._registry.AliasHistory,
                               registry_pb2.AliasHistoryRequest(serial=serial, alias=alias))
        return [AliasEvent.from_proto(e) for e in response.events]

    def delete_model(self, serial: str, version: int) -> None:
        """Deletes a version. FailedPrecondition while an alias points at it; admin only."""
        self._unary(self._registry.DeleteModel,
                    registry_pb2.DeleteModelRequest(serial=serial, version=version))

    def export_model(self, serial: str, selector: Selector = None) -> ExportedModel:
        """The portable export file of the selected version (save() writes it)."""
        request = registry_pb2.ExportModelRequest(serial=serial)
        chosen = _wire.selector_proto(selector)
        if chosen is not None:
            request.selector.CopyFrom(chosen)
        response = self._unary(self._registry.ExportModel, request)
        return ExportedModel(file=response.file, file_name=response.file_name,
                             info=ModelInfo.from_proto(response.info))

    def import_model(self, serial: str, file: Union[bytes, str, "os.PathLike[str]"],
                     set_alias: str = "") -> ImportResult:
        """Stores an export file (bytes or a path) as the next version of `serial`.

        DataLoss for a corrupt file, InvalidArgument when it belongs to
        another serial; admin only. OSError when the path cannot be read.
        """
        if not isinstance(file, bytes):
            with open(os.fspath(file), "rb") as f:
                file = f.read()
        response = self._unary(self._registry.ImportModel, registry_pb2.ImportModelRequest(
            serial=serial, file=file, set_alias=set_alias))
        return ImportResult(info=ModelInfo.from_proto(response.info),
                            source_version=response.source_version)

    def set_scale_factor(self, serial: str, hz_per_deg_per_h: float = 0.0,
                         arcsec_per_pulse: float = 0.0, clear: bool = False) -> ScaleFactorEvent:
        """Sets (exactly one of the values) or clears the gyro's scale factor."""
        response = self._unary(self._registry.SetScaleFactor, registry_pb2.SetScaleFactorRequest(
            serial=serial, hz_per_deg_per_h=hz_per_deg_per_h,
            arcsec_per_pulse=arcsec_per_pulse, clear=clear))
        return ScaleFactorEvent.from_proto(response.event)

    def get_scale_factor(self, serial: str) -> ScaleFactor:
        """The gyro's scale factor and its history. NotFound for an unknown serial."""
        response = self._unary(self._registry.GetScaleFactor,
                               registry_pb2.GetScaleFactorRequest(serial=serial))
        return ScaleFactor(hz_per_deg_per_h=response.hz_per_deg_per_h,
                           arcsec_per_pulse=response.arcsec_per_pulse,
                           history=tuple(ScaleFactorEvent.from_proto(e)
                                         for e in response.history))

    def compare_models(self, serial: str, shadow: Selector = None) -> List[ModelComparison]:
        """The shadow comparisons Compensate streams accumulated for `serial`.

        By primary then shadow version; only those whose shadow is the
        version `shadow` selects now when given. NotFound for an unknown
        serial or shadow.
        """
        request = registry_pb2.CompareModelsRequest(serial=serial)
        chosen = _wire.selector_proto(shadow)
        if chosen is not None:
            request.shadow.CopyFrom(chosen)
        response = self._unary(self._registry.CompareModels, request)
        return [ModelComparison.from_proto(c) for c in response.comparisons]

    # ------------------------------------------------------------ Monitoring

    def list_alarms(self, serial_prefix: str = "", limit: int = 100) -> List[DriftAlarm]:
        """The registry's latest drift alarms, newest first: every replica's.

        Only serials starting with `serial_prefix` ("" all); at most `limit`
        (1..1000, else InvalidArgument from the server). Roles station and
        admin (PermissionDenied otherwise).
        """
        response = self._unary(self._monitoring.ListAlarms,
                               monitoring_pb2.ListAlarmsRequest(serial_prefix=serial_prefix,
                                                                limit=limit))
        return [DriftAlarm.from_proto(a) for a in response.alarms]

    def watch_alarms(self, serial_prefix: str = "") -> AlarmWatch:
        """Opens a WatchAlarms stream: every later alarm of the matching serials.

        The connected server's alarms as it stores them, and those other
        servers on the same registry stored, within about 2 s. Iterate the
        returned AlarmWatch; cancel() ends it. Roles station and admin (the
        first iteration raises PermissionDenied otherwise).
        """
        call = self._monitoring.WatchAlarms(
            monitoring_pb2.WatchAlarmsRequest(serial_prefix=serial_prefix),
            metadata=self._metadata)
        return AlarmWatch(call)

    # ------------------------------------------------------------ Server

    def server_info(self) -> ServerInfo:
        """The server's version, build and registry backend."""
        return ServerInfo.from_proto(self._unary(self._server_info.GetServerInfo,
                                                 server_info_pb2.GetServerInfoRequest()))

    def check_health(self, service: str = "") -> str:
        """grpc.health.v1 Check of `service` ("" the server): "SERVING", "NOT_SERVING", ...

        NotFound for a service the server does not know. Needs no token.
        """
        return self._unary(self._health, service)


def _health_request(service: str) -> bytes:
    # HealthCheckRequest { string service = 1; }
    data = service.encode("utf-8")
    if not data:
        return b""
    length = bytearray()
    n = len(data)
    while True:
        length.append((n & 0x7F) | (0x80 if n > 0x7F else 0))
        n >>= 7
        if not n:
            break
    return b"\x0a" + bytes(length) + data


def _health_status(data: bytes) -> str:
    # HealthCheckResponse { ServingStatus status = 1; } (a one-byte varint)
    if len(data) >= 2 and data[0] == 0x08:
        return _HEALTH.get(data[1], f"status {data[1]}")
    return "UNKNOWN"
