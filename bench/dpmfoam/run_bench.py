#!/usr/bin/python3
"""Benchmark (figures, not a test): the micro riser of tutorials/microRiser in stock OpenFOAM
v1912 DPMFoam (its own pairCollision, the case in bench/dpmfoam/case) against the project's
coupled riser (tutorials/microRiser/Allrun: pcddFoam + pcdd-liggghts over TCP), side by side in
one invocation, for the same simulated time:

  dpm      DPMFoam, gas step 2e-6 s, move-collide sub-cycles from pairCollision
  dpmgas   the same DPMFoam case with the cloud inactive (kinematicCloudProperties solution
           active false): its gas solve alone, to split the dpm run's time (not compared)
  paper    the project's riser, Allrun --paper: coupling interval = gas step 2e-6 s (doc/design.md §2)
  default  the project's riser, Allrun: its default coupling interval 2e-5 s

Every run starts from the same initial fill: liggghts-plugin/tools/make_particles.py randomslab
8230 particles, seed 1 (what Allrun writes as riser.data; DPMFoam gets the same positions in
constant/kinematicCloudPositions). The runs are sequential (one program at a time, under nice),
interleaved over the repeats (dpm paper default, dpm paper default, ...). Wall time and CPU time
(user + system from the OS, os.wait4 of the child, which includes its waited-for descendants):

  DPMFoam         the DPMFoam process alone (blockMesh and the positions file before it are not
                  counted)
  pcdd programs   pcddFoam + pcdd-liggghts only: Allrun's own measurement (report/run_time.dat:
                  its wall clock around the two programs and bash `times` of its children)
  pcdd Allrun     the whole Allrun (also the random fill, blockMesh, its small python calls)

The table gives each per simulated second and the ratios DPMFoam / pcdd. The DPMFoam run's
sanity (parcels left in the domain, positions inside it, largest overlap, largest speeds, the
gas) is checked from its last write and log; the same particle figures of the project's run from
its last particle dump.

usage: run_bench.py WORKDIR [--time 0.001] [--repeat 3] [--only dpm,dpmgas,paper,default]
                            [--build build] [--collision-steps N]
--build: the project's build folder (Allrun's PCDD_BUILD_DIR; default <repo>/build).
--collision-steps: override collisionResolutionSteps of the DPMFoam case (default: the case's).
Needs blockMesh and DPMFoam on PATH (the Debian openfoam packages); sets WM_PROJECT_DIR to
/usr/share/openfoam if unset. Writes WORKDIR/figures.md."""
import argparse
import hashlib
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.foam import cloud_field, positions, read_field  # noqa: E402
from pcdd.liggghts import read_frame  # noqa: E402
from pcdd.proc import wait_rusage  # noqa: E402
from pcdd.tables import read_table  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
CASE = os.path.join(HERE, "case")
TUTORIAL = os.path.join(REPO, "tutorials", "microRiser")
MAKE = os.path.join(REPO, "liggghts-plugin", "tools", "make_particles.py")
DT_GAS = 2e-6
WIDTH, HEIGHT, D = 2.5e-3, 40e-3, 54e-6
N_PARTICLES = 8230
RUNS = {
    "dpm": "stock DPMFoam (pairCollision), gas step 2e-6 s",
    "dpmgas": "stock DPMFoam, the cloud switched off (the gas solve alone)",
    "paper": "pcdd coupled riser, coupling interval 2e-6 s (Allrun --paper)",
    "default": "pcdd coupled riser, coupling interval 2e-5 s (Allrun, default)",
}


def run_timed(cmd, cwd, log, env=None, timeout=7200):
    """Runs cmd under nice; returns (exit code, wall s, CPU s = user + system of the child and
    its waited-for descendants, from os.wait4)."""
    with open(log, "w") as out:
        t0 = time.time()
        proc = subprocess.Popen(["nice"] + cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, env=env)
        rc, cpu = wait_rusage(proc, timeout, what=f"{cmd[0]} (log {log})", poll=0.05)
        return rc, time.time() - t0, cpu


def read_fill(data):
    """Positions of a LIGGGHTS data file of make_particles.py (id type d rho x y z)."""
    text = open(data).read().split("Atoms", 1)[1]
    pts = [tuple(float(v) for v in line.split()[4:7]) for line in text.strip().splitlines() if line.strip()]
    if len(pts) != N_PARTICLES:
        raise SystemExit(f"{data}: {len(pts)} particles, not {N_PARTICLES}")
    return pts


def set_entry(path, key, value):
    text = open(path).read()
    new, n = re.subn(rf"(?m)^(\s*{re.escape(key)}\s+)[^;]*;", lambda m: f"{m.group(1)}{value};", text)
    if n == 0:
        raise SystemExit(f"{path}: no entry {key}")
    open(path, "w").write(new)


def dpm_case(work, name, fill, t_end, collision_steps, gas_only=False):
    case = os.path.join(work, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(CASE, case)
    with open(os.path.join(case, "constant", "kinematicCloudPositions"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class vectorField; object kinematicCloudPositions; }\n")
        f.write("// make_particles.py randomslab 8230 2.5e-3 40e-3 54e-6 1 (tutorials/microRiser's riser.data)\n")
        f.write(f"{len(fill)}\n(\n" + "".join(f"({x!r} {y!r} {z!r})\n" for x, y, z in fill) + ")\n")
    control = os.path.join(case, "system", "controlDict")
    nsteps = round(t_end / DT_GAS)
    set_entry(control, "endTime", repr(nsteps * DT_GAS))
    set_entry(control, "writeInterval", str(nsteps))  # one write, at the end
    props = os.path.join(case, "constant", "kinematicCloudProperties")
    if collision_steps:
        set_entry(props, "collisionResolutionSteps", str(collision_steps))
    if gas_only:
        set_entry(props, "active", "false")
    r = subprocess.run(["blockMesh"], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    open(os.path.join(case, "log.blockMesh"), "w").write(r.stdout)
    if r.returncode != 0:
        raise SystemExit(f"blockMesh failed in {case}:\n{r.stdout[-2000:]}")
    return case


def particle_sanity(pos, vel):
    """Particles inside the slab, largest overlap (fraction of d), largest speed, mean vy."""
    inside = sum(1 for x, y, _ in pos if 0 <= x <= WIDTH and 0 <= y <= HEIGHT)
    grid = {}
    for i, (x, y, _) in enumerate(pos):
        grid.setdefault((int(x // D), int(y // D)), []).append(i)
    worst = 0.0
    for (cx, cy), members in grid.items():
        for i in members:
            xi, yi, _ = pos[i]
            for nx in (cx - 1, cx, cx + 1):
                for ny in (cy - 1, cy, cy + 1):
                    for j in grid.get((nx, ny), ()):
                        if j > i:
                            dist = math.hypot(pos[j][0] - xi, pos[j][1] - yi)
                            worst = max(worst, (D - dist) / D)
    wall = max(max(0.5 * D - x, x - (WIDTH - 0.5 * D), 0.5 * D - y) for x, y, _ in pos) / D
    speeds = [math.hypot(u, v) for u, v in vel]
    return dict(n=len(pos), inside=inside, overlap=max(worst, 0.0), wall_overlap=max(wall, 0.0),
                vmax=max(speeds), vy_mean=statistics.fmean(v for _, v in vel))


def last_time(case):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and d != "0"]
    if not times:
        raise SystemExit(f"{case}: no time folder written")
    return max(times, key=float)


def gas_columns(path):
    """Mean gas v_y of each of the 10 cell columns across the width (blockMesh order: x fastest)."""
    u = read_field(path).values
    if len(u) != 1600:
        raise SystemExit(f"{path}: {len(u)} cells, not 10 x 160")
    return [statistics.fmean(u[j * 10 + i][1] for j in range(160)) for i in range(10)]


def dpm_sanity(case, t_end):
    log = open(os.path.join(case, "log.DPMFoam"), errors="replace").read()
    last = last_time(case)
    if abs(float(last) - t_end) > 1e-9:
        raise SystemExit(f"{case}: the last time written is {last}, not {t_end}")
    lag = os.path.join(case, last, "lagrangian", "kinematicCloud")
    pos = [xyz for xyz, _ in positions(os.path.join(lag, "positions"))]
    vel = [p[:2] for p in cloud_field(os.path.join(lag, "U"))]
    s = particle_sanity(pos, vel)
    sub = [int(v) for v in re.findall(r"(\d+) move-collide subCycles", log)]
    nsteps = round(t_end / DT_GAS)
    sub += [1] * (nsteps - len(sub))  # a step without the line has one sub-cycle
    s["substeps"] = sum(sub)
    s["sub_min"], s["sub_max"] = min(sub), max(sub)
    s["escaped_outlet"] = int(re.findall(r"Parcel fate: patch outlet \(number, mass\)\s*- escape\s*= (\d+)", log)[-1])
    s["parcels_log"] = int(re.findall(r"Current number of parcels\s*= (\d+)", log)[-1])
    ug = read_field(os.path.join(case, last, "U.air")).values
    s["gas_umax"] = max(math.sqrt(sum(c * c for c in u)) for u in ug)
    s["alpha_min"] = min(read_field(os.path.join(case, last, "alpha.air")).values)
    s["gas_columns"] = gas_columns(os.path.join(case, last, "U.air"))
    piter = [int(v) for v in re.findall(r"Solving for p,.*No Iterations (\d+)", log)]
    s["p_iter_per_step"] = sum(piter) / nsteps
    bad = [k for k in ("vmax", "gas_umax") if not math.isfinite(s[k]) or s[k] > 20.0]
    if bad or s["inside"] != s["n"] or s["n"] != s["parcels_log"] or s["overlap"] > 0.2:
        raise SystemExit(f"{case}: the DPMFoam run is not sane: {s}")
    return s


def gas_sanity(case):
    last = last_time(case)
    ug = read_field(os.path.join(case, last, "U.air")).values
    return dict(gas_time=float(last), gas_umax=max(math.sqrt(sum(c * c for c in u)) for u in ug),
                gas_columns=gas_columns(os.path.join(case, last, "U.air")))


def pcdd_sanity(case):
    dumps = sorted((int(m.group(1)), f) for f in os.listdir(os.path.join(case, "post"))
                   if (m := re.fullmatch(r"riser_(\d+)\.dump", f)))
    frame = read_frame(os.path.join(case, "post", dumps[-1][1]))
    cols, rows = frame.columns, frame.rows
    ix, iy, iz, ivx, ivy = (cols.index(c) for c in ("x", "y", "z", "vx", "vy"))
    pos = [(float(r[ix]), float(r[iy]), float(r[iz])) for r in rows]
    vel = [(float(r[ivx]), float(r[ivy])) for r in rows]
    s = particle_sanity(pos, vel)
    flux = read_table(os.path.join(case, "post", "outlet_flux.dat"))
    s["escaped_outlet"] = sum(int(r[1]) for r in flux)
    s["step"] = dumps[-1][0]
    last = last_time(case)
    s["gas_time"] = float(last)
    s["gas_columns"] = gas_columns(os.path.join(case, last, "U"))
    return s


def binaries(build):
    """The project's two programs as Allrun finds them: path -> (sha256 prefix, mtime UTC)."""
    out = {}
    for rel in ("bin/pcddFoam", "liggghts-plugin/pcdd-liggghts"):
        path = os.path.join(build, rel)
        if os.path.exists(path):
            digest = hashlib.sha256(open(path, "rb").read()).hexdigest()[:12]
            out[rel] = (digest, time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime(os.path.getmtime(path))))
    return out


def run_pcdd(work, name, t_end, paper, build):
    case = os.path.join(work, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns(
        "log.*", "post", "report", "VTK", "postProcessing", "polyMesh", "processor*", "coupling.endpoint",
        "riser.data", "[1-9]*", "0.*"))
    bins = binaries(build)
    env = dict(os.environ, PCDD_REPO=REPO, PCDD_BUILD_DIR=build, PCDD_RISER_TIME=repr(t_end),
               PCDD_RISER_REPORT="0")
    log = os.path.join(work, name + ".allrun.log")  # outside the case: Allrun's Allclean removes log.*
    rc, wall, cpu = run_timed(["./Allrun"] + (["--paper"] if paper else []), case, log, env=env)
    if rc != 0:
        raise SystemExit(f"{name}: Allrun exited with {rc}: {log}")
    if binaries(build) != bins:  # rebuilt while it ran: which one ran is not known
        print(f"WARNING {name}: the project's binaries in {build} changed during the run", flush=True)
        bins = {rel: (h + "?", m) for rel, (h, m) in bins.items()}
    t, pwall, pcpu = (float(v) for v in open(os.path.join(case, "report", "run_time.dat")).read().split())
    if abs(t - t_end) > 1e-12:
        raise SystemExit(f"{name}: Allrun ran {t} s, not {t_end} s")
    return dict(wall=pwall, cpu=pcpu, allrun_wall=wall, allrun_cpu=cpu, sanity=pcdd_sanity(case),
                data=os.path.join(case, "riser.data"), binaries=bins)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("workdir")
    p.add_argument("--time", type=float, default=0.001)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--only", default="dpm,dpmgas,paper,default")
    p.add_argument("--build", default=os.path.join(REPO, "build"))
    p.add_argument("--collision-steps", type=int, default=0)
    a = p.parse_args()
    keys = a.only.split(",")
    unknown = [k for k in keys if k not in RUNS]
    if unknown:
        raise SystemExit(f"run_bench.py: unknown run(s) {unknown} (known: {','.join(RUNS)})")
    t_end = a.time
    if abs(round(t_end / 2e-5) * 2e-5 - t_end) > 1e-12 or t_end < 1e-3 - 1e-12:
        raise SystemExit("run_bench.py: --time must be >= 0.001 s and a whole number of 2e-5 s steps")
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    for exe in ("blockMesh", "DPMFoam"):
        if shutil.which(exe) is None:
            raise SystemExit(f"run_bench.py: {exe} not on PATH")
    work = os.path.abspath(a.workdir)
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "riser.data")
    # As tutorials/microRiser/Allrun writes it (seed 1, the walls' atom type 2 declared): the
    # same file, so that the check below holds; DPMFoam takes only the positions.
    subprocess.run([sys.executable, MAKE, "randomslab", data, str(N_PARTICLES), repr(WIDTH), repr(HEIGHT),
                    repr(D), "1", "2"], check=True, stdout=subprocess.DEVNULL)
    fill = read_fill(data)
    uptime0 = subprocess.run(["uptime"], stdout=subprocess.PIPE, text=True).stdout.strip()
    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    commit = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                            text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", REPO, "status", "--porcelain", "--untracked-files=no"],
                           stdout=subprocess.PIPE, text=True).stdout.strip()
    results = {k: [] for k in keys}
    for rep in range(a.repeat):
        for k in keys:
            if k in ("dpm", "dpmgas"):
                case = dpm_case(work, f"{k}_{rep}", fill, t_end, a.collision_steps, gas_only=k == "dpmgas")
                rc, wall, cpu = run_timed(["DPMFoam"], case, os.path.join(case, "log.DPMFoam"))
                if rc != 0:
                    raise SystemExit(f"DPMFoam exited with {rc}: {case}/log.DPMFoam")
                r = dict(wall=wall, cpu=cpu, sanity=dpm_sanity(case, t_end) if k == "dpm" else gas_sanity(case))
            else:
                r = run_pcdd(work, f"{k}_{rep}", t_end, k == "paper", a.build)
                if open(r["data"]).read() != open(data).read():
                    raise SystemExit(f"{k}_{rep}: Allrun's riser.data differs from the bench's fill")
            results[k].append(r)
            print(f"rep {rep} {k}: wall {r['wall']:.2f} s, CPU {r['cpu']:.2f} s"
                  + (f" (Allrun wall {r['allrun_wall']:.2f} s, CPU {r['allrun_cpu']:.2f} s)" if "allrun_wall" in r else "")
                  + "; " + ", ".join(f"{n} {v:.4g}" for n, v in r["sanity"].items() if not isinstance(v, list)),
                  flush=True)
    uptime1 = subprocess.run(["uptime"], stdout=subprocess.PIPE, text=True).stdout.strip()
    used = sorted({tuple(sorted(r["binaries"].items())) for k in keys for r in results[k] if "binaries" in r})

    def med(k, f):
        v = [r[f] for r in results[k]]
        return statistics.median(v), min(v), max(v)

    def per_s(x):
        return f"{x[0] / t_end:.0f} ({x[1] / t_end:.0f}–{x[2] / t_end:.0f})"

    lines = [f"{t_end * 1e3:g} ms simulated, 8230 particles, one process per program, one run at a time under nice; "
             f"median (min–max) of {a.repeat} interleaved runs; started {started}, commit {commit}"
             + (" (work tree with uncommitted changes to tracked files)" if dirty else "") + ".",
             f"Load at the start: `{uptime0}`; at the end: `{uptime1}`."]
    if used:
        lines.append("The project's binaries (sha256 prefix, modification time UTC): "
                     + ("the same in all its runs: " if len(used) == 1 else f"{len(used)} different builds during the bench: ")
                     + "; ".join(", ".join(f"{rel} {h} ({m})" for rel, (h, m) in u) for u in used) + ".")
    lines += ["",
             "| run | wall per simulated s [s] | CPU per simulated s [s] | whole Allrun: wall / CPU per simulated s [s] |",
             "|---|---|---|---|"]
    for k in keys:
        extra = ""
        if k not in ("dpm", "dpmgas"):
            extra = f"{per_s(med(k, 'allrun_wall'))} / {per_s(med(k, 'allrun_cpu'))}"
        lines.append(f"| {k}: {RUNS[k]} | {per_s(med(k, 'wall'))} | {per_s(med(k, 'cpu'))} | {extra} |")
    if "dpm" in keys:
        lines += ["", "| DPMFoam / pcdd (medians) | wall | CPU | wall, whole Allrun | CPU, whole Allrun |",
                  "|---|---|---|---|---|"]
        for k in keys:
            if k in ("dpm", "dpmgas"):
                continue
            lines.append(f"| DPMFoam / {k} | {med('dpm', 'wall')[0] / med(k, 'wall')[0]:.1f}× | "
                         f"{med('dpm', 'cpu')[0] / med(k, 'cpu')[0]:.1f}× | "
                         f"{med('dpm', 'wall')[0] / med(k, 'allrun_wall')[0]:.1f}× | "
                         f"{med('dpm', 'cpu')[0] / med(k, 'allrun_cpu')[0]:.1f}× |")
    lines += ["", f"State at t = {t_end:g} s (last run of each; DPMFoam from its last write and log, pcdd from "
              "its last particle dump and post/outlet_flux.dat):", "",
              "| run | particles | inside the slab | left at the outlet | largest pair overlap / d | "
              "largest wall overlap / d | max particle speed [m/s] | mean v_y [m/s] |", "|---|---|---|---|---|---|---|---|"]
    for k in keys:
        if k == "dpmgas":
            continue
        s = results[k][-1]["sanity"]
        lines.append(f"| {k} | {s['n']} | {s['inside']} | {s['escaped_outlet']} | {s['overlap']:.4f} | "
                     f"{s['wall_overlap']:.4f} | {s['vmax']:.3f} | {s['vy_mean']:.4f} |")
    lines += ["", "Gas v_y [m/s] at the last gas write, mean of each cell column across the width (wall to wall; "
              "inlet 1.7 m/s):", "",
              "| run | t [s] | " + " | ".join(str(i) for i in range(10)) + " |", "|---|---|" + "---|" * 10]
    for k in keys:
        s = results[k][-1]["sanity"]
        lines.append(f"| {k} | {s.get('gas_time', t_end):g} | " + " | ".join(f"{v:.2f}" for v in s["gas_columns"]) + " |")
    if "dpm" in keys:
        s = results["dpm"][-1]["sanity"]
        lines += ["", f"DPMFoam: {s['substeps']} move-collide sub-steps over {round(t_end / DT_GAS)} gas steps "
                  f"(mean sub-step {t_end / s['substeps']:.3g} s; {s['sub_min']}–{s['sub_max']} per gas step; "
                  f"the project's DEM: {round(t_end / 2.5e-7)} steps of 2.5e-7 s), gas |U| max {s['gas_umax']:.3f} m/s, "
                  f"alpha.air min {s['alpha_min']:.3f}, p iterations per gas step {s['p_iter_per_step']:.0f}."]
    out = "\n".join(lines)
    print(out)
    open(os.path.join(work, "figures.md"), "w").write(out + "\n")


if __name__ == "__main__":
    main()
