#!/usr/bin/env python3
"""Does watching a Compensate stream on the console's Live page slow it?
(docs/PERFORMANCE.md "Web console", the Live tap.)

Starts gyrocomp-server with --http-listen on a fresh SQLite registry, has
gyrocomp-loadgen train a model for LIVE-0001, then drives one Compensate
stream at full speed (gyrocomp-loadgen compensate --streams 1) in arms,
alternately unwatched and watched, in one run:
  unwatched  nobody reads the stream's tap;
  watched    a console client holds GET /api/v1/live?stream=ID open for the
             whole arm (the Live page's event stream: one figure and rolling
             stds every 0.5 s), and a second client polls GET
             /api/v1/streams every 0.5 s (the Live page's list).
A full-speed stream is the hardest case: a 1 kHz bench stream uses a small
fraction of what one full-speed stream gets, so a slowdown of the full-speed
stream bounds the 1 kHz one. Prints samples/s per arm and the median of
each kind.

  bench/console/measure_live_tap.py --server build/server/gyrocomp-server \\
      --loadgen build/bench/loadgen/gyrocomp-loadgen [--batch 10] [--arms 6]
"""

import argparse
import http.client
import json
import os
import statistics
import subprocess
import tempfile
import threading
import time

SERIAL = "LIVE-0001"


def wait_port(path, server):
    for _ in range(600):
        if os.path.exists(path) and open(path).read().strip():
            return int(open(path).read())
        if server.poll() is not None:
            raise RuntimeError("server exited")
        time.sleep(0.05)
    raise RuntimeError("server did not start")


def loadgen(args, grpc_port, extra):
    cmd = [args.loadgen, "--target", "127.0.0.1:%d" % grpc_port, "--serial", SERIAL,
           "--channels", "1", "--duration-s", str(args.seconds), "--json", "compensate",
           "--streams", "1", "--batch", str(args.batch)] + extra
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def samples_per_s(proc):
    out, err = proc.communicate(timeout=600)
    if proc.returncode != 0:
        raise RuntimeError("loadgen failed: " + err)
    for line in out.splitlines():
        line = line.strip()
        if line.startswith("{"):
            j = json.loads(line)
            for key in ("samples_per_s", "samples_per_second"):
                if key in j:
                    return float(j[key])
            raise RuntimeError("no samples/s in " + line)
    raise RuntimeError("no JSON line in loadgen output:\n" + out)


def watch(http_port, stop, stats):
    """The Live page: the stream list, then the stream's event stream."""
    conn = http.client.HTTPConnection("127.0.0.1", http_port, timeout=10)
    stream_id = None
    while stream_id is None and not stop.is_set():
        conn.request("GET", "/api/v1/streams")
        streams = json.loads(conn.getresponse().read())["streams"]
        if streams:
            stream_id = streams[0]["id"]
        else:
            time.sleep(0.02)
    if stream_id is None:
        return
    poller_conn = http.client.HTTPConnection("127.0.0.1", http_port, timeout=10)

    def poll():
        while not stop.is_set():
            poller_conn.request("GET", "/api/v1/streams")
            poller_conn.getresponse().read()
            stats["polls"] += 1
            stop.wait(0.5)

    poller = threading.Thread(target=poll, daemon=True)
    poller.start()
    events = http.client.HTTPConnection("127.0.0.1", http_port, timeout=10)
    events.request("GET", "/api/v1/live?stream=%s" % stream_id)
    response = events.getresponse()
    while not stop.is_set():
        line = response.fp.readline()
        if not line:
            break
        if line.startswith(b"event: update"):
            stats["updates"] += 1
    events.close()
    poller.join()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--server", required=True)
    parser.add_argument("--loadgen", required=True)
    parser.add_argument("--batch", type=int, default=10)
    parser.add_argument("--seconds", type=float, default=8)
    parser.add_argument("--arms", type=int, default=6, help="arms in all, alternating")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        log = open(os.path.join(tmp, "server.log"), "w")
        server = subprocess.Popen(
            [args.server, "--listen", "127.0.0.1:0", "--port-file", os.path.join(tmp, "port"),
             "--http-listen", "127.0.0.1:0", "--http-port-file", os.path.join(tmp, "http-port"),
             "--registry", os.path.join(tmp, "registry.db"), "--log-level", "warn"],
            stdout=log, stderr=log)
        try:
            grpc_port = wait_port(os.path.join(tmp, "port"), server)
            http_port = wait_port(os.path.join(tmp, "http-port"), server)
            first = loadgen(args, grpc_port, ["--train-first", "--max-batches", "1"])
            samples_per_s(first)
            results = {"unwatched": [], "watched": []}
            for arm in range(args.arms):
                kind = "unwatched" if arm % 2 == 0 else "watched"
                stop = threading.Event()
                stats = {"updates": 0, "polls": 0}
                watcher = None
                proc = loadgen(args, grpc_port, [])
                if kind == "watched":
                    watcher = threading.Thread(target=watch, args=(http_port, stop, stats))
                    watcher.start()
                rate = samples_per_s(proc)
                stop.set()
                if watcher is not None:
                    watcher.join(timeout=15)
                    if stats["updates"] == 0:
                        raise RuntimeError("the watcher got no update events")
                results[kind].append(rate)
                print("arm %d %-9s %12.0f samples/s  (%d updates, %d list polls)" %
                      (arm + 1, kind, rate, stats["updates"], stats["polls"]), flush=True)
            a = statistics.median(results["unwatched"])
            b = statistics.median(results["watched"])
            print("median unwatched %.0f samples/s, watched %.0f samples/s: %+.1f %%" %
                  (a, b, 100.0 * (b - a) / a))
        finally:
            server.terminate()
            server.wait(timeout=30)


if __name__ == "__main__":
    main()
