#!/usr/bin/env python3
"""Plots of pcdd-riser-stats outputs (PNG): the time-averaged axial porosity profile, the
cross-sectional porosity at the bottom and the top vs time, the dense-cluster count, the radial
profile next to Zhang et al.'s and the wall/centre strips vs time (radial_profile.png); with
an outlet flux file of fix riser/feed also the outlet solid mass flux vs time; with --gas the
velocities of the bottom zone (bottom_velocity.png): the particles of the last dump frame
(STATS_DIR/bottom_velocity.dat of pcdd-riser-stats) next to the gas velocity of an OpenFOAM time
directory, and their means in STATS_DIR/bottom_velocity_means.dat.

With the cell porosity of each frame (STATS_DIR/porosity_<step>.vtk, pcdd-riser-stats --vtk)
and the particle dumps (DUMP_DIR/riser_<step>.dump) also snapshots.png: a few frames of the
particles with the eps = 0.85 contour (the dense-region boundary of doc/design.md §2) drawn over them.

    plot_riser_stats.py STATS_DIR [TITLE] [OUTLET_FLUX_FILE] [--gas TIME_DIR] [--dumps DUMP_DIR]

TIME_DIR holds the gas velocity U and the cell centres C (`postProcess -func writeCellCentres`),
both in OpenFOAM's ascii format. DUMP_DIR defaults to the folder of OUTLET_FLUX_FILE (fix
riser/feed writes it in post/ beside the dumps in tutorials/microRiser); without either, or
without porosity_*.vtk, no snapshots. Needs the distribution's matplotlib (python3-matplotlib); run
it with /usr/bin/python3.
"""
import argparse
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from pcdd import ReadError, foam, liggghts  # noqa: E402
from pcdd.tables import read_table  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def table(path):
    """The columns of a table (tuples), [] if it has no rows."""
    rows = read_table(path)
    return list(zip(*rows)) if rows else []


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n    plot_riser_stats.py")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("stats_dir", metavar="STATS_DIR", help="pcdd-riser-stats' output folder")
    ap.add_argument("title", metavar="TITLE", nargs="?", default="micro riser",
                    help="the figures' title (default: micro riser)")
    ap.add_argument("flux", metavar="OUTLET_FLUX_FILE", nargs="?",
                    help="the outlet flux file of fix riser/feed")
    ap.add_argument("--gas", metavar="TIME_DIR",
                    help="an OpenFOAM time directory with U and C (the bottom-zone velocities)")
    ap.add_argument("--dumps", metavar="DUMP_DIR",
                    help="the folder of the particle dumps riser_<step>.dump")
    a = ap.parse_intermixed_args()
    gas_dir, dump_dir = a.gas, a.dumps
    args = [v for v in (a.stats_dir, a.title, a.flux) if v is not None]
    d = args[0]
    title = a.title

    y, eps = table(os.path.join(d, "axial_profile.dat"))
    yr, er = table(os.path.join(d, "axial_profile_reference.dat"))
    fig, ax = plt.subplots(figsize=(4, 6))
    ax.plot(eps, y, "-", lw=1, label="every cell row")
    ax.plot(er, yr, "o", label="reference heights")
    ax.set_xlabel("time-averaged porosity (3D-equivalent)")
    ax.set_ylabel("height [mm]")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "axial_profile.png"), dpi=120)

    t, eb, et = table(os.path.join(d, "porosity_bottom_top.dat"))
    tc, nc = table(os.path.join(d, "clusters.dat"))
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
    a1.plot([1e3 * v for v in t], eb, "-o", ms=3, label="bottom row (0.125 mm)")
    a1.plot([1e3 * v for v in t], et, "-s", ms=3, label="top row (39.875 mm)")
    a1.set_ylabel("cross-sectional porosity")
    a1.legend(fontsize=8)
    a1.set_title(title, fontsize=9)
    a2.plot([1e3 * v for v in tc], nc, "-o", ms=3)
    a2.set_xlabel("time [ms]")
    a2.set_ylabel("dense clusters (eps < 0.85)")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "porosity_vs_time.png"), dpi=120)
    print(f"wrote {d}/axial_profile.png and {d}/porosity_vs_time.png")
    plot_radial(d, title)
    if len(args) > 2:
        plot_outlet_flux(args[2], d, title)
    if gas_dir is not None:
        plot_bottom_velocity(d, gas_dir, title)
    if dump_dir is None and len(args) > 2:
        dump_dir = os.path.dirname(os.path.abspath(args[2]))
    if dump_dir is not None:
        plot_snapshots(d, dump_dir, title)


def zhang(mean, phi):
    """Zhang, Tung & Johnsson (1991): eps(phi) = mean^(0.191 + phi^2.5 + 3 phi^11), phi = r/R."""
    return mean ** (0.191 + abs(phi) ** 2.5 + 3.0 * abs(phi) ** 11)


def plot_radial(d, title):
    """radial_profile.dat (time-averaged porosity across the width at one height) next to
    Zhang et al.'s core-annulus profile for the same mean, and wall_centre.dat (the strips at
    the two walls and either side of the centre against time): radial_profile.png."""
    path = os.path.join(d, "radial_profile.dat")
    wall = os.path.join(d, "wall_centre.dat")
    if not os.path.exists(path) or not os.path.exists(wall):
        return
    r, e = table(path)
    height = ""
    for line in open(path):
        m = re.search(r"y = ([0-9.eE+-]+) mm", line)
        if m:
            height = f" at y = {m.group(1)} mm"
            break
    mean = sum(e) / len(e)
    fine = [-1 + k / 100 for k in range(201)]
    tw, w0, c0, c1, w1 = table(wall)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.8))
    a1.plot(r, e, "o-", ms=4, label="measured, time-averaged")
    a1.plot(fine, [zhang(mean, f) for f in fine], "--", lw=1,
            label=f"Zhang et al. (1991), mean {mean:.4f}")
    a1.set_xlabel("r/R")
    a1.set_ylabel("porosity (3D-equivalent)")
    a1.set_title(title + height, fontsize=9)
    a1.legend(fontsize=8)
    ms = [1e3 * v for v in tw]
    a2.plot(ms, w0, "-", lw=1, label="wall, r/R = -0.95")
    a2.plot(ms, w1, "-", lw=1, label="wall, r/R = +0.95")
    a2.plot(ms, [(a + b) / 2 for a, b in zip(c0, c1)], "-", lw=1.5, label="centre, |r/R| = 0.05")
    a2.set_xlabel("time [ms]")
    a2.set_ylabel("strip porosity")
    a2.set_title("wall and centre strips" + height, fontsize=9)
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "radial_profile.png"), dpi=120)
    print(f"wrote {d}/radial_profile.png")


def plot_outlet_flux(path, d, title, bins=50):
    """Outlet flux of fix riser/feed (one line per check: t, n_out, mass_out, flux, waiting):
    the mass summed in `bins` equal time windows (a check every few steps is too noisy to read)
    and the running time average mass_out_total(t) / (A t)."""
    cols = table(path)
    if not cols:
        sys.exit(f"plot_riser_stats.py: {path} has no data lines")
    t, mass, g = cols[0], cols[2], cols[3]
    # the cross-section A from any check with mass: flux = mass / (A * interval)
    area = None
    t_prev = 0.0
    for ti, mi, gi in zip(t, mass, g):
        if mi > 0 and gi > 0:
            area = mi / (gi * (ti - t_prev))
            break
        t_prev = ti
    fig, ax = plt.subplots(figsize=(6, 3.5))
    if area:
        t_end = t[-1]
        width = t_end / bins
        sums = [0.0] * bins
        for ti, mi in zip(t, mass):
            sums[min(bins - 1, int(ti / width * (1 - 1e-12)))] += mi
        centres = [1e3 * (k + 0.5) * width for k in range(bins)]
        ax.step(centres, [m / (area * width) for m in sums], where="mid", lw=1,
                label=f"in windows of {1e3 * width:.3g} ms")
        # the running average from 5 % of the run on (before, a few particles over a few
        # steps give huge values that hide the rest)
        tr, run, total = [], [], 0.0
        for ti, mi in zip(t, mass):
            total += mi
            if ti >= 0.05 * t_end:
                tr.append(1e3 * ti)
                run.append(total / (area * ti))
        ax.plot(tr, run, "-", lw=1.5, label="running time average")
    else:
        ax.plot([1e3 * v for v in t], g, "-", lw=1, label="per check (nothing left)")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("outlet solid mass flux [kg/(m$^2$ s)]")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "outlet_flux.png"), dpi=120)
    print(f"wrote {d}/outlet_flux.png")


def foam_vector_field(path):
    """internalField of an OpenFOAM volVectorField file in ascii format, as a list of (x, y, z):
    `uniform (a b c)` (returned as one vector with count None), `nonuniform List<vector> N (...)`
    or the compact `N{(a b c)}` of a list whose values are all equal."""
    try:
        open(path).close()
    except OSError as e:
        sys.exit(f"plot_riser_stats.py: cannot read the gas field {path}: {e.strerror}")
    try:
        field = foam.read_field(path)
    except ReadError as e:
        sys.exit(f"plot_riser_stats.py: {e}")
    if field.kind != "vector":
        sys.exit(f"plot_riser_stats.py: {path}: internalField is not a vector field")
    return field.values, None if field.uniform else len(field.values)


def plot_bottom_velocity(d, gas_dir, title):
    """Particles of the last frame below the bottom-zone height (pcdd-riser-stats'
    bottom_velocity.dat) and the gas in the cells whose centres lie below it: arrows coloured by
    the vertical velocity on one colour scale, and the means written to bottom_velocity_means.dat
    (particle means over particles, gas means over cells: the mesh is uniform)."""
    path = os.path.join(d, "bottom_velocity.dat")
    try:
        head = open(path).readline()
    except OSError:
        sys.exit(f"plot_riser_stats.py: no {path} (pcdd-riser-stats writes it from dumps with vx and vy)")
    hm = re.match(r"# particles with y < (\S+) m at t = (\S+) s", head)
    if not hm:
        sys.exit(f"plot_riser_stats.py: {path}: unexpected first line '{head.strip()}'")
    height, t = float(hm.group(1)), float(hm.group(2))
    cols = table(path)
    px, py, pvx, pvy = cols if cols else ([], [], [], [])
    centres, nc = foam_vector_field(os.path.join(gas_dir, "C"))
    if nc is None:
        sys.exit(f"plot_riser_stats.py: {gas_dir}/C is uniform: not a field of cell centres")
    u, nu = foam_vector_field(os.path.join(gas_dir, "U"))
    if nu is None:
        u = u * nc
    elif nu != nc:
        sys.exit(f"plot_riser_stats.py: {gas_dir}: U has {nu} cells, C has {nc}")
    gas = [(c[0], c[1], v[0], v[1]) for c, v in zip(centres, u) if c[1] < height]
    if not gas:
        sys.exit(f"plot_riser_stats.py: {gas_dir}: no cell centre below {height} m")
    gx, gy, gux, guy = zip(*gas)
    mean = lambda v: sum(v) / len(v) if v else float("nan")  # noqa: E731
    means = dict(t=t, height=height, particles=len(px), particle_vx=mean(pvx), particle_vy=mean(pvy),
                 gas_cells=len(gas), gas_ux=mean(gux), gas_uy=mean(guy))
    with open(os.path.join(d, "bottom_velocity_means.dat"), "w") as f:
        f.write(f"# bottom zone y < {height} m: particles of the last dump (t = {t} s), gas cells of "
                f"{gas_dir}\n")
        for k, v in means.items():
            f.write(f"{k} {v!r}\n")

    mm = 1e3
    vmin = min(list(pvy) + list(guy))
    vmax = max(list(pvy) + list(guy))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7, 6), sharex=True, sharey=True)
    arrows = dict(angles="xy", scale_units="xy", scale=2.0, color="k")  # 1 mm of arrow = 2 m/s
    if px:
        sc = a1.scatter([mm * v for v in px], [mm * v for v in py], c=pvy, s=3, cmap="viridis",
                        vmin=vmin, vmax=vmax)
        step = max(1, len(px) // 250)  # at most ~250 arrows: more hide the particles
        a1.quiver([mm * v for v in px[::step]], [mm * v for v in py[::step]], pvx[::step],
                  pvy[::step], width=0.004, **arrows)
    # the gas: coloured by the vertical velocity at the cell centres
    sc = a2.tripcolor([mm * v for v in gx], [mm * v for v in gy], guy, cmap="viridis",
                      vmin=vmin, vmax=vmax, shading="gouraud")
    # arrows in every k-th cell row only, about 1 mm apart: at 2 m/s they are 1 mm long
    rows = sorted(set(gy))
    k = max(1, round(1e-3 / (rows[1] - rows[0]))) if len(rows) > 1 else 1
    keep = {y for j, y in enumerate(rows) if j % k == 0}
    sel = [i for i, y in enumerate(gy) if y in keep]
    a2.quiver([mm * gx[i] for i in sel], [mm * gy[i] for i in sel], [gux[i] for i in sel],
              [guy[i] for i in sel], width=0.006, **arrows)
    a1.set_title(f"particles ({len(px)}), t = {mm * t:.3g} ms\nmean v = ({means['particle_vx']:.3g}, "
                 f"{means['particle_vy']:.3g}) m/s", fontsize=8)
    a2.set_title(f"gas U ({len(gas)} cells), {os.path.basename(os.path.normpath(gas_dir))}\nmean U = "
                 f"({means['gas_ux']:.3g}, {means['gas_uy']:.3g}) m/s", fontsize=8)
    for a in (a1, a2):
        a.set_xlabel("x [mm]")
        a.set_aspect("equal")
        a.set_ylim(0, mm * height)
    a1.set_ylabel("height [mm]")
    cb = fig.colorbar(sc, ax=[a1, a2], shrink=0.8)
    cb.set_label("vertical velocity [m/s]   (arrows: 1 mm = 2 m/s)")
    fig.suptitle(f"{title}: lowest {mm * height:g} mm", fontsize=9)
    fig.savefig(os.path.join(d, "bottom_velocity.png"), dpi=120)
    print(f"bottom zone y < {mm * height:g} mm at t = {t:g} s: {len(px)} particles, mean particle velocity "
          f"({means['particle_vx']:.6g}, {means['particle_vy']:.6g}) m/s; {len(gas)} gas cells, mean gas "
          f"velocity ({means['gas_ux']:.6g}, {means['gas_uy']:.6g}) m/s")
    print(f"wrote {d}/bottom_velocity.png and {d}/bottom_velocity_means.dat")


def read_porosity_vtk(path):
    """The cell porosity of pcdd-riser-stats --vtk (legacy VTK, STRUCTURED_POINTS, ASCII, one
    CELL_DATA scalar, x fastest): (x centres, y centres, rows of eps), lengths in m."""
    try:
        lines = open(path).read().split("\n")
    except OSError as e:
        sys.exit(f"plot_riser_stats.py: cannot read {path}: {e.strerror}")
    head = {}
    k = 0
    while k < len(lines) and not lines[k].startswith("LOOKUP_TABLE"):
        w = lines[k].split()
        if w:
            head[w[0]] = w[1:]
        k += 1
    try:
        nx, ny = int(head["DIMENSIONS"][0]) - 1, int(head["DIMENSIONS"][1]) - 1
        x0, y0 = float(head["ORIGIN"][0]), float(head["ORIGIN"][1])
        dx, dy = float(head["SPACING"][0]), float(head["SPACING"][1])
        values = [float(v) for v in " ".join(lines[k + 1:]).split()]
    except (KeyError, IndexError, ValueError):
        sys.exit(f"plot_riser_stats.py: {path} is not the STRUCTURED_POINTS cell field pcdd-riser-stats writes")
    if head.get("CELL_DATA", [""])[0] != str(nx * ny) or len(values) != nx * ny:
        sys.exit(f"plot_riser_stats.py: {path}: {len(values)} values for {nx} x {ny} cells")
    xc = [x0 + (i + 0.5) * dx for i in range(nx)]
    yc = [y0 + (j + 0.5) * dy for j in range(ny)]
    return xc, yc, [values[j * nx:(j + 1) * nx] for j in range(ny)]


def read_dump(path):
    """The first frame of a LIGGGHTS custom dump: (timestep, {column: values})."""
    try:
        open(path).close()
    except OSError as e:
        sys.exit(f"plot_riser_stats.py: cannot read {path}: {e.strerror}")
    try:
        frame = liggghts.read_frame(path)
        cols = {c: frame.column(c) for c in frame.columns}
    except (ReadError, ValueError) as e:
        sys.exit(f"plot_riser_stats.py: {path}: truncated or malformed dump frame ({e})")
    if not all(c in cols for c in ("x", "y", "radius")):
        sys.exit(f"plot_riser_stats.py: {path} is not a dump frame with x y radius")
    return frame.step, cols


def plot_snapshots(d, dump_dir, title, count=4):
    """snapshots.png: `count` frames spread over the run (the last one included, the initial
    fill left out), each the particles of a dump coloured by their kernel porosity f_eps (the
    porosity the PCDD drag sees, h = 2.5 d_p) with the eps = 0.85 contour of the frame's CELL
    porosity (pcdd-riser-stats --vtk, exact disc-cell areas, 3D-equivalent) over them. The
    contour is drawn on the cell field because that is the field clusters.dat counts dense
    regions on (ε < 0.85, 4-connected cells): the contour bounds exactly what the cluster
    count counts. The kernel ε_i, defined only at particles, shows where dense particles lie
    inside and outside it (a cluster smaller than a 0.25 mm cell shows in the colours only)."""
    steps = sorted(int(m.group(1)) for m in (re.match(r"porosity_(\d+)\.vtk$", f) for f in os.listdir(d)) if m)
    steps = [s for s in steps if s > 0 and os.path.exists(os.path.join(dump_dir, f"riser_{s}.dump"))]
    if not steps:
        print(f"no snapshots: no frame has both {d}/porosity_<step>.vtk (pcdd-riser-stats --vtk) and "
              f"{dump_dir}/riser_<step>.dump")
        return
    # evenly spread from the first frame after the fill to the last (all when there are few)
    count = min(count, len(steps))
    last = len(steps) - 1
    pick = [steps[last - round((count - 1 - k) * last / (count - 1))] for k in range(count)] \
        if count > 1 else steps[-1:]
    clusters = {}
    cpath = os.path.join(d, "clusters.dat")
    if os.path.exists(cpath):
        tc, nc = table(cpath)
        clusters = {round(t, 12): n for t, n in zip(tc, nc)}
    import matplotlib.colors as mcolors
    # four bins, reds below 0.85 (dense), blues above: at one pixel per particle a continuous
    # scale washes out near the threshold, the one value the figure is about
    bounds = [0.0, 0.75, 0.85, 0.95, 1.0]
    cmap = mcolors.ListedColormap(["#8b0000", "#ff4500", "#4682b4", "#a6cee3"])
    norm = mcolors.BoundaryNorm(bounds, cmap.N)
    fig, axes = plt.subplots(1, count, figsize=(0.85 * count + 1.9, 6.6), sharey=True, squeeze=False,
                             gridspec_kw=dict(wspace=0.25))
    axes = axes[0]
    mm = 1e3
    sc = None
    dt = None
    for ax, step in zip(axes, pick):
        xc, yc, eps = read_porosity_vtk(os.path.join(d, f"porosity_{step}.vtk"))
        _, p = read_dump(os.path.join(dump_dir, f"riser_{step}.dump"))
        colour = p.get("f_eps")
        sc = ax.scatter([mm * v for v in p["x"]], [mm * v for v in p["y"]], s=1.0, lw=0,
                        c=colour if colour else "0.3", cmap=cmap if colour else None,
                        norm=norm if colour else None, rasterized=True)
        X = [mm * v for v in xc]
        Y = [mm * v for v in yc]
        ax.contourf(X, Y, eps, levels=[0.0, 0.85], colors=["0.5"], alpha=0.25)
        ax.contour(X, Y, eps, levels=[0.85], colors="k", linewidths=0.7)
        label = f"step {step}"
        settings = os.path.join(d, "settings.dat")
        if os.path.exists(settings):
            dt = dict(l.split() for l in open(settings) if len(l.split()) == 2).get("dem_dt")
        if dt:
            t = step * float(dt)
            label = f"t = {mm * t:.4g} ms"
            n = clusters.get(round(t, 12))
            if n is not None:
                label += f"\n{n:.0f} regions"
        ax.set_title(label, fontsize=7)
        ax.set_xlim(0, mm * (xc[-1] + xc[0]))
        ax.set_ylim(0, mm * (yc[-1] + yc[0]))
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]", fontsize=7)
        ax.tick_params(labelsize=6)
    axes[0].set_ylabel("height [mm]", fontsize=7)
    if sc is not None and p.get("f_eps"):
        cb = fig.colorbar(sc, ax=list(axes), shrink=0.6, pad=0.04, ticks=bounds)
        cb.set_label("particle kernel porosity f_eps", fontsize=7)
        cb.ax.tick_params(labelsize=6)
    fig.suptitle(f"{title}\nparticles; black: cell porosity $\\epsilon$ = 0.85 (shaded < 0.85)", fontsize=7)
    fig.savefig(os.path.join(d, "snapshots.png"), dpi=80)
    print(f"wrote {d}/snapshots.png (steps {', '.join(map(str, pick))})")


if __name__ == "__main__":
    main()
