"""Helpers of the coupled-run checks (restart_check.py, in_process_check.py): start the socket
peer, run pcdd-liggghts or the in-process program under a time-out, read thermo tables and
reports. Every process runs under a time-out and is killed at exit, so nothing can hang."""
import atexit
import os
import shutil
import subprocess
import sys
import tempfile
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.proc import STARTED  # noqa: E402
from pcdd.checks import fail  # noqa: E402
from pcdd.liggghts import thermo_blocks, thermo_rows  # noqa: E402,F401 (thermo_rows for coupled_check)

# UNIX socket paths are limited to 107 bytes: keep them in a short temporary folder.
SOCKDIR = tempfile.mkdtemp(prefix="pcdd-cpl-")
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]
# The socket folder goes at exit (the shared helper kills the processes of STARTED).
atexit.register(shutil.rmtree, SOCKDIR, True)


def lammps_args(script, log, variables):
    args = ["-in", script, "-log", log]
    for k, v in variables.items():
        args += ["-var", k, str(v)]
    return args


def run(cmd, work, name, nprocs=1, timeout=120):
    """Runs cmd (under mpirun if nprocs > 1) in `work`; returns (exit code, seconds, output);
    the output is also written to name.screen."""
    if nprocs > 1:
        cmd = MPIRUN + ["-np", str(nprocs)] + cmd
    t0 = time.time()
    proc = subprocess.run(["timeout", str(timeout)] + cmd, cwd=work, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, errors="replace")
    with open(os.path.join(work, name + ".screen"), "w") as f:
        f.write(proc.stdout)
    return proc.returncode, time.time() - t0, proc.stdout


def start_peer(peer, work, name, args, endpoint=None):
    """uniform_gas_peer listening at a fresh UNIX socket (or `endpoint`); returns (process,
    endpoint)."""
    endpoint = endpoint or "unix:" + os.path.join(SOCKDIR, name + ".sock")
    out = open(os.path.join(work, name + ".peer.out"), "w")
    cmd = [peer, "--endpoint", endpoint, "--connect-timeout", "20", "--read-timeout", "20",
           "--report", os.path.join(work, name + ".report")] + args
    proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, cwd=work)
    STARTED.append(proc)
    return proc, endpoint


def finish_peer(proc, work, name):
    try:
        rc = proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        fail(f"peer {name} did not exit")
    return rc, open(os.path.join(work, name + ".peer.out")).read()


def report(work, name):
    values = {}
    with open(os.path.join(work, name + ".report")) as f:
        for line in f:
            words = line.split()
            values[words[0]] = [float(w) for w in words[1:]]
    return values


def thermo_lines(work, name):
    """The thermo rows of a log as text lines (for bitwise comparison) and as dicts."""
    blocks = thermo_blocks(os.path.join(work, name + ".log"))
    lines = [line.strip() for b in blocks for line in b.lines]
    rows = [row for b in blocks for row in b.rows()]
    if not rows:
        fail(f"no thermo output in {name}.log")
    return lines, rows


def errors(text):
    return [l for l in text.splitlines() if l.startswith("ERROR")]
