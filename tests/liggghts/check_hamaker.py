#!/usr/bin/env python3
"""Hamaker cohesion in LIGGGHTS (fix cohesion/hamaker) against closed-form mechanics.

  energy-pp / energy-wall: a sphere pair (or a sphere and the plane x = 0) released from rest at
    gap s0 with no damping; at several gaps the approach speed must equal the value from energy
    conservation with the analytic Hamaker energy, within 1 %:
      pair  E(s) = -A R/12 (1/s - 1/s_max),  KE = 1/2 (m/2) v_rel^2
      wall  E(s) = -A R/6  (1/s - 1/s_max),  KE = 1/2 m v^2
  energy-pp-from-outside-skin: the pair starts 9.1 um apart, beyond the neighbour skin (3 um),
    approaching at v0 = 0.1 mm/s, s_max = 2 um: the speed must follow
    1/2 (m/2) v^2 = 1/2 (m/2) v0^2 - E(s) within 1 %. With LIGGGHTS' own rebuild trigger
    (skin/2 per particle) the pair would be listed only at a gap of ~0.1 um; the fix's tighter
    trigger ((skin - s_max)/2) must catch it before s_max.
  energy-meshwall / equilibrium-meshwall: the same as the -wall modes with the plane x = 0 given
    as a mesh (fix mesh/surface, two triangles whose shared edge runs under the sphere, so a
    force counted once per triangle would double) and the stock mesh wall contact.
  moving-meshwall: the mesh moved by fix move/mesh must be refused with an ERROR naming it
    (candidates are found at neighbour builds; a moving mesh is not supported).
  equilibrium-pp / equilibrium-wall: with a damped linear spring contact (k = 10 N/m) the spheres
    settle in contact with overlap delta such that k delta = F_vdW(H0), within 1 %:
      pair  F(H0) = A R/(12 H0^2),   wall  F(H0) = A R/(6 H0^2)
The analytic values are written here from doc/design.md §1.5, independently of pcdd::core."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import liggghts_run as lr
from pcdd.cli import positional  # noqa: E402 (python/ is on the path through liggghts_run)

R, RHO, K, H0 = 27e-6, 930.0, 10.0, 0.4e-9
MASS = RHO * 4.0 / 3.0 * math.pi * R ** 3
A, S_MAX = 1e-19, 2e-6


def main():
    mode, exe, inputs, workdir = positional(__doc__, "MODE", "EXE", "INPUTS", "WORKDIR")
    wall = mode.endswith("wall")
    mesh = mode.endswith("meshwall")
    script = os.path.join(inputs, "in.sphere_mesh_wall" if mesh else
                          "in.sphere_wall" if wall else "in.two_spheres")
    common = {"A": A, "smax": S_MAX, "skin": 4e-6}
    if mesh:
        common["meshfile"] = os.path.abspath(os.path.join(inputs, "plane_x0.stl"))
    if mode == "moving-meshwall":
        code, out = lr.run(exe, script, workdir, dict(common, s0=1e-6, damp=0.0, dt=1e-7, nsteps=10,
                           every=1, move="fix mv all move/mesh mesh plane linear 0.0 0.0 1e-3"),
                           check=False)
        want = "keyword 'wall mesh plane': moving meshes (fix move/mesh) are not supported"
        if code == 0 or want not in out:
            lr.fail(f"expected a non-zero exit with ERROR '{want}', got exit {code}")
        print("PASS: moving mesh refused")
        return
    if mode.startswith("energy"):
        outside = mode == "energy-pp-from-outside-skin"
        s0, v0 = (9.1e-6, 1e-4) if outside else (1.5e-6, 0.0)
        if outside:
            common["skin"] = 3e-6
        # dt = 2e-7 s is beyond fix cohesion/hamaker's stop limit t_vdW/(pi/2) at A = 1e-19 J
        # (1.5e-7 s): the snap-in at H0 is not resolved, but the speeds checked here are at gaps
        # of 20 nm and more, where the force is soft. So the check only warns.
        lr.run(exe, script, workdir, dict(common, s0=s0, v0=v0, damp=0.0, dt=2e-7, vdwcheck="warn",
                                          nsteps=(900000 if outside else 400000), every=10))
        header, rows = lr.thermo_table(os.path.join(workdir, "log.liggghts"))
        gap_col, v_col = header.index("gap"), header.index("vrel")
        c = A * R / (6.0 if wall else 12.0)
        energy = lambda s: -c * (1.0 / s - 1.0 / S_MAX) if s < S_MAX else 0.0
        # relative kinetic energy: wall 1/2 m v^2, pair 1/2 (m/2) v_rel^2
        speed = lambda s: math.sqrt(v0 ** 2 + (2.0 if wall else 4.0) * (energy(s0) - energy(s)) / MASS)
        worst = 0.0
        for target in ([3e-6] if outside else []) + [1.2e-6, 1.0e-6, 5e-7, 2e-7, 1e-7, 5e-8, 2e-8]:
            k = next((i for i, r in enumerate(rows) if r[gap_col] < target), None)
            if k is None or k == 0:
                lr.fail(f"gap never fell below {target:g} m")
            (g0, va), (g1, vb) = (rows[k - 1][gap_col], rows[k - 1][v_col]), (rows[k][gap_col], rows[k][v_col])
            v = va + (vb - va) * (target - g0) / (g1 - g0)
            err = abs(v - speed(target)) / speed(target)
            worst = max(worst, err)
            print(f"gap {target:9.3e} m: approach speed {v:.6e} m/s, energy conservation {speed(target):.6e}, rel. error {err:.2e}")
            if err > 0.01:
                lr.fail(f"approach speed at gap {target:g} differs by {err:.3%} (> 1 %)")
        print(f"PASS: worst relative error {worst:.2e}")
    else:
        s0 = 2e-8
        lr.run(exe, script, workdir, dict(common, s0=s0, damp=3e-5, dt=1e-8, nsteps=60000, every=100))
        header, rows = lr.thermo_table(os.path.join(workdir, "log.liggghts"))
        gap_col, v_col = header.index("gap"), header.index("vrel")
        delta = -rows[-1][gap_col]
        force = A * R / ((6.0 if wall else 12.0) * H0 ** 2)
        err = abs(K * delta - force) / force
        print(f"overlap {delta:.6e} m: k*delta = {K * delta:.6e} N, F_vdW(H0) = {force:.6e} N, "
              f"rel. error {err:.2e}, final relative speed {rows[-1][v_col]:.2e} m/s")
        if delta <= 0.0:
            lr.fail("the spheres are not in contact at the end")
        if err > 0.01:
            lr.fail(f"k*delta differs from F_vdW(H0) by {err:.3%} (> 1 %)")
        print("PASS")


if __name__ == "__main__":
    main()
