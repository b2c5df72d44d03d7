#!/usr/bin/env python3
"""Renders doc/stability.md from the results JSON files of stability_matrix.py.

usage: render_table.py RESULTS_DIR OUTPUT.md [--faults JUNIT.xml]

Every row comes from a results file (RESULTS_DIR/GROUP.json); the text around the tables says
what the groups test and how. With --faults, the census of the bad-input and fault ctests
(fault_classes.py) from ctest's JUnit output of a run of them, and the figures for the compass
(issue 13). Exit status 1 if a group's file is missing."""
import argparse
import json
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fault_classes  # noqa: E402

GROUPS = [
    ("contact", "Contact stiffness at a fixed DEM step",
     "Head-on collision of two 54 um spheres (0.05 m/s each, restitution 0.5 from the damping "
     "formula, no gravity), coupled to uniform_gas_peer (riser gas at rest), DEM step 1e-7 s, "
     "kn from 10 to 1e7 N/m. fix coupling/pcdd's start-up check compares the step with the "
     "contact time t_c (advised t_c/20, stop limit t_c/5). Beyond the stop limit the case is run "
     "twice: with 'check error' (the expectation: a stop) and with the default 'check warn' "
     "(what a user gets; in the outcome column)."),
    ("timestep", "DEM step against the contact time",
     "The same collision at kn 10 N/m (t_c = 6.3 us) with DEM steps from t_c/50 to t_c/1.4 "
     "(velocity Verlet's bound for the undamped spring is t_c/1.57)."),
    ("size", "Particle size at the riser's gas",
     "One sphere settling from rest (rho_p 930, riser gas, hydrostatic pressure gradient), "
     "coupled to uniform_gas_peer, DEM step 1e-5 s, coupling interval 1e-3 s: tau_p from 7.6e-5 s "
     "(the interval is 13 tau_p, the DEM step 0.13 tau_p) to 0.76 s. Checked against an RK4 "
     "solution of the Schiller-Naumann particle equation written in the script, and the terminal "
     "velocity (its root) where the run lasts > 20 tau_p."),
    ("drag", "Drag laws: porosity towards packing and towards 1, zero slip",
     "beta of every law of pcdd::core at porosities 0.2 (the gas side's alphaMin clamp), 0.36 "
     "(the kernel porosity floor), 0.5, just below and at 0.8 (Gidaspow's switch), 0.994 (a lone "
     "particle's kernel porosity), 1, and slips 0 to 30 m/s (d 54 um, riser gas): finite and "
     "> 0, and eps = 0 refused (the values themselves are checked on this grid against each "
     "law's published formula by tests/core/test_drag_laws.cpp); then two coupled runs per law with uniform_gas_peer: a particle at the gas velocity (zero slip, no "
     "gravity) stays there; at cell porosity 0.36 a particle at rest relaxes towards a 0.1 m/s gas "
     "as 0.1 (1 - exp(-dt beta/m)). The outcome column gives each law's limits."),
    ("porosity", "Kernel porosity towards packing and towards 1",
     "fix porosity/kernel (3D, h 2.5 d, lambda given) feeding PCDD drag through fix coupling/pcdd "
     "and uniform_gas_peer (porosity_source kernel), gas at 0.1 m/s, particles at rest, no "
     "gravity: every particle's epsilon_i against the kernel sum computed in the script, and its "
     "velocity after one coupling interval against 0.1 (1 - exp(-dt beta/m)) with the law's "
     "beta (pcdd::core) at that epsilon_i."),
    ("hamaker", "Hamaker constant up to 1e-18 J (Bond number ~1e4)",
     "Three touching 54 um spheres (gap H0, small velocities), fix cohesion/hamaker (H0 0.4 nm, "
     "s_max 1 um), kn 10 N/m, restitution 0.5, gravity, DEM only. fix cohesion/hamaker checks "
     "the step against t_vdW = pi sqrt(m_eff/k_vdW), k_vdW = 2 A R_eff/(6 H0^3) (advised "
     "t_vdW/pi, stop limit t_vdW/(pi/2), default 'check error'). Energy: kinetic energy in the "
     "centre-of-mass frame + van der Waals energy (the fix's scalar) + the contact springs' "
     "1/2 kn delta^2 never rises (damping only takes energy)."),
    ("overlap", "Initial overlaps",
     "Two 54 um spheres at rest, overlapping by 1-50 % of d, kn 10 N/m, restitution 0.5, "
     "dt = t_c/50, no gravity, DEM only: kinetic energy never above the spring energy stored "
     "at the start, momentum 0, separation speed against the closed-form damped spring."),
    ("inlet", "Inlet velocity and the gas Courant number",
     "pcddFoam (socket source) on a 2 x 2 x 10 mm column of 0.5 mm cells, slip walls, coupling "
     "interval 5e-5 s (fixed), inlet 0.1-30 m/s (Co = U dt/dx from 0.01 to 3), one 54 um particle "
     "from pcdd-liggghts. pcddFoam's start-up check (openfoam-solver/pcddFoam/courantCheck.H) "
     "stops a coupled run whose Courant number exceeds maxCourant (default 1) before the coupling "
     "starts. Running cases start in plug flow and the particle is compared with an RK4 solution "
     "in a uniform gas at the inlet velocity; stopping ones blow the inlet into gas at rest, "
     "where OpenFOAM's cell Courant number is only half of U dt/dx."),
    ("misc", "Size ratio, gravity off, particles leaving",
     "A 20 um sphere hitting a 200 um one (1 : 10); a particle launched into gas at rest without "
     "gravity (RK4); particles leaving the DEM box through a fixed boundary (counted and reported "
     "by the first pcdd fix)."),
]


def cell(text):
    return " ".join(str(text).split()).replace("|", "\\|")


def fault_census(junit):
    """Per class of fault_classes.CLASSES: [passed names, failed names] from ctest's JUnit XML."""
    counts = [[[], []] for _ in fault_classes.CLASSES]
    for tc in ET.parse(junit).getroot().iter("testcase"):
        name = tc.get("name")
        k = fault_classes.classify(name)
        if k is None or tc.get("status") in ("disabled", "notrun"):
            continue
        failed = tc.get("status") == "fail" or tc.find("failure") is not None
        counts[k][1 if failed else 0].append(name)
    return counts


def census_lines(counts, stability_runs, stability_stops, stability_failed):
    tried = sum(len(p) + len(f) for p, f in counts)
    clean = sum(len(p) for p, _ in counts)
    bad = sum(len(f) for _, f in counts)
    lines = [
        "## Bad input and faults (census)", "",
        "The bad-input and fault ctests of issue 13, by class (`tests/stability/fault_classes.py`). "
        "Each feeds one bad input or fault and passes only if the program stops cleanly as "
        "expected: a non-zero exit with an error naming the input (keyword, entry, file, field, "
        "particle, peer), or the other side's error naming the fault within a time-out. A crash "
        "with a signal, a hang (the test's time-out), a run that goes on with nonsense or a "
        "message naming the wrong thing fails its test, so the last column counts all four "
        "(the test's log tells which). The unit is a ctest; a few gtests hold several inputs.", "",
        "| class | inputs | ctests | stop cleanly | not as expected |",
        "|---|---|---|---|---|"]
    for (title, what, _), (p, f) in zip(fault_classes.CLASSES, counts):
        lines.append(f"| {cell(title)} | {cell(what)} | {len(p) + len(f)} | {len(p)} | "
                     f"{len(f)}{': ' + cell(', '.join(f)) if f else ''} |")
    lines += ["", "## Figures for the compass", "",
              f"* cases tried: {tried + stability_runs + stability_stops + stability_failed} "
              f"({tried} bad-input and fault ctests above, "
              f"{stability_runs + stability_stops + stability_failed} cases of the stability matrix);",
              f"* stop cleanly with an error naming the input or limit: {clean + stability_stops};",
              f"* run stably (the matrix's 'runs' cases with their checks): {stability_runs};",
              f"* crash, hang or run on with nonsense (or an error naming the wrong thing): "
              f"{bad + stability_failed} — must be 0.", ""]
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", metavar="RESULTS_DIR", help="the GROUP.json files of stability_matrix.py")
    ap.add_argument("out", metavar="OUTPUT.md")
    ap.add_argument("--faults", metavar="JUNIT.xml", help="ctest's JUnit output of the fault ctests")
    a = ap.parse_intermixed_args()
    results, out, junit = a.results, a.out, a.faults
    data = {}
    missing = []
    for g, _, _ in GROUPS:
        path = os.path.join(results, g + ".json")
        if not os.path.exists(path):
            missing.append(g)
            continue
        with open(path) as f:
            data[g] = json.load(f)
    lines = [
        "# Stability matrix",
        "",
        "Generated by `tests/stability/render_table.py` from the results of "
        "`tests/stability/stability_matrix.py` (ctest `-L stability`, one test per group "
        "below); do not edit by hand. Regenerate:",
        "",
        "```sh",
        "ctest --test-dir build -L stability",
        "ctest --test-dir build -j2 -R \"$(/usr/bin/python3 tests/stability/fault_classes.py --regex)\" "
        "--output-junit faults.xml",
        "/usr/bin/python3 tests/stability/render_table.py build/tests/stability/results doc/stability.md "
        "--faults build/faults.xml",
        "```",
        "",
        "Each case expects one of two outcomes:",
        "",
        "* **runs** — the run ends normally, with energy bounded (kinetic energy never above the "
        "initial energy + the work of gravity, + what contact springs or van der Waals wells hold), "
        "momentum conserved where it must be (a collision without gravity: to round-off), drag "
        "finite, and velocities equal to closed-form or RK4 solutions written in the script;",
        "* **stops** — the run stops at its start (no time step integrated) with an error that "
        "names the limit, the value (compared with the formula in the script) and the largest "
        "safe setting.",
        "",
        "The outcome column starts with the class observed (`runs`, `stops`, or `fails`: neither "
        "as expected); `pass` says whether the outcome and all the checks (listed in the results "
        "JSON) agree with the expectation. 'With the default' is the same case run with the "
        "default setting where that default does not stop.",
        "",
    ]
    total = sum(len(d["cases"]) for d in data.values())
    passed = sum(1 for d in data.values() for c in d["cases"] if c["passed"])
    seconds = sum(d["seconds"] for d in data.values())
    lines += [f"{passed} of {total} cases as expected; {seconds:.0f} s of run time in all "
              f"(sum over the groups)." + (f" Missing groups: {', '.join(missing)}." if missing else ""), ""]
    for g, title, text in GROUPS:
        if g not in data:
            continue
        d = data[g]
        lines += [f"## {title} (`stability.{g}`, {d['seconds']:.1f} s)", "", text, "",
                  "| case | parameters | expected | outcome | message | pass |",
                  "|---|---|---|---|---|---|"]
        for c in d["cases"]:
            outcome = c["outcome"]
            if c.get("default"):
                outcome += f"; with the default 'check warn': {c['default']}"
            lines.append(f"| {cell(c['case'])} | {cell(c['parameters'])} | {cell(c['expected'])} | "
                         f"{cell(outcome)} | {cell(c['message'])} | {'yes' if c['passed'] else 'NO'} |")
        lines.append("")
    defaults = [(g, c) for g, _, _ in GROUPS if g in data for c in data[g]["cases"] if c.get("default")]
    if defaults:
        lines += ["## Findings", "",
                  "**The default of fix coupling/pcdd's start-up check is 'check warn'.** Every case "
                  "above the stop limit stops with 'check error'; with the default it runs, with a "
                  "WARNING only:", ""]
        lines += [f"* {g} / {cell(c['case'])}: {cell(c['default'])}" for g, c in defaults]
        lines += ["",
                  "Beyond the contact time's stop limit (t_c/5) a collision gains energy even inside "
                  "velocity Verlet's bound for the undamped spring (t_c/2: t_c/1.57 is the bound): "
                  "the DEM step enters the contact too late and the spring pushes the particles apart "
                  "harder than they came in. Not fixed here (liggghts-plugin/src/fix_coupling_pcdd*, "
                  "being rewritten); fix cohesion/hamaker, the other fix with this check, defaults to "
                  "'check error'.",
                  "",
                  "**Fixed with this matrix:** DEM-only runs had no contact-time check (fix "
                  "cohesion/hamaker checked the step against t_vdW only): it now also checks the "
                  "contact time, with fix coupling/pcdd's time scale and limits and its own default "
                  "'check error' (the 'DEM only' rows; liggghts-plugin/src/fix_cohesion_hamaker.cpp); "
                  "a DEM-only run without any pcdd fix has only stock LIGGGHTS' checks. pcddFoam stopped with `FOAM FATAL ERROR: drag law ..., "
                  "particle N: porosity: must lie in (0, 1], got 0` when a particle overlapped no "
                  "cell of the mesh (it had left it, or the DEM box is larger), right after warning "
                  "that such particles' drag is lost (inlet / particles leaving the gas mesh): they "
                  "now get beta = 0 (openfoam-solver/pcddFoam/updateParticles.H). A coupled run had "
                  "no Courant-number check at its fixed step: pcddFoam now stops at the start above "
                  "maxCourant (inlet group; openfoam-solver/pcddFoam/courantCheck.H).",
                  "",
                  "**Reporting:** pcddFoam's line 'solid volume of particles ..., from the porosity "
                  "field ...' gives the deposited volume before the alphaMin clamp, so the two agree "
                  "also where the clamp removed solid (inlet / alphaMin clamp); the clamp shows only "
                  "in the count of clamped cells.",
                  "",
                  "**Accuracy, not stability:** the restitution of a contact resolved by N steps "
                  "drifts upwards as N falls (the e column of the timestep group: 0.5 is set); the "
                  "restitution is checked (2 %) only where N >= 50. A 50 % initial overlap at "
                  "kn 10 N/m sends the pair apart at 9 m/s: bounded by the stored spring energy, "
                  "and nothing warns about initial overlaps.",
                  ""]
    if junit:
        cases = [c for d in data.values() for c in d["cases"]]
        runs = sum(1 for c in cases if c["passed"] and c["expected"] == "runs")
        stops = sum(1 for c in cases if c["passed"] and c["expected"] == "stops")
        lines += census_lines(fault_census(junit), runs, stops, sum(1 for c in cases if not c["passed"]))
    with open(out, "w") as f:
        f.write("\n".join(lines).rstrip("\n") + "\n")
    sys.exit(1 if missing else 0)


if __name__ == "__main__":
    main()
