#!/usr/bin/env python3
"""The bottom-zone velocity figure of the riser report on hand-made inputs whose means are
worked here: pcdd-riser-stats picks the particles below 10 mm from the LAST frame of its dumps
(bottom_velocity.dat), plot_riser_stats.py --gas reads the gas velocity U and the cell centres C
of an OpenFOAM time directory (ascii: nonuniform list, uniform value, compact N{...} list), draws
bottom_velocity.png and writes the means (bottom_velocity_means.dat and one printed line).
Bad inputs (no U, a binary field, a wrong cell count) must stop with a message naming them.

usage: check_bottom_velocity.py PCDD_RISER_STATS PLOT_RISER_STATS_PY WORKDIR
(run with the distribution's python3, which has matplotlib)"""
import os
import re
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402

STATS, PLOT, WORK = positional(__doc__, "PCDD_RISER_STATS", "PLOT_RISER_STATS_PY", "WORKDIR")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
R, DT = 27e-6, 2.5e-7
fails = []


def expect(what, got, want, tol=1e-12):
    if abs(got - want) > tol * max(1.0, abs(want)):
        fails.append(f"{what}: got {got!r}, expected {want!r}")


def frame(step, parts):
    s = (f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(parts)}\nITEM: BOX BOUNDS ff ff ff\n"
         f"0 0.0025\n0 0.04\n{-R} {R}\nITEM: ATOMS id x y z radius vx vy f_eps\n")
    for i, (x, y, vx, vy) in enumerate(parts):
        s += f"{i + 1} {x!r} {y!r} 0 {R} {vx!r} {vy!r} 0.9\n"
    return s


# Frame at step 0 in one file, the last frame (step 4000: t = 1 ms) in a second file: only the
# last one counts. Below 10 mm (strictly): the first three of the last frame.
first = [(0.5e-3, 1e-3, 7.0, 7.0), (1.0e-3, 2e-3, -7.0, 3.0)]
last = [(0.5e-3, 1e-3, 0.1, 1.0), (1.0e-3, 5e-3, -0.3, 2.0), (2.0e-3, 9.99e-3, 0.2, -0.5),
        (1.5e-3, 10e-3, 5.0, 5.0), (1.2e-3, 30e-3, 9.0, 9.0)]
below = [p for p in last if p[1] < 10e-3]
want_vx = sum(p[2] for p in below) / len(below)
want_vy = sum(p[3] for p in below) / len(below)
dumps = [os.path.join(WORK, "riser_0.dump"), os.path.join(WORK, "riser_4000.dump")]
open(dumps[0], "w").write(frame(0, first))
open(dumps[1], "w").write(frame(4000, last))
out = os.path.join(WORK, "report")
os.makedirs(out)
subprocess.run([STATS, "--dt", repr(DT), "--out", out] + dumps, check=True)

rows = [[float(v) for v in l.split()] for l in open(os.path.join(out, "bottom_velocity.dat"))
        if not l.startswith("#")]
if sorted(map(tuple, rows)) != sorted(below):
    fails.append(f"bottom_velocity.dat holds {rows}, expected {below}")

# A gas time directory: 2 x 4 cells of 1.25 mm x 5 mm (centres at 2.5, 7.5, 12.5, 17.5 mm);
# the four cells of the lowest two rows lie in the bottom zone.
HEADER = ("FoamFile\n{{\n    version     2.0;\n    format      {fmt};\n    class       volVectorField;\n"
          "    object      {obj};\n}}\n\ndimensions      [0 1 -1 0 0 0 0];\n\n")
centres = [(0.625e-3 + 1.25e-3 * i, 2.5e-3 + 5e-3 * j, 0.0) for j in range(4) for i in range(2)]
gas = [(0.01 * k, 1.5 + 0.1 * k, 0.0) for k in range(8)]
gas_below = [u for c, u in zip(centres, gas) if c[1] < 10e-3]


def vec(v):
    return "(" + " ".join(repr(x) for x in v) + ")"


def field(obj, internal, fmt="ascii"):
    return (HEADER.format(fmt=fmt, obj=obj) + f"internalField   {internal};\n\nboundaryField\n{{\n"
            "    inlet\n    {\n        type            fixedValue;\n        value           "
            "nonuniform List<vector> 2((9 9 9) (9 9 9));\n    }\n}\n")


def nonuniform(vs):
    return "nonuniform List<vector> \n" + str(len(vs)) + "\n(\n" + "\n".join(map(vec, vs)) + "\n)\n"


def time_dir(name, u_internal, c_internal=None, fmt="ascii"):
    d = os.path.join(WORK, name)
    os.makedirs(d)
    open(os.path.join(d, "C"), "w").write(field("C", c_internal or nonuniform(centres)))
    if u_internal is not None:
        open(os.path.join(d, "U"), "w").write(field("U", u_internal, fmt))
    return d


def plot(gas_dir):
    for f in ("bottom_velocity.png", "bottom_velocity_means.dat"):
        if os.path.exists(os.path.join(out, f)):
            os.remove(os.path.join(out, f))
    return subprocess.run([sys.executable, PLOT, out, "hand-made riser", "--gas", gas_dir], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)


def check_run(name, gas_dir, want_ux, want_uy):
    r = plot(gas_dir)
    print(r.stdout.strip())
    if r.returncode != 0:
        fails.append(f"{name}: plot_riser_stats.py exited with {r.returncode}")
        return
    png = os.path.join(out, "bottom_velocity.png")
    if not os.path.exists(png) or open(png, "rb").read(8) != b"\x89PNG\r\n\x1a\n" or os.path.getsize(png) < 10000:
        fails.append(f"{name}: no bottom_velocity.png (or not a PNG of a figure)")
    means = dict(l.split() for l in open(os.path.join(out, "bottom_velocity_means.dat"))
                 if not l.startswith("#"))
    expect(f"{name}: time", float(means["t"]), 4000 * DT)
    expect(f"{name}: zone height", float(means["height"]), 10e-3)
    expect(f"{name}: particle count", float(means["particles"]), len(below))
    expect(f"{name}: mean particle vx", float(means["particle_vx"]), want_vx)
    expect(f"{name}: mean particle vy", float(means["particle_vy"]), want_vy)
    expect(f"{name}: gas cells", float(means["gas_cells"]), 4)
    expect(f"{name}: mean gas Ux", float(means["gas_ux"]), want_ux)
    expect(f"{name}: mean gas Uy", float(means["gas_uy"]), want_uy)
    # the printed line: the same numbers to its 6 significant digits
    m = re.search(r"(\d+) particles, mean particle velocity \((\S+), (\S+)\) m/s; (\d+) gas cells, "
                  r"mean gas velocity \((\S+), (\S+)\) m/s", r.stdout)
    if not m:
        fails.append(f"{name}: no means line printed")
        return
    for what, got, want in (("particles", m[1], len(below)), ("vx", m[2], want_vx), ("vy", m[3], want_vy),
                            ("cells", m[4], 4), ("Ux", m[5], want_ux), ("Uy", m[6], want_uy)):
        expect(f"{name}: printed {what}", float(got), want, tol=1e-5)


def mean(vs, k):
    return sum(v[k] for v in vs) / len(vs)


check_run("nonuniform U", time_dir("t_nonuniform", nonuniform(gas)), mean(gas_below, 0), mean(gas_below, 1))
check_run("uniform U", time_dir("t_uniform", "uniform (0.25 1.7 0)"), 0.25, 1.7)
check_run("compact U", time_dir("t_compact", "nonuniform List<vector> 8{(-0.5 1.25 0)}"), -0.5, 1.25)

# Bad inputs: a non-zero exit and a message naming the file.
for name, d, expected in (
        ("no U", time_dir("t_no_u", None), "cannot read the gas field"),
        ("binary U", time_dir("t_binary", nonuniform(gas), fmt="binary"), "is in 'binary' format"),
        ("cell count", time_dir("t_count", nonuniform(gas[:6])), "U has 6 cells, C has 8"),
        ("short list", time_dir("t_short", nonuniform(gas).replace("\n8\n", "\n9\n")),
         "announces 9 vectors, 8 read")):
    r = plot(d)
    print(f"{name}: exit {r.returncode}: {r.stdout.strip().splitlines()[-1] if r.stdout.strip() else ''}")
    if r.returncode == 0 or expected not in r.stdout or d not in r.stdout:
        fails.append(f"{name}: expected a non-zero exit and a message with '{expected}' naming {d}")
    if os.path.exists(os.path.join(out, "bottom_velocity.png")):
        fails.append(f"{name}: a figure was written from bad input")

if fails:
    print("\n".join("FAIL: " + f for f in fails))
    sys.exit(1)
print("bottom velocity: all hand-worked values match")
