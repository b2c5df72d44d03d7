#!/usr/bin/env python3
"""pcddFoam's direct pressure solver (openfoam-solver/src/linearSolvers/bandedLDLT) on the micro
riser's gas case (tutorials/microRiser: 10 x 160 cells) with a fixed bed of 600 particles in its
lower quarter (particleSource type file: the drag makes the pressure matrix non-uniform), 25 gas
steps of 2e-6 s:
  * against stock OpenFOAM's PCG (DIC) converged to 1e-14: U and p equal to 1e-9 of their
    largest value (PCG at the tutorial's former 1e-6 differs by ~1e-5);
  * every p solve of the log is "bandedLDLT ... No Iterations 1" with a final residual < 1e-12
    (the normalised residual OpenFOAM's solvers report);
  * the case decomposed on 2 processes: refused (a non-zero exit naming the coupled patches:
    the solver factorises the whole matrix on one process).

usage: linear_solver_check.py TUTORIAL WORKDIR PCDDFOAM"""
import os
import random
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.checks import edit, fail  # noqa: E402
from pcdd.cli import positional  # noqa: E402

TUTORIAL, WORK, FOAM = positional(__doc__, "TUTORIAL", "WORKDIR", "PCDDFOAM")
STEPS, DT = 25, 2e-6
DIRECT = "p     { solver bandedLDLT; tolerance 1e-6; relTol 0; }"
PCG_TIGHT = "p     { solver PCG; preconditioner DIC; tolerance 1e-14; relTol 0; maxIter 5000; }"


def make_case(name, p_solver):
    case = os.path.join(WORK, name)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    for sub in ("0", "constant", "system"):
        shutil.copytree(os.path.join(TUTORIAL, sub), os.path.join(case, sub))
    props = os.path.join(case, "constant", "pcddProperties")
    text = open(props).read()
    text, n = re.subn(r"(?s)particleSource\s*\{.*?\}", 'particleSource { type file; file "bed.dat"; }', text, count=1)
    if n != 1:
        fail(f"{props}: no particleSource dictionary")
    text = text.replace("PCDDCoeffs { porosity kernel; }", "PCDDCoeffs { porosity cell; }")
    text += "logInterval 1;   // every p solve in the log\n"
    open(props, "w").write(text)
    rng = random.Random(7)
    with open(os.path.join(case, "bed.dat"), "w") as out:
        for _ in range(600):
            out.write(f"{rng.uniform(0.1e-3, 2.4e-3):.9e} {rng.uniform(0.1e-3, 10e-3):.9e} 0 0 0 0 54e-6\n")
    solution = os.path.join(case, "system", "fvSolution")
    found = re.search(r"(?m)^    p     \{[^}]*\}", open(solution).read())
    if not found:
        fail(f"{solution}: no p solver line")
    edit(solution, found.group(0), p_solver)
    control = os.path.join(case, "system", "controlDict")
    text = open(control).read()
    for key, value in (("endTime", repr(STEPS * DT)), ("writeInterval", str(STEPS))):
        text, n = re.subn(rf"(?m)^{key}\s+[^;]*;", f"{key} {value};", text)
        if n != 1:
            fail(f"{control}: no {key}")
    open(control, "w").write(text)
    return case


def run(cmd, case, log):
    with open(os.path.join(case, log), "w") as out:
        return subprocess.run(["timeout", "120"] + cmd, cwd=case, stdout=out,
                              stderr=subprocess.STDOUT).returncode


def field(case, name):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and float(d) > 0]
    if not times:
        fail(f"{case}: no time written")
    text = open(os.path.join(case, max(times, key=float), name)).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    if not m:
        fail(f"{case}: {name} has no nonuniform internalField")
    n, body = int(m.group(2)), text[m.end():]
    if m.group(1) == "scalar":
        return [float(v) for v in body.split(")")[0].split()[:n]]
    return [float(c) for v in re.findall(r"\(([^()]*)\)", body)[:n] for c in v.split()]


results = {}
for name, solver in (("direct", DIRECT), ("pcg", PCG_TIGHT)):
    case = make_case(name, solver)
    if run(["blockMesh"], case, "log.blockMesh") != 0:
        fail(f"{name}: blockMesh failed")
    if run([FOAM], case, "log.pcddFoam") != 0:
        fail(f"{name}: pcddFoam failed (see {case}/log.pcddFoam)")
    results[name] = case

log = open(os.path.join(results["direct"], "log.pcddFoam")).read()
solves = re.findall(r"(\w+):\s+Solving for p, Initial residual = (\S+), Final residual = (\S+), "
                    r"No Iterations (\d+)", log)
if not solves:
    fail("the direct run's log has no p solves")
worst = max(float(f.rstrip(",")) for _, _, f, _ in solves)
print(f"direct: {len(solves)} p solves logged, solver {solves[0][0]}, largest final residual {worst:.1e}")
if any(s != "bandedLDLT" or it != "1" for s, _, _, it in solves):
    fail("a p solve was not bandedLDLT in 1 iteration")
if not worst < 1e-12:
    fail(f"final residual {worst:.1e} (limit 1e-12)")

for name in ("U", "p"):
    a, b = field(results["direct"], name), field(results["pcg"], name)
    scale = max(abs(v) for v in b)
    diff = max(abs(x - y) for x, y in zip(a, b)) / scale
    print(f"{name}: direct vs PCG(1e-14) max difference {diff:.1e} of the largest (limit 1e-9)")
    if not diff < 1e-9:
        fail(f"{name} differs from the converged PCG solution")

# Decomposed: the solver refuses the processor patches.
case = make_case("decomposed", DIRECT)
open(os.path.join(case, "system", "decomposeParDict"), "w").write(
    "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
    "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 2 1); }\n")
if run(["blockMesh"], case, "log.blockMesh") != 0 or run(["decomposePar"], case, "log.decomposePar") != 0:
    fail("decomposed: blockMesh or decomposePar failed")
rc = run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", FOAM, "-parallel"],
         case, "log.pcddFoam")
text = open(os.path.join(case, "log.pcddFoam")).read()
print(f"decomposed: exit {rc}")
if rc == 0 or "coupled patches" not in text:
    fail("the decomposed run was not refused naming the coupled patches")
print("OK")
