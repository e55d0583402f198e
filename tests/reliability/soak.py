#!/usr/bin/python3
"""Soak: the real gyrocomp-server under gyrocomp-loadgen Compensate streams.

Starts the server with its metrics endpoint, warms it up with one short
load, then runs the soak load (64 streams for 30 s by default) and checks:
zero errors, server RSS growth under 10 % from after the warm-up to after
the soak, and the open-streams and in-flight metrics back to 0. Prints the
loadgen summaries and the RSS numbers. Exit 0 on success, 1 on a failed
check.
"""

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request


def wait_for_file(path, proc, timeout_s=30.0):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if proc.poll() is not None:
            raise RuntimeError("server exited with %d" % proc.returncode)
        try:
            with open(path) as f:
                text = f.read().strip()
            if text:
                return int(text)
        except FileNotFoundError:
            pass
        time.sleep(0.05)
    raise RuntimeError("no %s after %.0f s" % (path, timeout_s))


def rss_bytes(pid):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    raise RuntimeError("no VmRSS for %d" % pid)


def scrape(port):
    with urllib.request.urlopen("http://127.0.0.1:%d/metrics" % port, timeout=10) as r:
        return r.read().decode()


def sample(text, series):
    """Value of the sample line `series` (name{labels} exactly), or None."""
    for line in text.splitlines():
        if line.startswith(series + " "):
            return float(line.split(" ")[1])
    return None


def run_load(loadgen, port, streams, duration_s, batch, extra):
    cmd = [loadgen, "--target", "127.0.0.1:%d" % port, "--serial", "SOAK-0001",
           "--duration-s", str(duration_s), "--json", "compensate", "--streams", str(streams),
           "--batch", str(batch)] + extra
    print("$ " + " ".join(os.path.basename(c) if i == 0 else c for i, c in enumerate(cmd)))
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=duration_s + 120)
    sys.stdout.write(done.stdout)
    sys.stderr.write(done.stderr)
    lines = [l for l in done.stdout.splitlines() if l.startswith("{")]
    if not lines:
        raise RuntimeError("loadgen printed no JSON (exit %d)" % done.returncode)
    return json.loads(lines[-1])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--server", required=True)
    parser.add_argument("--loadgen", required=True)
    parser.add_argument("--streams", type=int, default=64)
    parser.add_argument("--duration-s", type=float, default=30.0)
    parser.add_argument("--warmup-s", type=float, default=5.0)
    parser.add_argument("--batch", type=int, default=100)
    parser.add_argument("--max-rss-growth", type=float, default=0.10)
    args = parser.parse_args()

    failures = []
    with tempfile.TemporaryDirectory(prefix="gyrocomp-soak-") as tmp:
        port_file = os.path.join(tmp, "port")
        metrics_port_file = os.path.join(tmp, "metrics-port")
        log = open(os.path.join(tmp, "server.log"), "w")
        server = subprocess.Popen(
            [args.server, "--listen", "127.0.0.1:0", "--registry", os.path.join(tmp, "reg.db"),
             "--port-file", port_file, "--metrics-listen", "127.0.0.1:0",
             "--metrics-port-file", metrics_port_file, "--log-level", "warn"],
            stdout=log, stderr=subprocess.STDOUT)
        try:
            port = wait_for_file(port_file, server)
            metrics_port = wait_for_file(metrics_port_file, server)
            warm = run_load(args.loadgen, port, args.streams, args.warmup_s, args.batch,
                            ["--train-first"])
            if warm["errors"] != 0:
                failures.append("warm-up had %d errors" % warm["errors"])
            rss_before = rss_bytes(server.pid)
            soak = run_load(args.loadgen, port, args.streams, args.duration_s, args.batch, [])
            rss_after = rss_bytes(server.pid)
            growth = (rss_after - rss_before) / rss_before
            print("server RSS after warm-up %.1f MiB, after soak %.1f MiB: growth %+.1f %%"
                  % (rss_before / 2**20, rss_after / 2**20, growth * 100))
            if soak["errors"] != 0:
                failures.append("soak had %d errors: %s" % (soak["errors"], soak["errors_by_code"]))
            if soak["batches"] == 0:
                failures.append("soak answered no batches")
            if growth >= args.max_rss_growth:
                failures.append("RSS grew %.1f %% (limit %.0f %%)"
                                % (growth * 100, args.max_rss_growth * 100))
            # Every stream's server side is gone shortly after its status.
            open_streams = in_flight = None
            for _ in range(100):
                text = scrape(metrics_port)
                open_streams = sample(text, 'gyrocomp_open_streams{kind="Compensate"}')
                in_flight = sample(text, 'gyrocomp_rpc_in_flight{grpc_method="Compensate",'
                                         'grpc_service="gyrocomp.v1.Compensation",'
                                         'grpc_type="bidi_stream"}')
                if open_streams == 0 and in_flight == 0:
                    break
                time.sleep(0.1)
            compensated = sample(text, "gyrocomp_samples_compensated_total")
            print("metrics after the soak: open Compensate streams %s, in flight %s, "
                  "samples compensated %s" % (open_streams, in_flight, compensated))
            if open_streams != 0 or in_flight != 0:
                failures.append("open streams %s / in flight %s after the soak"
                                % (open_streams, in_flight))
            expected = warm["samples"] + soak["samples"]
            if compensated != expected:
                failures.append("samples compensated %s, loadgen sent %d" % (compensated, expected))
        finally:
            server.send_signal(signal.SIGTERM)
            try:
                code = server.wait(timeout=30)
            except subprocess.TimeoutExpired:
                server.kill()
                code = server.wait()
                failures.append("server did not stop within 30 s of SIGTERM")
            if code != 0:
                failures.append("server exited with %d" % code)
            log.close()
            if failures:
                with open(os.path.join(tmp, "server.log")) as f:
                    sys.stdout.write("server log:\n" + f.read()[-4000:])
    for f in failures:
        print("FAIL: " + f)
    print("soak: " + ("ok" if not failures else "%d checks failed" % len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
