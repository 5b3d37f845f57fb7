"""Python values as the TOML text that `drumroll run --set key=value` takes.

The C++ side parses every override as TOML (scenario.cpp), so a value given from Python is written
out in TOML syntax rather than passed as a number: the scenario, its checkpoint keys and its error
messages then read exactly as they do for the same --set on the command line.
"""
import math
import numbers


def toml_value(value):
    """The TOML text of `value`: bool, integer, float, str, a sequence of these, or a mapping
    (an inline table). A str is a TOML string (a key such as motion.mode wants "prescribed", not
    a bare word). NumPy scalars and arrays are accepted."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):  # NumPy scalar or array
        value = value.tolist()
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        # repr() is the shortest text that reads back as the same double; TOML accepts it
        # ("0.3", "1e-05", "2.5e+20"), and it carries a '.' or an exponent, so it stays a float.
        return repr(v)
    if isinstance(value, str):
        return _toml_string(value)
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_toml_key(k)} = {toml_value(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    raise TypeError(f"a scenario value must be a bool, number, str, list or dict, not {type(value).__name__}: {value!r}")


def _toml_string(s):
    escaped = []
    for ch in s:
        if ch == '"' or ch == "\\":
            escaped.append("\\" + ch)
        elif ord(ch) < 0x20 or ch == "\x7f":
            escaped.append(f"\\u{ord(ch):04X}")
        else:
            escaped.append(ch)
    return '"' + "".join(escaped) + '"'


def _toml_key(k):
    k = str(k)
    bare = k and all(c.isascii() and (c.isalnum() or c in "-_") for c in k)
    return k if bare else _toml_string(k)


def overrides(settings):
    """[(key, TOML text)] for a mapping of dotted keys to Python values (None: no overrides)."""
    if settings is None:
        return []
    if not hasattr(settings, "items"):
        raise TypeError(f"set= takes a mapping of dotted keys to values, e.g. {{'contact.friction': 0.3}}, not {type(settings).__name__}")
    return [(str(k), toml_value(v)) for k, v in settings.items()]
