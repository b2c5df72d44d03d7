#!/usr/bin/env python3
"""The feed rules of fix riser/feed on in.riser_feed_rules (750 particles of d = 54 um,
rho = 930 kg/m^3 rising at 1.5 m/s, outlet 4.5 mm, feed band 0.2..1.0 mm, a check every 50
steps of 1 us). The particle mass m = rho pi d^3 / 6 and every expected value are computed
here, by hand, from the counts; the fix's own sums are only compared with them.
  rate R        fed mass by the check at t = the largest not above R t: 0 <= R t - fed < m at
                every check; the count grows (new particles, new ids); the column's mass =
                750 m - removed mass + fed mass (conservation), and particles in the system =
                750 - removed + fed.
  inventory M   the column's mass after every check in (M - m, M], with M = 903.9 m (above the
                initial 750 m: new particles are needed), and the conservation count above.
  inventory-initial   set point 'initial' (= 750 m): 750 particles in the system after every
                check, and removed = fed exactly (the re-feed count of rule refeed).
  refeed        'rule refeed' given explicitly: the flux file and the final dump are bitwise
                those of the default (no rule keyword).
  restart-rate, restart-inventory   2 x 1500 steps with write_restart/read_restart in between:
                the final dump and the flux file bitwise those of 3000 steps in one go.
  switch        a refeed state resumed with rule rate: fed = R (t - t1) within one particle's
                mass from the resume t1 on, and the flux file marks where the rule starts.
  accelerated   keyword accelerated VINF TAU: each re-fed particle's vertical velocity is that of
                a particle released at rest at the band's bottom on reaching its height.
usage: feed_rules_check.py MODE PCDD_LIGGGHTS INPUTS WORKDIR"""
import math
import os
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.cli import positional  # noqa: E402
from pcdd.checks import fail  # noqa: E402
from pcdd.liggghts import dump_frames, read_frame, thermo_rows  # noqa: E402

MODE, LMP, INPUTS, WORK = positional(__doc__, "MODE", "PCDD_LIGGGHTS", "INPUTS", "WORKDIR")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
N0, D, RHO, DT, EVERY, NHALF = 750, 54e-6, 930.0, 1e-6, 50, 1500
M_P = RHO * math.pi * D ** 3 / 6
NEW = "new_particle 1 54e-6 930"
# 4e-5 kg/s = 521.7 particles per ms: more than leave (the count must grow, so new particles
# are made). Neither R t at a check nor the set point (6.93e-8 kg = 903.9 m, above the initial
# 750 m) is a whole number of particle masses: no check sits on a round-off tie.
RATE = 4.0e-5
SETPOINT = 6.93e-8


def launch(leg, rule, tag, nhalf=NHALF, feedvel="velocity 0.0 1.5 0.0", dumpall=0):
    """One leg of in.riser_feed_rules (under a time-out): the completed process."""
    cmd = [LMP, "-in", os.path.join(INPUTS, "in.riser_feed_rules"), "-log", f"log.{tag}",
           "-var", "leg", str(leg), "-var", "nhalf", str(nhalf), "-var", "every", str(EVERY),
           "-var", "rule", rule, "-var", "fluxfile", f"flux.{tag}", "-var", "feedvel", feedvel,
           "-var", "dumpall", str(dumpall)]
    return subprocess.run(["timeout", "120"] + cmd, cwd=WORK, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, errors="replace")


def run(leg, rule, tag, nhalf=NHALF, feedvel="velocity 0.0 1.5 0.0", dumpall=0):
    r = launch(leg, rule, tag, nhalf, feedvel, dumpall)
    if r.returncode != 0:
        print(r.stdout[-3000:])
        fail(f"{tag}: pcdd-liggghts exited with {r.returncode}")
    return thermo_rows(os.path.join(WORK, f"log.{tag}"))


def last_frame(path):
    """The last frame of a dump as text (compared bitwise)."""
    return open(path).read().split("ITEM: TIMESTEP")[-1]


def flux_rows(tag):
    return [list(map(float, l.split())) for l in open(os.path.join(WORK, f"flux.{tag}"))
            if not l.startswith("#")]


def conservation(rows):
    """Counts and masses by hand from the removed and fed totals."""
    for r in rows:
        fed_count = r["feed[2]"]
        if r["Atoms"] != N0 - r["feed[1]"] + fed_count:
            fail(f"step {r['Step']:.0f}: {r['Atoms']:.0f} particles in the system, 750 - "
                 f"{r['feed[1]']:.0f} removed + {fed_count:.0f} fed = "
                 f"{N0 - r['feed[1]'] + fed_count:.0f}")
        column = N0 * M_P - r["feed[4]"] + r["feed[6]"]
        if abs(r["feed[7]"] - column) > 1e-12 * column:
            fail(f"step {r['Step']:.0f}: the column's mass {r['feed[7]']!r} kg != 750 m - removed "
                 f"+ fed = {column!r} kg")
        # Every particle has the mass m (the new ones too): the fed mass is a count of m.
        if abs(r["feed[6]"] - fed_count * M_P) > 1e-12 * max(r["feed[6]"], M_P):
            fail(f"step {r['Step']:.0f}: fed mass {r['feed[6]']!r} kg != {fed_count:.0f} m")


if MODE == "rate":
    rows = run(0, f"rule rate rate {RATE!r} {NEW}", "rate")
    conservation(rows)
    worst = 0.0
    for r in rows:
        owed = RATE * r["Step"] * DT - r["feed[6]"]
        worst = max(worst, owed / M_P)
        if not (-1e-9 * M_P <= owed < M_P):
            fail(f"step {r['Step']:.0f}: R t - fed = {owed / M_P:.6f} particle masses, expected "
                 f"in [0, 1)")
    last = rows[-1]
    print(f"rate {RATE:.6g} kg/s over {last['Step'] * DT:g} s: fed {last['feed[2]']:.0f} particles "
          f"= {last['feed[6]']:.6g} kg, R t - fed at most {worst:.4f} m over {len(rows)} checks; "
          f"{last['feed[1]']:.0f} removed, {last['feed[8]']:.0f} new, {last['Atoms']:.0f} in the "
          f"system (750 at the start)")
    if last["feed[8]"] <= 0 or last["Atoms"] <= N0:
        fail("the count did not grow: the test does not exercise new particles")
    ids = [int(r[0]) for r in read_frame(os.path.join(WORK, "flux.rate.dump"), -1).rows]
    if len(set(ids)) != len(ids) or len(ids) != last["Atoms"]:
        fail(f"final dump: {len(ids)} particles, {len(set(ids))} distinct ids")
    fr = flux_rows("rate")
    if abs(sum(f[6] for f in fr) - last["feed[6]"]) > 1e-12 * last["feed[6]"]:
        fail("the flux file's fed masses do not sum to the fed mass")
elif MODE in ("inventory", "inventory-initial"):
    target = SETPOINT if MODE == "inventory" else N0 * M_P
    setting = repr(SETPOINT) if MODE == "inventory" else "initial"
    rows = run(0, f"rule inventory inventory {setting} {NEW}", MODE)
    conservation(rows)
    checks = [r for r in rows if r["Step"] > 0]
    worst = 0.0
    for r in checks:
        short = (target - r["feed[7]"]) / M_P
        worst = max(worst, short)
        if not (-1e-9 <= short < 1.0 - 1e-9 if MODE == "inventory" else abs(short) < 1e-9):
            fail(f"step {r['Step']:.0f}: the column holds {r['feed[7]'] / M_P:.6f} m, set point "
                 f"{target / M_P:.6f} m")
        if MODE == "inventory-initial" and (r["Atoms"] != N0 or r["feed[1]"] != r["feed[2]"]):
            fail(f"step {r['Step']:.0f}: {r['Atoms']:.0f} in the system, {r['feed[1]']:.0f} removed, "
                 f"{r['feed[2]']:.0f} fed")
    last = rows[-1]
    print(f"set point {target / M_P:.1f} m: the column held within {worst:.4f} m below it at all "
          f"{len(checks)} checks; {last['feed[1]']:.0f} removed, {last['feed[2]']:.0f} fed, "
          f"{last['feed[8]']:.0f} new, {last['Atoms']:.0f} in the system")
    if last["feed[1]"] < N0:
        fail("fewer particles left than were in the riser: the test does not exercise the feed")
    if MODE == "inventory" and last["feed[8]"] < 150:
        fail("fewer than 150 new particles: the set point above the initial mass was not reached")
elif MODE == "refeed":
    default = run(0, "", "default")
    explicit = run(0, "rule refeed", "explicit")
    if open(os.path.join(WORK, "flux.default")).read() != open(os.path.join(WORK, "flux.explicit")).read():
        fail("the flux files of the default and of 'rule refeed' differ")
    if open(os.path.join(WORK, "flux.default.dump")).read() != open(os.path.join(WORK, "flux.explicit.dump")).read():
        fail("the particle dumps of the default and of 'rule refeed' differ")
    if default != explicit:
        fail("the thermo lines of the default and of 'rule refeed' differ")
    for r in default:
        if r["Atoms"] + r["feed[3]"] != N0 or r["feed[1]"] != r["feed[2]"] + r["feed[3]"]:
            fail(f"step {r['Step']:.0f}: in the system + waiting != 750 or removed != fed + waiting")
    print(f"rule refeed: {default[-1]['feed[1]']:.0f} removed, {default[-1]['feed[2]']:.0f} fed "
          f"back; flux file, dump and thermo bitwise the default's")
elif MODE.startswith("restart-"):
    rule = (f"rule rate rate {RATE!r} {NEW}" if MODE == "restart-rate"
            else "rule inventory inventory initial " + NEW)
    one = run(0, rule, "one")
    one_dump = last_frame(os.path.join(WORK, "flux.one.dump"))
    run(1, rule, "two")
    # Leg 2 continues leg 1's flux file (the fix keeps its lines up to the restart).
    two = run(2, rule, "two")
    two_dump = last_frame(os.path.join(WORK, "flux.two.dump"))
    print(f"{MODE}: one go {one[-1]['Atoms']:.0f} particles, resumed {two[-1]['Atoms']:.0f}; "
          f"fed {one[-1]['feed[6]']!r} / {two[-1]['feed[6]']!r} kg")
    if one_dump != two_dump:
        fail("the final dump of the resumed run differs from the uninterrupted run's")
    if {k: v for k, v in one[-1].items()} != {k: v for k, v in two[-1].items()}:
        fail(f"the last thermo line differs: {one[-1]} against {two[-1]}")
    if open(os.path.join(WORK, "flux.two")).read() != open(os.path.join(WORK, "flux.one")).read():
        fail("the flux file of the two legs is not the uninterrupted run's")
    if one[-1]["feed[8]"] <= 0 and MODE == "restart-rate":
        fail("no new particle: the restart does not exercise the rule's tags")
    # A damaged restart (issue 13): the fix's state is a checked record (restart_record.hpp:
    # magic, version 3, size, FNV-1a 64); a flipped byte in its payload or its size field stops
    # leg 2 with an ERROR naming the fix, never a run on other counts or another rule state.
    import struct
    blob = open(os.path.join(WORK, "feed.restart"), "rb").read()
    at = blob.find(struct.pack("<4sI", b"PCDR", 3))
    if at < 0 or blob.find(b"PCDR", at + 1) >= 0:
        fail("feed.restart: expected one checked record (fix riser/feed's, version 3)")
    for label, offset in [("payload byte", at + 24 + 8 * 2 + 3), ("size field", at + 8)]:
        damaged = bytearray(blob)
        damaged[offset] ^= 0x10
        open(os.path.join(WORK, "feed.restart"), "wb").write(bytes(damaged))
        r = launch(2, rule, "damaged")
        err = [l for l in r.stdout.splitlines() if "ERROR" in l]
        print(f"damaged restart, {label}: exit {r.returncode}: {err[:1]}")
        if r.returncode == 0 or not err or "fix riser/feed (ID feed)" not in err[0] \
                or "restart data are damaged" not in err[0]:
            fail(f"a restart with a flipped {label} must stop with an ERROR of fix riser/feed")
    open(os.path.join(WORK, "feed.restart"), "wb").write(blob)
elif MODE == "switch":
    # A refeed state resumed with rule rate (rules compared from one saved state): the rule
    # starts at the resume, t1 = 1.5 ms: fed = R (t - t1) within one particle's mass.
    run(1, "", "switch")
    rows = run(2, f"rule rate rate {RATE!r} {NEW}", "switch")
    t1 = NHALF * DT
    for r in rows:
        owed = RATE * (r["Step"] * DT - t1) - r["feed[6]"]
        if not (-1e-9 * M_P <= owed < M_P):
            fail(f"step {r['Step']:.0f}: R (t - t1) - fed = {owed / M_P:.6f} particle masses, "
                 f"expected in [0, 1)")
    text = open(os.path.join(WORK, "flux.switch")).read()
    marks = [l for l in text.splitlines() if l.startswith("# from t = ")]
    if len(marks) != 1 or "rule rate" not in marks[0]:
        fail(f"the flux file does not mark the start of rule rate once: {marks}")
    print(f"refeed resumed at {t1:g} s with rule rate: fed {rows[-1]['feed[6]']:.6g} kg by "
          f"{rows[-1]['Step'] * DT:g} s, R (t - t1) = {RATE * (rows[-1]['Step'] * DT - t1):.6g} kg; "
          f"{marks[0]}")
elif MODE == "accelerated":
    # Keyword accelerated VINF TAU: a particle placed at height y gets the vertical velocity of
    # a particle released at rest at y_lo = 0.2 mm relaxing to VINF with time constant TAU,
    # v = VINF (1 - e^(-t/TAU)) with y - y_lo = VINF (t - TAU (1 - e^(-t/TAU))), solved here
    # by Newton's method. The dump at the check step comes after that step's half kick by
    # gravity alone (no contact at a free place): vy = v(y) - g dt / 2.
    VINF, TAU, YLO, G = 1.5, 1e-3, 0.2e-3, 9.81
    rows = run(0, "", "accel", feedvel="velocity 0.0 0.0 0.0 accelerated 1.5 1e-3", dumpall=1)

    def v_of(y):
        s = y - YLO
        t = math.sqrt(2 * s * TAU / VINF)  # small-t start: s ~ VINF t^2 / (2 TAU)
        for _ in range(100):
            f = VINF * (t - TAU * (-math.expm1(-t / TAU))) - s
            t -= f / (VINF * (-math.expm1(-t / TAU)))
        return VINF * (-math.expm1(-t / TAU))

    prev, checked, worst = {}, 0, 0.0
    for frame in dump_frames(os.path.join(WORK, "flux.accel.all")):
        now = {i: tuple(v) for i, v in frame.by_id().items()}
        for i, (y, vy) in now.items():
            if i in prev and prev[i][0] > 4.0e-3 and y < 1.0e-3:  # re-fed at this check
                want = v_of(y) - G * DT / 2
                worst = max(worst, abs(vy - want) / want)
                checked += 1
        prev = now
    print(f"accelerated 1.5 m/s, 1 ms: {checked} re-fed particles, largest |vy - (v(y) - g dt/2)| "
          f"/ v = {worst:.1e}")
    if checked < 500:
        fail("fewer than 500 re-fed particles checked")
    if worst > 1e-10:
        fail("a re-fed particle's velocity is not v(y) of a particle accelerated from y_lo")
else:
    fail("unknown mode " + MODE)
print("PASS")
