#!/usr/bin/env python3
"""fix porosity/kernel checks.

  lattice2d / lattice3d  EXE INPUTS WORKDIR
      particles on a square (2D slab, normal z) or simple cubic (3D) lattice, walls at x = 0 and
      x = L with mirror particles, periodic in the other in-plane axes, lambda = 1: every epsilon_i
      (bulk and next to the walls) must equal the lattice's exact porosity
        2D: 1 - (pi d^3/6) / (a^2 t),  t = d       3D: 1 - (pi d^3/6) / a^3
      to 1e-4 relative in the solid fraction (the lattice sum of the quintic kernel at h = 2.5 d
      differs from its integral by ~1e-6 here).
  core   EXE INPUTS WORKDIR CHECKER [KERNEL]
      a riser-sized random bed (8230 particles, 2.5 mm x 40 mm slab, walls at x = 0 and 2.5 mm),
      lambda calibrated by the plugin: lambda and every epsilon_i must equal pcdd::core's
      estimator on the dumped positions (porosity_checker) to 1e-12; with KERNEL, the fix's
      keyword 'kernel KERNEL' and the estimator's kernel.
  core_group  EXE INPUTS WORKDIR CHECKER
      the same bed with the fix on a group (atoms with id <= 5000, lambda 1): the group's
      epsilon_i must equal pcdd::core's estimator on the group's positions alone to 1e-12 (the
      other atoms neither evaluated nor counted; the fix gathers the group, where for group
      all it reads LIGGGHTS' arrays in place).
  mpi    EXE INPUTS WORKDIR [KERNEL]
      the same bed under mpirun -np 2 and with one process: same lambda and epsilon_i to 1e-10
      (the ghosts reach the kernel's own support: KERNEL wendlandC4 has 3.017h)."""
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import liggghts_run as lr
from pcdd.cli import positional  # noqa: E402 (python/ is on the path through liggghts_run)
from pcdd.liggghts import read_frame  # noqa: E402 (python/ is on the path through liggghts_run)

MAKE_PARTICLES = os.path.join(HERE, "..", "..", "liggghts-plugin", "tools", "make_particles.py")
D = 54e-6
H = 2.5 * D
RISER = dict(n=8230, width=2.5e-3, height=40e-3)


def make(mode, path, *args):
    subprocess.run([sys.executable, MAKE_PARTICLES, mode, path]
                   + [str(a) for a in args], check=True)


def run_bed(exe, inputs, workdir, nprocs, poro, groupids=0):
    os.makedirs(workdir, exist_ok=True)
    data = os.path.join(workdir, "bed.data")
    if not os.path.exists(data):
        make("randomslab", data, RISER["n"], RISER["width"], RISER["height"], D, 1)
    lr.run(exe, os.path.join(inputs, "in.porosity_dump"), workdir, nprocs=nprocs,
           variables=dict(data="bed.data", bx="f", by="f", bz="f", skin=5e-6, dumpfile="eps.dump",
                          poro=poro, groupids=groupids))
    header, rows = lr.thermo_table(os.path.join(workdir, "log.liggghts"))
    return read_frame(os.path.join(workdir, "eps.dump")).by_id(), rows[0][header.index("eps[1]")]


# lambda calibrated on the bed's filling ratio, which the plugin takes from the box
# (total solid volume / (width x height x slab thickness)); BED_FILL is the same, worked here.
BED_PORO = (f"h {H!r} dim 2 normal z thickness {D!r} lambda calibrate "
            f"wall xplane 0.0 wall xplane {RISER['width']!r}")
BED_FILL = RISER["n"] * math.pi * D ** 3 / 6.0 / (RISER["width"] * RISER["height"] * D)


def main():
    # EXTRA: core and core_group: CHECKER [KERNEL]; mpi: [KERNEL].
    mode, exe, inputs, workdir, extra = positional(__doc__, "MODE", "EXE", "INPUTS", "WORKDIR", "EXTRA...")
    checker = extra[0] if extra else None
    os.makedirs(workdir, exist_ok=True)
    if mode in ("lattice2d", "lattice3d"):
        a = 1.2 * D
        if mode == "lattice2d":
            nx, ny = 20, 40
            make("lattice2d", os.path.join(workdir, "lat.data"), nx, ny, a, D)
            exact = 1.0 - (math.pi * D ** 3 / 6.0) / (a * a * D)
            poro = f"h {H!r} dim 2 normal z thickness {D!r} lambda 1.0 wall xplane 0.0 wall xplane {nx * a!r}"
            bounds = dict(bx="f", by="p", bz="f")
        else:
            n = 18
            make("lattice3d", os.path.join(workdir, "lat.data"), n, a, D)
            exact = 1.0 - (math.pi * D ** 3 / 6.0) / a ** 3
            poro = f"h {H!r} dim 3 lambda 1.0 wall xplane 0.0 wall xplane {n * a!r}"
            bounds = dict(bx="f", by="p", bz="p")
        lr.run(exe, os.path.join(inputs, "in.porosity_dump"), workdir,
               variables=dict(bounds, data="lat.data", skin=5e-6, dumpfile="eps.dump", poro=poro))
        rows = read_frame(os.path.join(workdir, "eps.dump")).by_id()
        eps = [r[4] for r in rows.values()]
        worst = max(abs((1.0 - e) - (1.0 - exact)) / (1.0 - exact) for e in eps)
        near_wall = [r[4] for r in rows.values() if r[0] < 3 * H]
        print(f"{len(eps)} particles ({len(near_wall)} within 3h of a wall): exact porosity {exact:.12f}, "
              f"epsilon in [{min(eps):.12f}, {max(eps):.12f}], worst relative error of the solid "
              f"fraction {worst:.2e}")
        if worst > 1e-4:
            lr.fail("epsilon_i differs from the lattice's exact porosity")
        print("PASS")
    elif mode == "core":
        if checker is None:
            lr.fail(f"mode {mode} needs the CHECKER (porosity_checker) argument")
        kernel = extra[1:2]
        poro = BED_PORO + "".join(f" kernel {k}" for k in kernel)
        rows, lam = run_bed(exe, inputs, workdir, 1, poro)
        proc = subprocess.run([checker, os.path.join(workdir, "eps.dump"), "--dim", "2", "--normal", "2",
                               "--h", repr(H), "--thickness", repr(D), "--fill", repr(BED_FILL),
                               "--lambda-plugin", repr(lam), "--plane", "0", "0.0", "1",
                               "--plane", "0", repr(RISER["width"]), "-1", "--tol", "1e-12"]
                              + [a for k in kernel for a in ("--kernel", k)],
                              stdout=subprocess.PIPE, text=True)
        print(proc.stdout)
        sys.exit(proc.returncode)
    elif mode == "core_group":
        if checker is None:
            lr.fail(f"mode {mode} needs the CHECKER (porosity_checker) argument")
        poro = (f"h {H!r} dim 2 normal z thickness {D!r} lambda 1.0 "
                f"wall xplane 0.0 wall xplane {RISER['width']!r}")
        rows, _ = run_bed(exe, inputs, workdir, 1, poro, groupids=5000)
        if len(rows) != 5000 or max(rows) != 5000:
            lr.fail(f"the dump holds {len(rows)} particles, not the group's 5000")
        proc = subprocess.run([checker, os.path.join(workdir, "eps.dump"), "--dim", "2", "--normal", "2",
                               "--h", repr(H), "--thickness", repr(D), "--lambda", "1.0",
                               "--plane", "0", "0.0", "1", "--plane", "0", repr(RISER["width"]), "-1",
                               "--tol", "1e-12"],
                              stdout=subprocess.PIPE, text=True)
        print(proc.stdout)
        sys.exit(proc.returncode)
    elif mode == "mpi":
        poro = BED_PORO + "".join(f" kernel {k}" for k in extra[:1])
        one, lam1 = run_bed(exe, inputs, os.path.join(workdir, "np1"), 1, poro)
        two, lam2 = run_bed(exe, inputs, os.path.join(workdir, "np2"), 2, poro)
        if sorted(one) != sorted(two) or len(one) != RISER["n"]:
            lr.fail("the two runs dumped different particle sets")
        worst = max(abs(one[i][4] - two[i][4]) / one[i][4] for i in one)
        lam_rel = abs(lam1 - lam2) / lam1
        print(f"{len(one)} particles: lambda np1 {lam1!r} np2 {lam2!r} (rel. diff {lam_rel:.2e}); "
              f"max relative difference of epsilon_i {worst:.2e}")
        if worst > 1e-10 or lam_rel > 1e-10:
            lr.fail("mpirun -np 2 differs from one process by more than 1e-10")
        print("PASS")
    else:
        lr.fail(f"unknown mode {mode}")


if __name__ == "__main__":
    main()
