#!/usr/bin/env python3
"""Benchmark (figures, not a test): what each pcdd feature costs on the micro riser when it is on
and when it is off, side by side in one invocation (issue 16, "a scene pays only for what it uses").

The scene is bench/coupled's (8230 particles, tutorials/microRiser's DEM side and gas case), in this
folder's in.riser_features, where every part has its own switch. Variants (all at the coupling
interval --ratio, default 80 = 2e-5 s: porosity and outlet check once per interval):

  DEM only (one LIGGGHTS process; thermo every 2000 steps unless said)
    stock      stock liggghts, no pcdd style
    plugin     pcdd-liggghts, the same input (the plugin loaded, no pcdd style used)
    coh0       plugin + fix cohesion/hamaker with every Hamaker constant 0 (a fix with nothing to do)
    coh        plugin + fix cohesion/hamaker (the riser's 1e-20 J, particles and three walls)
    kern_nowall plugin + fix porosity/kernel, no wall mirrors
    kern       plugin + fix porosity/kernel with the riser's three wall mirrors
    feed       plugin + fix riser/feed
    thermo0    plugin, thermo 0 (first and last step only)
    thermo80   plugin, thermo every 80 steps (every coupling interval)
    D          cohesion + porosity (mirrors) + feed: bench/coupled's D
    D_dump     D + a particle dump every 2000 steps (the tutorial's columns, sorted by id)
  D + fix coupling/pcdd to uniform_gas_peer (mesh-free gas at 1.7 m/s: the DEM side's exchange)
    E_off      progress off, progress_wall off
    E_def      progress off, progress_wall 10 (the fix's default: a clock read per coupling step)
    E_prog     progress 1 (a progress line every coupling step), progress_wall off
    E_cell     porosity_source cell and no fix porosity/kernel (the peer's --porosity-source cell)
  D + fix coupling/pcdd to pcddFoam (the tutorial's gas case)
    F          the coupled riser (kernel porosity, PCDDCoeffs { porosity kernel; })
    F_cell     cell porosity fed to the drag law (PCDDCoeffs { porosity cell; }), no fix porosity/kernel
  the gas case alone (porosity 1, no particles; written once at the end for the comparison)
    G          pcddFoam, particleSource { type none; }, the tutorial's momentumInterpolation
    G_lin      G with momentumInterpolation linear (pimpleFoam's face interpolation)
    pimple     stock pimpleFoam on the same case

CPU time = user + system of each program from the OS (os.wait4), the figure to read on the shared
2-core machine; every variant runs --repeat times, interleaved (all variants once, then again);
medians and ranges. Differences of medians are the costs. Where two variants should compute the
same thing, the script compares their outputs: the final thermo line (step, atoms, kinetic energy
to 16 digits) of LIGGGHTS, U and p after the last step for the gas alone.
It reuses bench/coupled/run_bench.py's helpers (process CPU time, LIGGGHTS' timers, the gas case).

usage: run_features.py STOCK_LIGGGHTS PCDD_LIGGGHTS UNIFORM_GAS_PEER PCDDFOAM WORKDIR
                       [--time 0.004] [--repeat 5] [--ratio 80] [--only KEY,KEY,...]
Needs WM_PROJECT_DIR (default /usr/share/openfoam), blockMesh and pimpleFoam on PATH."""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "coupled"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
import run_bench as rb  # noqa: E402  (bench/coupled's helpers)
from pcdd import foam  # noqa: E402

SCRIPT = os.path.join(HERE, "in.riser_features")
WRAP = []  # a command put before LIGGGHTS (count_calls.py: valgrind --tool=callgrind)
WRAP_GAS = []  # the same for the gas-alone programs
D_SW = dict(cohesion=1, porosity=1, feed=1)
E_SW = dict(D_SW, couple=1)
VARIANTS = {  # key: (description, kind, LIGGGHTS switches)
    "stock": ("stock liggghts, no pcdd style", "dem", {}),
    "plugin": ("pcdd-liggghts, same input, no pcdd style", "dem", {}),
    "coh0": ("plugin + cohesion/hamaker, all Hamaker constants 0", "dem", dict(cohesion=1, hamaker=0)),
    "coh": ("plugin + cohesion/hamaker", "dem", dict(cohesion=1)),
    "kern_nowall": ("plugin + porosity/kernel, no wall mirrors", "dem", dict(porosity=1, mirrors=0)),
    "kern": ("plugin + porosity/kernel, 3 wall mirrors", "dem", dict(porosity=1)),
    "feed": ("plugin + riser/feed", "dem", dict(feed=1)),
    "thermo0": ("plugin, thermo 0", "dem", dict(thermo=0)),
    "thermo80": ("plugin, thermo 80", "dem", dict(thermo=80)),
    "D": ("cohesion + porosity + feed", "dem", D_SW),
    "D_dump": ("D + dump every 2000 steps", "dem", dict(D_SW, dump=2000)),
    "E_off": ("D + coupling to uniform_gas_peer, progress off", "peer", E_SW),
    "E_def": ("E_off with progress_wall 10 (default)", "peer", dict(E_SW, progress_wall=10)),
    "E_prog": ("E_off with progress 1", "peer", dict(E_SW, progress=1)),
    "E_cell": ("E_off, porosity_source cell, no porosity/kernel", "peer",
               dict(cohesion=1, porosity=0, feed=1, couple=1, psource="cell")),
    "F": ("coupled riser (pcddFoam, kernel porosity)", "foam", E_SW),
    "F_cell": ("coupled riser, cell porosity, no porosity/kernel", "foam",
               dict(cohesion=1, porosity=0, feed=1, couple=1, psource="cell")),
    "G": ("pcddFoam, particleSource none", "gas", {}),
    "G_lin": ("G, momentumInterpolation linear", "gas", {}),
    "pimple": ("stock pimpleFoam", "gas", {}),
}


def sub_dict(path, pattern, repl):
    text = open(path).read()
    new = re.sub(pattern, repl, text)
    if new == text:
        raise SystemExit(f"{path}: pattern {pattern!r} not found")
    open(path, "w").write(new)


def gas_case(work, key, rep, nsteps):
    """The tutorial's gas case (bench/coupled's foam_case) for the coupled or gas-alone variants."""
    case = rb.foam_case(work, f"{key}_{rep}_case", source_none=key in ("G", "G_lin", "pimple"),
                        nsteps=nsteps)
    props = os.path.join(case, "constant", "pcddProperties")
    if key == "F_cell":
        sub_dict(props, r"PCDDCoeffs\s*\{[^}]*\}", "PCDDCoeffs { porosity cell; }")
    if key == "G_lin":
        sub_dict(props, r"(?m)^momentumInterpolation\s+[^;]*;", "momentumInterpolation linear;")
    if key in ("G", "G_lin", "pimple"):  # one write at the end, the same for all three
        sub_dict(os.path.join(case, "system", "controlDict"), r"(?m)^writeInterval\s+[^;]*;",
                 f"writeInterval   {nsteps // rb.RATIO};")
    return case


def last_thermo(log):
    """The final thermo line (step atoms ke) of a LIGGGHTS log."""
    rows = re.findall(r"(?m)^\s*(\d+)\s+(\d+)\s+([-+0-9.eE]+)\s*$", open(log, errors="replace").read())
    return rows[-1] if rows else None


def internal_field(path):
    """The numbers of a nonuniform internalField (vectors' components one after the other) and
    its cell count."""
    values = foam.internal_field(path)
    return [x for v in values for x in (v if isinstance(v, tuple) else (v,))], len(values)


def gas_fields(case):
    times = foam.time_dirs(case)
    if not times:
        raise SystemExit(f"{case}: no written time")
    t = times[-1]
    return {f: internal_field(os.path.join(case, t, f))[0] for f in ("U", "p")}


def run_variant(key, a, exe, work, data, rep):
    desc, kind, switches = VARIANTS[key]
    nsteps = round(a.time / rb.DT_DEM)
    d = os.path.join(work, f"{key}_{rep}")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    res = {}
    if kind == "gas":
        case = gas_case(work, key, rep, nsteps)
        prog = "pimpleFoam" if key == "pimple" else exe["foam"]
        with open(os.path.join(case, "log.gas"), "w") as log:
            t0 = time.time()
            proc = subprocess.Popen(WRAP_GAS + [prog], cwd=case, stdout=log, stderr=subprocess.STDOUT)
            rc, res["gas_cpu"] = rb.wait_rusage(proc, 1200)
        res["wall"] = time.time() - t0
        if rc != 0:
            raise SystemExit(f"{key}: {prog} exited with {rc}: {case}/log.gas")
        res.update(rb.foam_times(os.path.join(case, "log.gas")))
        res["fields"] = gas_fields(case)
        return res
    sw = dict(cohesion=0, porosity=0, feed=0, couple=0, every=rb.RATIO,
              feed_every=max(k for k in range(1, min(rb.RATIO, 80) + 1) if rb.RATIO % k == 0))
    sw.update(switches)
    peer, endpoint = None, "none"
    if kind == "peer":
        ep_file = os.path.join(d, "peer.endpoint")
        peer = subprocess.Popen([exe["peer"], "--endpoint", "tcp:127.0.0.1:0", "--write-endpoint", ep_file,
                                 "--dt-cfd", repr(rb.RATIO * rb.DT_DEM), "--steps", str(nsteps // rb.RATIO),
                                 "--gas-velocity", "0", "1.7", "0", "--density", "1.28",
                                 "--viscosity", "1.7e-5", "--drag-law", "PCDD",
                                 "--porosity-source", sw.get("psource", "kernel"),
                                 "--connect-timeout", "60", "--read-timeout", "120"],
                                cwd=d, stdout=open(os.path.join(d, "peer.out"), "w"), stderr=subprocess.STDOUT)
        endpoint = rb.wait_endpoint(ep_file, peer, "uniform_gas_peer")
    elif kind == "foam":
        case = gas_case(work, key, rep, nsteps)
        peer = subprocess.Popen([exe["foam"]], cwd=case, stdout=open(os.path.join(case, "log.pcddFoam"), "w"),
                                stderr=subprocess.STDOUT)
        endpoint = rb.wait_endpoint(os.path.join(case, "coupling.endpoint"), peer, "pcddFoam")
    cmd = WRAP + [exe["stock" if key == "stock" else "pcdd"], "-in", SCRIPT, "-log", "log.liggghts",
           "-var", "data", data, "-var", "nsteps", str(nsteps), "-var", "endpoint", endpoint]
    for k, v in sw.items():
        cmd += ["-var", k, str(v)]
    t0 = time.time()
    lmp = subprocess.Popen(cmd, cwd=d, stdout=open(os.path.join(d, "screen"), "w"), stderr=subprocess.STDOUT)
    rc, res["dem_cpu"] = rb.wait_rusage(lmp, 1800)
    if peer is not None:
        prc, res["gas_cpu"] = rb.wait_rusage(peer, 120)
        if prc != 0:
            raise SystemExit(f"{key}: the gas side exited with {prc} (see {d} / {work}/{key}_{rep}_case)")
    res["wall"] = time.time() - t0
    if rc != 0:
        raise SystemExit(f"{key}: LIGGGHTS exited with {rc}: {d}/screen")
    res.update(rb.liggghts_timers(os.path.join(d, "log.liggghts")))
    res["thermo"] = last_thermo(os.path.join(d, "log.liggghts"))
    res["cpu"] = res["dem_cpu"] + res.get("gas_cpu", 0.0)
    return res


# Rows of the figures: (feature, on/off, variant with it, variant without it, what "without" is).
ROWS = [
    ("plugin loaded, no pcdd style", "off", "plugin", "stock", "stock liggghts, same input"),
    ("cohesion/hamaker", "on", "coh", "plugin", "no cohesion fix"),
    ("cohesion/hamaker with H_a = 0 everywhere", "off", "coh0", "plugin", "no cohesion fix"),
    ("porosity/kernel (3 wall mirrors, every 80)", "on", "kern", "plugin", "no porosity fix"),
    ("porosity/kernel without mirrors", "on", "kern_nowall", "plugin", "no porosity fix"),
    ("the 3 wall mirrors", "on", "kern", "kern_nowall", "porosity/kernel without walls"),
    ("riser/feed (every 80)", "on", "feed", "plugin", "no feed fix"),
    ("thermo every 2000 (the bench's)", "on", "plugin", "thermo0", "thermo 0"),
    ("thermo every 80", "on", "thermo80", "thermo0", "thermo 0"),
    ("dump every 2000 (tutorial's columns)", "on", "D_dump", "D", "no dump"),
    ("coupling to uniform_gas_peer (DEM side + peer)", "on", "E_off", "D", "D, no coupling fix"),
    ("coupling, DEM process only", "on", "E_off", "D", "D, no coupling fix"),
    ("progress_wall 10 (the default) vs off", "off", "E_def", "E_off", "progress off, progress_wall off"),
    ("progress every coupling step", "on", "E_prog", "E_off", "progress off, progress_wall off"),
    ("kernel vs cell porosity, mesh-free peer", "on", "E_off", "E_cell", "cell porosity, no porosity fix"),
    ("kernel vs cell porosity, coupled riser", "on", "F", "F_cell", "cell porosity, no porosity fix"),
    ("the coupled riser vs DEM only", "on", "F", "D", "D (DEM only, same parts)"),
    ("the coupled riser vs stock DEM only", "on", "F", "stock", "stock liggghts DEM only"),
    ("pcddFoam with no particles", "off", "G", "pimple", "stock pimpleFoam, same case"),
    ("pcddFoam with no particles, linear interpolation", "off", "G_lin", "pimple", "stock pimpleFoam, same case"),
]
SAME = [("stock", "plugin"), ("plugin", "coh0"), ("plugin", "thermo0"), ("plugin", "thermo80"),
        ("D", "D_dump"), ("E_off", "E_def"), ("E_off", "E_prog"), ("F", "F")]  # F vs F: the repeats among themselves


def arguments(parser):
    """The positional arguments both scripts take: the four programs and the work folder."""
    for name in ("stock", "pcdd", "peer", "foam", "workdir"):
        parser.add_argument(name)
    parser.add_argument("--ratio", type=int, default=80)


def prepare(a):
    """run_bench's set-up (ratio, programs, work folder, the tutorial's fill)."""
    return rb.prepare(a)


def main():
    p = argparse.ArgumentParser()
    arguments(p)
    p.add_argument("--time", type=float, default=0.004)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--only", default=",".join(VARIANTS))
    a = p.parse_args()
    exe, work, data = prepare(a)
    keys = a.only.split(",")
    bad = [k for k in keys if k not in VARIANTS]
    if bad:
        raise SystemExit(f"unknown variant(s) {bad} (known: {','.join(VARIANTS)})")
    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    loads = [os.getloadavg()[0]]
    results = {k: [] for k in keys}
    for rep in range(a.repeat):
        for k in keys:
            r = run_variant(k, a, exe, work, data, rep)
            results[k].append(r)
            print(f"rep {rep} {k}: " + ", ".join(f"{n} {v:.3f}" for n, v in r.items()
                                                if isinstance(v, float)), flush=True)
        loads.append(os.getloadavg()[0])
    nsteps = round(a.time / rb.DT_DEM)
    out = [f"{a.time * 1e3:g} ms simulated = {nsteps} DEM steps, {nsteps // rb.RATIO} gas steps "
           f"(--ratio {rb.RATIO}), 8230 particles, 1 process per program; median (min–max) of {a.repeat} "
           f"interleaved runs; started {started}, load average (1 min) after each round: "
           + ", ".join(f"{x:.1f}" for x in loads), "",
           "| variant | wall [s] | LIGGGHTS loop [s] | Neigh (builds) | DEM CPU [s] | gas CPU [s] | CPU total [s] | spread of CPU total |",
           "|---|---|---|---|---|---|---|---|"]
    for k in keys:
        rs = results[k]
        b = rb.med(rs, "builds")
        c = rb.med(rs, "cpu") if "cpu" in rs[0] else rb.med(rs, "gas_cpu")
        out.append(f"| {k}: {VARIANTS[k][0]} | {rb.fmt(rb.med(rs, 'wall'))} | {rb.fmt(rb.med(rs, 'loop'))} | "
                   f"{rb.fmt(rb.med(rs, 'neigh'))}{'' if b is None else f' ({b[0]:.0f})'} | "
                   f"{rb.fmt(rb.med(rs, 'dem_cpu'))} | {rb.fmt(rb.med(rs, 'gas_cpu'))} | {rb.fmt(c)} | "
                   f"{100 * (c[2] - c[1]) / c[0]:.1f} % |")

    def total(k, dem_only=False):
        return rb.med(results[k], "dem_cpu" if dem_only else ("cpu" if "cpu" in results[k][0] else "gas_cpu"))[0]

    def one(r, col):
        return r[col or ("cpu" if "cpu" in r else "gas_cpu")]

    # Δ of the medians, and the same round's pair (run next to each other) as a measure of the noise.
    out += ["", "| feature | on/off | with | without | Δ CPU [s] | Δ / without | paired per round: median (min … max) | without = |",
            "|---|---|---|---|---|---|---|---|"]
    for name, kind, w, wo, what in ROWS:
        if w not in results or wo not in results:
            continue
        dem_only = name.endswith("DEM process only")
        x, y = total(w, dem_only), total(wo, dem_only)
        col = "dem_cpu" if dem_only else None
        per = [100 * (one(rw, col) - one(rwo, col)) / one(rwo, col) for rw, rwo in zip(results[w], results[wo])]
        out.append(f"| {name} | {kind} | {w} | {wo} | {x - y:+.3f} | {100 * (x - y) / y:+.1f} % | "
                   f"{statistics.median(per):+.1f} % ({min(per):+.1f} … {max(per):+.1f}) | {what} |")
    out += ["", "Equal outputs (final thermo line step/atoms/ke; gas: U and p after the last step):", ""]
    for x, y in SAME:
        if x in results and y in results:
            tx = {r["thermo"] for r in results[x]}
            ty = {r["thermo"] for r in results[y]}
            out.append(f"* {x} vs {y}: {'equal' if tx == ty and len(tx) == 1 else 'DIFFER'} "
                       f"({sorted(tx)} / {sorted(ty)})")
    for x in ("G", "G_lin"):
        if x in results and "pimple" in results:
            fa, fb = results[x][0]["fields"], results["pimple"][0]["fields"]
            scale = max(abs(v) for v in fb["U"]) or 1.0
            dp = [u - v for u, v in zip(fa["p"], fb["p"])]
            msg = [f"max |ΔU| / max |U| = {max(abs(u - v) for u, v in zip(fa['U'], fb['U'])) / scale:.2e}",
                   f"Δp from {min(dp):.4g} to {max(dp):.4g} m²/s² (max |p| {max(abs(v) for v in fb['p']):.4g}; "
                   f"pcddFoam's gravity g·y is 0 to {9.81 * 0.04:.4g} over the 40 mm riser)"]
            out.append(f"* {x} vs pimple: " + ", ".join(msg))
    text = "\n".join(out)
    print(text)
    open(os.path.join(work, "figures.md"), "w").write(text + "\n")


if __name__ == "__main__":
    main()
