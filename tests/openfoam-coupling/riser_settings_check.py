#!/usr/bin/env python3
"""tutorials/microRiser/Allrun refuses a bad setting before it runs anything: each case below
must exit non-zero with a message naming the environment variable, and leave no program
running. usage: riser_settings_check.py TUTORIAL WORKDIR FOAM LIGGGHTS STATS DEMO"""
import os
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402

BAD = [
    ("PCDD_RISER_FRICTION", "-0.3"),
    ("PCDD_RISER_WALL_FRICTION", "abc"),
    ("PCDD_RISER_ROLLING", "nan"),
    ("PCDD_RISER_WALL_ROLLING", "-1"),
    ("PCDD_RISER_WALL_RESTITUTION", "1.5"),
    ("PCDD_RISER_HAMAKER", "inf"),
    ("PCDD_RISER_WALL_HAMAKER", "-1e-20"),
    ("PCDD_RISER_MESH", "10by160"),
    ("PCDD_RISER_MESH", "0x160"),
    ("PCDD_RISER_SCHEME", "parallel"),
    ("PCDD_RISER_PROFILING", "yes"),
    ("PCDD_RISER_POROSITY", "voronoi"),
    ("PCDD_RISER_DEM_PROCS", "0"),
]


def main():
    tutorial, work, foam, lmp, stats, demo = positional(
        __doc__, "TUTORIAL", "WORKDIR", "FOAM", "LIGGGHTS", "STATS", "DEMO")
    case = os.path.join(work, "microRiser")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(tutorial, case)
    failures = []
    for name, value in BAD:
        env = dict(os.environ, PCDD_REPO=os.path.dirname(os.path.dirname(os.path.abspath(tutorial))),
                   PCDD_FOAM_BIN=foam, PCDD_LIGGGHTS_BIN=lmp, PCDD_RISER_STATS_BIN=stats,
                   PCDD_DEMO_BIN=demo, PCDD_RISER_TIME="0.0004", **{name: value})
        r = subprocess.run(["bash", os.path.join(case, "Allrun")], env=env, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, timeout=120)
        text = r.stdout.strip()
        ok = r.returncode != 0 and name in text and value in text and "listens" not in text
        print(f"{'ok  ' if ok else 'FAIL'} {name}={value!r}: exit {r.returncode}: {text[-200:]}")
        if not ok:
            failures.append(name)
    if failures:
        sys.exit(f"riser_settings_check: not refused with a message naming it: {failures}")
    print(f"riser_settings_check: {len(BAD)} bad settings refused before any run")


if __name__ == "__main__":
    main()
