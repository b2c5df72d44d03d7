#!/usr/bin/env python3
"""report.md of a microRiser run: the measured DESIGN 1.5 outputs next to the correlations.

    report.py STATS_DIR OUTLET_FLUX_FILE PCDD_DEMO_LOG T_END WALL_SECONDS

Correlations: u_t (Schiller-Naumann), U_mf (Wen-Yu) and the Bai-Kato saturation carrying
capacity G_s* at 1.7 m/s are parsed from pcdd-demo's output (core's functions). The Zhang et
al. (1991) radial voidage, eps(phi) = eps_mean^(0.191 + phi^2.5 + 3 phi^11), is not printed by
pcdd-demo; it is evaluated here from that formula (as cited in core/include/pcdd/correlations.hpp)
with the measured cross-section mean at 15.125 mm.
"""
import re
import sys


def table(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                rows.append([float(v) for v in line.split()])
    return rows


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
        "These are the paper's settings (DESIGN 1.5, `./Allrun --paper`), the reference of the "
        "error-against-run-time study (doc/accuracy-and-cost.md).",
    (2e-5, 80, 135e-6, "kernel", 2.5e-7, "PCDD"):
        "These are the tutorial's defaults, chosen from the error-against-run-time study "
        "(doc/accuracy-and-cost.md): against DESIGN 1.5's settings (Δt_CFD 2e-6 s, ε_i every 8 "
        "steps), over a 4 ms window from a state at 10 ms, the kernel porosity differs by 0.06 % "
        "RMS (1.2 % max: particles re-fed since the last evaluation; the drag by 1.7–2.4× that), "
        "the outlet flux by 0.6 % (0.14 of the spread between two random fills), the axial "
        "porosity by 0.03 % (0.06), the inlet pressure by 3.5 % (1.2) and the mean particle "
        "velocity by 0.36 % (1.6); the run takes 2.5× less CPU time. `./Allrun --paper` runs "
        "DESIGN 1.5's settings.",
}


def demo_value(text, pattern, name):
    m = re.search(pattern, text)
    if not m:
        sys.exit(f"report.py: pcdd-demo output has no '{name}' line")
    return float(m.group(1))


def zhang(mean, phi):
    return mean ** (0.191 + abs(phi) ** 2.5 + 3.0 * abs(phi) ** 11)


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    stats, flux_file, demo_log, t_end, wall = sys.argv[1:]
    t_end, wall = float(t_end), float(wall)
    demo = open(demo_log).read()
    u_t = demo_value(demo, r"terminal velocity.*u_t = ([0-9.eE+-]+)", "u_t")
    u_mf = demo_value(demo, r"U_mf = ([0-9.eE+-]+)", "U_mf")
    gs_star = demo_value(demo, r"G_s\* = ([0-9.eE+-]+)", "G_s*")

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
    p("# microRiser report (DESIGN 1.5, coupled pcddFoam + pcdd-liggghts)\n")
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
    p("## Single-particle and bed correlations (pcdd-demo, core)\n")
    p(f"* terminal velocity (Schiller–Naumann) u_t = {u_t:.4g} m/s: the gas at 1.7 m/s is "
      f"{1.7 / u_t:.0f} u_t, so single particles are carried up; only clusters can fall back.")
    p(f"* minimum fluidisation (Wen–Yu) U_mf = {u_mf:.4g} m/s.")
    p(f"* saturation carrying capacity (Bai–Kato) G_s* = {gs_star:.4g} kg/(m² s) at 1.7 m/s.\n")
    p("## Files\n")
    p("* `post/riser_*.dump`, `post/riser_*.vtk`: particles (ε_i = f_eps, |F_vdW| = f_vdw[1]).")
    p("* `report/porosity_*.vtk`: the cell porosity of each frame; `VTK/`: the gas fields (foamToVTK).")
    print("\n".join(out))


if __name__ == "__main__":
    main()
