#!/usr/bin/env python3
"""Benchmark (figures, not a test): the short micro riser of tutorials/microRiser, coupled,
against stock `liggghts` running the same particles DEM-only, side by side in one run.

Variants (same 8230-particle fill, same DEM steps, same contact model, walls, gravity, dt):
  A  stock liggghts, DEM only
  B  pcdd-liggghts + fix cohesion/hamaker
  C  B + fix porosity/kernel (every 8 steps)
  D  C + fix riser/feed (checked every 8 steps)
  E  D + fix coupling/pcdd to uniform_gas_peer (mesh-free gas at 1.7 m/s: the exchange alone)
  F  D + fix coupling/pcdd to pcddFoam (the tutorial's gas case): the coupled riser
  G  pcddFoam alone with `particleSource { type none; }` (the gas solve without particles)
  H  F in one program: pcddFoam runs this DEM input itself (`particleSource { type inProcess; }`,
     fix coupling/pcdd transport inprocess); its CPU is both sides together
The split, by difference of CPU times (user + system of each program, from the OS) and with
LIGGGHTS' own Pair/Neigh/Comm/Output/Other breakdown of its loop time and pcddFoam's
ExecutionTime: cohesion = B - A, porosity = C - B, feed = D - C, DEM-side exchange = E - D,
gas = G, the gas side's particle work (mapping, deposition, exchange) = F's minus G's gas CPU.
Each variant runs REPEAT times (interleaved); the median and the range are reported.

usage: run_bench.py STOCK_LIGGGHTS PCDD_LIGGGHTS UNIFORM_GAS_PEER PCDDFOAM WORKDIR
                    [--time 0.002] [--repeat 3] [--only A,B,...] [--ratio 8]
--ratio N: DEM steps per gas step (the coupling interval N x 2.5e-7 s); the porosity is evaluated
and the outlet checked once per coupling interval (the outlet at most every 80 steps = 20 us),
as tutorials/microRiser/Allrun does. 8 = doc/design.md §2's 2e-6 s; 80 = the tutorial's default 2e-5 s
(doc/accuracy-and-cost.md).
Needs WM_PROJECT_DIR for pcddFoam (default /usr/share/openfoam) and blockMesh on PATH."""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.proc import wait_rusage  # noqa: E402  (exit code and CPU seconds of a child)

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
TUTORIAL = os.path.join(REPO, "tutorials", "microRiser")
MAKE = os.path.join(REPO, "liggghts-plugin", "tools", "make_particles.py")
SCRIPT = os.path.join(HERE, "in.riser_coupled_bench")
DT_DEM, RATIO = 2.5e-7, 8
VARIANTS = {
    "A": ("stock liggghts, DEM only", dict(cohesion=0, porosity=0, feed=0, couple=0)),
    "B": ("pcdd-liggghts + cohesion", dict(cohesion=1, porosity=0, feed=0, couple=0)),
    "C": ("B + porosity/kernel", dict(cohesion=1, porosity=1, feed=0, couple=0)),
    "D": ("C + riser/feed", dict(cohesion=1, porosity=1, feed=1, couple=0)),
    "E": ("D + coupling to uniform_gas_peer", dict(cohesion=1, porosity=1, feed=1, couple=1)),
    "F": ("D + coupling to pcddFoam = the coupled riser", dict(cohesion=1, porosity=1, feed=1, couple=1)),
    "G": ("pcddFoam alone, no particles", None),
    "H": ("F in one program (transport inprocess)",
          dict(cohesion=1, porosity=1, feed=1, couple=1, inprocess=1)),
}


def liggghts_timers(log):
    text = open(log, errors="replace").read()
    m = re.findall(r"Loop time of ([0-9.eE+-]+) on", text)
    if not m:
        sys.stderr.write(text[-3000:])
        raise SystemExit(f"{log}: no Loop time")
    t = {"loop": float(m[-1])}
    for key, name in (("Pair", "pair"), ("Neigh", "neigh"), ("Comm", "comm"), ("Outpt", "output"),
                      ("Other", "other")):
        v = re.findall(rf"{key}\s+time \(%\) = ([0-9.eE+-]+)", text)
        t[name] = float(v[-1]) if v else 0.0
    builds = re.findall(r"Neighbor list builds = (\d+)", text)
    t["builds"] = int(builds[-1]) if builds else 0
    return t


def in_process_source(case, data, nsteps, switches):
    """pcddFoam's particleSource → inProcess, running the bench's DEM input (copied into the
    case with the particle file, so that the dictionary holds plain words)."""
    shutil.copy(SCRIPT, os.path.join(case, "in.dem"))
    shutil.copy(data, os.path.join(case, "riser.data"))
    props = os.path.join(case, "constant", "pcddProperties")
    text = open(props).read()
    variables = dict(data="riser.data", nsteps=nsteps, **switches)
    block = ("particleSource\n{\n    type            inProcess;\n    demInput        \"in.dem\";\n"
             "    demLog          \"log.liggghts\";\n    demScreen       none;\n    demVariables\n    {\n"
             + "".join(f"        {k} {v};\n" for k, v in variables.items()) + "    }\n}")
    new = re.sub(r"particleSource\s*\{[^}]*\}", lambda _: block, text)
    if new == text:
        raise SystemExit(f"{props}: no particleSource block to replace")
    open(props, "w").write(new)


def foam_case(work, name, source_none=False, nsteps=0):
    case = os.path.join(work, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns(
        "log.*", "post", "report", "VTK", "postProcessing", "polyMesh", "processor*",
        "coupling.endpoint", "riser.data", "[1-9]*", "0.*"))
    control = os.path.join(case, "system", "controlDict")
    text = open(control).read()
    text = re.sub(r"(?m)^endTime\s+[^;]*;", f"endTime         {nsteps * DT_DEM!r};", text)
    text = re.sub(r"(?m)^deltaT\s+[^;]*;", f"deltaT          {RATIO * DT_DEM!r};", text)
    text = re.sub(r"(?m)^writeInterval\s+[^;]*;", f"writeInterval   {10 * nsteps};", text)  # no writes
    open(control, "w").write(text)
    if source_none:
        props = os.path.join(case, "constant", "pcddProperties")
        text = open(props).read()
        new = re.sub(r"particleSource\s*\{[^}]*\}", "particleSource { type none; }", text)
        if new == text:
            raise SystemExit(f"{props}: no particleSource block to replace")
        open(props, "w").write(new)
    r = subprocess.run(["blockMesh"], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        raise SystemExit(f"blockMesh failed in {case}:\n{r.stdout[-2000:]}")
    return case


def wait_endpoint(path, proc, what):
    for _ in range(1200):
        if os.path.exists(path) and open(path).read().strip():
            return open(path).read().strip()
        if proc.poll() is not None:
            break
        time.sleep(0.025)
    raise SystemExit(f"{what} wrote no endpoint file {path}")


def split_key(variant):
    """'F' or 'F:binsize=0;every=8': the variant's letter and LIGGGHTS variables set for it."""
    key, _, rest = variant.partition(":")
    overrides = {}
    for item in filter(None, rest.split(";")):
        name, eq, value = item.partition("=")
        if not eq or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name) or not value:
            raise SystemExit(f"run_bench.py: '{variant}': expected KEY:name=value[;name=value]")
        overrides[name] = value
    return key, overrides


def run_variant(variant, a, exe, work, data, rep):
    key, overrides = split_key(variant)
    nsteps = round(a.time / DT_DEM)
    tag = re.sub(r"[^A-Za-z0-9_.-]", "_", variant)
    d = os.path.join(work, f"{tag}_{rep}")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    res = {}
    t0 = time.time()
    if key == "G":
        case = foam_case(work, f"{tag}_{rep}_case", source_none=True, nsteps=nsteps)
        with open(os.path.join(case, "log.pcddFoam"), "w") as log:
            t0 = time.time()
            foam = subprocess.Popen([exe["foam"]], cwd=case, stdout=log, stderr=subprocess.STDOUT)
            rc, res["gas_cpu"] = wait_rusage(foam, 1200)
        res["wall"] = time.time() - t0
        if rc != 0:
            raise SystemExit(f"pcddFoam alone failed (exit {rc}): {case}/log.pcddFoam")
        res.update(foam_times(os.path.join(case, "log.pcddFoam")))
        return res
    sw = dict(VARIANTS[key][1])
    # Porosity once per coupling interval, the outlet at most every 20 us (as the tutorial).
    sw["every"] = RATIO
    sw["feed_every"] = max(k for k in range(1, min(RATIO, 80) + 1) if RATIO % k == 0)
    sw.update(overrides)
    if key == "H":
        case = foam_case(work, f"{tag}_{rep}_case", nsteps=nsteps)
        in_process_source(case, data, nsteps, sw)
        with open(os.path.join(case, "log.pcddFoam"), "w") as log:
            t0 = time.time()
            foam = subprocess.Popen([exe["foam"]], cwd=case, stdout=log, stderr=subprocess.STDOUT)
            rc, res["dem_cpu"] = wait_rusage(foam, 1800)  # both sides: one process
        res["wall"] = time.time() - t0
        if rc != 0:
            raise SystemExit(f"variant H: pcddFoam (inProcess) exited with {rc}: {case}/log.pcddFoam")
        res.update(liggghts_timers(os.path.join(case, "log.liggghts")))
        res.update(foam_times(os.path.join(case, "log.pcddFoam")))
        return res
    peer = None
    endpoint = "none"
    if key == "E":
        ep_file = os.path.join(d, "peer.endpoint")
        peer = subprocess.Popen([exe["peer"], "--endpoint", "tcp:127.0.0.1:0", "--write-endpoint", ep_file,
                                 "--dt-cfd", repr(RATIO * DT_DEM), "--steps", str(nsteps // RATIO),
                                 "--gas-velocity", "0", "1.7", "0", "--density", "1.28",
                                 "--viscosity", "1.7e-5", "--drag-law", "PCDD", "--porosity-source", "kernel",
                                 "--connect-timeout", "60", "--read-timeout", "120"],
                                cwd=d, stdout=open(os.path.join(d, "peer.out"), "w"), stderr=subprocess.STDOUT)
        endpoint = wait_endpoint(ep_file, peer, "uniform_gas_peer")
    elif key == "F":
        case = foam_case(work, f"{tag}_{rep}_case", nsteps=nsteps)
        peer = subprocess.Popen([exe["foam"]], cwd=case, stdout=open(os.path.join(case, "log.pcddFoam"), "w"),
                                stderr=subprocess.STDOUT)
        endpoint = wait_endpoint(os.path.join(case, "coupling.endpoint"), peer, "pcddFoam")
    t0 = time.time()
    cmd = [exe["stock" if key == "A" else "pcdd"], "-in", SCRIPT, "-log", "log.liggghts",
           "-var", "data", data, "-var", "nsteps", str(nsteps), "-var", "endpoint", endpoint]
    for k, v in sw.items():
        cmd += ["-var", k, str(v)]
    lmp = subprocess.Popen(cmd, cwd=d, stdout=open(os.path.join(d, "screen"), "w"), stderr=subprocess.STDOUT)
    rc, res["dem_cpu"] = wait_rusage(lmp, 1800)
    if peer is not None:
        prc, res["gas_cpu"] = wait_rusage(peer, 120)
        if prc != 0:
            raise SystemExit(f"variant {variant}: the CFD side exited with {prc} (see {d} / {work}/{tag}_{rep}_case)")
    res["wall"] = time.time() - t0
    if rc != 0:
        raise SystemExit(f"variant {key}: LIGGGHTS exited with {rc}: {d}/screen")
    res.update(liggghts_timers(os.path.join(d, "log.liggghts")))
    if key == "F":
        res.update(foam_times(os.path.join(work, f"{tag}_{rep}_case", "log.pcddFoam")))
    return res


def foam_times(log):
    text = open(log, errors="replace").read()
    m = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s", text)
    if not m:
        raise SystemExit(f"{log}: no ExecutionTime line")
    return {"foam_exec": float(m[-1][0]), "foam_clock": float(m[-1][1])}


def med(rs, k):
    v = [r[k] for r in rs if k in r]
    return (statistics.median(v), min(v), max(v)) if v else None


def fmt(x):
    return "" if x is None else f"{x[0]:.2f} ({x[1]:.2f}–{x[2]:.2f})"


def prepare(a):
    """The coupling ratio, OpenFOAM's etc/, absolute program paths, the work folder and the
    tutorial's fill in it (written once): returns (programs, work folder, fill file). Also used
    by bench/features."""
    global RATIO
    RATIO = a.ratio
    if RATIO < 1:
        raise SystemExit("run_bench.py: --ratio must be a whole number >= 1")
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    # Paths with a directory part are made absolute: the programs start in the case folders.
    exe = {k: os.path.abspath(v) if os.sep in v else v
           for k, v in dict(stock=a.stock, pcdd=a.pcdd, peer=a.peer, foam=a.foam).items()}
    os.makedirs(a.workdir, exist_ok=True)
    work = os.path.abspath(a.workdir)
    data = os.path.join(work, "riser.data")
    if not os.path.exists(data):  # the tutorial's fill
        subprocess.run([sys.executable, MAKE, "randomslab", data, "8230", "2.5e-3", "40e-3", "54e-6", "1"],
                       check=True, stdout=subprocess.DEVNULL)
    return exe, work, data


def main():
    p = argparse.ArgumentParser()
    for name in ("stock", "pcdd", "peer", "foam", "workdir"):
        p.add_argument(name)
    p.add_argument("--time", type=float, default=0.002)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--only", default="A,B,C,D,E,F,G",
                   help="variants, comma-separated; KEY:name=value;name=value sets LIGGGHTS variables "
                        "for one (e.g. F:binsize=0 for LIGGGHTS' default bins)")
    p.add_argument("--ratio", type=int, default=8, help="DEM steps per gas step (coupling interval)")
    a = p.parse_args()
    exe, work, data = prepare(a)
    keys = a.only.split(",")
    unknown = [k for k in keys if split_key(k)[0] not in VARIANTS]
    if unknown:
        raise SystemExit(f"run_bench.py: unknown variant(s) {unknown} in --only (known: {','.join(VARIANTS)})")
    load_start = os.getloadavg()[0]
    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    results = {k: [] for k in keys}
    # Interleaved repeats (A B C D E G, A B C ...): a change of the machine's load hits all alike.
    for rep in range(a.repeat):
        for k in keys:
            r = run_variant(k, a, exe, work, data, rep)
            results[k].append(r)
            print(f"rep {rep} {k}: " + ", ".join(f"{n} {v:.3f}" for n, v in r.items()), flush=True)
    nsteps = round(a.time / DT_DEM)
    lines = [f"{a.time * 1e3:g} ms simulated = {nsteps} DEM steps, {nsteps // RATIO} gas steps, 8230 particles, "
             f"1 process per program; median (min–max) of {a.repeat} interleaved runs; started {started}, "
             f"load average {load_start:.1f} at the start, {os.getloadavg()[0]:.1f} at the end", "",
             "| variant | wall [s] | LIGGGHTS loop [s] | Pair | Neigh (builds) | Comm | Output | Other | DEM CPU [s] | gas CPU [s] |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for k in keys:
        rs = results[k]
        b = med(rs, "builds")
        lines.append(f"| {k}: {VARIANTS[split_key(k)[0]][0]} | {fmt(med(rs, 'wall'))} | {fmt(med(rs, 'loop'))} | "
                     f"{fmt(med(rs, 'pair'))} | {fmt(med(rs, 'neigh'))}{'' if b is None else f' ({b[0]:.0f})'} | "
                     f"{fmt(med(rs, 'comm'))} | {fmt(med(rs, 'output'))} | {fmt(med(rs, 'other'))} | "
                     f"{fmt(med(rs, 'dem_cpu'))} | {fmt(med(rs, 'gas_cpu'))} |")
    if "A" in keys:
        base_wall, base_cpu = med(results["A"], "wall")[0], med(results["A"], "dem_cpu")[0]
        lines += ["", "| variant | wall / A | CPU (all programs) / A |", "|---|---|---|"]
        for k in keys:
            cpu = med(results[k], "dem_cpu")[0] if split_key(k)[0] != "G" else 0.0
            cpu += med(results[k], "gas_cpu")[0] if "gas_cpu" in results[k][0] else 0.0
            lines.append(f"| {k} | {med(results[k], 'wall')[0] / base_wall:.2f} | {cpu / base_cpu:.2f} |")
    if all(k in keys for k in "ABCDEFG"):
        m = {k: med(results[k], "dem_cpu")[0] for k in "ABCDEF"}
        g = {k: med(results[k], "gas_cpu")[0] for k in "EFG"}
        split = [("DEM: contact, walls, gravity, integration (A)", m["A"]),
                 ("cohesion/hamaker (B - A)", m["B"] - m["A"]),
                 ("porosity/kernel (C - B)", m["C"] - m["B"]),
                 ("riser/feed (D - C)", m["D"] - m["C"]),
                 ("exchange, DEM side: drag per step, gather, messages (E - D)", m["E"] - m["D"]),
                 ("DEM side in the coupled run minus E (F - E, DEM CPU)", m["F"] - m["E"]),
                 ("gas solve without particles (G)", g["G"]),
                 ("gas side particle work: mapping, deposition, exchange (F gas - G)", g["F"] - g["G"])]
        total = m["F"] + g["F"]
        lines += ["", f"Split of the coupled run F by CPU time (medians; F total {total:.2f} s = "
                  f"DEM {m['F']:.2f} + gas {g['F']:.2f}; mesh-free peer's own CPU in E {g['E']:.2f} s):", "",
                  "| part | CPU [s] | share of F |", "|---|---|---|"]
        lines += [f"| {n} | {v:.2f} | {100 * v / total:.0f} % |" for n, v in split]
    out = "\n".join(lines)
    print(out)
    open(os.path.join(work, "figures.md"), "w").write(out + "\n")


if __name__ == "__main__":
    main()
