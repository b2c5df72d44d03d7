#!/usr/bin/python3
"""ctest drag_comparison.settling_every_law: the settling sphere (tutorials/settlingSphere,
0.06 s = 6.8 Stokes relaxation times) with every drag law of pcdd::core, each against its own
answers from pcdd_settling_reference (the same law of pcdd::core, integrated by RK4, not by the
coupled run's analytic step): the terminal velocity within 1 % of the law's own root
beta(eps, u) u = buoyant weight, and the velocity history within 2 %. Ergun keeps only its
inertial term as eps -> 1 (its viscous term ~ (1 - eps)): its root is the closed form
u = sqrt((rho_p - rho_g) d g / (1.75 rho_g)) = 0.469 m/s (checked to 0.1 %), which 0.06 s do not
approach (the case says so and checks the history only).
usage: check_settling_laws.py REPO WORKDIR   (PCDD_FOAM_BIN, PCDD_LIGGGHTS_BIN,
PCDD_SETTLING_REFERENCE in the environment)"""
import json
import os
import shutil
import subprocess
import sys

REPO, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
LAWS = ["SchillerNaumann", "PCDD", "WenYu", "Ergun", "Gidaspow", "DiFelice", "KochHill", "Beetstra"]
failures = []
for law in LAWS:
    case = os.path.join(WORK, law)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(REPO, "tutorials", "settlingSphere"), case,
                    ignore=shutil.ignore_patterns("study"))
    env = dict(os.environ, PCDD_REPO=REPO, PCDD_SETTLING_DRAG=law)
    r = subprocess.run(["./Allrun", "--short"], cwd=case, env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=300)
    try:
        c = json.load(open(os.path.join(case, "check.json")))
    except (OSError, ValueError):
        print(r.stdout[-2000:])
        failures.append(f"{law}: the run wrote no check.json (exit {r.returncode})")
        continue
    print(f"{law:16s} terminal {c['v_terminal']:.6g} m/s, own root {c['u_t_root']:.6g} m/s, "
          f"{'error %.2e' % c['terminal_error'] if c['terminal_reached'] else 'not reached'}; "
          f"history {c['history_error']:.2e}; exit {r.returncode}")
    if r.returncode != 0:
        failures.append(f"{law}: the case's checks failed: {c['failures']}")
    if law == "Ergun":
        closed = ((930.0 - 1.28) * 54e-6 * 9.81 / (1.75 * 1.28)) ** 0.5
        print(f"{'':16s} Ergun's root against the closed form of its inertial term {closed:.6g} m/s: "
              f"{abs(c['u_t_root'] - closed) / closed:.1e}")
        if abs(c["u_t_root"] - closed) > 1e-3 * closed or c["terminal_reached"]:
            failures.append("Ergun: its root is not the inertial term's closed form, or was reached")
    if law != "Ergun" and not c["terminal_reached"]:
        failures.append(f"{law}: its terminal velocity was not approached in 0.06 s")
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
