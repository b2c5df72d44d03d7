#!/usr/bin/env python3
"""A fix coupling/pcdd or fix riser/feed command with bad arguments must stop pcdd-liggghts
with an ERROR line containing the expected text (which names the keyword), non-zero exit,
within the time-out (a coupling that cannot connect must give up, not hang).
usage: bad_input_check.py PCDD_LIGGGHTS INPUT WORKDIR "FIX COMMAND" "EXPECTED TEXT" """
import os
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402

exe, script, work, fixline, expected = positional(
    __doc__, "PCDD_LIGGGHTS", "INPUT", "WORKDIR", "FIX_COMMAND", "EXPECTED_TEXT")
os.makedirs(work, exist_ok=True)
proc = subprocess.run(["timeout", "60", exe, "-in", script, "-log", "log.liggghts", "-var",
                       "fixline", fixline], cwd=work, stdout=subprocess.PIPE,
                      stderr=subprocess.STDOUT, text=True, errors="replace")
errors = [l for l in proc.stdout.splitlines() if l.startswith("ERROR")]
print(f"command: {fixline}\nexit status {proc.returncode}; " + (errors[0] if errors else "no ERROR line"))
if proc.returncode == 0 or proc.returncode == 124:
    print("FAIL: expected a non-zero exit status from an ERROR (124 = timed out)")
    sys.exit(1)
if not errors or expected not in errors[0]:
    print(f"FAIL: the ERROR line does not contain '{expected}'")
    sys.exit(1)
print("PASS")
