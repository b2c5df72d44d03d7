#!/usr/bin/env python3
"""Post-processing of tutorials/fluidizedBed3D (README.md has the conventions).
usage: analyse.py [--short] --wen-yu EXE RUN_DIR...
For every run: the time-averaged bed pressure drop over the second half of the run
    dp_bed = rho_g (p_probe - p_outlet) - rho_g g (H - y_probe)
(p kinematic with its hydrostatic part; nine probes in the particle-free row below the bed, the
outlet at p = 0) against the buoyant bed weight per area
    W/A = N m_p g (1 - rho_g/rho_p) / (width x depth),
and with the column's momentum balance, which also counts the distributor's mean contact force
F_dist on the particles (fix wall/gran store_force, averaged over every DEM step) and the
particles' mean momentum change over the window:
    dp_bed = W/A - F_dist/A + N m_p dv_y/dt / A.
Also the bed's expansion over the window, reported and not checked (bed_expansion: its mean
porosity from the particles' mean height, and from the height below which 95 % of them lie).
--short: one run; exit 1 unless |dp_bed / (W/A) - 1| <= 2 % and |dp_bed / balance - 1| <= 2 %.
Both modes write check.json (in the current folder) whether or not the checks pass: for the
study runner (tools/study, study/bed3d.toml). --short: one object with dp_bed, dp_std,
weight_per_area (W/A), weight_error = |dp_bed - W/A| / (W/A), balance, momentum_residual =
|dp_bed / balance - 1| (and _signed), the distributor's share and the momentum change [Pa], the
gas and DEM steps of the run, cost_wall / cost_cpu (the coupled part, from RUN/log.run_time) and
failures (the checks failed, empty if none); the sweep: {"weight_per_area", "runs": [one such
object per run], "failures"}.
Sweep: writes sweep.dat (+ sweep.png); the fixed-bed line through 0 of the runs below Wen-Yu's
U_mf, the measured U_mf where it meets the fluidised plateau, Wen-Yu's U_mf (pcdd::core via EXE);
exit 1 unless every run above 1.5 x the measured U_mf meets the momentum balance within 2 %, and
those whose bed is steady and off the distributor in the window (|F_dist/A| + |momentum change|
<= 1 % of W/A) also meet dp_bed = W/A within 2 %; the others are reported as not steady."""
import json
import math
import os
import re
import sys

sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"),
                os.path.join(os.environ.get("PCDD_REPO", "."), "python")]  # in the tree, or a copy's
from pcdd import fluidbed  # noqa: E402
from pcdd.liggghts import dump_frames  # noqa: E402

# The column 0.5 mm x 3 mm x 0.5 mm (y vertical).
BED = fluidbed.Bed(n=1500, width=5e-4, depth=5e-4, height=3e-3, y_probe=2.5e-4, y_dist=5e-4)
N, D, RHO_P, RHO_G, MU, G = BED.n, BED.d, BED.rho_p, BED.rho_g, BED.mu, BED.g
Y_DIST, AREA, V_P, WEIGHT_PER_AREA = BED.y_dist, BED.area, BED.v_p, BED.weight_per_area
TOL = 0.02
read_thermo = fluidbed.read_thermo


def read_dump(run):
    """Frames of RUN/dump.y (Allrun's dump of the particle heights, every 1e-3 s) as
    (step, [y of every particle]); [] if the run has no dump."""
    path = os.path.join(run, "dump.y")
    if not os.path.exists(path):
        return []
    return [(f.step, f.column("y")) for f in dump_frames(path)]


def bed_expansion(th, frames, dem_dt, t0):
    """The bed's height above the distributor and its mean porosity eps = 1 - N V_p / (A H),
    averaged over the window t >= t0, two ways:
    * centroid (the one compared with Richardson-Zaki): H = 2 (ybar - y_dist), ybar the mean
      particle height of every thermo row (2e-4 s): the first moment of the solids-volume
      profile, exact for a uniformly expanded bed (solids spread evenly over [y_dist, y_dist +
      H]), using every particle (no outlier sets it), and free of the dump's sampling;
    * 95 % height (from dump.y, every 1e-3 s): H95 = the height above the distributor below
      which 95 % of the particle centres lie, + d/2. For a uniform bed H95 = 0.95 H + 0.05 d,
      so H95 / 0.95 close to the centroid's H says the profile is uniform; a freeboard of
      scattered particles or a dense bottom (bubbling, slugs) moves them apart.
    The lid at y = 3 mm limits a uniform bed to H = 2.5 mm, eps = 1 - N V_p / (A 2.5 mm) = 0.802
    (a bed pressed against the lid would have its centroid, not its surface, near it)."""
    hc = [2 * (r["ymean"] - Y_DIST) for r in th]
    hbar = sum(hc) / len(hc)
    eps_rows = [1 - N * V_P / (AREA * h) for h in hc]
    eps_c = 1 - N * V_P / (AREA * hbar)
    # The window's drift: the centroid eps over its second half minus over its first half.
    half = len(eps_rows) // 2
    drift = (sum(eps_rows[half:]) / max(1, len(eps_rows) - half)
             - sum(eps_rows[:half]) / max(1, half)) if half else 0.0
    out = {"bed_height_centroid": hbar, "eps_mean": eps_c,
           "eps_mean_std": math.sqrt(sum((e - sum(eps_rows) / len(eps_rows)) ** 2 for e in eps_rows)
                                     / len(eps_rows)),
           "eps_mean_drift": drift}
    win = [ys for step, ys in frames if step * dem_dt >= t0 - 1e-12]
    if win:
        h95 = [sorted(ys)[int(math.ceil(0.95 * len(ys))) - 1] - Y_DIST + D / 2 for ys in win]
        out["bed_height_95"] = sum(h95) / len(h95)
        out["eps_95"] = 1 - N * V_P / (AREA * out["bed_height_95"] / 0.95)
        out["dump_frames"] = len(win)
    return out


def analyse_run(run):
    res = fluidbed.window(BED, run)
    th = res.pop("th")
    # Mean momentum change of the particles over the window, per area [Pa].
    inertia = N * RHO_P * V_P * (th[-1]["vymean"] - th[0]["vymean"]) / (
        (th[-1]["Time"] - th[0]["Time"]) * AREA)
    # Thermo rows after t0 each hold the distributor force averaged over the 400 steps before.
    dist = sum(r["fdavg"] for r in th[1:]) / max(1, len(th) - 1) / AREA
    balance = WEIGHT_PER_AREA - dist + inertia
    last = read_thermo(run)[-1]
    dem_dt = last["Time"] / last["Step"] if last["Step"] > 0 else 0.0
    res.update(inertia=inertia, dist=dist, balance=balance,
               expansion=bed_expansion(th, read_dump(run), dem_dt, res["t0"]))
    return res


def run_steps(run):
    """The run's gas step (controlDict deltaT), DEM step (thermo's Time / Step) and the contact
    time fix coupling/pcdd reports (None if absent)."""
    with open(os.path.join(run, "system/controlDict")) as f:
        m = re.search(r"^deltaT\s+([^;\s]+)\s*;", f.read(), re.M)
    dt_cfd = float(m.group(1)) if m else None
    last = read_thermo(run)[-1]
    dem_dt = last["Time"] / last["Step"] if last["Step"] > 0 else None
    with open(os.path.join(run, "log.liggghts")) as f:
        m = re.search(r"check contact time: t_c = (\S+) s", f.read())
    t_c = float(m.group(1)) if m else None
    return dt_cfd, dem_dt, t_c


def run_cost(run):
    """Wall and CPU time [s] of the coupled part (Allrun's RUN/log.run_time), or None."""
    try:
        with open(os.path.join(run, "log.run_time")) as f:
            wall, cpu = map(float, f.read().split())
        return wall, cpu
    except (OSError, ValueError):
        return None


def observables(run, r):
    """The numbers of one run for check.json."""
    dt_cfd, dem_dt, t_c = run_steps(run)
    out = {"run": run, "u_in": r["u"], "dp_bed": r["mean"], "dp_std": r["std"],
           "weight_per_area": WEIGHT_PER_AREA,
           "weight_error": abs(r["mean"] - WEIGHT_PER_AREA) / WEIGHT_PER_AREA,
           "weight_error_signed": r["mean"] / WEIGHT_PER_AREA - 1,
           "balance": r["balance"], "momentum_residual": abs(r["mean"] / r["balance"] - 1),
           "momentum_residual_signed": r["mean"] / r["balance"] - 1,
           "distributor": r["dist"], "momentum_change": r["inertia"], "bed_top": r["y_top"],
           "eps_height": r["eps_bed"], "vy_mean": r["vy"], "window": [r["t0"], r["t_end"]],
           "dt_cfd": dt_cfd, "dem_dt": dem_dt, "contact_time": t_c,
           "steps_per_contact": t_c / dem_dt if t_c and dem_dt else None}
    out.update(r["expansion"])
    cost = run_cost(run)
    if cost:
        out["cost_wall"], out["cost_cpu"] = cost
    return out


def write_json(obj):
    with open("check.json", "w") as f:
        json.dump(obj, f, indent=1)


def ergun_dp(u, eps, height):
    return height * (150 * MU * u * (1 - eps) ** 2 / (eps ** 3 * D ** 2)
                     + 1.75 * RHO_G * u * u * (1 - eps) / (eps ** 3 * D))


def report(run, r):
    dev = r["mean"] / WEIGHT_PER_AREA - 1
    print(f"{run}: U = {r['u']*1e3:.3f} mm/s, dp_bed = {r['mean']:.4f} +- {r['std']:.4f} Pa "
          f"(t {r['t0']:.3f}..{r['t_end']:.3f} s) = {r['mean']/WEIGHT_PER_AREA:.4f} W/A "
          f"({dev*100:+.2f} %); distributor carries {r['dist']:.4f} Pa, particles' momentum "
          f"change {r['inertia']:+.4f} Pa: balance {r['balance']:.4f} Pa "
          f"(dp_bed / balance - 1 = {(r['mean']/r['balance']-1)*100:+.2f} %); bed top "
          f"{r['y_top']*1e3:.3f} mm, eps(height) {r['eps_bed']:.3f}, mean v_y {r['vy']*1e3:.3f} "
          f"mm/s, lowest gap to the distributor {r['gap']*1e6:.2f} um; Ergun at eps(height) "
          f"{r['ergun']:.3f} Pa")
    x = r["expansion"]
    print(f"  bed expansion: centroid height {x['bed_height_centroid']*1e3:.3f} mm, mean porosity "
          f"{x['eps_mean']:.4f} (std over the window {x['eps_mean_std']:.4f}, drift "
          f"{x['eps_mean_drift']:+.4f})" + (f"; 95 % height {x['bed_height_95']*1e3:.3f} mm, "
                                            f"porosity {x['eps_95']:.4f}" if "eps_95" in x else ""))
    return dev


def main():
    args = fluidbed.parse_args(__doc__)
    wen_yu = fluidbed.wen_yu_umf(args.wen_yu, BED)
    fluidbed.print_weight(BED, f"{BED.width*1e3} mm x {BED.depth*1e3} mm", wen_yu)
    res = []
    for run in args.runs:
        r = analyse_run(run)
        r["run"] = run
        r["u"] = fluidbed.run_velocity(run)
        r["ergun"] = fluidbed.ergun_dp(BED, r["u"], r["eps_bed"], r["y_top"] - Y_DIST)
        r["dev"] = report(run, r)
        res.append(r)
    if args.short:
        r = res[0]
        dev_balance = r["mean"] / r["balance"] - 1
        ok_w = abs(r["dev"]) <= TOL
        ok_b = abs(dev_balance) <= TOL
        print(f"check: dp_bed / (W/A) - 1 = {r['dev']*100:+.2f} % (tolerance {TOL*100:.0f} %): "
              f"{'PASS' if ok_w else 'FAIL'}")
        print(f"check: dp_bed / (momentum balance) - 1 = {dev_balance*100:+.2f} % (tolerance "
              f"{TOL*100:.0f} %): {'PASS' if ok_b else 'FAIL'}")
        out = observables(args.runs[0], r)
        out["failures"] = (([] if ok_w else [f"dp_bed / (W/A) - 1 = {r['dev']*100:+.2f} % beyond "
                                                f"{TOL*100:.0f} %"])
                           + ([] if ok_b else [f"dp_bed / (momentum balance) - 1 = "
                                               f"{dev_balance*100:+.2f} % beyond {TOL*100:.0f} %"]))
        write_json(out)
        return 0 if ok_w and ok_b else 1
    res.sort(key=lambda r: r["u"])
    with open("sweep.dat", "w") as f:
        f.write("# U[m/s] dp_bed[Pa] std[Pa] dp/(W/A) distributor[Pa] momentum_change[Pa] "
                "balance[Pa] bed_top[m] eps_height ergun_fixed[Pa] eps_mean(centroid) "
                "eps_95\n")
        for r in res:
            f.write(f"{r['u']:.6g} {r['mean']:.6g} {r['std']:.4g} {r['mean']/WEIGHT_PER_AREA:.5f} "
                    f"{r['dist']:.4g} {r['inertia']:.4g} {r['balance']:.6g} {r['y_top']:.6g} "
                    f"{r['eps_bed']:.4f} {r['ergun']:.6g} {r['expansion']['eps_mean']:.4f} "
                    f"{r['expansion'].get('eps_95', float('nan')):.4f}\n")
    summary = {"weight_per_area": WEIGHT_PER_AREA, "wen_yu_umf": wen_yu,
               "runs": [observables(r["run"], r) for r in res], "failures": []}
    write_json(summary)
    below, k = fluidbed.fixed_bed_line(res, wen_yu)
    if k is None:
        print("analyse.py: no run below Wen-Yu's U_mf: no fixed-bed line")
        summary["failures"].append("no run below Wen-Yu's U_mf: no fixed-bed line")
        write_json(summary)
        return 1
    umf_line = WEIGHT_PER_AREA / k
    above = [r for r in res if r["u"] > 1.5 * umf_line]
    if not above:
        print("analyse.py: no run above 1.5 U_mf")
        summary["failures"].append("no run above 1.5 U_mf")
        write_json(summary)
        return 1
    failed = False
    for r in above:
        dev_balance = r["mean"] / r["balance"] - 1
        steady = abs(r["dist"]) + abs(r["inertia"]) <= 0.01 * WEIGHT_PER_AREA
        ok = abs(dev_balance) <= TOL and (abs(r["dev"]) <= TOL or not steady)
        failed |= not ok
        if not ok:
            summary["failures"].append(f"U = {r['u']*1e3:.3f} mm/s: dp_bed / balance - 1 = "
                                       f"{dev_balance*100:+.2f} %, dp_bed / (W/A) - 1 = "
                                       f"{r['dev']*100:+.2f} %")
        print(f"check U = {r['u']*1e3:.3f} mm/s: dp_bed / (momentum balance) - 1 = "
              f"{dev_balance*100:+.2f} %, dp_bed / (W/A) - 1 = {r['dev']*100:+.2f} % "
              f"({'steady bed off the distributor: must be' if steady else 'NOT steady or partly on the distributor: not required to be'}"
              f" within {TOL*100:.0f} %): {'PASS' if ok else 'FAIL'}")
    plateau = sum(r["mean"] for r in above) / len(above)
    summary["umf_measured"] = plateau / k
    write_json(summary)
    umf = fluidbed.print_umf(k, plateau, wen_yu)
    fluidbed.plot_sweep(BED, res, wen_yu, "pcddFoam + pcdd-liggghts (3D)", lambda plt, us: plt.axvline(
        umf * 1e3, color="r", ls=":", lw=0.8, label="measured $U_{mf}$"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
