#!/usr/bin/env python3
"""pressureDrop.py TIME U_IN LAW [--json WALL CPU]: prints one table row: the bed's pressure
drop from the latest pcddFoam run (mean p over the first cell row; outlet p = 0), the bed's
mean porosity (cells wholly inside the bed), and Ergun's equation at that porosity; with
--json the same as one JSON object (dp, eps, ergun, and WALL, CPU as cost_wall, cost_cpu)."""
import json
import re
import sys

t, u, law = sys.argv[1], float(sys.argv[2]), sys.argv[3]
RHO, MU, D, L = 1.28, 1.7e-5, 200e-6, 10e-3
NX, NY, NZ, DY = 2, 16, 2, 1e-3


def internal(path):
    s = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", s)
    return [float(v) for v in s[m.end():].split(")")[0].split()[:int(m.group(1))]]


p, a = internal("%s/p" % t), internal("%s/alpha" % t)
cells = lambda rows: [i + NX * (j + NY * k) for k in range(NZ) for j in rows for i in range(NX)]
inlet = cells([0])
bed = cells(range(int(3e-3 / DY), int(13e-3 / DY)))
dp = RHO * sum(p[c] for c in inlet) / len(inlet)
eps = sum(a[c] for c in bed) / len(bed)
ergun = (150 * (1 - eps) ** 2 * MU * u / (eps ** 3 * D ** 2)
         + 1.75 * (1 - eps) * RHO * u ** 2 / (eps ** 3 * D)) * L
if sys.argv[4:5] == ["--json"]:
    print(json.dumps({"dp": dp, "eps": eps, "ergun": ergun, "cost_wall": float(sys.argv[5]),
                      "cost_cpu": float(sys.argv[6])}))
else:
    print("%-16s %6.2f %9.4f %12.2f %12.2f %+8.2f %%" % (law, u, eps, dp, ergun,
                                                        100 * (dp - ergun) / ergun))
