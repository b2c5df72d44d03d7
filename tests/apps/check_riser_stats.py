#!/usr/bin/env python3
"""pcdd-riser-stats on a hand-made dump whose porosities are worked here from geometry.

Riser 2.5 mm x 40 mm, 10 x 160 cells of 0.25 mm. Frame 1: one particle (r = 27 um) in the
middle of the bottom-left cell, and four on the corners shared by cells of the row at
15.125 mm (row 60). Frame 2: no particle in the bottom row. Expected values come from the
disc areas and doc/design.md §1.4's 2D -> 3D conversion, computed independently here.
"""
import math
import os
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402

exe, out = positional(__doc__, "PCDD_RISER_STATS", "WORKDIR")
os.makedirs(out, exist_ok=True)
r = 27e-6
W, dy = 2.5e-3, 0.25e-3
def to3d(e2):
    return 1.0 - 2.0 / math.sqrt(math.pi * math.sqrt(3.0)) * (1.0 - e2) ** 1.5

row60_y = 60 * dy  # bottom edge of row 60 (15.0 mm); centre 15.125 mm
frame1 = [(0.125e-3, 0.125e-3)]  # bottom row, cell 0
# four particles centred ON the bottom edge of row 60: half of each disc is in row 60
frame1 += [(0.375e-3 + k * 0.5e-3, row60_y) for k in range(4)]
frame2 = [(1.25e-3, 20e-3)]

def frame(step, pts):
    s = f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(pts)}\nITEM: BOX BOUNDS ff ff ff\n"
    s += f"0 {W}\n0 0.04\n0 {2*r}\nITEM: ATOMS id type x y z radius\n"
    for i, (x, y) in enumerate(pts):
        s += f"{i+1} 1 {x!r} {y!r} {r} {r}\n"
    return s

dump = os.path.join(out, "dump.test")
with open(dump, "w") as f:
    f.write(frame(0, frame1) + frame(1000, frame2))
subprocess.run([exe, "--dt", "1e-6", "--out", out, dump], check=True)

def table(name):
    rows = []
    for line in open(os.path.join(out, name)):
        if not line.startswith("#"):
            rows.append([float(v) for v in line.split()])
    return rows

fails = []
def expect(what, got, want, tol=1e-9):
    if abs(got - want) > tol:
        fails.append(f"{what}: got {got!r}, expected {want!r}")

a = math.pi * r * r
bt = table("porosity_bottom_top.dat")
expect("t of frame 2", bt[1][0], 1000 * 1e-6)
expect("bottom row, frame 1", bt[0][1], to3d(1 - a / (W * dy)))
expect("bottom row, frame 2", bt[1][1], 1.0)
expect("top row, frame 1", bt[0][2], 1.0)
axial = {round(y, 6): e for y, e in table("axial_profile_reference.dat")}
expect("axial 0.125 mm (mean of both frames)", axial[0.125], 0.5 * (to3d(1 - a / (W * dy)) + 1.0))
expect("axial 15.125 mm", axial[15.125], 0.5 * (to3d(1 - 4 * 0.5 * a / (W * dy)) + 1.0))
radial = table("radial_profile.dat")
# cells 1, 3, 5, 7 of row 60 each hold half a disc in frame 1 (x = 0.375, 0.875, ... mm)
for i, (rr, e) in enumerate(radial):
    expect(f"radial r/R position {i}", rr, (i * 0.25e-3 + 0.125e-3 - 1.25e-3) / 1.25e-3)
    want_2d = 1 - 0.5 * a / (0.25e-3 * dy) if i in (1, 3, 5, 7) else 1.0
    expect(f"radial porosity cell {i}", e, 0.5 * (to3d(want_2d) + 1.0))
cl = table("clusters.dat")
expect("clusters (no cell is dense)", cl[0][1], 0.0)

# The VTK field of a riser whose corner is not the origin: ORIGIN is (--x0, --y0).
vdir = os.path.join(out, "vtk")
os.makedirs(vdir, exist_ok=True)
shifted = os.path.join(vdir, "dump.shifted")
with open(shifted, "w") as f:
    f.write(frame(0, [(1.0e-3 + 0.125e-3, 2.0e-3 + 0.125e-3)]))
subprocess.run([exe, "--dt", "1e-6", "--x0", "1e-3", "--y0", "2e-3", "--out", vdir, "--vtk", shifted],
               check=True)
origin = [l for l in open(os.path.join(vdir, "porosity_0.vtk")) if l.startswith("ORIGIN")]
if [float(v) for v in origin[0].split()[1:]] != [1e-3, 2e-3, 0.0]:
    fails.append(f"VTK with --x0 1e-3 --y0 2e-3: {origin[0].strip()!r}, expected ORIGIN 0.001 0.002 0")

# Bad command lines: exit 2 and a message naming the option (no silent cast: --nx -1 used to
# become 2^64 - 1, --nx 2.5 became 2); --help exits 0.
for args, named in [(["--nx", "-1"], "--nx"), (["--nx", "2.5"], "--nx"), (["--ny", "0"], "--ny"),
                    (["--dt", "abc"], "--dt"), (["--bogus", "1"], "--bogus"), (["--dense", "1.5"], "--dense")]:
    r = subprocess.run([exe, "--dt", "1e-6"] + args + ["--out", vdir, shifted], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    print(f"{' '.join(args)}: exit {r.returncode}: {r.stdout.strip()[:120]}")
    if r.returncode != 2 or named not in r.stdout:
        fails.append(f"{' '.join(args)}: expected exit 2 and a message naming {named}")
r = subprocess.run([exe, "--dt", "1e-6", "--out", vdir], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
if r.returncode != 2 or "dumps" not in r.stdout:
    fails.append("no dump file: expected exit 2 and a message naming the dumps")
r = subprocess.run([exe, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
if r.returncode != 0 or "--nx" not in r.stdout:
    fails.append("--help: expected exit 0 and the options")
if fails:
    print("\n".join(fails))
    sys.exit(1)
print("riser stats: all hand-worked values match")
