"""What the calls return: plain dataclasses of Python numbers and numpy arrays.

Units are in the field names (``_hz``, ``_s``, ``_v``); every field means what
the proto field of the same name in proto/gyrocomp/v1/*.proto says it means.
Times are timezone-aware ``datetime`` values in UTC.
"""

from __future__ import annotations

import dataclasses
import datetime
import json
import os
from typing import Any, Dict, Optional, Tuple, Type, TypeVar, Union

import numpy as np

T = TypeVar("T")


def _convert(cls: Type[T], msg: Any, **given: Any) -> T:
    """cls with every field read from msg's field of the same name.

    Scalars are copied, timestamps become datetimes (None when unset),
    repeated scalars tuples; other message-typed fields must be in `given`.
    """
    kwargs: Dict[str, Any] = {}
    for field in dataclasses.fields(cls):
        if field.name in given:
            kwargs[field.name] = given[field.name]
            continue
        value = getattr(msg, field.name)
        if isinstance(value, (bool, int, float, str, bytes)):
            kwargs[field.name] = value
        elif hasattr(value, "ToDatetime"):
            kwargs[field.name] = _time(value)
        else:
            kwargs[field.name] = tuple(value)
    return cls(**kwargs)


class _FromProto:
    """from_proto() for a dataclass whose fields all convert by name (_convert)."""

    @classmethod
    def from_proto(cls: Type[T], msg: Any) -> T:
        return _convert(cls, msg)


def _time(ts: Any) -> Optional[datetime.datetime]:
    if ts.seconds == 0 and ts.nanos == 0:
        return None
    return ts.ToDatetime(tzinfo=datetime.timezone.utc)


def _optional(msg: Any, name: str) -> Optional[float]:
    return getattr(msg, name).value if msg.HasField(name) else None


# ------------------------------------------------------------------ Train


@dataclasses.dataclass(frozen=True)
class TrainProgress(_FromProto):
    """Where a running training is (sent at least once a second)."""

    phase: str  # "queued", "preprocess", "train", "select", "sweep", "store"
    restart: int
    epoch: int
    train_rmse_hz: float
    validation_rmse_hz: float
    elapsed_s: float


@dataclasses.dataclass(frozen=True)
class SweepRow:
    """One architecture of a sweep and its errors."""

    hidden: Tuple[int, ...]
    train_rmse_hz: float
    test_rmse_hz: float
    heldout_ratio: float


@dataclasses.dataclass(frozen=True)
class CandidateScore:
    """One candidate of a family selection (recipe "auto")."""

    recipe: str
    heldout_ratio: float
    selection_score: float
    worst_record_ratio: float
    rejected: bool


@dataclasses.dataclass(frozen=True)
class NoiseTerm:
    """One IEEE Std 952 noise term read off an Allan deviation curve."""

    identified: bool
    value: float
    relative_uncertainty: float
    tau_min_s: float
    tau_max_s: float
    num_points: int


@dataclasses.dataclass(frozen=True)
class NoiseCoefficients:
    """ARW (Hz*sqrt(s)), bias instability (Hz), RRW (Hz/sqrt(s)), rate ramp (Hz/s)."""

    angle_random_walk: NoiseTerm
    bias_instability: NoiseTerm
    rate_random_walk: NoiseTerm
    rate_ramp: NoiseTerm

    @classmethod
    def from_proto(cls, msg: Any) -> "NoiseCoefficients":
        return cls(**{f.name: _convert(NoiseTerm, getattr(msg, f.name))
                      for f in dataclasses.fields(cls)})


@dataclasses.dataclass(frozen=True)
class AllanCurve:
    """Overlapping Allan deviation before and after compensation, increasing tau."""

    tau_s: np.ndarray
    adev_before_hz: np.ndarray
    adev_after_hz: np.ndarray
    num_terms: np.ndarray


@dataclasses.dataclass(frozen=True)
class RecordScore:
    """Scores of one record, or of all records pooled ("overall")."""

    name: str
    num_samples: int
    sample_period_s: float
    std_before_hz: float
    std_after_hz: float
    ratio: float  # std_after_hz / std_before_hz, lower is better
    num_steps: int
    step_rmse_hz: float
    stability_10s_before_hz: Optional[float]  # None: record too short
    stability_10s_after_hz: Optional[float]
    stability_100s_before_hz: Optional[float]
    stability_100s_after_hz: Optional[float]
    allan: AllanCurve
    noise_before: NoiseCoefficients
    noise_after: NoiseCoefficients
    scale_factor_hz_per_deg_per_h: float  # 0: the gyro has none

    @classmethod
    def from_proto(cls, msg: Any) -> "RecordScore":
        points = msg.allan
        allan = AllanCurve(
            tau_s=np.array([p.tau_s for p in points], dtype=np.float64),
            adev_before_hz=np.array([p.adev_before_hz for p in points], dtype=np.float64),
            adev_after_hz=np.array([p.adev_after_hz for p in points], dtype=np.float64),
            num_terms=np.array([p.num_terms for p in points], dtype=np.int64))
        stability = {name: _optional(msg, name) for name in (
            "stability_10s_before_hz", "stability_10s_after_hz", "stability_100s_before_hz",
            "stability_100s_after_hz")}
        return _convert(cls, msg, allan=allan,
                        noise_before=NoiseCoefficients.from_proto(msg.noise_before),
                        noise_after=NoiseCoefficients.from_proto(msg.noise_after), **stability)


@dataclasses.dataclass(frozen=True)
class TrainResult:
    """The outcome of a successful training (proto TrainResult)."""

    serial: str
    version: int
    layer_sizes: Tuple[int, ...]
    architecture: str
    recipe: str
    ensemble_size: int
    epochs: int
    train_rmse_hz: float
    test_rmse_hz: float
    heldout_ratio: float  # compensated std / raw std on held-out samples
    sweep: Tuple[SweepRow, ...]
    data_fingerprint: str
    num_records: int
    num_samples: int
    glitches_replaced: int
    alias_set: str
    elapsed_s: float
    sweep_picked: int
    hops_found: int
    modes_tracked: int
    training_score: Optional[RecordScore]  # in-sample; None when scoring failed
    confidence_scale: float
    confidence_coverage: float
    confidence_samples: int
    candidates: Tuple[CandidateScore, ...]  # family selection only
    selected: str
    selection_reason: str

    @classmethod
    def from_proto(cls, msg: Any) -> "TrainResult":
        score = RecordScore.from_proto(msg.training_score) \
            if msg.HasField("training_score") else None
        return _convert(cls, msg, sweep=tuple(_convert(SweepRow, r) for r in msg.sweep),
                        candidates=tuple(_convert(CandidateScore, c) for c in msg.candidates),
                        training_score=score)


# ------------------------------------------------------------- Compensate


@dataclasses.dataclass(frozen=True)
class StreamInfo(_FromProto):
    """The version serving a Compensate stream (proto StreamOpened)."""

    serial: str
    version: int
    resolved_from: str  # e.g. "alias production", "version 3", "latest"
    recipe: str
    sample_period_s: float
    scale_factor_hz_per_deg_per_h: float
    has_confidence: bool  # every batch carries drift_sigma_hz
    shadow_version: int  # 0: no shadow
    shadow_resolved_from: str


@dataclasses.dataclass(frozen=True)
class CompensatedBatch:
    """The answer to one sent batch: same length and order.

    flags holds SampleFlag bits per sample; drift_sigma_hz is empty when the
    model gives no confidence.
    """

    record_index: int
    t_s: np.ndarray
    compensated_bias_hz: np.ndarray
    predicted_drift_hz: np.ndarray
    flags: np.ndarray  # uint32
    drift_sigma_hz: np.ndarray

    @classmethod
    def from_proto(cls, msg: Any) -> "CompensatedBatch":
        return cls(record_index=msg.record_index,
                   t_s=np.array(msg.t_s, dtype=np.float64),
                   compensated_bias_hz=np.array(msg.compensated_bias_hz, dtype=np.float64),
                   predicted_drift_hz=np.array(msg.predicted_drift_hz, dtype=np.float64),
                   flags=np.array(msg.flags, dtype=np.uint32),
                   drift_sigma_hz=np.array(msg.drift_sigma_hz, dtype=np.float64))

    def __len__(self) -> int:
        return len(self.t_s)


@dataclasses.dataclass(frozen=True)
class EvaluateResult:
    """Scores of the evaluated version: per record in stream order, and overall."""

    serial: str
    version: int
    records: Tuple[RecordScore, ...]
    overall: RecordScore

    @classmethod
    def from_proto(cls, msg: Any) -> "EvaluateResult":
        return cls(serial=msg.serial, version=msg.version,
                   records=tuple(RecordScore.from_proto(r) for r in msg.records),
                   overall=RecordScore.from_proto(msg.overall))


# --------------------------------------------------------------- Registry


@dataclasses.dataclass(frozen=True)
class GyroSummary(_FromProto):
    serial: str
    num_versions: int
    latest_version: int
    created_at: Optional[datetime.datetime]


@dataclasses.dataclass(frozen=True)
class ModelInfo(_FromProto):
    """Metadata of one immutable model version."""

    serial: str
    version: int
    recipe: str
    report_json: str
    data_fingerprint: str
    station: str
    notes: str
    parent_version: int
    created_at: Optional[datetime.datetime]
    model_size_bytes: int

    @property
    def report(self) -> Dict[str, Any]:
        """The training report, parsed ({} when there is none)."""
        return json.loads(self.report_json) if self.report_json else {}


@dataclasses.dataclass(frozen=True)
class ModelDetails:
    """GetModel's answer: metadata, the aliases on it, the encoded model (or b"")."""

    info: ModelInfo
    aliases: Tuple[str, ...]
    model: bytes


@dataclasses.dataclass(frozen=True)
class AliasInfo(_FromProto):
    alias: str
    version: int
    updated_at: Optional[datetime.datetime]


@dataclasses.dataclass(frozen=True)
class AliasEvent(_FromProto):
    """One alias move; from_version 0: created, to_version 0: removed."""

    id: int
    serial: str
    alias: str
    from_version: int
    to_version: int
    actor: str
    at: Optional[datetime.datetime]


@dataclasses.dataclass(frozen=True)
class ExportedModel:
    """A portable, checksummed export file and the version it holds."""

    file: bytes
    file_name: str  # suggested name, e.g. "GYRO-17_v3.gyroexp"
    info: ModelInfo

    def save(self, path: Union[str, "os.PathLike[str]"]) -> str:
        """Writes the file to `path` (a directory: file_name inside it); returns the path."""
        target = os.fspath(path)
        if os.path.isdir(target):
            target = os.path.join(target, self.file_name)
        with open(target, "wb") as f:
            f.write(self.file)
        return target


@dataclasses.dataclass(frozen=True)
class ImportResult:
    info: ModelInfo  # the new local version
    source_version: int  # its version in the registry it was exported from


@dataclasses.dataclass(frozen=True)
class ScaleFactorEvent(_FromProto):
    id: int
    serial: str
    from_hz_per_deg_per_h: float
    to_hz_per_deg_per_h: float
    actor: str
    at: Optional[datetime.datetime]


@dataclasses.dataclass(frozen=True)
class ScaleFactor:
    """A gyro's scale factor (0: none) and every change of it, oldest first."""

    hz_per_deg_per_h: float
    arcsec_per_pulse: float
    history: Tuple[ScaleFactorEvent, ...]


@dataclasses.dataclass(frozen=True)
class AllanComparison:
    """Non-overlapping Allan deviation of both compensated series, per octave tau."""

    averaging_factor: np.ndarray  # m = 2^k samples per block
    tau_s: np.ndarray
    primary_adev_hz: np.ndarray
    shadow_adev_hz: np.ndarray
    num_diffs: np.ndarray


@dataclasses.dataclass(frozen=True)
class ModelComparison:
    """What Compensate streams with a shadow accumulated for one version pair."""

    primary_version: int
    shadow_version: int
    sample_period_s: float
    samples: int
    primary_std_hz: float
    shadow_std_hz: float
    std_ratio: float  # shadow / primary: below 1 the shadow is ahead
    primary_flagged: int
    shadow_flagged: int
    allan: AllanComparison
    updated_at: Optional[datetime.datetime]

    @classmethod
    def from_proto(cls, msg: Any) -> "ModelComparison":
        points = msg.allan
        allan = AllanComparison(**{
            f.name: np.array([getattr(p, f.name) for p in points],
                             dtype=np.int64 if f.name in ("averaging_factor", "num_diffs")
                             else np.float64)
            for f in dataclasses.fields(AllanComparison)})
        return _convert(cls, msg, allan=allan)


@dataclasses.dataclass(frozen=True)
class DriftAlarm(_FromProto):
    """One drift alarm raised (or cleared) by a Compensate stream, with its evidence.

    gain is the residual drift gain of the deciding window (0: the model is
    right; +0.3: the gyro drifts 30 % more than predicted), z how many
    standard errors |gain| is past the tolerance (proto/gyrocomp/v1/
    monitoring.proto, docs/METHOD.md "Drift alarms").
    """

    id: int  # the registry's, increasing (0: not stored)
    at_unix_ms: int
    serial: str
    version: int
    peer: str
    raised: bool  # False: cleared
    window_start_t_s: float
    window_end_t_s: float
    blocks: int
    gain: float
    gain_se: float
    z: float
    tolerance: float
    threshold: float
    excitation_hz: float
    residual_sigma_hz: float


@dataclasses.dataclass(frozen=True)
class ServerInfo(_FromProto):
    version: str
    revision: str
    build_type: str
    started_at: Optional[datetime.datetime]
    registry_backend: str

