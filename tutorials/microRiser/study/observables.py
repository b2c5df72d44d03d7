#!/usr/bin/python3
"""Observables of a microRiser run for tools/study (run in the run's folder; prints JSON).

The window is the run itself: from its start (a saved state, report/settings.dat start_time)
to its end. From the dumps after the start (post/riser_*.dump) and the flux file:
  cost_wall, cost_cpu   the coupled run's wall and CPU time (report/run_time.dat: without
                        set-up and report)
  outlet_flux           solids mass out of the top over the window / (area x window) [kg/(m2 s)]
  vy_mean               mean particle vertical velocity over the dumps [m/s]
  axial_porosity        porosity in 16 bands of 2.5 mm from the particle count (disc area
                        fraction, 3D-equivalent: DESIGN 1.3), mean over the dumps: no kernel
  dp_inlet              mean inlet pressure over the window [Pa] (probe runs; outlet p = 0)
  eps_rms_error, eps_max_error   with PCDD_RISER_PROBE=1: the porosity the drag law held at the
                        dump (f_eps / f_epsw) against the reference kernel's fresh one (epsref:
                        h = 2.5 d, evaluated at that step) on the same positions, relative, RMS
                        and max over particles and dumps (kernel porosity runs only)
"""
import glob
import json
import math
import re

W, H, D, RHO_P, RHO_G = 2.5e-3, 40e-3, 54e-6, 930.0, 1.28


def settings():
    out = {}
    for line in open("report/settings.dat"):
        k, v = line.split()
        out[k] = v
    return out


def dumps():
    """(step, columns, rows) of each dump, in step order."""
    out = []
    for path in glob.glob("post/riser_*.dump"):
        with open(path) as f:
            lines = f.read().split("\n")
        step = int(lines[1])
        i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
        cols = lines[i].split()[2:]
        rows = [list(map(float, l.split())) for l in lines[i + 1:] if l.strip()]
        out.append((step, cols, rows))
    return sorted(out)


def main():
    s = settings()
    t0, dem_dt = float(s["start_time"]), float(s["dem_dt"])
    start_step = round(t0 / dem_dt)
    obs = {}
    t_end, wall, cpu = map(float, open("report/run_time.dat").read().split())
    obs["cost_wall"], obs["cost_cpu"] = wall, cpu
    text = open("post/outlet_flux.dat").read()
    area = float(re.search(r"cross-section ([0-9.eE+-]+)", text).group(1))
    rows = [list(map(float, l.split())) for l in text.split("\n") if l.strip() and not l.startswith("#")]
    mass = sum(r[2] for r in rows if r[0] > t0 + 0.5 * dem_dt)
    obs["outlet_flux"] = mass / (area * t_end)

    frames = [f for f in dumps() if f[0] > start_step]
    if not frames:
        raise SystemExit("observables: no particle dump after the start (PCDD_RISER_DUMP_EVERY)")
    nb = 16
    vy_sum, vy_n = 0.0, 0
    band = [0.0] * nb
    sq, big, m = 0.0, 0.0, 0
    kernel = s["porosity"] == "kernel"
    for step, cols, rows in frames:
        c = {n: i for i, n in enumerate(cols)}
        eps_col = next((n for n in cols if n in ("f_eps", "f_epsw")), None)
        for r in rows:
            vy_sum += r[c["vy"]]
            vy_n += 1
            b = min(nb - 1, max(0, int(r[c["y"]] / (H / nb))))
            band[b] += math.pi * r[c["radius"]] ** 2
            if kernel and "f_epsref" in c and eps_col:
                ref = r[c["f_epsref"]]
                e = abs(r[c[eps_col]] - ref) / ref
                sq += e * e
                big = max(big, e)
                m += 1
    obs["vy_mean"] = vy_sum / vy_n
    area2d = W * (H / nb) * len(frames)
    obs["axial_porosity"] = [1 - 2 / math.sqrt(math.pi * math.sqrt(3)) * (a / area2d) ** 1.5 for a in band]
    if m and s.get("probe") == "1":
        obs["eps_rms_error"] = math.sqrt(sq / m)
        obs["eps_max_error"] = big
    files = glob.glob("postProcessing/inletP/*/surfaceFieldValue.dat")
    if files:
        vals = []
        for path in files:
            for line in open(path):
                if line.strip() and not line.startswith("#"):
                    t, p = map(float, line.split()[:2])
                    if t > t0 + 1e-12:
                        vals.append(p)
        if vals:
            obs["dp_inlet"] = RHO_G * sum(vals) / len(vals)
    print(json.dumps(obs))


if __name__ == "__main__":
    main()
