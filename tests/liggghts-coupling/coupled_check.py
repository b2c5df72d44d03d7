#!/usr/bin/env python3
"""Coupled runs of pcdd-liggghts (fix coupling/pcdd) with uniform_gas_peer over a socket, and
their checks against independent numbers (an RK4 ODE solution, the Schiller-Naumann terminal
velocity, momentum conservation, stock LIGGGHTS with an explicit drag force).

usage: coupled_check.py MODE PCDD_LIGGGHTS PEER INPUTS WORKDIR [SETTLING_REFERENCE | LIGGGHTS]

Every process runs under a time-out, so nothing can hang the test suite."""
import os
import re
import signal
import subprocess
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import coupled_runs  # noqa: E402  (socket folder, background processes killed at exit)
from coupled_runs import STARTED, fail, thermo_rows  # noqa: E402

MODE, LMP, PEER, INPUTS, WORK, EXTRA = positional(
    __doc__, "MODE", "PCDD_LIGGGHTS", "PEER", "INPUTS", "WORKDIR", "SETTLING_REFERENCE_OR_LIGGGHTS?")
os.makedirs(WORK, exist_ok=True)
SOCKDIR = coupled_runs.SOCKDIR

# Particle and gas of doc/design.md §2 (micro riser).
D, RHO_P, RHO_G, MU, G = 54e-6, 930.0, 1.28, 1.7e-5, 9.81


def start_peer(name, args, endpoint=None):
    """Starts uniform_gas_peer listening at a fresh UNIX socket (or `endpoint`)."""
    return coupled_runs.start_peer(PEER, WORK, name, args, endpoint)


def lammps_cmd(name, variables, nprocs=1, script="in.coupled_particles"):
    cmd = [LMP, "-in", os.path.join(INPUTS, script), "-log", name + ".log"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    if nprocs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
    return ["timeout", "120"] + cmd


def run_lammps(name, variables, nprocs=1, script="in.coupled_particles", env=None):
    proc = subprocess.run(lammps_cmd(name, variables, nprocs, script), cwd=WORK,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          errors="replace", env=env)
    with open(os.path.join(WORK, name + ".screen"), "w") as f:
        f.write(proc.stdout)
    return proc.returncode, proc.stdout


def particle_vars(endpoint, **kw):
    v = dict(endpoint=endpoint, dt=1e-5, nsteps=1000, thermo_every=100, g=G, d1=D, d2=0, d3=0,
             rho=RHO_P, vx=0, vy=0, vz=0, extra="", pre="", pre2="", cutoff=0.002, nsteps2=0)
    v.update(kw)
    return v


def finish_peer(proc, name):
    try:
        rc = proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        fail(f"peer {name} did not exit")
    text = open(os.path.join(WORK, name + ".peer.out")).read()
    return rc, text


def report(name):
    values = {}
    with open(os.path.join(WORK, name + ".report")) as f:
        for line in f:
            words = line.split()
            values[words[0]] = [float(w) for w in words[1:]]
    return values


def thermo(name):
    """The thermo table of a run's log as a list of dicts."""
    rows = thermo_rows(os.path.join(WORK, name + ".log"))  # rows of every run, in order
    if not rows:
        fail(f"no thermo output in {name}.log")
    return rows


def coupled(name, peer_args, lmp_vars, nprocs=1, endpoint=None):
    """One coupled run; both sides must exit 0."""
    for stale in (name + ".endpoint", name + ".report", name + ".log"):
        if os.path.exists(os.path.join(WORK, stale)):
            os.remove(os.path.join(WORK, stale))
    peer, ep = start_peer(name, peer_args, endpoint)
    if endpoint and endpoint.endswith(":0"):
        ep = wait_for_endpoint_file(name)
    rc, out = run_lammps(name, particle_vars(ep, **lmp_vars), nprocs)
    prc, pout = finish_peer(peer, name)
    if rc != 0:
        print(out[-3000:])
        fail(f"{name}: pcdd-liggghts exited with {rc}")
    if prc != 0:
        print(pout[-3000:])
        fail(f"{name}: uniform_gas_peer exited with {prc}")
    return thermo(name), report(name)


def wait_for_endpoint_file(name):
    path = os.path.join(WORK, name + ".endpoint")
    for _ in range(200):
        if os.path.exists(path):
            return open(path).read().strip()
        time.sleep(0.05)
    fail("the peer did not write its endpoint file")


# Kernel porosity of a lone particle (only itself in the support), 3D quintic spline:
# W(0) = 66 / (120 pi h^3), so eps = 1 - lambda W(0) pi d^3 / 6 = 1 - lambda 66 d^3 / (720 h^3).
KERNEL_H, KERNEL_LAMBDA = 2.5 * D, 50.0
KERNEL_EPS = 1 - KERNEL_LAMBDA * 66 * D ** 3 / (720 * KERNEL_H ** 3)


def settling(transport):
    """(a) One sphere from rest in still gas, Schiller-Naumann, hydrostatic pressure gradient.
    transport "kernel": PCDD drag at the particle's kernel porosity from fix porosity/kernel."""
    dt, n, t_end = 1e-5, 10, 0.06
    nsteps = int(round(t_end / dt))
    law = "PCDD" if transport == "kernel" else "SchillerNaumann"
    peer_args = ["--dt-cfd", str(dt * n), "--steps", str(nsteps // n), "--drag-law",
                 law, "--density", str(RHO_G), "--viscosity", str(MU),
                 "--pressure-gradient", "0", "0", repr(-RHO_G * G)]
    lmp_extra = {}
    reference_extra = []
    if transport == "kernel":
        peer_args += ["--porosity-source", "kernel"]
        lmp_extra = dict(pre=f"fix eps all porosity/kernel h {KERNEL_H!r} dim 3 lambda {KERNEL_LAMBDA}",
                         extra="porosity f_eps porosity_source kernel drag_law PCDD")
        reference_extra = ["PCDD", repr(KERNEL_EPS)]
        print(f"lone particle kernel porosity {KERNEL_EPS:.6f} (lambda {KERNEL_LAMBDA}, h = 2.5 d)")
    endpoint = None
    if transport == "tcp":
        endpoint = "tcp:127.0.0.1:0"
        peer_args += ["--write-endpoint", os.path.join(WORK, "settling_tcp.endpoint")]
    name = "settling_" + transport
    rows, _ = coupled(name, peer_args, dict(dt=dt, nsteps=nsteps, thermo_every=100, **lmp_extra),
                      endpoint=endpoint)
    ref = subprocess.run([EXTRA, str(D), str(RHO_P), str(RHO_G), str(MU), str(G), str(t_end),
                          str(100 * dt)] + reference_extra, stdout=subprocess.PIPE, text=True,
                         check=True, timeout=60)
    lines = ref.stdout.split("\n")
    u_t = float(lines[0].split()[1])
    history = [tuple(map(float, l.split())) for l in lines[1:] if l.strip()]
    if len(history) != len(rows):
        fail(f"reference has {len(history)} samples, the run {len(rows)}")
    worst = 0.0
    for (t, v_ref), row in zip(history, rows):
        if abs(row["Time"] - t) > 1e-9:
            fail(f"sample times differ: {row['Time']} vs {t}")
        if t > 0:
            worst = max(worst, abs(row["v1z"] - v_ref) / abs(v_ref))
    v_end = -rows[-1]["v1z"]
    err_t = abs(v_end - u_t) / u_t
    print(f"terminal velocity: coupled {v_end:.6g} m/s, {law} root {u_t:.6g} m/s, "
          f"relative difference {err_t:.2e} (limit 1e-2)")
    print(f"velocity history: largest relative difference to the RK4 solution {worst:.2e} "
          f"over {len(rows) - 1} samples (limit 2e-2)")
    if err_t > 0.01:
        fail("terminal velocity off by more than 1 %")
    if worst > 0.02:
        fail("velocity history off by more than 2 %")


def stability():
    """(b) tau = dt/100: the analytic drag step reaches the gas velocity; stock LIGGGHTS with an
    explicit beta (u - v) force diverges at the same step."""
    dt, n, mu = 1e-5, 10, 1.5  # viscous gas: tau = rho d^2 / (18 mu) = 1.004e-7 s = dt / 99.6
    tau = RHO_P * D * D / (18 * mu)
    u = (0.3, 0.0, -0.1)
    nsteps = 500
    peer_args = ["--dt-cfd", str(dt * n), "--steps", str(nsteps // n), "--viscosity", str(mu),
                 "--gas-velocity"] + [str(c) for c in u]
    rows, _ = coupled("stability", peer_args, dict(dt=dt, nsteps=nsteps, thermo_every=1, g=0))
    worst_after_first = 0.0
    bounded = True
    for row in rows:
        v = (row["v1x"], row["v1y"], row["v1z"])
        dev = max(abs(a - b) for a, b in zip(v, u))
        if dev > max(abs(c) for c in u) * (1 + 1e-12):
            bounded = False
        if row["Step"] >= 1:
            worst_after_first = max(worst_after_first, dev)
    print(f"dt/tau = {dt / tau:.1f}: largest |v - u| after step 1 = {worst_after_first:.3e} m/s "
          f"(limit 1e-12 * |u|)")
    if not bounded:
        fail("the particle velocity left the interval between its start and the gas velocity")
    if worst_after_first > 1e-12 * 0.3:
        fail("the particle did not reach the gas velocity")
    # The same particle with stock LIGGGHTS and an explicit drag force (Stokes beta, which is
    # the Schiller-Naumann beta here to 1e-5: Re = 1.5e-5).
    beta = 3 * 3.141592653589793 * mu * D
    rc, out = run_lammps("stability_explicit", dict(dt=dt, nsteps=12, d1=D, rho=RHO_P, beta=beta,
                                                    ux=u[0], uy=u[1], uz=u[2]),
                         script="in.explicit_drag")
    if rc != 0:
        print(out[-2000:])
        fail("stock LIGGGHTS run with explicit drag failed")
    # The particle may fly out of the box (and be lost) within a few steps: take the largest |vx|.
    vmax = max(abs(r["v1x"]) if r["v1x"] == r["v1x"] else float("inf")
               for r in thermo("stability_explicit"))
    print(f"explicit beta (u - v) in stock LIGGGHTS: largest |vx| in 12 steps = {vmax:.3e} m/s "
          f"(gas: 0.3 m/s)")
    if not vmax > 1e3 * 0.3:
        fail("the explicit drag run was expected to diverge at dt = 100 tau (is the regime right?)")


GRAD_P = (3000.0, -2000.0, 5000.0)  # [Pa/m], uniform: force -V_p grad p on each particle
DIAMETERS = (D, 40e-6, 80e-6)


def momentum_run(name, nprocs, split=0):
    """1600 DEM steps = 200 coupling steps; split > 0: as two runs, split + (1600 - split)."""
    dt, n, nsteps = 1e-5, 8, 1600
    peer_args = ["--dt-cfd", str(dt * n), "--steps", str(nsteps // n), "--gas-velocity", "0.5",
                 "0.1", "0.8", "--drag-law", "SchillerNaumann", "--pressure-gradient"] + \
        [str(c) for c in GRAD_P]
    peer, ep = start_peer(name, peer_args)
    runs = dict(nsteps=split, nsteps2=nsteps - split) if split else dict(nsteps=nsteps)
    rc, out = run_lammps(name, particle_vars(ep, dt=dt, thermo_every=nsteps, d2=DIAMETERS[1],
                                             d3=DIAMETERS[2], vx=-0.1, vy=0.05, vz=0.2, **runs),
                         nprocs)
    prc, pout = finish_peer(peer, name)
    if rc != 0 or prc != 0:
        print(out[-3000:], pout[-3000:])
        fail(f"{name}: exit codes {rc} (pcdd-liggghts), {prc} (peer)")
    return thermo(name), report(name), dt * nsteps


def momentum():
    """(c) gas impulse = - drag impulse applied = particle momentum change - gravity impulse
    - pressure-gradient impulse."""
    rows, rep, t_run = momentum_run("momentum", 1)
    first, last = rows[0], rows[-1]
    applied = [last[f"cpl[{k}]"] for k in (1, 2, 3)]
    gas = rep["gas_momentum_received"]
    mass = last["mtot"]
    gravity = [0.0, 0.0, -mass * G * t_run]
    volume = sum(3.141592653589793 * d ** 3 / 6 for d in DIAMETERS)
    pressure = [-volume * g * t_run for g in GRAD_P]
    dp = [last[c] - first[c] for c in ("px", "py", "pz")]
    scale = max(abs(x) for x in applied)
    err_gas = max(abs(g + a) for g, a in zip(gas, applied)) / scale
    err_dp = max(abs(d - gr - pr - a) for d, gr, pr, a in zip(dp, gravity, pressure, applied)) / scale
    print(f"pressure-gradient impulse {pressure} N s, gravity impulse {gravity} N s")
    print(f"drag impulse applied {applied} N s; gas received {gas} N s")
    print(f"|gas + applied| / |applied| = {err_gas:.2e} (limit 1e-13)")
    print(f"|dp - gravity - pressure-gradient impulse - applied| / |applied| = {err_dp:.2e} "
          f"(limit 1e-10)")
    if err_gas > 1e-13:
        fail("the gas did not receive minus the impulse applied to the particles")
    if err_dp > 1e-10:
        fail("the particles' momentum change is not gravity + pressure gradient + drag impulse")


def momentum_mpi():
    """Socket mode under mpirun -np 2 (gather to rank 0): same impulses as one process."""
    rows1, rep1, _ = momentum_run("momentum_np1", 1)
    rows2, rep2, _ = momentum_run("momentum_np2", 2)
    a, b = rep1["gas_momentum_received"], rep2["gas_momentum_received"]
    scale = max(abs(x) for x in a)
    err = max(abs(x - y) for x, y in zip(a, b)) / scale
    dv = max(abs(rows1[-1][c] - rows2[-1][c]) / max(abs(rows1[-1][c]), 1e-300)
             for c in ("px", "py", "pz"))
    print(f"np 2 vs np 1: gas momentum relative difference {err:.2e}, particle momentum {dv:.2e} "
          f"(limit 1e-13: only the summation order may differ)")
    if "2 by 1 by 1" not in open(os.path.join(WORK, "momentum_np2.screen")).read():
        fail("the -np 2 run did not use 2 processors")
    x_start, x_end = rows2[0]["x1"], rows2[-1]["x1"]
    print(f"particle 1 moved from x = {x_start:.4g} m to {x_end:.4g} m (the ranks meet at x = 0)")
    if not (x_start < 0 < x_end):
        fail("particle 1 did not move to the other rank: the migration of per-particle coupling "
             "data is not exercised")
    if err > 1e-13 or dv > 1e-13:
        fail("the 2-process run differs from the 1-process run")
    # Start-up check across ranks: the lightest particle (40 um, particle 2, x > 0: rank 1)
    # sets the contact time on both process counts.
    t_c = contact_time_ode(mass(DIAMETERS[1]) / 2, KN, GAMMA_N)
    got = [printed(open(os.path.join(WORK, f"momentum_np{k}.screen")).read(), "contact time", "t_c")
           for k in (1, 2)]
    print(f"contact time printed with np 1 / np 2: {got[0]:.10g} / {got[1]:.10g} s; ODE for the "
          f"40 um pair {t_c:.10g} s")
    if any(abs(g - t_c) > 1e-6 * t_c for g in got):
        fail("the contact-time check did not find the lightest particle on every process count")


def two_runs():
    """The run boundary: 1600 steps as runs of 404 + 1196 (the boundary inside a coupling step)
    give bitwise the same particle and gas momenta as one run: the state at the end of every
    step is the exact analytic one, and the setup of the second run repeats the right half step
    the uninterrupted run did at step 404 from it (the gas data stay in the fix)."""
    rows1, rep1, _ = momentum_run("one_run", 1)
    rows2, rep2, _ = momentum_run("two_runs", 1, split=404)
    a, b = rep1["gas_momentum_received"], rep2["gas_momentum_received"]
    err_gas = max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a)
    pa = [rows1[-1][c] for c in ("px", "py", "pz")]
    pb = [rows2[-1][c] for c in ("px", "py", "pz")]
    err_p = max(abs(x - y) for x, y in zip(pa, pb)) / max(abs(x) for x in pa)
    if rows2[-1]["Step"] != 1600 or rows2[-1]["cpl[4]"] != 200:
        fail(f"the split run ended at step {rows2[-1]['Step']} after {rows2[-1]['cpl[4]']} coupling steps")
    print(f"one run vs 404 + 1196: gas momentum relative difference {err_gas:.2e}, particle "
          f"momentum {err_p:.2e} (must be 0: bitwise)")
    if a != b or pa != pb:
        fail("splitting the run changes the result (it must be bitwise the same)")


def wait_coupled(path, timeout=30):
    for _ in range(int(timeout / 0.05)):
        if os.path.exists(path) and "coupled" in open(path, errors="replace").read():
            return
        time.sleep(0.05)
    fail(f"no 'coupled' line in {path}")


def peer_killed(nprocs=1):
    """(d) The peer dies mid-run: pcdd-liggghts stops non-zero within 10 s, saying so (on every
    rank: rank 0 tells the others)."""
    peer, ep = start_peer("peer_killed", ["--dt-cfd", "1e-4", "--steps", "100000000"])
    screen = open(os.path.join(WORK, "peer_killed.screen"), "w")
    v = particle_vars(ep, nsteps=10**9, thermo_every=10**6, d2=40e-6, d3=80e-6)
    lmp = subprocess.Popen(lammps_cmd("peer_killed", v, nprocs), cwd=WORK, stdout=screen,
                           stderr=subprocess.STDOUT)
    STARTED.append(lmp)
    wait_coupled(os.path.join(WORK, "peer_killed.peer.out"))
    time.sleep(0.5)
    peer.kill()
    t0 = time.time()
    try:
        rc = lmp.wait(timeout=15)
    except subprocess.TimeoutExpired:
        lmp.kill()
        fail("pcdd-liggghts still running 15 s after its peer was killed")
    elapsed = time.time() - t0
    text = open(os.path.join(WORK, "peer_killed.screen"), errors="replace").read()
    msg = [l for l in text.splitlines() if "ERROR" in l]
    print(f"pcdd-liggghts exited with {rc} {elapsed:.2f} s after the peer was killed: {msg[:1]}")
    if rc == 0 or elapsed > 10:
        fail("pcdd-liggghts must exit non-zero within 10 s")
    if not any("peer" in l and ("closed" in l or "lost" in l) for l in msg):
        fail("the error message does not say that the coupling peer was lost")


def peer_stopped():
    """(d) The peer hangs (SIGSTOP): pcdd-liggghts stops non-zero after its read time-out (2 s)."""
    peer, ep = start_peer("peer_stopped", ["--dt-cfd", "1e-4", "--steps", "100000000"])
    screen = open(os.path.join(WORK, "peer_stopped.screen"), "w")
    v = particle_vars(ep, nsteps=10**9, thermo_every=10**6, extra="read_timeout 2")
    lmp = subprocess.Popen(lammps_cmd("peer_stopped", v), cwd=WORK, stdout=screen,
                           stderr=subprocess.STDOUT)
    STARTED.append(lmp)
    wait_coupled(os.path.join(WORK, "peer_stopped.peer.out"))
    time.sleep(0.5)
    peer.send_signal(signal.SIGSTOP)
    t0 = time.time()
    try:
        rc = lmp.wait(timeout=15)
    except subprocess.TimeoutExpired:
        lmp.kill()
        fail("pcdd-liggghts still running 15 s after its peer stopped answering")
    elapsed = time.time() - t0
    peer.send_signal(signal.SIGCONT)
    text = open(os.path.join(WORK, "peer_stopped.screen"), errors="replace").read()
    msg = [l for l in text.splitlines() if "ERROR" in l]
    print(f"pcdd-liggghts exited with {rc} {elapsed:.2f} s after the peer stopped: {msg[:1]}")
    if rc == 0 or elapsed > 10:
        fail("pcdd-liggghts must exit non-zero within 10 s")
    if not any("read time-out" in l for l in msg):
        fail("the error message does not name the read time-out")


def dem_killed():
    """(d) pcdd-liggghts dies mid-run: the peer stops non-zero within 10 s, saying so."""
    peer, ep = start_peer("dem_killed", ["--dt-cfd", "1e-4", "--steps", "100000000"])
    lmp = subprocess.Popen(lammps_cmd("dem_killed", particle_vars(ep, nsteps=10**9, thermo_every=10**6))[2:],
                           cwd=WORK, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    STARTED.append(lmp)
    wait_coupled(os.path.join(WORK, "dem_killed.peer.out"))
    time.sleep(0.5)
    lmp.kill()
    lmp.wait()
    t0 = time.time()
    rc, text = finish_peer(peer, "dem_killed")
    elapsed = time.time() - t0
    msg = [l for l in text.splitlines() if "ERROR" in l]
    print(f"uniform_gas_peer exited with {rc} {elapsed:.2f} s after pcdd-liggghts was killed: {msg[:1]}")
    if rc == 0 or elapsed > 10:
        fail("the peer must exit non-zero within 10 s")
    if not any("peer" in l and ("closed" in l or "lost" in l) for l in msg):
        fail("the peer's error message does not say that the DEM side was lost")


def mismatch(name, peer_args, extra, fields):
    """(d) Handshake mismatch: both sides exit non-zero naming the field(s)."""
    peer, ep = start_peer(name, peer_args)
    t0 = time.time()
    rc, out = run_lammps(name, particle_vars(ep, extra=extra))
    prc, pout = finish_peer(peer, name)
    elapsed = time.time() - t0
    lmp_err = [l for l in out.splitlines() if "ERROR" in l]
    peer_err = [l for l in pout.splitlines() if "ERROR" in l]
    print(f"pcdd-liggghts: exit {rc}: {lmp_err[:1]}\nuniform_gas_peer: exit {prc}: {peer_err[:1]}")
    if rc == 0 or prc == 0:
        fail("both sides must exit non-zero on a handshake mismatch")
    if elapsed > 10:
        fail(f"took {elapsed:.1f} s")
    for f in fields:
        if not any(f in l for l in lmp_err) or not any(f in l for l in peer_err):
            fail(f"the error messages do not name '{f}'")


def peer_bad_input():
    """(f) uniform_gas_peer: each bad option gives an ERROR naming it and a non-zero exit."""
    ok = ["--endpoint", "unix:" + os.path.join(SOCKDIR, "bad.sock"), "--dt-cfd", "1e-4", "--steps", "1",
          "--connect-timeout", "0.5"]
    cases = [
        (["--dt-cfd", "1e-4", "--steps", "1"], "--endpoint is required"),
        (ok[:2] + ["--steps", "1"], "--dt-cfd is required"),
        (ok[:4], "--steps is required"),
        (ok + ["--dt-cfd", "-1e-4"], "--dt-cfd: expects a positive number, got '-1e-4'"),
        (ok + ["--steps", "0"], "--steps: Value 0 not in range 1"),
        (ok + ["--steps", "2.5"], "--steps: Value 2.5 not in range 1"),
        (ok + ["--density", "heavy"], "--density: expects a positive number, got 'heavy'"),
        (ok + ["--viscosity", "0"], "--viscosity: expects a positive number"),
        (ok + ["--gas-velocity", "1", "2"], "--gas-velocity: At least 3 required"),
        (ok + ["--gas-velocity", "1", "nan", "2"], "--gas-velocity: expects a finite number, got 'nan'"),
        (ok + ["--drag-law", "Stokes"], "option --drag-law"),
        (ok + ["--porosity-source", "kernal"], "--porosity-source: kernal not in {cell,kernel}"),
        (ok + ["--cell-porosity", "1.5"], "--cell-porosity: must be in (0, 1]"),
        (ok + ["--read-timeout", "-3"], "--read-timeout: expects a positive number"),
        (ok + ["--gas-speed", "1"], "--gas-speed"),
        (["--endpoint", "pipe:/tmp/x"] + ok[2:], "expected tcp:HOST:PORT or unix:PATH"),
        (ok, "no coupling peer connected"),  # nobody connects within the connect time-out
    ]
    for args, expected in cases:
        proc = subprocess.run([PEER] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, timeout=30)
        err = [l for l in proc.stdout.splitlines() if "ERROR" in l]
        print(f"{' '.join(args[-2:])}: exit {proc.returncode}: {err[:1]}")
        if proc.returncode == 0 or not err or expected not in err[0]:
            fail(f"expected a non-zero exit and an ERROR containing '{expected}'")


def run_token():
    """The run's secret (issue 13): uniform_gas_peer writes its token to a file of mode 0600
    (in a private token directory of this test, PCDD_COUPLING_TOKEN_DIR); pcdd-liggghts with
    a wrong token (PCDD_COUPLING_TOKEN) stops non-zero with an ERROR saying the listener
    refused it and where the token is; the peer goes on waiting, and the real pcdd-liggghts,
    which finds the token from the endpoint alone, then couples (both exit 0)."""
    import stat
    tokens = os.path.join(WORK, "tokens")
    if os.path.exists(tokens):
        for f in os.listdir(tokens):
            os.remove(os.path.join(tokens, f))
    os.environ["PCDD_COUPLING_TOKEN_DIR"] = tokens
    os.environ.pop("PCDD_COUPLING_TOKEN", None)
    peer, ep = start_peer("run_token", ["--dt-cfd", "1e-4", "--steps", "10"])
    token_file = None
    for _ in range(200):
        out = open(os.path.join(WORK, "run_token.peer.out")).read()
        m = re.search(r"the run's token in (\S+)", out)
        if m:
            token_file = m.group(1)
            break
        time.sleep(0.05)
    if not token_file:
        fail("uniform_gas_peer printed no token file")
    mode = stat.S_IMODE(os.stat(token_file).st_mode)
    dmode = stat.S_IMODE(os.stat(tokens).st_mode)
    token = open(token_file).read().split()[1]
    print(f"token file {token_file}: mode {mode:04o}, directory {dmode:04o}")
    if mode != 0o600 or dmode != 0o700:
        fail("the token file must have mode 0600 and its directory 0700")
    wrong = ("0" if token[0] != "0" else "1") + token[1:]
    env = dict(os.environ, PCDD_COUPLING_TOKEN=wrong)
    rc, out = run_lammps("run_token_wrong", particle_vars(ep, nsteps=100), env=env)
    err = [l for l in out.splitlines() if "ERROR" in l]
    print(f"wrong token: exit {rc}: {err[:1]}")
    expected = (f"the coupling listener at '{ep}' refused this connection: wrong run token",
                token_file, "PCDD_COUPLING_TOKEN", "the listener keeps waiting for its peer")
    if rc == 0 or not err or any(e not in err[0] for e in expected):
        fail(f"expected a non-zero exit and an ERROR containing each of {expected}")
    if token in out:
        fail("the run's token was printed")
    rc, out = run_lammps("run_token", particle_vars(ep, nsteps=100))
    prc, pout = finish_peer(peer, "run_token")
    print(f"right token: pcdd-liggghts exit {rc}, uniform_gas_peer exit {prc}")
    if rc != 0 or prc != 0:
        print(out[-2000:], pout[-2000:])
        fail("the real peer must couple after the refused one")
    if "refused a connection" not in pout or "wrong run token" not in pout:
        fail("uniform_gas_peer did not note the refused connection")
    if os.path.exists(token_file):
        fail("the token file outlived uniform_gas_peer")


def run_length_mismatch():
    """Both sides must run the same number of coupling steps; if not, both stop non-zero and
    the side that was told to run longer says so (never a hang)."""
    for peer_steps, side, text in ((50, "pcdd-liggghts", "fewer coupling steps than this run needs"),
                                   (150, "uniform_gas_peer", "ended the coupled run after 100 of the 150")):
        name = f"run_length_{peer_steps}"
        peer, ep = start_peer(name, ["--dt-cfd", "1e-4", "--steps", str(peer_steps)])
        t0 = time.time()
        rc, out = run_lammps(name, particle_vars(ep, nsteps=1000, extra="read_timeout 5"))
        prc, pout = finish_peer(peer, name)
        elapsed = time.time() - t0
        errors = {"pcdd-liggghts": [l for l in out.splitlines() if "ERROR" in l],
                  "uniform_gas_peer": [l for l in pout.splitlines() if "ERROR" in l]}
        print(f"DEM 100 coupling steps, peer {peer_steps}: exit {rc} / {prc} after {elapsed:.1f} s; "
              f"{side}: {errors[side][:1]}")
        if rc == 0 or prc == 0 or elapsed > 10:
            fail("both sides must exit non-zero within 10 s")
        if not any(text in l for l in errors[side]):
            fail(f"{side}'s error does not contain '{text}'")


# ---- Start-up checks and progress output (fix coupling/pcdd check / progress keywords) ----
# in.coupled_particles: hooke/stiffness, kn = 10 N/m, gamman_abs = 1e-5 kg/s (absolute damping).
KN, GAMMA_N = 10.0, 1e-5
PI = 3.141592653589793


def mass(d, rho=RHO_P):
    return rho * PI * d ** 3 / 6


def contact_time_ode(m_eff, k, gamma):
    """Duration of a linear spring-dashpot contact, m delta'' + gamma delta' + k delta = 0 from
    delta = 0, delta' = 1 until delta returns to 0: RK4 with 40000 steps per undamped t_c,
    zero crossing by linear interpolation (independent of core's closed form)."""
    h = PI * (m_eff / k) ** 0.5 / 40000
    x, v, t = 0.0, 1.0, 0.0
    acc = lambda x, v: -(gamma * v + k * x) / m_eff
    while True:
        k1x, k1v = v, acc(x, v)
        k2x, k2v = v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v)
        k3x, k3v = v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v)
        k4x, k4v = v + h * k3v, acc(x + h * k3x, v + h * k3v)
        xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if t > 0 and xn <= 0.0:
            return t + h * x / (x - xn)
        x, v, t = xn, vn, t + h


def hertz_time_ode(m_eff, r_eff, e_star, v0):
    """Elastic Hertz impact, m delta'' = -(4/3) E* sqrt(R_eff) delta^1.5 from delta = 0,
    delta' = v0, until delta returns to 0 (RK4, 200000 steps over an estimate of the duration)."""
    c = 4.0 / 3.0 * e_star * r_eff ** 0.5 / m_eff
    acc = lambda x: -c * max(x, 0.0) ** 1.5
    h = 3.0 * (m_eff ** 2 / (r_eff * e_star ** 2 * v0)) ** 0.2 / 200000
    x, v, t = 0.0, v0, 0.0
    while True:
        k1x, k1v = v, acc(x)
        k2x, k2v = v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x)
        k3x, k3v = v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x)
        k4x, k4v = v + h * k3v, acc(x + h * k3x)
        xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if t > 0 and xn <= 0.0:
            return t + h * x / (x - xn)
        x, v, t = xn, vn, t + h


def vdw_time_numeric(radius_i, radius_j, a, h0, m_eff):
    """pi sqrt(m_eff / k), k = -dF/ds at H0 from above for F = A R_eff / (6 s^2), the
    derivative by a second-order one-sided finite difference of the force law."""
    r_eff = radius_i * radius_j / (radius_i + radius_j)
    f = lambda s: a * r_eff / (6 * s * s)
    h = 1e-4 * h0
    k = -(-3 * f(h0) + 4 * f(h0 + h) - f(h0 + 2 * h)) / (2 * h)
    return PI * (m_eff / k) ** 0.5


def checked_run(name, peer_args, lmp_vars):
    """A coupled run that may stop with an ERROR: (exit code, screen text); the peer is waited
    for (it exits non-zero when this side aborts)."""
    peer, ep = start_peer(name, peer_args)
    rc, out = run_lammps(name, particle_vars(ep, **lmp_vars))
    try:
        peer.wait(timeout=30)
    except subprocess.TimeoutExpired:
        peer.kill()
        fail(f"peer {name} did not exit")
    return rc, out


def printed(out, label, symbol):
    """The value printed as '<symbol> = X s' on the line 'check <label>: ...'."""
    for line in out.splitlines():
        if f"fix coupling/pcdd: check {label}:" in line:
            m = re.search(re.escape(symbol) + r" = ([-+0-9.eE]+) s", line)
            if m:
                return float(m.group(1))
    fail(f"no 'check {label}' line with {symbol} in the output")


def warnings(out, text):
    return [l for l in out.splitlines() if l.startswith("WARNING") and text in l]


def errors(out):
    return [l for l in out.splitlines() if l.startswith("ERROR")]


def startup_checks():
    """The DEM step against the contact time (hooke/stiffness) and the vdW time scale at H0, and
    the coupling interval against the relaxation time: printed values against independent
    numbers, warnings and (check error) stops at the documented thresholds."""
    n = 8
    m_eff = mass(D) / 2  # the lone particle paired with an identical one
    t_c = contact_time_ode(m_eff, KN, GAMMA_N)
    tau = RHO_P * D * D / (18 * MU)  # Stokes: the peer's Schiller-Naumann beta at zero slip
    peer = lambda dt, *more: ["--dt-cfd", repr(dt * n), "--steps", "10", "--viscosity", str(MU)] + list(more)
    quiet = dict(g=0, nsteps=10 * n, thermo_every=10 * n)

    # (1) Reference step 2.5e-7 s = t_c/25: no warning; printed t_c and tau as computed here.
    dt = 2.5e-7
    rc, out = checked_run("check_reference", peer(dt), dict(dt=dt, extra="check error", **quiet))
    if rc != 0:
        print(out[-2000:])
        fail("the reference step must pass 'check error'")
    tc_printed, tau_printed = printed(out, "contact time", "t_c"), printed(out, "relaxation time", "tau_min")
    print(f"reference dt {dt} s: t_c printed {tc_printed:.10g} s, spring-dashpot ODE {t_c:.10g} s "
          f"(dt = t_c/{t_c / dt:.1f}); tau_min printed {tau_printed:.10g} s, rho d^2/(18 mu) {tau:.10g} s")
    if abs(tc_printed - t_c) > 1e-6 * t_c:
        fail("printed contact time differs from the ODE's by more than 1e-6")
    if abs(tau_printed - tau) > 1e-6 * tau:
        fail("printed relaxation time differs from rho d^2/(18 mu) by more than 1e-6")
    if [l for l in out.splitlines() if l.startswith("WARNING") and "coupling/pcdd" in l]:
        fail("the reference step must not warn: " + str(warnings(out, "coupling/pcdd")))
    if "progress:" in out:
        fail("a run far shorter than the default progress_wall 10 s printed progress lines")

    # (2) dt = t_c/6.4: beyond the advised t_c/20, within the stop limit t_c/5: warns, runs.
    dt = 1e-6
    rc, out = checked_run("check_advised", peer(dt), dict(dt=dt, extra="check error", **quiet))
    w = warnings(out, "exceeds the advised limit of the contact time")
    print(f"dt = t_c/{t_c / dt:.2f}, check error: exit {rc}; {w[:1]}")
    if rc != 0 or not w or "stop limit" in w[0]:
        fail("expected exit 0 and a warning about the advised limit (t_c/20) only")

    # (3) dt = t_c/3.2, beyond the stop limit: check warn runs with a warning naming it;
    #     check error stops naming the limit; check off says nothing.
    dt = 2e-6
    rc, out = checked_run("check_stop_warn", peer(dt), dict(dt=dt, extra="check warn", **quiet))
    w = warnings(out, "and its stop limit t_c/5")
    print(f"dt = t_c/{t_c / dt:.2f}, check warn: exit {rc}; {w[:1]}")
    if rc != 0 or not w:
        fail("check warn: expected exit 0 and a warning naming the stop limit")
    rc, out = checked_run("check_stop_error", peer(dt), dict(dt=dt, extra="check error", **quiet))
    e = errors(out)
    print(f"dt = t_c/{t_c / dt:.2f}, check error: exit {rc}; {e[:1]}")
    if rc == 0 or not e or "exceeds the stop limit of the contact time" not in e[0]:
        fail("check error: expected a non-zero exit and an ERROR naming the contact-time stop limit")
    if "stop limit of the contact time" not in open(os.path.join(WORK, "check_stop_error.peer.out")).read():
        fail("check error: the CFD peer was not told why the DEM side stopped")
    rc, out = checked_run("check_off", peer(dt), dict(dt=dt, extra="check off", **quiet))
    if rc != 0 or "check contact time" in out or warnings(out, "contact time"):
        fail("check off: expected exit 0 and no check output")

    # (4) vdW at H0 = 0.4 nm, reference step: A = 1e-20 J (the riser's) is within the stop
    #     limit, A = 1e-18 J is not (t_vdW shorter by 10).
    dt, h0 = 2.5e-7, 0.4e-9
    for a, stops in ((1e-20, False), (1e-18, True)):
        t_vdw = vdw_time_numeric(D / 2, D / 2, a, h0, m_eff)
        v = dict(dt=dt, extra="check error", pre=f"fix hA all property/global hamakerConstant peratomtypepair 1 {a}",
                 pre2="fix vdw all cohesion/hamaker s_max 1e-7", **quiet)
        rc, out = checked_run(f"check_vdw_{a}", peer(dt), v)
        e = errors(out)
        if stops:
            print(f"A = {a} J: t_vdW {t_vdw:.6g} s = {t_vdw / dt:.2f} steps, check error: exit {rc}; {e[:1]}")
            if rc == 0 or not e or "exceeds the stop limit of the van der Waals time scale at H0" not in e[0]:
                fail("expected a non-zero exit and an ERROR naming the vdW stop limit")
            continue
        got = printed(out, "van der Waals time scale at H0", "t_vdW")
        w = warnings(out, "advised limit of the van der Waals time scale at H0")
        print(f"A = {a} J: t_vdW printed {got:.10g} s, from the force law {t_vdw:.10g} s "
              f"({t_vdw / dt:.2f} steps; advised pi, stop pi/2): exit {rc}; {w[:1]}")
        if rc != 0:
            print(out[-2000:])
            fail("A = 1e-20 J must pass 'check error'")
        if abs(got - t_vdw) > 1e-6 * t_vdw:
            fail("printed vdW time scale differs from the force law's by more than 1e-6")
        if not w:
            fail("expected a warning: the step exceeds the advised t_vdW/pi")

    # (4b) Stock hertz model (E = 5 MPa, nu = 0.45, contact_hertz.in) at impact_velocity
    #      0.5 m/s: the elastic Hertz impact time from the ODE m delta'' = -(4/3) E* sqrt(R) delta^1.5.
    e_mod, nu, v_imp = 5e6, 0.45, 0.5
    e_star = 1 / (2 * (1 - nu * nu) / e_mod)
    t_h = hertz_time_ode(m_eff, D / 4, e_star, v_imp)
    v = dict(dt=dt, extra=f"check error impact_velocity {v_imp}",
             pre="include " + os.path.join(INPUTS, "contact_hertz.in"), **quiet)
    rc, out = checked_run("check_hertz", peer(dt), v)
    got = printed(out, "contact time", "t_c")
    print(f"hertz: t_c printed {got:.10g} s, Hertz ODE {t_h:.10g} s (dt = t_c/{t_h / dt:.1f}): exit {rc}")
    if rc != 0 or "model hertz" not in out:
        print(out[-2000:])
        fail("hertz: expected exit 0 and the contact check of model hertz")
    if abs(got - t_h) > 1e-5 * t_h:
        fail("printed Hertz contact time differs from the ODE's by more than 1e-5")

    # (4c) Stock hooke model (contact_hooke.in, characteristicVelocity 0.5 m/s; impact_velocity
    #      2 must not change it): kn as LIGGGHTS' normal_model_hooke.h derives it, damping
    #      gamma = sqrt(4 m k / (1 + (pi/ln e)^2)) from e = 0.9; duration from the ODE.
    import math
    r_eff = D / 4
    k_hooke = 16 / 15 * r_eff ** 0.5 * e_star * (15 * m_eff * v_imp ** 2 / (16 * r_eff ** 0.5 * e_star)) ** 0.2
    gamma = (4 * m_eff * k_hooke / (1 + (PI / math.log(0.9)) ** 2)) ** 0.5
    t_hooke = contact_time_ode(m_eff, k_hooke, gamma)
    v = dict(dt=dt, extra="check error impact_velocity 2", pre="include " + os.path.join(INPUTS, "contact_hooke.in"), **quiet)
    rc, out = checked_run("check_hooke", peer(dt), v)
    got = printed(out, "contact time", "t_c")
    print(f"hooke: kn {k_hooke:.6g} N/m, t_c printed {got:.10g} s, spring-dashpot ODE {t_hooke:.10g} s: exit {rc}")
    if rc != 0 or "model hooke," not in out:
        print(out[-2000:])
        fail("hooke: expected exit 0 and the contact check of model hooke")
    if abs(got - t_hooke) > 1e-6 * t_hooke:
        fail("printed hooke contact time differs from the ODE's by more than 1e-6")

    # (5) Viscous gas, tau = 1e-7 s < coupling interval 2e-6 s: informative warning, no stop.
    dt, mu = 2.5e-7, 1.5
    rc, out = checked_run("check_relaxation", ["--dt-cfd", repr(dt * n), "--steps", "10", "--viscosity", str(mu)],
                          dict(dt=dt, extra="check error", **quiet))
    tau_v = RHO_P * D * D / (18 * mu)
    w = warnings(out, "exceeds the shortest particle relaxation time")
    got = printed(out, "relaxation time", "tau_min")
    print(f"mu = {mu}: tau_min printed {got:.6g} s (rho d^2/(18 mu) = {tau_v:.6g} s), interval "
          f"{dt * n:g} s: exit {rc}; {w[:1]}")
    if rc != 0 or not w or abs(got - tau_v) > 1e-6 * tau_v:
        fail("expected exit 0, the relaxation-time warning and tau_min = rho d^2/(18 mu)")


def progress():
    """progress N: a line every N coupling steps with DEM step, simulated time = step dt,
    wall time (last line against LIGGGHTS' own Loop time) and ETA = wall (steps left / done)."""
    dt, n, nsteps, every = 1e-5, 8, 16000, 200
    name = "progress"
    peer, ep = start_peer(name, ["--dt-cfd", repr(dt * n), "--steps", str(nsteps // n)])
    rc, out = run_lammps(name, particle_vars(ep, dt=dt, nsteps=nsteps, thermo_every=nsteps,
                                             extra=f"check off progress {every} progress_wall off"))
    finish_peer(peer, name)
    if rc != 0:
        print(out[-2000:])
        fail("progress run failed")
    pat = re.compile(r"progress: coupling step (\d+), DEM step (\d+) of (\d+), simulated time "
                     r"(\S+) s, wall time (\S+) s, ETA (\S+) s")
    lines = [tuple(float(x) for x in m.groups()) for m in map(pat.search, out.splitlines()) if m]
    expected = nsteps // n // every
    loop = float(re.search(r"Loop time of (\S+)", out).group(1))
    print(f"{len(lines)} progress lines (expected {expected}); last: {lines[-1] if lines else None}; "
          f"LIGGGHTS Loop time {loop:.4g} s")
    if len(lines) != expected:
        fail("wrong number of progress lines")
    for k, (cstep, step, last, t, wall, eta) in enumerate(lines, 1):
        if cstep != k * every or step != cstep * n or last != nsteps:
            fail(f"line {k}: coupling step {cstep}, DEM step {step} of {last}")
        if abs(t - step * dt) > 1e-9 * step * dt:
            fail(f"line {k}: simulated time {t} != step * dt = {step * dt}")
        predicted = wall * (nsteps - step) / step
        if abs(eta - predicted) > 1e-5 * max(predicted, wall) + 2e-6:
            fail(f"line {k}: ETA {eta} is not wall time x steps left / steps done = {predicted}")
    walls = [l[4] for l in lines]
    if walls != sorted(walls) or lines[-1][5] != 0.0:
        fail("wall time must not decrease and the last ETA must be 0")
    if abs(walls[-1] - loop) > 0.1 * loop + 0.05:
        fail(f"wall time at the end {walls[-1]} s differs from LIGGGHTS' Loop time {loop} s")

    # progress_wall T (progress off): a line whenever T s of wall time have passed since the
    # last one, so consecutive lines are at least T apart.
    name, gap = "progress_wall", 0.02
    peer, ep = start_peer(name, ["--dt-cfd", repr(dt * n), "--steps", str(nsteps // n)])
    rc, out = run_lammps(name, particle_vars(ep, dt=dt, nsteps=nsteps, thermo_every=nsteps,
                                             extra=f"check off progress off progress_wall {gap}"))
    finish_peer(peer, name)
    walls = [float(m.group(5)) for m in map(pat.search, out.splitlines()) if m]
    steps = [m.group(1) for m in map(pat.search, out.splitlines()) if m]
    print(f"progress_wall {gap}: {len(walls)} lines at coupling steps {steps[:5]}...")
    if rc != 0 or not walls:
        fail("progress_wall: expected exit 0 and at least one progress line")
    if any(b - a < gap * (1 - 1e-3) for a, b in zip([0.0] + walls, walls)):
        fail(f"progress_wall: lines closer than {gap} s of wall time: {walls}")


if MODE == "settling":
    settling("unix")
elif MODE == "settling-tcp":
    settling("tcp")
elif MODE == "settling-kernel":
    settling("kernel")
elif MODE == "stability":
    stability()
elif MODE == "startup-checks":
    startup_checks()
elif MODE == "progress":
    progress()
elif MODE == "momentum":
    momentum()
elif MODE == "momentum-mpi":
    momentum_mpi()
elif MODE == "two-runs":
    two_runs()
elif MODE == "run-length-mismatch":
    run_length_mismatch()
elif MODE == "run-token":
    run_token()
elif MODE == "peer-bad-input":
    peer_bad_input()
elif MODE == "peer-killed":
    peer_killed()
elif MODE == "peer-killed-mpi":
    peer_killed(2)
elif MODE == "peer-stopped":
    peer_stopped()
elif MODE == "dem-killed":
    dem_killed()
elif MODE == "mismatch-step-ratio":
    # dt_cfd = 2.2 dt_dem: not a whole number of DEM steps per coupling step.
    mismatch("mismatch_ratio", ["--dt-cfd", "2.2e-5", "--steps", "10"], "",
             ["cfd_time_step", "dem_time_step", "not a positive integer"])
elif MODE == "mismatch-drag-law":
    mismatch("mismatch_drag", ["--dt-cfd", "1e-4", "--steps", "10", "--drag-law", "SchillerNaumann"],
             "drag_law WenYu", ["drag_law"])
else:
    fail("unknown mode " + MODE)
print("PASS")
