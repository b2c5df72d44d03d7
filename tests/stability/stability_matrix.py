#!/usr/bin/env python3
"""The stability matrix of issue 13: runs every case of one row group, classifies its outcome
against the case's expectation and writes RESULTS/GROUP.json (render_table.py turns the files
into doc/stability.md).

usage: stability_matrix.py GROUP --liggghts EXE --peer EXE --drag-probe EXE [--foam EXE]
                           --work DIR --results DIR

Each case expects either
  runs   the run ends normally, and checks from independent physics hold: the kinetic energy
         never exceeds the initial energy + the work of gravity (+ the energy the contact
         springs / van der Waals wells held at the start), the total momentum of a collision
         without gravity is conserved to round-off, velocities match closed-form or RK4
         solutions of the particle equation (Schiller-Naumann written out here; for the other
         laws their beta of pcdd::core, whose values tests/core/test_drag_laws.cpp checks
         against the published formulas), drag finite;
  stops  the run stops at its start (no time step integrated) with an ERROR that names the
         limit, the value (compared with the formula computed here) and the largest safe
         setting.
Where a case has a default that does not stop (fix coupling/pcdd's 'check warn'), the default
run's outcome is recorded too (column 'with the default'). Exit status 1 if any case's outcome
differs from its expectation. Pure Python (no numpy); every process runs under a time-out."""
import argparse
import atexit
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd import ReadError, liggghts  # noqa: E402
from pcdd.proc import STARTED  # noqa: E402  (killed at exit)

PI = math.pi
# Particle and gas of the micro riser (doc/design.md §2).
D, RHO_P, RHO_G, MU, G = 54e-6, 930.0, 1.28, 1.7e-5, 9.81
E_REST = 0.5  # coefficient of restitution of the damped contacts below
SOCKDIR = tempfile.mkdtemp(prefix="pcdd-stab-")
atexit.register(shutil.rmtree, SOCKDIR, True)


# ---- physics written out here (independent of pcdd's code) -------------------------------

def mass(d, rho=RHO_P):
    return rho * PI * d ** 3 / 6.0


def contact_time(k, m_eff, e=E_REST):
    """Half damped period of m x'' + g x' + k x = 0 with the damping that gives restitution e."""
    return math.sqrt(m_eff / k) * math.sqrt(PI ** 2 + math.log(e) ** 2)


def damping_for_restitution(k, m_eff, e=E_REST):
    le = abs(math.log(e))
    return 2.0 * math.sqrt(m_eff * k) * le / math.sqrt(PI ** 2 + le ** 2)


def t_vdw(a, d=D, rho=RHO_P, h0=0.4e-9):
    """pi sqrt(m_eff/k), k = 2 A R_eff/(6 H0^3) the slope of A R_eff/(6 s^2) at H0 (equal spheres)."""
    m_eff = mass(d, rho) / 2.0
    k = 2.0 * a * (d / 4.0) / (6.0 * h0 ** 3)
    return PI * math.sqrt(m_eff / k)


def re_p(slip, d, eps=1.0):
    return eps * RHO_G * slip * d / MU


def beta_sn(slip, d):
    """Schiller-Naumann, beta = 3 pi mu d (1 + 0.15 Re^0.687) (Re < 1000), 0.44 above."""
    re = re_p(slip, d)
    if re < 1000.0:
        return 3 * PI * MU * d * (1 + 0.15 * re ** 0.687)
    return PI * d * d / 8.0 * 0.44 * RHO_G * slip


def terminal_velocity_sn(d, rho=RHO_P):
    """Root of beta_sn(v) v = (m - rho_g V) g, by bisection."""
    w = (mass(d, rho) - mass(d, RHO_G)) * G
    lo, hi = 0.0, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if beta_sn(mid, d) * mid > w:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def rk4_settling(d, t_end, dt, u=0.0, rho=RHO_P, v0=0.0, gravity=True):
    """m dv/dt = beta_SN(|u - v|) (u - v) - (m - rho_g V) g (z up), RK4; list of (t, v)."""
    m = mass(d, rho)
    w = (m - mass(d, RHO_G)) * G if gravity else 0.0

    def f(v):
        s = u - v
        return (beta_sn(abs(s), d) * s - w) / m
    out, v, t = [(0.0, v0)], v0, 0.0
    n = int(round(t_end / dt))
    for _ in range(n):
        k1 = f(v)
        k2 = f(v + 0.5 * dt * k1)
        k3 = f(v + 0.5 * dt * k2)
        k4 = f(v + dt * k3)
        v += dt * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0
        t += dt
        out.append((t, v))
    return out


# ---- running the programs ----------------------------------------------------------------

ARGS = None


def run(cmd, cwd, name, timeout=60, env=None):
    t0 = time.time()
    try:
        proc = subprocess.run(["nice"] + cmd, cwd=cwd, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, errors="replace",
                              timeout=timeout, env=env)
        rc, out = proc.returncode, proc.stdout
    except subprocess.TimeoutExpired as e:
        rc, out = "timeout", (e.stdout or b"").decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
    with open(os.path.join(cwd, name + ".screen"), "w") as f:
        f.write(out)
    return rc, out, time.time() - t0


def lines_starting(out, word):
    return [l.strip() for l in out.splitlines() if l.startswith(word)]


def thermo_rows(log_path):
    """Thermo rows of every run in a LIGGGHTS log, as dicts."""
    return liggghts.thermo_rows(log_path) if os.path.exists(log_path) else []


MATERIAL = """fix m1 all property/global kn peratomtypepair 1 {kn!r}
fix m2 all property/global kt peratomtypepair 1 {kn!r}
fix m3 all property/global gamman_abs peratomtypepair 1 {gamma!r}
fix m4 all property/global gammat_abs peratomtypepair 1 0.0
fix m6 all property/global coefficientFriction peratomtypepair 1 0.0
fix hA all property/global hamakerConstant peratomtypepair 1 {hamaker!r}
pair_style gran model hooke/stiffness tangential no_history absolute_damping on
pair_coeff * *
"""


def dem_input(path, particles, dt, nsteps, kn=10.0, gamma=0.0, hamaker=0.0, box=(-1e-3, 1e-3) * 3,
              boundary="f f f", gravity=0.0, fixes=(), late_fixes=(), thermo_every=1,
              thermo_extra="", skin=None, comm_cutoff=None, material=None):
    """A LIGGGHTS input: particles = list of (x, y, z, d, vx, vy, vz); gravity along -z."""
    xl, xh, yl, yh, zl, zh = box
    skin = skin if skin is not None else max(p[3] for p in particles)
    lines = ["atom_style granular", "atom_modify map array", f"boundary {boundary}", "newton off",
             "communicate single vel yes" + (f" cutoff {comm_cutoff!r}" if comm_cutoff else ""),
             "units si", f"region box block {xl!r} {xh!r} {yl!r} {yh!r} {zl!r} {zh!r} units box",
             "create_box 1 box", f"neighbor {skin!r} bin", "neigh_modify delay 0",
             material or MATERIAL.format(kn=kn, gamma=gamma, hamaker=hamaker), f"timestep {dt!r}"]
    for i, (x, y, z, d, vx, vy, vz) in enumerate(particles, start=1):
        lines += [f"create_atoms 1 single {x!r} {y!r} {z!r} units box",
                  f"set atom {i} diameter {d!r} density {RHO_P!r}", f"group p{i} id {i}",
                  f"velocity p{i} set {vx!r} {vy!r} {vz!r} units box"]
        if i > 2:  # LIGGGHTS allows 32 groups
            lines += [f"group p{i} delete"]
    lines += ["fix integr all nve/sphere"]
    if gravity:
        lines += [f"fix grav all gravity {gravity!r} vector 0.0 0.0 -1.0"]
    lines += list(fixes) + list(late_fixes)
    lines += ["compute kin all ke", "variable m atom mass", "variable mvx atom mass*vx",
              "variable mvy atom mass*vy", "variable mvz atom mass*vz", "variable mz atom mass*z",
              "compute px all reduce sum v_mvx", "compute py all reduce sum v_mvy",
              "compute pz all reduce sum v_mvz", "compute mz all reduce sum v_mz",
              "variable vmax atom sqrt(vx*vx+vy*vy+vz*vz)", "compute vmax all reduce max v_vmax"]
    n = min(len(particles), 2)
    cols = " ".join(f"v_x{i} v_z{i} v_vx{i} v_vz{i}" for i in range(1, n + 1))
    for i in range(1, n + 1):
        lines += [f"variable x{i} equal x[{i}]", f"variable z{i} equal z[{i}]",
                  f"variable vx{i} equal vx[{i}]", f"variable vz{i} equal vz[{i}]"]
    lines += [f"thermo_style custom step time atoms c_kin c_px c_py c_pz c_mz c_vmax {cols} {thermo_extra}",
              "thermo_modify format float %.17g lost ignore", f"thermo {thermo_every}",
              f"run {nsteps}"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def run_dem(work, name, **kw):
    os.makedirs(work, exist_ok=True)
    dem_input(os.path.join(work, name + ".in"), **kw)
    rc, out, sec = run([ARGS.liggghts, "-in", name + ".in", "-log", name + ".log"], work, name)
    return dict(rc=rc, out=out, sec=sec, rows=thermo_rows(os.path.join(work, name + ".log")),
                errors=lines_starting(out, "ERROR"), warnings=lines_starting(out, "WARNING"))


def coupling_fix(endpoint, extra=""):
    return (f"fix cpl all coupling/pcdd transport socket endpoint {endpoint} connect_timeout 20 "
            f"read_timeout 20 {extra}")


def run_coupled(work, name, peer_args, n_per_cpl, cpl_extra="", **kw):
    """pcdd-liggghts coupled with uniform_gas_peer over a UNIX socket."""
    os.makedirs(work, exist_ok=True)
    endpoint = "unix:" + os.path.join(SOCKDIR, name + ".sock")
    nsteps = kw["nsteps"]
    assert nsteps % n_per_cpl == 0
    report = os.path.join(work, name + ".report")
    if os.path.exists(report):
        os.remove(report)
    peer_out = open(os.path.join(work, name + ".peer.out"), "w")
    peer = subprocess.Popen([ARGS.peer, "--endpoint", endpoint, "--connect-timeout", "20",
                             "--read-timeout", "20", "--report", report,
                             "--dt-cfd", repr(kw["dt"] * n_per_cpl), "--steps",
                             str(nsteps // n_per_cpl)] + peer_args,
                            stdout=peer_out, stderr=subprocess.STDOUT, cwd=work)
    STARTED.append(peer)
    kw = dict(kw)
    kw["late_fixes"] = list(kw.get("late_fixes", ())) + [coupling_fix(endpoint, cpl_extra)]
    kw.setdefault("thermo_extra", "f_cpl[1] f_cpl[2] f_cpl[3] f_cpl[4]")
    r = run_dem(work, name, **kw)
    try:
        r["peer_rc"] = peer.wait(timeout=30 if r["rc"] == 0 else 5)
    except subprocess.TimeoutExpired:
        peer.kill()
        r["peer_rc"] = "timeout"
    peer_out.close()
    r["peer_out"] = open(os.path.join(work, name + ".peer.out")).read()
    return r


# ---- classification ----------------------------------------------------------------------

RESULTS = []
FAILED = []


def first(lines, pattern=""):
    for l in lines:
        if pattern in l:
            return l
    return ""


def short(text, n=700):
    text = re.sub(r" \(/[^()]*:\d+\)", "", " ".join(text.split()))  # LIGGGHTS' (source:line)
    return text if len(text) <= n else text[:n - 3] + "..."


def record(group, case, params, expected, outcome, message, checks, default=""):
    """checks: list of (description, passed). The case passes iff the outcome class equals
    the expectation and every check passed."""
    ok_checks = all(p for _, p in checks)
    passed = outcome.split(":")[0].split(" ")[0] == expected and ok_checks
    RESULTS.append(dict(group=group, case=case, parameters=params, expected=expected,
                        outcome=outcome, message=short(message), default=default,
                        checks=[dict(check=c, passed=bool(p)) for c, p in checks],
                        passed=passed))
    mark = "ok  " if passed else "FAIL"
    print(f"[{mark}] {group}/{case}: expected {expected}; {outcome}")
    for c, p in checks:
        print(f"        {'+' if p else '-'} {c}")
    if message:
        print(f"        message: {short(message, 300)}")
    if default:
        print(f"        with the default: {default}")
    if not passed:
        FAILED.append(f"{group}/{case}")


def number_after(text, label):
    m = re.search(re.escape(label) + r"\s*([-+0-9.eE]+)", text)
    return float(m.group(1)) if m else float("nan")


def rel(a, b):
    return abs(a - b) / abs(b) if b else abs(a)


def stopped_at_start(r):
    """Non-zero exit, an ERROR, and no time step integrated (no thermo row past step 0)."""
    steps = [row["Step"] for row in r["rows"]]
    return r["rc"] != 0 and bool(r["errors"]) and all(s == 0 for s in steps)


def finite_rows(rows, keys):
    return all(math.isfinite(row[k]) for row in rows for k in keys if k in row)


# ---- groups ------------------------------------------------------------------------------

def collision(work, name, kn, dt, d1=D, d2=D, n_cpl=10, cpl_extra="", coupled=True, v=0.05,
              fixes=(), hamaker=0.0):
    """Head-on collision of two spheres along x, no gravity, restitution E_REST (damping from
    the formula above for the pair's m_eff), gas at rest (uniform_gas_peer, riser gas)."""
    m1, m2 = mass(d1), mass(d2)
    m_eff = m1 * m2 / (m1 + m2)
    tc = contact_time(kn, m_eff)
    # The lighter particle moves, the heavier one comes at it with the opposite momentum:
    # total momentum 0.
    v1, v2 = v, -v * m1 / m2
    gap = (v1 - v2) * 2.0 * dt
    nsteps = max(40, int(math.ceil((2.0 * dt + 4.0 * tc) / dt)))
    nsteps = int(math.ceil(nsteps / n_cpl) * n_cpl)
    x1, x2 = -(d1 / 2 + gap / 2), d2 / 2 + gap / 2
    parts = [(x1, 0.0, 0.0, d1, v1, 0.0, 0.0), (x2, 0.0, 0.0, d2, v2, 0.0, 0.0)]
    kw = dict(particles=parts, dt=dt, nsteps=nsteps, kn=kn,
              gamma=damping_for_restitution(kn, m_eff), box=(-2e-3, 2e-3, -1e-3, 1e-3, -1e-3, 1e-3),
              skin=max(d1, d2), fixes=fixes, hamaker=hamaker)
    if coupled:
        r = run_coupled(work, name, [], n_cpl, cpl_extra=cpl_extra, **kw)
    else:
        r = run_dem(work, name, **kw)
    r.update(tc=tc, m1=m1, m2=m2, v1=v1, v2=v2, ke0=0.5 * m1 * v1 ** 2 + 0.5 * m2 * v2 ** 2)
    return r


def collision_checks(r, want_restitution):
    """Energy never above the initial (no gravity), momentum conserved to round-off, e."""
    rows = r["rows"]
    checks = [("exit status 0 (both programs)", r["rc"] == 0 and r.get("peer_rc", 0) == 0)]
    if not rows:
        return checks + [("thermo output", False)], "no output"
    fin = finite_rows(rows, ("kin", "px", "vx1", "vx2"))
    checks.append(("every value finite", fin))
    ke_max = max(row["kin"] for row in rows) if fin else float("inf")
    p_scale = r["m1"] * abs(r["v1"])
    p_dev = max(abs(row["px"]) for row in rows) if fin else float("inf")
    checks.append((f"kinetic energy never above the initial: max KE/KE0 = {ke_max / r['ke0']:.6g} "
                   f"(<= 1 + 1e-12)", ke_max <= r["ke0"] * (1 + 1e-12)))
    checks.append((f"total momentum conserved: max |p_x|/(m1 |v1|) = {p_dev / p_scale:.2e} (<= 1e-12)",
                   p_dev <= 1e-12 * p_scale))
    summary = f"max KE/KE0 {ke_max / r['ke0']:.4g}, max |p|/(m v) {p_dev / p_scale:.1e}"
    if fin:
        # Restitution: checked (2 %) where the contact is resolved by >= 50 steps; reported
        # elsewhere (an accuracy figure, not a stability one: 20 steps give +3 %).
        last = rows[-1]
        e = (last["vx2"] - last["vx1"]) / (r["v1"] - r["v2"])
        if want_restitution:
            checks.append((f"restitution {e:.4f} vs the damping's {E_REST} (2 %; contact "
                           f"resolved by >= 50 steps)", abs(e - E_REST) <= 0.02 * E_REST))
        summary += f", e = {e:.4f}"
    return checks, summary


def stop_checks(r, limit_text, symbol, value, stop_steps):
    """An ERROR at the start naming the limit, the time scale and the largest safe step."""
    e = first(r["errors"], limit_text)
    v = number_after(e, f"{symbol} = ")
    safe = number_after(e, f"{symbol}/{stop_steps:g} = ")
    if math.isnan(safe):
        safe = number_after(e, "the largest safe DEM step is")
    return [("stopped at the start: non-zero exit, ERROR, no step integrated", stopped_at_start(r)),
            (f"the ERROR names the limit ('{limit_text}')", bool(e)),
            (f"it names {symbol} = {v:.6g} s vs {value:.6g} s from the formula here (1e-5)",
             rel(v, value) <= 1e-5),
            (f"it names the largest safe step {symbol}/{stop_steps:g} = {safe:.6g} s vs "
             f"{value / stop_steps:.6g} s (1e-5)", rel(safe, value / stop_steps) <= 1e-5)], e


def default_summary(r):
    w = first(r["warnings"], "stop limit")
    if r["rc"] != 0:
        return f"stops (exit {r['rc']}): {short(first(r['errors']) or r['out'][-300:], 200)}"
    checks, s = collision_checks(r, False)
    bounded = all(p for _, p in checks)
    return (f"runs{' with a WARNING naming the stop limit' if w else ''}; "
            f"{'energy bounded' if bounded else 'energy NOT bounded'} ({s})")


def contact_case(group, case, params, kn, dt, stop):
    name = case.replace(" ", "_").replace("/", "_")
    work = os.path.join(ARGS.work, name)
    r = collision(work, name, kn, dt)
    steps = r["tc"] / dt
    if not stop:
        checks, s = collision_checks(r, steps >= 50 * (1 - 1e-9))
        warn = first(r["warnings"], "contact time")
        outcome = f"runs: {s}; t_c = {r['tc']:.4g} s = {steps:.3g} steps"
        record(group, case, params, "runs", outcome if all(p for _, p in checks) else "fails: " + s,
               warn, checks)
        return
    default = default_summary(r)
    r2 = collision(work, name + "_check_error", kn, dt, cpl_extra="check error")
    checks, e = stop_checks(r2, "exceeds the stop limit of the contact time", "t_c", r["tc"], 5)
    ok = all(p for _, p in checks)
    record(group, case, params + ", check error", "stops",
           ("stops: " if ok else "fails: ") + f"t_c = {r['tc']:.4g} s = {steps:.3g} steps", e,
           checks, default=default)
    # DEM only, with fix cohesion/hamaker (A 1e-20 J): its own check of the contact time.
    r3 = collision(work, name + "_dem_only", kn, dt, coupled=False, hamaker=1e-20,
                   fixes=["fix vdw all cohesion/hamaker s_max 1e-6"])
    checks, e = stop_checks(r3, "exceeds the stop limit of the contact time", "t_c", r["tc"], 5)
    ok = all(p for _, p in checks)
    dem_params = params.replace(", coupled (gas at rest)", "").replace(", coupled", "")
    record(group, case + ", DEM only", dem_params +
           ", DEM only, fix cohesion/hamaker (A 1e-20 J, default check error)", "stops",
           ("stops: " if ok else "fails: ") + f"t_c = {r['tc']:.4g} s = {steps:.3g} steps", e, checks)


def group_contact():
    dt = 1e-7
    m_eff = mass(D) / 2
    for kn in (10.0, 1e3, 1e4, 1e5, 1e7):
        tc = contact_time(kn, m_eff)
        contact_case("contact", f"kn {kn:g} N/m", "d 54 um, dt_DEM 1e-7 s, e 0.5, coupled (gas at rest)",
                     kn, dt, stop=tc / dt < 5)
    group_hertz()


def group_timestep():
    kn = 10.0
    tc = contact_time(kn, mass(D) / 2)
    for div in (50, 20, 10, 6, 2, 1.4):
        contact_case("timestep", f"dt = t_c/{div:g}", f"kn 10 N/m, d 54 um, t_c {tc:.4g} s, coupled",
                     kn, tc / div, stop=div < 5)


def settle(work, name, d, dt, n_cpl, t_end, peer_extra=(), u=0.0, gravity=True, v0=0.0,
           cpl_extra="", thermo_every=None):
    """One particle from (rest or v0 along z) in a uniform gas (velocity u along z), hydrostatic
    pressure gradient with gravity; uniform_gas_peer."""
    nsteps = int(round(t_end / dt))
    peer = ["--gas-velocity", "0", "0", repr(u)] + list(peer_extra)
    if gravity:
        peer += ["--pressure-gradient", "0", "0", repr(-RHO_G * G)]
    kw = dict(particles=[(0.0, 0.0, 0.0, d, 0.0, 0.0, v0)], dt=dt, nsteps=nsteps, kn=1e-7,
              box=(-0.02, 0.02, -0.02, 0.02, -0.05, 0.05), gravity=G if gravity else 0.0,
              thermo_every=thermo_every or n_cpl, skin=1e-3)
    return run_coupled(work, name, peer, n_cpl, cpl_extra=cpl_extra, **kw)


def settle_checks(r, d, dt_ref, u=0.0, gravity=True, v0=0.0, terminal=False):
    rows = r["rows"]
    checks = [("exit status 0 (both programs)", r["rc"] == 0 and r.get("peer_rc", 0) == 0)]
    if not rows:
        return checks + [("thermo output", False)], "no output"
    fin = finite_rows(rows, ("kin", "vz1", "z1"))
    checks.append(("every value finite", fin))
    if not fin:
        return checks, "non-finite values"
    m = mass(d)
    w = (m - mass(d, RHO_G)) * G if gravity else 0.0
    z0 = rows[0]["z1"]
    ke0 = 0.5 * m * v0 ** 2
    # Gas at rest: KE <= KE0 + work of weight - buoyancy. A moving gas may add its drag work:
    # only checked for u = 0.
    if u == 0.0:
        excess = max(row["kin"] - (ke0 + w * (z0 - row["z1"])) for row in rows)
        scale = max(ke0 + w * abs(z0 - rows[-1]["z1"]), 1e-300)
        checks.append((f"kinetic energy never above KE0 + work of gravity (excess/scale "
                       f"{excess / scale:.1e} <= 1e-9)", excess <= 1e-9 * scale))
    t_end = rows[-1]["Time"]
    ref = rk4_settling(d, t_end, dt_ref, u=u, v0=v0, gravity=gravity)
    by_t = {round(t / dt_ref): v for t, v in ref}
    worst = 0.0
    for row in rows[1:]:
        vr = by_t[round(row["Time"] / dt_ref)]
        worst = max(worst, abs(row["vz1"] - vr) / max(abs(vr), abs(u - v0) * 1e-3, 1e-300))
    checks.append((f"velocity vs RK4 of the Schiller-Naumann particle equation: largest "
                   f"relative difference {worst:.2e} (<= 2e-2)", worst <= 2e-2))
    summary = f"v(end) {rows[-1]['vz1']:.5g} m/s, RK4 difference {worst:.1e}"
    if terminal:
        vt = terminal_velocity_sn(d)
        err = rel(-rows[-1]["vz1"], vt)
        checks.append((f"terminal velocity {-rows[-1]['vz1']:.6g} m/s vs the Schiller-Naumann "
                       f"root {vt:.6g} m/s (1e-4)", err <= 1e-4))
        summary += f", terminal {-rows[-1]['vz1']:.5g} m/s (SN root {vt:.5g})"
    return checks, summary


def group_size():
    dt, n = 1e-5, 100  # dt_CFD 1e-3 s
    for d_um in (5, 20, 54, 150, 500):
        d = d_um * 1e-6
        tau = RHO_P * d * d / (18 * MU)
        name = f"d_{d_um}um"
        t_end = 0.05
        r = settle(os.path.join(ARGS.work, name), name, d, dt, n, t_end)
        checks, s = settle_checks(r, d, 1e-5, terminal=t_end > 20 * tau)
        ok = all(p for _, p in checks)
        record("size", f"d {d_um} um", f"rho_p 930, riser gas, tau_p {tau:.3g} s, dt_DEM 1e-5 s "
               f"= {dt / tau:.3g} tau_p, dt_CFD 1e-3 s = {n * dt / tau:.3g} tau_p, 0.05 s",
               "runs", ("runs: " if ok else "fails: ") + s,
               first(r["warnings"], "relaxation"), checks)


_LAWS = []


def drag_laws():
    """Every law of pcdd::core: the registry (drag_probe --list), the one list of names."""
    if not _LAWS:
        out = subprocess.run([ARGS.drag_probe, "--list"], stdout=subprocess.PIPE, text=True,
                             timeout=30, check=True).stdout.split()
        if not out:
            sys.exit("stability_matrix.py: drag_probe --list gave no drag law")
        _LAWS.extend(out)
    return _LAWS


EPS_GRID = (0.2, 0.36, 0.5, 0.8 - 1e-9, 0.8, 1 - 66 / (720 * 2.5 ** 3), 1.0)
SLIP_GRID = (0.0, 1e-3, 0.1, 1.7, 30.0)


def probe(points):
    """beta of pcdd::core for (law, eps, slip) points (d = 54 um, riser gas)."""
    text = "".join(f"{law} {eps!r} {slip!r} {D!r} {RHO_G!r} {MU!r}\n" for law, eps, slip in points)
    proc = subprocess.run([ARGS.drag_probe], input=text, stdout=subprocess.PIPE, text=True,
                          timeout=30, check=True)
    out = {}
    for line, pt in zip(proc.stdout.splitlines(), points):
        words = line.split(None, 3)
        out[pt] = float(words[3]) if not words[3].startswith("error") else words[3]
    return out


def law_limits(law, b):
    """What the numbers show about each law's limits (for the table)."""
    s3 = 3 * PI * MU * D
    notes = [f"Stokes limit at eps 1: {b[(law, 1.0, 0.0)] / s3:.4g} x 3 pi mu d, "
             f"at eps 0.36: {b[(law, 0.36, 0.0)] / s3:.4g} x, at eps 0.2: {b[(law, 0.2, 0.0)] / s3:.4g} x"]
    if law not in ("SchillerNaumann", "Ergun"):
        notes.append(f"lone sphere (eps 1) at slip 1.7 m/s (Re {re_p(1.7, D):.3g}): "
                     f"{b[(law, 1.0, 1.7)] / beta_sn(1.7, D):.4g} x Schiller-Naumann")
    if law == "Gidaspow":
        notes.append(f"switch at eps 0.8: beta jumps by x{b[(law, 0.8, 0.1)] / b[(law, 0.8 - 1e-9, 0.1)]:.4g} "
                     f"(slip 0.1 m/s; Ergun below, Wen-Yu from 0.8)")
    if law == "Ergun":
        notes.append(f"eps -> 1: the viscous term 150 phi^2 mu/(eps d^2) vanishes, beta(eps 1, slip "
                     f"0.1 m/s) = {b[(law, 1.0, 0.1)] / beta_sn(0.1, D):.3g} x Schiller-Naumann, "
                     f"0 at zero slip: a packed-bed law, no drag on a lone particle")
    if law == "SchillerNaumann":
        notes.append("ignores eps (single sphere)")
    return "; ".join(notes)


def group_drag():
    points = [(law, e, s) for law in drag_laws() for e in EPS_GRID for s in SLIP_GRID]
    points += [(law, 0.0, 0.1) for law in drag_laws()]
    b = probe(points)
    dt, n = 1e-5, 10
    for law in drag_laws():
        checks = []
        bad = [(e, s) for e in EPS_GRID for s in SLIP_GRID
               if not (isinstance(b[(law, e, s)], float) and math.isfinite(b[(law, e, s)])
                       and (b[(law, e, s)] > 0 or (law == "Ergun" and e == 1.0 and s == 0.0)))]
        checks.append((f"beta finite and > 0 at eps {EPS_GRID[0]:g}..1, slip 0..30 m/s "
                       f"({len(EPS_GRID) * len(SLIP_GRID)} points; Ergun's 0 at eps 1, slip 0 "
                       f"excepted){': fails at ' + str(bad) if bad else ''}", not bad))
        # beta's value is each law's business: tests/core/test_drag_laws.cpp checks every law on
        # this grid against its published formula (kGridValues). Here: finite, refusals, runs.
        refused = b[(law, 0.0, 0.1)]
        checks.append(("eps = 0 refused with an error naming 'porosity'",
                       isinstance(refused, str) and "porosity" in refused))
        # Coupled: zero slip (particle at the gas velocity) stays there; at eps 0.36 (the
        # kernel floor, cell porosity of the peer) a particle at rest relaxes as the analytic
        # drag step with pcdd::core's beta there says.
        name = "zero_slip_" + law
        u = (0.3, 0.0, -0.1)
        kw = dict(particles=[(0.0, 0.0, 0.0, D, u[0], u[1], u[2])], dt=dt, nsteps=10 * n, kn=1e-7,
                  box=(-0.02, 0.02, -0.02, 0.02, -0.02, 0.02), skin=1e-3, thermo_every=1)
        r = run_coupled(os.path.join(ARGS.work, name), name,
                        ["--drag-law", law, "--gas-velocity"] + [repr(c) for c in u], n, **kw)
        dev = max(max(abs(row["vx1"] - u[0]), abs(row["vz1"] - u[2])) for row in r["rows"]) \
            if r["rows"] else float("inf")
        checks.append((f"coupled, zero slip (v = u, no gravity): exit 0, largest |v - u| "
                       f"{dev:.1e} m/s over 10 coupling steps (<= 1e-15)",
                       r["rc"] == 0 and r["peer_rc"] == 0 and dev <= 1e-15))
        name = "packed_" + law
        kw = dict(particles=[(0.0, 0.0, 0.0, D, 0.0, 0.0, 0.0)], dt=dt, nsteps=n, kn=1e-7,
                  box=(-0.02, 0.02, -0.02, 0.02, -0.02, 0.02), skin=1e-3, thermo_every=n)
        r = run_coupled(os.path.join(ARGS.work, name), name,
                        ["--drag-law", law, "--cell-porosity", "0.36", "--gas-velocity", "0.1", "0", "0"],
                        n, **kw)
        v_ref = 0.1 * (1 - math.exp(-n * dt * b[(law, 0.36, 0.1)] / mass(D)))
        v = r["rows"][-1]["vx1"] if r["rows"] else float("nan")
        checks.append((f"coupled, cell porosity 0.36, gas 0.1 m/s: v after one interval "
                       f"{v:.10g} vs 0.1 (1 - exp(-dt beta/m)) = {v_ref:.10g} m/s, beta of "
                       f"pcdd::core at eps 0.36 (1e-9)",
                       r["rc"] == 0 and rel(v, v_ref) <= 1e-9))
        ok = all(p for _, p in checks)
        record("drag", law, "d 54 um, riser gas; eps 0.2 (cell alphaMin), 0.36 (kernel floor), 0.5, "
               "0.8-, 0.8, 0.994 (lone particle), 1; slip 0, 1e-3, 0.1, 1.7, 30 m/s",
               "runs", ("runs: " if ok else "fails: ") + law_limits(law, b), "", checks)


def quintic_3d(r, h):
    """The quintic spline of doc/design.md §1.1 in 3D, sigma = 1/(120 pi h^3), support 3h."""
    q = r / h
    w = 0.0
    for edge, c in ((3.0, 1.0), (2.0, -6.0), (1.0, 15.0)):
        if q < edge:
            w += c * (edge - q) ** 5
    return w / (120.0 * PI * h ** 3)


def read_dump(path):
    """The last snapshot of a dump custom file: list of dicts ([] if it has no whole frame: a
    run that died while writing it fails the per-particle check)."""
    try:
        frame = liggghts.read_frame(path, -1)
    except ReadError:
        return []
    return [dict(zip(frame.columns, map(float, r))) for r in frame.rows]


def kernel_drag_case(case, params, positions, lam, h, floor=0.36, law="PCDD"):
    """Particles at rest in a gas moving at 0.1 m/s along x, a drag law (PCDD unless given) on
    the kernel porosity of fix porosity/kernel (lambda given); the porosity of every particle
    against the kernel sum computed here, and its velocity after one coupling interval against
    the analytic drag step with the law's beta (pcdd::core, drag_probe) at that porosity."""
    dt, n, u = 1e-5, 10, 0.1
    name = case.replace(" ", "_")
    work = os.path.join(ARGS.work, name)
    fmt = '"%d %.17g %.17g %.17g %.17g %.17g"'
    fixes = [f"fix eps all porosity/kernel h {h!r} dim 3 lambda {lam!r} every 1",
             f"dump d all custom {n} eps.dump id x y z vx f_eps", f"dump_modify d format {fmt}"]
    parts = [(x, y, z, D, 0.0, 0.0, 0.0) for x, y, z in positions]
    span = max(max(abs(c) for c in p) for p in positions) + 1e-3
    r = run_coupled(work, name, ["--drag-law", law, "--porosity-source", "kernel",
                                 "--gas-velocity", repr(u), "0", "0"], n,
                    cpl_extra=f"porosity f_eps porosity_source kernel drag_law {law}",
                    particles=parts, dt=dt, nsteps=n, kn=10.0, box=(-span, span) * 3, skin=D,
                    fixes=fixes, thermo_every=n,
                    thermo_extra="f_eps[1] f_eps[2] f_eps[3] f_cpl[1] f_cpl[2] f_cpl[3] f_cpl[4]")
    vol = mass(D, 1.0)

    def kernel_eps(pos):
        e = [1.0 - lam * sum(quintic_3d(math.dist(xi, xj), h) * vol for xj in pos) for xi in pos]
        return [max(x, floor) for x in e], sum(1 for x in e if x < floor)
    eps_ref, clamped_ref = kernel_eps(positions)  # step 0: what the drag of interval 1 used
    checks = [("exit status 0 (both programs)", r["rc"] == 0 and r.get("peer_rc", 0) == 0)]
    snap = read_dump(os.path.join(work, "eps.dump")) if os.path.exists(os.path.join(work, "eps.dump")) else []
    if len(snap) != len(positions) or not r["rows"]:
        return r, checks + [("per-particle output", False)], (clamped_ref, -1)
    snap.sort(key=lambda a: a["id"])
    eps_end, clamped_end = kernel_eps([(a["x"], a["y"], a["z"]) for a in snap])
    eps_err = max(abs(a["f_eps"] - e) for a, e in zip(snap, eps_end))
    checks.append((f"epsilon_i at the end = max(1 - lambda sum W V, {floor}) from the kernel sum here: "
                   f"largest difference {eps_err:.1e} (<= 1e-9)", eps_err <= 1e-9))
    v_err = 0.0
    beta = probe([(law, e, u) for e in eps_ref])
    for a, e in zip(snap, eps_ref):
        v_ref = u * (1 - math.exp(-n * dt * beta[(law, e, u)] / mass(D)))
        v_err = max(v_err, rel(a["vx"], v_ref))
    checks.append((f"{law}: drag finite, every velocity after one interval = 0.1 (1 - exp(-dt "
                   f"beta(eps_i)/m)), beta of pcdd::core at the eps_i here (largest relative "
                   f"difference {v_err:.1e} <= 1e-9)",
                   all(math.isfinite(a["vx"]) for a in snap) and v_err <= 1e-9))
    return r, checks, (clamped_ref, clamped_end)


def group_porosity():
    a = 1.02 * D
    lattice = [((i - 2) * a, (j - 2) * a, (k - 2) * a) for i in range(5) for j in range(5)
               for k in range(5)]
    r, checks, (clamped, clamped_end) = kernel_drag_case("towards packing", "", lattice, 3.0, 2.5 * D)
    rows = r["rows"]
    w = first(r["warnings"], "raised to the porosity floor")
    checks.append((f"the clamp fires: {clamped} (step 0) and {clamped_end} (step 10) of "
                   f"{len(lattice)} below the floor by the kernel sum here; f_eps[2] = "
                   f"{[row.get('eps[2]') for row in rows]}",
                   clamped > 0 and [row.get("eps[2]") for row in rows] == [clamped, clamped_end]))
    checks.append((f"reported: a WARNING naming {clamped} at step 0",
                   w.startswith(f"WARNING: fix porosity/kernel: {clamped} particle(s) raised") and "step 0" in w))
    end = first([l for l in r["out"].splitlines()], "clamps to the floor")
    total = rows[-1].get("eps[3]", -1) if rows else -1
    # every 1: 11 evaluations (steps 0..10); the particles move by < 1e-6 d, none is near the floor
    checks.append((f"counted over the run: '{short(end, 120)}' = f_eps[3] = 11 evaluations x {clamped}",
                   clamped == clamped_end and total == 11 * clamped and
                   f" {11 * clamped} clamps to the floor 0.36 in total" in end))
    ok = all(p for _, p in checks)
    record("porosity", "towards packing", "5 x 5 x 5 cubic lattice, spacing 1.02 d (solid "
           "fraction 0.49), lambda 3, h 2.5 d, PCDD on the kernel porosity, gas 0.1 m/s",
           "runs", ("runs: " if ok else "fails: ") + f"{clamped} of 125 clamped to 0.36 (each of 11 evaluations), drag finite",
           w, checks)
    checks = []
    others = [law for law in drag_laws() if law != "PCDD"]
    for law in others:
        r, c, (n0, n1) = kernel_drag_case(f"towards packing {law}", "", lattice, 3.0, 2.5 * D, law=law)
        checks += [(f"{law}: {c[0][0]}", c[0][1])] + c[1:] + [
            (f"{law}: {n0} clamped (step 0)", n0 == clamped)]
    ok = all(p for _, p in checks)
    record("porosity", "towards packing, the other drag laws", "the same lattice, each of the "
           f"other {len(others)} laws on the kernel porosity", "runs", ("runs: " if ok else "fails: ") +
           f"{clamped} of 125 clamped, drag finite and as each law gives at the floor", "", checks)
    eps1 = 1 - 66 * D ** 3 / (720 * (2.5 * D) ** 3)
    r, checks, _ = kernel_drag_case("towards 1 (lone particle)", "", [(0.0, 0.0, 0.0)], 1.0, 2.5 * D)
    ok = all(p for _, p in checks)
    record("porosity", "towards 1 (lone particle)", "one particle, lambda 1, h 2.5 d: epsilon = 1 - "
           f"66 d^3/(720 h^3) = {eps1:.6f}, PCDD, gas 0.1 m/s", "runs",
           ("runs: " if ok else "fails: ") + f"epsilon {eps1:.6f}, drag = PCDD at it", "", checks)


def group_hamaker():
    h0, s_max = 0.4e-9, 1e-6
    m = mass(D)
    for a, dt in ((1e-20, 1e-7), (1e-19, 1e-7), (1e-18, 1e-7), (1e-18, 4e-8), (1e-18, 2e-8)):
        tv = t_vdw(a)
        bond = a * D / (24 * h0 ** 2) / (m * G)
        case = f"A {a:g} J, dt {dt:g} s"
        name = f"A{a:g}_dt{dt:g}"
        sep = D + h0
        parts = [(0.0, 0.0, 0.0, D, 0.01, 0.0, 0.0), (sep, 0.0, 0.0, D, -0.01, 0.005, 0.0),
                 (sep / 2, sep * math.sqrt(3) / 2, 0.0, D, 0.0, -0.005, 0.002)]
        t_end = 2e-5
        nsteps = int(round(t_end / dt))
        dist = [f"variable r{i}{j} equal sqrt((x[{i}]-x[{j}])^2+(y[{i}]-y[{j}])^2+(z[{i}]-z[{j}])^2)"
                for i, j in ((1, 2), (1, 3), (2, 3))]
        r = run_dem(os.path.join(ARGS.work, name), name, particles=parts, dt=dt, nsteps=nsteps,
                    kn=10.0, gamma=damping_for_restitution(10.0, m / 2), hamaker=a, gravity=G,
                    fixes=[f"fix vdw all cohesion/hamaker h0 {h0!r} s_max {s_max!r}"] + dist,
                    thermo_every=max(1, nsteps // 200), thermo_extra="f_vdw v_r12 v_r13 v_r23")
        params = (f"3 touching spheres d 54 um, Bond number {bond:.3g}, t_vdW {tv:.3g} s "
                  f"(dt = t_vdW/{tv / dt:.3g}), gravity, e 0.5")
        if tv / dt < PI / 2:
            checks, e = stop_checks(r, "exceeds the stop limit of the van der Waals time scale at H0",
                                    "t_vdW", tv, PI / 2)
            ok = all(p for _, p in checks)
            record("hamaker", case, params, "stops", ("stops: " if ok else "fails: ") +
                   f"dt = t_vdW/{tv / dt:.3g}", e, checks)
            continue
        checks, summary = agglomerate_checks(r, m)
        ok = all(p for _, p in checks)
        record("hamaker", case, params, "runs", ("runs: " if ok else "fails: ") + summary,
               first(r["warnings"], "van der Waals"), checks)
    # Coupled (fix coupling/pcdd makes the check, with its own keyword 'check'): A = 1e-18 J at
    # 1e-7 s with 'check error' stops; the default 'check warn' is recorded.
    a, dt = 1e-18, 1e-7
    tv = t_vdw(a)
    sep = D + h0
    parts = [(0.0, 0.0, 0.0, D, 0.01, 0.0, 0.0), (sep, 0.0, 0.0, D, -0.01, 0.005, 0.0),
             (sep / 2, sep * math.sqrt(3) / 2, 0.0, D, 0.0, -0.005, 0.002)]
    dist = [f"variable r{i}{j} equal sqrt((x[{i}]-x[{j}])^2+(y[{i}]-y[{j}])^2+(z[{i}]-z[{j}])^2)"
            for i, j in ((1, 2), (1, 3), (2, 3))]
    kw = dict(particles=parts, dt=dt, nsteps=200, kn=10.0, gamma=damping_for_restitution(10.0, m / 2),
              hamaker=a, gravity=G, fixes=[f"fix vdw all cohesion/hamaker h0 {h0!r} s_max {s_max!r}"] + dist,
              thermo_every=1, thermo_extra="f_vdw v_r12 v_r13 v_r23 f_cpl[1]",
              box=(-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3))
    name = "coupled_A1e-18_default"
    r = run_coupled(os.path.join(ARGS.work, name), name, [], 10, **kw)
    dchecks, dsum = agglomerate_checks(r, m)
    w = first(r["warnings"], "stop limit")
    default = (f"runs{' with a WARNING naming the stop limit' if w else ''}; "
               f"{'bounded' if all(p for _, p in dchecks) else 'NOT bounded'} ({dsum})") \
        if r["rc"] == 0 else f"stops (exit {r['rc']})"
    name = "coupled_A1e-18_check_error"
    r = run_coupled(os.path.join(ARGS.work, name), name, [], 10, cpl_extra="check error", **kw)
    checks, e = stop_checks(r, "exceeds the stop limit of the van der Waals time scale at H0", "t_vdW",
                            tv, PI / 2)
    ok = all(p for _, p in checks)
    record("hamaker", "A 1e-18 J, dt 1e-07 s, coupled", "as above, coupled to uniform_gas_peer (gas at "
           "rest), fix coupling/pcdd check error", "stops",
           ("stops: " if ok else "fails: ") + f"dt = t_vdW/{tv / dt:.3g}", e, checks, default=default)


def agglomerate_checks(r, m):
    """Energy (KE in the centre-of-mass frame + E_vdW + contact springs) and cohesion of the
    three-sphere agglomerate of group_hamaker."""
    s_max = 1e-6
    rows = r["rows"]
    checks = [("exit status 0", r["rc"] == 0 and r.get("peer_rc", 0) == 0)]
    fin = bool(rows) and finite_rows(rows, ("kin", "px", "py", "pz", "vdw", "r12", "r13", "r23"))
    checks.append(("every value finite", fin))
    summary = "non-finite"
    if fin:
        mt = 3 * m

        def internal(row):
            """KE in the centre-of-mass frame + van der Waals energy + the contact springs'
            energy 1/2 kn (d - r)^2 (gravity acts on the centre of mass only)."""
            ke = row["kin"] - (row["px"] ** 2 + row["py"] ** 2 + row["pz"] ** 2) / (2 * mt)
            el = sum(0.5 * 10.0 * max(0.0, D - row[k]) ** 2 for k in ("r12", "r13", "r23"))
            return ke + row["vdw"] + el, ke + el
        e0 = internal(rows[0])[0]
        scale = max(internal(row)[1] for row in rows)
        excess = max(internal(row)[0] - e0 for row in rows)
        checks.append((f"energy bounded: KE (centre-of-mass frame) + E_vdW + contact springs "
                       f"never above the initial value (damping only takes energy) by more "
                       f"than 1 % of the largest KE + spring energy (largest excess "
                       f"{excess / scale:.2e} of it)", excess <= 0.01 * scale))
        rmax = max(max(row["r12"], row["r13"], row["r23"]) for row in rows)
        checks.append((f"agglomerate stays together: largest centre distance {rmax / D:.4f} d "
                       f"(<= (d + s_max)/d = {(D + s_max) / D:.4f})", rmax <= D + s_max))
        summary = (f"energy excess {excess / scale:.1e} of the largest KE + spring energy, "
                   f"largest distance {rmax / D:.4f} d")
    return checks, summary


def group_overlap():
    kn = 10.0
    m = mass(D)
    m_eff = m / 2
    tc = contact_time(kn, m_eff)
    gamma = damping_for_restitution(kn, m_eff)
    dt = tc / 50
    for frac in (0.01, 0.1, 0.3, 0.5):
        delta = frac * D
        name = f"overlap_{frac:g}"
        nsteps = 300
        parts = [(-(D - delta) / 2, 0.0, 0.0, D, 0.0, 0.0, 0.0), ((D - delta) / 2, 0.0, 0.0, D, 0.0, 0.0, 0.0)]
        r = run_dem(os.path.join(ARGS.work, name), name, particles=parts, dt=dt, nsteps=nsteps, kn=kn,
                    gamma=gamma, box=(-2e-3, 2e-3, -1e-3, 1e-3, -1e-3, 1e-3))
        rows = r["rows"]
        e_el = 0.5 * kn * delta ** 2
        # Damped spring released from delta at rest: x(t) = delta e^(-a t) (cos wd t + a/wd sin wd t)
        # reaches 0 at wd t* = pi - atan(wd/a) with relative speed delta w^2/wd e^(-a t*) sin(wd t*).
        a = gamma / (2 * m_eff)
        w2 = kn / m_eff
        wd = math.sqrt(w2 - a * a)
        ts = (PI - math.atan(wd / a)) / wd
        v_sep = delta * w2 / wd * math.exp(-a * ts) * math.sin(wd * ts)
        checks = [("exit status 0", r["rc"] == 0)]
        fin = bool(rows) and finite_rows(rows, ("kin", "px", "vx1", "vx2"))
        checks.append(("every value finite", fin))
        summary = "non-finite"
        if fin:
            ke_max = max(row["kin"] for row in rows)
            p_dev = max(abs(row["px"]) for row in rows)
            v_end = rows[-1]["vx2"] - rows[-1]["vx1"]
            checks += [(f"kinetic energy never above the spring energy 1/2 kn delta^2 at the start: "
                        f"max KE/E0 = {ke_max / e_el:.4f} (<= 1)", ke_max <= e_el),
                       (f"total momentum stays 0: max |p_x|/(m v_sep) = {p_dev / (m * v_sep):.1e} (<= 1e-12)",
                        p_dev <= 1e-12 * m * v_sep),
                       (f"separation speed {v_end:.6g} m/s vs the damped spring's {v_sep:.6g} m/s (2 %)",
                        rel(v_end, v_sep) <= 0.02)]
            summary = f"max KE/E0 {ke_max / e_el:.3f}, separation {v_end:.4g} m/s (closed form {v_sep:.4g})"
        ok = all(p for _, p in checks)
        record("overlap", f"initial overlap {frac * 100:g} %", "two spheres d 54 um at rest, "
               "kn 10 N/m, e 0.5, dt = t_c/50, no gravity, DEM only", "runs",
               ("runs: " if ok else "fails: ") + summary, first(r["warnings"]), checks)


def group_misc():
    # Size ratio 1 : 10: the light one hits the heavy one (total momentum 0).
    d1, d2, kn = 20e-6, 200e-6, 10.0
    m1, m2 = mass(d1), mass(d2)
    tc = contact_time(kn, m1 * m2 / (m1 + m2))
    r = collision(os.path.join(ARGS.work, "size_ratio"), "size_ratio", kn, tc / 50, d1=d1, d2=d2,
                  coupled=False, v=0.1)
    checks, s = collision_checks(r, True)
    ok = all(p for _, p in checks)
    record("misc", "size ratio 1 : 10", f"head-on 20 um on 200 um, kn 10 N/m, e 0.5, dt = t_c/50 "
           f"(t_c {tc:.3g} s of the pair), no gravity, DEM only", "runs",
           ("runs: " if ok else "fails: ") + s, first(r["warnings"]), checks)

    # Gravity off: a particle launched at 0.5 m/s into gas at rest decelerates as the RK4 solution.
    name = "gravity_off"
    d = D
    r = settle(os.path.join(ARGS.work, name), name, d, 1e-5, 10, 0.03, gravity=False, v0=0.5)
    checks, s = settle_checks(r, d, 1e-5, gravity=False, v0=0.5)
    ok = all(p for _, p in checks)
    record("misc", "gravity off", "one sphere d 54 um launched at 0.5 m/s into the riser gas at "
           "rest, no gravity, dt_DEM 1e-5 s, dt_CFD 1e-4 s, coupled", "runs",
           ("runs: " if ok else "fails: ") + s, first(r["warnings"]), checks)

    # Particles leaving the DEM box through a fixed boundary (fix porosity/kernel counts them).
    name = "leaving_box"
    dt, nsteps, vx = 1e-7, 300, 10.0
    xs = (9.9e-4, 9.5e-4, 5e-4)
    parts = [(x, y, 0.0, D, vx, 0.0, 0.0) for x, y in zip(xs, (2.5e-4, 5e-4, 7.5e-4))]
    expected = sum(1 for x in xs if x + vx * dt * nsteps >= 1e-3)
    r = run_dem(os.path.join(ARGS.work, name), name, particles=parts, dt=dt, nsteps=nsteps, kn=10.0,
                box=(0.0, 1e-3, 0.0, 1e-3, -2.7e-5, 2.7e-5), skin=5e-6,
                fixes=["fix eps all porosity/kernel h 1.35e-4 lambda 1 dim 2 normal z thickness 54e-6",
                       "fix vdw all cohesion/hamaker s_max 1e-6"], thermo_every=10)
    lost = [w for w in r["warnings"] if "lost by LIGGGHTS" in w]
    rows = r["rows"]
    checks = [("exit status 0", r["rc"] == 0),
              ("every value finite", bool(rows) and finite_rows(rows, ("kin", "px"))),
              (f"{expected} of 3 leave on their straight paths; the end-of-run WARNING names "
               f"{expected} lost, 3 at the start, {3 - expected} at the end",
               len(lost) == 2 and f"{expected} particle(s) lost by LIGGGHTS during this run" in lost[-1]
               and f"3 at its start, {3 - expected} at its end" in lost[-1]),
              (f"the atom count falls to {3 - expected}", bool(rows) and rows[-1]["Atoms"] == 3 - expected)]
    ok = all(p for _, p in checks)
    record("misc", "particles leaving the DEM box", "3 spheres at 10 m/s towards a fixed boundary, "
           "fix porosity/kernel + fix cohesion/hamaker, 300 steps of 1e-7 s", "runs",
           ("runs: " if ok else "fails: ") + f"{expected} lost, counted and reported",
           lost[-1] if lost else "", checks)


FOAM_HEADER = "FoamFile {{ version 2.0; format ascii; class {cls}; object {obj}; }}\n"
FOAM_FILES = {
    "system/blockMeshDict": ("dictionary", """convertToMeters 0.001;
vertices ( (0 0 0) (2 0 0) (2 2 0) (0 2 0) (0 0 10) (2 0 10) (2 2 10) (0 2 10) );
blocks ( hex (0 1 2 3 4 5 6 7) (4 4 20) simpleGrading (1 1 1) );
boundary
(
    inlet  { type patch; faces ((0 3 2 1)); }
    outlet { type patch; faces ((4 5 6 7)); }
    walls  { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }
);
"""),
    "system/controlDict": ("dictionary", """application pcddFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime {t_end!r}; deltaT {dt!r};
adjustTimeStep no; writeControl timeStep; writeInterval 100000; writeFormat ascii;
writePrecision 14; writeCompression off; timeFormat general; timePrecision 8;
runTimeModifiable false;
"""),
    "system/fvSchemes": ("dictionary", """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(alphaPhi,U) Gauss linear; div(((alpha*nuEff)*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""),
    "system/fvSolution": ("dictionary", """solvers
{
    p { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; }
    pFinal { $p; }
    U { solver PBiCGStab; preconditioner DILU; tolerance 1e-14; relTol 0; }
    UFinal { $U; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0; momentumPredictor yes; }
"""),
    "system/decomposeParDict": ("dictionary", "numberOfSubdomains 2;\nmethod simple;\n"
                                "simpleCoeffs { n (1 1 2); delta 0.001; }\n"),
    "constant/transportProperties": ("dictionary", "transportModel Newtonian;\nrho {rho!r};\nnu {nu!r};\n"),
    "constant/turbulenceProperties": ("dictionary", "simulationType laminar;\n"),
    "constant/g": ("uniformDimensionedVectorField", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -9.81);\n"),
    "constant/pcddProperties": ("dictionary", """particleSource
{{ type socket; endpoint "tcp:127.0.0.1:0"; writeEndpoint "coupling.endpoint";
   connectTimeout 20; readTimeout 20; }}
samplesPerDiameter 6;
dragModel SchillerNaumann;
SchillerNaumannCoeffs {{ porosity cell; }}
{extra}
"""),
    "0/U": ("volVectorField", """dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 {u0!r});
boundaryField
{{
    inlet  {{ type fixedValue; value uniform (0 0 {u!r}); }}
    outlet {{ type zeroGradient; }}
    walls  {{ type slip; }}
}}
"""),
    "0/p": ("volScalarField", """dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet  { type zeroGradient; }
    outlet { type fixedValue; value uniform 0; }
    walls  { type zeroGradient; }
}
"""),
}


def foam_case(case_dir, **values):
    for rel_path, (cls, body) in FOAM_FILES.items():
        path = os.path.join(case_dir, rel_path)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        text = body.format(**values) if "{" in body and values and rel_path in (
            "system/controlDict", "constant/transportProperties", "0/U", "constant/pcddProperties") else body
        with open(path, "w") as f:
            f.write(FOAM_HEADER.format(cls=cls, obj=os.path.basename(rel_path)) + text)


def run_foam_coupled(work, name, u_in, dt_cfd, n_cpl, n_intervals, particles, dem_box, u0,
                     extra="", gravity=G, nprocs=1):
    """pcddFoam (socket source) on the 2 x 2 x 10 mm column with inlet u_in and initial gas
    velocity u0 (along z), and pcdd-liggghts with the given particles (if pcddFoam gets as far
    as listening)."""
    case = os.path.join(work, name)
    shutil.rmtree(case, ignore_errors=True)
    foam_case(case, t_end=dt_cfd * n_intervals, dt=dt_cfd, rho=RHO_G, nu=MU / RHO_G, u=u_in, u0=u0,
              extra=extra)
    rc, out, _ = run(["blockMesh"], case, "blockMesh", timeout=60)
    if rc != 0:
        return dict(foam_rc=rc, foam_out=out, rc=None, rows=[], errors=[], warnings=[], out="")
    foam_cmd = [ARGS.foam]
    if nprocs > 1:
        rc, out, _ = run(["decomposePar"], case, "decomposePar", timeout=60)
        if rc != 0:
            return dict(foam_rc=rc, foam_out=out, rc=None, rows=[], errors=[], warnings=[], out="")
        foam_cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs),
                    "-x", "OMPI_MCA_btl_vader_single_copy_mechanism=none", ARGS.foam, "-parallel"]
    log = open(os.path.join(case, "log.pcddFoam"), "w")
    foam = subprocess.Popen(["nice", "timeout", "120"] + foam_cmd, cwd=case, stdout=log,
                            stderr=subprocess.STDOUT)
    STARTED.append(foam)
    ep_file = os.path.join(case, "coupling.endpoint")
    for _ in range(600):
        if os.path.exists(ep_file) and open(ep_file).read().strip():
            break
        if foam.poll() is not None:
            break
        time.sleep(0.05)
    r = dict(rc=None, rows=[], errors=[], warnings=[], out="")
    if foam.poll() is None and os.path.exists(ep_file):
        endpoint = open(ep_file).read().strip()
        kw = dict(particles=particles, dt=dt_cfd / n_cpl, nsteps=n_cpl * n_intervals, kn=1e-7,
                  box=dem_box, gravity=gravity, skin=1e-3, thermo_every=n_cpl,
                  late_fixes=[coupling_fix(endpoint, "drag_law SchillerNaumann")],
                  thermo_extra="f_cpl[1] f_cpl[2] f_cpl[3] f_cpl[4]")
        r = run_dem(case, "dem", **kw)
    try:
        foam_rc = foam.wait(timeout=60)
    except subprocess.TimeoutExpired:
        foam.kill()
        foam_rc = "timeout"
    log.close()
    r["foam_rc"] = foam_rc
    r["foam_out"] = open(os.path.join(case, "log.pcddFoam"), errors="replace").read()
    return r


def foam_fatal(text):
    """The message of a FOAM FATAL (IO) ERROR, on one line."""
    m = re.search(r"--> FOAM FATAL (?:IO )?ERROR.*?\n(.*?)(?:\n\s*\n|From )", text, re.S)
    return " ".join(m.group(1).split()) if m else ""


def group_inlet():
    dt_cfd, n_cpl, n_int, dx = 5e-5, 10, 10, 0.5e-3
    for u_in in (0.1, 1.7, 5.0, 12.0, 30.0):
        co = u_in * dt_cfd / dx
        name = f"inlet_{u_in:g}"
        parts = [(1e-3, 1e-3, 5e-3, D, 0.0, 0.0, 0.0)]
        # Running cases start in plug flow (the RK4 reference's uniform gas from t = 0); the
        # stopping ones with the inlet into gas at rest, where OpenFOAM's cell Courant number is
        # half of U dt/dx (only the inlet face has a flux): the check must still see U dt/dx.
        u0 = u_in if co <= 1.0 else 0.0
        r = run_foam_coupled(ARGS.work, name, u_in, dt_cfd, n_cpl, n_int, parts,
                             (0.0, 2e-3, 0.0, 2e-3, 0.0, 10e-3), u0)
        line = first([l.strip() for l in r["foam_out"].splitlines()], "check Courant number at start")
        co_run = number_after(line, "Co =")
        params = (f"2 x 2 x 10 mm column, 0.5 mm cells, inlet {u_in:g} m/s into "
                  f"{'plug flow' if u0 else 'gas at rest'}, "
                  f"dt_CFD {dt_cfd:g} s (fixed), Co = U dt/dx = {co:.3g}, one 54 um particle")
        checks = [(f"pcddFoam's Courant line: Co = {co_run:.6g} vs U dt/dx = {co:.6g} (1e-9)",
                   rel(co_run, co) <= 1e-9)]
        if co > 1.0:
            msg = foam_fatal(r["foam_out"])
            safe = number_after(msg, "the largest safe deltaT is")
            checks += [("pcddFoam stopped before the coupling started (non-zero exit, no DEM run)",
                        r["foam_rc"] not in (0, None) and r["rc"] is None),
                       (f"the error names the Courant number {number_after(msg, 'Co ='):.6g} and the "
                        f"limit maxCourant = 1", rel(number_after(msg, "Co ="), co) <= 1e-9
                        and "maxCourant = 1" in msg),
                       (f"it names the largest safe deltaT {safe:.6g} s vs dt x 1/Co = "
                        f"{dt_cfd / co:.6g} s (1e-5)", rel(safe, dt_cfd / co) <= 1e-5)]
            ok = all(p for _, p in checks)
            record("inlet", f"inlet {u_in:g} m/s", params, "stops",
                   ("stops: " if ok else "fails: ") + f"Co {co:.3g} > 1", "FOAM FATAL ERROR: " + msg, checks)
            continue
        rows = r["rows"]
        checks += [("both programs exit 0", r["foam_rc"] == 0 and r["rc"] == 0),
                   ("every value finite", bool(rows) and finite_rows(rows, ("vz1", "z1", "kin")))]
        summary = "no output"
        if rows and checks[-1][1]:
            ref = rk4_settling(D, rows[-1]["Time"], 1e-6, u=u_in)
            by_t = {round(t / 1e-6): v for t, v in ref}
            worst = max(abs(row["vz1"] - by_t[round(row["Time"] / 1e-6)]) /
                        abs(by_t[round(row["Time"] / 1e-6)]) for row in rows[1:])
            checks.append((f"particle velocity vs RK4 in a uniform gas at the inlet velocity "
                           f"(plug flow, slip walls): largest relative difference {worst:.2e} (<= 2e-2)",
                           worst <= 2e-2))
            summary = f"Co {co:.3g}; v(end) {rows[-1]['vz1']:.4g} m/s (RK4 {ref[-1][1]:.4g})"
        ok = all(p for _, p in checks)
        record("inlet", f"inlet {u_in:g} m/s", params, "runs", ("runs: " if ok else "fails: ") + summary,
               line, checks)
    # Particles leaving the gas mesh (the DEM box reaches 10 mm above it): particle 1 starts
    # inside near the top at 3 m/s upwards and leaves; particle 2 is outside from the start and
    # must fall freely (no gas, no drag: v_z = -g t).
    for nprocs in (1, 2):
        r = run_foam_coupled(ARGS.work, f"leaving_mesh_np{nprocs}", 1.7, dt_cfd, n_cpl, n_int,
                             [(1e-3, 1e-3, 9.6e-3, D, 0.0, 0.0, 3.0), (1e-3, 1e-3, 15e-3, D, 0.0, 0.0, 0.0)],
                             (0.0, 2e-3, 0.0, 2e-3, 0.0, 20e-3), 1.7, nprocs=nprocs)
        rows = r["rows"]
        warn = first([l.strip() for l in r["foam_out"].splitlines()], "overlap no cell of the mesh")
        checks = [("both programs exit 0", r["foam_rc"] == 0 and r["rc"] == 0),
                  ("every value finite", bool(rows) and finite_rows(rows, ("vz1", "z1", "vz2", "z2"))),
                  (f"pcddFoam warns about the particles outside the mesh ('{warn}')", bool(warn))]
        summary = "no output"
        if rows and checks[1][1]:
            free = max(abs(row["vz2"] + G * row["Time"]) for row in rows)
            checks += [(f"particle 1 has left the mesh: z = {rows[-1]['z1'] * 1e3:.3f} mm (> 10 mm)",
                        rows[-1]["z1"] > 10e-3 + D / 2),
                       (f"particle 2 (outside) falls freely: largest |v_z + g t| = {free:.1e} m/s (<= 1e-12)",
                        free <= 1e-12)]
            summary = f"particle 1 left at 3 m/s, particle 2 outside falls freely (|v_z + g t| {free:.0e})"
        ok = all(p for _, p in checks)
        record("inlet", "particles leaving the gas mesh" + (", gas on 2 ranks" if nprocs > 1 else ""),
               "the 1.7 m/s column, DEM box 10 mm higher than the mesh: one particle leaves through "
               "the outlet, one outside from the start" + (", pcddFoam -parallel on 2 ranks (the outlet "
               "half on the second)" if nprocs > 1 else ""), "runs",
               ("runs: " if ok else "fails: ") + summary, warn or foam_fatal(r["foam_out"]), checks)
    # The gas side's porosity clamp: 8 spheres of 0.45 mm around a cell corner give cell
    # porosities near 0.6; with alphaMin 0.7 the clamp fires in the cells they fill.
    dp = 0.45e-3
    a = 0.46e-3
    parts = [(1e-3 + i * a, 1e-3 + j * a, 5e-3 + k * a, dp, 0.0, 0.0, 0.0)
             for i in (-0.5, 0.5) for j in (-0.5, 0.5) for k in (-0.5, 0.5)]
    r = run_foam_coupled(ARGS.work, "cell_clamp", 0.1, dt_cfd, n_cpl, n_int, parts,
                         (0.0, 2e-3, 0.0, 2e-3, 0.0, 10e-3), 0.1, extra="alphaMin 0.7;", gravity=0.0)
    out_lines = [l.strip() for l in r["foam_out"].splitlines()]
    clamp_lines = [l for l in out_lines if l.startswith("pcddFoam: porosity clamped to alphaMin")]
    counts = [int(number_after(l, " in ")) for l in clamp_lines]
    vol = [number_after(l, "solid volume of particles") for l in out_lines if "solid volume of particles" in l]
    vol_ref = 8 * mass(dp, 1.0)
    rows = r["rows"]
    checks = [("both programs exit 0", r["foam_rc"] == 0 and r["rc"] == 0),
              (f"the clamp fires and is reported every gas step: {len(clamp_lines)} lines for "
               f"{n_int} steps, cells clamped {sorted(set(counts))}",
               len(clamp_lines) == n_int and all(c > 0 for c in counts)),
              (f"solid volume of the particles as reported {vol[0] if vol else float('nan'):.6g} m^3 "
               f"vs 8 pi d^3/6 = {vol_ref:.6g} m^3 (1e-9)", bool(vol) and rel(vol[0], vol_ref) <= 1e-9)]
    fin = bool(rows) and finite_rows(rows, ("vz1", "vz2", "kin"))
    checks.append(("drag finite: every value finite", fin))
    if fin:
        vz = [row["vz1"] for row in rows]
        checks.append((f"particle 1 accelerates towards the gas velocity without overshoot: v_z "
                       f"{vz[1]:.4g} .. {vz[-1]:.4g} m/s, increasing, below 0.1 m/s",
                       all(b > a_ for a_, b in zip(vz, vz[1:])) and vz[-1] < 0.1))
    ok = all(p for _, p in checks)
    record("inlet", "cell porosity towards packing (alphaMin clamp)", "the 0.1 m/s column with 8 "
           "spheres of 0.45 mm around a cell corner (cell porosity ~0.6), alphaMin 0.7, "
           "Schiller-Naumann on the cell porosity, no gravity", "runs",
           ("runs: " if ok else "fails: ") + f"clamped in {max(counts) if counts else 0} cells each step, "
           "drag finite", clamp_lines[0] if clamp_lines else "", checks)
    # The limit itself is a setting: a value that is not a positive number is refused.
    r = run_foam_coupled(ARGS.work, "maxCourant_negative", 1.7, dt_cfd, n_cpl, n_int,
                         [(1e-3, 1e-3, 5e-3, D, 0.0, 0.0, 0.0)], (0.0, 2e-3, 0.0, 2e-3, 0.0, 10e-3),
                         1.7, extra="maxCourant -1;")
    msg = foam_fatal(r["foam_out"])
    checks = [("pcddFoam stopped before the coupling started", r["foam_rc"] not in (0, None) and r["rc"] is None),
              ("the error names the entry 'maxCourant' and the value", "entry 'maxCourant'" in msg and "-1" in msg)]
    ok = all(p for _, p in checks)
    record("inlet", "maxCourant -1", "the 1.7 m/s case with maxCourant -1 in pcddProperties", "stops",
           ("stops: " if ok else "fails: ") + "bad setting refused", "FOAM FATAL IO ERROR: " + msg, checks)


HERTZ = """hard_particles yes
fix m1 all property/global youngsModulus peratomtype {E!r}
fix m2 all property/global poissonsRatio peratomtype {nu!r}
fix m3 all property/global coefficientRestitution peratomtypepair 1 {e!r}
fix m4 all property/global coefficientFriction peratomtypepair 1 0.0
pair_style gran model hertz tangential no_history
pair_coeff * *
"""


def hertz_time(m_eff, r_eff, e_star, v):
    """Elastic Hertz impact duration 2 I delta_max / v, I = int_0^1 (1 - x^(5/2))^(-1/2) dx,
    delta_max = (15 m v^2 / (16 E* sqrt(R)))^(2/5) (Johnson 1985, §11.4); I by the midpoint rule
    on x = 1 - y^2 (smooth integrand 2y/sqrt(1 - (1-y^2)^2.5))."""
    n = 20000
    integral = 0.0
    for k in range(n):
        y = (k + 0.5) / n
        x = 1 - y * y
        integral += 2 * y / math.sqrt(1 - x ** 2.5) / n
    dmax = (15 * m_eff * v * v / (16 * e_star * math.sqrt(r_eff))) ** 0.4
    return 2 * integral * dmax / v


def group_hertz():
    dt, nu, v = 1e-7, 0.25, 0.05
    m_eff = mass(D) / 2
    for young in (5e6, 5e8, 5e10):
        e_star = young / (2 * (1 - nu * nu))
        th = hertz_time(m_eff, D / 4, e_star, 2 * v)
        case = f"hertz E {young:g} Pa"
        name = f"hertz_E{young:g}"
        stop = th / dt < 5
        gap = 2 * v * 2 * dt
        nsteps = int(math.ceil(max(40, (2 * dt + 4 * th) / dt) / 10) * 10)
        kw = dict(particles=[(-(D + gap) / 2, 0.0, 0.0, D, v, 0.0, 0.0), ((D + gap) / 2, 0.0, 0.0, D, -v, 0.0, 0.0)],
                  dt=dt, nsteps=nsteps, box=(-2e-3, 2e-3, -1e-3, 1e-3, -1e-3, 1e-3), skin=D,
                  material=HERTZ.format(E=young, nu=nu, e=E_REST))
        params = (f"d 54 um, nu 0.25, e 0.5, impact 0.1 m/s (impact_velocity 0.1), dt 1e-7 s, "
                  f"hard_particles yes, "
                  f"t_H {th:.3g} s = {th / dt:.3g} steps, coupled")
        r = run_coupled(os.path.join(ARGS.work, name), name, [], 10, cpl_extra="impact_velocity 0.1", **kw)
        r.update(m1=mass(D), m2=mass(D), v1=v, v2=-v, ke0=mass(D) * v * v)
        if not stop:
            checks, sm = collision_checks(r, False)
            ok = all(p for _, p in checks)
            record("contact", case, params, "runs", ("runs: " if ok else "fails: ") + sm +
                   f"; t_H = {th:.4g} s = {th / dt:.3g} steps", first(r["warnings"], "contact time"), checks)
            continue
        default = default_summary(r)
        r2 = run_coupled(os.path.join(ARGS.work, name + "_check_error"), name + "_check_error", [], 10,
                         cpl_extra="impact_velocity 0.1 check error", **kw)
        checks, e = stop_checks(r2, "exceeds the stop limit of the contact time", "t_c", th, 5)
        ok = all(p for _, p in checks)
        record("contact", case, params + ", check error", "stops", ("stops: " if ok else "fails: ") +
               f"t_H = {th:.4g} s = {th / dt:.3g} steps", e, checks, default=default)


GROUPS = {}


def main():
    global ARGS
    ap = argparse.ArgumentParser()
    ap.add_argument("group")
    ap.add_argument("--liggghts", required=True)
    ap.add_argument("--peer", required=True)
    ap.add_argument("--drag-probe", required=True)
    ap.add_argument("--foam")
    ap.add_argument("--work", required=True)
    ap.add_argument("--results", required=True)
    ARGS = ap.parse_args()
    for key in ("liggghts", "peer", "drag_probe", "foam", "work", "results"):
        if getattr(ARGS, key):
            setattr(ARGS, key, os.path.abspath(getattr(ARGS, key)))
    if ARGS.group not in GROUPS:
        sys.exit(f"unknown group {ARGS.group}; known: {' '.join(GROUPS)}")
    shutil.rmtree(ARGS.work, ignore_errors=True)
    os.makedirs(ARGS.work, exist_ok=True)
    os.makedirs(ARGS.results, exist_ok=True)
    t0 = time.time()
    GROUPS[ARGS.group]()
    sec = time.time() - t0
    with open(os.path.join(ARGS.results, ARGS.group + ".json"), "w") as f:
        json.dump(dict(group=ARGS.group, seconds=round(sec, 2), cases=RESULTS), f, indent=1)
    print(f"{len(RESULTS)} cases in {sec:.1f} s; {len(FAILED)} not as expected"
          + (": " + ", ".join(FAILED) if FAILED else ""))
    sys.exit(1 if FAILED else 0)


if __name__ == "__main__":
    GROUPS.update({k[6:]: v for k, v in dict(globals()).items() if k.startswith("group_") and k != "group_hertz"})
    main()
