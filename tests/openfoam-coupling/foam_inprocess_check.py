#!/usr/bin/env python3
"""pcddFoam with the DEM inside it (particleSource type inProcess: LIGGGHTS created by the
solver, fix coupling/pcdd transport inprocess) on a short riser made from tutorials/microRiser
(10 x 40 cells, 2.5 x 10 mm, a few hundred particles, PCDD on the kernel porosity, cohesion,
re-feed), against the socket transport (pcdd-liggghts + pcddFoam) and against itself on 2 ranks.

usage: foam_inprocess_check.py MODE TUTORIAL WORKDIR PCDDFOAM PCDD_LIGGGHTS MAKE_PARTICLES
MODE: vs-socket | mpi | missing-input | input-not-file | drag-law-mismatch |
      coupling-scheme-mismatch | dem-error |
      dem-error-np2 | no-parallel |
      dem-ends-early | dem-too-long

Every process runs under a time-out (killed at exit), so nothing can hang the suite."""
import os
import re
import shutil
import subprocess
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402
from pcdd.proc import STARTED  # noqa: E402
from pcdd.checks import edit, fail  # noqa: E402
from pcdd.liggghts import read_frame, thermo_blocks  # noqa: E402
from pcdd.tables import read_table  # noqa: E402

MODE, TUTORIAL, WORK, FOAM, LMP, MAKE = positional(
    __doc__, "MODE", "TUTORIAL", "WORKDIR", "PCDDFOAM", "PCDD_LIGGGHTS", "MAKE_PARTICLES")
PY = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
N_PARTICLES = 300
DEM_DT = 2.5e-7          # 8 DEM steps per gas step of 2e-6 s (the tutorial's)
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]


def text(case, name):
    return open(os.path.join(case, name), errors="replace").read()


def run(cmd, case, timeout, log):
    """Runs cmd in case with output to case/log; returns (exit code, seconds)."""
    t0 = time.time()
    with open(os.path.join(case, log), "w") as out:
        p = subprocess.Popen(["timeout", str(timeout)] + cmd, cwd=case, stdout=out,
                             stderr=subprocess.STDOUT, env=dict(os.environ, PWD=case))
        STARTED.append(p)
        rc = p.wait(timeout=timeout + 10)
    return rc, time.time() - t0


def riser_case(name, transport, nsteps, seed=1, dump_every=None):
    """The micro riser, shortened to 10 mm and N_PARTICLES particles, coupled through
    `transport` (socket | inprocess) for nsteps DEM steps; particle dumps in %.17g."""
    # Dumps on multiples of 8 steps (the porosity fix's interval), about 5 per run.
    dump_every = dump_every or 8 * max(1, nsteps // 40)
    case = os.path.join(WORK, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns(
        "log.*", "post", "report", "VTK", "polyMesh", "coupling.endpoint*", "[1-9]*", "0.*",
        "processor*", "riser.data"))
    os.makedirs(os.path.join(case, "post"))
    for z in ("-0.027", "0.027"):
        edit(os.path.join(case, "system", "blockMeshDict"), f"(2.5 40 {z}) (0 40 {z})",
             f"(2.5 10 {z}) (0 10 {z})")
    edit(os.path.join(case, "system", "blockMeshDict"), "(10 160 1)", "(10 40 1)")
    # The gas runs decomposed in mode mpi: the tutorial's direct p solver (bandedLDLT) needs the
    # whole matrix on one process, so every run here uses stock PCG. np 2 vs np 1 is checked
    # particle by particle against the order of parallel sums (1e-8): p converged well beyond
    # that (PCG to 1e-6 leaves 2.5e-8 of the largest velocity after 2 ms between them).
    edit(os.path.join(case, "system", "fvSolution"), "solver bandedLDLT; tolerance 1e-6;",
         "solver PCG; preconditioner DIC; tolerance 1e-8;")
    control = os.path.join(case, "system", "controlDict")
    # All digits in the gas writes (the tutorial already writes 17).
    text_ = open(control).read()
    text_, n = re.subn(r"(?m)^writePrecision\s+[^;]*;", "writePrecision  17;", text_)
    if n != 1:
        fail(f"{control} has {n} writePrecision entries, expected 1")
    open(control, "w").write(text_)
    t_end = nsteps * DEM_DT
    text_, n = re.subn(r"(?m)^endTime\s+[^;]*;", f"endTime         {t_end:.10g};", open(control).read())
    text_, m = re.subn(r"(?m)^writeInterval\s+[^;]*;", f"writeInterval   {nsteps // 8};", text_)
    if n != 1 or m != 1:
        fail("controlDict has no endTime/writeInterval entry")
    open(control, "w").write(text_)
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                "numberOfSubdomains 2;\nmethod simple;\n"
                "coeffs { n (1 2 1); delta 0.001; }\n")
    dem = os.path.join(case, "in.microRiser")
    edit(dem, "riser/feed outlet 39.9e-3", "riser/feed outlet 9.9e-3")
    edit(dem, "thermo          2000", "thermo          400")
    # Every column at full precision: the runs are compared digit for digit.
    edit(dem, "dump_modify     d sort id",
         "dump_modify     d sort id format \"%d" + " %.17g" * 9 + "\"")
    if transport == "socket":
        # A failed start must not wait a minute for the DEM side.
        edit(os.path.join(case, "constant", "pcddProperties"), "connectTimeout  60;",
             "connectTimeout  15;")
    else:
        edit(dem, "transport socket endpoint ${endpoint} connect_timeout 60 &\n"
                  "                read_timeout 120 porosity", "transport inprocess porosity")
        props = os.path.join(case, "constant", "pcddProperties")
        text_ = open(props).read()
        a, b = text_.index("particleSource"), text_.index("}", text_.index("particleSource")) + 1
        open(props, "w").write(
            text_[:a] + "particleSource\n{\n    type            inProcess;\n"
            "    demInput        \"in.microRiser\";\n    demLog          \"log.liggghts\";\n"
            "    demVariables\n    {\n"
            f"        nsteps      {nsteps};\n        dump_every  {dump_every};\n"
            f"        vtk_every   {100 * nsteps};\n"
            # A word and a quoted string, as the input's own defaults: they reach the script as
            # its characters (a quoted f_"eps" or '"rule refeed"' would stop it).
            "        eps_id      eps;\n        feed_keywords \"rule refeed\";\n    }\n}" + text_[b:])
    r = subprocess.run([PY, MAKE, "randomslab", "riser.data", str(N_PARTICLES), "2.5e-3",
                        "10e-3", "54e-6", str(seed)], cwd=case, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=60)
    if r.returncode != 0:
        print(r.stdout)
        fail("make_particles.py failed")
    r = subprocess.run(["blockMesh"], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, timeout=60)
    if r.returncode != 0:
        print(r.stdout[-2000:])
        fail("blockMesh failed")
    return case


def run_inprocess(case, nprocs=1, expect_ok=True, timeout=240):
    cmd = [FOAM]
    if nprocs > 1:
        r = subprocess.run(["decomposePar"], cwd=case, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, timeout=60)
        if r.returncode != 0:
            print(r.stdout[-2000:])
            fail("decomposePar failed")
        cmd = MPIRUN + ["-np", str(nprocs), FOAM, "-parallel"]
    rc, wall = run(cmd, case, timeout, "log.pcddFoam")
    if expect_ok and rc != 0:
        print(text(case, "log.pcddFoam")[-4000:])
        fail(f"pcddFoam (inProcess, np {nprocs}) exited with {rc}")
    return rc, wall


def run_socket(case, nsteps, dump_every):
    log = open(os.path.join(case, "log.pcddFoam"), "w")
    t0 = time.time()
    foam = subprocess.Popen(["timeout", "240", FOAM], cwd=case, stdout=log, stderr=subprocess.STDOUT,
                            env=dict(os.environ, PWD=case))
    STARTED.append(foam)
    path = os.path.join(case, "coupling.endpoint")
    for _ in range(600):
        if os.path.exists(path) or foam.poll() is not None:
            break
        time.sleep(0.05)
    if not os.path.exists(path):
        print(text(case, "log.pcddFoam")[-2000:])
        fail("pcddFoam wrote no coupling.endpoint")
    screen = open(os.path.join(case, "log.liggghts.screen"), "w")
    lmp = subprocess.Popen(["timeout", "240", LMP, "-in", "in.microRiser", "-log", "log.liggghts",
                            "-var", "endpoint", open(path).read().strip(), "-var", "nsteps",
                            str(nsteps), "-var", "dump_every", str(dump_every), "-var",
                            "vtk_every", str(100 * nsteps)],
                           cwd=case, stdout=screen, stderr=subprocess.STDOUT)
    STARTED.append(lmp)
    lrc, frc = lmp.wait(timeout=250), foam.wait(timeout=250)
    if lrc != 0 or frc != 0:
        print(text(case, "log.pcddFoam")[-3000:], text(case, "log.liggghts.screen")[-2000:])
        fail(f"socket run: exit codes {lrc} (pcdd-liggghts), {frc} (pcddFoam)")
    return time.time() - t0


def outputs(case, nsteps):
    """The files the two transports must produce identically: particle dumps, the gas
    fields of the last time, the conservation and momentum records."""
    files = sorted(os.path.join("post", f) for f in os.listdir(os.path.join(case, "post"))
                   if f.endswith(".dump"))
    last = f"{nsteps * DEM_DT:.10g}"
    files += [os.path.join(last, f) for f in ("U", "p", "alpha", "phi", "Fdrag")]
    files += [os.path.join("postProcessing", "pcddFoam", f)
              for f in ("conservation.dat", "momentumExchange.dat")]
    return files


def vs_socket():
    """Serial: the in-process run gives the socket run's results bit for bit (%.17g)."""
    nsteps = 400  # 50 gas steps
    a = riser_case("riser_socket", "socket", nsteps)
    b = riser_case("riser_inprocess", "inprocess", nsteps)
    ws = run_socket(a, nsteps, 8 * max(1, nsteps // 40))
    _, wi = run_inprocess(b)
    files = outputs(a, nsteps)
    dumps = [f for f in files if f.endswith(".dump")]
    if len(dumps) < 4:
        fail(f"only {len(dumps)} particle dumps")
    differ = []
    for f in files:
        pa, pb = os.path.join(a, f), os.path.join(b, f)
        if not os.path.exists(pa) or not os.path.exists(pb):
            fail(f"{f} missing in one of the runs")
        ta, tb = open(pa).read(), open(pb).read()
        if f.startswith(tuple("0123456789")):
            # The gas fields' header names nothing run-specific but the build; compare data.
            ta, tb = ta[ta.index("dimensions"):], tb[tb.index("dimensions"):]
        if ta != tb:
            differ.append(f)
    print(f"socket {ws:.1f} s, inProcess {wi:.1f} s wall; compared {len(files)} files "
          f"({len(dumps)} particle dumps of {N_PARTICLES} particles at %.17g, gas fields, records)")
    if differ:
        fail("the transports differ in " + ", ".join(differ))
    if "coupled with the DEM side (in-process, 1 ranks)" not in text(b, "log.pcddFoam"):
        fail("the in-process run did not say it coupled in-process")


def dump_frames(case):
    """{step: rows (id x y z r vx vy eps ...)} of the particle dumps."""
    frames = {}
    for f in os.listdir(os.path.join(case, "post")):
        if not f.endswith(".dump"):
            continue
        frame = read_frame(os.path.join(case, "post", f))
        frames[frame.step] = frame.floats()
    return frames


def riser_averages(case):
    """Time averages over the dumps after the first: solid fraction of the lower and upper
    half (share of the particles in each half), the mean upward particle velocity; the
    particles fed back (the outlet flux's count) from the feed file."""
    frames = dump_frames(case)
    steps = sorted(frames)[1:]
    low = sum(sum(1 for r in frames[s] if r[2] < 5e-3) / len(frames[s]) for s in steps) / len(steps)
    vy = sum(sum(r[6] for r in frames[s]) / len(frames[s]) for s in steps) / len(steps)
    rows = read_table(os.path.join(case, "post", "outlet_flux.dat"))
    return {"lower-half share": low, "mean v_y [m/s]": vy,
            "particles out": sum(r[1] for r in rows)}, frames


def thermo_rows(case):
    """Thermo rows of log.liggghts: step time atoms ke epsmean vymean removed fed waiting total."""
    return [[float(v) for v in line.split()]
            for b in thermo_blocks(os.path.join(case, "log.liggghts")) if len(b.header) == 10
            for line in b.lines]


def mpi():
    """np 2 (decomposed gas, LIGGGHTS on the same 2 ranks, particles distributed by cell
    owner): runs; particles in the riser + waiting conserved; the momentum the gas lost = the
    particles' impulse to round-off; its time averages (lower-half solid share, mean particle
    velocity, particles out at the top) agree with np 1 within the run-to-run noise, measured
    as the gap between np 1 and np 1 with another random fill (3 x that gap); and, as the run
    is short, particle by particle to the order of parallel sums."""
    nsteps = 8000  # 1000 gas steps, 2 ms
    c1 = riser_case("riser_np1", "inprocess", nsteps, dump_every=1000)
    c2 = riser_case("riser_np2", "inprocess", nsteps, dump_every=1000)
    c3 = riser_case("riser_np1_seed2", "inprocess", nsteps, seed=2, dump_every=1000)
    _, w1 = run_inprocess(c1)
    _, w2 = run_inprocess(c2, nprocs=2)
    _, w3 = run_inprocess(c3)
    log2 = text(c2, "log.pcddFoam")
    if "nProcs : 2" not in log2 or "in-process, 2 ranks" not in log2:
        fail("the np 2 run did not run the gas and the DEM on 2 ranks")
    print(f"wall: np 1 {w1:.1f} s, np 2 {w2:.1f} s, np 1 (seed 2) {w3:.1f} s")
    # Particle count: in the riser + waiting to be fed back = N at every thermo output; the
    # dumps hold unique ids, as many as the riser has.
    a2, f2 = riser_averages(c2)
    rows = thermo_rows(c2)
    if len(rows) < nsteps // 400:
        fail(f"np 2: only {len(rows)} thermo rows in log.liggghts")
    for r in rows:
        if r[2] + r[8] != N_PARTICLES or r[9] != N_PARTICLES:
            fail(f"np 2: at step {r[0]:.0f} {r[2]:.0f} particles + {r[8]:.0f} waiting, "
                 f"expected {N_PARTICLES}")
    for step, rows_ in f2.items():
        ids = {int(r[0]) for r in rows_}
        if len(ids) != len(rows_) or len(rows_) > N_PARTICLES:
            fail(f"np 2: {len(rows_)} particles ({len(ids)} ids) at step {step}")
    print(f"np 2: {len(rows)} thermo rows, particles in the riser + waiting = {N_PARTICLES} "
          f"in each; {sum(r[6] for r in rows[-1:]):.0f} removed at the outlet in all")
    # Momentum: cumulative gas loss - cumulative particle impulse = the pending correction.
    last = [l.split() for l in text(c2, "postProcessing/pcddFoam/momentumExchange.dat").splitlines()
            if l.strip() and not l.startswith("#")][-1]
    v = [float(x) for x in last]
    imp = v[13:16]
    diff, pending = v[16:19], v[19:22]
    scale = max(abs(x) for x in imp)
    err = max(abs(d - p) for d, p in zip(diff, pending)) / scale
    print(f"np 2 momentum: cumulative particle impulse {imp} N s; |difference - pending| / "
          f"impulse = {err:.1e} (limit 1e-12)")
    if not err < 1e-12:
        fail("np 2: momentum not conserved to round-off")
    a1, f1 = riser_averages(c1)
    a3, _ = riser_averages(c3)
    # Over 2 ms the two decompositions differ only by the order of parallel sums (the gas's
    # combine, the DEM's own): particle by particle, far below 1e-8 of the velocities (measured
    # ~3e-12; collisions amplify round-off, but not by 1e4 in 1000 gas steps).
    worst = 0.0
    vmax = max(abs(r[6]) for rows_ in f1.values() for r in rows_)
    for step in f1:
        a = {int(r[0]): r for r in f1[step]}
        b = {int(r[0]): r for r in f2.get(step, [])}
        if set(a) != set(b):
            fail(f"np 1 and np 2 have different particles in the riser at step {step}")
        for k in a:
            worst = max(worst, max(abs(a[k][j] - b[k][j]) for j in (5, 6)) / vmax)
    print(f"np 2 vs np 1, particle by particle: velocity difference {worst:.1e} of the largest "
          f"(limit 1e-8)")
    if not worst < 1e-8:
        fail("np 2 differs from np 1 by more than the order of parallel sums")
    bad = []
    for k in a1:
        noise = abs(a1[k] - a3[k])
        # Two fills are two samples of the same statistics: their gap estimates the spread of
        # one run's average (sqrt 2 x sigma); np 1 vs np 2 is one more such gap, allowed 3 sigma
        # of the difference (3 x the measured gap), plus the count's own granularity.
        limit = 3.0 * noise + (1.0 if k == "particles out" else 1e-12)
        d = abs(a1[k] - a2[k])
        print(f"  {k:18s} np1 {a1[k]:.6g}  np2 {a2[k]:.6g}  (np1 seed 2 {a3[k]:.6g}): "
              f"|np2 - np1| = {d:.3g}, limit {limit:.3g}")
        if d > limit:
            bad.append(k)
    if bad:
        fail("np 2 differs from np 1 by more than the run-to-run noise in " + ", ".join(bad))


def errors(case, name):
    lines = text(case, name).splitlines()
    out = []
    for i, l in enumerate(lines):
        if "FOAM FATAL" in l:
            out.append(" ".join(x.strip() for x in lines[i:i + 8]))
        elif "ERROR" in l or "pcddFoam: the DEM side stops" in l:
            out.append(l.strip())
    return out


def bad_input(name, change, expected, nsteps=80, nprocs=1):
    """pcddFoam exits non-zero, in time, with an error containing every `expected` string."""
    case = riser_case(name, "inprocess", nsteps)
    change(case)
    rc, wall = run_inprocess(case, nprocs=nprocs, expect_ok=False, timeout=60)
    msg = errors(case, "log.pcddFoam")
    if os.path.exists(os.path.join(case, "log.liggghts")):
        msg += errors(case, "log.liggghts")
    print(f"{name}: exit {rc} after {wall:.1f} s: {msg[:2]}")
    if rc == 0 or rc == 124:
        fail(f"pcddFoam must exit non-zero by itself (got {rc})")
    for e in expected:
        if not any(e in l for l in msg):
            fail(f"no error naming '{e}'")


def set_source_entry(case, old, new):
    edit(os.path.join(case, "constant", "pcddProperties"), old, new)


def main():
    os.makedirs(WORK, exist_ok=True)
    if MODE == "vs-socket":
        vs_socket()
    elif MODE == "mpi":
        mpi()
    elif MODE == "missing-input":
        bad_input("missing_input", lambda c: set_source_entry(
            c, '    demInput        "in.microRiser";\n', ""), ["demInput", "missing"])
    elif MODE == "input-not-file":
        bad_input("input_not_file", lambda c: set_source_entry(
            c, '"in.microRiser"', '"constant"'), ["demInput", "is not a file"])
    elif MODE == "drag-law-mismatch":
        bad_input("drag_law_mismatch", lambda c: edit(
            os.path.join(c, "in.microRiser"), "variable        drag_law index PCDD",
            "variable        drag_law index WenYu"), ["drag_law"])
    elif MODE == "coupling-scheme-mismatch":
        # The in-process DEM runs in the solver's thread and takes turns: a DEM input asking
        # for the concurrent scheme stops at the handshake, naming the setting.
        bad_input("coupling_scheme_mismatch", lambda c: edit(
            os.path.join(c, "in.microRiser"), "drag_law ${drag_law}",
            "drag_law ${drag_law} coupling_scheme concurrent"), ["coupling_scheme"])
    elif MODE in ("dem-error", "dem-error-np2"):
        # A LIGGGHTS ERROR in the middle of the coupled run (a division by zero in a variable
        # printed at step 40 of 80): the whole program stops non-zero, on 1 or 2 ranks.
        nprocs = 2 if MODE.endswith("np2") else 1
        bad_input("dem_error_np%d" % nprocs, lambda c: edit(
            os.path.join(c, "in.microRiser"), "run             ${nsteps}",
            "variable        bad equal 1/(step-40)\n"
            "fix             pr all print 8 \"bad ${bad}\"\n"
            "run             ${nsteps}"), ["ERROR", "Divide by 0"], nprocs=nprocs)
    elif MODE == "dem-ends-early":
        bad_input("dem_ends_early", lambda c: set_source_entry(
            c, "nsteps      80;", "nsteps      40;"), ["ended after 5 coupling steps", "endTime"])
    elif MODE == "dem-too-long":
        bad_input("dem_too_long", lambda c: set_source_entry(
            c, "nsteps      80;", "nsteps      160;"), ["coupling step 11", "endTime"])
    elif MODE == "no-parallel":
        # mpirun -np 2 without -parallel: two serial solvers in one MPI world, which the
        # in-process DEM would span; refused, naming -parallel.
        case = riser_case("no_parallel", "inprocess", 80)
        rc, wall = run(MPIRUN + ["-np", "2", FOAM], case, 60, "log.pcddFoam")
        msg = errors(case, "log.pcddFoam")
        print(f"no-parallel: exit {rc} after {wall:.1f} s: {msg[:1]}")
        if rc in (0, 124) or not any("-parallel" in l for l in msg):
            fail("mpirun without -parallel must stop with an error naming -parallel")
    else:
        fail(f"unknown mode {MODE}")
    print("PASS")


main()
