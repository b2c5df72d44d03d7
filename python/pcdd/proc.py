"""Background processes a script starts: they never outlive it, and their CPU time is read
from the kernel."""
import atexit
import os
import time

# Background processes (subprocess.Popen) a script starts: killed at exit if still running,
# so a failed check leaves no solver or DEM process behind.
STARTED = []


@atexit.register
def _kill_leftovers():
    for p in STARTED:
        if p.poll() is None:
            p.kill()


def wait_rusage(proc, timeout, what=None, poll=0.02):
    """Waits for proc (a subprocess.Popen); returns (exit code, CPU seconds = user + system of
    the process and its waited-for descendants, from os.wait4). Kills it after `timeout`
    seconds and stops the script with a message naming it (`what`, default its program)."""
    t0 = time.time()
    while True:
        pid, status, ru = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            proc.returncode = os.waitstatus_to_exitcode(status)
            return proc.returncode, ru.ru_utime + ru.ru_stime
        if time.time() - t0 > timeout:
            proc.kill()
            raise SystemExit(f"{what or proc.args[0]} still runs after {timeout} s: killed")
        time.sleep(poll)
