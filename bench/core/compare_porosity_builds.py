#!/usr/bin/python3
"""Times bench_porosity of two builds (e.g. the build before a change of the pair sums and
the build after) in the same invocation, alternating between them round after round, and
prints CPU time per particle per call: the median of each round's repetitions, then the
median and min–max over the rounds (bench/core/README.md, "Session 11: Highway").

    compare_porosity_builds.py OLD/bench_porosity NEW/bench_porosity [--rounds 3]
        [--filter REGEX] [--simd automatic,avx2,scalar]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

DEFAULT_FILTER = ("BM_RiserFill/mirror_bottom_top:0/liggghts_order:0"
                  "|BM_CellList/dim:./phi%:(10|50)/N:(10000|100000)/presorted:0"
                  "|BM_KernelChoice")


def run(binary, simd, bench_filter, repetitions):
    env = dict(os.environ)
    env.pop("PCDD_BENCH_SIMD", None)
    if simd != "automatic":
        env["PCDD_BENCH_SIMD"] = simd
    out = subprocess.run(
        ["nice", "-n", "19", binary, "--benchmark_filter=" + bench_filter,
         "--benchmark_repetitions=%d" % repetitions, "--benchmark_report_aggregates_only=true",
         "--benchmark_format=json"],
        env=env, check=True, capture_output=True, text=True).stdout
    times = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            name = b["run_name"] + (" [%s]" % b["label"] if b.get("label") else "")
            times[name] = b["t_per_particle"] * 1e9  # ns per particle
    return times


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--repetitions", type=int, default=3)
    ap.add_argument("--filter", default=DEFAULT_FILTER)
    ap.add_argument("--simd", default="automatic")
    a = ap.parse_args()
    results = {}  # (simd, build) -> name -> [per round]
    for r in range(a.rounds):
        for simd in a.simd.split(","):
            order = [("old", a.old), ("new", a.new)]
            if r % 2:
                order.reverse()  # neither build always runs first
            for build, binary in order:
                for name, t in run(binary, simd, a.filter, a.repetitions).items():
                    results.setdefault((simd, build), {}).setdefault(name, []).append(t)
                print("round %d %s %s done" % (r + 1, simd, build), file=sys.stderr)
    for simd in a.simd.split(","):
        old, new = results[(simd, "old")], results[(simd, "new")]
        print("\n%s: ns per particle, median over %d rounds (min–max)\n" % (simd, a.rounds))
        print("| case | before | Highway | Highway / before |")
        print("|---|---|---|---|")
        for name in old:
            if name not in new:
                continue
            o, n = old[name], new[name]
            mo, mn = statistics.median(o), statistics.median(n)
            print("| %s | %.1f (%.1f–%.1f) | %.1f (%.1f–%.1f) | %.3f |" % (
                name, mo, min(o), max(o), mn, min(n), max(n), mn / mo))


if __name__ == "__main__":
    main()
