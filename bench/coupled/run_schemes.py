#!/usr/bin/env python3
"""Benchmark (figures, not a test): the coupled micro riser of tutorials/microRiser (the whole
case: 8230 particles, 10 x 160 gas cells, socket transport) with each coupling scheme, and the
CPU that waiting costs under mpirun, side by side and interleaved in one invocation.

Each variant is (label, scheme, DEM ranks, gas ranks, build): the case is a fresh copy of the
tutorial (the same particle fill, seed 1), run as the tutorial's Allrun runs it (pcddFoam
listens, pcdd-liggghts connects; no report, no gas writes, one particle dump at the end). Per
run: wall time, the CPU time (user + system, from the OS via wait4; for mpirun, the ranks it
waited for are included) of each program, the seconds both programs ran at the same time (1 + 1
runs: /proc schedstat of both, sampled every ~1 ms; wait_both), and the outputs that the lag changes: the mean
particle vertical velocity (thermo c_vymean) at the end and averaged over the thermo lines, the
mean kernel porosity, and the solids mass that left at the outlet (fix riser/feed's flux file).

usage: run_schemes.py WORKDIR --build DIR [--build-before DIR] [--time 0.002] [--repeat 2] [--profiling]
                      [--variants seq,conc,seq-mpi,conc-mpi,before-mpi]
  seq / conc:           sequential / concurrent, 1 + 1 processes
  seq-mpi / conc-mpi:   the DEM on 2 MPI ranks, the gas on 1 (the issue's measurement)
  before-mpi:           seq-mpi with the programs of --build-before (a build without the
                        project's idle waiting: MPI ranks busy-poll while they wait)
--profiling: OpenFOAM's profiling of pcddFoam on (one write at the end), and its table of
scopes (pcddFoam::particles::*, pcddFoam::source::*, fvMatrix::solve.*) for run #0 of each variant.
--ratio N: DEM steps per gas step (default 8 = doc/design.md §2's 2e-6 s; 80 = the tutorial's default
2e-5 s); the porosity is evaluated and the outlet checked once per coupling interval (the
outlet at most every 80 steps), as tutorials/microRiser/Allrun does.
Needs blockMesh on PATH; sets WM_PROJECT_DIR=/usr/share/openfoam if unset."""
import argparse
import glob
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.liggghts import thermo_rows  # noqa: E402
from pcdd.tables import read_table  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
TUTORIAL = os.path.join(REPO, "tutorials", "microRiser")
MAKE = os.path.join(REPO, "liggghts-plugin", "tools", "make_particles.py")
DT_DEM, RATIO = 2.5e-7, 8
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none"]
VARIANTS = {
    "seq": ("sequential, 1 + 1", "sequential", 1, "build"),
    "conc": ("concurrent, 1 + 1", "concurrent", 1, "build"),
    "seq-mpi": ("sequential, DEM 2 ranks + gas 1", "sequential", 2, "build"),
    "conc-mpi": ("concurrent, DEM 2 ranks + gas 1", "concurrent", 2, "build"),
    "before-mpi": ("sequential, DEM 2 ranks + gas 1, build without idle waiting", "sequential", 2,
                   "before"),
}


def on_cpu(pid):
    """Seconds the process's main thread has run on a core (/proc/PID/schedstat, ns), or None."""
    try:
        with open(f"/proc/{pid}/schedstat") as f:
            return int(f.read().split()[0]) * 1e-9
    except (OSError, ValueError, IndexError):
        return None


def wait_both(dem, gas, timeout):
    """Waits for both programs; returns their (exit code, CPU seconds) and the seconds both
    ran at the same time: every ~1 ms, the smaller of the two programs' increments of time on
    a core (/proc schedstat of the main threads). Taking turns, that stays near the start-up
    (both read their input at once) and the hand-overs; overlapping, it grows with the run, as
    far as the free cores allow. It shows the overlap whatever the load."""
    t0 = time.time()
    done, both = {}, 0.0
    last = [on_cpu(dem.pid), on_cpu(gas.pid)]
    while len(done) < 2:
        if time.time() - t0 > timeout:
            for p in (dem, gas):
                p.kill()
            raise SystemExit(f"still running after {timeout} s: killed")
        now = [on_cpu(dem.pid), on_cpu(gas.pid)]
        if None not in now and None not in last:
            both += max(0.0, min(now[0] - last[0], now[1] - last[1]))
        last = now
        for name, p in (("dem", dem), ("gas", gas)):
            if name in done:
                continue
            pid, status, ru = os.wait4(p.pid, os.WNOHANG)
            if pid:
                p.returncode = os.waitstatus_to_exitcode(status)
                done[name] = (p.returncode, ru.ru_utime + ru.ru_stime)
        time.sleep(0.001)
    return done["dem"], done["gas"], both


def edit(path, pattern, replacement):
    text, n = re.subn(pattern, replacement, open(path).read())
    if n != 1:
        raise SystemExit(f"{path}: no match for {pattern}")
    open(path, "w").write(text)


def make_case(work, name, scheme, nsteps, ratio=RATIO, profiling=False):
    case = os.path.join(work, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns(
        "log.*", "post", "report", "VTK", "postProcessing", "polyMesh", "processor*",
        "coupling.endpoint", "riser.data", "[1-9]*", "0.*"))
    os.makedirs(os.path.join(case, "post"))
    control = os.path.join(case, "system", "controlDict")
    edit(control, r"(?m)^endTime\s+[^;]*;", f"endTime         {nsteps * DT_DEM!r};")
    # No writes; with --profiling one at the end, which writes OpenFOAM's profiling.
    edit(control, r"(?m)^writeInterval\s+[^;]*;",
         f"writeInterval   {nsteps // ratio if profiling else 10 * nsteps};")
    if profiling:
        edit(control, r"(?m)^(profiling\s*\{\s*active\s+)false;", r"\1true;")
    edit(control, r"(?m)^deltaT\s+[^;]*;", f"deltaT          {ratio * DT_DEM!r};")
    with open(os.path.join(case, "constant", "pcddProperties"), "a") as f:
        f.write(f"\ncouplingScheme  {scheme};\n")
    subprocess.run([sys.executable, MAKE, "randomslab", "riser.data", "8230", "2.5e-3", "40e-3",
                    "54e-6", "1"], cwd=case, check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["blockMesh"], cwd=case, check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.STDOUT)
    return case


def outputs(case):
    """Mean particle vy at the end and over the thermo lines, mean kernel porosity at the end,
    the solids mass that left at the outlet."""
    rows = thermo_rows(os.path.join(case, "log.liggghts"))
    mass = 0.0
    for row in read_table(os.path.join(case, "post", "outlet_flux.dat")):
        mass += row[2]
    return dict(vy_end=rows[-1]["vymean"], vy_avg=statistics.mean(r["vymean"] for r in rows),
                eps_end=rows[-1]["epsmean"], mass_out=mass)


def profiling_table(case, gas_steps):
    """OpenFOAM's profiling of pcddFoam (<time>/uniform/profiling, written at the run's one
    write time): per scope its calls, total and own (total minus nested scopes) time."""
    files = glob.glob(os.path.join(case, "[0-9]*", "uniform", "profiling"))
    if not files:
        raise SystemExit(f"{case}: no <time>/uniform/profiling (profiling not active?)")
    text = open(max(files, key=os.path.getmtime)).read()
    rows = []
    for block in re.findall(r"trigger\d+\s*\{([^}]*)\}", text):
        def field(name):
            m = re.search(rf"\b{name}\s+([^;]+);", block)
            return m.group(1).strip().strip('"') if m else None
        rows.append((field("description"), int(field("calls")), float(field("totalTime")),
                     float(field("childTime") or 0.0)))
    lines = ["| scope | calls | total [s] | own [s] | own per gas step [µs] |", "|---|---|---|---|---|"]
    for desc, calls, total, child in sorted(rows, key=lambda r: -r[2]):
        lines.append(f"| {desc} | {calls} | {total:.3f} | {total - child:.3f} | "
                     f"{1e6 * (total - child) / gas_steps:.0f} |")
    return lines


def run(key, work, exes, nsteps, rep, ratio=RATIO, profiling=False):
    label, scheme, dem_np, which = VARIANTS[key]
    foam, lmp = exes[which]
    case = make_case(work, f"{key}_{rep}", scheme, nsteps, ratio, profiling)
    env = dict(os.environ)
    t0 = time.time()
    fp = subprocess.Popen([foam], cwd=case, env=env, stdout=open(os.path.join(case, "log.pcddFoam"), "w"),
                          stderr=subprocess.STDOUT)
    path = os.path.join(case, "coupling.endpoint")
    for _ in range(2400):
        if os.path.exists(path) and open(path).read().strip():
            break
        if fp.poll() is not None:
            raise SystemExit(f"pcddFoam ended early: {case}/log.pcddFoam")
        time.sleep(0.025)
    endpoint = open(path).read().strip()
    cmd = [lmp, "-in", "in.microRiser", "-log", "log.liggghts", "-var", "endpoint", endpoint,
           "-var", "nsteps", str(nsteps), "-var", "dump_every", str(nsteps), "-var", "vtk_every",
           str(nsteps), "-var", "eps_every", str(ratio), "-var", "feed_every", str(min(ratio, 80))]
    if dem_np > 1:
        cmd = MPIRUN + ["-np", str(dem_np)] + cmd
    lp = subprocess.Popen(cmd, cwd=case, env=env, stdout=open(os.path.join(case, "log.liggghts.screen"), "w"),
                          stderr=subprocess.STDOUT)
    (lrc, lcpu), (frc, fcpu), overlap = wait_both(lp, fp, 3600)
    wall = time.time() - t0
    if lrc or frc:
        raise SystemExit(f"{key}: exit codes {lrc} (pcdd-liggghts), {frc} (pcddFoam) in {case}")
    # With mpirun the DEM process sampled is mpirun itself (asleep): no overlap figure.
    return dict(wall=wall, dem_cpu=lcpu, gas_cpu=fcpu, cpu=lcpu + fcpu,
                overlap=overlap if dem_np == 1 else float("nan"), case=case, **outputs(case))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("work")
    ap.add_argument("--build", required=True)
    ap.add_argument("--build-before")
    ap.add_argument("--time", type=float, default=0.002)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--variants", default="seq,conc")
    ap.add_argument("--ratio", type=int, default=RATIO)
    ap.add_argument("--profiling", action="store_true",
                    help="OpenFOAM's profiling of pcddFoam on; its table per variant (run #0)")
    a = ap.parse_args()
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")  # v1912 finds etc/ by it
    keys = a.variants.split(",")
    a.build = os.path.abspath(a.build)
    if a.build_before:
        a.build_before = os.path.abspath(a.build_before)
    exes = {"build": (os.path.join(a.build, "bin", "pcddFoam"),
                      os.path.join(a.build, "liggghts-plugin", "pcdd-liggghts"))}
    if a.build_before:
        exes["before"] = (os.path.join(a.build_before, "bin", "pcddFoam"),
                          os.path.join(a.build_before, "liggghts-plugin", "pcdd-liggghts"))
    nsteps = round(a.time / DT_DEM)
    os.makedirs(a.work, exist_ok=True)
    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    load0 = os.getloadavg()[0]
    results = {k: [] for k in keys}
    for rep in range(a.repeat):
        for k in keys:
            r = run(k, a.work, exes, nsteps, rep, a.ratio, a.profiling)
            results[k].append(r)
            print(f"{k} #{rep}: wall {r['wall']:.1f} s, CPU DEM {r['dem_cpu']:.1f} s + gas "
                  f"{r['gas_cpu']:.1f} s, both on a core {r['overlap']:.1f} s; vy end {r['vy_end']:.6g} m/s, mass out {r['mass_out']:.4g} kg",
                  flush=True)
    load1 = os.getloadavg()[0]

    def med(k, f):
        v = [r[f] for r in results[k]]
        return f"{statistics.median(v):.1f} ({min(v):.1f}–{max(v):.1f})"

    lines = [f"{a.time} s simulated = {nsteps} DEM steps, {nsteps // a.ratio} gas steps, 8230 particles; "
             f"median (min–max) of {a.repeat} interleaved runs; started {started}, load average "
             f"{load0:.1f} at the start, {load1:.1f} at the end", "",
             "| variant | wall [s] | DEM CPU [s] | gas CPU [s] | CPU total / wall | both on a core [s] |",
             "|---|---|---|---|---|---|"]
    for k in keys:
        ratio = statistics.median(r["cpu"] / r["wall"] for r in results[k])
        overlap = statistics.median(r["overlap"] for r in results[k])
        lines.append(f"| {k}: {VARIANTS[k][0]} | {med(k, 'wall')} | {med(k, 'dem_cpu')} | "
                     f"{med(k, 'gas_cpu')} | {ratio:.2f} | {overlap:.1f} |")
    lines += ["", "| variant (run #0) | mean vy at the end [m/s] | mean vy over thermo lines [m/s] | "
              "mean ε_i at the end | solids mass out [kg] |", "|---|---|---|---|---|"]
    for k in keys:
        r = results[k][0]
        lines.append(f"| {k} | {r['vy_end']:.9g} | {r['vy_avg']:.9g} | {r['eps_end']:.9g} | "
                     f"{r['mass_out']:.6g} |")
    if a.profiling:
        for k in keys:
            lines += ["", f"OpenFOAM's profiling of pcddFoam, {k} run #0 ({nsteps // a.ratio} gas steps):", ""]
            lines += profiling_table(results[k][0]["case"], nsteps // a.ratio)
    text = "\n".join(lines) + "\n"
    open(os.path.join(a.work, "figures.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    main()
