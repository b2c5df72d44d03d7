"""The errors of a study: each [[error]] of the spec compares one observable of a variant
with the reference run, with a true value, or with the reference's own run-to-run spread.

  name = "column name"          (default: the observable's name)
  observable = "NAME"           a key of the observables JSON: a number, a list of numbers
                                (a profile) or an object of numbers keyed by particle id
  against = "reference"         (default) the reference variant's value of the observable
          | "true:OTHER"        the variant's own observable OTHER (e.g. an analytic root the
                                case computes for its own settings)
          | NUMBER              a fixed true value
  kind = "relative"             |x - r| / |r| (a number); for lists and objects:
       | "rms_relative"         sqrt(mean(((x_i - r_i) / r_i)^2)) over the common elements
       | "max_relative"         max |x_i - r_i| / |r_i|
       | "rms_scaled"           rms(x - r) / rms(r) (profiles that pass through zero)
       | "noise"                |x - r| / |n - r| (lists: rms over rms), n the [noise] run:
                                below 1, the difference is within the reference's own spread
       | "value"                |the observable| (a number the case measured as an error,
                                e.g. against a fresh evaluation on the same positions)
The reference against itself gives exactly 0 for every kind but a true value and "value"."""
import math

KINDS = ("relative", "rms_relative", "max_relative", "rms_scaled", "noise", "value")


def parse(entries):
    out = []
    for i, e in enumerate(entries):
        if "observable" not in e:
            raise SystemExit(f"pcdd-study: ERROR: [[error]] number {i + 1} has no 'observable'")
        kind = e.get("kind", "relative")
        if kind not in KINDS:
            raise SystemExit(f"pcdd-study: ERROR: [[error]] '{e.get('name', e['observable'])}': "
                             f"kind '{kind}' is not one of {', '.join(KINDS)}")
        against = e.get("against", "reference")
        if kind == "noise" and against != "reference":
            raise SystemExit(f"pcdd-study: ERROR: [[error]] '{e.get('name', e['observable'])}': "
                             "kind noise compares with the reference only")
        out.append({"name": e.get("name", e["observable"]), "observable": e["observable"],
                    "against": against, "kind": kind})
    names = [e["name"] for e in out]
    if len(set(names)) != len(names):
        raise SystemExit(f"pcdd-study: ERROR: two [[error]] entries share a name: {names}")
    return out


def _pairs(x, r):
    """Common elements of two observables as two lists of floats (None when incomparable)."""
    if isinstance(x, (int, float)) and isinstance(r, (int, float)):
        return [float(x)], [float(r)]
    if isinstance(x, list) and isinstance(r, list) and len(x) == len(r):
        return [float(v) for v in x], [float(v) for v in r]
    if isinstance(x, dict) and isinstance(r, dict):
        keys = [k for k in r if k in x]
        return [float(x[k]) for k in keys], [float(r[k]) for k in keys]
    return None


def _rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def _measure(kind, xs, rs):
    if not xs:
        return float("nan")
    d = [a - b for a, b in zip(xs, rs)]
    if kind in ("relative", "rms_relative", "max_relative"):
        rel = [abs(a) / abs(b) if b != 0 else (0.0 if a == 0 else math.inf) for a, b in zip(d, rs)]
        if kind == "max_relative":
            return max(rel)
        return rel[0] if (kind == "relative" and len(rel) == 1) else _rms(rel)
    scale = _rms(rs)
    return _rms(d) / scale if scale != 0 else (0.0 if _rms(d) == 0 else math.inf)


def evaluate(errors, record, ref, noise):
    """{error name: value or None} for one variant."""
    out = {}
    obs = record.get("observables")
    for e in errors:
        value = None
        if e["kind"] == "value":
            v = obs.get(e["observable"]) if isinstance(obs, dict) else None
            out[e["name"]] = abs(float(v)) if isinstance(v, (int, float)) else None
            continue
        if isinstance(obs, dict) and e["observable"] in obs:
            x = obs[e["observable"]]
            against = e["against"]
            if isinstance(against, (int, float)):
                r = against
            elif isinstance(against, str) and against.startswith("true:"):
                r = obs.get(against[5:])
            else:
                r = (ref.get("observables") or {}).get(e["observable"])
            pairs = _pairs(x, r) if r is not None else None
            if pairs is not None:
                xs, rs = pairs
                if e["kind"] == "noise":
                    n = ((noise or {}).get("observables") or {}).get(e["observable"])
                    npairs = _pairs(n, r) if n is not None else None
                    if npairs is not None:
                        spread = _rms([a - b for a, b in zip(*npairs)])
                        diff = _rms([a - b for a, b in zip(xs, rs)])
                        value = diff / spread if spread > 0 else (0.0 if diff == 0 else math.inf)
                else:
                    value = _measure(e["kind"], xs, rs)
        out[e["name"]] = value
    return out
