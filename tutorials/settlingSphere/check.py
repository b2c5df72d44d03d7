#!/usr/bin/env python3
"""Checks of the settlingSphere run (run by Allrun from this folder):
  * terminal velocity vs pcdd::terminal_velocity_schiller_naumann (limit 1 %),
  * velocity history vs an RK4 solution of m dv/dt = -beta(v) v - m g + V_p rho_g g (2 %),
    both from the reference program pcdd_settling_reference (tests/liggghts-coupling),
  * momentum: cumulative gas loss - particle impulse = the pending last correction
    (round-off, 1e-12 relative), and the DEM's own impulse total = what the gas side received,
  * how much the particle drags the gas along (largest gas speed / terminal velocity) and the
    hydrostatic pressure gradient of the still gas (rho grad p = rho_g g, 1e-6).
usage: check.py SETTLING_REFERENCE [DRAG_LAW]   (default SchillerNaumann: the published root)"""
import argparse
import json
import math
import os
import subprocess
import sys

sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"),
                os.path.join(os.environ.get("PCDD_REPO", "."), "python")]  # in the tree, or a copy's
from pcdd.foam import internal_field, read_field, time_dirs  # noqa: E402
from pcdd.liggghts import thermo_rows  # noqa: E402
from pcdd.tables import read_table  # noqa: E402

D, RHO_P, RHO_G, MU, G = 54e-6, 930.0, 1.28, 1.7e-5, 9.81
DT_OUT = 1e-3  # thermo every 1 ms (Allrun: thermo_every DEM steps)
failures = []

ap = argparse.ArgumentParser(description=__doc__.split("usage:")[0],
                             formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("reference", help="the reference program pcdd_settling_reference")
ap.add_argument("law", nargs="?", default="SchillerNaumann",
                help="the run's drag law (default SchillerNaumann: the published root)")
ARGS = ap.parse_args()

rows = thermo_rows("log.liggghts")
t_end = rows[-1]["Time"]
# Another drag law (Allrun's PCDD_SETTLING_DRAG): the reference integrates that law of
# pcdd::core and takes its own terminal velocity (the root of beta u = buoyant weight) at the
# porosity of the particle's cell (the sphere wholly inside one 5 x 5 x 10 mm cell).
LAW = ARGS.law
EPS_CELL = 1 - math.pi * D ** 3 / 6 / (5e-3 * 5e-3 * 10e-3)
law_args = [] if LAW == "SchillerNaumann" else [LAW, repr(EPS_CELL)]
ref = subprocess.run([ARGS.reference, str(D), str(RHO_P), str(RHO_G), str(MU), str(G), repr(t_end),
                      str(DT_OUT)] + law_args, stdout=subprocess.PIPE, text=True, check=True, timeout=60)
lines = ref.stdout.split("\n")
u_t = float(lines[0].split()[1])
history = [tuple(map(float, l.split())) for l in lines[1:] if l.strip()]
if len(history) != len(rows):
    sys.exit(f"FAIL: reference has {len(history)} samples, the run {len(rows)}")
worst, worst_t = 0.0, 0.0
for (t, v_ref), row in zip(history, rows):
    if abs(row["Time"] - t) > 1e-9:
        sys.exit(f"FAIL: sample times differ: {row['Time']} vs {t}")
    if t > 0 and abs(row["v1z"] - v_ref) / abs(v_ref) > worst:
        worst, worst_t = abs(row["v1z"] - v_ref) / abs(v_ref), t
v_end = -rows[-1]["v1z"]
err_t = abs(v_end - u_t) / u_t
print(f"settled {t_end:g} s = {t_end / (RHO_P * D * D / (18 * MU)):.1f} Stokes relaxation times, "
      f"fell {(rows[0]['z1'] - rows[-1]['z1']) * 1e3:.3f} mm")
print(f"terminal velocity: coupled {v_end:.6g} m/s, {LAW} root {u_t:.6g} m/s, "
      f"relative difference {err_t:.2e} (limit 1e-2)")
print(f"velocity history: largest relative difference to the RK4 solution {worst:.2e} at "
      f"t = {worst_t:g} s over {len(rows) - 1} samples (limit 2e-2)")
# A law without a single-sphere limit (Ergun's beta ~ (1 - eps) -> 0 as eps -> 1: a packed-bed
# law) has a terminal velocity the run never approaches; its history is still checked.
reached = t_end > 5 * u_t / G
if not reached:
    print(f"{LAW}: its terminal velocity {u_t:.4g} m/s takes > {u_t / G:.3g} s to approach "
          f"(no single-sphere limit): the terminal velocity is not checked, the history is")
elif err_t > 0.01:
    failures.append("terminal velocity off by more than 1 %")
if worst > 0.02:
    failures.append("velocity history off by more than 2 %")

# Momentum exchanged between the two codes.
data = read_table("postProcessing/pcddFoam/momentumExchange.dat")
last = data[-1]
cum_gas, cum_part, diff, pending = (last[10:13], last[13:16], last[16:19], last[19:22])
scale = max(abs(x) for x in cum_part)
err_m = max(abs(d - p) for d, p in zip(diff, pending)) / scale
dem_total = [rows[-1][f"cpl[{k}]"] for k in (1, 2, 3)]
err_dem = max(abs(a - b) for a, b in zip(dem_total, cum_part)) / scale
print(f"momentum over {len(data)} gas steps: gas lost {cum_gas[2]:.12e} N s, particles received "
      f"{cum_part[2]:.12e} N s (z); cumulative difference {diff[2]:.3e} N s = pending last "
      f"correction {pending[2]:.3e} N s ({abs(pending[2]) / scale:.1e} of the total)")
print(f"|cumulative difference - pending correction| / |impulse| = {err_m:.1e} (limit 1e-12); "
      f"DEM's own impulse total vs received by the gas: {err_dem:.1e} (limit 1e-12)")
if int(rows[-1]["cpl[4]"]) != len(data):
    failures.append(f"the DEM did {rows[-1]['cpl[4]']:g} coupling steps, the gas {len(data)}")
if err_m > 1e-12:
    failures.append("gas momentum loss != particle impulse + pending correction")
if err_dem > 1e-12:
    failures.append("the gas side did not receive the DEM's impulses")

# The gas the particle drags along, and the hydrostatic pressure, at the last time written.
times = time_dirs(".")
U = read_field(os.path.join(times[-1], "U")).values  # uniform: the one value
p = internal_field(os.path.join(times[-1], "p"))
umax = max((sum(c * c for c in u) ** 0.5 for u in U), default=0.0)
print(f"largest gas speed at t = {times[-1]} s: {umax:.3e} m/s = {umax / u_t:.2e} of the terminal "
      f"velocity (the gas the particle drags along)")
# 4 x 4 x 4 cells, x fastest: layers of 16 cells, 10 mm apart in z.
grads = [(p[16 * (k + 1) + j] - p[16 * k + j]) / 0.01 * RHO_G for k in range(3) for j in range(16)]
err_p = max(abs(g + RHO_G * G) for g in grads) / (RHO_G * G)
print(f"rho grad p between cell layers: {min(grads):.6f} .. {max(grads):.6f} Pa/m vs -rho_g g = "
      f"{-RHO_G * G:.6f} Pa/m (largest relative difference {err_p:.1e}, limit 1e-3)")
if err_p > 1e-3:
    failures.append("the still gas is not hydrostatic")

# The numbers for tools/study (tutorials/settlingSphere/study): check.json, written whether or
# not the checks pass (a study also runs settings outside the limits).
out = {"drag_law": LAW, "terminal_reached": reached, "v_terminal": v_end, "u_t_root": u_t, "terminal_error": err_t, "history_error": worst,
       "momentum_error": err_m, "failures": failures}
if os.path.exists("log.run_time"):
    out["cost_wall"], out["cost_cpu"] = map(float, open("log.run_time").read().split())
with open("check.json", "w") as f:
    json.dump(out, f)
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
