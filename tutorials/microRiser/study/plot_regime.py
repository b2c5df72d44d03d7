#!/usr/bin/python3
"""Figures and a table of the regime study (study/regime.toml) from its results.json.

usage: plot_regime.py STUDY_DIR OUT_DIR

Writes OUT_DIR/regime_summary.png (outlet flux, back-mixing, mean transit, held-up fraction,
dense regions and bottom solids fraction per variant, the reference and the noise run marked),
OUT_DIR/regime_axial.png (the axial porosity of each variant against the reference and the
noise run) and prints the markdown table of the same numbers. When the study kept its run
folders (--keep), OUT_DIR/regime_flux.png adds each run's outlet flux in 10 ms windows."""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

G_SAT = 19.9  # Bai-Kato's saturation carrying capacity of the case [kg/(m2 s)] (report.md)
COLUMNS = [
    ("outlet_flux", "outlet flux [kg/(m² s)]", 1.0, "{:.1f}"),
    ("downward_fraction", "moving down [%]", 100.0, "{:.2f}"),
    ("residence_mean", "mean transit [ms]", 1e3, "{:.1f}"),
    ("residence_cv", "transit CV", 1.0, "{:.2f}"),
    ("held_fraction", "never left [%]", 100.0, "{:.1f}"),
    ("clusters_mean", "dense regions (ε<0.85)", 1.0, "{:.1f}"),
    ("bottom_solids", "solids fraction 0–5 mm [%]", 100.0, "{:.2f}"),
    ("inventory", "particles in the column", 1.0, "{:.0f}"),
    ("vy_mean", "mean v_y [m/s]", 1.0, "{:.3f}"),
    ("slip_mean", "slip U/ε − v_y [m/s]", 1.0, "{:.3f}"),
    ("wall_vy_mean", "v_y within 2 d of a wall [m/s]", 1.0, "{:.3f}"),
]


def label(rec):
    return "noise (seed 2)" if rec["role"] == "noise" else rec["name"]


def flux_windows(folder, window=0.01):
    """(window mid-times, flux) of a run's post/outlet_flux.dat after its start."""
    path = os.path.join(folder, "post", "outlet_flux.dat")
    if not os.path.exists(path):
        return None
    area, rows = None, []
    for line in open(path):
        if "cross-section" in line:
            area = float(line.split("cross-section")[1].split()[0])
        elif line.strip() and not line.startswith("#"):
            rows.append(list(map(float, line.split()[:3])))
    start = float(open(os.path.join(folder, "report", "settings.dat")).read().split("start_time")[1].split()[0])
    rows = [r for r in rows if r[0] > start + 1e-9]
    if not rows or area is None:
        return None
    t_end = rows[-1][0]
    n = int(round((t_end - start) / window))
    mass = [0.0] * n
    for t, _, m in rows:
        k = min(n - 1, int((t - start - 1e-12) / window))
        mass[k] += m
    return [start + (k + 0.5) * window for k in range(n)], [m / (area * window) for m in mass]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("usage:")[0],
                                 epilog=__doc__.split("OUT_DIR\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study", metavar="STUDY_DIR", help="the study's --out folder (results.json)")
    ap.add_argument("out", metavar="OUT_DIR", help="where the figures go")
    a = ap.parse_args()
    study, out = a.study, a.out
    os.makedirs(out, exist_ok=True)
    recs = [r for r in json.load(open(os.path.join(study, "results.json")))["variants"]
            if r.get("observables")]
    ref = next(r for r in recs if r["role"] == "reference")
    noise = next((r for r in recs if r["role"] == "noise"), None)

    # Table.
    head = "| variant | " + " | ".join(c[1] for c in COLUMNS) + " | CPU [s] |"
    print(head)
    print("|---" * (len(COLUMNS) + 2) + "|")
    for r in recs:
        o = r["observables"]
        cells = [c[3].format(o[c[0]] * c[2]) if isinstance(o.get(c[0]), (int, float)) else "–"
                 for c in COLUMNS]
        print(f"| {label(r)} | " + " | ".join(cells) + f" | {r['cpu']:.0f} |")

    # Summary bars.
    keys = [c for c in COLUMNS if c[0] in ("outlet_flux", "downward_fraction", "residence_mean",
                                           "held_fraction", "clusters_mean", "bottom_solids")]
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5))
    names = [label(r) for r in recs]
    for ax, (key, title, scale, _) in zip(axes.flat, keys):
        vals = [r["observables"].get(key, float("nan")) * scale for r in recs]
        colours = ["tab:red" if r is ref else "tab:grey" if r is noise else "tab:blue" for r in recs]
        ax.barh(range(len(recs)), vals, color=colours)
        ax.axvline(ref["observables"][key] * scale, color="tab:red", lw=0.8)
        if noise and key in noise["observables"]:
            ax.axvline(noise["observables"][key] * scale, color="tab:grey", lw=0.8, ls="--")
        if key == "outlet_flux":
            ax.axvline(G_SAT, color="k", lw=0.8, ls=":")
            ax.text(G_SAT, len(recs) - 0.5, " Bai–Kato G_s*", fontsize=7, va="top")
        ax.set_yticks(range(len(recs)))
        ax.set_yticklabels(names if ax in axes[:, 0] else [], fontsize=7)
        ax.invert_yaxis()
        ax.set_title(title, fontsize=9)
        ax.tick_params(labelsize=7)
    fig.suptitle("micro riser, 0.1 s of the developed riser from a saved state at 0.2 s "
                 "(red: reference, grey: another fill)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "regime_summary.png"), dpi=70)
    plt.close(fig)

    # Axial profiles.
    fig, ax = plt.subplots(figsize=(6, 5))
    heights = [(k + 0.5) * 2.5 for k in range(16)]
    for r in recs:
        prof = r["observables"].get("axial_porosity")
        if not prof:
            continue
        style = dict(color="tab:red", lw=2) if r is ref else \
            dict(color="k", lw=1.5, ls="--") if r is noise else dict(lw=0.8)
        ax.plot(prof, heights, label=label(r), **style)
    ax.set_xlabel("cross-section porosity (3D-equivalent)")
    ax.set_ylabel("height [mm]")
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "regime_axial.png"), dpi=70)
    plt.close(fig)

    # Flux in time (kept run folders only).
    series = [(label(r), flux_windows(r["folder"])) for r in recs if os.path.isdir(r.get("folder", ""))]
    series = [(n, s) for n, s in series if s]
    if series:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for n, (t, g) in series:
            style = dict(color="tab:red", lw=2) if n == "reference" else \
                dict(color="k", lw=1.5, ls="--") if n.startswith("noise") else dict(lw=0.8)
            ax.plot([x * 1e3 for x in t], g, label=n, **style)
        ax.axhline(G_SAT, color="k", lw=0.8, ls=":")
        ax.set_xlabel("t [ms]")
        ax.set_ylabel("outlet flux, 10 ms windows [kg/(m² s)]")
        ax.legend(fontsize=6, ncol=2)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "regime_flux.png"), dpi=70)
        plt.close(fig)


if __name__ == "__main__":
    main()
