#!/usr/bin/env python3
"""fix riser/feed resumed at another step number with another DEM step (in.riser_feed_resume):
leg 1 runs 3000 steps of 1 us (3 ms) and writes a restart file; leg 2 reads it, doubles the
DEM step and resets the step number to 1500 (the same 3 ms), then runs 3000 steps of 2 us.
Checks (the time and the counts are exact; the feed must keep working after the reset):
  * leg 2 removes and re-feeds particles (before the fix the check step left from leg 1,
    step 3050, was never reached: no check, and the particles left the box for good);
  * in the system + waiting = 750 at every output of both legs;
  * the flux file keeps leg 1's lines unchanged and continues at t = 3 ms + k x 25 x 2 us
    (the saved time on the reset step), its counts summing to the removed total.
usage: feed_resume_check.py PCDD_LIGGGHTS INPUTS WORKDIR"""
import os
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402
from pcdd.checks import fail  # noqa: E402
from pcdd.liggghts import thermo_blocks  # noqa: E402

LMP, INPUTS, WORK = positional(__doc__, "PCDD_LIGGGHTS", "INPUTS", "WORKDIR")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
N0, NSTEPS1, DT1, DT2, EVERY1, EVERY2 = 750, 3000, 1e-6, 2e-6, 50, 25


def leg(n):
    cmd = [LMP, "-in", os.path.join(INPUTS, "in.riser_feed_resume"), "-log", f"log.leg{n}",
           "-var", "leg", str(n), "-var", "nsteps1", str(NSTEPS1), "-var", "every1", str(EVERY1),
           "-var", "every2", str(EVERY2), "-var", "dt2", repr(DT2), "-var", "fluxfile", "flux.dat",
           "-var", "nsteps2start", str(NSTEPS1 // 2)]
    r = subprocess.run(["timeout", "120"] + cmd, cwd=WORK, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, errors="replace")
    if r.returncode != 0:
        print(r.stdout[-3000:])
        fail(f"leg {n}: pcdd-liggghts exited with {r.returncode}")
    rows = thermo_blocks(os.path.join(WORK, f"log.leg{n}"))[0].rows()
    for r in rows:
        if r["Atoms"] + r["feed[3]"] != N0:
            fail(f"leg {n}, step {r['Step']:.0f}: {r['Atoms']:.0f} in system + {r['feed[3]']:.0f} "
                 f"waiting != {N0}")
    return rows


def flux_lines():
    return [l for l in open(os.path.join(WORK, "flux.dat")) if not l.startswith("#")]


rows1 = leg(1)
lines1 = flux_lines()
rows2 = leg(2)
lines2 = flux_lines()
removed1, removed2 = rows1[-1]["feed[1]"], rows2[-1]["feed[1]"]
print(f"leg 1: {removed1:.0f} removed; leg 2 (DEM step x2, step reset {NSTEPS1} -> "
      f"{NSTEPS1 // 2}): {removed2 - removed1:.0f} more; in system + waiting = {N0} at all "
      f"{len(rows1) + len(rows2)} outputs")
if removed2 - removed1 < 100:
    fail("leg 2 removed (almost) no particles: the feed did not check after the step reset")
if lines2[:len(lines1)] != lines1:
    fail("leg 1's flux lines changed")
new = [list(map(float, l.split())) for l in lines2[len(lines1):]]
t1 = NSTEPS1 * DT1
want = [t1 + (k + 1) * EVERY2 * DT2 for k in range(NSTEPS1 // EVERY2)]
if len(new) != len(want):
    fail(f"leg 2 wrote {len(new)} flux lines, expected {len(want)}")
worst = max(abs(r[0] - w) for r, w in zip(new, want))
print(f"leg 2's flux lines: t = {new[0][0]:.10g} .. {new[-1][0]:.10g} s, largest |t - (3 ms + "
      f"k 50 us)| = {worst:.1e} s")
if worst > 1e-12:
    fail("leg 2's flux-file times do not continue from the saved time")
counted = sum(float(l.split()[1]) for l in lines2)
if counted != removed2:
    fail(f"the flux file counts {counted:.0f} particles, the fix removed {removed2:.0f}")
print("PASS")
