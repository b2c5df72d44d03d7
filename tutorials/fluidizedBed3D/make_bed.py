#!/usr/bin/env python3
"""Writes the initial bed for in.bed: N non-overlapping spheres (d, rho_p) at random (random
sequential addition, fixed seed) in the 3D column [0, W] x [0, H] x [0, W] (y vertical),
centres in [r, W - r] x [y0 + r, y0 + h_fill - r] x [r, W - r]; the data box is the column.
usage: make_bed.py OUT N D RHO W H Y0 H_FILL SEED"""
import os
import sys

sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"),
                os.path.join(os.environ.get("PCDD_REPO", "."), "python")]  # in the tree, or a copy's
from pcdd.fluidbed import make_bed_main  # noqa: E402

if __name__ == "__main__":
    make_bed_main(__doc__, dim=3, attempts_per_sphere=5000, writer="tutorials/fluidizedBed3D/make_bed.py")
