#!/usr/bin/python3
"""pcdd-study: error against run time for the settings of a case that cost.

usage: pcdd_study.py SPEC.toml [--out DIR] [--only NAME,NAME] [--jobs N] [--replot] [--keep]

SPEC (TOML, paths relative to the spec's folder) names a case folder, the command that runs
it, the command that prints its observables (one JSON object), how each setting is applied,
the reference settings and the variants. Every variant runs in its own copy of the case, one
after the other (--jobs N: N at a time, for cases that use one core each; the times a study
compares are then taken on a machine the runs share), with a progress line and an ETA.
The study writes to DIR (default: study-<spec name> next to the spec):
  results.json  every variant's settings, status, wall and CPU time, observables
  results.csv   setting values, wall time, CPU time, status, each error (one row a variant)
  results.md    the same as a markdown table, with the Pareto-optimal rows marked
  <error>.png   each error against wall time, the Pareto front drawn, the reference labelled
--replot rebuilds the tables and plots from results.json without running anything.
The format and a worked example: tools/study/README.md.
"""
import argparse
import json
import math
import os
import signal
import shutil
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_errors  # noqa: E402
import study_apply  # noqa: E402
import study_report  # noqa: E402


def fail(message):
    sys.exit(f"pcdd-study: ERROR: {message}")


def load_spec(path):
    try:
        with open(path, "rb") as f:
            spec = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        fail(f"cannot read the spec {path}: {e}")
    for key in ("case", "run", "observe", "reference"):
        if key not in spec:
            fail(f"the spec {path} has no '{key}' entry (see tools/study/README.md)")
    known = {"title", "case", "run", "observe", "timeout", "env", "settings", "reference",
             "sweep", "variant", "noise", "error", "copy_ignore", "repeat", "cost"}
    for key in spec:
        if key not in known:
            fail(f"the spec {path} has an unknown entry '{key}' (known: {', '.join(sorted(known))})")
    settings = spec.get("settings", {})
    for name in spec["reference"]:
        if name not in settings:
            fail(f"reference setting '{name}' has no [settings.{name}] saying how to apply it")
    return spec


def sweep_values(name, values, spec_dir):
    """A sweep's values: a list, or { command = "..." }, the words the command prints (run by
    bash in the spec's folder), e.g. every drag law of pcdd::core (pcdd_drag_beta --list)."""
    if isinstance(values, dict):
        if set(values) != {"command"} or not isinstance(values["command"], str):
            fail(f"sweep of '{name}' must be a list of values or {{ command = \"...\" }}")
        proc = subprocess.run(["bash", "-c", values["command"]], cwd=spec_dir, text=True,
                              stdout=subprocess.PIPE)
        if proc.returncode != 0:
            fail(f"sweep of '{name}': command '{values['command']}' exited {proc.returncode}")
        values = proc.stdout.split()
    if not isinstance(values, list) or not values:
        fail(f"sweep of '{name}' must be a non-empty list of values")
    return values


def variants_of(spec, spec_dir="."):
    """The reference, then each one-at-a-time sweep value, then the explicit variants, then
    the noise run: a list of (name, settings, role)."""
    ref = dict(spec["reference"])
    out = [("reference", ref, "reference")]
    seen = {json.dumps(ref, sort_keys=True)}

    def add(name, values, role):
        key = json.dumps(values, sort_keys=True)
        if role != "noise" and key in seen:
            return
        seen.add(key)
        out.append((name, values, role))

    for name, values in spec.get("sweep", {}).items():
        if name not in spec.get("settings", {}):
            fail(f"sweep of '{name}': no [settings.{name}] saying how to apply it")
        for v in sweep_values(name, values, spec_dir):
            add(f"{name}={v}", {**ref, name: v}, "sweep")
    for i, var in enumerate(spec.get("variant", [])):
        var = dict(var)
        name = var.pop("name", f"variant{i + 1}")
        for k in var:
            if k not in spec.get("settings", {}):
                fail(f"variant '{name}': setting '{k}' has no [settings.{k}]")
        add(name, {**ref, **var}, "variant")
    if "noise" in spec:
        noise = dict(spec["noise"])
        for k in noise:
            if k not in spec.get("settings", {}):
                fail(f"[noise]: setting '{k}' has no [settings.{k}]")
        add("noise", {**ref, **noise}, "noise")
    names = [n for n, _, _ in out]
    if len(set(names)) != len(names):
        fail(f"two variants share a name: {names}")
    return out


def as_command(value, what):
    if isinstance(value, str):
        return ["bash", "-c", value]
    if isinstance(value, list) and all(isinstance(w, str) for w in value):
        return value
    fail(f"'{what}' must be a string (run by bash) or a list of words")


def run_variant(spec, spec_dir, name, values, workdir, timeout):
    case = os.path.normpath(os.path.join(spec_dir, spec["case"]))
    if not os.path.isdir(case):
        fail(f"case folder {case} does not exist")
    # A folder name OpenFOAM accepts (no spaces, no quotes): other characters become '_'.
    safe = "".join(c if c.isalnum() or c in "._=+-" else "_" for c in name)
    dest = os.path.join(workdir, "runs", safe)
    shutil.rmtree(dest, ignore_errors=True)
    ignore = shutil.ignore_patterns(*spec.get("copy_ignore", []))
    shutil.copytree(case, dest, symlinks=True, ignore=ignore)
    env = dict(os.environ)
    # A case copied out of the tree finds the repository's python/ (python/pcdd) through it.
    env.setdefault("PCDD_REPO", os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")))
    env["PCDD_STUDY_CASE"] = case
    env["PCDD_STUDY_VARIANT"] = name
    for k, v in spec.get("env", {}).items():
        env[k] = os.path.expandvars(str(v).replace("{case}", case).replace("{spec_dir}", spec_dir))
    for setting, value in values.items():
        study_apply.apply(spec["settings"][setting], setting, value, dest, env)
    record = {"name": name, "settings": values, "folder": dest}
    # The run's output goes next to its folder: a case's Allclean may remove its own logs.
    record["log"] = dest + ".log"
    with open(record["log"], "w") as log:
        proc = subprocess.Popen(as_command(spec["run"], "run"), cwd=dest, env=env, stdout=log,
                                stderr=subprocess.STDOUT, start_new_session=True)
    # The run's own CPU time (it and the children it waited for), from the OS when it is
    # reaped: right also when other variants run at the same time (--jobs).
    timed_out = threading.Event()

    def stop():
        timed_out.set()
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass

    timer = threading.Timer(timeout, stop)
    start = time.monotonic()
    timer.start()
    _, status, usage = os.wait4(proc.pid, 0)
    timer.cancel()
    proc.returncode = os.waitstatus_to_exitcode(status)
    record["exit"] = "timeout" if timed_out.is_set() else proc.returncode
    record["wall"] = time.monotonic() - start
    record["cpu"] = usage.ru_utime + usage.ru_stime
    obs = subprocess.run(as_command(spec["observe"], "observe"), cwd=dest, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
    if obs.returncode == 0:
        try:
            record["observables"] = json.loads(obs.stdout)
        except json.JSONDecodeError as e:
            record["observables"] = None
            record["observe_error"] = f"observables are not JSON: {e}"
    else:
        record["observables"] = None
        record["observe_error"] = (obs.stderr or obs.stdout).strip()[-400:]
    o = record["observables"]
    # A case may time its own run (e.g. the coupled part without set-up and report).
    if isinstance(o, dict):
        for key, field in (("cost_wall", "wall"), ("cost_cpu", "cpu")):
            if isinstance(o.get(key), (int, float)):
                record[field + "_total"] = record[field]
                record[field] = float(o[key])
    if record["exit"] == 0 and o is not None:
        record["status"] = "ok"
    elif o is not None:
        record["status"] = f"ran, exit {record['exit']}"
    else:
        record["status"] = f"failed (exit {record['exit']})"
    return record


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("spec")
    ap.add_argument("--out")
    ap.add_argument("--only", action="append",
                    help="variant names to (re-)run, comma-separated or the option repeated; "
                         "the others' results are kept")
    ap.add_argument("--replot", action="store_true", help="tables and plots from results.json")
    ap.add_argument("--keep", action="store_true", help="keep every variant's run folder")
    ap.add_argument("--jobs", type=int, default=1,
                    help="variants run at the same time (default 1: the times are then each "
                         "run's own; with more they share the machine)")
    args = ap.parse_args()
    if args.jobs < 1:
        fail(f"--jobs is {args.jobs}, not a whole number >= 1")
    spec_path = os.path.abspath(args.spec)
    spec_dir = os.path.dirname(spec_path)
    spec = load_spec(spec_path)
    stem = os.path.splitext(os.path.basename(spec_path))[0]
    workdir = os.path.abspath(args.out or os.path.join(spec_dir, f"study-{stem}"))
    os.makedirs(workdir, exist_ok=True)
    results_path = os.path.join(workdir, "results.json")
    variants = variants_of(spec, spec_dir)
    errors = study_errors.parse(spec.get("error", []))

    old = {}
    if os.path.exists(results_path):
        with open(results_path) as f:
            old = {r["name"]: r for r in json.load(f)["variants"]}
    if args.replot:
        if not old:
            fail(f"--replot: no {results_path}")
        records = [old[n] for n, _, _ in variants if n in old]
    else:
        only = None
        if args.only:
            names = {n for n, _, _ in variants}
            only = set()
            for item in args.only:  # a whole name (which may hold commas) or a comma list
                only |= {item} if item in names else set(item.split(","))
        if only:
            unknown = only - {n for n, _, _ in variants}
            if unknown:
                fail(f"--only: no variant named {', '.join(sorted(unknown))}")
        todo = [(n, v, r) for n, v, r in variants if only is None or n in only]
        timeout = float(spec.get("timeout", 3600))
        todo_names = {t[0] for t in todo}
        progress = {"done": 0, "time": 0.0}
        lock = threading.Lock()

        def one(item):
            n, v, r = item
            with lock:
                print(f"[study] {n} ...", flush=True)
            rec = run_variant(spec, spec_dir, n, v, workdir, timeout)
            # repeat = N: the fastest of N runs (observables of the first; a case's runs are
            # deterministic in serial), against the start-up noise of short runs.
            for _ in range(int(spec.get("repeat", 1)) - 1):
                if rec["status"] != "ok":
                    break
                again = run_variant(spec, spec_dir, n, v, workdir, timeout)
                if again["status"] != "ok":  # a failed repeat's time says nothing
                    rec["status"] = f"a repeat failed: {again['status']}"
                    break
                rec["wall"], rec["cpu"] = min(rec["wall"], again["wall"]), min(rec["cpu"], again["cpu"])
            rec["role"] = r
            with lock:
                progress["done"] += 1
                progress["time"] += rec.get("wall_total", rec["wall"])
                k = progress["done"]
                left = len(todo) - k
                eta = progress["time"] / k * left / args.jobs
                print(f"[study {k}/{len(todo)}] {n}: {rec['status']}, wall {rec['wall']:.1f} s, "
                      f"CPU {rec['cpu']:.1f} s; {left} to go, ETA {eta / 60:.1f} min", flush=True)
                if rec["status"] != "ok":
                    with open(rec["log"], errors="replace") as f:
                        tail = [l.rstrip() for l in f.readlines()[-3:]]
                    print(f"    see {rec['log']} and {rec['folder']}; the run's last lines:\n      "
                          + "\n      ".join(tail), flush=True)
                    if rec["exit"] == 0 and rec.get("observe_error"):
                        print(f"    observables: {rec['observe_error']}", flush=True)
                if not args.keep and rec["status"] == "ok":
                    shutil.rmtree(rec["folder"], ignore_errors=True)
                done[n] = rec
                # The results so far (in the spec's order), so an interrupted study keeps them.
                so_far = [done.get(x, old.get(x)) for x, _, _ in variants]
                with open(results_path, "w") as f:
                    json.dump({"spec": spec_path, "variants": [y for y in so_far if y]}, f, indent=1)
            return rec

        done = {}
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            list(pool.map(one, todo))
        records = []
        for n, _, _ in variants:
            if n in todo_names:
                records.append(done[n])
            elif n in old:
                records.append(old[n])
    ref = next((r for r in records if r["role"] == "reference"), None)
    if ref is None or ref.get("observables") is None:
        fail("the reference variant has no observables: nothing to compare against")
    noise = next((r for r in records if r["role"] == "noise"), None)
    for rec in records:
        rec["errors"] = study_errors.evaluate(errors, rec, ref, noise)
    with open(results_path, "w") as f:
        json.dump({"spec": spec_path, "variants": records}, f, indent=1)
    study_report.write(spec, records, errors, workdir)
    print(f"pcdd-study: {len(records)} variants; tables and plots in {workdir}")
    bad = [r["name"] for r in records if r["status"] != "ok"]
    if bad:
        print(f"pcdd-study: not ok: {', '.join(bad)} (their rows say why)")


if __name__ == "__main__":
    main()
