#!/usr/bin/env python3
"""Both sides of the socket coupling under mpirun -np 2 on a short micro riser (issue 5, "More
checks"): pcddFoam -parallel on 2 ranks (decomposePar) + pcdd-liggghts on 2 ranks, against the
same case on one process each (np 1+1).

The case is tutorials/microRiser cut to the lowest 10 mm (10 x 40 gas cells, outlet at 9.9 mm)
with N particles of the tutorial's kind at random through it; everything else (PCDD drag on the
kernel porosity, Hamaker cohesion, re-feed, time steps) is the tutorial's. Checks, on every run:
  * particles in the system + waiting (fix riser/feed) = N at every thermo line, exactly;
  * the gas side's cumulative momentum loss = the particles' cumulative drag impulse up to the
    pending last correction (postProcessing/pcddFoam/momentumExchange.dat), to round-off, and
    the impulse the gas side received = the impulse the DEM side applied (fix coupling/pcdd's
    f_cpl[1-2], an independent sum on the other program), to round-off;
and between np 2+2 and np 1+1: the time-averaged outputs (mean kernel porosity of the bed, mean
particle vertical velocity, outlet solid flux) agree within their noise. The noise is measured,
not assumed: a third np 1+1 run of the same case perturbed at round-off level (the gas pressure
solver's tolerance (PCG at 1e-8 in all three runs) tightened tenfold, 1e-8 -> 1e-9, the kind of perturbation a decomposition
makes: the parallel DIC/PCG takes another path) shows how far two runs that should agree drift apart. The noise of an output is the larger of that drift and the smallest change the
output can show (1e-12 relative for the means, one particle's mass for the flux); np 2+2 must
lie within 3 times that noise of np 1+1.

usage: riser_mpi_check.py TUTORIAL MAKE_PARTICLES WORKDIR PCDDFOAM PCDD_LIGGGHTS [SCHEME]
SCHEME: the coupling scheme of all three runs, sequential (default) or concurrent.
Every program runs under `timeout`; leftovers are killed at exit."""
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
from pcdd.liggghts import thermo_blocks  # noqa: E402
from pcdd.tables import read_table  # noqa: E402

TUTORIAL, MAKE, WORK, FOAM, LMP, SCHEME = positional(
    __doc__, "TUTORIAL", "MAKE_PARTICLES", "WORKDIR", "PCDDFOAM", "PCDD_LIGGGHTS", "SCHEME?")
SCHEME = SCHEME or "sequential"
N = int(os.environ.get("PCDD_MPI_RISER_PARTICLES", 1000))
NSTEPS = int(os.environ.get("PCDD_MPI_RISER_STEPS", 4000))  # DEM steps of 2.5e-7 s
THERMO = 200
DT_DEM, RATIO = 2.5e-7, 8
HERE = os.path.dirname(os.path.abspath(__file__))
PY = sys.executable
# Four ranks on two cores: MPI ranks waiting in a collective must yield the core instead of
# spinning, or the rank they wait for starves; and no binding to cores, since each of the two
# mpiruns would bind its rank 0 to core 0.
MPI = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none",
       "--mca", "mpi_yield_when_idle", "1", "-np", "2"]


def run(cmd, cwd, log):
    r = subprocess.run(["timeout", "60"] + cmd, cwd=cwd, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    open(os.path.join(cwd, log), "w").write(r.stdout)
    if r.returncode != 0:
        print(r.stdout[-2000:])
        fail(f"{' '.join(cmd)} failed in {cwd}")


def make_case(name, p_tolerance=None):
    case = os.path.join(WORK, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns(
        "log.*", "post", "report", "VTK", "postProcessing", "polyMesh", "processor*",
        "coupling.endpoint", "riser.data", "[1-9]*", "0.*"))
    os.makedirs(os.path.join(case, "post"))
    bmd = os.path.join(case, "system", "blockMeshDict")
    edit(bmd, "(2.5 40 -0.027) (0 40 -0.027)", "(2.5 10 -0.027) (0 10 -0.027)")
    edit(bmd, "(2.5 40 0.027) (0 40 0.027)", "(2.5 10 0.027) (0 10 0.027)")
    edit(bmd, "(10 160 1)", "(10 40 1)")
    shutil.copy(os.path.join(HERE, "decomposeParDict"), os.path.join(case, "system"))
    control = os.path.join(case, "system", "controlDict")
    text, n = re.subn(r"(?m)^endTime\s+[^;]*;", f"endTime         {NSTEPS * DT_DEM!r};",
                      open(control).read())
    text, m = re.subn(r"(?m)^writeInterval\s+[^;]*;", f"writeInterval   {NSTEPS // RATIO};", text)
    if n != 1 or m != 1:
        fail(f"{control}: no endTime / writeInterval entry")
    open(control, "w").write(text)
    # The gas runs decomposed (np 2): the tutorial's direct p solver (bandedLDLT) needs the whole
    # matrix on one process, so every run of this check uses stock PCG at the tolerance of the
    # comparison (np 1 vs np 2 vs the perturbed np 1 on the same solver).
    solution = os.path.join(case, "system", "fvSolution")
    edit(solution, "solver bandedLDLT; tolerance 1e-6;", "solver PCG; preconditioner DIC; tolerance 1e-8;")
    if p_tolerance:  # a factor on the p tolerance
        text = open(solution).read()
        found = re.search(r"(?m)^\s*p\s*\{[^}]*\btolerance\s+([0-9.eE+-]+);", text)
        if not found:
            fail(f"{solution}: no p solver tolerance")
        old = float(found.group(1))
        text = text[:found.start(1)] + repr(old * p_tolerance) + text[found.end(1):]
        open(solution, "w").write(text)
    with open(os.path.join(case, "constant", "pcddProperties"), "a") as f:
        f.write(f"\ncouplingScheme  {SCHEME};\n")
    inp = os.path.join(case, "in.microRiser")
    edit(inp, "outlet 39.9e-3", "outlet 9.9e-3")
    edit(inp, "thermo          2000", f"thermo          {THERMO}")
    edit(inp, "thermo_modify   norm no", "thermo_modify   norm no format float %.17g")  # all digits
    edit(inp, "f_feed[3] f_feed[5]", "f_feed[3] f_feed[5] f_feed[4] f_cpl[1] f_cpl[2]")
    r = subprocess.run([PY, MAKE, "randomslab", "riser.data", str(N), "2.5e-3", "10e-3", "54e-6", "1"],
                       cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        print(r.stdout)
        fail("make_particles.py failed")
    run(["blockMesh"], case, "log.blockMesh")
    return case


def coupled_run(case, nprocs):
    """pcddFoam and pcdd-liggghts on nprocs ranks each; returns the wall time."""
    if nprocs > 1:
        run(["decomposePar"], case, "log.decomposePar")
    foam_cmd = (MPI + [FOAM, "-parallel"]) if nprocs > 1 else [FOAM]
    t0 = time.time()
    flog = open(os.path.join(case, "log.pcddFoam"), "w")
    foam = subprocess.Popen(["timeout", "100"] + foam_cmd, cwd=case, stdout=flog, stderr=subprocess.STDOUT)
    STARTED.append(foam)
    ep_file = os.path.join(case, "coupling.endpoint")
    for _ in range(600):
        if os.path.exists(ep_file) and open(ep_file).read().strip():
            break
        if foam.poll() is not None:
            break
        time.sleep(0.05)
    else:
        fail("pcddFoam wrote no coupling.endpoint within 30 s")
    if not os.path.exists(ep_file):
        print(open(os.path.join(case, "log.pcddFoam")).read()[-2000:])
        fail("pcddFoam stopped before writing coupling.endpoint")
    endpoint = open(ep_file).read().strip()
    lmp_cmd = [LMP, "-in", "in.microRiser", "-log", "log.liggghts", "-var", "endpoint", endpoint,
               "-var", "nsteps", str(NSTEPS), "-var", "dump_every", str(NSTEPS),
               "-var", "vtk_every", str(NSTEPS)]
    if nprocs > 1:
        lmp_cmd = MPI + lmp_cmd
    screen = open(os.path.join(case, "log.liggghts.screen"), "w")
    lmp = subprocess.Popen(["timeout", "100"] + lmp_cmd, cwd=case, stdout=screen, stderr=subprocess.STDOUT)
    STARTED.append(lmp)
    lrc, frc = lmp.wait(timeout=110), foam.wait(timeout=110)
    wall = time.time() - t0
    if lrc != 0 or frc != 0:
        print(open(os.path.join(case, "log.pcddFoam")).read()[-2500:])
        print(open(os.path.join(case, "log.liggghts.screen")).read()[-2500:])
        fail(f"{os.path.basename(case)}: exit codes {lrc} (pcdd-liggghts), {frc} (pcddFoam; 124 = time-out)")
    return wall


def thermo_rows(case):
    """step time atoms ke epsmean vymean removed fed waiting in+waiting mass_removed imp_x imp_y"""
    return [[float(v) for v in line.split()]
            for b in thermo_blocks(os.path.join(case, "log.liggghts")) if len(b.header) == 13
            for line in b.lines]


def momentum_rows(case):
    return read_table(os.path.join(case, "postProcessing", "pcddFoam", "momentumExchange.dat"))


def check_run(name, case, nprocs):
    """Conservation on one run; returns its time-averaged outputs."""
    if nprocs > 1:
        if "nProcs : 2" not in open(os.path.join(case, "log.pcddFoam")).read():
            fail(f"{name}: pcddFoam did not run on 2 processes")
        if "1 by 2 by 1 MPI processor grid" not in open(os.path.join(case, "log.liggghts")).read():
            fail(f"{name}: pcdd-liggghts did not run on a 1 x 2 x 1 processor grid")
    rows = thermo_rows(case)
    if len(rows) != NSTEPS // THERMO + 1:
        fail(f"{name}: {len(rows)} thermo lines, expected {NSTEPS // THERMO + 1}")
    for r in rows:
        if r[9] != N or r[2] + r[8] != N:
            fail(f"{name}: step {r[0]:.0f}: in system {r[2]:.0f} + waiting {r[8]:.0f} "
                 f"(f_feed[5] = {r[9]:.0f}) is not {N}")
    if rows[-1][6] < 1:
        fail(f"{name}: no particle left through the outlet: the flux comparison would be empty")
    mom = momentum_rows(case)
    if len(mom) != NSTEPS // RATIO:
        fail(f"{name}: {len(mom)} gas steps in momentumExchange.dat, expected {NSTEPS // RATIO}")
    # columns: t, gasLoss(3), particleImpulse(3), correction(3), cumGasLoss(3), cumImpulse(3),
    # cumDifference(3), pending(3)
    last = mom[-1]
    cum_loss, cum_imp, pending = last[10:13], last[13:16], last[19:22]
    scale = max(abs(v) for v in cum_imp)
    gas_err = max(abs(a - b - p) for a, b, p in zip(cum_loss, cum_imp, pending)) / scale
    dem_imp = rows[-1][11:13]
    dem_err = max(abs(a - b) for a, b in zip(dem_imp, cum_imp[:2])) / scale
    print(f"{name}: {N} particles conserved at {len(rows)} thermo lines ({rows[-1][6]:.0f} left and "
          f"were re-fed, {rows[-1][8]:.0f} waiting); gas loss - particle impulse - pending = "
          f"{gas_err:.1e}, DEM-applied - gas-received impulse = {dem_err:.1e} of the impulse "
          f"{scale:.3e} N s")
    if gas_err > 1e-12 or dem_err > 1e-12:
        fail(f"{name}: momentum is not conserved to round-off (limit 1e-12 relative)")
    # Time averages over the thermo lines after the first (t > 0), and the mean outlet flux.
    body = rows[1:]
    t_end = rows[-1][1]
    area = 2.5e-3 * 54e-6
    mass = 930.0 * 3.141592653589793 / 6 * 54e-6 ** 3
    outputs = {"mean kernel porosity": sum(r[4] for r in body) / len(body),
               "mean particle vy [m/s]": sum(r[5] for r in body) / len(body),
               "outlet flux [kg/(m2 s)]": rows[-1][10] / (area * t_end)}
    # The smallest change each output can show: round-off for the means, one particle for the flux.
    quantum = {"mean kernel porosity": 1e-12 * outputs["mean kernel porosity"],
               "mean particle vy [m/s]": 1e-12 * abs(outputs["mean particle vy [m/s]"]),
               "outlet flux [kg/(m2 s)]": mass / (area * t_end)}
    return outputs, quantum


def main():
    os.makedirs(WORK, exist_ok=True)
    runs = {}
    for name, nprocs, tol in (("np1", 1, None), ("np2", 2, None), ("np1_perturbed", 1, 0.1)):
        case = make_case(name, tol)
        wall = coupled_run(case, nprocs)
        print(f"{name}: {NSTEPS} DEM steps, {N} particles, {nprocs}+{nprocs} ranks: {wall:.1f} s wall")
        runs[name], quantum = check_run(name, case, nprocs)
        if f"coupling scheme {SCHEME}" not in open(os.path.join(case, "log.pcddFoam")).read():
            fail(f"{name}: log.pcddFoam does not say 'coupling scheme {SCHEME}'")
    bad = []
    print(f"{'output':28s} {'np 1+1':>14s} {'np 2+2':>14s} {'perturbed 1+1':>14s} "
          f"{'|np2 - np1|':>11s} {'drift':>9s} {'quantum':>9s}")
    for k in runs["np1"]:
        a, b, c = runs["np1"][k], runs["np2"][k], runs["np1_perturbed"][k]
        noise = max(abs(c - a), quantum[k])
        print(f"{k:28s} {a:14.10g} {b:14.10g} {c:14.10g} {abs(b - a):11.2e} {abs(c - a):9.2e} "
              f"{quantum[k]:9.2e}")
        if abs(b - a) > 3 * noise:
            bad.append(k)
    if bad:
        fail("np 2+2 differs from np 1+1 by more than 3x the noise (the larger of the round-off "
             "drift and the output's quantum) in: " + ", ".join(bad))
    print("PASS")


if __name__ == "__main__":
    main()
