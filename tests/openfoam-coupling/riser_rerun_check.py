#!/usr/bin/env python3
"""tutorials/microRiser/Allrun run twice in one folder: the second run uses its own settings
only, not what the first one wrote into the case (the files Allrun edits are put back by
Allclean from their *.orig copies), and Allclean leaves those files as shipped.
Run 1: sequential scheme, Wen-Yu drag, a 20 x 320 gas mesh; run 2: the defaults (concurrent,
PCDD, 10 x 160). usage: riser_rerun_check.py TUTORIAL WORKDIR FOAM LIGGGHTS STATS DEMO"""
import filecmp
import os
import re
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.checks import fail  # noqa: E402
from pcdd.cli import positional  # noqa: E402

EDITED = ("system/controlDict", "system/blockMeshDict", "constant/pcddProperties")


def run(case, env, settings):
    r = subprocess.run(["bash", os.path.join(case, "Allrun")], env=dict(env, **settings),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=240)
    if r.returncode != 0:
        print(r.stdout[-3000:])
        fail(f"Allrun with {settings} exited with {r.returncode}")
    return (open(os.path.join(case, "log.pcddFoam"), errors="replace").read(),
            open(os.path.join(case, "log.blockMesh"), errors="replace").read())


def expect(logs, props, scheme, drag, cells, label):
    log, mesh_log = logs
    said = (f"coupling scheme {scheme}", f"drag law {drag}")
    missing = [s for s in said if s not in log]
    n_scheme = len(re.findall(r"(?m)^couplingScheme\s", props))
    m = re.search(r"(?m)^\s*nCells:\s*(\d+)", mesh_log)
    got_cells = int(m.group(1)) if m else None
    print(f"{label}: log says {said}: {'yes' if not missing else 'no: ' + str(missing)}; "
          f"couplingScheme entries {n_scheme}; cells {got_cells}")
    if missing or n_scheme != 1 or got_cells != cells:
        fail(f"{label}: expected scheme {scheme}, drag {drag}, one couplingScheme entry and "
             f"{cells} cells")


def main():
    tutorial, work, foam, lmp, stats, demo = positional(
        __doc__, "TUTORIAL", "WORKDIR", "FOAM", "LIGGGHTS", "STATS", "DEMO")
    case = os.path.join(work, "microRiser")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(tutorial, case, ignore=shutil.ignore_patterns(
        "log.*", "post", "report", "VTK", "polyMesh", "coupling.endpoint*", "[1-9]*", "0.*",
        "processor*", "riser.data", "*.orig"))
    env = dict(os.environ, PCDD_REPO=os.path.dirname(os.path.dirname(os.path.abspath(tutorial))),
               PCDD_FOAM_BIN=foam, PCDD_LIGGGHTS_BIN=lmp, PCDD_RISER_STATS_BIN=stats,
               PCDD_DEMO_BIN=demo, PCDD_RISER_TIME="0.0001", PCDD_RISER_REPORT="0")
    props = os.path.join(case, "constant", "pcddProperties")
    log = run(case, env, {"PCDD_RISER_SCHEME": "sequential", "PCDD_RISER_DRAG": "WenYu",
                          "PCDD_RISER_MESH": "20x320"})
    expect(log, open(props).read(), "sequential", "WenYu", 6400, "run 1 (sequential, WenYu, 20x320)")
    log = run(case, env, {})
    expect(log, open(props).read(), "concurrent", "PCDD", 1600, "run 2 (the defaults)")
    subprocess.run(["sh", os.path.join(case, "Allclean")], check=True, timeout=60)
    changed = [f for f in EDITED
               if not filecmp.cmp(os.path.join(case, f), os.path.join(tutorial, f), shallow=False)]
    left = [f + ".orig" for f in EDITED if os.path.exists(os.path.join(case, f + ".orig"))]
    if changed or left:
        fail(f"after Allclean: differ from the tutorial {changed}, left over {left}")
    print("riser_rerun_check: each run used its own settings; Allclean restored "
          + ", ".join(EDITED))


if __name__ == "__main__":
    main()
