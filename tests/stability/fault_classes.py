#!/usr/bin/env python3
"""The bad-input and fault ctests of issue 13, by class, for the census in doc/stability.md.

Every test named here feeds one bad input or fault and passes only if the program stops
cleanly as expected: a non-zero exit with an error naming the input (keyword, entry, file,
field, particle, peer), before anything is written where the test says so; or, for a peer's
fault, the other side's error naming it within a time-out. A crash with a signal, a hang (the
test's time-out), a run that goes on with nonsense, or a message naming the wrong thing fails
the test. So the census counts a passed test as "stops cleanly" and a failed one as "not as
expected"; it cannot tell those four apart (see the test's log).

usage: fault_classes.py --regex    prints the ctest -R regex of every class
Used by render_table.py --faults JUNIT.xml."""
import argparse
import re

# (class, the inputs it covers, ctest name patterns: plain regexes without groups, so that
# their alternation is a regex ctest -R understands too)
CLASSES = [
    ("LIGGGHTS keywords of fix cohesion/hamaker and fix porosity/kernel",
     "integers beyond int, non-finite or out-of-range reals, misspelt or missing keywords, walls "
     "given twice or outside the box",
     [r"^liggghts\.bad_input\."]),
    ("LIGGGHTS keywords of fix coupling/pcdd and fix riser/feed; uniform_gas_peer's options",
     "the same classes; endpoints, time-outs, transports",
     [r"^liggghts_coupling\.bad_input\.", r"^liggghts_coupling\.peer-bad-input$"]),
    ("DEM-only run checks",
     "DEM step against t_vdW and the contact time, h and lambda far out of range, particles lost "
     "by LIGGGHTS, non-finite positions (a NaN after a blow-up or from a damaged file)",
     [r"^liggghts\.run_checks\."]),
    ("pcddFoam dictionaries and particle files",
     "unknown or misspelt entries in pcddProperties, a drag law's Coeffs and particleSource, values out of "
     "range, missing or malformed particle files",
     [r"^openfoam\.bad_"]),
    ("a peer's hello and frames",
     "extreme or non-finite numbers in a hello (a DEM step of 1e-300 or NaN, a step ratio beyond "
     "int), frame headers claiming huge payloads",
     [r"^coupling\.HostileHello\.", r"^coupling\.FrameLimits\."]),
    ("stray connections to the listening port",
     "random bytes, an HTTP request, connect-and-close, silent connections, a full backlog",
     [r"^coupling\.StrayConnections\."]),
    ("the run's secret",
     "a wrong token (given or in the environment), a hello without a token, a malformed token, a "
     "token directory open to others, stale token files",
     [r"^coupling\.RunToken\.", r"^liggghts_coupling\.run-token$"]),
    ("the two sides disagree or one fails",
     "a peer killed, stopped or erroring; step ratios, drag laws, coupling schemes or run lengths "
     "that do not match",
     [r"^liggghts_coupling\.peer-killed", r"^liggghts_coupling\.peer-stopped$",
      r"^liggghts_coupling\.dem-killed$", r"^liggghts_coupling\.mismatch-",
      r"^liggghts_coupling\.run-length-mismatch$", r"^liggghts_coupling\.in_process\.mismatch-",
      r"^openfoam_coupling\.dem-killed$", r"^openfoam_coupling\.mismatch-",
      r"^openfoam_coupling\.run-length-mismatch$", r"^openfoam_coupling\.inprocess-.*mismatch$"]),
    ("damaged or mismatched restarts",
     "a flipped byte or a cut in the restart data of fix porosity/kernel, fix coupling/pcdd "
     "(record, size field, a particle's stored force) and fix riser/feed (record, size field), "
     "a resume without alpha, the two sides resumed from different times",
     [r"^restart\.damaged_record$", r"^restart\.missing_alpha$", r"^restart\.start_time_",
      r"^liggghts_coupling\.restart_socket_damped$",
      r"^liggghts_coupling\.riser_feed_rule\.restart-(rate|inventory)$"]),
]


def regex():
    return "|".join(p for c in CLASSES for p in c[2])


def classify(name):
    for i, c in enumerate(CLASSES):
        if any(re.search(p, name) for p in c[2]):
            return i
    return None


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--regex", action="store_true", required=True,
                    help="print the ctest -R regular expression of every fault and bad-input test")
    ap.parse_args()
    print(regex())
