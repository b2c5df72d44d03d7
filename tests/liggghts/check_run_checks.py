#!/usr/bin/env python3
"""The checks fix cohesion/hamaker and fix porosity/kernel make in DEM-only runs (issue 13),
each against a number computed here from its formula, not read from the code under test.

usage: check_run_checks.py MODE EXE INPUTS WORKDIR

  vdw_ok            dt = t_vdW/7.3: the check line, t_vdW equal to pi sqrt(m_eff/k_vdW) with
                    k_vdW = 2 A R_eff/(6 H0^3) (1e-6), no warning
  vdw_advised       dt = t_vdW/2.4: exit 0, a WARNING naming the advised limit t_vdW/pi
  vdw_stop          dt = t_vdW/1.47 (the cohesiveAgglomeration tutorial's 5e-7 s): ERROR naming
                    the stop limit, t_vdW and the largest safe step t_vdW/(pi/2) (1e-5)
  vdw_stop_warn     the same with 'check warn': exit 0, a WARNING naming the stop limit
  vdw_stop_off      the same with 'check off': exit 0, no check line, no warning
  vdw_heavy_A       A = 1e-18 J (Bond number ~1e4) at dt = 1e-7 s: t_vdW 10x shorter, ERROR
  lost              two of three particles move out through the fixed x boundary: one WARNING
                    naming 2 when the first goes, one at the end of the run (2 of 3), from the
                    first of the two fixes only; the count from the particles' straight paths
  lost_none_insert  particles inserted during the run (fix insert/pack), none lost: no WARNING
  nan_cohesion      particle 2 gets a NaN force (fix addforce): ERROR of fix cohesion/hamaker
                    naming particle ID 2, exit status non-zero, no std::terminate
  nan_porosity      the same for fix porosity/kernel (it used to end in std::terminate)
  h_small           h = 1e-9 m (nm for um): WARNING h/d = 1.85e-5 diameters, and the calibrated
                    lambda (from the kernel's W(0) for two isolated particles) outside [0.1, 10]
  h_large           h = 1e-3 m = 18.5 d: WARNING for h; lambda warned iff the hand-computed
                    lambda (W(0) + W(r12)) is outside [0.1, 10]
  lambda_given      lambda 5.7e9: WARNING naming it and the range
  ranges_ok         h = 2.5 d, lambda 1: no range WARNING
A mode ending in _np2 runs under mpirun -np 2 (the checks are collective: no hang, one
message)."""
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import liggghts_run as lr
from pcdd.cli import positional  # noqa: E402 (python/ is on the path through liggghts_run)

D, RHO, H0 = 54e-6, 930.0, 0.4e-9
BOX = (1e-3, 1e-3)  # x, y extent; slab thickness T = D (z from -2.7e-5 to 2.7e-5)
T = D


def t_vdw(a, d=D, rho=RHO, h0=H0):
    """pi sqrt(m_eff / k_vdW), k_vdW = |dF/ds| at H0 of F = A R_eff / (6 s^2) (two equal spheres)."""
    m = rho * math.pi * d ** 3 / 6.0
    r_eff = d / 4.0
    k = 2.0 * a * r_eff / (6.0 * h0 ** 3)
    return math.pi * math.sqrt((m / 2.0) / k)


def quintic_2d(r, h):
    """The quintic spline of doc/design.md §1.1 in 2D, sigma = 7/(478 pi h^2), support 3h."""
    q = r / h
    w = 0.0
    for edge, c in ((3.0, 1.0), (2.0, -6.0), (1.0, 15.0)):
        if q < edge:
            w += c * (edge - q) ** 5
    return 7.0 / (478.0 * math.pi * h * h) * w


def calibrated_lambda(h, positions):
    """lambda = fill N / sum_i S_i, S_i = sum_j W(r_ij) V_j / T, fill from the box (2D slab)."""
    v = math.pi * D ** 3 / 6.0
    fill = len(positions) * v / (BOX[0] * BOX[1] * T)
    s = 0.0
    for xi, yi in positions:
        for xj, yj in positions:
            s += quintic_2d(math.hypot(xi - xj, yi - yj), h) * v / T
    return fill * len(positions) / s


def run(workdir, name, **over):
    v = dict(dt=1e-7, d=D, rho=RHO, A=1e-20, vx=0.0, x1=5e-4, x2=5e-4, x3=5e-4,
             fix1="", fix2="", extra="", nsteps=10, zhalf=2.7e-5)
    v.update(over)
    rc, out = lr.run(EXE, os.path.join(INPUTS, "in.run_checks"),
                     os.path.join(workdir, name + NP_SUFFIX), v, nprocs=NPROCS, check=False)
    errors = [l for l in out.splitlines() if l.startswith("ERROR")]
    warnings = [l for l in out.splitlines() if l.startswith("WARNING")]
    return rc, out, errors, warnings


def number_after(text, label):
    m = re.search(re.escape(label) + r"\s*([-+0-9.eE]+)", text)
    if not m:
        lr.fail(f"no '{label}' number in: {text}")
    return float(m.group(1))


def close(a, b, rel, what):
    print(f"{what}: {a:.10g} (run) vs {b:.10g} (formula)")
    if abs(a - b) > rel * abs(b):
        lr.fail(f"{what} differs by more than {rel} relative")


COH = "fix vdw all cohesion/hamaker s_max 1e-6"
POR = "fix eps all porosity/kernel dim 2 normal z thickness 54e-6"


def vdw_mode(mode, work):
    tv = t_vdw(1e-20)
    if mode == "vdw_ok":
        rc, out, e, w = run(work, mode, dt=1e-7, fix1=COH)
        line = next((l for l in out.splitlines() if "check van der Waals time scale at H0" in l), None)
        if rc != 0 or line is None:
            lr.fail(f"expected exit 0 and the check line (exit {rc})")
        close(number_after(line, "t_vdW ="), tv, 1e-6, "t_vdW")
        if any("van der Waals" in x for x in w):
            lr.fail("no warning expected at t_vdW/7.3")
    elif mode == "vdw_advised":
        rc, out, e, w = run(work, mode, dt=3e-7, fix1=COH)
        hit = [x for x in w if "exceeds the advised limit of the van der Waals time scale at H0" in x]
        if rc != 0 or not hit or "stop limit" in hit[0]:
            lr.fail(f"expected exit 0 and a warning about the advised limit only (exit {rc}, {w})")
        close(number_after(hit[0], "t_vdW ="), tv, 1e-5, "t_vdW in the warning")
        close(number_after(hit[0], "t_vdW/3.14159 ="), tv / math.pi, 1e-5, "advised step")
    elif mode in ("vdw_stop", "vdw_heavy_A"):
        a, dt = (1e-20, 5e-7) if mode == "vdw_stop" else (1e-18, 1e-7)
        rc, out, e, w = run(work, mode, dt=dt, A=a, fix1=COH)
        print(f"exit {rc}; {e[:1]}")
        if rc == 0 or not e or "exceeds the stop limit of the van der Waals time scale at H0" not in e[0]:
            lr.fail("expected a non-zero exit and an ERROR naming the vdW stop limit")
        close(number_after(e[0], "t_vdW ="), t_vdw(a), 1e-5, "t_vdW in the error")
        close(number_after(e[0], "the largest safe DEM step is"), t_vdw(a) / (math.pi / 2), 1e-5,
              "largest safe step")
        if "'check warn'" not in e[0]:
            lr.fail("the error must name the keyword that runs anyway")
    elif mode == "vdw_stop_warn":
        rc, out, e, w = run(work, mode, dt=5e-7, fix1=COH + " check warn")
        if rc != 0 or not [x for x in w if "and its stop limit" in x]:
            lr.fail(f"check warn: expected exit 0 and a warning naming the stop limit (exit {rc})")
    elif mode == "vdw_stop_off":
        rc, out, e, w = run(work, mode, dt=5e-7, fix1=COH + " check off")
        if rc != 0 or "check van der Waals" in out or any("van der Waals" in x for x in w):
            lr.fail(f"check off: expected exit 0 and no check output (exit {rc})")
    print("PASS")


def lost_mode(mode, work):
    dt, nsteps, vx = 1e-7, 300, 10.0
    x = (9.9e-4, 9.5e-4, 5e-4)
    if mode == "lost":
        # Straight paths (no contacts: 0.25 mm apart in y; A = 0): who crosses x = 1 mm?
        expected = sum(1 for xi in x if xi + vx * dt * nsteps >= BOX[0])
        rc, out, e, w = run(work, mode, A=0.0, vx=vx, x1=x[0], x2=x[1], x3=x[2], nsteps=nsteps,
                            fix1=POR + " h 1.35e-4 lambda 1", fix2=COH)
        lost = [l for l in w if "lost by LIGGGHTS" in l]
        print(f"expected lost {expected}; exit {rc}; {lost}")
        if rc != 0 or len(lost) != 2:
            lr.fail("expected exit 0 and two lost-particle warnings (at the loss, at the end)")
        if not all("fix porosity/kernel (ID eps)" in l for l in lost):
            lr.fail("only the first of the fixes (porosity/kernel) reports")
        end = lost[1]
        if f"{expected} particle(s) lost by LIGGGHTS during this run" not in end or \
                f"{len(x)} at its start, {len(x) - expected} at its end" not in end:
            lr.fail(f"the end-of-run warning must name {expected} lost of {len(x)}")
    else:  # lost_none_insert: the count rises by insertion, nothing leaves
        ins = ("fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 930 "
               "radius constant 27e-6 volume_limit 1e-16")
        # A box 0.4 mm high (LIGGGHTS' insertion finds no volume in a one-diameter slab).
        rc, out, e, w = run(work, mode, A=0.0, nsteps=200, zhalf=2e-4,
                            fix1="fix eps all porosity/kernel h 1.35e-4 lambda 1",
                            fix2=ins, extra="include " + os.path.abspath(os.path.join(INPUTS, "in.run_checks_insert")))
        atoms = re.findall(r"^\s*(\d+)\s+(\d+)\s", out, re.M)
        counts = [int(a[1]) for a in atoms]
        print(f"exit {rc}; atom counts {counts[:1]} .. {counts[-1:]}; warnings {w}")
        if rc != 0 or not counts or counts[-1] <= 3:
            lr.fail("expected exit 0 and particles inserted")
        if any("lost" in l for l in w):
            lr.fail("no lost-particle warning expected")
    print("PASS")


def nan_mode(mode, work):
    fix = COH if mode == "nan_cohesion" else POR + " h 1.35e-4 lambda 1"
    style = "cohesion/hamaker" if mode == "nan_cohesion" else "porosity/kernel"
    rc, out, e, w = run(work, mode, fix1=fix, extra="fix bad second addforce v_nan 0.0 0.0")
    print(f"exit {rc}; {e[:1]}")
    if "terminate called" in out or "Signal:" in out:
        lr.fail("crashed instead of an ERROR")
    if rc == 0 or not e or f"fix {style}" not in e[0] or "particle ID 2 has a non-finite position" not in e[0]:
        lr.fail(f"expected an ERROR of fix {style} naming particle ID 2")
    print("PASS")


def range_mode(mode, work):
    pos = [(5e-4, 2.5e-4), (5e-4, 5e-4), (5e-4, 7.5e-4)]
    h = {"h_small": 1e-9, "h_large": 1e-3, "lambda_given": 1.35e-4, "ranges_ok": 1.35e-4}[mode]
    lam = {"lambda_given": " lambda 5.7e9", "ranges_ok": " lambda 1"}.get(mode, "")
    rc, out, e, w = run(work, mode, fix1=f"{POR} h {h}{lam}", nsteps=1)
    hw = [l for l in w if "keyword 'h' =" in l]
    lw = [l for l in w if "lambda =" in l and "sensible range" in l]
    print(f"exit {rc}; h warnings {hw}; lambda warnings {lw}")
    if rc != 0:
        lr.fail("expected exit 0")
    h_in_d = h / D
    h_out = h_in_d < 1.0 or h_in_d > 10.0
    if h_out != bool(hw):
        lr.fail(f"h = {h_in_d:.4g} d: a warning expected iff outside 1 to 10 diameters")
    if hw:
        close(number_after(hw[0], "is"), h_in_d, 1e-8, "h in diameters")
    if mode == "lambda_given":
        lam_expected = 5.7e9
    elif mode == "ranges_ok":
        lam_expected = 1.0
    else:
        lam_expected = calibrated_lambda(h, pos)
    lam_out = lam_expected < 0.1 or lam_expected > 10.0
    if lam_out != bool(lw):
        lr.fail(f"lambda = {lam_expected:.4g}: a warning expected iff outside 0.1 to 10")
    if lw:
        close(number_after(lw[0], "lambda ="), lam_expected, 1e-8, "lambda")
        if "0.1 to 10" not in lw[0]:
            lr.fail("the warning must name the range")
    print("PASS")


MODE_ARG, EXE, INPUTS, WORKDIR = positional(__doc__, "MODE", "EXE", "INPUTS", "WORKDIR")
NP_SUFFIX = "_np2" if MODE_ARG.endswith("_np2") else ""
NPROCS = 2 if NP_SUFFIX else 1


def main():
    mode, work = MODE_ARG.removesuffix("_np2"), WORKDIR
    if mode.startswith("vdw"):
        vdw_mode(mode, work)
    elif mode.startswith("lost"):
        lost_mode(mode, work)
    elif mode.startswith("nan"):
        nan_mode(mode, work)
    else:
        range_mode(mode, work)


if __name__ == "__main__":
    main()
