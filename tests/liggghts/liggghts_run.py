"""Helpers shared by the LIGGGHTS integration tests: run a LIGGGHTS executable on an input
script in a scratch folder and read its thermo output (python/pcdd/liggghts.py)."""
import os
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.checks import fail  # noqa: E402,F401 (the scripts call lr.fail)
from pcdd.liggghts import thermo_blocks  # noqa: E402


def run(executable, script, workdir, variables=None, nprocs=1, log="log.liggghts", check=True):
    """Runs `executable -in script -var k v ... -log log` in workdir (under mpirun if nprocs > 1).
    Returns (returncode, combined screen output)."""
    os.makedirs(workdir, exist_ok=True)
    cmd = [executable, "-in", os.path.abspath(script), "-log", log]
    for key, value in (variables or {}).items():
        cmd += ["-var", key, str(value)]
    if nprocs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
    proc = subprocess.run(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, errors="replace", timeout=600)
    if check and proc.returncode != 0:
        sys.stderr.write(proc.stdout[-4000:])
        raise SystemExit(f"FAIL: {' '.join(cmd)} exited with {proc.returncode}")
    return proc.returncode, proc.stdout


def thermo_table(log_path, block=-1):
    """One thermo block as (header, list of float rows)."""
    header, rows = thermo_blocks(log_path)[block]
    return header, [[float(w) for w in r.split()] for r in rows]
