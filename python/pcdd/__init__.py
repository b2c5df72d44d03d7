"""What the project's Python scripts share: readers of LIGGGHTS and OpenFOAM output, of the
`.dat` tables, the checks' failure and strict edits, and clean-up of background processes.

Nothing is installed: a script puts the repository's `python/` folder on its path, relative to
itself (or $PCDD_REPO/python for a tutorial copied out of the tree), e.g. from tests/<dir>/:

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
    from pcdd import liggghts, foam

Modules: `liggghts` (thermo logs, dump files), `foam` (ascii fields, time folders), `tables`
(whitespace tables with # comments), `checks` (fail, edit), `proc` (background processes).
"""


class ReadError(ValueError):
    """A file is missing what the reader needs; the message names the file."""
