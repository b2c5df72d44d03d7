#!/usr/bin/env python3
"""Coupled runs of pcddFoam (particleSource type socket, the CFD participant) with pcdd-liggghts
(fix coupling/pcdd, the DEM participant) on the tutorial case tutorials/settlingSphere, and the
faults of such a run.

usage: foam_coupling_check.py MODE TUTORIAL WORKDIR PCDDFOAM PCDD_LIGGGHTS SETTLING_REFERENCE
MODE: settling | settling-mpi | settling-concurrent | settling-mpi-concurrent | dem-killed |
      dem-stopped | foam-killed | mismatch-step-ratio | mismatch-drag-law |
      mismatch-coupling-scheme | run-length-mismatch | concurrent-inprocess |
      bad-endpoint | bad-timeout | adjust-time-step | missing-endpoint | bad-coupling-scheme

Every process runs under a time-out (and is killed at exit), so nothing can hang the suite."""
import math
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402
from pcdd.proc import STARTED  # noqa: E402
from pcdd.checks import edit, fail  # noqa: E402

MODE, TUTORIAL, WORK, FOAM, LMP, REF = positional(
    __doc__, "MODE", "TUTORIAL", "WORKDIR", "PCDDFOAM", "PCDD_LIGGGHTS", "SETTLING_REFERENCE")


def fresh_case(name):
    """A copy of the tutorial in WORK/name (cleaned)."""
    case = os.path.join(WORK, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns(
        "log.*", "postProcessing", "polyMesh", "coupling.endpoint*", "[1-9]*", "0.*"))
    return case


def block_mesh(case):
    r = subprocess.run(["blockMesh"], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, timeout=60)
    if r.returncode != 0:
        print(r.stdout[-2000:])
        fail("blockMesh failed")


def start_foam(case, end_time, guard=True, cmd=None):
    """guard: under `timeout` (off for a process the test kills itself: killing the wrapper
    would leave pcddFoam running)."""
    control = os.path.join(case, "system", "controlDict")
    text_, n = re.subn(r"(?m)^endTime\s+[^;]*;", f"endTime         {end_time};", open(control).read())
    if n != 1:
        fail(f"{control} has no endTime entry")
    open(control, "w").write(text_)
    log = open(os.path.join(case, "log.pcddFoam"), "w")
    cmd = (["timeout", "120"] if guard else []) + (cmd or [FOAM])
    proc = subprocess.Popen(cmd, cwd=case, stdout=log, stderr=subprocess.STDOUT)
    STARTED.append(proc)
    path = os.path.join(case, "coupling.endpoint")
    for _ in range(400):
        if os.path.exists(path):
            return proc, open(path).read().strip()
        if proc.poll() is not None:
            break
        time.sleep(0.05)
    print(open(os.path.join(case, "log.pcddFoam")).read()[-2000:])
    fail("pcddFoam wrote no coupling.endpoint")


def start_lmp(case, endpoint, nsteps, guard=True, **variables):
    cmd = (["timeout", "120"] if guard else []) + [LMP, "-in", "in.settling", "-log", "log.liggghts", "-var", "endpoint",
           endpoint, "-var", "nsteps", str(nsteps)]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    screen = open(os.path.join(case, "log.liggghts.screen"), "w")
    proc = subprocess.Popen(cmd, cwd=case, stdout=screen, stderr=subprocess.STDOUT)
    STARTED.append(proc)
    return proc


def text(case, name):
    return open(os.path.join(case, name), errors="replace").read()


def errors(case, name):
    """ERROR lines (LIGGGHTS) or the FOAM FATAL block (pcddFoam) of a log."""
    lines = text(case, name).splitlines()
    out = []
    for i, l in enumerate(lines):
        if "FOAM FATAL" in l:
            out.append(" ".join(x.strip() for x in lines[i:i + 8]))
        elif "ERROR" in l:
            out.append(l.strip())
    return out


def wait_coupled(case, timeout=30):
    for _ in range(int(timeout / 0.05)):
        if "coupled with the DEM side" in text(case, "log.pcddFoam") and \
                "Time = 0.001" in text(case, "log.pcddFoam"):
            return
        time.sleep(0.05)
    fail("the coupled run did not get going")


def use_scheme(case, scheme):
    """couplingScheme SCHEME in the case's pcddProperties (the DEM side learns it)."""
    with open(os.path.join(case, PROPS), "a") as f:
        f.write(f"\ncouplingScheme  {scheme};\n")


def first_interval_impulse(case, scheme):
    """Which gas the DEM integrated its first interval on, from the closed form. The particle
    starts at rest in a still gas (0/U = 0, 0/p = 0, so ∇p = 0 in the fields of t = 0). Over the
    interval Δt the DEM's analytic drag integration gives, with u and ∇p held, the drag impulse
    I = m g' (Δt − τ (1 − e^(−Δt/τ))), τ = m/β, β = 3 π μ d (Schiller–Naumann at Re = 0, the
    slip of the start), g' = g − V_p ∇p_z/m. Concurrent: the gas of t = 0, ∇p = 0, g' = g, to
    round-off. Sequential: the gas after step 1, hydrostatic (ρ ∇p = −ρ_g g): g' = g (1 − ρ_g/ρ_p)
    up to the gas the resting particle sets in motion in that step (~1e-9 here)."""
    d, rho_p, rho_g, nu, g, dt = 54e-6, 930.0, 1.28, 1.328125e-05, 9.81, 1e-4
    m = rho_p * math.pi / 6 * d ** 3
    tau = m / (3 * math.pi * rho_g * nu * d)
    buoyancy = 1.0 if scheme == "concurrent" else 1.0 - rho_g / rho_p
    expected = m * g * buoyancy * (dt - tau * -math.expm1(-dt / tau))
    rows = [l.split() for l in text(case, "postProcessing/pcddFoam/momentumExchange.dat")
            .splitlines() if l.strip() and not l.startswith("#")]
    got = [float(x) for x in rows[0][4:7]]  # particleImpulse x y z of the first gas step
    err = abs(got[2] / expected - 1)
    limit = 1e-12 if scheme == "concurrent" else 1e-7
    print(f"first interval ({scheme}): particle impulse {got[2]:.15e} N s, closed form "
          f"{expected:.15e} N s (g' = g x {buoyancy:.6f}): relative difference {err:.1e} "
          f"(limit {limit:.0e}); x, y: {got[0]:.1e}, {got[1]:.1e}")
    if err > limit:
        fail(f"the first interval's impulse is not the closed form of the {scheme} scheme")
    if scheme == "concurrent" and (got[0] != 0.0 or got[1] != 0.0):
        fail("the concurrent scheme's first interval must see the still gas of t = 0 (u = 0)")


def same_first_gas_step(a, b):
    """The first gas step is the same in both schemes (the particle state of t = 0, nothing
    pending from a step before): its record lines (drag sums, solid volumes; gas loss) must be
    equal to the last digit. From the second step on the particle states differ."""
    settling(b.split("_")[1])
    for name, cols in (("conservation.dat", slice(None)), ("momentumExchange.dat", slice(0, 4))):
        rows = [[l.split() for l in text(os.path.join(WORK, c), "postProcessing/pcddFoam/" + name)
                 .splitlines() if l.strip() and not l.startswith("#")] for c in (a, b)]
        if rows[0][0][cols] != rows[1][0][cols]:
            fail(f"{name}: the first gas step differs between the schemes: {rows[0][0][cols]} vs "
                 f"{rows[1][0][cols]}")
        if rows[0][1] == rows[1][1]:
            fail(f"{name}: the second gas step is the same in both schemes (no lag?)")
    print("first gas step: conservation.dat and the gas loss of momentumExchange.dat equal in "
          "both schemes; second step differs")


def settling(scheme=None):
    """The tutorial's short variant through its Allrun (its check.py: terminal velocity 1 %,
    RK4 history 2 %, momentum to round-off with the pending last correction, hydrostatics).
    With scheme concurrent the same limits hold: the DEM lags the gas by one interval
    (1e-4 s, 1/20 of the particle's relaxation time), and both sides must say so."""
    case = fresh_case("settling" + ("_" + scheme if scheme else ""))
    if scheme:
        use_scheme(case, scheme)
    run_short(case)
    first_interval_impulse(case, scheme or "sequential")
    if scheme:
        for log, line in (("log.pcddFoam", f"coupling scheme {scheme}"),
                          ("log.liggghts.screen", f"coupling scheme {scheme}")):
            if line not in text(case, log):
                fail(f"{log} does not say '{line}'")
    if scheme == "concurrent":
        reused_steps(case)
    if glob.glob(os.path.join(case, "*", "uniform", "profiling")):
        fail("profiling output without 'profiling { active true; }' in controlDict")


def run_short(case):
    """The case's Allrun --short, with this build's programs."""
    # PCDD_REPO: the copied case's check.py imports the repository's python/pcdd.
    env = dict(os.environ, PCDD_FOAM_BIN=FOAM, PCDD_LIGGGHTS_BIN=LMP, PCDD_SETTLING_REFERENCE=REF,
               PCDD_RUN_TIMEOUT="100",
               PCDD_REPO=os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")))
    t0 = time.time()
    r = subprocess.run([os.path.join(case, "Allrun"), "--short"], cwd=case, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=110)
    print(r.stdout)
    print(f"Allrun --short took {time.time() - t0:.1f} s")
    if r.returncode != 0:
        fail(f"Allrun --short exited with {r.returncode}")


def profiling():
    """OpenFOAM's profiling of pcddFoam (controlDict `profiling { active true; }`), on the
    settling run with the concurrent scheme: the last write time's uniform/profiling holds
    each scope of the particle work and of the transfers, entered once per gas step up to that
    time (the steps counted from the time and deltaT), each within the whole run's time."""
    case = fresh_case("profiling")
    use_scheme(case, "concurrent")
    with open(os.path.join(case, "system", "controlDict"), "a") as f:
        f.write("\nprofiling { active true; cpuInfo false; memInfo false; sysInfo false; }\n")
    run_short(case)
    files = glob.glob(os.path.join(case, "[0-9]*", "uniform", "profiling"))
    if not files:
        fail("no <time>/uniform/profiling written")
    path = max(files, key=lambda f: float(f.split(os.sep)[-3]))
    written = float(path.split(os.sep)[-3])
    m = re.search(r"(?m)^deltaT\s+([^;]+);", text(case, "system/controlDict"))
    steps = round(written / float(m.group(1)))
    scopes = {}
    for block in re.findall(r"trigger\d+\s*\{([^}]*)\}", open(path).read()):
        desc = re.search(r'description\s+"([^"]*)"', block).group(1)
        calls = int(re.search(r"\bcalls\s+(\d+);", block).group(1))
        total = float(re.search(r"\btotalTime\s+([^;]+);", block).group(1))
        calls0, total0 = scopes.get(desc, (0, 0.0))
        scopes[desc] = (calls0 + calls, total0 + total)
    main_total = scopes.get("application::main", (0, 0.0))[1]
    per_step = ["pcddFoam::particles::map", "pcddFoam::particles::drag",
                "pcddFoam::particles::sendGas", "pcddFoam::particles::depositDrag",
                "pcddFoam::particles::report", "pcddFoam::particles::deficit",
                "pcddFoam::source::sendGas", "pcddFoam::source::awaitImpulses"]
    for desc in per_step:
        if desc not in scopes:
            fail(f"{path}: no scope '{desc}' (scopes: {sorted(scopes)})")
        calls, total = scopes[desc]
        print(f"{desc}: {calls} calls, {total:.4g} s")
        # The deficit of a step is deposited in the next one (concurrent): the last step's
        # when the next starts, or at the write time itself (never deferred there).
        if calls != steps:
            fail(f"{desc}: {calls} calls up to t = {written} s, expected one per gas step: {steps}")
        if not 0 <= total <= main_total:
            fail(f"{desc}: {total} s, outside [0, the run's {main_total} s]")
    print(f"profiling: {len(per_step)} scopes, each once per gas step ({steps} steps)")


def reused_steps(case):
    """The concurrent scheme sends the gas at the last step's particles first whenever it holds
    them: every step but the first and those right after a write time (the particle is the same
    throughout). Counted from the case's controlDict (writeControl timeStep)."""
    control = text(case, "system/controlDict")

    def entry(key):
        m = re.search(rf"(?m)^{key}\s+([^;]+);", control)
        if not m:
            fail(f"system/controlDict has no '{key}'")
        return m.group(1).strip()
    if entry("writeControl") != "timeStep":
        fail("the settling case no longer writes by timeStep: count its write times otherwise")
    steps = round(float(entry("endTime")) / float(entry("deltaT")))
    after_write = (steps - 1) // int(entry("writeInterval"))
    m = re.search(r"concurrent scheme: (\d+) of (\d+) steps sent the gas at the last step's "
                  r"particles", text(case, "log.pcddFoam"))
    if not m:
        fail("log.pcddFoam does not count the concurrent scheme's steps")
    got = (int(m.group(1)), int(m.group(2)))
    want = (steps - 1 - after_write, steps)
    print(f"concurrent: {got[0]} of {got[1]} steps sent the last step's gas first (expected "
          f"{want[0]} of {want[1]}: all but the first and the {after_write} after a write time)")
    if got != want:
        fail(f"the concurrent scheme reused the last step's gas in {got[0]} of {got[1]} steps, "
             f"expected {want[0]} of {want[1]}")


def coupled_run(case, nsteps, nprocs=1):
    """pcddFoam (serial or decomposed on nprocs) + pcdd-liggghts to the end; both must exit 0."""
    block_mesh(case)
    foam_cmd = None
    if nprocs > 1:
        r = subprocess.run(["decomposePar"], cwd=case, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, timeout=60)
        if r.returncode != 0:
            print(r.stdout[-2000:])
            fail("decomposePar failed")
        foam_cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs),
                    FOAM, "-parallel"]
    foam, ep = start_foam(case, nsteps * 1e-5, cmd=foam_cmd)
    lmp = start_lmp(case, ep, nsteps)
    lrc, frc = lmp.wait(timeout=120), foam.wait(timeout=120)
    if lrc != 0 or frc != 0:
        print(text(case, "log.pcddFoam")[-3000:], text(case, "log.liggghts.screen")[-2000:])
        fail(f"exit codes {lrc} (pcdd-liggghts), {frc} (pcddFoam)")
    def numbers(line):
        try:
            return [float(w) for w in line.split()]
        except ValueError:
            return []
    # thermo rows: step time z1 v1z cpl[1..4]
    v = [r[3] for r in map(numbers, text(case, "log.liggghts").splitlines()) if len(r) == 8]
    last = [l for l in text(case, "postProcessing/pcddFoam/momentumExchange.dat").splitlines()
            if l.strip() and not l.startswith("#")][-1].split()
    return v, [float(x) for x in last]


def settling_mpi(scheme=None):
    """pcddFoam under mpirun -np 2 (the particle on the non-master rank; the master talks to
    the DEM and broadcasts): the same particle velocities and momentum totals as one process,
    up to the order of parallel sums (with the scheme given, both runs use it)."""
    nsteps = 2000
    tag = "_" + scheme if scheme else ""
    cases = [fresh_case(f"settling_np{n}{tag}") for n in (1, 2)]
    for case in cases:
        if scheme:
            use_scheme(case, scheme)
    v1, m1 = coupled_run(cases[0], nsteps)
    v2, m2 = coupled_run(cases[1], nsteps, nprocs=2)
    if "nProcs : 2" not in text(cases[1], "log.pcddFoam"):
        fail("the -np 2 run did not run on 2 processes")
    if scheme and any(f"coupling scheme {scheme}" not in text(c, "log.pcddFoam") for c in cases):
        fail(f"a run does not say 'coupling scheme {scheme}'")
    # The particle's drag is deposited on processor 1's cells only (rank 0 has none).
    case2 = cases[1]
    f0, f1 = (text(case2, os.path.join(f"processor{r}", "0.02", "Fdrag")) for r in (0, 1))
    if "internalField   uniform (0 0 0)" not in f0 or "nonuniform" not in f1:
        fail("the particle was expected on processor 1's cells (not the master's)")
    if len(v1) != len(v2) or len(v1) < 10:
        fail(f"{len(v1)} vs {len(v2)} velocity samples")
    dv = max(abs(a - b) for a, b in zip(v1[1:], v2[1:])) / max(abs(a) for a in v1)
    dm = max(abs(a - b) for a, b in zip(m1[13:16], m2[13:16])) / max(abs(a) for a in m1[13:16])
    err = max(abs(d - p) for d, p in zip(m2[16:19], m2[19:22])) / max(abs(a) for a in m2[13:16])
    print(f"np 2 vs np 1 over {nsteps} DEM steps: particle velocity relative difference {dv:.1e}, "
          f"particle impulse {dm:.1e} (limit 1e-10: summation order only); np 2: cumulative "
          f"difference - pending correction = {err:.1e} of the impulse (limit 1e-12)")
    if dv > 1e-10 or dm > 1e-10 or err > 1e-12:
        fail("the 2-process coupled run differs from the 1-process run")


def killed(victim):
    """One side killed mid-run: the other exits non-zero within 10 s, saying the peer was lost."""
    case = fresh_case(victim + "_killed")
    block_mesh(case)
    # Far longer than the test: only the kill ends it. The victim runs without the `timeout`
    # wrapper (the atexit handler kills it if the test fails before).
    foam, ep = start_foam(case, 100, guard=victim != "foam")
    lmp = start_lmp(case, ep, 10 ** 8, guard=victim != "dem")
    wait_coupled(case)
    time.sleep(0.5)
    dead, other, other_log, other_name = (lmp, foam, "log.pcddFoam", "pcddFoam") \
        if victim == "dem" else (foam, lmp, "log.liggghts.screen", "pcdd-liggghts")
    dead.kill()
    dead.wait()
    t0 = time.time()
    try:
        rc = other.wait(timeout=15)
    except subprocess.TimeoutExpired:
        fail(f"{other_name} still running 15 s after its peer was killed")
    elapsed = time.time() - t0
    msg = errors(case, other_log)
    print(f"{other_name} exited with {rc} {elapsed:.2f} s after its peer was killed: {msg[:1]}")
    if rc == 0 or elapsed > 10:
        fail(f"{other_name} must exit non-zero within 10 s")
    if not any("peer" in l and ("closed" in l or "lost" in l) for l in msg):
        fail("the error message does not say that the coupling peer was lost")


def dem_stopped():
    """The DEM side stops answering (SIGSTOP): pcddFoam exits non-zero after its read time-out
    (readTimeout 2 s), naming it."""
    case = fresh_case("dem_stopped")
    block_mesh(case)
    edit(os.path.join(case, "constant", "pcddProperties"), "readTimeout     60;",
         "readTimeout     2;")
    foam, ep = start_foam(case, 100)
    lmp = start_lmp(case, ep, 10 ** 8, guard=False)
    wait_coupled(case)
    time.sleep(0.5)
    lmp.send_signal(signal.SIGSTOP)
    t0 = time.time()
    try:
        rc = foam.wait(timeout=15)
    except subprocess.TimeoutExpired:
        fail("pcddFoam still running 15 s after its peer stopped answering")
    finally:
        lmp.send_signal(signal.SIGCONT)
    elapsed = time.time() - t0
    msg = errors(case, "log.pcddFoam")
    print(f"pcddFoam exited with {rc} {elapsed:.2f} s after its peer stopped: {msg[:1]}")
    if rc == 0 or elapsed > 10:
        fail("pcddFoam must exit non-zero within 10 s")
    if not any("sent nothing for" in l or "took no data for" in l for l in msg):
        fail("the error message does not name the read time-out")


def mismatch(name, lmp_vars, expected, dem_edit=None):
    """Handshake mismatch: both sides exit non-zero within 10 s, naming it. dem_edit: (old,
    new) text of the DEM input to replace."""
    case = fresh_case(name)
    block_mesh(case)
    if dem_edit:
        edit(os.path.join(case, "in.settling"), *dem_edit)
    foam, ep = start_foam(case, 0.01)
    t0 = time.time()
    lmp = start_lmp(case, ep, 1000, **lmp_vars)
    try:
        lrc, frc = lmp.wait(timeout=20), foam.wait(timeout=20)
    except subprocess.TimeoutExpired:
        fail("a side still runs 20 s after the handshake")
    elapsed = time.time() - t0
    lerr, ferr = errors(case, "log.liggghts.screen"), errors(case, "log.pcddFoam")
    print(f"pcdd-liggghts: exit {lrc}: {lerr[:1]}\npcddFoam: exit {frc}: {ferr[:1]}")
    if lrc == 0 or frc == 0:
        fail("both sides must exit non-zero on a handshake mismatch")
    if elapsed > 10:
        fail(f"took {elapsed:.1f} s")
    if not any(expected in l for l in lerr) or not any(expected in l for l in ferr):
        fail(f"the error messages do not name '{expected}'")


def run_length_mismatch():
    """Both sides must run the same number of coupling steps; if not, both stop non-zero within
    10 s and pcddFoam says which side ran longer."""
    for end_time, nsteps, expected in ((0.01, 2000, "the DEM side runs more coupling steps"),
                                       (0.02, 1000, "the DEM side ended the coupled run after 100")):
        case = fresh_case(f"run_length_{nsteps}")
        block_mesh(case)
        foam, ep = start_foam(case, end_time)
        t0 = time.time()
        lmp = start_lmp(case, ep, nsteps)
        try:
            lrc, frc = lmp.wait(timeout=20), foam.wait(timeout=20)
        except subprocess.TimeoutExpired:
            fail("a side still runs 20 s after the other ended")
        elapsed = time.time() - t0
        ferr = errors(case, "log.pcddFoam")
        print(f"gas {round(end_time / 1e-4)} steps, DEM {nsteps // 10}: exit {lrc} (pcdd-liggghts), "
              f"{frc} (pcddFoam) after {elapsed:.1f} s; pcddFoam: {ferr[:1]}")
        if lrc == 0 or frc == 0 or elapsed > 10:
            fail("both sides must exit non-zero within 10 s")
        if not any(expected in l for l in ferr):
            fail(f"pcddFoam's error does not contain '{expected}'")


def bad_input(name, file, old, new, expected, append=""):
    """A bad entry: pcddFoam stops with a FatalIOError naming it, non-zero, before listening."""
    case = fresh_case(name)
    block_mesh(case)
    edit(os.path.join(case, file), old, new)
    if append:
        with open(os.path.join(case, file), "a") as f:
            f.write(append)
    r = subprocess.run(["timeout", "60", FOAM], cwd=case, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, errors="replace")
    open(os.path.join(case, "log.pcddFoam"), "w").write(r.stdout)
    err = errors(case, "log.pcddFoam")
    print(f"pcddFoam exit {r.returncode}: {err[:1]}")
    if r.returncode == 0 or not any("FOAM FATAL IO ERROR" in l and expected in l for l in err):
        fail(f"expected a non-zero exit and a FatalIOError containing '{expected}'")
    if os.path.exists(os.path.join(case, "coupling.endpoint")):
        fail("an endpoint file was written for a run that did not start")


PROPS = os.path.join("constant", "pcddProperties")
if MODE == "settling":
    settling()
elif MODE == "settling-mpi":
    settling_mpi()
elif MODE == "dem-stopped":
    dem_stopped()
elif MODE == "dem-killed":
    killed("dem")
elif MODE == "foam-killed":
    killed("foam")
elif MODE == "mismatch-step-ratio":
    # 1e-4 / 3e-5 is not a whole number of DEM steps per gas step.
    mismatch("mismatch_step_ratio", dict(dem_dt=3e-5), "dem_time_step")
elif MODE == "mismatch-drag-law":
    mismatch("mismatch_drag_law", dict(drag_law="WenYu"), "handshake mismatch in 'drag_law'")
elif MODE == "mismatch-coupling-scheme":
    # The gas runs the default (sequential), the DEM input asks for concurrent.
    mismatch("mismatch_coupling_scheme", {}, "handshake mismatch in 'coupling_scheme'",
             dem_edit=("porosity_source cell", "porosity_source cell coupling_scheme concurrent"))
elif MODE == "settling-concurrent":
    settling("concurrent")
    same_first_gas_step("settling_concurrent", "settling_sequential")
elif MODE == "profiling":
    profiling()
elif MODE == "settling-mpi-concurrent":
    settling_mpi("concurrent")
elif MODE == "bad-coupling-scheme":
    bad_input("bad_coupling_scheme", PROPS, "dragModel", "couplingScheme staggered;\ndragModel",
              "entry 'couplingScheme'")
elif MODE == "concurrent-inprocess":
    # The in-process DEM runs in the solver's thread: concurrent is refused, naming the entry.
    bad_input("concurrent_inprocess", PROPS, "type            socket;",
              "type inProcess; demInput \"in.settling\";", "entry 'couplingScheme'",
              append="couplingScheme concurrent;\n")
elif MODE == "run-length-mismatch":
    run_length_mismatch()
elif MODE == "bad-endpoint":
    bad_input("bad_endpoint", PROPS, '"tcp:127.0.0.1:0"', '"pipe:/tmp/x"', "entry 'endpoint'")
elif MODE == "missing-endpoint":
    bad_input("missing_endpoint", PROPS, 'endpoint        "tcp:127.0.0.1:0";', "",
              "entry 'endpoint' missing")
elif MODE == "bad-timeout":
    bad_input("bad_timeout", PROPS, "readTimeout     60;", "readTimeout     -1;",
              "entry 'readTimeout'")
elif MODE == "adjust-time-step":
    bad_input("adjust_time_step", os.path.join("system", "controlDict"), "adjustTimeStep  no;",
              "adjustTimeStep  yes;", "entry 'adjustTimeStep'")
else:
    fail("unknown mode " + MODE)
print("PASS")
