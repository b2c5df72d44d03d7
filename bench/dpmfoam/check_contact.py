#!/usr/bin/python3
"""Checks in DPMFoam itself what bench/dpmfoam/case's contact settings give: one head-on
particle-particle collision and one normal particle-wall collision, in the case's own mesh and
kinematicCloudProperties with the gas forces off (no drag, no gravity, cloud not coupled), at
impact speed V (default 0.1 m/s, where contact.py matched the restitution).

From the particles' positions and velocities at every step (gas step = sub-step 2.5e-7 s, the
DEM step of in.microRiser) it reports the contact time t_c (between the zero crossings of the
surface gap, interpolated between steps), the stiffness it implies, k = m_eff (pi^2 + ln^2 e) / t_c^2, and the restitution e, next to what
in.microRiser's linear spring-dashpot gives (k_n = 10 N/m, e = 0.9 pair, 0.928 wall).

usage: check_contact.py WORKDIR [--speed 0.1]
Needs blockMesh and DPMFoam on PATH."""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from run_bench import CASE, set_entry  # noqa: E402
from pcdd.foam import cloud_field, positions  # noqa: E402  (python/ on the path through run_bench)

D, RHO, DT = 54e-6, 930.0, 2.5e-7
MASS = RHO * math.pi / 6 * D ** 3
GAP = 1e-6  # surface gap at t = 0


def injection(name, pos, u):
    return (f"        {name}\n        {{\n            type manualInjection; massTotal 0; parcelBasisType fixed;\n"
            f"            nParticle 1; SOI 0; positionsFile \"positions_{name}\"; U0 ({u} 0 0);\n"
            "            sizeDistribution { type fixedValue; fixedValueDistribution { value 54e-6; } }\n"
            "        }\n"), (name, pos)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("workdir")
    p.add_argument("--speed", type=float, default=0.1)
    a = p.parse_args()
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    v = a.speed
    case = os.path.abspath(os.path.join(a.workdir, "contact"))
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(CASE, case)
    # Particles A (moving +x) and B (moving -x) 1 um apart at mid-width, y = 20 mm; particle W
    # 1 um from the left wall at y = 10 mm, moving towards it.
    x0 = 1.25e-3
    inj = [injection("A", (x0 - 0.5 * D - 0.5 * GAP, 20e-3), 0.5 * v),
           injection("B", (x0 + 0.5 * D + 0.5 * GAP, 20e-3), -0.5 * v),
           injection("W", (0.5 * D + GAP, 10e-3), -v)]
    props = os.path.join(case, "constant", "kinematicCloudProperties")
    text = open(props).read()
    text = re.sub(r"particleForces\s*\{.*?\n    \}\n", "particleForces\n    {\n    }\n", text, count=1, flags=re.S)
    text = re.sub(r"injectionModels\s*\{.*?\n    \}\n", "injectionModels\n    {\n" + "".join(s for s, _ in inj)
                  + "    }\n", text, count=1, flags=re.S)
    open(props, "w").write(text)
    set_entry(props, "coupled", "false")
    for _, (name, (x, y)) in inj:
        with open(os.path.join(case, "constant", f"positions_{name}"), "w") as f:
            f.write("FoamFile { version 2.0; format ascii; class vectorField; object positions; }\n"
                    f"1\n(\n({x!r} {y!r} 0)\n)\n")
    control = os.path.join(case, "system", "controlDict")
    t_end = 3 * GAP / v + 4 * math.pi * math.sqrt(MASS / 10.0)
    nsteps = math.ceil(t_end / DT)
    set_entry(control, "deltaT", repr(DT))
    set_entry(control, "endTime", repr(nsteps * DT))
    set_entry(control, "writeInterval", "1")
    for cmd in (["blockMesh"], ["DPMFoam"]):
        r = subprocess.run(cmd, cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        open(os.path.join(case, f"log.{cmd[0]}"), "w").write(r.stdout)
        if r.returncode != 0:
            raise SystemExit(f"{cmd[0]} failed: {case}/log.{cmd[0]}")
    if re.search(r"(\d+) move-collide subCycles", open(os.path.join(case, "log.DPMFoam")).read()):
        print("note: DPMFoam sub-cycled the 2.5e-7 s steps (the step is then shorter)")
    times = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and d != "0"), key=float)
    series = []
    for t in times:
        lag = os.path.join(case, t, "lagrangian", "kinematicCloud")
        pos = [xyz for xyz, _ in positions(os.path.join(lag, "positions"))]
        vel = [q[:3] for q in cloud_field(os.path.join(lag, "U"))]
        series.append((float(t), pos, vel))

    def report(what, m_eff, e_ref, gap_of, vx_rel_of):
        gaps = [(t, gap_of(pos)) for t, pos, _ in series]
        # contact start and end: where the surface gap crosses zero (linear between steps)
        cross = [t0 + (t1 - t0) * g0 / (g0 - g1) for (t0, g0), (t1, g1) in zip(gaps, gaps[1:])
                 if (g0 < 0) != (g1 < 0)]
        if len(cross) != 2:
            raise SystemExit(f"{what}: {len(cross)} gap crossings (not one contact): {case}")
        tc = cross[1] - cross[0]
        e = vx_rel_of(series[-1][2]) / v
        k = m_eff * (math.pi ** 2 + math.log(e) ** 2) / tc ** 2 if 0 < e < 1 else float("nan")
        zeta = -math.log(e_ref) / math.sqrt(math.pi ** 2 + math.log(e_ref) ** 2)
        tc_ref = math.pi / (math.sqrt(10.0 / m_eff) * math.sqrt(1 - zeta ** 2))
        deepest = -min(g for _, g in gaps)
        print(f"{what}: contact time {tc:.4g} s (in.microRiser {tc_ref:.4g} s), k_n = {k:.4g} N/m (10), "
              f"e = {e:.4f} ({e_ref:.4f}), peak overlap {deepest:.3g} m "
              f"(undamped 10 N/m spring: {v * math.sqrt(m_eff / 10.0):.3g} m)")

    def pair_gap(pos):
        xa, xb = sorted(q[0] for q in pos if 15e-3 < q[1] < 25e-3)
        return (xb - xa) - D

    def pair_vrel(vel):
        ends = series[-1][1]
        idx = sorted((q[0], i) for i, q in enumerate(ends) if 15e-3 < q[1] < 25e-3)
        return vel[idx[1][1]][0] - vel[idx[0][1]][0]

    def wall_gap(pos):
        return min(q[0] for q in pos if q[1] < 15e-3) - 0.5 * D

    def wall_v(vel):
        ends = series[-1][1]
        return [vel[i][0] for i, q in enumerate(ends) if q[1] < 15e-3][0]

    le = math.log(0.9)
    gamma = 2 * math.sqrt(0.5 * MASS * 10.0) * (-le) / math.sqrt(math.pi ** 2 + le ** 2)
    zeta_w = gamma / (2 * math.sqrt(MASS * 10.0))
    e_w = math.exp(-math.pi * zeta_w / math.sqrt(1 - zeta_w ** 2))
    print(f"DPMFoam v1912, bench/dpmfoam/case contact settings, impact speed {v:g} m/s, step {DT:g} s, "
          f"{len(series)} steps written")
    report("pair", 0.5 * MASS, 0.9, pair_gap, pair_vrel)
    report("wall", MASS, e_w, wall_gap, wall_v)


if __name__ == "__main__":
    main()
