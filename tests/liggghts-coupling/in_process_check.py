#!/usr/bin/env python3
"""The in-process transport of fix coupling/pcdd (`transport inprocess`), run by
pcdd_in_process_gas: a program that creates LIGGGHTS itself and attaches a uniform-gas CFD side
with the physics of uniform_gas_peer (liggghts-plugin/peers/uniform_gas.hpp).

  serial-vs-socket  the same runs over the socket (pcdd-liggghts + uniform_gas_peer) and in
                    process give bitwise the same thermo output, gas momentum and final state
                    (free particles with a pressure gradient; 64 colliding particles);
  mpi               2 ranks: particle count and momentum balance conserved to round-off and
                    equal to 1 rank; particles cross ranks within coupling steps; with fix
                    riser/feed removing particles on 2 ranks the gas still receives minus
                    the applied impulse;
  no-cfd | mismatch-drag-law | advance-throws | advance-throws-one-rank
                    bad input and faults: an ERROR naming the problem, non-zero exit, no hang.

usage: in_process_check.py MODE IN_PROCESS_GAS INPUTS WORKDIR [PCDD_LIGGGHTS PEER]"""
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402

from coupled_runs import (errors, fail, finish_peer, lammps_args, report, run, start_peer,
                          thermo_lines)

MODE, GAS, INPUTS, WORK, LMP, PEER = positional(
    __doc__, "MODE", "IN_PROCESS_GAS", "INPUTS", "WORKDIR", "PCDD_LIGGGHTS?", "PEER?")
os.makedirs(WORK, exist_ok=True)
PARTICLES = os.path.join(INPUTS, "in.coupled_particles")

# Free particles (in.coupled_particles, as coupled_check.py's momentum runs): 3 sizes, a gas
# flow and a uniform pressure gradient; 1600 DEM steps = 200 coupling steps of 8.
D, RHO_P, G = 54e-6, 930.0, 9.81
DIAMETERS, GRAD_P, U_GAS = (D, 40e-6, 80e-6), (3000.0, -2000.0, 5000.0), (0.5, 0.1, 0.8)
DT, N, NSTEPS = 1e-5, 8, 1600
GAS_ARGS = ["--dt-cfd", repr(DT * N), "--drag-law", "SchillerNaumann", "--gas-velocity"] + \
    [str(c) for c in U_GAS] + ["--pressure-gradient"] + [str(c) for c in GRAD_P]


def particle_vars(**kw):
    v = dict(endpoint="none", inprocess=1, dt=DT, nsteps=NSTEPS, thermo_every=100, g=G,
             d1=DIAMETERS[0], d2=DIAMETERS[1], d3=DIAMETERS[2], rho=RHO_P, vx=-0.1, vy=0.05,
             vz=0.2, extra="", pre="", pre2="", cutoff=0.002, nsteps2=0)
    v.update(kw)
    return v


def in_process(name, variables, nprocs=1, script=PARTICLES, gas_args=GAS_ARGS, more=()):
    cmd = [GAS] + list(gas_args) + ["--report", name + ".report"] + list(more) + ["--"] + \
        lammps_args(script, name + ".log", variables)
    return run(cmd, WORK, name, nprocs)


def must_succeed(name, result):
    rc, _, out = result
    if rc != 0:
        print(out[-3000:])
        fail(f"{name}: exit status {rc}")
    return out


def socket_run(name, variables, script=PARTICLES, steps=NSTEPS // N, gas_args=GAS_ARGS):
    peer, ep = start_peer(PEER, WORK, name, list(gas_args) + ["--steps", str(steps)])
    v = dict(variables, inprocess=0, endpoint=ep)
    out = must_succeed(name, run([LMP] + lammps_args(script, name + ".log", v), WORK, name))
    prc, pout = finish_peer(peer, WORK, name)
    if prc != 0:
        print(pout[-2000:])
        fail(f"{name}: uniform_gas_peer exited with {prc}")
    return out


def serial_vs_socket():
    socket_run("socket", particle_vars())
    must_succeed("inprocess", in_process("inprocess", particle_vars()))
    a, b = thermo_lines(WORK, "socket")[0], thermo_lines(WORK, "inprocess")[0]
    ga, gb = report(WORK, "socket")["gas_momentum_received"], report(WORK, "inprocess")["gas_momentum_received"]
    same = sum(x == y for x, y in zip(a, b))
    print(f"free particles, {NSTEPS} steps: {same} of {len(a)} thermo lines (x, v, momentum, "
          f"f_cpl, all %.17g) identical; gas momentum socket {ga}, in-process {gb}")
    if len(a) != len(b) or same != len(a) or ga != gb:
        fail("the in-process run is not bitwise the socket run")

    # 64 colliding particles (inputs/in.restart_bed, whole run): the final dumps.
    bed = os.path.join(INPUTS, "in.restart_bed")
    bed_args = ["--dt-cfd", repr(2.5e-7 * 8), "--gas-velocity", "0.1", "0.3", "0"]
    v = dict(part=0, nsteps=800, nlast=800, restartfile="none")
    socket_run("bed_socket", dict(v, dumpfile="bed_socket.dump"), script=bed, steps=100,
               gas_args=bed_args)
    must_succeed("bed_inprocess", in_process("bed_inprocess", dict(v, inprocess=1, endpoint="none",
                                                                   dumpfile="bed_inprocess.dump"),
                                             script=bed, gas_args=bed_args))
    da = open(os.path.join(WORK, "bed_socket.dump")).read()
    db = open(os.path.join(WORK, "bed_inprocess.dump")).read()
    print(f"64 colliding particles, 800 steps: final dumps (x, v, omega %.17g) "
          f"{'identical' if da == db else 'DIFFER'} ({len(da)} bytes)")
    if da != db or len(da) < 1000:
        fail("the in-process run of the colliding particles is not bitwise the socket run")


def balance(name, rows, rep):
    """gas = -applied; particle momentum change = gravity + pressure gradient + applied drag."""
    first, last = rows[0], rows[-1]
    t_run = DT * NSTEPS
    applied = [last[f"cpl[{k}]"] for k in (1, 2, 3)]
    gas = rep["gas_momentum_received"]
    gravity = [0.0, 0.0, -last["mtot"] * G * t_run]
    volume = sum(math.pi * d ** 3 / 6 for d in DIAMETERS)
    pressure = [-volume * g * t_run for g in GRAD_P]
    dp = [last[c] - first[c] for c in ("px", "py", "pz")]
    scale = max(abs(x) for x in applied)
    err_gas = max(abs(g + a) for g, a in zip(gas, applied)) / scale
    err_dp = max(abs(d - gr - pr - a) for d, gr, pr, a in zip(dp, gravity, pressure, applied)) / scale
    print(f"{name}: {rep['particles'][0]:.0f} particles, |gas + applied|/|applied| = {err_gas:.1e} "
          f"(limit 1e-13), |dp - gravity - grad p - applied|/|applied| = {err_dp:.1e} (limit 1e-10)")
    if rep["particles"][0] != 3 or last["mtot"] != first["mtot"]:
        fail(f"{name}: particle count or mass not conserved")
    if err_gas > 1e-13 or err_dp > 1e-10:
        fail(f"{name}: momentum not conserved")
    return applied, gas, [last[c] for c in ("px", "py", "pz")]


def mpi():
    results, contact = {}, {}
    for np in (1, 2):
        name = f"np{np}"
        out = must_succeed(name, in_process(name, particle_vars(extra="progress 50 progress_wall off"),
                                            nprocs=np))
        if np == 2 and "2 by 1 by 1" not in out:
            fail("the -np 2 run did not use 2 processors")
        # Start-up check and progress lines in process: the lightest particle (on rank 1 with
        # np 2) sets the contact time; a progress line every 50 of the 200 coupling steps.
        contact[np] = [l for l in out.splitlines() if "check contact time" in l]
        progress = [l for l in out.splitlines() if "fix coupling/pcdd: progress: coupling step" in l]
        if len(contact[np]) != 1 or len(progress) != NSTEPS // N // 50:
            fail(f"{name}: expected one contact-time check line and {NSTEPS // N // 50} progress "
                 f"lines, got {len(contact[np])} and {len(progress)}")
        rows = thermo_lines(WORK, name)[1]
        results[np] = balance(name, rows, report(WORK, name))
        if np == 2 and not (rows[0]["x1"] < 0 < rows[-1]["x1"]):
            fail("particle 1 did not move to the other rank: the routing of its impulse back to "
                 "the rank of its advance() is not exercised")
    # Only the order of sums over ranks differs (thermo's reduce, f_cpl's sum of rank shares,
    # the report's sum of the ranks' CFD sides): a few ulp of each total, far below 1e-13.
    worst = 0.0
    for a, b in zip(results[1], results[2]):
        worst = max(worst, max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a))
    print(f"np 2 vs np 1: largest relative difference of applied impulse, gas momentum and "
          f"particle momentum {worst:.1e} (limit 1e-13); contact-time check lines "
          f"{'identical' if contact[1] == contact[2] else 'DIFFER'}")
    if contact[1] != contact[2]:
        fail("the contact-time check differs between 1 and 2 ranks")
    if worst > 1e-13:
        fail("the 2-rank in-process run differs from the 1-rank run beyond round-off")

    # fix riser/feed on 2 ranks (outlet and feed band on different ranks): particles removed
    # during coupling steps; their impulses go back to the ranks that passed their state.
    feed_steps = 6000
    v = dict(nsteps=feed_steps, every=50, fluxfile="flux.dat", feedlo="0.2e-3", feedhi="1.0e-3",
             feedextra="", cpl="fix cpl all coupling/pcdd transport inprocess",
             thermoextra="f_cpl[1] f_cpl[2] f_cpl[3] f_cpl[4]")
    out = must_succeed("feed_np2", in_process("feed_np2", v, nprocs=2,
                                              script=os.path.join(INPUTS, "in.riser_feed"),
                                              gas_args=["--dt-cfd", "1e-5", "--gas-velocity", "0", "3", "0"]))
    if "1 by 2 by 1" not in out:
        fail("expected the riser split in y over 2 ranks")
    rows = thermo_lines(WORK, "feed_np2")[1]
    last = rows[-1]
    bad = [r for r in rows if r["Atoms"] + r["feed[3]"] != 750]
    applied = [last[f"cpl[{k}]"] for k in (1, 2, 3)]
    gas = report(WORK, "feed_np2")["gas_momentum_received"]
    err = max(abs(g + a) for g, a in zip(gas, applied)) / max(abs(a) for a in applied)
    # As feed_check.py's coupled case: ~10^7 impulses summed in different orders, round-off
    # ~3e-13; one lost particle-step contribution would be ~2e-6.
    print(f"riser feed, 2 ranks in process: {last['feed[1]']:.0f} removed, in system + waiting = 750 "
          f"at {len(rows) - len(bad)} of {len(rows)} outputs; gas + applied relative {err:.1e} "
          f"(limit 1e-11); {last['cpl[4]']:.0f} coupling steps")
    if bad or last["feed[1]"] < 750 or last["cpl[4]"] != feed_steps // 10 or err > 1e-11:
        fail("riser feed in process on 2 ranks: count or momentum not conserved")


def expect_error(name, result, texts, limit=10.0):
    rc, seconds, out = result
    err = errors(out)
    print(f"{name}: exit {rc} after {seconds:.1f} s: {err[:1]}")
    if rc == 0 or rc == 124 or seconds > limit:
        fail(f"expected a non-zero exit within {limit} s (124 = hung, killed by timeout)")
    for t in texts:
        if not any(t in l for l in err):
            fail(f"the ERROR line does not contain '{t}'")
    return out


if MODE == "serial-vs-socket":
    serial_vs_socket()
elif MODE == "mpi":
    mpi()
elif MODE == "no-cfd":
    expect_error("no CFD side attached", in_process("no_cfd", particle_vars(nsteps=8), more=["--no-attach"]),
                 ["transport inprocess needs a solver that creates the LIGGGHTS instance"])
elif MODE == "mismatch-drag-law":
    expect_error("drag law WenYu vs SchillerNaumann",
                 in_process("mismatch", particle_vars(nsteps=8, extra="drag_law WenYu")),
                 ["handshake mismatch in 'drag_law'"])
elif MODE == "advance-throws":
    out = expect_error("advance() throws at coupling step 3",
                       in_process("throws", particle_vars(), more=["--advance-throws", "3"]),
                       ["advance() fails at coupling step 3"])
    if not any("abort:" in l and "advance() fails at coupling step 3" in l for l in out.splitlines()):
        fail("the CFD side was not told why the DEM side stopped (abort)")
elif MODE == "advance-throws-one-rank":
    # Only rank 1's CFD side throws: the fix agrees on the outcome over the ranks, every rank
    # stops with rank 1's message (no rank waits in a collective for the others).
    out = expect_error("advance() throws on rank 1 only",
                       in_process("throws_rank1", particle_vars(), nprocs=2,
                                  more=["--advance-throws", "3", "--throw-rank", "1"]),
                       ["advance() fails at coupling step 3 on rank 1"])
else:
    fail("unknown mode " + MODE)
print("PASS")
