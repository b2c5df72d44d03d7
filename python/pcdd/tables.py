"""Reader of the whitespace tables the project writes (`.dat` files: one row per line, `#`
comment lines, blank lines ignored)."""
from . import ReadError


def read_table(path, columns=None):
    """The rows of a table as lists of floats; with `columns` every row must have that many."""
    rows = []
    with open(path) as f:
        for k, line in enumerate(f, start=1):
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            try:
                row = [float(w) for w in line.split()]
            except ValueError:
                raise ReadError(f"{path}: line {k} is not a row of numbers: {line.strip()[:60]!r}") from None
            if columns is not None and len(row) != columns:
                raise ReadError(f"{path}: line {k} has {len(row)} columns, expected {columns}")
            rows.append(row)
    return rows
