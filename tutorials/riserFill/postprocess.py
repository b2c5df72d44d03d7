#!/usr/bin/env python3
"""Prints lambda (from log.liggghts) and the distribution of epsilon_i of the riser fill (the
first dump), and plots its histogram to post/porosity_histogram.png."""
import glob
import os
import re
import sys

sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"),
                os.path.join(os.environ.get("PCDD_REPO", "."), "python")]  # in the tree, or a copy's
from pcdd.liggghts import read_frame  # noqa: E402

lam = re.findall(r"lambda = ([0-9.eE+-]+) calibrated on (\d+) particles, filling ratio ([0-9.eE+-]+)",
                 open("log.liggghts").read())
if lam:
    print(f"lambda = {lam[0][0]} (calibrated on {lam[0][1]} particles, filling ratio {lam[0][2]})")
dumps = sorted(glob.glob("post/riser_*.dump"), key=lambda p: int(re.findall(r"(\d+)", p)[-1]))
eps = sorted(read_frame(dumps[0]).column("f_eps"))
n = len(eps)
mean = sum(eps) / n
print(f"{n} particles: epsilon_i mean {mean:.4f}, min {eps[0]:.4f}, 5% {eps[n // 20]:.4f}, "
      f"median {eps[n // 2]:.4f}, 95% {eps[19 * n // 20]:.4f}, max {eps[-1]:.4f}")
print(f"fraction of particles with epsilon_i < 0.85 (dense): {sum(e < 0.85 for e in eps) / n:.3f}")
edges = [0.36 + 0.04 * k for k in range(17)]
for lo, hi in zip(edges[:-1], edges[1:]):
    count = sum(lo <= e < hi for e in eps)
    print(f"  [{lo:.2f}, {hi:.2f}) {count:6d} " + "#" * int(60 * count / n))
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.hist(eps, bins=50, range=(0.36, 1.0))
    ax.axvline(0.85, color="k", ls="--", lw=1)
    ax.set_xlabel("kernel porosity $\\varepsilon_i$")
    ax.set_ylabel("particles")
    ax.set_title("riser initial fill, 8230 particles")
    fig.tight_layout()
    fig.savefig(os.path.join("post", "porosity_histogram.png"), dpi=120)
    print("wrote post/porosity_histogram.png")
except ImportError:
    print("matplotlib not available: no plot")
