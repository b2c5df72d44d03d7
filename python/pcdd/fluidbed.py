"""What the two fluidised-bed tutorials share (tutorials/fluidizedBed: the quasi-2D slab one
particle thick, tutorials/fluidizedBed3D: the 3D column): the random initial bed of make_bed.py
and, for analyse.py, the bed's constants, the probe and thermo readers, the averages of one run
over the second half of its time, Ergun's fixed-bed pressure drop, Wen-Yu's U_mf from pcdd::core,
the fixed-bed line and the sweep's plot. Each tutorial's analyse.py keeps its own momentum
balance and checks (the slab's model-A balance of its porosity fields; the column's balance with
the distributor force and its bed expansion): their READMEs say why they differ."""
import argparse
import math
import os
import random
import subprocess
import sys

from .liggghts import thermo_rows


class Bed:
    """A bed of n equal spheres in a column width x depth (the gas' cross-section; the slab's
    depth is one diameter) x height, y vertical: the probe row at y_probe below the distributor
    at y_dist."""

    def __init__(self, n, width, depth, height, y_probe, y_dist, d=54e-6, rho_p=930.0,
                 rho_g=1.28, mu=1.7e-5, g=9.81):
        self.n, self.width, self.depth, self.height = n, width, depth, height
        self.y_probe, self.y_dist = y_probe, y_dist
        self.d, self.rho_p, self.rho_g, self.mu, self.g = d, rho_p, rho_g, mu, g
        self.area = width * depth
        self.v_p = math.pi * d ** 3 / 6
        # The buoyant bed weight per area W/A = N m_p g (1 - rho_g/rho_p) / A.
        self.weight_per_area = n * rho_p * self.v_p * g * (1 - rho_g / rho_p) / self.area


# ---- make_bed.py -------------------------------------------------------------------------

def random_bed(n, d, w, y0, hf, seed, dim, attempts):
    """n non-overlapping spheres at random (random sequential addition, fixed seed), centres in
    [r, w - r] x [y0 + r, y0 + hf - r] (x [r, w - r] in 3D); dim 2 or 3 coordinates each, at
    most `attempts` tries. A cell list of cells d wide finds the neighbours."""
    r = d / 2
    rng = random.Random(seed)
    bounds = [(r, w - r), (y0 + r, y0 + hf - r), (r, w - r)][:dim]
    near = [(a, b, c)[:dim] for a in (-1, 0, 1) for b in (-1, 0, 1)
            for c in ((-1, 0, 1) if dim == 3 else (0,))]
    grid, atoms = {}, []
    for _ in range(attempts):
        if len(atoms) == n:
            break
        p = tuple(rng.uniform(lo, hi) for lo, hi in bounds)
        key = tuple(int(v / d) for v in p)
        if all(sum((u - v) ** 2 for u, v in zip(p, q)) >= d * d
               for o in near for q in grid.get(tuple(k + dk for k, dk in zip(key, o)), [])):
            grid.setdefault(key, []).append(p)
            atoms.append(p)
    return atoms


def make_bed_main(doc, dim, attempts_per_sphere, writer):
    """make_bed.py OUT N D RHO W H Y0 H_FILL SEED: writes the LIGGGHTS data file (atom style
    sphere: id type diameter density x y z) of random_bed; the z range is the slab's [-r, r]
    with the centres at z = 0 in 2D, the column's [0, W] in 3D. `writer` names the script in
    the file's first line."""
    ap = argparse.ArgumentParser(description=doc.split("usage:")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="the data file to write")
    ap.add_argument("n", type=int, help="number of spheres")
    for name, what in (("d", "sphere diameter [m]"), ("rho", "particle density [kg/m3]"),
                       ("w", "column width [m]"), ("h", "column height [m]"),
                       ("y0", "bottom of the fill [m]"), ("h_fill", "height of the fill [m]")):
        ap.add_argument(name, type=float, help=what)
    ap.add_argument("seed", type=int, help="random seed")
    a = ap.parse_args()
    n, d, rho, w, h, hf = a.n, a.d, a.rho, a.w, a.h, a.h_fill
    atoms = random_bed(n, d, w, a.y0, hf, a.seed, dim, attempts_per_sphere * n)
    if len(atoms) < n:
        sys.exit(f"make_bed.py: only {len(atoms)} of N = {n} spheres fit in H_FILL = {hf} m")
    r = d / 2
    with open(a.out, "w") as f:
        f.write(f"LIGGGHTS data file written by {writer}\n\n")
        f.write(f"{n} atoms\n2 atom types\n\n0 {w:.17g} xlo xhi\n0 {h:.17g} ylo yhi\n")
        if dim == 2:
            f.write(f"{-r:.17g} {r:.17g} zlo zhi\n\nAtoms\n\n")
        else:
            f.write(f"0 {w:.17g} zlo zhi\n\nAtoms\n\n")
        for k, p in enumerate(atoms, start=1):
            z = f"{p[2]:.17g}" if dim == 3 else "0"
            f.write(f"{k} 1 {d:.17g} {rho:.17g} {p[0]:.17g} {p[1]:.17g} {z}\n")


# ---- analyse.py --------------------------------------------------------------------------

def parse_args(doc):
    """analyse.py [--short] --wen-yu EXE RUN_DIR..."""
    ap = argparse.ArgumentParser(description=doc.split("\n", 1)[0],
                                 epilog=doc.split("\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--short", action="store_true", help="one run and its check (the ctest)")
    ap.add_argument("--wen-yu", required=True, metavar="EXE",
                    help="pcdd_fluidized_bed_wen_yu (pcdd::core's Wen-Yu U_mf)")
    ap.add_argument("runs", nargs="+", metavar="RUN_DIR", help="the run folders of Allrun")
    a = ap.parse_args()
    if a.short and len(a.runs) != 1:
        ap.error("--short takes one RUN_DIR")
    return a


def wen_yu_umf(exe, bed):
    """Wen-Yu's minimum fluidisation velocity [m/s] of pcdd::core (via EXE)."""
    return float(subprocess.run([exe, str(bed.d), str(bed.rho_p), str(bed.rho_g), str(bed.mu)],
                                check=True, capture_output=True, text=True, timeout=30).stdout)


def print_weight(bed, area_text, wen_yu):
    """The first two lines of the output: W/A (area_text: how the tutorial writes A) and U_mf."""
    print(f"bed weight / area (buoyant, A = {area_text}): "
          f"{bed.weight_per_area:.4f} Pa (without buoyancy "
          f"{bed.weight_per_area/(1-bed.rho_g/bed.rho_p):.4f} Pa)")
    print(f"Wen-Yu U_mf (pcdd::wen_yu_minimum_fluidisation_velocity): {wen_yu*1e3:.4f} mm/s")


def read_probes(run):
    """(time, mean kinematic p over the probes) of RUN/postProcessing/pBelowBed/0/p."""
    rows = []
    with open(os.path.join(run, "postProcessing/pBelowBed/0/p")) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                v = [float(x) for x in line.split()]
                rows.append((v[0], sum(v[1:]) / len(v[1:])))
    return rows


def read_thermo(run):
    """Thermo rows of RUN/log.liggghts as dicts (columns of in.bed's thermo_style)."""
    return thermo_rows(os.path.join(run, "log.liggghts"))


def window(bed, run):
    """The run's averages over its second half (t >= t0 = t_end / 2): the bed pressure drop
        dp_bed = rho_g (p_probe - p_outlet) - rho_g g (H - y_probe)
    (p kinematic with its hydrostatic part; the probes in the particle-free row below the bed,
    the outlet at p = 0), its mean and standard deviation; the bed top (mean highest centre +
    d/2), the mean v_y, the lowest particle's gap to the distributor (< 0: some touch it) and
    the bed porosity from its height, 1 - N V_p / (A (y_top - y_dist)). `th` holds the thermo
    rows of the window."""
    probes = read_probes(run)
    t_end = probes[-1][0]
    t0 = 0.5 * t_end
    dps = [bed.rho_g * p - bed.rho_g * bed.g * (bed.height - bed.y_probe)
           for t, p in probes if t >= t0]
    mean = sum(dps) / len(dps)
    std = math.sqrt(sum((x - mean) ** 2 for x in dps) / len(dps))
    th = [r for r in read_thermo(run) if r["Time"] >= t0]
    y_top = sum(r["ymax"] for r in th) / len(th) + bed.d / 2
    vy = sum(r["vymean"] for r in th) / len(th)
    gap = min(r["ymin"] for r in th) - bed.d / 2 - bed.y_dist
    eps_bed = 1 - bed.n * bed.v_p / (bed.area * (y_top - bed.y_dist))
    return dict(mean=mean, std=std, t0=t0, t_end=t_end, th=th, y_top=y_top, vy=vy, gap=gap,
                eps_bed=eps_bed)


def run_velocity(run):
    """The inlet velocity [m/s] of RUN/0/U (Allrun's substitution of U_IN)."""
    with open(os.path.join(run, "0/U")) as f:
        for line in f:
            if line.strip().startswith("inlet"):
                return float(line.split("(")[1].split()[1])
    raise SystemExit(f"analyse.py: no inlet velocity in {run}/0/U")


def ergun_dp(bed, u, eps, height):
    """Ergun's pressure drop [Pa] of a fixed bed of porosity eps and height `height`."""
    return height * (150 * bed.mu * u * (1 - eps) ** 2 / (eps ** 3 * bed.d ** 2)
                     + 1.75 * bed.rho_g * u * u * (1 - eps) / (eps ** 3 * bed.d))


def fixed_bed_line(res, wen_yu):
    """The fixed-bed line dp = k U through 0, fitted to the runs below Wen-Yu's U_mf: (those
    runs, k); (runs, None) if there is none."""
    below = [r for r in res if r["u"] < wen_yu]
    if not below:
        return below, None
    return below, sum(r["u"] * r["mean"] for r in below) / sum(r["u"] ** 2 for r in below)


def print_umf(k, plateau, wen_yu):
    """The measured U_mf where the fixed-bed line meets the fluidised plateau; returns it."""
    umf = plateau / k
    print(f"fixed-bed line dp = {k:.1f} Pa/(m/s) U (fit through 0 of U < U_mf(Wen-Yu)), plateau "
          f"{plateau:.4f} Pa: measured U_mf = {umf*1e3:.4f} mm/s, Wen-Yu {wen_yu*1e3:.4f} mm/s "
          f"(ratio {umf/wen_yu:.3f})")
    return umf


def plot_sweep(bed, res, wen_yu, label, marks=None):
    """sweep.png: dp_bed against U (log), W/A, Wen-Yu's U_mf, the tutorial's own marks
    (marks(plt, us), drawn before Ergun's fixed-bed values)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        us = [r["u"] * 1e3 for r in res]
        plt.errorbar(us, [r["mean"] for r in res], yerr=[r["std"] for r in res], fmt="o",
                     label=label)
        plt.axhline(bed.weight_per_area, color="k", lw=0.8, label="buoyant weight / area")
        plt.axvline(wen_yu * 1e3, color="g", ls="--", lw=0.8, label="Wen-Yu $U_{mf}$")
        if marks:
            marks(plt, us)
        plt.plot(us, [r["ergun"] for r in res], "+", label="Ergun at eps(bed height)")
        plt.ylim(0, 1.5 * bed.weight_per_area)
        plt.xscale("log")
        plt.xlabel("inlet velocity U [mm/s]")
        plt.ylabel("bed pressure drop [Pa]")
        plt.legend(fontsize=8)
        plt.savefig("sweep.png", dpi=120)
    except ImportError:
        print("analyse.py: no matplotlib, sweep.png not written")
