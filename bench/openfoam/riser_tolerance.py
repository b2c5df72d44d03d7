#!/usr/bin/env python3
"""The micro riser's gas solver settings against cost and physics (bench/openfoam/README.md,
"Session 3: riser gas solver tolerance").

For each linear-solver setting of SETTINGS (the `solvers` block of the tutorial's
system/fvSolution; PIMPLE left as it is: 1 outer, 2 PISO correctors) it runs a copy of
tutorials/microRiser
  * coupled: pcddFoam + pcdd-liggghts over the socket (as Allrun does), the tutorial's fill
    (make_particles.py randomslab ... seed 1), for --time simulated seconds;
  * G: pcddFoam alone, particleSource { type none; } (the gas solve without particles);
and the reference setting (the first) once more with another fill (seed 2): the fill-to-fill
difference, the scale against which a setting's effect is judged.

Per run: pcddFoam's CPU time (wait4: user + system) per gas step, and from its ExecutionTime
without the start-up; the iterations of the two p solves per step (first corrector: p,
second: pFinal) and of U; the continuity errors pcddFoam prints after the final corrector
(sum local, global) and the cumulative one; the cell-mean |alpha change| per gas step (gas
writes at half time and at the end: |alpha(T) - alpha(T/2)| / (T/2 steps) cell by cell,
averaged; a lower bound of the per-step change, by the triangle inequality), the scale the
continuity error is compared with; the outputs: the inlet-mean p (p = 0 at the outlet: the
pressure drop, in Pa) and outlet-mean U at every gas step (surfaceFieldValue function objects
added to the copy's controlDict), their time means and largest difference at any step; the
same from the last gas write (bottom cell row - top cell row, top row) and the whole p and U
fields; the cumulative drag impulse on the particles and its conservation
(momentumExchange.dat), the drag of the last step (conservation.dat), the DEM's last thermo
line (kinetic energy, mean eps_i, mean v_y) and the particle velocities of the last dump
(largest and rms difference); each compared with the reference setting on the same fill.
--perf: pcddFoam under `perf record`, and the share of its CPU in the p solve.

usage: riser_tolerance.py BUILD WORKDIR [--time 0.001] [--repeat 1] [--only S0,S1,...]
                          [--no-coupled] [--perf]
Writes WORKDIR/figures.md (the tables, also printed) and WORKDIR/results.json. Needs
blockMesh (and perf for --perf) on PATH.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
TUTORIAL = os.path.join(REPO, "tutorials", "microRiser")
MAKE = os.path.join(REPO, "liggghts-plugin", "tools", "make_particles.py")
DT_DEM, RATIO = 2.5e-7, 8
NX, NY = 10, 160
RHO_G = 1.28  # kg/m^3 (constant/transportProperties; p is kinematic)

U_NOW = "U { solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }\n    UFinal { $U; }"
# name -> (label, solvers block body)
SETTINGS = {
    "S0": ("PCG/DIC 1e-10, relTol 0 (now)",
           "p { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }\n    pFinal { $p; }\n    " + U_NOW),
    "S1": ("PCG/DIC 1e-8, relTol 0",
           "p { solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0; }\n    pFinal { $p; }\n    " + U_NOW),
    "S2": ("PCG/DIC p 1e-7 relTol 0.01, pFinal 1e-8 relTol 0",
           "p { solver PCG; preconditioner DIC; tolerance 1e-7; relTol 0.01; }\n"
           "    pFinal { $p; tolerance 1e-8; relTol 0; }\n    " + U_NOW),
    "S3": ("PCG/DIC p 1e-6 relTol 0.05, pFinal 1e-7 relTol 0",
           "p { solver PCG; preconditioner DIC; tolerance 1e-6; relTol 0.05; }\n"
           "    pFinal { $p; tolerance 1e-7; relTol 0; }\n    " + U_NOW),
    "S4": ("GAMG/GaussSeidel 1e-10, relTol 0",
           "p { solver GAMG; smoother GaussSeidel; tolerance 1e-10; relTol 0; }\n    pFinal { $p; }\n    " + U_NOW),
    "S5": ("GAMG/GaussSeidel 1e-8, relTol 0",
           "p { solver GAMG; smoother GaussSeidel; tolerance 1e-8; relTol 0; }\n    pFinal { $p; }\n    " + U_NOW),
    "S6": ("GAMG/GaussSeidel p 1e-7 relTol 0.01, pFinal 1e-8 relTol 0",
           "p { solver GAMG; smoother GaussSeidel; tolerance 1e-7; relTol 0.01; }\n"
           "    pFinal { $p; tolerance 1e-8; relTol 0; }\n    " + U_NOW),
    # Not a candidate: the round-off-level perturbation of tests/coupled-mpi (1e-10 -> 1e-11),
    # to tell how far two runs that differ at round-off drift apart particle by particle.
    "R": ("PCG/DIC 1e-11, relTol 0 (round-off perturbation of S0)",
          "p { solver PCG; preconditioner DIC; tolerance 1e-11; relTol 0; }\n    pFinal { $p; }\n    " + U_NOW),
}


def fail(msg):
    raise SystemExit("riser_tolerance: " + msg)


def sub(path, pattern, repl, count=1):
    text = open(path).read()
    new, n = re.subn(pattern, repl, text)
    if n != count:
        fail(f"{path}: '{pattern}' matched {n} times, expected {count} (has the tutorial changed?)")
    open(path, "w").write(new)


def make_case(work, name, setting, nsteps, seed, coupled):
    case = os.path.join(work, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns(
        "log.*", "post", "report", "VTK", "postProcessing", "polyMesh", "processor*",
        "coupling.endpoint", "riser.data", "[1-9]*", "0.*"))
    os.makedirs(os.path.join(case, "post"))
    sub(os.path.join(case, "system", "fvSolution"), r"(?s)solvers\s*\{.*?\n\}",
        "solvers\n{\n    " + SETTINGS[setting][1] + "\n}")
    # Every gas step's solver lines are read from the log (parse_log): log every step.
    with open(os.path.join(case, "constant", "pcddProperties"), "a") as f:
        f.write("\nlogInterval 1;\n")
    control = os.path.join(case, "system", "controlDict")
    sub(control, r"(?m)^endTime\s+[^;]*;", f"endTime         {nsteps * DT_DEM!r};")
    # Two gas writes: half time and the end (alpha change per step, outputs).
    sub(control, r"(?m)^writeInterval\s+[^;]*;", f"writeInterval   {nsteps // RATIO // 2};")
    sub(control, r"(?m)^writePrecision\s+[^;]*;", "writePrecision  17;")
    # Every gas step: mean p on the inlet (p = 0 at the outlet: the pressure drop) and mean U on
    # the outlet, for time series of the outputs (postProcessing/<name>/0/surfaceFieldValue.dat).
    with open(control, "a") as f:
        f.write("functions\n{\n")
        for name, patch, field in (("pInlet", "inlet", "p"), ("UOutlet", "outlet", "U")):
            f.write(f"    {name} {{ type surfaceFieldValue; libs (\"libfieldFunctionObjects.so\"); "
                    f"regionType patch; name {patch}; operation areaAverage; fields ({field}); "
                    f"writeFields false; log false; writePrecision 17; }}\n")
        f.write("}\n")
    if coupled:
        inp = os.path.join(case, "in.microRiser")
        sub(inp, r"thermo          2000", "thermo          400")
        sub(inp, r"thermo_modify   norm no", "thermo_modify   norm no format float %.17g")
        sub(inp, r"dump_modify     d sort id",
            "dump_modify     d sort id format \"%d" + " %.17g" * 9 + "\"")
        r = subprocess.run([sys.executable, MAKE, "randomslab", "riser.data", "8230", "2.5e-3", "40e-3",
                            "54e-6", str(seed)], cwd=case, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            fail("make_particles.py failed:\n" + r.stdout)
    else:
        sub(os.path.join(case, "constant", "pcddProperties"), r"particleSource\s*\{[^}]*\}",
            "particleSource { type none; }")
    r = subprocess.run(["blockMesh"], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        fail(f"blockMesh failed in {case}:\n{r.stdout[-2000:]}")
    return case


sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
from pcdd import ReadError, foam, liggghts  # noqa: E402
from pcdd.proc import wait_rusage  # noqa: E402  (exit code and CPU seconds of a process)
from pcdd.tables import read_table  # noqa: E402


def run_case(case, build, nsteps, coupled, perf=False):
    foam_exe = os.path.join(build, "bin", "pcddFoam")
    # --perf: pcddFoam under perf record (sampled call graphs), for the share of its CPU time
    # spent solving p (p_share below); the CPU times of such runs include perf's.
    foam_cmd = (["perf", "record", "-q", "--call-graph", "dwarf,16384", "-F", "499", "-o", "perf.data"]
                if perf else []) + [foam_exe]
    lmp_exe = os.path.join(build, "liggghts-plugin", "pcdd-liggghts")
    t0 = time.time()
    foam = subprocess.Popen(foam_cmd, cwd=case, stdout=open(os.path.join(case, "log.pcddFoam"), "w"),
                            stderr=subprocess.STDOUT)
    res = {}
    if coupled:
        ep = os.path.join(case, "coupling.endpoint")
        for _ in range(1200):
            if os.path.exists(ep) and open(ep).read().strip():
                break
            if foam.poll() is not None:
                fail(f"pcddFoam stopped before writing its endpoint: {case}/log.pcddFoam")
            time.sleep(0.025)
        else:
            fail(f"pcddFoam wrote no endpoint: {case}")
        lmp = subprocess.Popen([lmp_exe, "-in", "in.microRiser", "-log", "log.liggghts",
                                "-var", "endpoint", open(ep).read().strip(), "-var", "nsteps", str(nsteps),
                                "-var", "dump_every", str(nsteps), "-var", "vtk_every", str(100 * nsteps)],
                               cwd=case, stdout=open(os.path.join(case, "log.liggghts.screen"), "w"),
                               stderr=subprocess.STDOUT)
        lrc, res["dem_cpu"] = wait_rusage(lmp, 1800)
        if lrc != 0:
            foam.kill()
            fail(f"pcdd-liggghts exited with {lrc}: {case}/log.liggghts.screen")
    frc, res["gas_cpu"] = wait_rusage(foam, 1800)
    res["wall"] = time.time() - t0
    if frc != 0:
        fail(f"pcddFoam exited with {frc}: {case}/log.pcddFoam")
    return res


NUM = r"([-+0-9.eE]+|nan|inf)"


def p_share(case):
    """Share of pcddFoam's samples inside the scalar matrix solve (fvMatrix<double>: only p is
    a scalar equation here), callees included."""
    r = subprocess.run(["perf", "report", "-i", "perf.data", "--children", "--sort", "sym", "--stdio"],
                       cwd=case, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    m = re.search(r"^\s+([0-9.]+)%\s+[0-9.]+%\s+\[\.\] Foam::fvMatrix<double>::solveSegregated$", r.stdout, re.M)
    if not m:
        fail(f"{case}: no fvMatrix<double>::solveSegregated in perf report")
    return float(m.group(1)) / 100


def parse_log(case, nsteps_gas):
    text = open(os.path.join(case, "log.pcddFoam"), errors="replace").read()
    p_it = [int(x) for x in re.findall(r"Solving for p, Initial residual = \S+, Final residual = \S+, "
                                        r"No Iterations (\d+)", text)]
    u_it = [int(x) for x in re.findall(r"Solving for U[xy], Initial residual = \S+, Final residual = \S+, "
                                        r"No Iterations (\d+)", text)]
    cont = [tuple(float(v) for v in m) for m in re.findall(
        r"time step continuity errors : sum local = " + NUM + ", global = " + NUM + ", cumulative = " + NUM,
        text)]
    if len(p_it) != 2 * nsteps_gas or len(cont) != 2 * nsteps_gas:
        fail(f"{case}/log.pcddFoam: {len(p_it)} p solves, {len(cont)} continuity lines for "
             f"{nsteps_gas} gas steps (expected 2 per step)")
    final = cont[1::2]  # after the second (final) corrector
    # CPU per gas step without the start-up: ExecutionTime of the last step minus the first's.
    ex = [float(x) for x in re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", text)]
    return {
        "cpu_step": (ex[-1] - ex[0]) / (len(ex) - 1), "cpu_startup": ex[0],
        "p_iter_first": sum(p_it[0::2]) / nsteps_gas, "p_iter_final": sum(p_it[1::2]) / nsteps_gas,
        "u_iter": sum(u_it) / max(1, len(u_it)),
        "cont_local_mean": sum(c[0] for c in final) / nsteps_gas,
        "cont_local_max": max(c[0] for c in final),
        "cont_global_max": max(abs(c[1]) for c in final),
        "cont_cumulative": final[-1][2],
    }


def read_field(path, vector):
    """One value per cell (vectors as lists); a uniform field repeated over the NX x NY cells."""
    try:
        values = foam.internal_field(path, NX * NY)
    except ReadError as e:
        fail(str(e))
    return [list(v) for v in values] if vector else values


def times(case):
    return foam.time_dirs(case)


def gas_outputs(case, nsteps_gas):
    t = times(case)
    if len(t) != 2:
        fail(f"{case}: gas writes {t}, expected two (half time, end)")
    out = {}
    p = read_field(os.path.join(case, t[-1], "p"), False)
    U = read_field(os.path.join(case, t[-1], "U"), True)
    out["p"], out["U"] = p, U
    out["dp_Pa"] = RHO_G * (sum(p[:NX]) - sum(p[-NX:])) / NX  # blockMesh: x fastest, then y
    out["U_out"] = sum(u[1] for u in U[-NX:]) / NX
    if os.path.exists(os.path.join(case, t[-1], "alpha")):
        a1 = read_field(os.path.join(case, t[0], "alpha"), False)
        a2 = read_field(os.path.join(case, t[-1], "alpha"), False)
        k = nsteps_gas - nsteps_gas // 2
        out["dalpha_step"] = sum(abs(x - y) for x, y in zip(a1, a2)) / len(a1) / k
        out["alpha"] = a2
    for name, key in (("pInlet", "dp_series"), ("UOutlet", "Uout_series")):
        f = os.path.join(case, "postProcessing", name, "0", "surfaceFieldValue.dat")
        vals = []
        for l in open(f):
            if l.strip() and not l.startswith("#"):
                w = l.replace("(", " ").replace(")", " ").split()
                vals.append(RHO_G * float(w[1]) if name == "pInlet" else float(w[2]))
        if len(vals) != nsteps_gas:
            fail(f"{f}: {len(vals)} rows, expected {nsteps_gas}")
        out[key] = vals
        out[key.replace("series", "tmean")] = sum(vals) / len(vals)
    pp = os.path.join(case, "postProcessing", "pcddFoam")
    me = os.path.join(pp, "momentumExchange.dat")
    if os.path.exists(me):
        rows = read_table(me)
        last = rows[-1]
        imp, diff, pend = last[13:16], last[16:19], last[19:22]
        out["impulse_y"] = imp[1]
        out["mom_cons"] = max(abs(d - q) for d, q in zip(diff, pend)) / max(abs(v) for v in imp)
    cf = os.path.join(pp, "conservation.dat")
    rows = read_table(cf) if os.path.exists(cf) else []
    if rows:  # none without particles
        out["drag_y_end"] = rows[-1][2]
        out["drag_sum_err"] = max(max(abs(r[1 + i] - r[4 + i]) for i in range(3)) /
                                  max(1e-300, max(abs(r[1 + i]) for i in range(3))) for r in rows)
    return out


def dem_outputs(case):
    rows = [[float(v) for v in line.split()]
            for b in liggghts.thermo_blocks(os.path.join(case, "log.liggghts")) if len(b.header) == 10
            for line in b.lines]
    if not rows:
        fail(f"{case}/log.liggghts: no thermo lines")
    last = rows[-1]
    dumps = sorted((f for f in os.listdir(os.path.join(case, "post")) if f.endswith(".dump")),
                   key=lambda f: int(re.findall(r"\d+", f)[-1]))
    parts = {i: (r[4], r[5]) for i, r in
             liggghts.read_frame(os.path.join(case, "post", dumps[-1])).by_id().items()}
    return {"ke": last[3], "eps_mean": last[4], "vy_mean": last[5], "vel": parts}


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


def compare(ref, run):
    d = {}
    for k in ("dp_Pa", "U_out", "impulse_y", "ke", "eps_mean", "vy_mean", "drag_y_end"):
        if k in ref and k in run:
            d[k] = rel(ref[k], run[k])
    for k in ("dp_tmean", "Uout_tmean"):
        d[k] = rel(ref[k], run[k])
    for k in ("dp_series", "Uout_series"):
        a, b = ref[k], run[k]
        scale = max(abs(x) for x in a)
        d[k] = max(abs(x - y) for x, y in zip(a, b)) / scale
    prange = max(ref["p"]) - min(ref["p"])
    d["p_field"] = max(abs(a - b) for a, b in zip(ref["p"], run["p"])) / prange
    umax = max(abs(u[1]) for u in ref["U"])
    d["U_field"] = max(max(abs(a[j] - b[j]) for j in range(3)) for a, b in zip(ref["U"], run["U"])) / umax
    if "vel" in ref and "vel" in run:
        common = set(ref["vel"]) & set(run["vel"])
        vmax = max(max(abs(v[0]), abs(v[1])) for v in ref["vel"].values())
        d["particle_vel"] = max(max(abs(ref["vel"][i][j] - run["vel"][i][j]) for j in (0, 1))
                                for i in common) / vmax if common == set(ref["vel"]) else float("nan")
        d["particle_vel_rms"] = (sum(max(abs(ref["vel"][i][j] - run["vel"][i][j]) for j in (0, 1)) ** 2
                                     for i in common) / len(common)) ** 0.5 / vmax
    return d


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("workdir")
    ap.add_argument("--time", type=float, default=0.001)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--only", default=",".join(SETTINGS))
    ap.add_argument("--no-coupled", action="store_true")
    ap.add_argument("--perf", action="store_true",
                    help="run pcddFoam under perf record and report the p solve's CPU per step")
    a = ap.parse_args()
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    build, work = os.path.abspath(a.build), os.path.abspath(a.workdir)
    os.makedirs(work, exist_ok=True)
    nsteps = round(a.time / DT_DEM)
    if nsteps % (2 * RATIO):
        fail("--time must be a whole even number of gas steps")
    ng = nsteps // RATIO
    keys = a.only.split(",")
    ref_key = keys[0]
    jobs = []
    for rep in range(a.repeat):
        for k in keys:
            jobs.append((k, "G", 1, rep))
            if not a.no_coupled:
                jobs.append((k, "coupled", 1, rep))
        if not a.no_coupled:
            jobs.append((ref_key, "coupled", 2, rep))  # another fill: the physical noise
    results = {}
    for k, kind, seed, rep in jobs:
        name = f"{k}_{kind}_seed{seed}_{rep}"
        case = make_case(work, name, k, nsteps, seed, kind == "coupled")
        res = run_case(case, build, nsteps, kind == "coupled", a.perf)
        res.update(parse_log(case, ng))
        if a.perf:
            res["p_share"] = p_share(case)
            text = open(os.path.join(case, "log.pcddFoam")).read()
            res["foam_cpu"] = float(re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", text)[-1])
            res["p_cpu_step"] = res["p_share"] * res["foam_cpu"] / ng
            print(f"{name}: p solve {100 * res['p_share']:.1f} % of pcddFoam's {res['foam_cpu']:.2f} s CPU = "
                  f"{1e3 * res['p_cpu_step']:.2f} ms per gas step", flush=True)
            os.remove(os.path.join(case, "perf.data"))
        res.update(gas_outputs(case, ng))
        if kind == "coupled":
            res.update(dem_outputs(case))
        results[name] = res
        print(f"{name}: gas CPU {res['gas_cpu']:.2f} s, p iterations {res['p_iter_first']:.1f} + "
              f"{res['p_iter_final']:.1f}, wall {res['wall']:.1f} s", flush=True)
    # Tables.
    lines = [f"{a.time * 1e3:g} ms simulated = {ng} gas steps; reference {ref_key}; "
             f"repeat {a.repeat}; {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}", ""]
    for kind in (["G"] + ([] if a.no_coupled else ["coupled"])):
        lines += [f"**{kind}**", "",
                  "| setting | p iter 1st / final | U iter | gas CPU per step [ms] | ExecutionTime per step [ms] | cont. err. sum local mean (max) | "
                  "global max | cumulative | mean abs Δα per step | Δp [Pa] | U outlet [m/s] |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for k in keys:
            rs = [results[f"{k}_{kind}_seed1_{r}"] for r in range(a.repeat)]
            cpu = sorted(r["gas_cpu"] for r in rs)
            cs = sorted(r["cpu_step"] for r in rs)
            r = rs[0]
            lines.append(
                f"| {k}: {SETTINGS[k][0]} | {r['p_iter_first']:.1f} / {r['p_iter_final']:.1f} | {r['u_iter']:.1f} | "
                f"{1e3 * cpu[len(cpu) // 2] / ng:.2f} ({1e3 * cpu[0] / ng:.2f}–{1e3 * cpu[-1] / ng:.2f}) | "
                f"{1e3 * cs[len(cs) // 2]:.2f} ({1e3 * cs[0]:.2f}–{1e3 * cs[-1]:.2f}) | "
                f"{r['cont_local_mean']:.2e} ({r['cont_local_max']:.2e}) | {r['cont_global_max']:.2e} | "
                f"{r['cont_cumulative']:.2e} | {r.get('dalpha_step', 0):.2e} | {r['dp_tmean']:.9g} | {r['Uout_tmean']:.9g} |")
        lines.append("")
        keys_cmp = ["dp_tmean", "dp_series", "Uout_tmean", "Uout_series", "dp_Pa", "U_out", "p_field", "U_field"] + (
            ["impulse_y", "drag_y_end", "ke", "eps_mean", "vy_mean", "particle_vel", "particle_vel_rms"] if kind == "coupled" else [])
        lines += ["relative difference to " + ref_key + " (same fill)" + (
            "; last row: the reference with another fill" if kind == "coupled" else ""), "",
            "| setting | " + " | ".join(keys_cmp) + (" | momentum conservation |" if kind == "coupled" else " |"),
            "|---|" + "---|" * (len(keys_cmp) + (1 if kind == "coupled" else 0))]
        ref = results[f"{ref_key}_{kind}_seed1_0"]
        rows = [(k, results[f"{k}_{kind}_seed1_0"]) for k in keys]
        if kind == "coupled":
            rows.append((f"{ref_key}, fill seed 2", results[f"{ref_key}_{kind}_seed2_0"]))
        for label, r in rows:
            d = compare(ref, r)
            cells = [f"{d.get(c, float('nan')):.1e}" for c in keys_cmp]
            if kind == "coupled":
                cells.append(f"{r['mom_cons']:.1e}")
            lines.append(f"| {label} | " + " | ".join(cells) + " |")
        lines.append("")
    out = "\n".join(lines)
    print(out)
    open(os.path.join(work, "figures.md"), "w").write(out + "\n")
    slim = {n: {k: v for k, v in r.items() if k not in ("p", "U", "alpha", "vel", "dp_series", "Uout_series")} for n, r in results.items()}
    json.dump(slim, open(os.path.join(work, "results.json"), "w"), indent=1)


if __name__ == "__main__":
    main()
