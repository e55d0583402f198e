#!/usr/bin/env python3
"""The `--format mat` files (docs/MATLAB.md), read back with scipy.io.loadmat.

Offline: simulates four modehop/startup records, fits a model (`gyrocomp
fit`), then checks that
  * `apply --format mat` holds the CSV output's columns bit for bit, the
    model's weights and normalisation in named fields (members, W, b,
    anchoring, hop tracking, mode levels, confidence), and the live path's
    decided intensity consistent with the series;
  * `score --format mat` holds the numbers of `score --json`.
Remote (a real gyrocomp-server on a loopback port, SQLite registry, tokens
file): trains a version (`gyrocomp train`), then checks that
  * `compensate --format mat` equals `compensate`'s CSV bit for bit, across
    two records;
  * `evaluate --format mat` holds the numbers of `evaluate --json`;
  * `models export --format mat` holds the version's registry metadata and
    the same model as `apply --format mat` run on the .gyroexp export.
With --octave it also runs matlab/gyrocomp_drift.m in GNU Octave on the
apply outputs (the offline model, and the exported registry model against
the server's answers) and requires the reproduced compensation within
1e-9 Hz of gyrocomp's; exit 77 (skipped) when octave is missing.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
    import scipy.io as sio
except ImportError:
    print("python3-scipy missing (scripts/setup test)")
    sys.exit(1)

TOKEN = "admin-token-0123456789abcdef"
TOLERANCE_HZ = 1e-9


def load(path):
    return sio.loadmat(path, squeeze_me=True, struct_as_record=False, chars_as_strings=True)


def fields(s):
    return list(s._fieldnames)


def check(cond, what):
    if not cond:
        raise AssertionError(what)


class Cli:
    def __init__(self, binary, tmp):
        self.binary = binary
        self.tmp = tmp
        self.env = dict(os.environ)
        self.env.pop("GYROCOMP_SERVER", None)
        self.env["GYROCOMP_TOKEN"] = TOKEN

    def run(self, *args):
        cmd = [self.binary] + list(args)
        r = subprocess.run(cmd, cwd=self.tmp, env=self.env, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError("%s: %d\n%s%s" % (" ".join(cmd), r.returncode, r.stdout, r.stderr))
        return r.stdout

    def path(self, name):
        return os.path.join(self.tmp, name)


def read_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8",
                         comments=None)


def check_series(series, csv, what):
    for name in ["t_s", "bias_hz", "intensity_v", "compensated_bias_hz", "predicted_drift_hz",
                 "live_flags", "drift_sigma_hz"]:
        check(name in fields(series), "%s: no field %s" % (what, name))
        check(np.array_equal(np.atleast_1d(getattr(series, name)), csv[name]),
              "%s: %s differs from the CSV's" % (what, name))


def check_model(model, what):
    want = ["serial", "recipe", "sample_period_s", "normaliser", "anchored", "members", "hops",
            "mode_offset", "mode_slope", "confidence_scale", "preprocess"]
    check(fields(model) == want, "%s: model fields %s" % (what, fields(model)))
    check(fields(model.normaliser) == ["bias_min_hz", "bias_max_hz", "intensity_min_v",
                                       "intensity_max_v"], what + ": normaliser fields")
    members = np.atleast_1d(model.members)
    check(len(members) >= 2, what + ": an ensemble")
    for m in members:
        sizes = np.atleast_1d(m.layer_sizes).astype(int)
        W, b = np.atleast_1d(m.W), np.atleast_1d(m.b)
        check(len(W) == len(sizes) - 1 and len(b) == len(sizes) - 1, what + ": layers")
        flat = []
        for l in range(len(W)):
            w = np.atleast_2d(W[l])
            if sizes[l + 1] == 1:
                w = w.reshape(1, sizes[l])
            check(w.shape == (sizes[l + 1], sizes[l]), what + ": W shape %s" % (w.shape,))
            flat += [w.flatten(order="F"), np.atleast_1d(b[l])]
        check(np.array_equal(np.concatenate(flat), np.atleast_1d(m.params)),
              what + ": W and b are not the params")
    check(model.anchored == 1, what + ": the default recipe is anchored")
    check(model.hops.enabled == 1 and len(np.atleast_1d(model.hops.levels)) >= 1,
          what + ": modehop training records give hop tracking")
    check(len(np.atleast_1d(model.mode_offset)) == len(np.atleast_1d(model.hops.levels)),
          what + ": one mode level per mode")
    check(model.confidence_scale > 0, what + ": confidence")


def check_live(live, series, what):
    through = np.atleast_1d(live.decided_through)
    decided = np.atleast_1d(live.decided_intensity_v)
    check(len(through) == len(np.atleast_1d(series.t_s)), what + ": decided_through per sample")
    check(np.all(np.diff(through) >= 0) and through[-1] <= len(decided),
          what + ": decided_through counts decided values")
    check(fields(live.options.intensity)[0] == "max_hold", what + ": guard options")


def check_scores(evaluation, document, what):
    """Every number of the --json document is in the .mat at the same place."""
    def walk(mat, doc, where):
        if isinstance(doc, dict):
            for key, value in doc.items():
                check(hasattr(mat, key), "%s: no field %s" % (what, where + key))
                walk(getattr(mat, key), value, where + key + ".")
        elif isinstance(doc, list) and doc and isinstance(doc[0], dict):
            if all(isinstance(v, (int, float)) or v is None for e in doc for v in e.values()):
                for key in doc[0]:  # a table: one column per key
                    col = np.atleast_1d(getattr(mat, key))
                    want = np.array([np.nan if e[key] is None else e[key] for e in doc], float)
                    check(np.array_equal(col, want, equal_nan=True),
                          "%s: %s differs" % (what, where + key))
            else:
                elements = np.atleast_1d(mat)
                check(len(elements) == len(doc), what + ": " + where + " length")
                for i, e in enumerate(doc):
                    walk(elements[i], e, where + "(%d)." % (i + 1))
        elif isinstance(doc, bool):
            check(bool(mat) == doc, "%s: %s" % (what, where))
        elif isinstance(doc, (int, float)):
            check(float(mat) == float(doc), "%s: %s = %r, JSON %r" % (what, where, mat, doc))
        elif isinstance(doc, str):
            check(str(mat) == doc, "%s: %s" % (what, where))
    walk(evaluation, document, "")


def octave_max_diff(octave, source_dir, model_mat, apply_mat, reference_mat, tmp):
    """max |reproduced - gyrocomp| over compensated, drift and sigma."""
    script = (
        "addpath('%s'); M = load('%s'); A = load('%s'); R = load('%s');"
        "out = gyrocomp_drift(M.model, A.live, R.series.bias_hz);"
        "d = [max(abs(out.compensated_bias_hz - R.series.compensated_bias_hz)),"
        "     max(abs(out.predicted_drift_hz - R.series.predicted_drift_hz)),"
        "     max(abs(out.drift_sigma_hz - R.series.drift_sigma_hz))];"
        "printf('diff %%.17g %%.17g %%.17g\\n', d);"
        % (os.path.join(source_dir, "matlab"), model_mat, apply_mat, reference_mat))
    r = subprocess.run([octave, "--no-gui", "--no-window-system", "--quiet", "--norc",
                        "--eval", script], cwd=tmp, capture_output=True, text=True)
    line = [l for l in r.stdout.splitlines() if l.startswith("diff ")]
    if r.returncode != 0 or not line:
        raise RuntimeError("octave: %d\n%s%s" % (r.returncode, r.stdout, r.stderr))
    return [float(x) for x in line[0].split()[1:]]


def offline(cli):
    for name, scenario, seed in [("train1.csv", "modehop", 1), ("train2.csv", "modehop", 2),
                                 ("train3.csv", "startup", 3), ("test.csv", "modehop", 7)]:
        cli.run("simulate", "--serial", "MAT-1", "--scenario", scenario, "--seed", str(seed),
                "--duration-s", "3000", "--out", name)
    cli.run("fit", "--serial", "MAT-1", "--out", "m.gyroexp", "train1.csv", "train2.csv",
            "train3.csv")
    cli.run("apply", "--model", "m.gyroexp", "test.csv", "--out", "applied.csv")
    cli.run("apply", "--model", "m.gyroexp", "test.csv", "--format", "mat", "--out",
            "applied.mat")
    a = load(cli.path("applied.mat"))
    check(a["gyrocomp"].file_format == "gyrocomp-mat" and a["gyrocomp"].verb == "apply",
          "apply: the gyrocomp header")
    check_series(a["series"], read_csv(cli.path("applied.csv")), "apply")
    check(a["series"].record_names == "test.csv", "apply: record name")
    check_model(a["model"], "apply")
    check_live(a["live"], a["series"], "apply")

    # A bridged gap (10 samples missing) and one over the bridging limit
    # (the features restart): the live log's gap values and restart.
    rows = read_csv(cli.path("test.csv"))
    with open(cli.path("gapped.csv"), "w") as f:
        f.write("t_s,bias_hz,intensity_v\n")
        for k, r in enumerate(rows):
            if 1000 <= k < 1010:
                continue
            t = float(r["t_s"]) + (2000.0 if k >= 2000 else 0.0)
            f.write("%r,%r,%r\n" % (t, float(r["bias_hz"]), float(r["intensity_v"])))
    cli.run("apply", "--model", "m.gyroexp", "gapped.csv", "--format", "mat", "--out",
            "gapped.mat")
    g = load(cli.path("gapped.mat"))["live"]
    check(g.counts.gaps == 1 and g.counts.gap_resets == 1, "apply: one gap bridged, one reset")
    check(np.atleast_1d(g.feature_restarts).size == 1, "apply: one feature restart")

    # A training record: its hops go to modes the model knows (the test
    # record's go to one it does not), so the mode levels count.
    cli.run("apply", "--model", "m.gyroexp", "train1.csv", "--format", "mat", "--out",
            "train1.mat")

    document = json.loads(cli.run("score", "--model", "m.gyroexp", "test.csv", "--json"))
    cli.run("score", "--model", "m.gyroexp", "test.csv", "--format", "mat", "--out", "scored.mat")
    s = load(cli.path("scored.mat"))
    check_scores(s["evaluation"], document, "score")
    check(fields(s["evaluation"].overall.adev_before) == ["adev_hz", "tau_s"],
          "score: the Allan curve as columns")
    print("offline: apply and score .mat files checked")


def start_server(server, tmp):
    tokens = os.path.join(tmp, "tokens")
    with open(tokens, "w") as f:
        f.write("%s admin mat-admin\n" % TOKEN)
    os.chmod(tokens, 0o600)
    port_file = os.path.join(tmp, "port")
    log = open(os.path.join(tmp, "server.log"), "w")
    proc = subprocess.Popen([server, "--listen", "127.0.0.1:0", "--port-file", port_file,
                             "--registry", os.path.join(tmp, "registry.db"), "--tokens", tokens,
                             "--log-level", "warn"], stdout=log, stderr=log)
    deadline = time.time() + 60
    while time.time() < deadline:
        if os.path.exists(port_file) and open(port_file).read().strip():
            return proc, "127.0.0.1:%d" % int(open(port_file).read())
        if proc.poll() is not None:
            raise RuntimeError("gyrocomp-server exited with %d" % proc.returncode)
        time.sleep(0.05)
    raise RuntimeError("gyrocomp-server did not come up")


def remote(cli, server):
    proc, address = start_server(server, cli.tmp)
    try:
        cli.env["GYROCOMP_SERVER"] = address
        cli.run("train", "--serial", "MAT-1", "--alias", "production", "train1.csv", "train2.csv", "train3.csv")
        # Two records in one CSV: the series' record index and names.
        a, b = read_csv(cli.path("test.csv")), read_csv(cli.path("train3.csv"))
        with open(cli.path("two.csv"), "w") as f:
            f.write("t_s,bias_hz,intensity_v,record\n")
            for rows, name in [(a, "r1"), (b, "r2")]:
                for t, bias, i in zip(rows["t_s"], rows["bias_hz"], rows["intensity_v"]):
                    f.write("%r,%r,%r,%s\n" % (float(t), float(bias), float(i), name))
        cli.run("compensate", "--serial", "MAT-1", "two.csv", "--out", "remote.csv",
                "--batch-samples", "700")
        cli.run("compensate", "--serial", "MAT-1", "two.csv", "--format", "mat", "--out",
                "remote.mat", "--batch-samples", "700")
        c = load(cli.path("remote.mat"))
        check_series(c["series"], read_csv(cli.path("remote.csv")), "compensate")
        check(list(c["series"].record_names) == ["two.csv#r1", "two.csv#r2"],
              "compensate: record names")
        check(np.array_equal(np.unique(c["series"].record), [1, 2]), "compensate: record index")
        check(c["stream"].version == 1, "compensate: the stream's version")

        document = json.loads(cli.run("evaluate", "--serial", "MAT-1", "test.csv", "--json"))
        cli.run("evaluate", "--serial", "MAT-1", "test.csv", "--format", "mat", "--out",
                "evaluated.mat")
        check_scores(load(cli.path("evaluated.mat"))["evaluation"], document, "evaluate")

        cli.run("models", "export", "MAT-1", "--out", "v1.gyroexp")
        cli.run("models", "export", "MAT-1", "--format", "mat", "--out", "v1.mat")
        e = load(cli.path("v1.mat"))
        check_model(e["model"], "models export")
        reg = e["registry"]
        check(reg.serial == "MAT-1" and reg.version == 1, "models export: registry metadata")
        check(reg.report.ensemble_size == len(np.atleast_1d(e["model"].members)) and
              reg.report.confidence_scale == e["model"].confidence_scale,
              "models export: the training report as a struct")
        check(isinstance(reg.parent_version, np.ndarray) and reg.parent_version.size == 0,
              "models export: no parent version is []")
        cli.run("apply", "--model", "v1.gyroexp", "test.csv", "--format", "mat", "--out",
                "v1-applied.mat")
        v = load(cli.path("v1-applied.mat"))
        for name in fields(e["model"]):
            if name == "members":
                for m1, m2 in zip(np.atleast_1d(e["model"].members),
                                  np.atleast_1d(v["model"].members)):
                    check(np.array_equal(m1.params, m2.params), "export: member params")
            elif name in ("normaliser", "hops", "preprocess"):
                for f in fields(getattr(e["model"], name)):
                    x, y = getattr(getattr(e["model"], name), f), getattr(getattr(v["model"], name), f)
                    check(np.array_equal(x, y), "export: model.%s.%s" % (name, f))
            else:
                check(np.array_equal(getattr(e["model"], name), getattr(v["model"], name)),
                      "export: model." + name)
        # Record r1 of the stream is test.csv: the local live path gives the
        # server's answers.
        first = np.atleast_1d(c["series"].record) == 1
        check(np.array_equal(np.atleast_1d(c["series"].compensated_bias_hz)[first],
                             v["series"].compensated_bias_hz), "apply = compensate on r1")
        cli.run("compensate", "--serial", "MAT-1", "test.csv", "--format", "mat", "--out",
                "remote-test.mat")
        print("remote: compensate, evaluate and models export .mat files checked")
    finally:
        proc.terminate()
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            proc.kill()


def octave_checks(cli, octave, source_dir):
    cases = [("offline model", "applied.mat", "applied.mat", "applied.mat"),
             ("offline model, gaps", "gapped.mat", "gapped.mat", "gapped.mat"),
             ("offline model, known modes", "train1.mat", "train1.mat", "train1.mat"),
             ("exported model vs the server's answers", "v1.mat", "v1-applied.mat",
              "remote-test.mat")]
    for what, model_mat, apply_mat, reference_mat in cases:
        d = octave_max_diff(octave, source_dir, model_mat, apply_mat, reference_mat, cli.tmp)
        print("octave, %s: max |diff| compensated %.3g Hz, drift %.3g Hz, sigma %.3g Hz"
              % (what, d[0], d[1], d[2]))
        check(all(x <= TOLERANCE_HZ for x in d), "%s: over %g Hz" % (what, TOLERANCE_HZ))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cli", required=True)
    p.add_argument("--server", required=True)
    p.add_argument("--source-dir", required=True)
    p.add_argument("--octave", action="store_true", help="also run gyrocomp_drift.m in Octave")
    args = p.parse_args()
    octave = shutil.which("octave-cli") or shutil.which("octave")
    if args.octave and not octave:
        print("octave missing (scripts/setup octave): skipped")
        return 77
    with tempfile.TemporaryDirectory(prefix="gyrocomp-mat-") as tmp:
        if os.environ.get("GYROCOMP_MAT_TEST_DIR"):  # keep the files to look at
            tmp = os.environ["GYROCOMP_MAT_TEST_DIR"]
            os.makedirs(tmp, exist_ok=True)
        cli = Cli(args.cli, tmp)
        offline(cli)
        remote(cli, args.server)
        if args.octave:
            octave_checks(cli, octave, args.source_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
