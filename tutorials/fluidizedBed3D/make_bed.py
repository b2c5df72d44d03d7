#!/usr/bin/env python3
"""Writes the initial bed for in.bed: N non-overlapping spheres (d, rho_p) at random (random
sequential addition, fixed seed) in the 3D column [0, W] x [0, H] x [0, W] (y vertical),
centres in [r, W - r] x [y0 + r, y0 + h_fill - r] x [r, W - r]; the data box is the column.
usage: make_bed.py OUT N D RHO W H Y0 H_FILL SEED"""
import random
import sys


def main():
    if len(sys.argv) != 10:
        sys.exit(__doc__)
    out = sys.argv[1]
    n, d, rho, w, h, y0, hf, seed = (int(sys.argv[2]), *map(float, sys.argv[3:9]), int(sys.argv[9]))
    r = d / 2
    rng = random.Random(seed)
    grid, atoms = {}, []
    near = [(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)]
    for _ in range(5000 * n):
        if len(atoms) == n:
            break
        p = (rng.uniform(r, w - r), rng.uniform(y0 + r, y0 + hf - r), rng.uniform(r, w - r))
        key = tuple(int(v / d) for v in p)
        if all(sum((u - v) ** 2 for u, v in zip(p, q)) >= d * d
               for o in near for q in grid.get(tuple(k + dk for k, dk in zip(key, o)), [])):
            grid.setdefault(key, []).append(p)
            atoms.append(p)
    if len(atoms) < n:
        sys.exit(f"make_bed.py: only {len(atoms)} of N = {n} spheres fit in H_FILL = {hf} m")
    with open(out, "w") as f:
        f.write("LIGGGHTS data file written by tutorials/fluidizedBed3D/make_bed.py\n\n")
        f.write(f"{n} atoms\n2 atom types\n\n0 {w:.17g} xlo xhi\n0 {h:.17g} ylo yhi\n")
        f.write(f"0 {w:.17g} zlo zhi\n\nAtoms\n\n")
        for k, (x, y, z) in enumerate(atoms, start=1):
            f.write(f"{k} 1 {d:.17g} {rho:.17g} {x:.17g} {y:.17g} {z:.17g}\n")


if __name__ == "__main__":
    main()
