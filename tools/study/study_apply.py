"""How a study setting is applied to a variant's copy of the case (tools/study/README.md).

Each [settings.NAME] table says one of:
  env = "VAR"                          the case reads VAR (its Allrun documents it)
  file = "F", entry = "KEY"            an OpenFOAM dictionary entry `KEY value;` in F
  file = "F", variable = "NAME"        a LIGGGHTS `variable NAME index|equal|string value` in F
  file = "F", pattern = "RE", replace = "TEXT with {value}"   any other text in F (the
                                       replacement may refer to groups: \\1 or \\g<1>)
with optional scale = S (the value written is value * S, e.g. h in particle diameters) and,
for entry, all = true (every occurrence; by default the entry must occur exactly once)."""
import os
import re


class SettingError(SystemExit):
    pass


def _fail(setting, message):
    raise SettingError(f"pcdd-study: ERROR: setting '{setting}': {message}")


def _text(value, how):
    scale = how.get("scale")
    if scale is not None:
        if not isinstance(value, (int, float)):
            _fail("?", f"scale needs a number, got {value!r}")
        value = value * scale
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def apply(how, setting, value, folder, env):
    """Apply one setting to the case copy in folder (files) or to env (variables)."""
    if not isinstance(how, dict):
        _fail(setting, "its [settings] entry must be a table")
    if isinstance(value, str):
        value = os.path.expandvars(value)  # e.g. "${PCDD_STUDY_STATE}/seed1"
    text = _text(value, how)
    kinds = [k for k in ("env", "entry", "variable", "pattern") if k in how]
    if len(kinds) != 1:
        _fail(setting, "give exactly one of env, entry, variable, pattern "
              f"(got {', '.join(kinds) or 'none'})")
    if "env" in how:
        env[how["env"]] = text
        return
    if "file" not in how:
        _fail(setting, f"'{kinds[0]}' needs file = \"...\" (relative to the case folder)")
    path = os.path.join(folder, how["file"])
    try:
        with open(path) as f:
            content = f.read()
    except OSError as e:
        _fail(setting, f"cannot read {how['file']} in the case: {e}")
    if "entry" in how:
        key = re.escape(how["entry"])
        regex = re.compile(rf"(^|[\s{{;])({key})(\s+)([^;{{}}]*?)(\s*;)", re.M)
        want_all = bool(how.get("all", False))
    elif "variable" in how:
        name = re.escape(how["variable"])
        regex = re.compile(rf"^(\s*)(variable\s+{name})(\s+)((?:index|equal|string)\s+\S+)()", re.M)
        want_all = False
    else:
        try:
            regex = re.compile(how["pattern"], re.M)
        except re.error as e:
            _fail(setting, f"pattern is not a regular expression: {e}")
        if "replace" not in how:
            _fail(setting, "pattern needs replace = \"... {value} ...\"")
        want_all = bool(how.get("all", False))
    matches = list(regex.finditer(content))
    if not matches:
        _fail(setting, f"{how['file']} has no {kinds[0]} matching {how.get(kinds[0])!r}")
    if len(matches) > 1 and not want_all:
        _fail(setting, f"{how['file']} has {len(matches)} matches of {how.get(kinds[0])!r}; "
              "say all = true to set every one")
    if "entry" in how:
        new = regex.sub(lambda m: f"{m.group(1)}{m.group(2)}{m.group(3)}{text}{m.group(5)}", content)
    elif "variable" in how:
        kind = matches[0].group(4).split()[0]
        new = regex.sub(lambda m: f"{m.group(1)}{m.group(2)}{m.group(3)}{kind} {text}", content)
    else:
        new = regex.sub(lambda m: m.expand(how["replace"].replace("{value}", text)), content)
    with open(path, "w") as f:
        f.write(new)
