#!/usr/bin/env python3
"""fix riser/feed: particles that leave through the outlet come back at the bottom.
Checks, on a run where most particles leave (in.riser_feed):
  * conservation, exactly: particles in the system + waiting = the initial 750 at every output;
  * the outlet flux file: its particle counts sum to the removed count, its masses to the
    removed count times the particle mass rho pi d^3 / 6, and each flux = mass / (area * span);
  * tags stay unique (the final dump has each id once) and every particle is inside the box.
  * coupled (with fix coupling/pcdd and uniform_gas_peer, gas rising at 3 m/s): the gas
    receives minus the drag impulse applied, although particles leave during coupling steps.
usage: feed_check.py MODE PCDD_LIGGGHTS INPUTS WORKDIR [PEER]   (MODE: serial | waiting-mpi | coupled)"""
import atexit
import math
import os
import shutil
import subprocess
import sys
import tempfile
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402
from pcdd.checks import fail  # noqa: E402
from pcdd.liggghts import read_frame, thermo_blocks  # noqa: E402

MODE, LMP, INPUTS, WORK, PEER = positional(__doc__, "MODE", "PCDD_LIGGGHTS", "INPUTS", "WORKDIR", "PEER?")
os.makedirs(WORK, exist_ok=True)
N0, D, RHO, DT, EVERY, NSTEPS = 750, 54e-6, 930.0, 1e-6, 50, 6000
AREA = 2.5e-3 * 54e-6  # x width * slab thickness
M_P = RHO * math.pi * D ** 3 / 6


cpl, thermoextra, peer = "", "", None
if MODE in ("serial", "coupled"):
    nprocs, band, extra = 1, ("0.2e-3", "1.0e-3"), ""
elif MODE == "waiting-mpi":
    # A 10 um thin feed band and 2 attempts per particle: most rows of 25 do not fit at once,
    # so particles wait in the queue; and the outlet and the feed band lie on different ranks.
    nprocs, band, extra = 2, ("0.2e-3", "0.21e-3"), "attempts 2"
else:
    fail("unknown mode " + MODE)
if MODE == "coupled":
    sockdir = tempfile.mkdtemp(prefix="pcdd-feed-")
    atexit.register(shutil.rmtree, sockdir, True)
    sock = os.path.join(sockdir, "gas.sock")
    peer_out = open(os.path.join(WORK, "peer.out"), "w")
    peer = subprocess.Popen([PEER, "--endpoint", "unix:" + sock, "--dt-cfd", "1e-5",
                             "--steps", str(NSTEPS // 10), "--gas-velocity", "0", "3", "0",
                             "--connect-timeout", "20", "--read-timeout", "20", "--report",
                             os.path.join(WORK, "peer.report")],
                            stdout=peer_out, stderr=subprocess.STDOUT)
    cpl = f"fix cpl all coupling/pcdd transport socket endpoint unix:{sock} read_timeout 20"
    thermoextra = "f_cpl[1] f_cpl[2] f_cpl[3] f_cpl[4]"
cmd = [LMP, "-in", os.path.join(INPUTS, "in.riser_feed"), "-log", "log.feed", "-var", "nsteps",
       str(NSTEPS), "-var", "every", str(EVERY), "-var", "fluxfile", "flux.dat", "-var", "feedlo",
       band[0], "-var", "feedhi", band[1], "-var", "feedextra", extra, "-var", "cpl", cpl,
       "-var", "thermoextra", thermoextra]
if nprocs > 1:
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
proc = subprocess.run(["timeout", "120"] + cmd, cwd=WORK, stdout=subprocess.PIPE,
                      stderr=subprocess.STDOUT, text=True, errors="replace")
if peer:
    try:
        peer_rc = peer.wait(timeout=30)
    except subprocess.TimeoutExpired:
        peer.kill()
        fail("the peer did not exit")
    if peer_rc != 0:
        print(open(os.path.join(WORK, "peer.out")).read()[-2000:])
        fail(f"uniform_gas_peer exited with {peer_rc}")
if proc.returncode != 0:
    print(proc.stdout[-3000:])
    fail(f"pcdd-liggghts exited with {proc.returncode}")
if nprocs > 1 and "1 by 2 by 1" not in proc.stdout:
    fail("expected the box split in y over 2 ranks (outlet and feed band on different ranks)")

rows = thermo_blocks(os.path.join(WORK, "log.feed"))[0].rows()
max_waiting = 0
for r in rows:
    if r["Atoms"] + r["feed[3]"] != N0 or r["feed[5]"] != N0:
        fail(f"step {r['Step']:.0f}: {r['Atoms']:.0f} in system + {r['feed[3]']:.0f} waiting != {N0}")
    if r["feed[1]"] != r["feed[2]"] + r["feed[3]"]:
        fail(f"step {r['Step']:.0f}: removed != fed + waiting")
    max_waiting = max(max_waiting, r["feed[3]"])
last = rows[-1]
removed, mass_removed = last["feed[1]"], last["feed[4]"]
print(f"{removed:.0f} particles left through the outlet ({N0} in the riser), {last['feed[2]']:.0f} "
      f"fed back, up to {max_waiting:.0f} waiting; in system + waiting = {N0} at all "
      f"{len(rows)} outputs")
if removed < N0:
    fail("fewer particles left than were in the riser: the test does not exercise the feed")
if MODE == "waiting-mpi" and max_waiting == 0:
    fail("no particle ever waited: the queue was not exercised")

count_sum = mass_sum = 0.0
prev_t = 0.0
for line in open(os.path.join(WORK, "flux.dat")):
    if line.startswith("#"):
        continue
    t, n, m, flux, _ = map(float, line.split())
    count_sum += n
    mass_sum += m
    expected = m / (AREA * (t - prev_t))
    if abs(flux - expected) > 1e-12 * max(expected, 1e-300):
        fail(f"t = {t}: flux {flux} != mass / (area * span) = {expected}")
    if abs((t - prev_t) - EVERY * DT) > 1e-12:
        fail(f"t = {t}: output interval {t - prev_t} s, expected {EVERY * DT} s")
    prev_t = t
err_m = abs(mass_sum - removed * M_P) / (removed * M_P)
print(f"flux file: {count_sum:.0f} particles, {mass_sum:.10g} kg out; removed x rho pi d^3/6 = "
      f"{removed * M_P:.10g} kg (relative difference {err_m:.1e})")
if count_sum != removed:
    fail("the flux file's particle counts do not sum to the removed count")
if err_m > 1e-12 or abs(mass_sum - mass_removed) > 1e-12 * mass_removed:
    fail("the flux file's masses do not sum to the removed mass")

final = read_frame(os.path.join(WORK, "final.dump"), -1).rows
ids = [int(r[0]) for r in final]
if len(ids) != last["Atoms"] or len(set(ids)) != len(ids) or max(ids) > N0:
    fail(f"final dump: {len(ids)} particles, {len(set(ids))} distinct ids (max {max(ids)})")
for row in final:
    _, x, y, z, r = map(float, row)
    if not (0 <= x <= 2.5e-3 and 0 <= y <= 5e-3):
        fail(f"particle outside the box at {x} {y} {z}")
if MODE == "coupled":
    gas = [float(w) for l in open(os.path.join(WORK, "peer.report"))
           if l.startswith("gas_momentum_received") for w in l.split()[1:]]
    applied = [last[f"cpl[{k}]"] for k in (1, 2, 3)]
    err = max(abs(g + a) for g, a in zip(gas, applied)) / max(abs(a) for a in applied)
    # Both sides sum ~10^7 per-particle impulses of one sign, in different orders: round-off
    # ~ sqrt(10^7) * 1.1e-16 = 3e-13 relative. One particle's impulse over one coupling step is
    # ~2e-6 of the total (7.4e-8 N s over 600 steps and ~750 particles), so 1e-11 still detects
    # a single lost contribution (a particle removed during a step whose impulse is not sent).
    print(f"drag impulse applied {applied} N s, gas received {gas} N s: relative difference "
          f"{err:.1e} (limit 1e-11) with {removed:.0f} particles removed during coupling steps")
    if last["cpl[4]"] != NSTEPS // 10:
        fail(f"{last['cpl[4]']} coupling steps, expected {NSTEPS // 10}")
    if err > 1e-11:
        fail("the gas did not receive minus the drag impulse applied to the particles")
print("PASS")
