#!/usr/bin/python3
"""Observables of a microRiser run for tools/study (run in the run's folder; prints JSON).

The window is the run itself: from its start (a saved state, report/settings.dat start_time)
to its end. From the dumps after the start (post/riser_*.dump) and the flux file:
  cost_wall, cost_cpu   the coupled run's wall and CPU time (report/run_time.dat: without
                        set-up and report)
  outlet_flux           solids mass out of the top over the window / (area x window) [kg/(m2 s)]
  vy_mean               mean particle vertical velocity over the dumps [m/s]
  axial_porosity        porosity in 16 bands of 2.5 mm from the particle count (disc area
                        fraction, 3D-equivalent: doc/design.md §1.4), mean over the dumps: no kernel
  dp_inlet              mean inlet pressure over the window [Pa] (probe runs; outlet p = 0)
  downward_fraction     back-mixing: the fraction of particle samples (particles x dumps) moving
                        down (v_y < 0)
  wall_vy_mean          mean v_y of the particles within 2 d of a side wall [m/s]
  inventory             mean particle count in the column over the dumps
  bottom_solids         solids fraction (1 - axial porosity) of the lowest 5 mm
  slip_mean             the riser's slip velocity U/eps - v_y: the inlet's superficial velocity
                        U (0/U) over the column's mean porosity, less the mean particle v_y [m/s]
  residence_mean, residence_cv   the transits bottom -> top inside the window: a particle's
                        re-feed is a drop of more than 30 mm between two dumps (or its return
                        after an absence, a rule that makes it wait); a transit is the time from
                        its first dump after one re-feed to its last dump before the next
                        (resolution: the dump interval); mean [s] and coefficient of variation
  transits              how many transits that is
  held_fraction         fraction of the particles present at the first dump that never leave
                        within the window (held up: at walls, in the bottom); one absent from
                        the last dump has left (waiting to be fed)
  clusters_mean         mean count of dense regions (eps < 0.85, pcdd-riser-stats on the dumps)
                        per dump; also eps_wall_centre (r/R = -0.95, -0.05, 0.05, 0.95 at
                        15.125 mm) and radial_porosity (r/R = -0.9 ... 0.9), time averages
  eps_rms_error, eps_max_error   with PCDD_RISER_PROBE=1: the porosity the drag law held at the
                        dump (f_eps / f_epsw) against the reference kernel's fresh one (epsref:
                        h = 2.5 d, evaluated at that step) on the same positions, relative, RMS
                        and max over particles and dumps (kernel porosity runs only)
"""
import glob
import json
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "python"),
                os.path.join(os.environ.get("PCDD_REPO", "."), "python")]  # in the tree, or a copy's
from pcdd.liggghts import read_frame  # noqa: E402
from pcdd.tables import read_table  # noqa: E402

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
        frame = read_frame(path)
        out.append((frame.step, frame.columns, frame.floats()))
    return sorted(out)


def transport(frames, dem_dt):
    """Back-mixing, wall velocity, inventory and the transits (see the module's comment)."""
    down = n = 0
    wall_sum, wall_n = 0.0, 0
    last = {}      # id -> (time, y) of its last dump
    start = {}     # id -> time of its first dump after a re-feed (None: before the first)
    transits = []
    first_ids = None
    last_ids = set()
    left_ids = set()
    dt_dump = None
    times = [step * dem_dt for step, _, _ in frames]
    if len(times) > 1:
        dt_dump = min(b - a for a, b in zip(times, times[1:]))
    for (step, cols, rows), t in zip(frames, times):
        c = {name: i for i, name in enumerate(cols)}
        ids_now = set()
        for r in rows:
            pid, x, y, vy = int(r[c["id"]]), r[c["x"]], r[c["y"]], r[c["vy"]]
            ids_now.add(pid)
            n += 1
            down += vy < 0
            if x < 2 * D or x > W - 2 * D:
                wall_sum += vy
                wall_n += 1
            prev = last.get(pid)
            refed = prev is not None and (prev[1] - y > 30e-3 or t - prev[0] > 1.5 * dt_dump)
            if refed:
                left_ids.add(pid)
                if start.get(pid) is not None:
                    transits.append(prev[0] - start[pid])
                start[pid] = t
            elif prev is None:
                start[pid] = None if first_ids is None else t
            last[pid] = (t, y)
        if first_ids is None:
            first_ids = ids_now
        last_ids = ids_now
    # A particle absent from the last dump has left too (a rule that makes it wait).
    left_ids |= first_ids - last_ids
    out = {"downward_fraction": down / n, "inventory": n / len(frames)}
    if wall_n:
        out["wall_vy_mean"] = wall_sum / wall_n
    out["transits"] = len(transits)
    if transits:
        mean = sum(transits) / len(transits)
        var = sum((x - mean) ** 2 for x in transits) / len(transits)
        out["residence_mean"] = mean
        out["residence_cv"] = math.sqrt(var) / mean
    if first_ids:
        out["held_fraction"] = len(first_ids - left_ids) / len(first_ids)
    return out


def riser_stats(frames, dem_dt, t0):
    """Dense regions and the radial profile from pcdd-riser-stats on the window's dumps (the
    program of the tutorial's report: $PCDD_RISER_STATS_BIN, or the build of $PCDD_BUILD_DIR or
    $PCDD_REPO); nothing when it is not found."""
    repo = os.environ.get("PCDD_REPO", os.path.join(os.path.dirname(__file__), "..", "..", ".."))
    build = os.environ.get("PCDD_BUILD_DIR", "build")
    if not os.path.isabs(build):
        build = os.path.join(repo, build)
    exe = os.environ.get("PCDD_RISER_STATS_BIN", os.path.join(build, "apps", "pcdd-riser-stats"))
    if not os.access(exe, os.X_OK):
        return {}
    paths = sorted(glob.glob("post/riser_*.dump"))
    with tempfile.TemporaryDirectory() as out:
        r = subprocess.run([exe, "--dt", repr(dem_dt), "--t-start", repr(t0 + 0.5 * dem_dt),
                            "--out", out] + paths, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            raise SystemExit(f"observables: {exe} failed: {r.stdout[-400:]}")

        def table(name):
            return read_table(os.path.join(out, name))

        clusters = [row[1] for row in table("clusters.dat") if row[0] > t0 + 0.5 * dem_dt]
        walls = [row[1:] for row in table("wall_centre.dat") if row[0] > t0 + 0.5 * dem_dt]
        radial = table("radial_profile.dat")
    res = {}
    if clusters:
        res["clusters_mean"] = sum(clusters) / len(clusters)
    if walls:
        res["eps_wall_centre"] = [sum(w[k] for w in walls) / len(walls) for k in range(4)]
    res["radial_porosity"] = [row[1] for row in radial]
    return res


def main():
    s = settings()
    t0, dem_dt = float(s["start_time"]), float(s["dem_dt"])
    start_step = round(t0 / dem_dt)
    obs = {}
    t_end, wall, cpu = map(float, open("report/run_time.dat").read().split())
    obs["cost_wall"], obs["cost_cpu"] = wall, cpu
    text = open("post/outlet_flux.dat").read()
    area = float(re.search(r"cross-section ([0-9.eE+-]+)", text).group(1))
    rows = read_table("post/outlet_flux.dat")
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
    obs.update(transport(frames, dem_dt))
    obs.update(riser_stats(frames, dem_dt, t0))
    area2d = W * (H / nb) * len(frames)
    obs["axial_porosity"] = [1 - 2 / math.sqrt(math.pi * math.sqrt(3)) * (a / area2d) ** 1.5 for a in band]
    obs["bottom_solids"] = 1 - 0.5 * (obs["axial_porosity"][0] + obs["axial_porosity"][1])
    u_in = float(re.search(r"inlet\s*\{[^}]*uniform\s*\(\s*\S+\s+(\S+)", open("0/U").read()).group(1))
    eps_mean = sum(obs["axial_porosity"]) / nb
    obs["slip_mean"] = u_in / eps_mean - obs["vy_mean"]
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
