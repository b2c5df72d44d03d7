#!/usr/bin/env python3
"""Work counts (not times) of the feature variants: runs run_features.py's LIGGGHTS variants under
valgrind's callgrind, collecting only inside LIGGGHTS' time loop (LAMMPS_NS::Verlet::run), and
reports the instructions executed there (Ir) and how often the pcdd functions that do a part's
work were called. Counts are exact and do not depend on the machine's load, so they answer "does
this part do no work when the scene does not need it" where the CPU-time noise is above 1 %.
The gas-alone variants (--gas) are counted whole-program at two run lengths; the difference
is the work of the extra gas steps. Only calls that are not inlined are counted (a function with 0 calls in a variant that needs it
would be inlined: each function listed has a non-zero count in the variant that uses it).

usage: count_calls.py STOCK_LIGGGHTS PCDD_LIGGGHTS UNIFORM_GAS_PEER PCDDFOAM WORKDIR
                      [--steps 800] [--ratio 80] [--only KEY,...] [--gas G,G_lin,pimple] [--gas-steps 20]"""
import argparse
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import run_features as rf  # noqa: E402
rb = rf.rb

FUNCTIONS = [  # (short name, demangled-name prefix)
    ("cohesion pre_force", "pcdd::liggghts::FixCohesionHamaker::pre_force"),
    ("cohesion pre_neighbor", "pcdd::liggghts::FixCohesionHamaker::pre_neighbor"),
    ("cohesion wall_gap", "pcdd::liggghts::FixCohesionHamaker::wall_gap"),
    ("porosity evaluate", "pcdd::liggghts::FixPorosityKernel::evaluate"),
    ("kernel compute", "pcdd::KernelPorosityEstimator::compute"),
    ("append_wall_mirrors", "pcdd::append_wall_mirrors"),
    ("feed post_integrate", "pcdd::liggghts::FixRiserFeed::post_integrate"),
    ("coupling maybe_print_progress", "pcdd::liggghts::FixCouplingPcdd::maybe_print_progress"),
    ("coupling info", "pcdd::liggghts::FixCouplingPcdd::info"),
    ("MPI_Wtime", "MPI_Wtime"),
]
DEFAULT = "stock,plugin,coh0,coh,kern_nowall,kern,feed,thermo0,thermo80,D,D_dump,E_off,E_def,E_prog,E_cell"


def parse_callgrind(path):
    """Total Ir and calls per callee name of a callgrind output (with name compression)."""
    names, calls, total = {}, {}, None
    cfn = None
    for line in open(path, errors="replace"):
        m = re.match(r"c?fn=\((\d+)\)(?: (.*))?", line)
        if m:
            if m.group(2):
                names[m.group(1)] = m.group(2).strip()
            if line.startswith("cfn="):
                cfn = names.get(m.group(1))
            continue
        m = re.match(r"calls=(\d+)", line)
        if m and cfn is not None:
            calls[cfn] = calls.get(cfn, 0) + int(m.group(1))
            continue
        m = re.match(r"(?:totals|summary): (\d+)", line)
        if m:
            total = int(m.group(1))
    return total, calls


def main():
    p = argparse.ArgumentParser()
    rf.arguments(p)
    p.add_argument("--steps", type=int, default=800)
    p.add_argument("--only", default=DEFAULT)
    p.add_argument("--gas", default="G,G_lin,pimple", help="gas-alone variants counted ('' = none)")
    p.add_argument("--gas-steps", type=int, default=20)
    a = p.parse_args()
    exe, work, data = rf.prepare(a)
    rf.WRAP = ["valgrind", "--tool=callgrind", "--toggle-collect=LAMMPS_NS::Verlet::run(int)",
               "--callgrind-out-file=callgrind.out", "--compress-strings=yes"]
    run_args = argparse.Namespace(time=a.steps * rb.DT_DEM)
    rows = {}
    for k in [k for k in a.only.split(",") if k]:
        rf.run_variant(k, run_args, exe, work, data, 0)
        total, calls = parse_callgrind(os.path.join(work, f"{k}_0", "callgrind.out"))
        counts = {}
        for short, prefix in FUNCTIONS:
            counts[short] = sum(n for name, n in calls.items() if name.startswith(prefix))
        rows[k] = (total, counts)
        print(k, total, counts, flush=True)
    keys = list(rows)
    used = [s for s, _ in FUNCTIONS if any(rows[k][1][s] for k in keys)]
    out = [f"{a.steps} DEM steps (--ratio {rb.RATIO}) under callgrind, counted inside LAMMPS_NS::Verlet::run only", "",
           "| variant | Ir in the time loop | Ir / plugin's | " + " | ".join(used) + " |",
           "|---|---|---|" + "---|" * len(used)]
    base = rows["plugin"][0] if "plugin" in rows else None
    for k in keys:
        total, counts = rows[k]
        rel = f"{total / base:.5f}" if base else ""
        out.append(f"| {k} | {total} | {rel} | " + " | ".join(str(counts[s]) for s in used) + " |")
    gas = [k for k in a.gas.split(",") if k]
    if gas:
        rf.WRAP_GAS = ["valgrind", "--tool=callgrind", "--callgrind-out-file=callgrind.out"]
        ir = {}
        for n in (1, 2):
            for k in gas:
                rf.run_variant(k, argparse.Namespace(time=n * a.gas_steps * rb.RATIO * rb.DT_DEM), exe, work, data, n)
                ir[k, n] = parse_callgrind(os.path.join(work, f"{k}_{n}_case", "callgrind.out"))[0]
                print(k, n, ir[k, n], flush=True)
        out += ["", f"Gas alone under callgrind, whole program, {a.gas_steps} and {2 * a.gas_steps} gas steps: "
                f"the difference is the Ir of {a.gas_steps} gas steps (start-up and the final write cancel)", "",
                "| program | Ir per gas step | / pimpleFoam's |", "|---|---|---|"]
        per = {k: (ir[k, 2] - ir[k, 1]) / a.gas_steps for k in gas}
        for k in gas:
            rel = f"{per[k] / per['pimple']:.4f}" if "pimple" in per else ""
            out.append(f"| {k}: {rf.VARIANTS[k][0]} | {per[k]:.4g} | {rel} |")
    text = "\n".join(out)
    print(text)
    open(os.path.join(work, "calls.md"), "w").write(text + "\n")


if __name__ == "__main__":
    main()
