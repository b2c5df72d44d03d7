#!/usr/bin/env python3
"""pressureDrop.py TIME U_IN LAW [--json WALL CPU]: prints one table row: the bed's pressure
drop from the latest pcddFoam run (mean p over the first cell row; outlet p = 0), the bed's
mean porosity (cells wholly inside the bed), and Ergun's equation at that porosity; with
--json the same as one JSON object (dp, eps, ergun, and WALL, CPU as cost_wall, cost_cpu)."""
import argparse
import json
import os
import sys

sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"),
                os.path.join(os.environ.get("PCDD_REPO", "."), "python")]  # in the tree, or a copy's
from pcdd.foam import internal_field  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__,
                             formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("time", help="the time folder of the run's fields (p, alpha)")
ap.add_argument("u_in", type=float, help="the inlet velocity [m/s]")
ap.add_argument("law", help="the drag law (a label of the row)")
ap.add_argument("--json", nargs=2, type=float, metavar=("WALL", "CPU"),
                help="print one JSON object with the run's wall and CPU time [s]")
args = ap.parse_args()
t, u, law = args.time, args.u_in, args.law
RHO, MU, D, L = 1.28, 1.7e-5, 200e-6, 10e-3
NX, NY, NZ, DY = 2, 16, 2, 1e-3
NCELLS = NX * NY * NZ

p, a = internal_field("%s/p" % t, NCELLS), internal_field("%s/alpha" % t, NCELLS)
cells = lambda rows: [i + NX * (j + NY * k) for k in range(NZ) for j in rows for i in range(NX)]
inlet = cells([0])
bed = cells(range(int(3e-3 / DY), int(13e-3 / DY)))
dp = RHO * sum(p[c] for c in inlet) / len(inlet)
eps = sum(a[c] for c in bed) / len(bed)
ergun = (150 * (1 - eps) ** 2 * MU * u / (eps ** 3 * D ** 2)
         + 1.75 * (1 - eps) * RHO * u ** 2 / (eps ** 3 * D)) * L
if args.json:
    print(json.dumps({"dp": dp, "eps": eps, "ergun": ergun, "cost_wall": args.json[0],
                      "cost_cpu": args.json[1]}))
else:
    print("%-16s %6.2f %9.4f %12.2f %12.2f %+8.2f %%" % (law, u, eps, dp, ergun,
                                                        100 * (dp - ergun) / ergun))
