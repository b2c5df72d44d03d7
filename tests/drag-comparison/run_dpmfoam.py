#!/usr/bin/python3
"""ctest drag_comparison.dpmfoam_stock_laws: the distribution's OpenFOAM v1912 DPMFoam (/usr/bin,
code no one here wrote) with its own sphereDrag, WenYuDrag and ErgunWenYuDrag, against this
project's laws of the same name (SchillerNaumann, WenYu, Gidaspow of pcdd::core) on the same
cases. doc/stock-drag-reference.md: the formulas side by side and the measured table.

Each DPMFoam quantity is checked twice:
  * against the STOCK formula (transcribed below from the v1912 source, build/openfoam-headers/
    .../ParticleForces/Drag/*DragForce.C), evaluated at DPMFoam's own cell porosity alpha.air
    and slip: this checks that we read DPMFoam's output right (what runs is what the source says);
  * against the PROJECT's law (pcdd_drag_beta / pcdd_settling_reference, i.e. pcdd::core) at the
    same porosity and slip, through the relation the two formulas imply:
      WenYuDrag      beta_DPM * eps = beta_WenYu      (DPMFoam's coefficient is model B's: 1/eps)
      ErgunWenYuDrag beta_DPM * eps = beta_Gidaspow   (both branches; the same switch at 0.8)
      sphereDrag     beta_DPM = beta_SchillerNaumann (1 + Re^(2/3)/6)/(1 + 0.15 Re^0.687)
                     (sphereDrag is Putnam's C_d, not Schiller-Naumann's)
    so a difference between the codes other than the documented one fails.

Cases (tests/drag-comparison/dpmfoam/, one-way: "coupled false"):
  settling  one parcel of one particle (d 54 um, rho_p 930) from rest in still gas, 0.15 s =
            17 relaxation times: the terminal slip |U.air - U_p| against the root of each law.
            DPMFoam's implicit-Euler particle step has the law's exact root as its fixed point
            (whatever dt), so the limit is the remaining exp(-17) = 4e-8 of the approach.
  bed       two fixed beds (porosity 0.6 and 0.9, one parcel of N particles per 1 mm cell, d 100
            um, rho_p 2500, no gravity) in a 0.5 m/s gas flow: beta of every parcel in each of 19
            steps, from DPMFoam's own velocity change (implicit Euler, one calc() a step:
            beta = m dU / (dt (U_c - U_p - dU)), exact), against both formulas. Round-off only.
usage: run_dpmfoam.py REPO WORKDIR  (PCDD_DRAG_BETA, PCDD_SETTLING_REFERENCE in the environment;
DPMFoam and blockMesh on PATH, WM_PROJECT_DIR/FOAM_ETC for OpenFOAM v1912)
Writes WORKDIR/dpmfoam_results.json."""
import json
import math
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402
from pcdd.foam import cloud_field, positions, read_field, time_dirs  # noqa: E402

REPO, WORK = (os.path.abspath(a) for a in positional(__doc__, "REPO", "WORKDIR"))
os.makedirs(WORK, exist_ok=True)
HERE = os.path.join(REPO, "tests", "drag-comparison", "dpmfoam")
BETA_TOOL = os.environ["PCDD_DRAG_BETA"]
SETTLING_REF = os.environ["PCDD_SETTLING_REFERENCE"]
MODELS = {  # DPMFoam model -> (its dictionary entry, the project's law of the same name)
    "sphereDrag": ("sphereDrag;", "SchillerNaumann"),
    "WenYuDrag": ("WenYuDrag { alphac alpha.air; }", "WenYu"),
    "ErgunWenYuDrag": ("ErgunWenYuDrag { alphac alpha.air; }", "Gidaspow"),
}
# Limits (relative). Settling: 17 relaxation times leave exp(-17) = 4e-8 of the approach, the
# velocity is written with 16 digits, the slip uses the gas velocity of the particle's cell:
# 1e-6 is 25x the expected residual and 8000x below the sphereDrag/SchillerNaumann difference.
# Bed: the inversion of DPMFoam's Euler step is exact; dU ~ 1e-3 of U_p written with 17 digits
# leaves ~1e-13; 1e-9 covers that with room and is 1e8x below the 1/eps factor (0.1 .. 0.67).
TOL_SETTLING = 1e-6
TOL_CONVERGED = 1e-7  # |U(0.15) - U(0.14)| / U: the terminal state is reached
TOL_BED = 1e-9
failures = []


def fail(msg):
    print("FAIL: " + msg)
    failures.append(msg)


# --- the stock formulas, transcribed from OpenFOAM v1912 (src/lagrangian/intermediate/
# submodels/Kinematic/ParticleForces/Drag/): Sp [kg/s], force = Sp (U_c - U_p),
# Re = rho_c |U_c - U_p| d / mu_c (the interstitial slip), alphac the cell value of alpha.air.
def cdre_sphere(re):       # SphereDragForce::CdRe
    return 0.424 * re if re > 1000.0 else 24.0 * (1.0 + 1.0 / 6.0 * re ** (2.0 / 3.0))


def cdre_wenyu(re):        # WenYuDragForce::CdRe = ErgunWenYuDragForce::CdRe
    return 0.44 * re if re > 1000.0 else 24.0 * (1.0 + 0.15 * re ** 0.687)


def sp_stock(model, alphac, re, d, mu):
    vol = math.pi * d ** 3 / 6.0           # mass/p.rho()
    if model == "sphereDrag":
        return vol * 0.75 * mu * cdre_sphere(re) / d ** 2
    if model == "ErgunWenYuDrag" and alphac < 0.8:
        return vol * (150.0 * (1.0 - alphac) / alphac + 1.75 * re) * mu / (alphac * d ** 2)
    return vol * 0.75 * cdre_wenyu(alphac * re) * mu * alphac ** -2.65 / (alphac * d ** 2)


def expected_ratio(model, re):
    """beta_DPMFoam * eps^k / beta_project implied by the two formulas (1 when only the
    documented convention differs)."""
    if model == "sphereDrag":   # Putnam's (1 + Re^(2/3)/6) for Schiller-Naumann's (1 + 0.15 Re^0.687)
        return cdre_sphere(re) / cdre_wenyu(re)
    return 1.0


def project_beta(rows):
    """rows of (law, eps, slip, d, rho, mu) -> beta of pcdd::core."""
    text = "".join("%s %.17g %.17g %.17g %.17g %.17g\n" % r for r in rows)
    out = subprocess.run([BETA_TOOL], input=text, stdout=subprocess.PIPE, text=True, check=True)
    return [float(x) for x in out.stdout.split()]


def field_at(field, cell):
    """The value of a read_field result in one cell."""
    return field.values[0] if field.uniform else field.values[cell]


def run_case(name, model, tag):
    case = os.path.join(WORK, f"{name}_{tag}")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, name), case)
    with open(os.path.join(case, "constant", "dragModel"), "w") as f:
        f.write(MODELS[model][0] + "\n")
    t0 = time.time()
    for app in ("blockMesh", "DPMFoam"):
        with open(os.path.join(case, f"log.{app}"), "w") as log:
            r = subprocess.run(["nice", app], cwd=case, stdout=log, stderr=subprocess.STDOUT,
                               timeout=300)
        if r.returncode != 0:
            raise RuntimeError(f"{app} failed in {case} (exit {r.returncode}), see log.{app}")
    return case, time.time() - t0


def times(case):
    return [(float(t), t) for t in time_dirs(case)]


def norm(v):
    return math.sqrt(sum(x * x for x in v))


results = {"settling": {}, "bed": {}}

# --- (a) settling sphere
D, RHO_P, RHO_G, MU, G = 54e-6, 930.0, 1.28, 1.28 * 1.328125e-05, 9.81
for model, (_, law) in MODELS.items():
    case, wall = run_case("settling", model, model)
    ts = times(case)
    (t_end, name_end), (t_prev, name_prev) = ts[-1], ts[-2]
    lag = lambda n, f: os.path.join(case, n, "lagrangian", "kinematicCloud", f)
    up = cloud_field(lag(name_end, "U"))[0]
    up_prev = cloud_field(lag(name_prev, "U"))[0]
    cell = positions(lag(name_end, "positions"))[0][1]
    uc = field_at(read_field(os.path.join(case, name_end, "U.air")), cell)
    eps = field_at(read_field(os.path.join(case, name_end, "alpha.air")), cell)
    slip = norm([a - b for a, b in zip(uc, up)])
    change = abs(norm(up) - norm(up_prev)) / norm(up)
    # the stock formula's root of Sp(w) w = V_p (rho_p - rho_g) g (gravity force m g (1 - rho_c/rho_p))
    weight = (RHO_P - RHO_G) * math.pi * D ** 3 / 6.0 * G
    lo, hi = 0.0, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        w_re = RHO_G * mid * D / MU
        lo, hi = (mid, hi) if sp_stock(model, eps, w_re, D, MU) * mid < weight else (lo, mid)
    root_stock = 0.5 * (lo + hi)
    ref = subprocess.run([SETTLING_REF, repr(D), repr(RHO_P), repr(RHO_G), repr(MU), repr(G),
                          "0.001", "0.001", law, repr(eps)], stdout=subprocess.PIPE, text=True,
                         check=True).stdout
    root_project = float(ref.split()[1])
    e_stock = (slip - root_stock) / root_stock
    e_project = (slip - root_project) / root_project
    re_t = RHO_G * slip * D / MU
    # implied by the formulas: at the terminal state Sp_DPM(w) w = beta_project(w') w', so the
    # roots differ where the drag at the same slip differs (sphereDrag: Putnam vs SN; the WenYu
    # forms by 1/eps, 6.6e-7 here, below the resolution)
    print(f"settling {model:15s} t={t_end:g} s, cell {cell}, alpha.air {eps:.12g}, "
          f"|U.air| {norm(uc):.2e}: slip {slip:.10g} m/s ({wall:.1f} s)")
    print(f"   stock formula root {root_stock:.10g} ({e_stock:+.2e}); "
          f"pcdd {law} root {root_project:.10g} ({e_project:+.2e}); Re_t {re_t:.4f}; "
          f"last 0.01 s changed it by {change:.1e}")
    results["settling"][model] = dict(law=law, slip=slip, alpha=eps, root_stock=root_stock,
                                      root_project=root_project, err_stock=e_stock,
                                      err_project=e_project, re=re_t, change=change,
                                      wall=wall)
    if change > TOL_CONVERGED:
        fail(f"settling {model}: not terminal yet (changed {change:.1e} in the last 0.01 s)")
    if abs(e_stock) > TOL_SETTLING:
        fail(f"settling {model}: slip {slip} vs its own formula's root {root_stock}: {e_stock:.2e}")
    if model == "sphereDrag":
        # the two roots differ: assert DPMFoam sits at Putnam's and that pcdd's SchillerNaumann
        # root is where the SN correlation puts it, i.e. the gap is the C_d difference
        # (the published Schiller-Naumann root, transcribed here, not taken from pcdd)
        lo, hi = 0.0, 10.0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            beta_sn = math.pi * D * MU / 8.0 * cdre_wenyu(RHO_G * mid * D / MU)
            lo, hi = (mid, hi) if beta_sn * mid < weight else (lo, mid)
        root_sn = 0.5 * (lo + hi)
        gap = (root_project - root_stock) / root_stock
        print(f"   published Schiller-Naumann root {root_sn:.10g}: pcdd's differs by "
              f"{root_project / root_sn - 1:.1e}; Putnam's (sphereDrag's) is {root_stock / root_sn - 1:+.3%} off it")
        if abs(root_project / root_sn - 1.0) > 1e-9:
            fail(f"settling: pcdd SchillerNaumann root {root_project} is not the published "
                 f"correlation's {root_sn}")
        results["settling"][model]["gap"] = gap
        results["settling"][model]["root_sn"] = root_sn
    elif abs(e_project) > TOL_SETTLING:
        fail(f"settling {model}: slip {slip} vs pcdd {law}'s root {root_project}: {e_project:.2e}")

# --- (b) fixed beds in a gas flow
D, RHO_P, RHO_G, MU, DT = 100e-6, 2500.0, 1.2, 1.2 * 1.5e-05, 1e-5
MASS = RHO_P * math.pi * D ** 3 / 6.0
for model, (_, law) in MODELS.items():
    case, wall = run_case("bed", model, model)
    ts = times(case)
    samples = []   # (parcel, step, eps, slip, Re, beta measured)
    prev = None
    for t, name in ts:
        lag = os.path.join(case, name, "lagrangian", "kinematicCloud")
        cur = dict(U=cloud_field(os.path.join(lag, "U")),
                   pos=positions(os.path.join(lag, "positions")),
                   Uc=read_field(os.path.join(case, name, "U.air")),
                   alpha=read_field(os.path.join(case, name, "alpha.air")), t=t)
        if prev is not None:   # step prev -> cur used the fields written at prev
            for i, (up0, up1) in enumerate(zip(prev["U"], cur["U"])):
                cell = prev["pos"][i][1]
                if cur["pos"][i][1] != cell:
                    fail(f"bed {model}: parcel {i} left cell {cell} at t = {t}")
                uc = field_at(prev["Uc"], cell)
                eps = field_at(prev["alpha"], cell)
                du = up1[0] - up0[0]
                beta = MASS * du / (DT * (uc[0] - up0[0] - du))
                slip = norm([a - b for a, b in zip(uc, up0)])
                samples.append((i, cur["t"], eps, slip, RHO_G * slip * D / MU, beta))
        prev = cur
    pb = project_beta([(law, s[2], s[3], D, RHO_G, MU) for s in samples])
    worst_stock = worst_project = 0.0
    by_eps = {}
    for s, bp in zip(samples, pb):
        i, t, eps, slip, re_p, beta = s
        own = sp_stock(model, eps, re_p, D, MU)
        e_own = beta / own - 1.0
        k = 0 if model == "sphereDrag" else 1
        e_proj = beta * eps ** k / (bp * expected_ratio(model, re_p)) - 1.0
        worst_stock = max(worst_stock, abs(e_own))
        worst_project = max(worst_project, abs(e_proj))
        row = by_eps.setdefault(round(eps, 6), dict(n=0, re=[], ratio=[]))
        row["n"] += 1
        row["re"].append(re_p)
        row["ratio"].append(beta / bp)
        if abs(e_own) > TOL_BED:
            fail(f"bed {model}: parcel {i} t={t:g} eps={eps:.6g} Re={re_p:.4g}: beta {beta:.10g}"
                 f" vs the stock formula {own:.10g} ({e_own:.2e})")
        if abs(e_proj) > TOL_BED:
            fail(f"bed {model}: parcel {i} t={t:g} eps={eps:.6g} Re={re_p:.4g}: beta {beta:.10g}"
                 f" vs pcdd {law} {bp:.10g} through the expected relation ({e_proj:.2e})")
    print(f"bed {model:15s} {len(samples)} parcel-steps ({wall:.1f} s): worst vs stock formula "
          f"{worst_stock:.1e}, vs pcdd {law} (x eps^{0 if model == 'sphereDrag' else 1}"
          f"{' x Putnam/SN' if model == 'sphereDrag' else ''}) {worst_project:.1e}")
    summary = {}
    for eps, row in sorted(by_eps.items()):
        summary[str(eps)] = dict(n=row["n"], re_min=min(row["re"]), re_max=max(row["re"]),
                                 ratio_min=min(row["ratio"]), ratio_max=max(row["ratio"]))
        print(f"   alpha.air {eps:.6g}: {row['n']:3d} samples, Re {min(row['re']):.3f}.."
              f"{max(row['re']):.3f}, beta_DPMFoam/beta_pcdd {min(row['ratio']):.6f}.."
              f"{max(row['ratio']):.6f}" + ("" if model == "sphereDrag" else f" (1/eps = {1 / eps:.6f})"))
    results["bed"][model] = dict(law=law, samples=len(samples), worst_stock=worst_stock,
                                 worst_project=worst_project, by_eps=summary, wall=wall)
    if len(samples) < 8 * 19 or not any(e < 0.8 for e in by_eps) or not any(e >= 0.8 for e in by_eps):
        fail(f"bed {model}: {len(samples)} samples over porosities {sorted(by_eps)}: expected 152 "
             f"on both sides of 0.8")

with open(os.path.join(WORK, "dpmfoam_results.json"), "w") as f:
    json.dump(results, f, indent=1)
print("FAILED" if failures else "all DPMFoam comparisons within their limits")
sys.exit(1 if failures else 0)
