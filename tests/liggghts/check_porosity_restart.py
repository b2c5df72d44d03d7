#!/usr/bin/env python3
"""fix porosity/kernel keeps a calibrated lambda across write_restart / read_restart.

  check_porosity_restart.py EXE INPUTS WORKDIR

1. "first": a random slab (800 particles, 1.5 mm x 4 mm, walls) at random in-plane velocities;
   lambda calibrated at step 0; 400 steps; write_restart; epsilon_i dumped at step 400 (the
   continuing run's values).
2. "restart": read_restart, the same settings and fix ID, run 0: lambda must be restored
   bitwise (not recalibrated) and every epsilon_i at step 400 must equal the continuing run's
   bitwise; the clamp total f_ID[3] is carried over too.
3. "control": the same restart with another fix ID, which starts without restart state and
   calibrates on the step-400 configuration: its lambda must differ from the restored one
   (otherwise the check above could not tell restoring from recalibrating).
4. "mismatch": the same restart and fix ID with another h, or another kernel (wendlandC2):
   LIGGGHTS must stop with an ERROR naming keyword 'h' or 'kernel' (a lambda belongs to the
   kernel it was calibrated with).
5. "off-step": the first run continued to step 404 (not a multiple of every = 8) and written
   there; its ε_i at 404 are the step-400 evaluation's. read_restart + run 0 at step 404 must
   give those bitwise (per-atom restart, no evaluation off the evaluation steps), although the
   particles moved since step 400: a fix with another ID and the same λ, which evaluates at
   404 (no restart state), must give other values for some particles, or the check could not
   tell keeping from re-evaluating."""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import liggghts_run as lr
from pcdd.cli import positional  # noqa: E402 (python/ is on the path through liggghts_run)
from pcdd.liggghts import read_frame  # noqa: E402 (python/ is on the path through liggghts_run)

MAKE_PARTICLES = os.path.join(HERE, "..", "..", "liggghts-plugin", "tools", "make_particles.py")
D = 54e-6
H = 2.5 * D


def lambda_and_clamps(workdir, fixid):
    """f_ID[1] (lambda) and f_ID[3] (clamps in total) at the last thermo row (LIGGGHTS prints
    the columns without the f_ prefix)."""
    header, rows = lr.thermo_table(os.path.join(workdir, "log.liggghts"))
    return rows[-1][header.index(f"{fixid}[1]")], rows[-1][header.index(f"{fixid}[3]")]


def main():
    exe, inputs, workdir = positional(__doc__, "EXE", "INPUTS", "WORKDIR")
    os.makedirs(workdir, exist_ok=True)
    data = os.path.join(workdir, "bed.data")
    subprocess.run([sys.executable, MAKE_PARTICLES, "randomslab", data, "800", "1.5e-3", "4.0e-3",
                    repr(D), "7"], check=True)
    settings = os.path.join(inputs, "in.porosity_restart_settings")
    restart_file = os.path.join(workdir, "state.restart")
    first = os.path.join(workdir, "first")
    lr.run(exe, os.path.join(inputs, "in.porosity_restart_first"), first,
           variables=dict(data=data, steps=400, dowrite=1, writefile=restart_file, dumpfile="eps.dump",
                          fixid="eps", h=H, settings=settings))
    runs = {}
    for name, fixid in (("restart", "eps"), ("control", "e2")):
        wd = os.path.join(workdir, name)
        _, out = lr.run(exe, os.path.join(inputs, "in.porosity_restart_second"), wd,
                        variables=dict(restartfile=restart_file, steps=0, dowrite=0, writefile="none",
                                       dumpfile="eps.dump", fixid=fixid, h=H, settings=settings))
        runs[name] = (wd, fixid, out)

    lam_first, clamps_first = lambda_and_clamps(first, "eps")
    ref = read_frame(os.path.join(first, "eps.dump")).by_id(strings=True)
    wd, fixid, out = runs["restart"]
    lam_restart, clamps_restart = lambda_and_clamps(wd, fixid)
    got = read_frame(os.path.join(wd, "eps.dump")).by_id(strings=True)
    wd_c, fixid_c, _ = runs["control"]
    lam_control, _ = lambda_and_clamps(wd_c, fixid_c)

    print(f"lambda calibrated at step 0: {lam_first!r}; after read_restart (same fix ID): "
          f"{lam_restart!r}; recalibrated at the restart step (new fix ID): {lam_control!r} "
          f"(relative difference {abs(lam_control - lam_first) / lam_first:.2e})")
    if "restored from the restart file" not in out:
        lr.fail("the restarted run did not report restoring lambda")
    if lam_restart != lam_first:
        lr.fail("lambda after read_restart differs from the calibrated one")
    if clamps_restart != clamps_first:
        lr.fail(f"clamp total not carried over: {clamps_first} before, {clamps_restart} after")
    if lam_control == lam_first:
        lr.fail("recalibrating at the restart step gives the same lambda: the test cannot tell "
                "restoring from recalibrating (the particles did not move enough)")
    if sorted(ref) != sorted(got) or len(ref) != 800:
        lr.fail("the two runs dumped different particle sets")
    moved = sum(1 for i in ref if ref[i][:3] != got[i][:3])
    differ = [i for i in ref if ref[i][3] != got[i][3]]
    print(f"{len(ref)} particles at step 400: positions differ for {moved}, epsilon_i differs "
          f"(bitwise) for {len(differ)}")
    if moved:
        lr.fail("positions after read_restart differ from the continuing run's")
    if differ:
        i = differ[0]
        lr.fail(f"epsilon_i of particle {i}: {ref[i][3]} continuing, {got[i][3]} after restart")

    rc, out = lr.run(exe, os.path.join(inputs, "in.porosity_restart_second"),
                     os.path.join(workdir, "mismatch"), check=False,
                     variables=dict(restartfile=restart_file, steps=0, dowrite=0, writefile="none",
                                    dumpfile="eps.dump", fixid="eps", h=0.9 * H, settings=settings))
    errors = [l for l in out.splitlines() if l.startswith("ERROR")]
    print(f"restart with h = {0.9 * H!r} instead of {H!r}: exit status {rc}; "
          + (errors[0] if errors else "no ERROR line"))
    if rc == 0 or not errors or "keyword 'h'" not in errors[0]:
        lr.fail("a restart with another h was not refused with an ERROR naming keyword 'h'")
    rc, out = lr.run(exe, os.path.join(inputs, "in.porosity_restart_second"),
                     os.path.join(workdir, "mismatch_kernel"), check=False,
                     variables=dict(restartfile=restart_file, steps=0, dowrite=0, writefile="none",
                                    dumpfile="eps.dump", fixid="eps", h=H, kernel="wendlandC2",
                                    settings=settings))
    errors = [l for l in out.splitlines() if l.startswith("ERROR")]
    print("restart with kernel wendlandC2 instead of quintic: exit status " + str(rc) + "; "
          + (errors[0] if errors else "no ERROR line"))
    if rc == 0 or not errors or "keyword 'kernel' is wendlandC2" not in errors[0] \
            or "had quintic" not in errors[0]:
        lr.fail("a restart with another kernel was not refused with an ERROR naming keyword 'kernel'")
    check_off_step(exe, inputs, workdir, data, settings, ref)
    print("PASS")


def check_off_step(exe, inputs, workdir, data, settings, ref400):
    """Restart at step 404 (between evaluation steps): the restored per-atom values stay."""
    restart_file = os.path.join(workdir, "state404.restart")
    first = os.path.join(workdir, "first404")
    lr.run(exe, os.path.join(inputs, "in.porosity_restart_first"), first,
           variables=dict(data=data, steps=404, dowrite=1, writefile=restart_file,
                          dumpfile="eps.dump", dumpevery=4, fixid="eps", h=H, settings=settings))
    resumed = os.path.join(workdir, "restart404")
    lr.run(exe, os.path.join(inputs, "in.porosity_restart_second"), resumed,
           variables=dict(restartfile=restart_file, steps=0, dowrite=0, writefile="none",
                          dumpfile="eps.dump", dumpevery=4, fixid="eps", h=H, settings=settings))
    lam, _ = lambda_and_clamps(first, "eps")
    fresh_dir = os.path.join(workdir, "fresh404")
    lr.run(exe, os.path.join(inputs, "in.porosity_restart_second"), fresh_dir,
           variables=dict(restartfile=restart_file, steps=0, dowrite=0, writefile="none",
                          dumpfile="eps.dump", dumpevery=4, fixid="e2", h=H,
                          settings=settings, **{"lambda": repr(lam)}))
    cont = read_frame(os.path.join(first, "eps.dump")).by_id(strings=True)
    got = read_frame(os.path.join(resumed, "eps.dump")).by_id(strings=True)
    fresh = read_frame(os.path.join(fresh_dir, "eps.dump")).by_id(strings=True)
    rel = max(abs(float(fresh[i][3]) - float(cont[i][3])) / float(cont[i][3]) for i in cont)
    print(f"step 404: a fresh evaluation (fix e2, lambda {lam!r}) differs from the step-400 "
          f"values by up to {rel:.2e} relative")
    if rel < 1e-6:
        lr.fail("a fresh evaluation at step 404 equals the step-400 values: the check cannot "
                "tell keeping from re-evaluating")
    if sorted(cont) != sorted(got) or sorted(cont) != sorted(ref400):
        lr.fail("the step-404 runs dumped different particle sets")
    moved = sum(1 for i in cont if cont[i][:3] != ref400[i][:3])
    stale = sum(1 for i in cont if cont[i][3] != ref400[i][3])
    differ = [i for i in cont if got[i] != cont[i]]
    _, clamps_cont = lambda_and_clamps(first, "eps")
    _, clamps_got = lambda_and_clamps(resumed, "eps")
    print(f"step 404: {moved} of {len(cont)} particles moved since step 400; the continuing run's "
          f"epsilon_i differ from step 400's for {stale}; after read_restart at 404, "
          f"{len(differ)} particles differ (position or epsilon_i, bitwise); clamp total "
          f"{clamps_cont} vs {clamps_got}")
    if moved < len(cont) // 2:
        lr.fail("too few particles moved between steps 400 and 404 to tell a re-evaluation")
    if stale:
        lr.fail("the continuing run's epsilon_i at step 404 are not those of step 400")
    if differ:
        i = differ[0]
        lr.fail(f"particle {i} at step 404: {cont[i]} continuing, {got[i]} after read_restart")
    if clamps_got != clamps_cont:
        lr.fail("clamp total after read_restart at step 404 differs")


if __name__ == "__main__":
    main()
