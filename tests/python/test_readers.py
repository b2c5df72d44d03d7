#!/usr/bin/env python3
"""Unit tests of python/pcdd's readers against the hand-written files in data/, whose values
are written out here (ctest python.readers)."""
import os
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
from pcdd import ReadError, checks, foam, liggghts, proc, tables  # noqa: E402

DATA = os.path.join(HERE, "data")


def data(name):
    return os.path.join(DATA, name)


class Thermo(unittest.TestCase):
    def test_blocks(self):
        b = liggghts.thermo_blocks(data("log.thermo"))
        self.assertEqual([blk.header for blk in b], [["Step", "Atoms", "KinEng", "c_1"]] * 2
                         + [["Step", "Time"]])
        # the warning and the short integer line are not rows; lines kept as written
        self.assertEqual(b[0].lines, ["       0       10            0          0.5",
                                      "     100       10        1e-05         0.25",
                                      "     200       10      2.5e-05       -0.125"])
        self.assertEqual(len(b[1].lines), 2)
        # the last run has no "Loop time" (a log cut short): its rows still count
        self.assertEqual(b[2].rows(), [{"Step": 0.0, "Time": 0.0}, {"Step": 500.0, "Time": 5e-4}])

    def test_text(self):
        with open(data("log.thermo")) as f:
            text = f.read()
        self.assertEqual(liggghts.thermo_blocks_in(text), liggghts.thermo_blocks(data("log.thermo")))

    def test_rows(self):
        rows = liggghts.thermo_rows(data("log.thermo"))
        self.assertEqual([r["Step"] for r in rows], [0, 100, 200, 200, 300, 0, 500])
        self.assertEqual(rows[2], {"Step": 200.0, "Atoms": 10.0, "KinEng": 2.5e-5, "c_1": -0.125})
        self.assertEqual(rows[3]["c_1"], -100.0)


class Dump(unittest.TestCase):
    def test_frames(self):
        f = liggghts.dump_frames(data("two.dump"))
        self.assertEqual([x.step for x in f], [0, 100])
        self.assertEqual(f[0].columns, ["id", "type", "x", "y", "z"])
        self.assertEqual(f[0].box, ["0 1", "0 2", "-0.5 0.5"])
        self.assertEqual(f[0].rows, [["2", "1", "0.25", "1.5", "0"], ["1", "1", "0.75", "0.5", "0.125"]])
        self.assertEqual(f[1].column("z"), [1e-3, 0.0, 0.30000000000000004])
        self.assertEqual(f[0].by_id(), {2: [1.0, 0.25, 1.5, 0.0], 1: [1.0, 0.75, 0.5, 0.125]})
        self.assertEqual(f[1].by_id(strings=True)[3], ["2", "0.1", "0.2", "0.30000000000000004"])
        self.assertEqual(f[1].floats()[0], [1.0, 1.0, 0.5, 0.5, 1e-3])
        self.assertEqual(liggghts.read_frame(data("two.dump"), -1).step, 100)

    def test_truncated(self):
        with self.assertRaisesRegex(ReadError, "truncated.dump: truncated"):
            liggghts.dump_frames(data("truncated.dump"))
        with tempfile.TemporaryDirectory() as d:  # a frame cut before its ATOMS
            path = os.path.join(d, "head.dump")
            with open(path, "w") as f:
                f.write("".join(open(data("two.dump")).readlines()[:13]))
            with self.assertRaisesRegex(ReadError, "head.dump: the frame at step 100 ends"):
                liggghts.dump_frames(path)


class Foam(unittest.TestCase):
    def test_scalar_list(self):
        self.assertEqual(foam.internal_field(data("p")), [1.5, -2e-3, 0.0, 7.0])
        self.assertEqual(foam.read_field(data("p")).kind, "scalar")

    def test_vector_list(self):
        self.assertEqual(foam.internal_field(data("U")),
                         [(0.0, 0.1, 0.0), (1e-3, -2.0, 3.0), (0.5, 0.5, 0.5)])

    def test_uniform(self):
        self.assertEqual(foam.read_field(data("alpha")), foam.Field("scalar", True, [0.75]))
        self.assertEqual(foam.internal_field(data("alpha"), ncells=3), [0.75] * 3)
        self.assertEqual(foam.read_field(data("U0")), foam.Field("vector", True, [(0.0, 0.012, 0.0)]))
        with self.assertRaisesRegex(ReadError, "alpha: internalField is uniform"):
            foam.internal_field(data("alpha"))

    def test_short_and_compact(self):
        self.assertEqual(foam.internal_field(data("short")), [1.0, 2.5, -3.0])
        self.assertEqual(foam.internal_field(data("compact")), [0.25] * 5)

    def test_errors_name_the_file(self):
        with self.assertRaisesRegex(ReadError, "binary.*'binary' format"):
            foam.read_field(data("binary"))
        with self.assertRaisesRegex(ReadError, "missing: internalField announces 4 scalars, 3 read"):
            foam.read_field(data("missing"))
        with self.assertRaisesRegex(ReadError, "p: 4 values, expected 5"):
            foam.internal_field(data("p"), ncells=5)
        with self.assertRaisesRegex(ReadError, "cannot read .*nothing"):
            foam.read_field(data("nothing"))

    def test_short_vector_list_before_a_patch_list(self):
        # 3 announced, 2 given: the patch's (9 9 9) after the list is not an entry of it
        with self.assertRaisesRegex(ReadError, "shortU: internalField announces 3 vectors, 2 read"):
            foam.read_field(data("shortU"))

    def test_cloud(self):
        self.assertEqual(foam.cloud_field(data("cloudU")), [(0.1, 0.2, 0.3), (-1.0, 0.0, 1e-2)])
        self.assertEqual(foam.cloud_field(data("cloudd")), [5.4e-5] * 3)
        self.assertEqual(foam.positions(data("positions")),
                         [((0.1, 0.2, 0.3), 4), ((1e-3, 2e-3, -3e-3), 17)])

    def test_time_dirs(self):
        with tempfile.TemporaryDirectory() as case:
            for d in ("0", "0.005", "0.01", "1e-3", "constant", "system"):
                os.mkdir(os.path.join(case, d))
            open(os.path.join(case, "0.02"), "w").close()  # a file, not a time folder
            self.assertEqual(foam.time_dirs(case), ["1e-3", "0.005", "0.01"])
            self.assertEqual(foam.time_dirs(case, after=0.004), ["0.005", "0.01"])


class Tables(unittest.TestCase):
    def test_table(self):
        self.assertEqual(tables.read_table(data("table.dat")),
                         [[0.001, 2.0, 1.5e-9], [0.002, 0.0, 0.0], [0.003, 1.0, 7.5e-10]])
        with self.assertRaisesRegex(ReadError, "table.dat: line 2 has 3 columns, expected 2"):
            tables.read_table(data("table.dat"), columns=2)
        with self.assertRaisesRegex(ReadError, "log.thermo: line 1 is not a row of numbers"):
            tables.read_table(data("log.thermo"))


class Cli(unittest.TestCase):
    def test_positional(self):
        from pcdd.cli import positional
        self.assertEqual(positional("doc", "A", "B?", argv=["x"]), ["x", None])
        self.assertEqual(positional("doc", "A", "REST...", argv=["x", "-", "-1e-3", "k=v"]),
                         ["x", ["-", "-1e-3", "k=v"]])
        with self.assertRaises(SystemExit):
            positional("doc", "A", "B", argv=["x"])          # B missing
        with self.assertRaises(SystemExit):
            positional("doc", "A", argv=["x", "y"])          # one too many


class Checks(unittest.TestCase):
    def test_edit(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "controlDict")
            with open(path, "w") as f:
                f.write("endTime 1;\ndeltaT 1e-3;\n")
            checks.edit(path, "endTime 1;", "endTime 2;")
            with open(path) as f:
                self.assertEqual(f.read(), "endTime 2;\ndeltaT 1e-3;\n")
            with self.assertRaises(SystemExit):
                checks.edit(path, "endTime 1;", "endTime 3;")  # no longer there: fails

    def test_leftovers_killed(self):
        """A background process registered in STARTED does not outlive its script."""
        code = ("import subprocess, sys; sys.path.insert(0, %r); from pcdd import proc; "
                "p = subprocess.Popen(['sleep', '60']); proc.STARTED.append(p); print(p.pid)"
                % os.path.join(HERE, "..", "..", "python"))
        pid = int(subprocess.run([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True,
                                 check=True).stdout)
        # the child is killed (and, its parent gone, reaped by init): /proc/PID goes or shows a
        # zombie within moments (SIGKILL is delivered asynchronously), not the 60 s of its sleep
        for _ in range(100):
            try:
                with open(f"/proc/{pid}/stat") as f:
                    state = f.read().rsplit(")", 1)[1].split()[0]
            except FileNotFoundError:
                state = "gone"
            if state in ("gone", "Z", "X"):
                break
            time.sleep(0.02)
        self.assertIn(state, ("gone", "Z", "X"))

    def test_wait_rusage(self):
        p = subprocess.Popen([sys.executable, "-c", "import sys; sys.exit(3)"])
        rc, cpu = proc.wait_rusage(p, 30)
        self.assertEqual(rc, 3)
        self.assertGreater(cpu, 0.0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
