#!/usr/bin/env python3
"""A pcdd style command with bad arguments must stop LIGGGHTS with an ERROR line that contains
the expected text (which names the keyword) and a non-zero exit status.

usage: check_bad_input.py EXE INPUT WORKDIR "FIX COMMAND" "EXPECTED TEXT" [var=value ...]"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import liggghts_run as lr
from pcdd.cli import positional  # noqa: E402 (python/ is on the path through liggghts_run)


def main():
    exe, script, workdir, fixline, expected, extras = positional(
        __doc__, "EXE", "INPUT", "WORKDIR", "FIX_COMMAND", "EXPECTED_TEXT", "VAR=VALUE...")
    variables = {"fixline": fixline, "skin": "5e-6", "bz": "f",
                 "pre": "fix hA all property/global hamakerConstant peratomtypepair 1 1e-20"}
    for extra in extras:
        if "=" not in extra:
            lr.fail(f"argument '{extra}' is not var=value")
        key, value = extra.split("=", 1)
        variables[key] = value
    rc, out = lr.run(exe, script, workdir, variables, check=False)
    errors = [l for l in out.splitlines() if l.startswith("ERROR")]
    print(f"command: {fixline}\nexit status {rc}; " + (errors[0] if errors else "no ERROR line"))
    if rc == 0:
        lr.fail("LIGGGHTS exited with status 0")
    if not errors:
        lr.fail("no ERROR line in the output")
    if expected not in errors[0]:
        lr.fail(f"the ERROR line does not contain '{expected}'")
    print("PASS")


if __name__ == "__main__":
    main()
