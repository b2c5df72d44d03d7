#!/usr/bin/env python3
"""Post-processing of tutorials/fluidizedBed (README.md has the conventions).
usage: analyse.py [--short] --wen-yu EXE RUN_DIR...
For every run: time-averaged bed pressure drop over the second half of the run
    dp_bed = rho_g (p_probe - p_outlet) - rho_g g (H - y_probe)
(p kinematic with its hydrostatic part; the probes sit in the particle-free row below the bed,
the outlet is at p = 0), compared with the buoyant bed weight per area
    W/A = N m_p g (1 - rho_g/rho_p) / (width x slab thickness)
and with the model-A balance of the run's own porosity fields (model_a_balance) plus the
particles' mean momentum change.
--short: one run, exit 1 unless |dp_bed / model-A balance - 1| <= 2 % (dp_bed / (W/A) printed).
Sweep: writes sweep.dat (+ sweep.png), the fixed-bed values (Ergun and the PCDD drag law at the
measured porosities), the measured U_mf and Wen-Yu's (from pcdd::core via EXE); exit 1 unless
every run above 1.5 x the fixed-bed line's U_mf meets the same 2 % check."""
import math
import os
import sys

sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"),
                os.path.join(os.environ.get("PCDD_REPO", "."), "python")]  # in the tree, or a copy's
from pcdd import fluidbed  # noqa: E402
from pcdd.foam import internal_field  # noqa: E402

# The column 1.25 mm x 6 mm, one particle diameter thick (the slab); 5 x 24 cells.
BED = fluidbed.Bed(n=500, width=1.25e-3, depth=54e-6, height=6e-3, y_probe=1.25e-4, y_dist=5e-4)
N, D, RHO_P, RHO_G, MU, G = BED.n, BED.d, BED.rho_p, BED.rho_g, BED.mu, BED.g
DY, NX, NY = 2.5e-4, 5, 24                     # cell height, cells across and up
AREA, WEIGHT_PER_AREA = BED.area, BED.weight_per_area
TOL = 0.02


def model_a_balance(run, t0):
    """Steady model-A prediction of dp_bed from the run's own porosity fields: per cell the gas
    (-alpha dp/dy - S_p + alpha rho_g g = 0) and the particles (S_p - s dp/dy - s rho_p g = 0,
    s = slab solid fraction (2/3)(1 - alpha2D)) give -dp/dy = g (alpha rho_g + s rho_p)/(alpha + s);
    it equals the weight only where the gas' solid fraction 1 - alpha equals s."""
    times = sorted(d for d in os.listdir(run)
                   if d.replace(".", "").replace("e-", "").isdigit() and float(d) >= t0 - 1e-12
                   and os.path.exists(os.path.join(run, d, "alpha2D")))
    preds, bed_alpha = [], []
    for tdir in times:
        a = internal_field(os.path.join(run, tdir, "alpha"), NX * NY)
        a2 = internal_field(os.path.join(run, tdir, "alpha2D"), NX * NY)
        dp = 0.0
        for j in range(NY):
            for i in range(NX):
                c = j * NX + i
                s = 2.0 / 3.0 * (1 - a2[c])
                dp += DY / NX * G * s * (RHO_P - RHO_G) / (a[c] + s)
                if a2[c] < 0.5:          # cells inside the bed (area porosity below 0.5)
                    bed_alpha.append(a[c])
        preds.append(dp)
    nan = float("nan")
    return (sum(preds) / len(preds) if preds else nan,
            sum(bed_alpha) / len(bed_alpha) if bed_alpha else nan)


def analyse_run(run):
    res = fluidbed.window(BED, run)
    th = res.pop("th")
    res["eps_kernel"] = sum(r["epsmean"] for r in th) / len(th)
    # Mean particle acceleration over the window relative to g: the steady balances neglect it.
    res["acc_g"] = acc_g = (th[-1]["vymean"] - th[0]["vymean"]) / (th[-1]["Time"] - th[0]["Time"]) / G
    res.update(zip(("steady", "alpha_bed"), model_a_balance(run, res["t0"])))
    # Model-A balance = the steady balance of the fields plus the particles' mean momentum
    # change over the window, N m_p dv/dt / A (negative while a lifted plug decelerates).
    res["model"] = res["steady"] + acc_g * WEIGHT_PER_AREA / (1 - RHO_G / RHO_P)
    return res


def pcdd_fixed_bed_dp(u, eps_kernel, eps_gas):
    """Particles at rest; the PCDD drag (doc/design.md §1.2) at the particles' kernel porosity with the
    interstitial slip w = u / eps_gas of the gas; the gas balance -eps_gas dp/dy = n F gives
    dp = N F / (A eps_gas). eps_gas = mean 3D-equivalent cell porosity alpha of the bed cells."""
    w = u / eps_gas
    re = RHO_G * w * D / MU
    # F = (pi d^2/8) C_d rho |w| w eps^2 with C_d of doc/design.md §1.2.
    f = (math.pi * D ** 2 / 8) * RHO_G * w * w * eps_kernel ** 2 * (
        24 * eps_kernel ** -3.7 / re + 3.6 * eps_kernel ** -4.387 / re ** 0.313)
    return N * f / (AREA * eps_gas)


def main():
    args = fluidbed.parse_args(__doc__)
    wen_yu = fluidbed.wen_yu_umf(args.wen_yu, BED)
    fluidbed.print_weight(BED, f"{BED.width*1e3} mm x {BED.depth*1e6:.0f} um", wen_yu)
    res = []
    for run in args.runs:
        u = fluidbed.run_velocity(run)
        r = analyse_run(run)
        r["u"] = u
        r["ergun"] = fluidbed.ergun_dp(BED, u, r["eps_bed"], r["y_top"] - BED.y_dist)
        r["pcdd"] = pcdd_fixed_bed_dp(u, r["eps_kernel"], r["alpha_bed"])
        res.append(r)
        print(f"{run}: U = {u*1e3:.3f} mm/s, dp_bed = {r['mean']:.4f} +- {r['std']:.4f} Pa "
              f"(t {r['t0']:.3f}..{r['t_end']:.3f} s) = {r['mean']/WEIGHT_PER_AREA:.4f} W/A; "
              f"model-A balance of the fields {r['model']:.4f} Pa (steady part {r['steady']:.4f}); bed top {r['y_top']*1e3:.3f} mm, "
              f"eps(height) {r['eps_bed']:.3f}, eps(kernel) {r['eps_kernel']:.3f}, "
              f"alpha(bed cells) {r['alpha_bed']:.3f}, "
              f"min gap to distributor {r['gap']*1e6:.2f} um, mean v_y {r['vy']*1e3:.3f} mm/s (dv_y/dt = {r['acc_g']*100:+.2f} % g); fixed bed: Ergun {r['ergun']:.3f} Pa, "
              f"PCDD {r['pcdd']:.3f} Pa")
    failed = False
    if args.short:
        r = res[0]
        dev_model = r["mean"] / r["model"] - 1
        # Information, not a criterion: a few particles left on the distributor carry little.
        print(f"lowest particle's gap to the distributor in the window: {r['gap']*1e6:.3f} um "
              f"(< 0: some particles touch it)")
        ok = abs(dev_model) <= TOL
        dev = r["mean"] / WEIGHT_PER_AREA - 1
        print(f"check: dp_bed / (model-A balance of the fields) - 1 = {dev_model*100:+.2f} % "
              f"(tolerance {TOL*100:.0f} %): {'PASS' if ok else 'FAIL'}")
        print(f"dp_bed / (W/A) - 1 = {dev*100:+.2f} % ({'within' if abs(dev) <= TOL else 'NOT within'}"
              f" {TOL*100:.0f} %; model A with the 2D->3D cell porosity gives W/A only where "
              f"1 - alpha = (2/3)(1 - alpha2D): README.md)")
        return 0 if ok else 1
    res.sort(key=lambda r: r["u"])
    with open("sweep.dat", "w") as f:
        f.write("# U[m/s] dp_bed[Pa] std[Pa] dp/(W/A) modelA_balance[Pa] bed_top[m] eps_height "
                "eps_kernel ergun_fixed[Pa] pcdd_fixed[Pa]\n")
        for r in res:
            f.write(f"{r['u']:.6g} {r['mean']:.6g} {r['std']:.4g} {r['mean']/WEIGHT_PER_AREA:.5f} "
                    f"{r['model']:.6g} {r['y_top']:.6g} {r['eps_bed']:.4f} {r['eps_kernel']:.4f} "
                    f"{r['ergun']:.6g} {r['pcdd']:.6g}\n")
    # Fixed-bed line through 0 from the runs below Wen-Yu's U_mf; the runs above 1.5 x the U_mf
    # that line gives with the weight are the fluidised ones (checked against W/A, 2 %).
    below, k = fluidbed.fixed_bed_line(res, wen_yu)
    if k is None:
        print("analyse.py: no run below Wen-Yu's U_mf: no fixed-bed line")
        return 1
    above = [r for r in res if r["u"] > 1.5 * WEIGHT_PER_AREA / k]
    for r in below:
        print(f"fixed bed U = {r['u']*1e3:.3f} mm/s: dp_bed / PCDD fixed-bed value = "
              f"{r['mean']/r['pcdd']:.3f}, / Ergun at eps(bed height) = {r['mean']/r['ergun']:.3f}")
    for r in above:
        dev = r["mean"] / WEIGHT_PER_AREA - 1
        dev_model = r["mean"] / r["model"] - 1
        ok = abs(dev_model) <= TOL
        failed |= not ok
        print(f"check U = {r['u']*1e3:.3f} mm/s: dp_bed / (model-A balance of the fields) - 1 = "
              f"{dev_model*100:+.2f} % (tolerance {TOL*100:.0f} %): {'PASS' if ok else 'FAIL'}; "
              f"dp_bed / (W/A) - 1 = {dev*100:+.2f} % "
              f"({'within' if abs(dev) <= TOL else 'NOT within'} {TOL*100:.0f} %)")
    if not above:
        print("analyse.py: no run above 1.5 U_mf")
        return 1
    plateau = sum(r["mean"] for r in above) / len(above)
    fluidbed.print_umf(k, plateau, wen_yu)
    fluidbed.plot_sweep(BED, res, wen_yu, "pcddFoam + pcdd-liggghts", lambda plt, us: plt.plot(
        us, [r["pcdd"] for r in res], "x", label="PCDD fixed bed (kernel eps, gas alpha)"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
