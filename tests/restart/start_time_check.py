#!/usr/bin/env python3
"""A resume whose two sides start from different times must stop both sides at the handshake
(coupling::agree_settings, 'start_time'), with an error naming both times, within 10 s.

On the restart test's riser (tests/restart/case, in.restart_dem), with the transport given:
  first leg: 0 -> t1 = 1 ms, DEM write_restart at step 4000, gas writes 0.5 ms and 1 ms;
  then the DEM resumed from the restart file (t = 4000 x 2.5e-7 s = 1 ms) with the gas started
  from a different time, each one a leg that must fail:
    gas_from_0     the gas from its 0/ (a new run)
    gas_from_0.5ms the gas from an earlier written time, 0.0005
  and, as the control that the failure is the time and nothing else of the set-up, the same
  resume with the gas from 0.001 couples and runs 8 gas steps (exit 0).
Checked for each failing leg: both sides exit non-zero (socket: pcdd-liggghts and pcddFoam;
in-process: pcddFoam, which runs the DEM input), the leg (both processes started to both
ended) takes < 10 s, and each side's output has the mismatch with both times.

usage: start_time_check.py TRANSPORT CASE DEM_INPUT WORKDIR PCDDFOAM PCDD_LIGGGHTS
TRANSPORT: socket | inprocess

The legs are run by restart_check.py's helpers (prepare, run_leg), imported from it."""
import os
import re
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402

TRANSPORT = positional(__doc__, "TRANSPORT", "CASE", "DEM_INPUT", "WORKDIR", "PCDDFOAM", "PCDD_LIGGGHTS")[0]
if TRANSPORT not in ("socket", "inprocess"):
    sys.exit(f"start_time_check.py: TRANSPORT is '{TRANSPORT}', expected socket or inprocess")
WALL_LIMIT = 10.0  # [s] both sides must have stopped within this of the leg's start


def import_restart_check():
    """restart_check.py as a module, configured by its command line (kernel porosity, damped
    contacts: the riser's); it reads its configuration from sys.argv when imported."""
    argv = sys.argv
    sys.argv = [os.path.join(HERE, "restart_check.py"), TRANSPORT, "kernel", "damped"] + argv[2:]
    try:
        sys.path.insert(0, HERE)
        import restart_check
    finally:
        sys.argv = argv
        sys.path.pop(0)
    return restart_check


rc = import_restart_check()
fail = rc.fail


class LegFailed(Exception):
    pass


def raise_leg_failed(message):
    raise LegFailed(message)


def failing_leg(case, tag, gas_start):
    """The resumed DEM with the gas from gas_start: must fail. Returns (exit codes, wall, logs)."""
    cd = os.path.join(case, "system", "controlDict")
    rc.set_entry(cd, "startFrom", "startTime")
    rc.set_entry(cd, "startTime", gas_start)
    rc.fail = raise_leg_failed  # run_leg's failure report: caught here, it is what we expect
    t0 = time.time()
    try:
        rc.run_leg(case, tag, rc.T2, {"resume": 1, "write": 0, "nsteps": rc.T2_STEPS - rc.T1_STEPS})
    except LegFailed as e:
        wall = time.time() - t0
        message = str(e)
    else:
        fail(f"{tag}: the resume with the gas from {gas_start} and the DEM from 1 ms ran")
    finally:
        rc.fail = fail
    # run_leg's report: "TAG: pcdd-liggghts exited with A, pcddFoam with B" (socket) or
    # "TAG: pcddFoam (inProcess) exited with A"; "killed" = it did not exit.
    codes = [int(c) if c != "killed" else c for c in re.findall(r"\bwith (-?\d+|killed)\b", message)]
    logs = {}
    for side, name in (("pcddFoam", f"log.pcddFoam.{tag}"), ("DEM", f"log.liggghts.{tag}.screen")):
        p = os.path.join(case, name)
        logs[side] = open(p, errors="replace").read() if os.path.exists(p) else ""
    return codes, wall, logs, message


def check_failing_leg(case, tag, gas_start, gas_time_text):
    codes, wall, logs, message = failing_leg(case, tag, gas_start)
    expected = 2 if TRANSPORT == "socket" else 1  # pcdd-liggghts and pcddFoam, or pcddFoam
    if len(codes) != expected or any(not isinstance(c, int) or c == 0 for c in codes):
        fail(f"{tag}: '{message}': expected {expected} non-zero exit codes")
    if 124 in codes:
        fail(f"{tag}: a side was killed by its time-out (exit 124), it did not stop by itself")
    if wall >= WALL_LIMIT:
        fail(f"{tag}: the two sides took {wall:.1f} s to stop, not < {WALL_LIMIT} s")
    # Each side's own output names the mismatch and both times (the DEM side's ERROR line,
    # pcddFoam's FatalError; in-process both are in pcddFoam's output and the DEM's screen).
    needed = ["handshake mismatch in 'start_time'", "start time 0.001 s (the DEM side)",
              f"start time {gas_time_text} s (the gas (CFD) side)",
              "start the gas side from time 0.001 s",
              f"restart file written at t = {gas_time_text} s"]
    for side, text in logs.items():
        flat = " ".join(text.split())  # OpenFOAM may wrap long lines
        missing = [n for n in needed if n not in flat]
        if missing:
            print(text[-3000:])
            fail(f"{tag}: the {side} output lacks {missing}")
    line = next(l for l in logs["DEM"].splitlines() if "start_time" in l)
    print(f"{tag}: exit codes {codes} after {wall:.1f} s; DEM side: {line.strip()[:200]}...")


def main():
    os.makedirs(rc.WORK, exist_ok=True)
    case = rc.prepare("start_time")
    t0 = time.time()
    rc.run_leg(case, "first", rc.T1, {"resume": 0, "write": 1, "nsteps": rc.T1_STEPS})
    for t in ("0.0005", rc.T1):
        if not os.path.isdir(os.path.join(case, t)):
            fail(f"the first leg wrote no gas time {t}")
    if not os.path.exists(os.path.join(case, "dem.restart")):
        fail("the first leg wrote no dem.restart")
    print(f"first leg 0 -> 1 ms in {time.time() - t0:.1f} s")
    check_failing_leg(case, "gas_from_0", "0", "0")
    check_failing_leg(case, "gas_from_0.5ms", "0.0005", "0.0005")
    # Control: the matching resume couples (8 gas steps, 64 DEM steps).
    cd = os.path.join(case, "system", "controlDict")
    rc.set_entry(cd, "startFrom", "startTime")
    rc.set_entry(cd, "startTime", rc.T1)
    screen = rc.run_leg(case, "control", "0.001016", {"resume": 1, "write": 0, "nsteps": 64})
    if "fix coupling/pcdd: coupled with" not in screen:
        fail("control: the resume from 1 ms on both sides did not report the coupling")
    print("control: gas and DEM both from 1 ms couple and run 8 gas steps")
    print(f"PASS ({TRANSPORT}): a resume from different times stops both sides with the mismatch")


main()
