"""Readers of ascii OpenFOAM files: the internalField of a volField, a lagrangian (cloud) field,
the positions of a cloud, and a case's time folders."""
import os
import re
from typing import List, NamedTuple

from . import ReadError

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?(?:nan|inf)"


class Field(NamedTuple):
    """An internalField: its kind (scalar, vector, ...), whether it is `uniform` (then `values`
    holds the one value) and its values (floats, or tuples of floats for vectors and tensors)."""
    kind: str
    uniform: bool
    values: List


def _value(text, path):
    text = text.strip()
    try:
        if text.startswith("("):
            return tuple(float(x) for x in text.strip("()").split())
        return float(text)
    except ValueError:
        raise ReadError(f"{path}: '{text[:40]}' is not a number or a vector") from None


def _items(kind, n, body, path, what="the list"):
    """The n entries of a list body that starts just after its opening '(' ('{' for the compact
    form N{value} of a list whose entries are all equal); `what` names the list in errors."""
    if body[:1] == "{":
        end = body.find("}")
        if end < 0:
            raise ReadError(f"{path}: unterminated list {n}{{...}}")
        return [_value(body[1:end], path)] * n
    if kind in ("scalar", "label"):
        words = body.split(")")[0].split()  # short lists are on one line: "4(a b c d)"
        conv = int if kind == "label" else float
        try:
            vals = [conv(v) for v in words]
        except ValueError:
            raise ReadError(f"{path}: a {kind} list has a non-number entry") from None
    else:
        # Entries "(a b c)" one after the other up to the list's closing ")": a list shorter
        # than announced must not borrow entries from what follows (a patch's value list).
        vals, pos = [], 0
        entry = re.compile(r"\s*\(([^()]*)\)")
        while True:
            m = entry.match(body, pos)
            if not m:
                break
            try:
                vals.append(tuple(float(x) for x in m.group(1).split()))
            except ValueError:
                raise ReadError(f"{path}: '({m.group(1)[:40]})' is not a {kind}") from None
            pos = m.end()
        if not re.match(r"\s*\)", body[pos:]):
            raise ReadError(f"{path}: the {kind} list does not close after {len(vals)} entries")
    if len(vals) != n:
        raise ReadError(f"{path}: {what} announces {n} {kind}s, {len(vals)} read")
    return vals


def _text(path):
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise ReadError(f"cannot read {path}: {e.strerror}") from None
    fmt = re.search(r"\bformat\s+(\w+)\s*;", text)
    if fmt and fmt.group(1) != "ascii":
        raise ReadError(f"{path} is in '{fmt.group(1)}' format; only ascii fields are read "
                        "(writeFormat ascii in system/controlDict)")
    return text


def read_field(path):
    """The internalField of an ascii volField file: `uniform v`, `nonuniform List<T> N (...)`
    (one line when short) or the compact `nonuniform List<T> N{v}`."""
    text = _text(path)
    m = re.search(r"\binternalField\s+", text)
    if not m:
        raise ReadError(f"{path} has no internalField")
    rest = text[m.end():]
    u = re.match(r"uniform\s+(\([^)]*\)|[^;\s]+)\s*;", rest)
    if u:
        v = _value(u.group(1), path)
        kind = "scalar" if isinstance(v, float) else {3: "vector", 6: "symmTensor", 9: "tensor"}.get(len(v), "vector")
        return Field(kind, True, [v])
    nu = re.match(r"nonuniform\s+List<(\w+)>\s*(\d+)\s*([({])", rest)
    if not nu:
        raise ReadError(f"{path}: internalField is neither 'uniform ...' nor "
                        "'nonuniform List<T> N (...)'")
    body = rest[nu.end() - 1:] if nu.group(3) == "{" else rest[nu.end():]
    return Field(nu.group(1), False, _items(nu.group(1), int(nu.group(2)), body, path, "internalField"))


def internal_field(path, ncells=None):
    """The internalField's values, one per cell. A uniform field gives `ncells` copies of its
    value; without `ncells` a uniform field is an error naming the file (its cell count is not
    in the file)."""
    field = read_field(path)
    if field.uniform:
        if ncells is None:
            raise ReadError(f"{path}: internalField is uniform, expected one value per cell")
        return field.values * ncells
    if ncells is not None and len(field.values) != ncells:
        raise ReadError(f"{path}: {len(field.values)} values, expected {ncells}")
    return field.values


def _list_body(path):
    """The text after the FoamFile header of a lagrangian file."""
    text = _text(path)
    h = re.search(r"FoamFile\s*\{[^}]*\}", text)
    return text[h.end():] if h else text


def cloud_field(path):
    """The entries of a lagrangian (cloud) field: `N (...)`, `N(...)` on one line, or `N{v}`.
    Vectors are tuples; a scalar or label list gives floats."""
    tail = _list_body(path)
    m = re.search(r"(?m)^\s*(\d+)\s*([({])", tail)
    if not m:
        raise ReadError(f"{path}: no list 'N (...)' after the header")
    body = tail[m.end() - 1:] if m.group(2) == "{" else tail[m.end():]
    n = int(m.group(1))
    kind = "vector" if body.lstrip()[:1] == "(" or body[:2] == "{(" else "scalar"
    return _items(kind, n, body, path)


def positions(path):
    """[((x, y, z), cell)] of a cloud's `positions` file (the format with a cell label after
    each position)."""
    tail = _list_body(path)
    return [((float(a), float(b), float(c)), int(cell)) for a, b, c, cell in
            re.findall(rf"\(\s*({_NUM})\s+({_NUM})\s+({_NUM})\s*\)\s+(\d+)", tail)]


def time_dirs(case, after=0.0):
    """The case's time folders later than `after` (default: all but 0), sorted by time, as
    the names written."""
    names = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d)
             and os.path.isdir(os.path.join(case, d))]
    out = []
    for d in names:
        try:
            if float(d) > after:
                out.append(d)
        except ValueError:
            pass
    return sorted(out, key=float)
