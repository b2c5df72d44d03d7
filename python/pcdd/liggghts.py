"""Readers of LIGGGHTS output: the thermo tables of a log file and the frames of a custom dump."""
import re
from typing import List, NamedTuple

from . import ReadError

_STEP = re.compile(r"-?\d+")


def _numbers(words):
    try:
        for w in words:
            float(w)
    except ValueError:
        return False
    return True


class ThermoBlock(NamedTuple):
    """One thermo table (one `run`): the header's column names and the rows' lines as written
    (for bitwise comparisons); `rows()` gives them as dicts of floats."""
    header: List[str]
    lines: List[str]

    def rows(self):
        return [dict(zip(self.header, map(float, line.split()))) for line in self.lines]


def thermo_blocks(path):
    """Every thermo table of a LIGGGHTS log file, in order. A table starts at the header line
    ("Step ...") and ends at "Loop time" (or at the end of a log cut short); its rows are the
    lines in between that start with an integer step and have one number per column (warnings
    and other output printed during the run are not rows)."""
    with open(path, errors="replace") as f:
        return thermo_blocks_in(f)


def thermo_blocks_in(lines):
    """thermo_blocks of a log given as text (e.g. the screen output of a run) or as lines."""
    if isinstance(lines, str):
        lines = lines.splitlines()
    blocks, current = [], None
    for line in lines:
        words = line.split()
        if words[:1] == ["Step"]:
            current = ThermoBlock(words, [])
            blocks.append(current)
        elif current is not None and line.startswith("Loop time"):
            current = None
        elif (current is not None and words and _STEP.fullmatch(words[0])
              and len(words) == len(current.header) and _numbers(words)):
            current.lines.append(line.rstrip("\n"))
    return blocks


def thermo_rows(path):
    """The rows of every thermo table of a log, in order, as dicts {column: float}."""
    return [row for block in thermo_blocks(path) for row in block.rows()]


class Frame(NamedTuple):
    """One frame of a LIGGGHTS custom dump: the timestep, the three box-bound lines, the
    column names of the ATOMS line and every atom's row as strings (as written)."""
    step: int
    box: List[str]
    columns: List[str]
    rows: List[List[str]]

    def floats(self):
        """Every row as a list of floats."""
        return [[float(v) for v in r] for r in self.rows]

    def column(self, name):
        """One column as floats."""
        k = self.columns.index(name)
        return [float(r[k]) for r in self.rows]

    def by_id(self, strings=False):
        """{id: the other columns (floats, or the strings as written)} (id the first column)."""
        if strings:
            return {int(r[0]): r[1:] for r in self.rows}
        return {int(r[0]): [float(v) for v in r[1:]] for r in self.rows}


def dump_frames(path):
    """Every frame of a LIGGGHTS custom dump file, in file order. Each frame is read by its
    announced atom count, so a truncated file is an error naming it."""
    with open(path, errors="replace") as f:
        lines = f.read().split("\n")
    frames, i = [], 0
    step = count = None
    box = []
    try:
        while i < len(lines):
            line = lines[i]
            if line.startswith("ITEM: TIMESTEP"):
                step, count, i = int(lines[i + 1]), None, i + 2
            elif line.startswith("ITEM: NUMBER OF ATOMS"):
                count, i = int(lines[i + 1]), i + 2
            elif line.startswith("ITEM: BOX BOUNDS"):
                box, i = lines[i + 1:i + 4], i + 4
            elif line.startswith("ITEM: ATOMS"):
                if step is None or count is None:
                    raise ReadError(f"{path}: ATOMS before TIMESTEP and NUMBER OF ATOMS")
                rows = [lines[i + 1 + k].split() for k in range(count)]
                if any(not r for r in rows):
                    raise IndexError  # the file ends inside the frame
                if any(len(r) != len(line.split()) - 2 for r in rows):
                    raise ReadError(f"{path}: a row of the frame at step {step} does not have "
                                    f"the {len(line.split()) - 2} columns of its ATOMS line")
                frames.append(Frame(step, box, line.split()[2:], rows))
                i += 1 + count
                step = count = None
            elif not line.strip():
                i += 1
            else:
                raise ReadError(f"{path}: line {i + 1} is not part of a dump frame: {line[:60]!r}")
    except ReadError:
        raise
    except (IndexError, ValueError):
        raise ReadError(f"{path}: truncated or malformed dump frame near line {i + 1}") from None
    if step is not None:
        raise ReadError(f"{path}: the frame at step {step} ends before its ATOMS")
    if not frames:
        raise ReadError(f"{path}: no dump frame")
    return frames


def read_frame(path, which=0):
    """One frame of a dump file (default the first; -1 the last)."""
    return dump_frames(path)[which]
