#!/usr/bin/python3
"""A test station against a real gyrocomp-server: train, compensate, evaluate.

Starts the given gyrocomp-server binary on a free loopback port with a fresh
registry, then acts as a bench station would: streams synthetic records to
Train, compensates a new record through the alias it set, and evaluates it.
Also checks the standard health service and server reflection with raw
calls (no extra Python packages needed). Exits non-zero on any failure.

Usage: station.py --server PATH/gyrocomp-server --stubs DIR
(DIR holds the gyrocomp/v1/*_pb2*.py stubs generated at build time.)
"""

import argparse
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time

SERIAL = "GYRO-PY-0042"


def synthetic_record(seed, n=900):
    """A start-up-like record: intensity settles, bias follows it."""
    rng = random.Random(seed)
    t_s, bias_hz, intensity_v = [], [], []
    for k in range(n):
        t = float(k)
        i = 2.0 + 0.08 * (1.0 - math.exp(-t / 150.0)) + 0.002 * math.sin(0.05 * t + seed)
        b = 0.5 + 6.0 * (i - 2.0) + rng.gauss(0.0, 0.002)
        t_s.append(t)
        intensity_v.append(i + rng.gauss(0.0, 0.0002))
        bias_hz.append(b)
    return t_s, bias_hz, intensity_v


def batches(pb, records, size):
    for index, (t_s, bias_hz, intensity_v) in enumerate(records):
        for start in range(0, len(t_s), size):
            b = pb.SampleBatch(record_index=index)
            if start == 0:
                b.record_name = "py-run-%d" % index
            b.t_s.extend(t_s[start:start + size])
            b.bias_hz.extend(bias_hz[start:start + size])
            b.intensity_v.extend(intensity_v[start:start + size])
            yield b


def check(condition, what):
    if not condition:
        raise AssertionError(what)
    print("ok:", what)


def run(args):
    sys.path.insert(0, args.stubs)
    import grpc
    from gyrocomp.v1 import compensation_pb2 as cpb
    from gyrocomp.v1 import compensation_pb2_grpc as cgrpc
    from gyrocomp.v1 import registry_pb2 as rpb
    from gyrocomp.v1 import registry_pb2_grpc as rgrpc
    from gyrocomp.v1 import samples_pb2 as spb

    work = tempfile.mkdtemp(prefix="gyrocomp-station-")
    port_file = os.path.join(work, "port")
    server = subprocess.Popen(
        [args.server, "--listen", "127.0.0.1:0", "--registry", os.path.join(work, "registry.db"),
         "--port-file", port_file, "--log-level", "warn", "--shutdown-grace-s", "2"])
    try:
        for _ in range(300):
            if os.path.exists(port_file) or server.poll() is not None:
                break
            time.sleep(0.05)
        check(server.poll() is None and os.path.exists(port_file), "server started")
        with open(port_file) as f:
            target = "127.0.0.1:" + f.read().strip()
        channel = grpc.insecure_channel(target)
        grpc.channel_ready_future(channel).result(timeout=30)
        compensation = cgrpc.CompensationStub(channel)
        registry = rgrpc.RegistryStub(channel)

        # Standard tools: health (grpc.health.v1) and reflection, as raw bytes.
        health = channel.unary_unary("/grpc.health.v1.Health/Check")
        check(health(b"", timeout=10) == b"\x08\x01", "health: SERVING")
        reflection = channel.stream_stream(
            "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo")
        listing = b"".join(reflection(iter([b"\x3a\x00"]), timeout=10))  # list_services: ""
        check(b"gyrocomp.v1.Compensation" in listing and b"gyrocomp.v1.Registry" in listing,
              "reflection lists the gyrocomp services")

        # Train: spec, then three records in batches of 128, then half-close.
        train_records = [synthetic_record(seed) for seed in (1, 2, 3)]

        def train_requests():
            yield cpb.TrainRequest(spec=cpb.TrainSpec(
                serial=SERIAL, recipe="linear", station_id="py-station", notes="station.py",
                set_alias="candidate"))
            for b in batches(spb, train_records, 128):
                yield cpb.TrainRequest(batch=b)

        result = None
        progress = 0
        for response in compensation.Train(train_requests(), timeout=120):
            if response.HasField("progress"):
                progress += 1
            else:
                result = response.result
        check(result is not None and result.version == 1, "trained version 1")
        check(progress >= 1, "progress reported (%d)" % progress)
        check(result.architecture == "3x1" and result.num_records == 3, "result describes the model")
        check(len(result.data_fingerprint) == 64, "data fingerprint")

        # Compensate a new record through the alias set on success.
        test_record = synthetic_record(7)
        header = spb.VersionSelector(alias="candidate")
        test_batches = list(batches(spb, [test_record], 100))

        def compensate_requests():
            yield cpb.CompensateRequest(header=cpb.StreamHeader(serial=SERIAL, selector=header))
            for b in test_batches:
                yield cpb.CompensateRequest(batch=b)

        responses = list(compensation.Compensate(compensate_requests(), timeout=60))
        check(responses[0].HasField("opened") and responses[0].opened.version == 1,
              "stream opened on version 1")
        out = [r.batch for r in responses[1:]]
        check(len(out) == len(test_batches), "one answer per batch")
        compensated = []
        for sent, got in zip(test_batches, out):
            if list(got.t_s) != list(sent.t_s) or len(got.compensated_bias_hz) != len(sent.t_s):
                raise AssertionError("answer differs in length or order from its batch")
            for b, c, d in zip(sent.bias_hz, got.compensated_bias_hz, got.predicted_drift_hz):
                if c != b - d:
                    raise AssertionError("compensated != bias - drift")
            compensated.extend(got.compensated_bias_hz)

        def std(values):
            mean = sum(values) / len(values)
            return math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))

        ratio = std(compensated) / std(test_record[1])
        check(ratio < 0.5, "compensation removes most of the drift (ratio %.3f)" % ratio)

        # Evaluate the same record: the server's ratio agrees.
        def evaluate_requests():
            yield cpb.EvaluateRequest(header=cpb.StreamHeader(serial=SERIAL, selector=header))
            for b in test_batches:
                yield cpb.EvaluateRequest(batch=b)

        evaluation = compensation.Evaluate(evaluate_requests(), timeout=60)
        check(evaluation.version == 1 and len(evaluation.records) == 1, "evaluated one record")
        check(abs(evaluation.records[0].std_before_hz - std(test_record[1])) < 1e-9,
              "std before matches")
        check(evaluation.overall.ratio < 0.5, "evaluated ratio %.3f" % evaluation.overall.ratio)

        # Registry: the version is listed; a bad batch is a specific error.
        models = registry.ListModels(rpb.ListModelsRequest(serial=SERIAL), timeout=10)
        check([m.version for m in models.models] == [1], "registry lists version 1")
        bad = spb.SampleBatch(record_index=0, t_s=[0.0, 1.0], bias_hz=[0.0, float("nan")],
                              intensity_v=[2.0, 2.0])
        try:
            list(compensation.Compensate(iter([
                cpb.CompensateRequest(header=cpb.StreamHeader(serial=SERIAL, selector=header)),
                cpb.CompensateRequest(batch=bad)]), timeout=10))
            raise AssertionError("NaN accepted")
        except grpc.RpcError as e:
            check(e.code() == grpc.StatusCode.INVALID_ARGUMENT and "sample 1" in e.details(),
                  "NaN is INVALID_ARGUMENT naming the sample")
        channel.close()
    finally:
        server.terminate()
        code = server.wait(timeout=30)
        shutil.rmtree(work, ignore_errors=True)
    check(code == 0, "server exited cleanly on SIGTERM")
    print("station: 1 passed, 0 failed")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--server", required=True)
    parser.add_argument("--stubs", required=True)
    run(parser.parse_args())


if __name__ == "__main__":
    main()
