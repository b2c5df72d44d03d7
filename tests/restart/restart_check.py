#!/usr/bin/env python3
"""Restart equality of a coupled run (issue 5): pcddFoam coupled to LIGGGHTS over a socket
(pcdd-liggghts in its own process) or in-process (pcddFoam runs the DEM input itself,
particleSource inProcess), a small quasi-2D riser (tests/restart/case, in.restart_dem), run
  full:  0 -> t2 in one go, and
  split: 0 -> t1 (DEM write_restart, gas writes t1), then both resumed t1 -> t2 in new processes
         (DEM read_restart, gas startFrom latestTime).
The two must be bitwise equal after t1: every particle dump (%.17g), every gas field file of every
written time (binary), the riser/feed flux file, the particle and waiting counts, and the gas
side's record files (drag sums and momentum exchange per step, whole: the resumed run continues
them). The independent reference is the
uninterrupted run itself. See doc/restart.md.

usage: restart_check.py TRANSPORT PORO_SOURCE CONTACTS CASE DEM_INPUT WORKDIR PCDDFOAM PCDD_LIGGGHTS
TRANSPORT: socket | inprocess (all three legs use it; PCDD_LIGGGHTS is not run for inprocess) |
           concurrent (socket with couplingScheme concurrent: the DEM one interval behind the
           gas; what carries the lag across t1 is the gas state of t1, in its time directory)
PORO_SOURCE: kernel | cell (what the gas feeds PCDD: the DEM's kernel porosity or its own)
CONTACTS: damped (restitution 0.9, the riser's) | elastic (no contact damping)

Every process runs under a time-out and is killed at exit: nothing can hang the suite."""
import filecmp
import math
import os
import random
import re
import shutil
import subprocess
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402
from pcdd.proc import STARTED  # noqa: E402
from pcdd.checks import fail  # noqa: E402
from pcdd.liggghts import thermo_blocks_in  # noqa: E402

_args = positional(__doc__, "TRANSPORT", "PORO_SOURCE", "CONTACTS", "CASE", "DEM_INPUT", "WORKDIR",
                   "PCDDFOAM", "PCDD_LIGGGHTS")
TRANSPORT, PORO, CONTACTS = _args[:3]
CASE, DEM_INPUT, WORK, FOAM, LMP = (os.path.abspath(a) for a in _args[3:])
SCHEME = "concurrent" if TRANSPORT == "concurrent" else "sequential"
if TRANSPORT == "concurrent":
    TRANSPORT = "socket"
if (TRANSPORT not in ("socket", "inprocess") or PORO not in ("kernel", "cell")
        or CONTACTS not in ("damped", "elastic")):
    print(__doc__)
    sys.exit(2)
DEM_DT, STEPS_PER_GAS = 2.5e-7, 8
T1_STEPS, T2_STEPS = 4000, 8000       # DEM steps: t1 = 1 ms, t2 = 2 ms
T1, T2 = "0.001", "0.002"             # gas time names (written every 0.5 ms)
SINGLES, DOUBLETS = 100, 100           # 300 particles
PARTICLES = SINGLES + 2 * DOUBLETS
D, RHO, WIDTH, HEIGHT = 54e-6, 930.0, 1e-3, 5e-3
OVERLAP = 1e-9  # doublets: 1 nm overlap, well inside the Hamaker well: they stay bound


def set_entry(path, key, value):
    text, n = re.subn(rf"(?m)^{key}\s+[^;]*;", f"{key} {value};", open(path).read())
    if n != 1:
        fail(f"{path} has no '{key}' entry")
    open(path, "w").write(text)


def write_particles(path, seed=7):
    """Singles and touching doublets (cohesive pairs, so that contacts with tangential history
    and cohesion cross t1) at random in the slab's mid-plane, no other overlaps."""
    rng = random.Random(seed)
    atoms = []

    def free(x, y):
        return (D / 2 <= x <= WIDTH - D / 2 and D / 2 <= y <= HEIGHT - D / 2 and
                all((x - a) ** 2 + (y - b) ** 2 >= D * D for a, b in atoms))

    for k in range(200 * PARTICLES):
        if len(atoms) == PARTICLES:
            break
        x, y = rng.uniform(0, WIDTH), rng.uniform(0, HEIGHT)
        if len(atoms) < 2 * DOUBLETS:
            t = rng.uniform(0, math.pi)
            h = 0.5 * (D - OVERLAP)
            p, q = (x - h * math.cos(t), y - h * math.sin(t)), (x + h * math.cos(t), y + h * math.sin(t))
            if free(*p) and free(*q):
                atoms += [p, q]
        elif free(x, y):
            atoms.append((x, y))
    if len(atoms) != PARTICLES:
        fail("could not place the particles")
    with open(path, "w") as f:
        f.write("LIGGGHTS data file written by tests/restart/restart_check.py\n\n")
        f.write(f"{PARTICLES} atoms\n1 atom types\n\n")
        f.write(f"0 {WIDTH!r} xlo xhi\n0 {HEIGHT!r} ylo yhi\n{-D / 2!r} {D / 2!r} zlo zhi\n\nAtoms\n\n")
        for i, (x, y) in enumerate(atoms, start=1):
            f.write(f"{i} 1 {D!r} {RHO!r} {x!r} {y!r} 0\n")


def prepare(name):
    case = os.path.join(WORK, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(CASE, case)
    shutil.copy(DEM_INPUT, case)
    os.makedirs(os.path.join(case, "post"))
    props = os.path.join(case, "constant", "pcddProperties")
    text = open(props).read()
    if "PCDDCoeffs { porosity kernel; }" not in text:
        fail(f"{props} has no 'PCDDCoeffs {{ porosity kernel; }}' to set")
    text = text.replace("PCDDCoeffs { porosity kernel; }", "PCDDCoeffs { porosity %s; }" % PORO)
    text += f"\ncouplingScheme  {SCHEME};\n"
    if TRANSPORT == "inprocess":
        # The same DEM input, its coupling fix switched to the in-process transport; pcddFoam
        # gets the DEM input and the leg's variables in particleSource (run_leg).
        dem = os.path.join(case, os.path.basename(DEM_INPUT))
        socket_args = ("transport socket endpoint ${endpoint} connect_timeout 30 &\n"
                       "                read_timeout 30 porosity")
        dem_text = open(dem).read()
        if dem_text.count(socket_args) != 1:
            fail(f"{DEM_INPUT} has no '{socket_args}' to switch to the in-process transport")
        open(dem, "w").write(dem_text.replace(socket_args, "transport inprocess porosity"))
        a = text.index("particleSource")
        b = text.index("}", a) + 1
        text = text[:a] + "particleSource\n{\n    PARTICLE_SOURCE\n}" + text[b:]
    open(props, "w").write(text)
    write_particles(os.path.join(case, "riser.data"))
    r = subprocess.run(["blockMesh"], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, timeout=60)
    if r.returncode != 0:
        print(r.stdout[-2000:])
        fail(f"blockMesh failed in {case}")
    return case


def dem_variables(dem_vars):
    """The leg's DEM variables, with the ones every leg sets."""
    return dict(porosity_source=PORO, damping=1 if CONTACTS == "damped" else 0, **dem_vars)


def run_leg_inprocess(case, tag, end_time, dem_vars):
    """One in-process leg: pcddFoam to end_time, running the DEM input with dem_vars itself
    (screen to log.liggghts.TAG.screen); it must exit 0. Returns the DEM screen output."""
    set_entry(os.path.join(case, "system", "controlDict"), "endTime", end_time)
    props = os.path.join(case, "constant", "pcddProperties")
    if not hasattr(run_leg_inprocess, "template"):
        run_leg_inprocess.template = open(props).read()
    variables = "".join(f"        {k} {v};\n" for k, v in dem_variables(dem_vars).items())
    source = (f"type inProcess;\n    demInput \"{os.path.basename(DEM_INPUT)}\";\n"
              f"    demLog \"log.liggghts.{tag}\";\n    demScreen \"log.liggghts.{tag}.screen\";\n"
              f"    demVariables\n    {{\n{variables}    }}")
    open(props, "w").write(run_leg_inprocess.template.replace("PARTICLE_SOURCE", source))
    foam_log = open(os.path.join(case, f"log.pcddFoam.{tag}"), "w")
    foam = subprocess.Popen(["timeout", "150", FOAM], cwd=case, stdout=foam_log,
                            stderr=subprocess.STDOUT, env=dict(os.environ, PWD=case))
    STARTED.append(foam)
    try:
        frc = foam.wait(timeout=160)
    except subprocess.TimeoutExpired:
        foam.kill()
        frc = "killed"
    screen_file = os.path.join(case, f"log.liggghts.{tag}.screen")
    screen = open(screen_file, errors="replace").read() if os.path.exists(screen_file) else ""
    if frc != 0:
        print(screen[-3000:])
        print(open(foam_log.name, errors="replace").read()[-3000:])
        fail(f"{tag}: pcddFoam (inProcess) exited with {frc}")
    return screen


def run_leg(case, tag, end_time, dem_vars):
    """One coupled leg: pcddFoam to end_time, pcdd-liggghts with dem_vars; both must exit 0."""
    if TRANSPORT == "inprocess":
        return run_leg_inprocess(case, tag, end_time, dem_vars)
    set_entry(os.path.join(case, "system", "controlDict"), "endTime", end_time)
    endpoint_file = os.path.join(case, "coupling.endpoint")
    if os.path.exists(endpoint_file):
        os.remove(endpoint_file)  # the last leg's: pcddFoam writes a new one when it listens
    foam_log = open(os.path.join(case, f"log.pcddFoam.{tag}"), "w")
    foam = subprocess.Popen(["timeout", "120", FOAM], cwd=case, stdout=foam_log,
                            stderr=subprocess.STDOUT)
    STARTED.append(foam)
    for _ in range(600):
        if os.path.exists(endpoint_file) or foam.poll() is not None:
            break
        time.sleep(0.05)
    if not os.path.exists(endpoint_file):
        foam.wait()
        print(open(foam_log.name, errors="replace").read()[-3000:])
        fail(f"{tag}: pcddFoam wrote no coupling.endpoint")
    endpoint = open(endpoint_file).read().strip()
    args = ["timeout", "120", LMP, "-in", os.path.basename(DEM_INPUT), "-log", f"log.liggghts.{tag}",
            "-var", "endpoint", endpoint]
    for k, v in dem_variables(dem_vars).items():
        args += ["-var", k, str(v)]
    dem = subprocess.run(args, cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True, errors="replace", timeout=150)
    open(os.path.join(case, f"log.liggghts.{tag}.screen"), "w").write(dem.stdout)
    try:
        frc = foam.wait(timeout=30)
    except subprocess.TimeoutExpired:
        foam.kill()
        frc = "killed"
    if dem.returncode != 0 or frc != 0:
        print(dem.stdout[-3000:])
        print(open(foam_log.name, errors="replace").read()[-3000:])
        fail(f"{tag}: pcdd-liggghts exited with {dem.returncode}, pcddFoam with {frc}")
    return dem.stdout


def thermo_rows(screen):
    """Thermo rows (step atoms removed fed waiting in+waiting lambda) by step."""
    return {int(line.split()[0]): line.split()
            for b in thermo_blocks_in(screen) if len(b.header) == 7 for line in b.lines}


def calibrated_lambda(screen):
    """λ of the first leg (thermo f_eps[1], %.17g)."""
    rows = thermo_rows(screen)
    if 0 not in rows:
        fail("no thermo row at step 0 (lambda) in the first leg")
    return rows[0][6]


def data_rows(path, after):
    """Rows of a postProcessing .dat file of the gas steps after time `after` (text fields)."""
    after += 0.5 * DEM_DT * STEPS_PER_GAS  # the row at t1 itself may carry t1 + round-off
    return [l.split() for l in open(path) if not l.startswith("#") and float(l.split()[0]) > after]


def compare_files(a, b, what, mismatches):
    if not os.path.exists(b):
        mismatches.append(f"{what}: {b} missing")
    elif not filecmp.cmp(a, b, shallow=False):
        mismatches.append(f"{what}: {os.path.relpath(a, WORK)} and {os.path.relpath(b, WORK)} differ")


def first_difference(a, b):
    """The first particle value that differs between two dumps (for the report)."""
    la, lb = open(a).read().splitlines(), open(b).read().splitlines()
    for x, y in zip(la, lb):
        if x != y:
            fx, fy = x.split(), y.split()
            for k, (u, v) in enumerate(zip(fx, fy)):
                if u != v:
                    return f"line '{x[:40]}...' column {k + 1}: {u} vs {v}"
    return "different lengths"


def contacts_at(dump):
    """Particle pairs that overlap in a dump (contacts whose history crosses the restart)."""
    rows = [l.split() for l in open(dump).read().splitlines()[9:]]
    p = sorted((float(r[2]), float(r[3]), float(r[11])) for r in rows)
    n = 0
    for i, (x, y, r) in enumerate(p):
        for x2, y2, r2 in p[i + 1:]:
            if x2 - x > 2 * r:
                break
            n += (x2 - x) ** 2 + (y2 - y) ** 2 < (r + r2) ** 2
    return n


def main():
    os.makedirs(WORK, exist_ok=True)
    full, split = prepare("full"), prepare("split")

    t0 = time.time()
    full_screen = run_leg(full, "full", T2, {"resume": 0, "write": 0, "nsteps": T2_STEPS})
    first_screen = run_leg(split, "first", T1, {"resume": 0, "write": 1, "nsteps": T1_STEPS})
    # The gas side's records restart from zero (doc/restart.md): keep the first leg's.
    shutil.copytree(os.path.join(split, "postProcessing"), os.path.join(split, "postProcessing.first"))
    lam = calibrated_lambda(first_screen)
    # The resumed leg says 'lambda calibrate' too: fix porosity/kernel restores λ from the
    # restart file instead of calibrating on the positions at t1.
    resume_screen = run_leg(split, "resume", T2, {"resume": 1, "write": 0, "nsteps": T2_STEPS - T1_STEPS})
    if "restored from the restart file" not in resume_screen:
        fail("the resumed leg did not restore lambda from the restart file")
    wall = time.time() - t0
    print(f"three legs ran in {wall:.1f} s; lambda calibrated {lam}, restored in the resumed leg")

    mismatches = []
    # Particles: every dump from t1 on (the resumed leg rewrites t1 at its setup).
    dumps = 0
    for step in range(T1_STEPS, T2_STEPS + 1, 1000):
        a = os.path.join(full, "post", f"dem_{step}.dump")
        b = os.path.join(split, "post", f"dem_{step}.dump")
        if not os.path.exists(a):
            fail(f"the full run wrote no {a}")
        before = len(mismatches)
        compare_files(a, b, f"particle dump step {step}", mismatches)
        if len(mismatches) > before and os.path.exists(b):
            mismatches[-1] += ": first difference " + first_difference(a, b)
        dumps += 1
    # The riser feed: flux file (all lines, the first leg's kept by the restart) and the counts.
    compare_files(os.path.join(full, "post", "outlet_flux.dat"),
                  os.path.join(split, "post", "outlet_flux.dat"), "riser/feed flux file", mismatches)
    full_rows, resume_rows = thermo_rows(full_screen), thermo_rows(resume_screen)
    for step in range(T1_STEPS, T2_STEPS + 1, 1000):
        a, b = full_rows.get(step), resume_rows.get(step)
        if a is None or b is None:
            fail(f"no thermo row at step {step} (full: {a is not None}, resumed: {b is not None})")
        if a[1:7] != b[1:7]:
            mismatches.append(f"step {step}: atoms removed fed waiting in+waiting lambda {a[1:7]} vs {b[1:7]}")
    final = full_rows[T2_STEPS]
    if int(final[5].split(".")[0]) != PARTICLES:
        mismatches.append(f"particles in system + waiting = {final[5]}, not {PARTICLES}")
    fed_total, waiting_t1 = final[3], full_rows[T1_STEPS][4]
    # Gas: every file of every written time after t1.
    gas_files = 0
    for t in ("0.0015", T2):
        d = os.path.join(full, t)
        if not os.path.isdir(d):
            fail(f"the full run wrote no time {t}")
        for root, _, names in os.walk(d):
            for n in names:
                a = os.path.join(root, n)
                compare_files(a, os.path.join(split, os.path.relpath(a, full)), f"gas time {t}", mismatches)
                gas_files += 1
    # Gas side per-step records: the resumed run continues the first leg's files (lines before
    # t1 kept, cumulative columns going on), so the whole files must equal the uninterrupted run's.
    pp_full = os.path.join(full, "postProcessing", "pcddFoam")
    pp_split = os.path.join(split, "postProcessing", "pcddFoam")
    for name in ("conservation.dat", "momentumExchange.dat"):
        compare_files(os.path.join(pp_full, name), os.path.join(pp_split, name), name, mismatches)
    cons_a = data_rows(os.path.join(pp_full, "conservation.dat"), float(T1))
    if not cons_a:
        mismatches.append("conservation.dat: no records after t1")

    contacts = contacts_at(os.path.join(full, "post", f"dem_{T1_STEPS}.dump"))
    print(f"{contacts} particle contacts (overlaps) at t1")
    print(f"compared {dumps} particle dumps, {gas_files} gas files, {len(cons_a)} gas steps of records;"
          f" {fed_total} particles re-fed, {waiting_t1} waiting at t1, {final[1]} in the system at t2")
    if mismatches:
        for m in mismatches[:20]:
            print("MISMATCH: " + m)
        fail(f"{len(mismatches)} differences between the uninterrupted and the resumed run")
    print("PASS: the resumed run is bitwise the uninterrupted one")


if __name__ == "__main__":
    main()
