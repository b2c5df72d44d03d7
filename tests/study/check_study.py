#!/usr/bin/python3
"""ctest study.*: the study runner (tools/study/pcdd_study.py) on small cases.

  apply     how settings are applied (OpenFOAM entry, LIGGGHTS variable, pattern, env) to a
            made-up case folder, and the errors bad specs get (naming the setting/entry)
  settling  the runner on tutorials/settlingSphere, 0.06 s (600 gas steps): the reference,
            a variant that must differ (gas step 1e-3 s) and the reference run again as the
            noise run. The reference against itself: every error exactly 0 (a serial coupled
            run is deterministic); the variant differs; the true error (terminal velocity
            against the Schiller-Naumann root the case's reference program computes) is
            |v - u_t| / u_t of the run's own check.json, recomputed here; the CSV has a row a
            variant, the markdown table marks the Pareto front, the PNGs exist.
usage: check_study.py apply|settling REPO WORKDIR"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402

MODE, REPO, WORK = positional(__doc__, "MODE", "REPO", "WORKDIR")
REPO, WORK = os.path.abspath(REPO), os.path.abspath(WORK)
RUNNER = os.path.join(REPO, "tools", "study", "pcdd_study.py")
sys.path.insert(0, os.path.join(REPO, "tools", "study"))
failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def study(spec_text, name, expect_ok=True, args=()):
    d = os.path.join(WORK, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    spec = os.path.join(d, "spec.toml")
    open(spec, "w").write(spec_text)
    r = subprocess.run([sys.executable, RUNNER, spec, "--out", os.path.join(d, "out"), *args],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=1200)
    print(r.stdout[-3000:])
    if expect_ok and r.returncode != 0:
        sys.exit(f"FAIL: the runner exited with {r.returncode}")
    return r, os.path.join(d, "out")


def mode_apply():
    import study_apply
    case = os.path.join(WORK, "apply-case")
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(os.path.join(case, "system"))
    open(os.path.join(case, "system", "controlDict"), "w").write(
        "deltaT          2e-6;\nendTime 0.1;\nsub { deltaT 1; }\n")
    open(os.path.join(case, "in.x"), "w").write("variable        h index 135e-6\nvariable k equal 3\n")
    open(os.path.join(case, "system", "fvSolution"), "w").write(
        "p { solver PCG; tolerance 1e-8; }\nU { solver PBiCGStab; tolerance 1e-12; }\n")
    env = {}
    study_apply.apply({"file": "system/controlDict", "entry": "endTime"}, "t", 0.5, case, env)
    study_apply.apply({"file": "system/controlDict", "entry": "deltaT", "all": True}, "dt", 1e-5, case, env)
    study_apply.apply({"file": "in.x", "variable": "h", "scale": 54e-6}, "h", 2.0, case, env)
    study_apply.apply({"file": "system/fvSolution", "pattern": r"(\bp\s+\{[^}]*tolerance\s+)[^;]+",
                       "replace": r"\g<1>{value}"}, "tol", 1e-6, case, env)
    study_apply.apply({"env": "X"}, "x", 3, case, env)
    cd = open(os.path.join(case, "system", "controlDict")).read()
    check("endTime 0.5;" in cd, "entry: endTime set to 0.5")
    check(cd.count("deltaT          1e-05;") == 1 and "deltaT 1e-05;" in cd, "entry all: both deltaT set")
    check("variable        h index 0.000108" in open(os.path.join(case, "in.x")).read(),
          "variable with scale: h = 2 x 54e-6")
    fv = open(os.path.join(case, "system", "fvSolution")).read()
    check("tolerance 1e-06;" in fv and "tolerance 1e-12;" in fv, "pattern: only p's tolerance set")
    check(env == {"X": "3"}, "env: X = 3")
    for how, words in (({"file": "system/controlDict", "entry": "deltaT"}, ["dt", "2 matches", "all = true"]),
                       ({"file": "system/controlDict", "entry": "nope"}, ["dt", "no entry", "nope"]),
                       ({"file": "missing", "entry": "a"}, ["dt", "missing"]),
                       ({"env": "A", "entry": "b"}, ["dt", "exactly one"])):
        try:
            study_apply.apply(how, "dt", 1, case, env)
            check(False, f"{how}: an error")
        except SystemExit as e:
            check(all(w in str(e) for w in words), f"{how}: error names {words}: {e}")
    # A spec without a reference, and a sweep of a setting that has no [settings] entry.
    r, _ = study("case = '.'\nrun = 'true'\nobserve = 'echo {}'\n", "no-reference", expect_ok=False)
    check(r.returncode != 0 and "'reference'" in r.stdout, "a spec without [reference]: error names it")
    r, _ = study("case = '.'\nrun = 'true'\nobserve = 'echo {}'\n[settings]\na = {env = 'A'}\n"
                 "[reference]\na = 1\n[sweep]\nb = [2]\n", "bad-sweep", expect_ok=False)
    check(r.returncode != 0 and "'b'" in r.stdout, "a sweep of an unknown setting: error names it")
    # A sweep whose values a command prints (the tutorials' drag studies: pcdd_drag_beta --list).
    import pcdd_study
    spec = {"reference": {"law": "B"}, "settings": {"law": {"env": "L"}},
            "sweep": {"law": {"command": "printf 'A\\nB\\nC\\n'"}}}
    names = [n for n, _, _ in pcdd_study.variants_of(spec, WORK)]
    check(names == ["reference", "law=A", "law=C"],
          f"sweep from a command's output, the reference's value not run twice: {names}")
    spec["sweep"]["law"]["command"] = "exit 3"
    try:
        pcdd_study.variants_of(spec, WORK)
        check(False, "a sweep command that fails: an error")
    except SystemExit as e:
        check("'law'" in str(e) and "exited 3" in str(e), f"a sweep command that fails: {e}")


def mode_settling():
    case = os.path.join(REPO, "tutorials", "settlingSphere")
    spec = f"""title = "ctest: settlingSphere 0.06 s"
case = "{case}"
run = "./Allrun"
observe = "cat check.json"
timeout = 300
copy_ignore = ["study"]
[env]
PCDD_REPO = "{REPO}"
PCDD_SETTLING_TIME = "0.06"
[settings]
dt_cfd = {{ env = "PCDD_SETTLING_DT_CFD" }}
[reference]
dt_cfd = 1e-4
[sweep]
dt_cfd = [1e-3]
[noise]
dt_cfd = 1e-4
[[error]]
name = "u_t true"
observable = "v_terminal"
against = "true:u_t_root"
[[error]]
name = "v vs ref"
observable = "v_terminal"
[[error]]
name = "v noise"
observable = "v_terminal"
kind = "noise"
"""
    _, out = study(spec, "settling")
    res = {r["name"]: r for r in json.load(open(os.path.join(out, "results.json")))["variants"]}
    check(set(res) == {"reference", "dt_cfd=0.001", "noise"}, f"three variants ran: {sorted(res)}")
    for r in res.values():
        check(r["status"] == "ok", f"{r['name']}: status ok ({r['status']})")
    ref, var, noise = res["reference"], res["dt_cfd=0.001"], res["noise"]
    check(ref["errors"]["v vs ref"] == 0.0, "reference against itself: error exactly 0")
    check(noise["errors"]["v vs ref"] == 0.0 and noise["observables"] == ref["observables"] | {
        k: noise["observables"][k] for k in ("cost_wall", "cost_cpu")},
        "the reference run again (noise run): identical observables, error exactly 0")
    check(var["errors"]["v vs ref"] > 1e-9, f"gas step 1e-3 s differs: {var['errors']['v vs ref']:.3g}")
    check(var["observables"]["v_terminal"] != ref["observables"]["v_terminal"], "its velocity differs")
    check(var["errors"]["v noise"] == math.inf, "noise error with a zero spread: inf")
    for r in res.values():
        o = r["observables"]
        want = abs(o["v_terminal"] - o["u_t_root"]) / o["u_t_root"]
        check(abs(r["errors"]["u_t true"] - want) <= 1e-15 * want and want > 0,
              f"{r['name']}: true error {r['errors']['u_t true']:.6g} = |v - u_t| / u_t {want:.6g}")
        check(r["wall"] == o["cost_wall"], f"{r['name']}: the case's own run time is the cost")
    rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
    check([r["variant"] for r in rows] == ["reference", "dt_cfd=0.001", "noise"], "CSV: a row a variant")
    md = open(os.path.join(out, "results.md")).read()
    check("◆" in md and "| reference (ref.) |" in md, "markdown table with the Pareto front marked")
    for png in ("u_t_true.png", "v_vs_ref.png"):
        check(os.path.getsize(os.path.join(out, png)) > 1000, f"plot {png} written")
    # --jobs 2: the same three runs two at a time give the same observables (serial coupled
    # runs are deterministic), in the spec's order, each with its own CPU time from the OS.
    _, out2 = study(spec, "settling-jobs", args=("--jobs", "2"))
    res2 = json.load(open(os.path.join(out2, "results.json")))["variants"]
    check([r["name"] for r in res2] == ["reference", "dt_cfd=0.001", "noise"],
          f"--jobs 2: results in the spec's order: {[r['name'] for r in res2]}")
    for r in res2:
        one = res[r["name"]]
        same = {k: v for k, v in r["observables"].items() if not k.startswith("cost_")} == \
            {k: v for k, v in one["observables"].items() if not k.startswith("cost_")}
        check(r["status"] == "ok" and same, f"--jobs 2: {r['name']} ran with the observables of --jobs 1")
        cpu, cpu1 = r.get("cpu_total", r["cpu"]), one.get("cpu_total", one["cpu"])
        check(0.5 * cpu1 < cpu < 2 * cpu1,
              f"--jobs 2: {r['name']}'s own CPU time {cpu:.2f} s (serial {cpu1:.2f} s)")


{"apply": mode_apply, "settling": mode_settling}[MODE]()
if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("all checks passed")
