"""gyrocomp: the Python client of gyrocomp-server, for test stations.

Train per-gyro bias drift models from bench records, compensate live sample
streams, evaluate models and manage the model registry::

    import gyrocomp

    with gyrocomp.Client("127.0.0.1:50051", token="...") as client:
        result = client.train("GYRO-17", ["run1.csv", "run2.csv"], set_alias="candidate")
        for out in client.compensate("GYRO-17", "run3.csv", selector="candidate"):
            print(out.compensated_bias_hz)

docs/PYTHON.md has the whole guide; every call's contract is in its docstring.
"""

from .alarms import AlarmWatch
from .client import Client
from .errors import (Aborted, AlreadyExists, Cancelled, DataLoss, DeadlineExceeded, Error,
                     FailedPrecondition, Internal, InvalidArgument, NotFound, PermissionDenied,
                     ResourceExhausted, Unauthenticated, Unavailable)
from .flags import SampleFlag
from .records import Batch, Record, as_records, parse_csv, read_csv
from .results import (AliasEvent, AliasInfo, AllanComparison, AllanCurve, CandidateScore,
                      CompensatedBatch, DriftAlarm, EvaluateResult, ExportedModel, GyroSummary,
                      ImportResult, ModelComparison, ModelDetails, ModelInfo, NoiseCoefficients,
                      NoiseTerm, RecordScore, ScaleFactor, ScaleFactorEvent, ServerInfo,
                      StreamInfo, SweepRow, TrainProgress, TrainResult)
from .stream import CompensateStream

__all__ = [
    "Aborted", "AlarmWatch", "AliasEvent", "AliasInfo", "AllanComparison", "AllanCurve",
    "AlreadyExists", "Batch", "Cancelled", "CandidateScore", "Client", "CompensateStream",
    "CompensatedBatch", "DataLoss", "DeadlineExceeded", "DriftAlarm", "Error", "EvaluateResult",
    "ExportedModel", "FailedPrecondition", "GyroSummary", "ImportResult", "Internal",
    "InvalidArgument", "ModelComparison", "ModelDetails", "ModelInfo", "NoiseCoefficients",
    "NoiseTerm", "NotFound", "PermissionDenied", "Record", "RecordScore", "ResourceExhausted",
    "SampleFlag", "ScaleFactor", "ScaleFactorEvent", "ServerInfo", "StreamInfo", "SweepRow",
    "TrainProgress", "TrainResult", "Unauthenticated", "Unavailable", "as_records", "parse_csv",
    "read_csv",
]
