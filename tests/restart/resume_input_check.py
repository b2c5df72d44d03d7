#!/usr/bin/env python3
"""Bad input of a resume: a time directory marked resumable (it holds dragDeficit) but without
alpha must stop pcddFoam with an error naming the missing file, non-zero exit, before it
listens for the DEM side (no coupling.endpoint written).

usage: resume_input_check.py CASE WORKDIR PCDDFOAM"""
import os
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402
from pcdd.checks import fail  # noqa: E402

CASE, WORK, FOAM = (os.path.abspath(a) for a in positional(__doc__, "CASE", "WORKDIR", "PCDDFOAM"))


case = os.path.join(WORK, "missing_alpha")
shutil.rmtree(case, ignore_errors=True)
shutil.copytree(CASE, case)
r = subprocess.run(["blockMesh"], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                   text=True, timeout=60)
if r.returncode != 0:
    print(r.stdout[-2000:])
    fail("blockMesh failed")
# A written time 0.001 with U, p (the initial ones) and dragDeficit, but no alpha.
t = os.path.join(case, "0.001")
os.makedirs(t)
for name in ("U", "p"):
    shutil.copy(os.path.join(case, "0", name), t)
with open(os.path.join(t, "dragDeficit"), "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class volVectorField; object dragDeficit; }\n"
            "dimensions [1 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
            "boundaryField { inlet { type calculated; value uniform (0 0 0); }\n"
            " outlet { type calculated; value uniform (0 0 0); }\n"
            " walls { type calculated; value uniform (0 0 0); }\n"
            " frontAndBack { type empty; } }\n")
r = subprocess.run(["timeout", "60", FOAM], cwd=case, stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, text=True)
out = r.stdout
expected = "holds dragDeficit but no alpha"
missing = os.path.join(t, "alpha")
if r.returncode == 0:
    fail("pcddFoam exited with 0")
if r.returncode == 124:
    fail("pcddFoam hung (killed after 60 s)")
if expected not in out or missing not in out:
    print(out[-3000:])
    fail(f"no error '{expected}' naming {missing}")
if os.path.exists(os.path.join(case, "coupling.endpoint")):
    fail("pcddFoam wrote coupling.endpoint before stopping")
print(f"PASS: pcddFoam exited with {r.returncode}: '{expected}', naming {missing}")
