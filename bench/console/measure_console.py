#!/usr/bin/env python3
"""Web console speed on a big registry (docs/PERFORMANCE.md "Web console").

Starts gyrocomp-server with --http-listen on a registry seeded by
gyrocomp-seed-registry (BENCH-00000 ...), then
  1. times the JSON API calls behind each page (one keep-alive connection,
     --calls each, random gyros), and
  2. loads each page in headless Chromium --loads times and reads the page's
     data-loaded-ms (ms from navigation start until the page has drawn its
     data: HTML, scripts, styles and API calls included).
Prints Markdown tables of p50 / p90 / p99 / max.

  bench/console/measure_console.py --server build/server/gyrocomp-server \\
      --registry /tmp/gyrocomp-fleet/registry-10000x10.db --gyros 10000
"""

import argparse
import http.client
import os
import random
import shutil
import subprocess
import tempfile
import time


def percentile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def row(name, ms):
    return "| %s | %.1f | %.1f | %.1f | %.1f | %d |" % (
        name, percentile(ms, 0.5), percentile(ms, 0.9), percentile(ms, 0.99), max(ms), len(ms))


def start_server(args, tmp):
    port_file = os.path.join(tmp, "http-port")
    grpc_port_file = os.path.join(tmp, "port")
    log = open(os.path.join(tmp, "server.log"), "w")
    server = subprocess.Popen(
        [args.server, "--listen", "127.0.0.1:0", "--port-file", grpc_port_file,
         "--http-listen", "127.0.0.1:0", "--http-port-file", port_file,
         "--registry", args.registry, "--model-cache", "2000", "--log-level", "warn"],
        stdout=log, stderr=log)
    for _ in range(600):
        if os.path.exists(port_file) and open(port_file).read().strip():
            return server, int(open(port_file).read())
        time.sleep(0.05)
    raise RuntimeError("server did not start")


def api_timings(port, args, rng):
    conn = http.client.HTTPConnection("127.0.0.1", port)

    def get(path):
        t0 = time.perf_counter()
        conn.request("GET", path)
        response = conn.getresponse()
        body = response.read()
        ms = (time.perf_counter() - t0) * 1000
        if response.status != 200:
            raise RuntimeError("%s: %d %s" % (path, response.status, body[:200]))
        return ms

    serial = lambda: "BENCH-%05d" % rng.randrange(args.gyros)
    calls = [
        ("GET /api/v1/gyros (Fleet, first page of 50)", lambda: "/api/v1/gyros?page_size=50"),
        ("GET /api/v1/gyros?prefix= (Fleet search, random 4-digit prefix)",
         lambda: "/api/v1/gyros?page_size=50&prefix=" + serial()[:10]),
        ("GET /api/v1/gyro (Gyro page, random gyro)", lambda: "/api/v1/gyro?serial=" + serial()),
        ("GET /api/v1/model (Model card, random version)",
         lambda: "/api/v1/model?serial=%s&version=%d" % (serial(), rng.randrange(1, args.versions + 1))),
        ("GET /index.html (static, compiled in)", lambda: "/index.html"),
    ]
    lines = []
    for name, path in calls:
        for _ in range(5):
            get(path())  # warm-up
        lines.append(row(name, [get(path()) for _ in range(args.calls)]))
    return lines


def page_timings(port, args, rng, tmp):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium")
    for flag in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--user-data-dir=" + os.path.join(tmp, "profile")]:
        options.add_argument(flag)
    browser = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
    base = "http://127.0.0.1:%d/" % port
    serial = lambda: "BENCH-%05d" % rng.randrange(args.gyros)
    pages = [
        ("Fleet (`index.html`)", "fleet", lambda: "index.html"),
        ("Gyro (`gyro.html`, random gyro)", "gyro", lambda: "gyro.html?serial=" + serial()),
        ("Model card (`model.html`, random version)", "model",
         lambda: "model.html?serial=%s&version=%d" % (serial(), rng.randrange(1, args.versions + 1))),
    ]
    lines = []
    try:
        for name, loaded, path in pages:
            times = []
            for i in range(args.loads + 2):
                browser.get(base + path())
                WebDriverWait(browser, 30).until(
                    lambda b: b.find_element(By.TAG_NAME, "body").get_attribute("data-loaded") == loaded)
                if i >= 2:  # the first loads warm the browser
                    times.append(float(browser.find_element(By.TAG_NAME, "body")
                                       .get_attribute("data-loaded-ms")))
            lines.append(row(name, times))
    finally:
        browser.quit()
    return lines


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--server", required=True)
    parser.add_argument("--registry", required=True)
    parser.add_argument("--gyros", type=int, default=10000)
    parser.add_argument("--versions", type=int, default=10)
    parser.add_argument("--calls", type=int, default=200)
    parser.add_argument("--loads", type=int, default=20)
    args = parser.parse_args()
    tmp = tempfile.mkdtemp(prefix="gyrocomp_console_perf_")
    rng = random.Random(1)
    server, port = start_server(args, tmp)
    try:
        print("| JSON API call | p50 ms | p90 ms | p99 ms | max ms | n |")
        print("|---|---|---|---|---|---|")
        for line in api_timings(port, args, rng):
            print(line)
        print()
        print("| page in headless Chromium (navigation start to data drawn) | p50 ms | p90 ms | p99 ms | max ms | n |")
        print("|---|---|---|---|---|---|")
        for line in page_timings(port, args, rng, tmp):
            print(line)
    finally:
        server.terminate()
        server.wait(20)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
