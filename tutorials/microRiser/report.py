#!/usr/bin/env python3
"""report.md of a microRiser run: the measured doc/design.md §2 outputs next to the correlations.

    report.py STATS_DIR OUTLET_FLUX_FILE PCDD_DEMO_LOG T_END WALL_SECONDS

Correlations: u_t (Schiller-Naumann), U_mf (Wen-Yu), the Bai-Kato saturation carrying
capacity G_s* at 1.7 m/s and the dimensionless groups of the case (Ar, Fr, u/u_t, density
ratio, width in d_p) are parsed from pcdd-demo's output (core's functions). The Zhang et
al. (1991) radial voidage, eps(phi) = eps_mean^(0.191 + phi^2.5 + 3 phi^11), is not printed by
pcdd-demo; it is evaluated here from that formula (as cited in core/include/pcdd/correlations.hpp)
with the measured cross-section mean at 15.125 mm.

The bottom solids fraction is measured here from axial_profile.dat (the time-averaged
cross-sectional porosity of every 0.25 mm cell row): the mean of 1 - eps over the rows whose
centres lie in the lowest 2, 5 and 10 mm. Bai & Kato's correlation of the dense-region solids
holdup is NOT evaluated: its published coefficients could not be found in any source this
project could read (see the section of report.md), and none are made up.
"""
import argparse
import os
import re
import sys

sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"),
                os.path.join(os.environ.get("PCDD_REPO", "."), "python")]  # in the tree, or a copy's
from pcdd.tables import read_table as table  # noqa: E402


def settings(path):
    """report/settings.dat (Allrun): the run's settings; the paper's if the file is missing."""
    out = {"dt_cfd": "2e-6", "dem_dt": "2.5e-7", "steps_per_gas_step": "8", "porosity_every": "8",
           "h": "135e-6", "porosity": "kernel", "drag": "PCDD", "feed_every": "8"}
    try:
        for line in open(path):
            k, v = line.split()
            out[k] = v
    except OSError:
        pass
    return out


# The error budget of the settings the study measured (doc/accuracy-and-cost.md), keyed by
# (dt_cfd, porosity every, h, porosity source, DEM step, drag law).
MEASURED = {
    (2e-6, 8, 135e-6, "kernel", 2.5e-7, "PCDD"):
        "These are the paper's settings (doc/design.md §2, `./Allrun --paper`), the reference of the "
        "error-against-run-time study (doc/accuracy-and-cost.md).",
    (2e-5, 80, 135e-6, "kernel", 2.5e-7, "PCDD"):
        "These are the tutorial's defaults, chosen from the error-against-run-time study "
        "(doc/accuracy-and-cost.md): against doc/design.md §2's settings (Δt_CFD 2e-6 s, ε_i every 8 "
        "steps), over a 4 ms window from a state at 10 ms, the kernel porosity differs by 0.06 % "
        "RMS (1.2 % max: particles re-fed since the last evaluation; the drag by 1.7–2.4× that), "
        "the outlet flux by 0.6 % (0.14 of the spread between two random fills), the axial "
        "porosity by 0.03 % (0.06), the inlet pressure by 3.5 % (1.2) and the mean particle "
        "velocity by 0.36 % (1.6); the run takes 2.5× less CPU time. `./Allrun --paper` runs "
        "doc/design.md §2's settings.",
}


def demo_value(text, pattern, name):
    m = re.search(pattern, text)
    if not m:
        sys.exit(f"report.py: pcdd-demo output has no '{name}' line")
    return float(m.group(1))


def zhang(mean, phi):
    return mean ** (0.191 + abs(phi) ** 2.5 + 3.0 * abs(phi) ** 11)


def bottom_solids(stats, heights_mm=(2.0, 5.0, 10.0)):
    """Time-averaged solids fraction 1 - eps of the lowest rows (axial_profile.dat: y of the
    row centre in mm, eps of the row, 3D-equivalent): {N: (mean of 1 - eps over the rows with
    centre < N mm, rows)}, the densest row (y, 1 - eps) and the number of frames averaged."""
    path = f"{stats}/axial_profile.dat"
    rows = table(path)
    m = re.search(r"\((\d+) frames\)", open(path).readline())
    frames = int(m.group(1)) if m else None
    out = {}
    for n in heights_mm:
        sel = [1.0 - e for y, e in rows if y < n]
        if sel:
            out[n] = (sum(sel) / len(sel), len(sel))
    densest = max(((y, 1.0 - e) for y, e in rows if y < max(heights_mm)), key=lambda r: r[1])
    return out, densest, frames


def bottom_section(p, stats, g_s, gs_star, ar, fr, u_over_ut, density_ratio, w_over_d):
    means, (y_max, s_max), frames = bottom_solids(stats)
    p("## Bottom (dense-region) solids fraction vs Bai & Kato\n")
    p("Measured: the time average (axial_profile.dat"
      + (f", {frames} frames" if frames else "") + ") of the cross-sectional solids fraction "
      "1 − ε (3D-equivalent) of the 0.25 mm cell rows, averaged over the rows in the lowest "
      "N mm. The feed puts particles back at rest in 0.1–2 mm, so the lowest 2 mm are the feed "
      "band; 5 mm is the headline value (the zone where re-fed particles accelerate).\n")
    p("| zone | measured solids fraction | Bai & Kato (dense region) |\n|---|---|---|")
    for n, (v, k) in means.items():
        mark = " **(headline)**" if n == 5.0 else ""
        p(f"| lowest {n:g} mm ({k} rows){mark} | {v:.4f} | not evaluated (below) |")
    p(f"| densest row below 10 mm (y = {y_max:g} mm) | {s_max:.4f} | |\n")
    p("**Bai & Kato's correlation is not evaluated.** Their correlation of the dense-region "
      "solids holdup (D. Bai, K. Kato, Powder Technol. 101 (1999) 183, \"Quantitative "
      "estimation of solids holdups at dense and dilute regions of circulating fluidized "
      "beds\") could not be read: the stored literature this project can search holds only the "
      "abstract of their 1995 paper (J. Chem. Eng. Japan 28 (1995) 179), not the coefficients, "
      "so no value is given rather than one made up. What that abstract does state: above the "
      "saturation carrying capacity G_s*, the solids concentration of the dense region reaches "
      "a saturation value independent of the solids circulation rate, the riser diameter, the "
      "feed system and the inventory. ")
    if g_s == g_s:  # not NaN
        p(f"Here G_s = {g_s:.4g} kg/(m² s) is {g_s / gs_star:.3g} × G_s* = {gs_star:.4g}, so in "
          "their picture the bottom should sit at that saturation holdup.\n")
    else:
        p("\n")
    p("**Range of validity: this case is outside the correlations' data base.** Bai & Kato "
      "correlated literature data of circulating fluidised bed risers (the 1995 abstract: "
      "\"collected literature data\"); their stated ranges could not be read, but this case "
      f"differs in kind: a riser W = 2.5 mm = {w_over_d:.3g} d_p wide and one particle thick "
      f"(quasi-2D), Ar = {ar:.4g} (fine, light particles), Fr = u/√(g d) = {fr:.4g}, "
      f"u/u_t = {u_over_ut:.3g}, (ρ_p − ρ_g)/ρ_g = {density_ratio:.4g}. CFB risers of the "
      "literature are centimetres to metres wide (Kunii & Levenspiel's worked example below: 0.4 m), "
      "where the walls are hundreds to thousands of particle diameters apart. A comparison "
      "with any CFB correlation is an order-of-magnitude check here, not a validation.\n")
    p("For scale only (not Bai & Kato, not a correlation): D. Kunii, O. Levenspiel, "
      "*Fluidization Engineering*, 2nd ed. (1991), ch. 8, Example 1, take dense-region solids "
      "fractions ε_sd = 0.20, 0.16, 0.14 at u = 2, 4, 6 m/s for 55 µm solids of 1000 kg/m³ in a "
      "0.4 m riser, read from their Fig. 8(b) (as transcribed by a public Scilab companion of "
      "the book; not checked against the book).\n")


def snapshot_section(p, stats):
    import os
    p("## Snapshots with the ε = 0.85 contour\n")
    if not os.path.exists(f"{stats}/snapshots.png"):
        p("(No snapshots.png: tools/plot_riser_stats.py draws it from report/porosity_<step>.vtk "
          "and the dumps post/riser_<step>.dump.)\n")
        return
    p("`report/snapshots.png`: four dump frames spread over the run (the initial fill left "
      "out), the particles coloured by their kernel porosity f_eps (the ε_i the PCDD drag sees, "
      "h = 2.5 d_p; reds below 0.85, dark below 0.75; blues above, light above 0.95) and, in black, the ε = 0.85 contour of the frame's "
      "cell porosity (pcdd-riser-stats, exact disc–cell areas on the 10 × 160 gas cells, "
      "3D-equivalent; shaded below 0.85). The contour is drawn on the cell field because that is "
      "the field `clusters.dat` counts dense regions on (the count is in each panel's title): "
      "it bounds exactly what the cluster count counts. A cluster smaller than a 0.25 mm cell "
      "shows only in the particles' colours.\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("stats_dir", help="pcdd-riser-stats' output folder")
    ap.add_argument("outlet_flux_file", help="the riser's outlet flux table (post/outlet_flux.dat)")
    ap.add_argument("pcdd_demo_log", help="pcdd-demo's output (the correlations)")
    ap.add_argument("t_end", type=float, help="the simulated time [s]")
    ap.add_argument("wall_seconds", type=float, help="the run's wall time [s]")
    a = ap.parse_args()
    stats, flux_file, demo_log, t_end, wall = (a.stats_dir, a.outlet_flux_file, a.pcdd_demo_log,
                                               a.t_end, a.wall_seconds)
    demo = open(demo_log).read()
    u_t = demo_value(demo, r"terminal velocity.*u_t = ([0-9.eE+-]+)", "u_t")
    u_mf = demo_value(demo, r"U_mf = ([0-9.eE+-]+)", "U_mf")
    gs_star = demo_value(demo, r"G_s\* = ([0-9.eE+-]+)", "G_s*")
    num = r"([0-9.eE+-]+)"
    groups = re.search(rf"Ar = {num}, Fr = u/sqrt\(g d\) = {num}, u/u_t = {num}, "
                       rf"\(rho_p - rho_g\)/rho_g = {num}, W/d_p = {num}", demo)
    if not groups:
        sys.exit("report.py: pcdd-demo output has no 'dimensionless groups' line")
    ar, fr, u_over_ut, density_ratio, w_over_d = (float(v) for v in groups.groups())

    flux = table(flux_file)  # t, n_out, mass_out, flux, waiting
    if not flux:
        sys.exit(f"report.py: {flux_file} has no data lines")
    area = None
    with open(flux_file) as f:
        m = re.search(r"cross-section ([0-9.eE+-]+)", f.read())
        area = float(m.group(1)) if m else None
    n_out = sum(r[1] for r in flux)
    mass_out = sum(r[2] for r in flux)
    t_last = flux[-1][0]
    g_mean = mass_out / (area * t_last) if area else float("nan")
    # The random initial fill reaches 40 mm: the particles above the outlet (39.9 mm) at t = 0
    # leave at the first check. Without them:
    g_after = (mass_out - flux[0][2]) / (area * (t_last - flux[0][0])) if area and len(flux) > 1 else float("nan")

    axial = table(f"{stats}/axial_profile_reference.dat")
    bt = table(f"{stats}/porosity_bottom_top.dat")
    radial = table(f"{stats}/radial_profile.dat")
    wc = table(f"{stats}/wall_centre.dat")
    clusters = table(f"{stats}/clusters.dat")
    r_mean = sum(r[1] for r in radial) / len(radial)

    out = []
    p = out.append
    p("# microRiser report (doc/design.md §2, coupled pcddFoam + pcdd-liggghts)\n")
    st = settings(f"{stats}/settings.dat")
    dem_dt, dt_cfd = float(st["dem_dt"]), float(st["dt_cfd"])
    p(f"Simulated time {t_end:g} s ({round(t_end / dem_dt)} DEM steps, {round(t_end / dt_cfd)} gas steps), "
      f"wall time {wall:.0f} s ({wall / (t_end * 1e3):.1f} s per simulated ms).\n")
    p("## Settings and their measured error\n")
    p("| setting | value |\n|---|---|")
    p(f"| gas step = coupling interval Δt_CFD | {dt_cfd:g} s ({st['steps_per_gas_step']} DEM steps) |")
    p(f"| DEM step | {dem_dt:g} s |")
    p(f"| kernel porosity ε_i evaluated every | {st['porosity_every']} DEM steps |")
    p(f"| smoothing length h | {float(st['h']):g} m = {float(st['h']) / 54e-6:g} d_p |")
    p(f"| porosity fed to the drag law {st['drag']} | {st['porosity']} |")
    p(f"| outlet checked every | {st['feed_every']} DEM steps |\n")
    key = (dt_cfd, int(st["porosity_every"]), float(st["h"]), st["porosity"], dem_dt, st["drag"])
    p(MEASURED.get(key, "These settings are not a point of the study in doc/accuracy-and-cost.md: "
                        "their error is not measured (run tools/study with "
                        "tutorials/microRiser/study/riser.toml and a variant of them).") + "\n")
    if t_end < 0.1:
        p(f"**A short run.** {t_end * 1e3:g} ms is far from a developed riser: a particle carried at "
          f"1.7 m/s needs ~24 ms to cross 40 mm, and the full case runs 0.5 s (`./Allrun --full`). "
          "The numbers below show the start-up transient, not the statistically steady state.\n")
    p("## Outlet solid mass flux (fix riser/feed)\n")
    p("| quantity | measured | correlation |\n|---|---|---|")
    p(f"| particles out (re-fed at the bottom) | {n_out:.0f} | |")
    p(f"| time-averaged G_s, whole run [kg/(m² s)] | {g_mean:.4g} | Bai–Kato G_s* at 1.7 m/s: {gs_star:.4g} |")
    p(f"| the same without the first check (fill above the outlet at t = 0) | {g_after:.4g} | |")
    p(f"| particles waiting at the end | {flux[-1][4]:.0f} | |\n")
    p("Time series: `post/outlet_flux.dat` (time, particles out, mass out, flux, waiting); plot "
      "`report/outlet_flux.png`.\n")
    p("## Time-averaged axial porosity (3D-equivalent, cross-section)\n")
    p("| y [mm] | ε |\n|---|---|")
    for y, e in axial:
        p(f"| {y:g} | {e:.4f} |")
    p("\nEvery cell row: `report/axial_profile.dat`; plot `report/axial_profile.png`.\n")
    p("## Cross-sectional porosity, bottom (0.125 mm) and top (39.875 mm) rows\n")
    p(f"| | t = {bt[0][0] * 1e3:g} ms | t = {bt[-1][0] * 1e3:g} ms |\n|---|---|---|")
    p(f"| bottom | {bt[0][1]:.4f} | {bt[-1][1]:.4f} |")
    p(f"| top | {bt[0][2]:.4f} | {bt[-1][2]:.4f} |\n")
    p("Time series: `report/porosity_bottom_top.dat`, plot `report/porosity_vs_time.png`.\n")
    p("## Radial porosity at 15.125 mm, time-averaged, vs Zhang et al. (1991)\n")
    p(f"Zhang's core–annulus profile evaluated with the measured row mean ε̄ = {r_mean:.4f} "
      "(formula of core/include/pcdd/correlations.hpp, computed in report.py).\n")
    p("| r/R | measured ε | Zhang ε(r/R) |\n|---|---|---|")
    for r, e in radial:
        p(f"| {r:+.2f} | {e:.4f} | {zhang(r_mean, r):.4f} |")
    p("\nWall/centre strips vs time: `report/wall_centre.dat`. Last frame: "
      + ", ".join(f"{lab} {v:.4f}" for lab, v in zip(("r/R=-0.95", "-0.05", "+0.05", "+0.95"), wc[-1][1:])) + ".\n")
    p("## Clusters (connected dense regions, ε < 0.85)\n")
    p(f"First frame {clusters[0][1]:.0f}, last frame {clusters[-1][1]:.0f}, mean "
      f"{sum(c[1] for c in clusters) / len(clusters):.1f} (`report/clusters.dat`).\n")
    means_file = f"{stats}/bottom_velocity_means.dat"
    try:
        bv = {k: float(v) for k, v in (l.split() for l in open(means_file) if not l.startswith("#"))}
    except OSError:
        bv = None
    if bv:
        p(f"## Velocities in the lowest {bv['height'] * 1e3:g} mm (t = {bv['t'] * 1e3:g} ms)\n")
        p("| | count | mean horizontal [m/s] | mean vertical [m/s] |\n|---|---|---|---|")
        p(f"| particles (last dump) | {bv['particles']:.0f} | {bv['particle_vx']:.4g} | {bv['particle_vy']:.4g} |")
        p(f"| gas U (last gas write, cell mean) | {bv['gas_cells']:.0f} | {bv['gas_ux']:.4g} | {bv['gas_uy']:.4g} |\n")
        p(f"Slip (gas − particles, vertical) {bv['gas_uy'] - bv['particle_vy']:.3g} m/s. Plot "
          "`report/bottom_velocity.png` (particles coloured by vertical velocity, gas cells, arrows); "
          "particle data `report/bottom_velocity.dat`.\n")
    else:
        p(f"(No {means_file}: the bottom-zone velocity plot was not made.)\n")
    bottom_section(p, stats, g_after, gs_star, ar, fr, u_over_ut, density_ratio, w_over_d)
    snapshot_section(p, stats)
    p("## Single-particle and bed correlations (pcdd-demo, core)\n")
    p(f"* terminal velocity (Schiller–Naumann) u_t = {u_t:.4g} m/s: the gas at 1.7 m/s is "
      f"{1.7 / u_t:.0f} u_t, so single particles are carried up; only clusters can fall back.")
    p(f"* minimum fluidisation (Wen–Yu) U_mf = {u_mf:.4g} m/s.")
    p(f"* saturation carrying capacity (Bai–Kato) G_s* = {gs_star:.4g} kg/(m² s) at 1.7 m/s.")
    p(f"* dimensionless groups: Ar = {ar:.4g}, Fr = u/√(g d) = {fr:.4g}, u/u_t = {u_over_ut:.3g}, "
      f"(ρ_p − ρ_g)/ρ_g = {density_ratio:.4g}, riser width W = {w_over_d:.3g} d_p.\n")
    p("## Files\n")
    p("* `post/riser_*.dump`, `post/riser_*.vtk`: particles (ε_i = f_eps, |F_vdW| = f_vdw[1]).")
    p("* `report/porosity_*.vtk`: the cell porosity of each frame; `VTK/`: the gas fields (foamToVTK).")
    print("\n".join(out))


if __name__ == "__main__":
    main()
