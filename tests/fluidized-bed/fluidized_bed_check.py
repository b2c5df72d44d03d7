#!/usr/bin/env python3
"""ctest driver of a fluidised-bed tutorial's Allrun --short (tutorials/fluidizedBed or
tutorials/fluidizedBed3D): copies the case into WORK, runs its Allrun --short with the given
executables (pcddFoam + pcdd-liggghts over TCP, one inlet velocity above minimum fluidisation)
and passes its exit status on. Allrun --short ends with the case's analyse.py check: in 3D the
bed pressure drop against the bed's buoyant weight per area (2 %); in the quasi-2D bed against
the model-A momentum balance of the run's own porosity fields (2 %; its README says why not
against the weight per area).
usage: fluidized_bed_check.py CASE WORK PCDDFOAM PCDD_LIGGGHTS WEN_YU"""
import os
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
WALL_LIMIT = 140   # [s] whole run; each program also has its own timeout inside Allrun


def main():
    case, work, foam, lmp, wen_yu = positional(__doc__, "CASE", "WORK", "PCDDFOAM", "PCDD_LIGGGHTS",
                                               "WEN_YU")
    dst = os.path.join(work, os.path.basename(os.path.normpath(case)))
    shutil.rmtree(dst, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    shutil.copytree(case, dst, ignore=shutil.ignore_patterns("runs", "log.*", "*.png", "sweep.dat"))
    # PCDD_REPO: the copied case's scripts import the repository's python/pcdd.
    env = dict(os.environ, PCDD_REPO=REPO, PCDD_FOAM_BIN=foam, PCDD_LIGGGHTS_BIN=lmp, PCDD_WEN_YU_BIN=wen_yu,
               PCDD_RUN_TIMEOUT="120")
    try:
        proc = subprocess.run([os.path.join(dst, "Allrun"), "--short"], cwd=dst, env=env,
                              timeout=WALL_LIMIT, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
    except subprocess.TimeoutExpired as e:
        print((e.stdout or b"").decode() if isinstance(e.stdout, bytes) else (e.stdout or ""))
        print(f"fluidized_bed_check.py: Allrun --short did not finish within {WALL_LIMIT} s")
        return 1
    print(proc.stdout)
    if proc.returncode != 0:
        print(f"fluidized_bed_check.py: Allrun --short exited with {proc.returncode}")
    return proc.returncode


if __name__ == "__main__":
    sys.exit(main())
