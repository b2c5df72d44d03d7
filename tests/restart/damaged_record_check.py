#!/usr/bin/env python3
"""A damaged or truncated restart file of fix porosity/kernel is detected, not read as other
physics (issue 13; liggghts-plugin/src/restart_record.hpp).

  damaged_record_check.py PCDD_LIGGGHTS INPUTS WORKDIR

A random slab (tests/liggghts/inputs/in.porosity_restart_*: 800 particles, lambda calibrated,
16 steps, write_restart). Copies of the restart file, each read by the same second input
(read_restart, the same fix ID, run 0):
  intact             runs, lambda restored: the checks do not fire on a good file;
  payload byte       one byte of the fix's global record (inside lambda) flipped;
  size field         the record's payload size field changed;
  magic              the record's magic damaged;
  epsilon_i byte     the last byte of one particle's epsilon_i flipped (a change of 1e-16:
                     plausible physics, only the check can see it);
  cut                the file cut 4 bytes short (inside the last particle's record).
Every damaged copy must stop non-zero with an ERROR naming fix porosity/kernel, the fix ID and
what is wrong (or, where LIGGGHTS' own reading stops first, LIGGGHTS' ERROR): never run on."""
import os
import shutil
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
LIGGGHTS_TESTS = os.path.join(HERE, "..", "liggghts")
sys.path.insert(0, LIGGGHTS_TESTS)
import liggghts_run as lr  # noqa: E402
from pcdd.cli import positional  # noqa: E402 (python/ is on the path through liggghts_run)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from pcdd.checks import fail  # noqa: E402
from pcdd.liggghts import read_frame  # noqa: E402

MAKE_PARTICLES = os.path.join(HERE, "..", "..", "liggghts-plugin", "tools", "make_particles.py")
D = 54e-6
H = 2.5 * D
STEPS = 16


def main():
    exe, inputs, workdir = positional(__doc__, "EXE", "INPUTS", "WORKDIR")
    inputs = os.path.join(LIGGGHTS_TESTS, "inputs") if inputs == "-" else inputs
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    data = os.path.join(workdir, "bed.data")
    subprocess.run([sys.executable, MAKE_PARTICLES, "randomslab", data, "800", "1.5e-3", "4.0e-3",
                    repr(D), "7"], check=True)
    settings = os.path.join(inputs, "in.porosity_restart_settings")
    good = os.path.join(workdir, "state.restart")
    first = os.path.join(workdir, "first")
    lr.run(exe, os.path.join(inputs, "in.porosity_restart_first"), first,
           variables=dict(data=data, steps=STEPS, dowrite=1, writefile=good, dumpfile="eps.dump",
                          fixid="eps", h=H, settings=settings))
    blob = open(good, "rb").read()
    at = blob.find(b"PCDR")
    if at < 0 or blob.find(b"PCDR", at + 1) >= 0:
        fail("the restart file must hold exactly one record with the magic PCDR")
    # One particle's epsilon_i (the values of step STEPS, an evaluation step: also those in
    # the restart file), found by its 8 bytes; one whose bytes occur once in the file.
    eps = {i: r[3] for i, r in read_frame(os.path.join(first, "eps.dump")).by_id().items()}
    eps_at, eps_tag = None, None
    for tag, e in sorted(eps.items()):
        b = struct.pack("<d", e)
        k = blob.find(b)
        if e < 1.0 and k >= 0 and blob.find(b, k + 1) < 0:
            eps_at, eps_tag = k, tag
            break
    if eps_at is None:
        fail("no particle's epsilon_i found once in the restart file")

    def flipped(offset, mask=0x01):
        b = bytearray(blob)
        b[offset] ^= mask
        return bytes(b)

    cases = [
        ("intact", blob, None),
        ("payload byte", flipped(at + 24 + 8 * 2 + 3), ["fix porosity/kernel: the restart file's state of fix eps is not usable: the checksum of its 104 bytes is"]),
        ("size field", flipped(at + 8, 0x10), ["fix porosity/kernel: the restart file's state of fix eps is not usable: its record claims 120 bytes of data, version 4 has 104"]),
        ("magic", flipped(at + 1), ["fix porosity/kernel: the restart file's state of fix eps is not usable: it has neither the checked record"]),
        ("epsilon_i byte", flipped(eps_at), [f"fix porosity/kernel: the restart file's per-atom value of fix eps for atom {eps_tag}", "fails its check"]),
        ("cut", blob[:-4], None),  # filled in below: ours or LIGGGHTS' ERROR
    ]
    bad = 0
    for name, content, expected in cases:
        path = os.path.join(workdir, name.replace(" ", "_") + ".restart")
        with open(path, "wb") as f:
            f.write(content)
        wd = os.path.join(workdir, name.replace(" ", "_"))
        rc, out = lr.run(exe, os.path.join(inputs, "in.porosity_restart_second"), wd, check=False,
                         variables=dict(restartfile=path, steps=0, dowrite=0, writefile="none",
                                        dumpfile="eps.dump", fixid="eps", h=H, settings=settings))
        errors = [l for l in out.splitlines() if "ERROR" in l]
        print(f"{name}: exit {rc}: {errors[:1] or [l for l in out.splitlines() if 'lambda =' in l][:1]}")
        if name == "intact":
            if rc != 0 or "restored from the restart file" not in out:
                bad += 1
                print("  FAIL: the intact copy must run and restore lambda")
            continue
        if rc == 0 or not errors:
            bad += 1
            print("  FAIL: a damaged restart ran on")
            continue
        if expected is None:
            # Cut short: LIGGGHTS' own reading may stop first; either way an ERROR, and if it is
            # ours it names the fix.
            if "porosity/kernel" in errors[0] and "fix eps" not in errors[0]:
                bad += 1
                print("  FAIL: the ERROR does not name the fix ID")
            continue
        if any(e not in errors[0] for e in expected):
            bad += 1
            print(f"  FAIL: the ERROR must contain {expected}")
    if bad:
        fail(f"{bad} case(s) not as expected")
    print("PASS")


main()
