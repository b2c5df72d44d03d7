#!/usr/bin/env python3
"""Compares the runs without (log.nocohesion) and with (log.cohesive) Hamaker cohesion: mean
contacts per particle, isolated particles and kinetic energy over time; plots them to
post/agglomeration.png."""
import os
import sys

sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"),
                os.path.join(os.environ.get("PCDD_REPO", "."), "python")]  # in the tree, or a copy's
from pcdd.liggghts import thermo_rows  # noqa: E402


def thermo(path):
    """The thermo rows of the runs with the contact statistics (the settling run has none)."""
    return [r for r in thermo_rows(path) if "meancont" in r]


runs = {"no cohesion (A = 0)": thermo("log.nocohesion"), "cohesion (A = 1e-20 J)": thermo("log.cohesive")}
dt = 4e-7
print(f"{'time [ms]':>10} | " + " | ".join(f"{k:^40}" for k in runs))
print(f"{'':>10} | " + " | ".join(f"{'contacts/particle':>17} {'isolated':>8} {'KE [J]':>12}" for _ in runs))
for rows in zip(*runs.values()):
    t = rows[0]["Step"] * dt * 1e3
    print(f"{t:10.2f} | " + " | ".join(
        f"{r['meancont']:17.3f} {int(r['nisolate']):8d} {r['KinEng']:12.4e}" for r in rows))
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    for name, rows in runs.items():
        t = [r["Step"] * dt * 1e3 for r in rows]
        ax[0].plot(t, [r["meancont"] for r in rows], label=name)
        ax[1].plot(t, [r["KinEng"] for r in rows], label=name)
    ax[0].set_xlabel("time [ms]"); ax[0].set_ylabel("contacts per particle")
    ax[1].set_xlabel("time [ms]"); ax[1].set_ylabel("kinetic energy [J]")
    ax[0].legend()
    fig.tight_layout()
    fig.savefig(os.path.join("post", "agglomeration.png"), dpi=120)
    print("wrote post/agglomeration.png")
except ImportError:
    print("matplotlib not available: no plot")
