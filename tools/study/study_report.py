"""Tables (CSV, markdown) and plots (PNG: error against run time, Pareto front marked) of a
study's results. The cost axis is the spec's `cost`: "wall" (default) or "cpu" (the robust
figure on a shared machine: other processes stretch the wall time, not the CPU time)."""
import csv
import math
import os


def _fmt(v):
    if v is None:
        return "—"
    if isinstance(v, float):
        if math.isnan(v) or math.isinf(v):
            return str(v)
        return f"{v:.3g}"
    return str(v)


def pareto(points):
    """Indices of the points (cost, error) that no other point beats in both (<=, one <)."""
    front = []
    for i, (c, e) in enumerate(points):
        if not (math.isfinite(c) and math.isfinite(e)):
            continue
        dominated = any(
            (c2 <= c and e2 <= e and (c2 < c or e2 < e))
            for j, (c2, e2) in enumerate(points) if j != i and math.isfinite(c2) and math.isfinite(e2))
        if not dominated:
            front.append(i)
    return front


def _setting_names(records):
    names = []
    for r in records:
        for k in r["settings"]:
            if k not in names:
                names.append(k)
    return names


def _fronts(records, errors, cost):
    # The noise run is the reference on another fill, not a setting to choose: not on a front.
    ok = [i for i, r in enumerate(records) if r["status"] == "ok" and r["role"] != "noise"]
    out = {}
    for e in errors:
        pts = []
        for i in ok:
            v = records[i]["errors"].get(e["name"])
            pts.append((records[i][cost], v if isinstance(v, (int, float)) else math.nan))
        out[e["name"]] = {ok[k] for k in pareto(pts)}
    return out


def write(spec, records, errors, workdir):
    settings = _setting_names(records)
    cost = spec.get("cost", "wall")
    if cost not in ("wall", "cpu"):
        raise SystemExit(f"pcdd-study: ERROR: cost = '{cost}': wall or cpu")
    fronts = _fronts(records, errors, cost)
    ref = next(r for r in records if r["role"] == "reference")
    with open(os.path.join(workdir, "results.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant", "role", *settings, "wall_s", "cpu_s", "speedup_vs_reference",
                    "status", *[e["name"] for e in errors]])
        for r in records:
            w.writerow([r["name"], r["role"], *[r["settings"].get(s, "") for s in settings],
                        f"{r['wall']:.3f}", f"{r['cpu']:.3f}", f"{ref[cost] / r[cost]:.3f}",
                        r["status"], *[r["errors"].get(e["name"]) for e in errors]])
    lines = [f"# {spec.get('title', 'study')}", "",
             "Errors: " + "; ".join(
                 f"**{e['name']}** = {e['kind']} of `{e['observable']}` against "
                 f"{e['against'] if e['against'] != 'reference' else 'the reference'}"
                 for e in errors) + ".",
             f"Speed-up: the reference's {cost} time over the variant's. "
             "◆ marks a variant on the Pareto front (no other variant is both faster and more "
             "accurate) for that error.", ""]
    head = ["variant", *settings, "wall [s]", "CPU [s]", "speed-up", "status",
            *[e["name"] for e in errors]]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|" + "---|" * len(head))
    for i, r in enumerate(records):
        errs = []
        for e in errors:
            v = r["errors"].get(e["name"])
            errs.append(_fmt(v) + (" ◆" if i in fronts[e["name"]] else ""))
        lines.append("| " + " | ".join([
            r["name"] + (" (ref.)" if r["role"] == "reference" else ""),
            *[_fmt(r["settings"].get(s)) for s in settings],
            f"{r['wall']:.1f}", f"{r['cpu']:.1f}", f"{ref[cost] / r[cost]:.2f}",
            r["status"], *errs]) + " |")
    with open(os.path.join(workdir, "results.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    _plots(spec, records, errors, fronts, workdir, cost)


def _plots(spec, records, errors, fronts, workdir, cost):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("pcdd-study: no matplotlib (the distribution's python3-matplotlib): no plots")
        return
    for e in errors:
        pts = [(i, r[cost], r["errors"].get(e["name"])) for i, r in enumerate(records)
               if r["status"] == "ok" and r["role"] != "noise" and isinstance(r["errors"].get(e["name"]), (int, float))
               and math.isfinite(r["errors"].get(e["name"]))]
        if not pts:
            continue
        positive = [v for _, _, v in pts if v > 0]
        floor = (min(positive) / 10) if positive else 1e-16
        fig, ax = plt.subplots(figsize=(7, 4.6))
        for i, wall, v in pts:
            r = records[i]
            y = v if v > 0 else floor
            on = i in fronts[e["name"]]
            marker = "*" if r["role"] == "reference" else ("D" if on else "o")
            ax.plot(wall, y, marker, color="C3" if on else "C0", ms=11 if marker == "*" else 6)
            label = r["name"] + (" (reference)" if r["role"] == "reference" and r["name"] != "reference" else "")
            ax.annotate(label, (wall, y), textcoords="offset points", xytext=(4, 3), fontsize=7)
        front = sorted((records[i][cost], max(records[i]["errors"][e["name"]], floor))
                       for i in fronts[e["name"]])
        if front:
            ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="C3",
                    lw=1, label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        if not positive or floor < min(v for _, _, v in pts if v > 0):
            ax.axhline(floor, color="0.7", lw=0.5, ls=":")
            ax.text(ax.get_xlim()[0], floor, " 0", va="bottom", fontsize=7, color="0.4")
        ax.set_xlabel(f"{'wall' if cost == 'wall' else 'CPU'} time [s]")
        ax.set_ylabel(f"{e['name']} ({e['kind']})")
        ax.set_title(f"{spec.get('title', 'study')}: {e['name']}", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        safe = "".join(c if c.isalnum() or c in "-_" else "_" for c in e["name"])
        fig.savefig(os.path.join(workdir, f"{safe}.png"), dpi=110)
        plt.close(fig)
