#!/usr/bin/env python3
"""Per-particle van der Waals output of fix cohesion/hamaker on a fixed random bed (1000
spheres, d = 54 um, walls x = 0 and y = 0 with the same Hamaker constant), run 0:

  * the dumped total force (fx, fy, fz: no gravity, no overlaps, so only van der Waals) and
    f_vdw[1] = |F| and f_vdw[2] = number of partners within s_max equal a brute-force sum over
    all pairs written here from doc/design.md §1.5 (F = A R_i R_j / (6 s^2 (R_i + R_j)),
    wall F = A R / (6 s^2), s_eff = max(s, H0), nothing beyond s_max), to 1e-10 relative;
  * the global scalar f_vdw (total van der Waals energy) equals the brute-force sum of
    E = -A R_i R_j / (6 (R_i + R_j)) (1/s_eff - 1/s_max) (+ wall terms, linear below H0);
  * all of it the same under mpirun -np 2 (newton off, and newton on) to 1e-10 relative.

usage: check_cohesion_forces.py EXE INPUTS WORKDIR"""
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import liggghts_run as lr
from pcdd.cli import positional  # noqa: E402 (python/ is on the path through liggghts_run)
from pcdd.liggghts import read_frame  # noqa: E402 (python/ is on the path through liggghts_run)

MAKE = os.path.join(HERE, "..", "..", "liggghts-plugin", "tools", "make_particles.py")
D, A, H0, S_MAX = 54e-6, 1e-20, 0.4e-9, 5e-6


def energy_pp(ri, rj, s):
    c = A * ri * rj / (6.0 * (ri + rj))
    if s >= H0:
        return -c * (1.0 / s - 1.0 / S_MAX)
    return -c * (1.0 / H0 - 1.0 / S_MAX) + c / H0 ** 2 * (H0 - s)  # constant force below H0


def energy_pw(r, s):
    c = A * r / 6.0
    if s >= H0:
        return -c * (1.0 / s - 1.0 / S_MAX)
    return -c * (1.0 / H0 - 1.0 / S_MAX) + c / H0 ** 2 * (H0 - s)


def brute_force(rows):
    ids = sorted(rows)
    force = {i: [0.0, 0.0, 0.0] for i in ids}
    partners = {i: 0 for i in ids}
    energy = 0.0
    for a, i in enumerate(ids):
        xi, ri = rows[i][0:3], rows[i][3]
        for j in ids[a + 1:]:
            xj, rj = rows[j][0:3], rows[j][3]
            d = [xj[k] - xi[k] for k in range(3)]
            r = math.sqrt(sum(c * c for c in d))
            s = r - ri - rj
            if s >= S_MAX:
                continue
            f = A * ri * rj / (6.0 * max(s, H0) ** 2 * (ri + rj))
            energy += energy_pp(ri, rj, s)
            for k in range(3):
                force[i][k] += f * d[k] / r
                force[j][k] -= f * d[k] / r
            partners[i] += 1
            partners[j] += 1
        for axis in (0, 1):  # walls x = 0 and y = 0: attraction towards -axis
            s = xi[axis] - ri
            if s < S_MAX:
                force[i][axis] -= A * ri / (6.0 * max(s, H0) ** 2)
                energy += energy_pw(ri, s)
    return force, partners, energy


def rel(a, b, scale):
    return abs(a - b) / scale


def main():
    exe, inputs, workdir = positional(__doc__, "EXE", "INPUTS", "WORKDIR")
    os.makedirs(workdir, exist_ok=True)
    data = os.path.join(workdir, "bed.data")
    # 1000 spheres in 2.5 mm x 3 mm (2D solid area fraction 0.31): many pairs within s_max
    subprocess.run([sys.executable, MAKE, "randomslab", data, "1000", "2.5e-3", "3e-3", repr(D), "7"],
                   check=True)
    runs, energies = {}, {}
    for name, nprocs, newton in [("np1", 1, "off"), ("np2", 2, "off"), ("np2_newton_on", 2, "on")]:
        wd = os.path.join(workdir, name)
        os.makedirs(wd, exist_ok=True)
        lr.run(exe, os.path.join(inputs, "in.cohesion_forces"), wd, nprocs=nprocs,
               variables=dict(data=os.path.abspath(data), newton=newton, skin=1e-5, smax=S_MAX, A=A,
                              dumpfile="f.dump"))
        runs[name] = read_frame(os.path.join(wd, "f.dump")).by_id()
        header, trows = lr.thermo_table(os.path.join(wd, "log.liggghts"))
        energies[name] = trows[0][header.index("vdw")]
    ref = runs["np1"]
    force, partners, energy = brute_force(ref)
    e_err = abs(energies["np1"] - energy) / abs(energy)
    print(f"total van der Waals energy: plugin {energies['np1']!r} J, brute force {energy!r} J, "
          f"rel. error {e_err:.2e}")
    if e_err > 1e-10:
        lr.fail("the energy differs from the brute-force sum")
    scale = max(math.sqrt(sum(c * c for c in f)) for f in force.values())
    worst_f = max(rel(ref[i][6 + k], force[i][k], scale) for i in ref for k in range(3))
    worst_mag = max(rel(ref[i][4], math.sqrt(sum(c * c for c in force[i])), scale) for i in ref)
    wrong_count = sum(1 for i in ref if int(ref[i][5]) != partners[i])
    npairs = sum(partners.values()) // 2
    print(f"{len(ref)} particles, {npairs} cohesive pairs; vs brute force: max |dF|/max|F| = {worst_f:.2e}, "
          f"max |d|F||/max|F| = {worst_mag:.2e}, partner counts wrong: {wrong_count}")
    if npairs < 50:
        lr.fail("too few interacting pairs for a meaningful check")
    if worst_f > 1e-10 or worst_mag > 1e-10 or wrong_count:
        lr.fail("plugin forces differ from the brute-force sum")
    for name in ("np2", "np2_newton_on"):
        other = runs[name]
        if sorted(other) != sorted(ref):
            lr.fail(f"{name}: different particle set")
        worst = max(rel(other[i][c], ref[i][c], scale) for i in ref for c in (4, 6, 7, 8))
        wrong = sum(1 for i in ref if other[i][5] != ref[i][5])
        e_rel = abs(energies[name] - energies["np1"]) / abs(energies["np1"])
        print(f"{name}: max difference to one process {worst:.2e} (of max|F|), partner counts wrong: "
              f"{wrong}, energy rel. difference {e_rel:.2e}")
        if worst > 1e-10 or wrong or e_rel > 1e-10:
            lr.fail(f"{name} differs from one process")
    print("PASS")


if __name__ == "__main__":
    main()
