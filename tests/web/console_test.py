#!/usr/bin/env python3
"""The web console in a real browser (headless Chromium through Selenium).

Starts gyrocomp-server on free loopback ports with a fresh SQLite registry
and a tokens file (admin, navigation, station), trains three versions with
the `gyrocomp` CLI, then loads every page and checks the DOM: the Fleet
table's gyros and versions, the Gyro page's versions and aliases, promoting
an alias through the page (checked through gRPC with `gyrocomp models
history`, which must name the admin token's caller), a navigation token
that may not (no button, and a direct write refused with 403), a write
without the CSRF header refused, the model card's report, an Evaluate
upload whose numbers match `gyrocomp evaluate --json`, and the Live page
receiving updates from a running Compensate stream. Saves a screenshot of
each page into --screenshots.

Exit 77 (skipped) when selenium or chromium is missing.
"""

import argparse
import hashlib
import json
import re
import os
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request

try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait
except ImportError:
    print("python3-selenium missing: skipped")
    sys.exit(77)

ADMIN = "admin-token-0123456789abcdef"
NAV = "nav-token-0123456789abcdefgh"
STATION = "station-token-0123456789abcd"


def wait_file(path, proc, timeout=30):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if os.path.exists(path) and open(path).read().strip():
            return int(open(path).read())
        if proc.poll() is not None:
            raise RuntimeError("gyrocomp-server exited with %d" % proc.returncode)
        time.sleep(0.05)
    raise RuntimeError("no port file " + path)


class Bench:
    def __init__(self, args, tmp):
        self.cli = args.cli
        self.tmp = tmp
        tokens = os.path.join(tmp, "tokens")
        with open(tokens, "w") as f:
            f.write("%s admin alice-admin\n%s navigation nav-bob\n%s station station-7\n"
                    % (ADMIN, NAV, STATION))
        os.chmod(tokens, 0o600)
        port_file = os.path.join(tmp, "port")
        http_port_file = os.path.join(tmp, "http-port")
        self.log = open(os.path.join(tmp, "server.log"), "w")
        self.server = subprocess.Popen(
            [args.server, "--listen", "127.0.0.1:0", "--port-file", port_file,
             "--http-listen", "127.0.0.1:0", "--http-port-file", http_port_file,
             "--registry", os.path.join(tmp, "registry.db"), "--tokens", tokens,
             "--log-level", "warn"], stdout=self.log, stderr=self.log)
        self.grpc = "127.0.0.1:%d" % wait_file(port_file, self.server)
        self.url = "http://127.0.0.1:%d" % wait_file(http_port_file, self.server)

    def gyro(self, *args, token=ADMIN, check=True):
        cmd = [self.cli] + list(args)
        env = dict(os.environ, GYROCOMP_SERVER=self.grpc, GYROCOMP_TOKEN=token)
        r = subprocess.run(cmd, cwd=self.tmp, env=env, capture_output=True, text=True)
        if check and r.returncode != 0:
            raise RuntimeError("%s: %d\n%s%s" % (" ".join(cmd), r.returncode, r.stdout, r.stderr))
        return r

    def close(self):
        self.server.terminate()
        try:
            self.server.wait(20)
        except subprocess.TimeoutExpired:
            self.server.kill()
        self.log.close()


def seed(bench):
    for name, scenario, seed_ in [("train1.csv", "current", 1), ("train2.csv", "startup", 2),
                                  ("test.csv", "current", 1001)]:
        bench.gyro("simulate", "--serial", "WEB-0001", "--scenario", scenario, "--seed",
                   str(seed_), "--out", name)
    common = ["--recipe", "lm", "--set", "restarts=1", "--station", "bench-3"]
    bench.gyro("train", "--serial", "WEB-0001", *common, "--alias", "production", "train1.csv",
               token=ADMIN)
    bench.gyro("train", "--serial", "WEB-0001", *common, "--parent", "1", "--notes", "second",
               "train1.csv", "train2.csv", token=STATION)
    bench.gyro("train", "--serial", "WEB-0002", *common, "train2.csv", token=STATION)


def make_browser(tmp):
    chromium = shutil.which("chromium")
    driver_path = shutil.which("chromedriver")
    if not chromium or not driver_path:
        print("chromium / chromium-driver missing: skipped")
        sys.exit(77)
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--disable-dev-shm-usage", "--window-size=1400,1000",
                 "--user-data-dir=" + os.path.join(tmp, "chromium-profile")]:
        options.add_argument(flag)
    return webdriver.Chrome(service=Service(driver_path), options=options)


class Console:
    def __init__(self, browser, bench, screenshots):
        self.b = browser
        self.bench = bench
        self.screenshots = screenshots
        self.wait = WebDriverWait(browser, 30)

    def sign_in(self, token):
        self.b.get(self.bench.url + "/")
        self.b.execute_script("sessionStorage.setItem('gyrocomp-token', arguments[0])", token)

    def open(self, page, loaded):
        self.b.get(self.bench.url + "/" + page)
        self.wait.until(lambda b: b.find_element(By.TAG_NAME, "body").get_attribute("data-loaded")
                        == loaded)

    def shot(self, name):
        os.makedirs(self.screenshots, exist_ok=True)
        # The whole page: grow the window to the document's height first.
        height = self.b.execute_script("return document.documentElement.scrollHeight")
        self.b.set_window_size(1400, min(max(height + 40, 700), 4000))
        self.b.execute_script("window.scrollTo(0, 0)")
        self.b.save_screenshot(os.path.join(self.screenshots, name + ".png"))
        self.b.set_window_size(1400, 1000)

    def texts(self, css):
        """The rendered text of every element matching css, read in one script call, so a
        table the page re-renders meanwhile cannot leave a stale element behind."""
        return self.b.execute_script(
            "return Array.from(document.querySelectorAll(arguments[0]), (e) => e.innerText.trim());",
            css)

    def fetch(self, path, body, csrf=True, token=ADMIN):
        """A write from the page's own origin with fetch(); returns the HTTP status."""
        return self.b.execute_async_script("""
            const [path, body, csrf, token, done] = arguments;
            const headers = {'Content-Type': 'application/json', 'Authorization': 'Bearer ' + token};
            if (csrf) headers['X-Gyrocomp-CSRF'] = '1';
            fetch(path, {method: 'POST', headers, body: JSON.stringify(body)})
              .then((r) => done(r.status), (e) => done(String(e)));""", path, body, csrf, token)


def check(condition, message):
    if not condition:
        raise AssertionError(message)
    print("ok:", message)


def test_fleet(c):
    c.sign_in(ADMIN)
    c.open("index.html", "fleet")
    serials = c.texts("#fleet-table tbody tr td:first-child")
    check(serials == ["WEB-0001", "WEB-0002"], "Fleet lists both gyros: %s" % serials)
    row = c.b.find_element(By.CSS_SELECTOR, "tr[data-serial='WEB-0001']")
    cells = [td.text for td in row.find_elements(By.TAG_NAME, "td")]
    check(cells[1] == "2" and cells[2] == "v2", "WEB-0001 has 2 versions, newest v2: %s" % cells)
    check("production → v1" in cells[3], "WEB-0001's production alias is at v1")
    check(cells[4] == "lm" and cells[7] == "bench-3", "recipe and station of the newest version")
    check(float(cells[5]) > 0, "held-out ratio shown: %s" % cells[5])
    check(c.b.find_element(By.ID, "who").text == "alice-admin (admin)", "header names the caller")
    c.shot("fleet")
    c.b.find_element(By.ID, "prefix").send_keys("WEB-0002")
    c.b.find_element(By.CSS_SELECTOR, "#search button[type=submit]").click()
    c.wait.until(lambda b: c.texts("#fleet-table tbody tr td:first-child") == ["WEB-0002"])
    print("ok: prefix search finds only WEB-0002")


def test_gyro_promote(c):
    c.open("gyro.html?serial=WEB-0001", "gyro")
    versions = c.texts("#version-table tbody tr td:first-child")
    check(versions == ["v2", "v1"], "versions newest first: %s" % versions)
    parent = c.b.find_element(By.CSS_SELECTOR, "tr[data-version='2'] td:nth-child(2)").text
    check(parent == "v1", "lineage: v2's parent is v1")
    check(not c.b.find_elements(By.CSS_SELECTOR, "button.delete[data-version='1']"),
          "no delete button on the aliased v1")
    check(c.b.find_elements(By.CSS_SELECTOR, "button.delete[data-version='2']"),
          "delete button on the unaliased v2")
    # Promote v2 to production through the page.
    c.b.find_element(By.CSS_SELECTOR, "#promote-version option[value='2']").click()
    c.b.find_element(By.ID, "promote-button").click()
    c.wait.until(lambda b: "moved to v2" in b.find_element(By.ID, "status").text)
    c.wait.until(lambda b: c.texts("#alias-table tr[data-alias='production'] td:nth-child(2)")
                 == ["v2"])
    c.shot("gyro")
    # Through gRPC: the alias moved and the history names the caller.
    history = json.loads(c.bench.gyro("models", "history", "WEB-0001", "--json").stdout)
    events = history if isinstance(history, list) else history.get("events", history)
    last = events[-1]
    check(last.get("to_version") == 2 and last.get("actor") == "alice-admin",
          "gRPC AliasHistory: production moved to v2 by alice-admin: %s" % last)
    # Roll back through the page: production returns to v1 with compare-and-set.
    c.b.find_element(By.CSS_SELECTOR, "button.rollback[data-alias='production']").click()
    c.wait.until(lambda b: c.texts("#alias-table tr[data-alias='production'] td:nth-child(2)")
                 == ["v1"])
    history = json.loads(c.bench.gyro("models", "history", "WEB-0001", "--json").stdout)
    events = history if isinstance(history, list) else history.get("events", history)
    check(events[-1].get("to_version") == 1 and events[-1].get("from_version") == 2,
          "roll back recorded as v2 -> v1")
    # A stale compare-and-set is refused (the alias is at v1, not v2).
    status = c.fetch("/api/v1/alias", {"serial": "WEB-0001", "alias": "production",
                                        "version": 2, "expected_version": 2})
    check(status == 409, "stale expected_version refused with 409: %s" % status)
    status = c.fetch("/api/v1/alias", {"serial": "WEB-0001", "alias": "production",
                                        "version": 2}, csrf=False)
    check(status == 403, "a write without X-Gyrocomp-CSRF is refused with 403: %s" % status)


def test_navigation_cannot(c):
    c.sign_in(NAV)
    c.open("gyro.html?serial=WEB-0001", "gyro")
    check(c.b.find_element(By.ID, "promote").get_attribute("hidden") is not None,
          "navigation role: no promote form")
    check(not c.b.find_elements(By.CSS_SELECTOR, "button.delete, button.rollback"),
          "navigation role: no delete or roll-back buttons")
    status = c.fetch("/api/v1/alias", {"serial": "WEB-0001", "alias": "production", "version": 2},
                     token=NAV)
    check(status == 403, "navigation token's alias move refused with 403: %s" % status)
    status = c.fetch("/api/v1/delete-version", {"serial": "WEB-0001", "version": 2}, token=NAV)
    check(status == 403, "navigation token's delete refused with 403: %s" % status)
    aliases = json.loads(c.bench.gyro("models", "list", "WEB-0001", "--json").stdout)
    check("production" in json.dumps(aliases), "registry unchanged after the refused writes")
    c.sign_in(ADMIN)


def test_model_card(c):
    # A stream on production (v1) with v2 as its shadow: v2's card shows the
    # comparison CompareModels gives.
    c.bench.gyro("compensate", "--serial", "WEB-0001", "--shadow", "2",
                 os.path.join(c.bench.tmp, "test.csv"), "--out",
                 os.path.join(c.bench.tmp, "shadowed.csv"), token=STATION)
    compared = json.loads(c.bench.gyro("models", "compare", "WEB-0001", "--json").stdout)
    check(len(compared["comparisons"]) == 1, "one comparison: %s" % compared)
    want = compared["comparisons"][0]
    c.open("model.html?serial=WEB-0001&version=2", "model")
    rows = c.b.find_elements(By.CSS_SELECTOR, "#comparison-table tbody tr")
    check(len(rows) == 1 and rows[0].get_attribute("data-primary") == "1"
          and rows[0].get_attribute("data-shadow") == "2",
          "model card: one comparison, v1 vs v2 (%d rows)" % len(rows))
    check(int(c.texts("#comparison-table td.samples")[0]) == want["samples"],
          "comparison samples %s = %s" % (c.texts("#comparison-table td.samples"), want["samples"]))
    shown_ratio = float(c.texts("#comparison-table td.ratio")[0])
    check(abs(shown_ratio - want["std_ratio"]) <= 1e-3 * want["std_ratio"],
          "comparison std ratio %s = %s" % (shown_ratio, want["std_ratio"]))
    check(len(c.b.find_elements(By.CSS_SELECTOR, "#comparison-allan tbody tr")) == len(want["allan"]),
          "comparison Allan rows")
    fields = {tr.get_attribute("data-field"): tr.find_element(By.TAG_NAME, "td").text
              for tr in c.b.find_elements(By.CSS_SELECTOR, "#report-table tr")}
    check(fields.get("recipe") == "lm", "model card: recipe lm")
    check(fields.get("layer_sizes") == "3-5-1", "model card: architecture 3-5-1: %s"
          % fields.get("layer_sizes"))
    check(len(fields.get("data_fingerprint", "")) == 64, "model card: data fingerprint")
    check(fields.get("num_records") == "2", "model card: trained on 2 records")
    # The per-record held-out scores stored with the training report, as the
    # registry gives them through gRPC.
    stored = json.loads(c.bench.gyro("models", "show", "WEB-0001", "--version", "2",
                                     "--json").stdout)["report"]
    expected = stored["heldout_records"]
    check(len(expected) == 2, "report of v2 holds 2 held-out records: %s" % expected)
    names = c.texts("#heldout-table tbody tr td.name")
    check(names == [r["name"] for r in expected], "model card held-out records: %s" % names)
    ratios = [float(t) for t in c.texts("#heldout-table tbody tr td.ratio")]
    check(all(abs(a - r["ratio"]) <= 1e-3 * abs(r["ratio"]) for a, r in zip(ratios, expected)),
          "model card held-out ratios %s = report %s" % (ratios, [r["ratio"] for r in expected]))
    samples = [int(t) for t in c.texts("#heldout-table tbody tr td.samples")]
    check(samples == [r["num_samples"] for r in expected], "held-out samples %s" % samples)
    check_validation_traces(c, stored)
    c.b.find_element(By.ID, "files").send_keys(os.path.join(c.bench.tmp, "test.csv"))
    c.b.find_element(By.CSS_SELECTOR, "#plot-form button").click()
    c.wait.until(lambda b: b.find_element(By.TAG_NAME, "body").get_attribute("data-evaluated"))
    charts = [e.get_attribute("data-chart")
              for e in c.b.find_elements(By.CSS_SELECTOR, "#figures svg[data-chart]")]
    check(charts == ["bias-0", "drift-0", "allan-0"], "model card upload plots: %s" % charts)
    check(c.b.find_elements(By.CSS_SELECTOR, "#trace-figures svg[data-chart='trace-bias-0']"),
          "the training's plots stay beside the uploaded ones")
    check_fitted_lines(c, "allan-0", "model card")
    c.shot("model")


def chart_series(c, chart):
    """[(data-series, data-points)] of one chart on the page."""
    return c.b.execute_script("""
        return Array.from(document.querySelectorAll(
            "svg[data-chart='" + arguments[0] + "'] g.series"),
          (g) => [g.getAttribute('data-series'), Number(g.getAttribute('data-points'))]);""", chart)


def check_validation_traces(c, stored):
    """Before any upload, the card plots the training's held-out records from the stored report,
    exactly the traces gRPC GetModel's report_json carries (`gyrocomp models show --json`)."""
    traces = stored.get("validation_traces", [])
    rows = stored["heldout_records"]
    check(len(traces) == len(rows) and
          [t["name"] for t in traces] == [r["name"] for r in rows] and
          [t["num_samples"] for t in traces] == [r["num_samples"] for r in rows],
          "GetModel's report carries a validation trace per held-out record: %s"
          % [(t["name"], t["num_samples"], len(t["t_s"])) for t in traces])
    check(all(0 < len(t["t_s"]) <= 250 and len(t["bias_hz"]) == len(t["t_s"]) ==
              len(t["compensated_bias_hz"]) == len(t["predicted_drift_hz"]) and
              len(t["tau_s"]) == len(t["adev_before_hz"]) == len(t["adev_after_hz"]) > 0
              for t in traces), "traces are decimated to at most 250 points, Allan curves kept")
    check(not c.b.find_elements(By.CSS_SELECTOR, "#figures svg"), "no upload yet")
    options = c.b.execute_script("""return Array.from(document.querySelectorAll(
        '#trace-select option'), (o) => o.getAttribute('data-record'));""")
    check(options == [t["name"] for t in traces], "trace selector lists %s" % options)
    for n, t in enumerate(traces):
        if n > 0:
            c.b.find_element(By.CSS_SELECTOR, "#trace-select option[value='%d']" % n).click()
            c.wait.until(lambda b: b.find_elements(
                By.CSS_SELECTOR, "#trace-figures svg[data-chart='trace-bias-%d']" % n))
        charts = [e.get_attribute("data-chart")
                  for e in c.b.find_elements(By.CSS_SELECTOR, "#trace-figures svg[data-chart]")]
        check(charts == ["trace-bias-%d" % n, "trace-drift-%d" % n, "trace-allan-%d" % n],
              "%s: bias, drift and Allan figures without an upload: %s" % (t["name"], charts))
        points = len(t["t_s"])
        check(chart_series(c, "trace-bias-%d" % n) == [["raw", points], ["compensated", points]],
              "%s: raw and compensated bias, %d points" % (t["name"], points))
        check(chart_series(c, "trace-drift-%d" % n) == [["raw-offset", points], ["drift", points]],
              "%s: predicted drift beside the raw bias" % t["name"])
        taus = len(t["tau_s"])
        check(chart_series(c, "trace-allan-%d" % n) == [["before", taus], ["after", taus]],
              "%s: Allan deviation before and after, %d taus" % (t["name"], taus))
        scale = c.b.find_element(By.CSS_SELECTOR,
                                 "svg[data-chart='trace-allan-%d'] g[data-axis='x']" % n)
        check(scale.get_attribute("data-scale") == "log", "%s: Allan x axis is log" % t["name"])
    c.b.find_element(By.CSS_SELECTOR, "#trace-select option[value='0']").click()
    text = c.bench.gyro("models", "show", "WEB-0001", "--version", "2").stdout
    check('"validation_traces": "%d records' % len(traces) in text,
          "models show (text) names the traces instead of printing them")


def check_fitted_lines(c, chart, where, record=None):
    """The Allan figure draws the fitted IEEE 952 terms as dashed lines named in the legend;
    with `record` (evaluate --json of the same data), exactly its identified terms."""
    fits = c.b.execute_script("""
        return Array.from(document.querySelectorAll(
            "svg[data-chart='" + arguments[0] + "'] g.series[data-series^='fit-']"),
          (g) => [g.getAttribute('data-series'), g.querySelector('path').getAttribute('d'),
                  g.querySelector('path').getAttribute('stroke-dasharray')]);""", chart)
    keys = [k for k, _, _ in fits]
    check(any(k.startswith("fit-before-") for k in keys) and
          any(k.startswith("fit-after-") for k in keys),
          "%s Allan figure has fitted lines before and after: %s" % (where, keys))
    check(all(d.startswith("M") and "L" in d and dash for _, d, dash in fits),
          "%s fitted lines are dashed straight segments" % where)
    legend = c.b.execute_script("""
        return Array.from(document.querySelectorAll(
            "svg[data-chart='" + arguments[0] + "'] g.legend text"), (t) => t.textContent);""",
        chart)
    named = ["%s %s:" % (k.split("-")[2], k.split("-")[1]) for k in keys]
    check(all(any(t.startswith(n) for t in legend) for n in named),
          "%s legend names every fitted line with its value: %s" % (where, legend))
    if record is not None:
        letters = {"angle_random_walk": "N", "bias_instability": "B", "rate_random_walk": "K",
                   "rate_ramp": "R"}
        want = sorted("fit-%s-%s" % (side, letters[term])
                      for side in ("before", "after")
                      for term, t in record["noise_" + side].items() if t["identified"])
        check(sorted(keys) == want, "%s fitted lines = identified terms %s" % (where, want))


def without_heldout_records(src, dst):
    """An export file (core/model/export_file.h) like one written before the training report had
    per-record held-out scores and validation traces: the same file with those keys taken out of
    its report and the SHA-256 trailer recomputed."""
    data = open(src, "rb").read()
    head, (meta_len,) = data[:12], struct.unpack("<Q", data[12:20])
    meta = json.loads(data[20:20 + meta_len])
    report = json.loads(meta["report_json"])
    report.pop("heldout_basis")
    report.pop("heldout_records")
    report.pop("validation_traces")
    meta["report_json"] = json.dumps(report, separators=(",", ":"))
    new_meta = json.dumps(meta, separators=(",", ":")).encode()
    body = head + struct.pack("<Q", len(new_meta)) + new_meta + data[20 + meta_len:-32]
    open(dst, "wb").write(body + hashlib.sha256(body).digest())


def test_old_report_model_card(c):
    """A version whose stored report predates the per-record held-out scores (imported from an
    older export) still shows its report, and the card says it has no held-out rows."""
    c.bench.gyro("models", "export", "WEB-0002", "--version", "1", "--out", "v1.gyroexp")
    without_heldout_records(os.path.join(c.bench.tmp, "v1.gyroexp"),
                            os.path.join(c.bench.tmp, "old.gyroexp"))
    imported = json.loads(c.bench.gyro("models", "import", "WEB-0002", "old.gyroexp",
                                       "--json").stdout)
    version = imported["model"]["version"]
    c.open("model.html?serial=WEB-0002&version=%d" % version, "model")
    fields = {tr.get_attribute("data-field"): tr.find_element(By.TAG_NAME, "td").text
              for tr in c.b.find_elements(By.CSS_SELECTOR, "#report-table tr")}
    check(fields.get("recipe") == "lm" and "validation_ratio" in fields,
          "old report still shown: %s" % sorted(fields))
    check(c.b.find_elements(By.ID, "heldout-missing") and
          not c.b.find_elements(By.ID, "heldout-table"),
          "old report: the card says it has no per-record held-out scores")
    check(c.b.find_elements(By.ID, "traces-missing") and
          not c.b.find_elements(By.CSS_SELECTOR, "#trace-select, #trace-figures svg"),
          "old report: no training plots, the card says they need an upload")
    check(c.b.find_elements(By.CSS_SELECTOR, "#plot-form input#files"),
          "old report: the upload form is there")


def datasheet_value(c, figure, unit):
    cell = c.b.find_element(By.CSS_SELECTOR, "#datasheet-table tr[data-figure='%s'][data-unit='%s'] "
                            "td.after" % (figure, unit)).text
    return None if cell == "not identifiable" else float(cell.split(" ")[0])


def test_evaluate(c):
    # With a scale factor in the registry the datasheet is in deg/h too.
    c.bench.gyro("gyros", "set-scale-factor", "WEB-0001", "--hz-per-deg-per-h", "1.5")
    c.open("evaluate.html", "evaluate")
    c.b.find_element(By.ID, "serial").send_keys("WEB-0001")
    selector = c.b.find_element(By.ID, "selector")
    selector.clear()
    selector.send_keys("2")
    c.b.find_element(By.ID, "files").send_keys(os.path.join(c.bench.tmp, "test.csv"))
    c.b.find_element(By.ID, "evaluate-button").click()
    c.wait.until(lambda b: b.find_element(By.TAG_NAME, "body").get_attribute("data-evaluated"))
    ratio = float(c.b.find_element(By.CSS_SELECTOR, "#score-table tr.overall td.ratio").text)
    cli = json.loads(c.bench.gyro("evaluate", "--serial", "WEB-0001", "--version", "2",
                                  "test.csv", "--json").stdout)
    expected = cli["overall"]["ratio"]
    check(abs(ratio - expected) <= 1e-3 * abs(expected), "Evaluate page ratio %s = CLI %s"
          % (ratio, expected))
    series = [e.get_attribute("data-series") for e in
              c.b.find_elements(By.CSS_SELECTOR, "svg[data-chart='allan-0'] g.series")]
    check(series[:2] == ["before", "after"], "Allan figure has before and after: %s" % series)
    check_fitted_lines(c, "allan-0", "Evaluate page", cli["records"][0])
    both = json.loads(c.bench.gyro("evaluate", "--serial", "WEB-0001", "--version", "2",
                                   "test.csv", "--units", "both", "--json").stdout)["overall"]
    for figure, hz_key, deg_key in [("angle_random_walk", "value_hz_sqrt_s", "value_deg_per_sqrt_h"),
                                    ("bias_instability", "value_hz", "value_deg_per_h"),
                                    ("rate_random_walk", "value_hz_per_sqrt_s",
                                     "value_deg_per_h_per_sqrt_h")]:
        term = both["noise_after"][figure]
        for unit, key in [(None, hz_key), ("deg", deg_key)]:
            rows = c.b.find_elements(By.CSS_SELECTOR, "#datasheet-table tr[data-figure='%s']" % figure)
            shown_unit = rows[0 if unit is None else 1].get_attribute("data-unit")
            shown = datasheet_value(c, figure, shown_unit)
            want = term[key] if term["identified"] else None
            check((shown is None and want is None) or
                  (shown is not None and want is not None and abs(shown - want) <= 1e-3 * abs(want)),
                  "datasheet %s after in %s: page %s, CLI %s" % (figure, shown_unit, shown, want))
    check(len(c.b.find_elements(By.CSS_SELECTOR, "#datasheet-table tr[data-unit='°/h']")) == 3,
          "datasheet has the stabilities and B in deg/h")
    scale = c.b.find_element(By.CSS_SELECTOR, "svg[data-chart='allan-0'] g[data-axis='x']")
    check(scale.get_attribute("data-scale") == "log", "Allan x axis is logarithmic")
    c.shot("evaluate")


def test_live(c):
    # A bench writing a CSV that `gyrocomp compensate --follow` streams.
    src = os.path.join(c.bench.tmp, "test.csv")
    live = os.path.join(c.bench.tmp, "live.csv")
    lines = open(src).read().splitlines()
    with open(live, "w") as f:
        f.write("\n".join(lines[:200]) + "\n")
    env = dict(os.environ, GYROCOMP_SERVER=c.bench.grpc, GYROCOMP_TOKEN=STATION)
    follower = subprocess.Popen([c.bench.cli, "compensate", "--serial", "WEB-0001", "--follow",
                                 "--poll-s", "0.05", live, "--out", os.path.join(c.bench.tmp, "live-out.csv")],
                                env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    stop = threading.Event()

    def feed():
        i = 200
        while not stop.is_set() and i < len(lines):
            with open(live, "a") as f:
                f.write("\n".join(lines[i:i + 20]) + "\n")
            i += 20
            time.sleep(0.1)

    feeder = threading.Thread(target=feed)
    feeder.start()
    try:
        c.open("live.html", "live")
        c.wait.until(lambda b: b.find_elements(By.CSS_SELECTOR, "#stream-table button.watch"))
        cells = c.texts("#stream-table tbody tr td")
        check("WEB-0001" in cells and "token \"station-7\"" in " ".join(cells),
              "Live lists the stream with its serial and station: %s" % cells)
        c.b.find_element(By.CSS_SELECTOR, "#stream-table button.watch").click()
        c.wait.until(lambda b: int(b.find_element(By.ID, "live-updates").text) >= 3)
        first = int(c.b.find_element(By.ID, "live-samples").text)
        time.sleep(1.5)
        later = int(c.b.find_element(By.ID, "live-samples").text)
        check(later > first, "Live samples keep rising (%d -> %d)" % (first, later))
        check(float(c.b.find_element(By.ID, "live-std-raw").text) > 0, "rolling std of raw bias")
        flagged = c.b.find_element(By.ID, "live-flagged").text
        check(re.fullmatch(r"\d+ of \d+", flagged) is not None, "Live flagged count: %r" % flagged)
        check(c.b.find_element(By.ID, "live-sigma").text.startswith("no confidence"),
              "Live: the one-member lm model gives no confidence")
        check(c.b.find_element(By.ID, "live-alarm").text == "no", "Live: no drift alarm")
        check(c.b.find_elements(By.CSS_SELECTOR, "#live-figure svg g[data-series='compensated']"),
              "Live figure draws the compensated bias")
        c.shot("live")
    finally:
        stop.set()
        feeder.join()
        follower.terminate()
        follower.wait(20)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--server", required=True)
    parser.add_argument("--cli", required=True)
    parser.add_argument("--screenshots", required=True)
    args = parser.parse_args()
    args.server = os.path.abspath(args.server)
    args.cli = os.path.abspath(args.cli)
    tmp = tempfile.mkdtemp(prefix="gyrocomp_web_")
    bench = Bench(args, tmp)
    browser = None
    try:
        seed(bench)
        browser = make_browser(tmp)
        c = Console(browser, bench, args.screenshots)
        test_fleet(c)
        test_gyro_promote(c)
        test_navigation_cannot(c)
        test_model_card(c)
        test_old_report_model_card(c)
        test_evaluate(c)
        test_live(c)
        print("web console: all checks passed; screenshots in", args.screenshots)
    finally:
        if browser is not None:
            browser.quit()
        bench.close()
        if os.environ.get("GYROCOMP_KEEP_TMP"):
            print("kept", tmp)
        else:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
