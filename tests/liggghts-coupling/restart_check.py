#!/usr/bin/env python3
"""Restart equality of fix coupling/pcdd (inputs/in.restart_bed: 64 colliding particles with
friction and tangential history, gravity, a uniform gas): `run 800` in one process against
`run 400` + write_restart and, in a second process, read_restart + `run 400`. The final
positions, velocities and angular velocities (dump, %.17g) and the fix's totals (f_cpl[1..4])
must be bitwise equal. A restart written inside a coupling step must warn on both sides of it.
Variant damped (last argument): lattice spacing 57 um, so that 3 damped contacts (restitution 0.9,
tangential history) are active at step 400, where the run is split: the forces and torques of
the first half kick of step 401 depend on the half-step velocities, which only the fix's
per-atom restart values give (LIGGGHTS' setup recomputes them at the full-step velocity;
without them 7 of the 64 particles end different). The resumed part does a `run 0` first (it
must leave the stored values to the next run); and a resumed part with particle 1 given another
velocity after read_restart must use the stored values for the other 63 only.

usage: restart_check.py socket PCDD_LIGGGHTS PEER INPUTS WORKDIR [damped]
       restart_check.py inprocess IN_PROCESS_GAS INPUTS WORKDIR [damped]"""
import argparse
import os

from coupled_runs import (fail, finish_peer, lammps_args, run, start_peer, thermo_lines)
from pcdd.liggghts import dump_frames  # noqa: E402  (python/ is on the path through coupled_runs)

_ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
_transport = _ap.add_subparsers(dest="transport", required=True, metavar="TRANSPORT")
_socket = _transport.add_parser("socket", help="pcdd-liggghts against the peer over a socket")
_inprocess = _transport.add_parser("inprocess", help="the in-process gas program runs the DEM")
for _p, _first in ((_socket, ["PCDD_LIGGGHTS", "PEER"]), (_inprocess, ["IN_PROCESS_GAS"])):
    for _name in _first + ["INPUTS", "WORKDIR"]:
        _p.add_argument(_name)
    _p.add_argument("variant", nargs="?", choices=["damped"], help="damped contacts at the restart step")
_a = _ap.parse_args()
TRANSPORT, INPUTS, WORK = _a.transport, _a.INPUTS, _a.WORKDIR
if TRANSPORT == "socket":
    LMP, PEER = _a.PCDD_LIGGGHTS, _a.PEER
else:
    GAS = _a.IN_PROCESS_GAS
DAMPED = _a.variant == "damped"
os.makedirs(WORK, exist_ok=True)
SCRIPT = os.path.join(INPUTS, "in.restart_bed")
DT, N_PER_COUPLING, N_TOTAL = 2.5e-7, 8, 800
GAS_ARGS = ["--dt-cfd", repr(DT * N_PER_COUPLING), "--gas-velocity", "0.1", "0.3", "0"]


def part(name, which, nsteps, restartfile, extra=None):
    """One process of the run: which = 0 whole, 1 first part, 2 second part; extra: more
    -var values."""
    for stale in (name + ".dump", name + ".log"):
        if os.path.exists(os.path.join(WORK, stale)):
            os.remove(os.path.join(WORK, stale))
    v = dict(part=which, nsteps=nsteps, nlast=N_TOTAL, restartfile=restartfile,
             dumpfile=name + ".dump")
    if DAMPED:
        v.update(spacing="57e-6", restitution="0.9", zerorun=1 if which == 2 else 0)
    v.update(extra or {})
    if TRANSPORT == "socket":
        peer, ep = start_peer(PEER, WORK, name, GAS_ARGS + ["--steps", str(-(-nsteps // N_PER_COUPLING))])
        v["endpoint"] = ep
        rc, _, out = run([LMP] + lammps_args(SCRIPT, name + ".log", v), WORK, name)
        prc, pout = finish_peer(peer, WORK, name)
        if prc != 0:
            print(pout[-2000:])
            fail(f"{name}: uniform_gas_peer exited with {prc}")
    else:
        v.update(inprocess=1, endpoint="none")
        rc, _, out = run([GAS] + GAS_ARGS + ["--"] + lammps_args(SCRIPT, name + ".log", v), WORK, name)
    if rc != 0:
        print(out[-3000:])
        fail(f"{name}: exit status {rc}")
    return out


def final_state(name):
    """The dump snapshot of the last step: list of lines (id type x y z vx vy vz omega)."""
    last = dump_frames(os.path.join(WORK, name + ".dump"))[-1]
    if last.step != N_TOTAL:
        fail(f"{name}.dump: last snapshot at step {last.step}, expected {N_TOTAL}")
    return [" ".join(row) for row in last.rows]


def compare(label, a, b):
    state_a, state_b = final_state(a), final_state(b)
    cpl_a, cpl_b = thermo_lines(WORK, a)[0][-1], thermo_lines(WORK, b)[0][-1]
    diff = [(x, y) for x, y in zip(state_a, state_b) if x != y]
    moving = sum(1 for l in state_a if any(float(w) != 0.0 for w in l.split()[8:11]))
    print(f"{label}: {len(state_a)} particles ({moving} rotating: they collided), "
          f"{len(diff)} differ in x, v or omega; last thermo line\n  {cpl_a}\n  {cpl_b}")
    if len(state_a) != 64 or len(state_a) != len(state_b):
        fail("particle counts differ from 64")
    if moving == 0:
        fail("no particle rotates: the run has no frictional contacts, the test would be weak")
    return not diff and cpl_a == cpl_b


part("whole", 0, N_TOTAL, "unused.restart")
part("first", 1, N_TOTAL // 2, "bed.restart")
out = part("second", 2, N_TOTAL // 2, "bed.restart")
contacts = thermo_lines(WORK, "first")[1][-1]["ncontact"]
restored = [l for l in out.splitlines() if "forces and torques stored in the restart file" in l]
print(f"contacts at step {N_TOTAL // 2}: {contacts:g}; {restored[:1]}")
if DAMPED and contacts == 0:
    fail("no contact at the restart step: the damped test would not test the stored forces")
if not compare("run 800 vs run 400 + write_restart | read_restart + run 400", "whole", "second"):
    fail("the restarted run is not bitwise the uninterrupted one")
if DAMPED and not restored:
    fail("the resumed run does not report using the stored forces and torques")

if DAMPED:
    # A particle given another velocity after read_restart keeps the forces of the setup: the
    # other 63 use the stored ones.
    out = part("changed", 2, N_TOTAL // 2, "bed.restart", {"changeatom": 1})
    used = [l for l in out.splitlines() if "forces and torques stored in the restart file" in l]
    print(f"particle 1 given another velocity: {used[:1]}")
    if not used or " for 63 of 64 particles" not in used[0]:
        fail("after changing one particle's velocity, 63 of 64 particles must use the stored forces")

if TRANSPORT == "socket" and DAMPED:
    # A damaged restart (issue 13): the fix's global record (checked: magic, version, size,
    # FNV-1a 64) and its per-atom records (a check of the tag and the values) — one flipped
    # byte in either, or in the record's size field, stops the resumed run with an ERROR naming
    # the fix; it never runs on with other forces.
    import struct
    blob = open(os.path.join(WORK, "bed.restart"), "rb").read()
    header = struct.pack("<4sIQ", b"PCDR", 3, 64)  # layout 3: 8 doubles
    at = blob.find(header)
    atom_at = blob.find(struct.pack("<dd", 18.0, 1.0))  # {length 18, stored 1, F_o ...}
    if at < 0 or blob.find(header, at + 1) >= 0 or atom_at < 0:
        fail("bed.restart: expected one checked record of fix coupling/pcdd (layout 3) and "
             "per-atom records of 18 values with stored forces")
    for label, offset, mask, expected in [
            ("payload byte", at + 24 + 8 + 5, 0x01, "its restart data are damaged"),
            ("size field", at + 8, 0x10, "its restart data are damaged"),
            ("per-atom force byte", atom_at + 16 + 2, 0x01, "fails its check")]:
        b = bytearray(blob)
        b[offset] ^= mask
        path = os.path.join(WORK, label.replace(" ", "_") + ".restart")
        open(path, "wb").write(bytes(b))
        v = dict(part=2, nsteps=N_TOTAL // 2, nlast=N_TOTAL, restartfile=path, dumpfile="damaged.dump",
                 spacing="57e-6", restitution="0.9", zerorun=1)
        peer, ep = start_peer(PEER, WORK, "damaged", GAS_ARGS + ["--steps", str(N_TOTAL // 2 // N_PER_COUPLING)])
        v["endpoint"] = ep
        rc, _, out = run([LMP] + lammps_args(SCRIPT, "damaged.log", v), WORK, "damaged")
        peer.kill()  # the DEM stopped before it connected: no need to wait for its time-out
        peer.wait()
        err = [l for l in out.splitlines() if "ERROR" in l]
        print(f"damaged restart, {label}: exit {rc}: {err[:1]}")
        if rc == 0 or not err or "fix coupling/pcdd" not in err[0] or expected not in err[0]:
            fail(f"a restart with a flipped {label} must stop with an ERROR of fix coupling/pcdd "
                 f"saying '{expected}'")

if TRANSPORT == "socket":
    # The rule: restarts at coupling-step boundaries. 404 steps = 50.5 coupling steps: warned
    # when written and when read.
    out1 = part("mid_first", 1, 404, "mid.restart")
    out2 = part("mid_second", 2, 392, "mid.restart")
    w1 = [l for l in out1.splitlines() if "restart file written inside a coupling step" in l]
    w2 = [l for l in out2.splitlines() if "the restart file was written inside a coupling step" in l]
    print(f"restart after 404 steps (inside a coupling step): {w1[:1]} / {w2[:1]}")
    if not w1 or not w2:
        fail("a restart inside a coupling step must warn when written and when read")
print("PASS")
