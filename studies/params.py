"""Study parameters: a dataclass per study, filled from defaults, a TOML file and
``key=value`` overrides, checked before the run with the field's name and the reason."""
from __future__ import annotations

import dataclasses
import math
import re
import tomllib
from pathlib import Path
from typing import Any, get_args, get_origin, get_type_hints


class ParameterError(ValueError):
    """An unknown key or an invalid value, named."""


class ParameterWarning(UserWarning):
    """A valid parameter that changes what a run means (printed before the run)."""


def _convert(name: str, text: Any, kind: type) -> Any:
    options = get_args(kind)
    if get_origin(kind) is tuple:  # a fixed-length tuple: "a,b", "[a, b]" or a TOML list
        items = text if isinstance(text, (list, tuple)) else str(text).strip().strip("[]()").split(",")
        if len(items) != len(options):
            raise ParameterError(f"{name}: cannot read {text!r} as {len(options)} values ({kind})")
        return tuple(_convert(name, item.strip() if isinstance(item, str) else item, k)
                     for item, k in zip(items, options))
    if options:  # Optional[...] / unions: try each non-None type
        if text is None or (isinstance(text, str) and text.lower() in ("none", "null", "")):
            if type(None) in options:
                return None
        for k in options:
            if k is type(None):
                continue
            try:
                return _convert(name, text, k)
            except ParameterError:
                continue
        raise ParameterError(f"{name}: cannot read {text!r} as {kind}")
    try:
        if kind is bool:
            if isinstance(text, bool):
                return text
            if str(text).lower() in ("1", "true", "yes", "on"):
                return True
            if str(text).lower() in ("0", "false", "no", "off"):
                return False
            raise ValueError
        if kind in (int, float) and isinstance(text, (bool, list, dict)):
            raise ValueError  # TOML's true is not 1.0, nor a list a number
        if kind is int:
            if isinstance(text, float) and not text.is_integer():
                raise ValueError
            return int(text)
        if kind is float:
            v = float(text)
            if not math.isfinite(v):
                raise ValueError
            return v
        if kind is str:
            if not isinstance(text, (str, int, float)) or isinstance(text, bool):
                raise ValueError
            return str(text)
    except (TypeError, ValueError):
        raise ParameterError(f"{name}: cannot read {text!r} as {kind.__name__}") from None
    raise ParameterError(f"{name}: unsupported parameter type {kind}")


def resolve(cls: type, values: dict[str, Any]) -> Any:
    """An instance of the parameter dataclass ``cls`` from ``values``; unknown keys rejected."""
    hints = get_type_hints(cls)
    fields = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(values) - fields)
    if unknown:
        raise ParameterError(f"{unknown[0]}: unknown parameter of {cls.__name__} (known: {', '.join(sorted(fields))})")
    kwargs = {k: _convert(k, v, hints[k]) for k, v in values.items()}
    try:
        params = cls(**kwargs)
        check = getattr(params, "check_run", None)
        if check is not None:  # what the engine's options and the time step tell (studies.numerics)
            check()
        return params
    except ParameterError as err:
        raise named_error(err, kwargs, cls) from None
    except (ValueError, ZeroDivisionError, OverflowError) as err:  # arithmetic on a value out of any sane range
        raise named_error(err, kwargs, cls) from None


def named_error(err: Exception, given: dict[str, Any], cls: type) -> ParameterError:
    """``err`` as a ParameterError that names a field: its own where it names one, else the
    given number furthest (in orders of magnitude) from its field's default."""
    text = str(err)
    fields = {f.name: f.default for f in dataclasses.fields(cls)}
    if text.split(":", 1)[0].strip() in fields:
        return err if isinstance(err, ParameterError) else ParameterError(text)

    def distance(item: tuple[str, Any]) -> float:
        name, value = item
        default = fields[name]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return -1.0
        if not isinstance(default, (int, float)) or isinstance(default, bool) or default == 0 or value == 0:
            return 0.0
        return abs(math.log10(abs(value) / abs(default)))

    name, value = max(given.items(), key=distance, default=("parameters", None))
    return ParameterError(f"{name}: {value!r} puts the scene out of range ({type(err).__name__}: {text})")


def check_scene_types(cls: type, values: dict[str, Any]) -> None:
    """A scene file's values against the types of ``cls``'s fields (TOML has types, so a
    string for a number, a number for a flag, or a list is refused, not converted)."""
    hints = get_type_hints(cls)
    for name, value in values.items():
        kind = hints.get(name)
        if kind is None:
            continue  # an unknown key is named by resolve
        allowed = tuple(k for k in (get_args(kind) or (kind,)) if k is not type(None))
        ok = (isinstance(value, bool) if bool in allowed else
              (isinstance(value, (int, float)) and not isinstance(value, bool)) if (float in allowed or int in allowed)
              else isinstance(value, str) if str in allowed else True)
        if not ok:
            want = " or ".join(k.__name__ for k in allowed)
            raise ParameterError(f"{name}: the scene file gives {value!r} ({type(value).__name__}); write a {want}")


def parse_overrides(pairs: list[str]) -> dict[str, str]:
    """``key=value`` strings to a dict; a malformed one is named."""
    out: dict[str, str] = {}
    for pair in pairs:
        if "=" not in pair:
            raise ParameterError(f"{pair}: expected key=value")
        k, v = (part.strip() for part in pair.split("=", 1))
        if not k:
            raise ParameterError(f"{pair}: expected key=value, the key is empty")
        if k in out and out[k] != v:
            raise ParameterError(f"{k}: set twice ({out[k]!r} and {v!r}); give it once")
        out[k] = v
    return out


def read_toml(path: Path) -> tuple[str, dict[str, Any]]:
    """(study name, parameters) from a scene file with a ``study = "..."`` key."""
    path = Path(path)
    if not path.exists():
        raise ParameterError(f"{path}: no such scene file")
    if not path.is_file():
        raise ParameterError(f"{path}: not a file (a scene is a .toml file)")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError as err:
        raise ParameterError(f"{path}: not UTF-8 text ({err.reason} at byte {err.start}); TOML files are UTF-8") from None
    except OSError as err:
        raise ParameterError(f"{path}: cannot read it ({err.strerror})") from None
    except tomllib.TOMLDecodeError as err:
        raise ParameterError(f"{_toml_key(path, str(err))}{path}: not valid TOML: {err}") from None
    nested = sorted(k for k, v in data.items() if isinstance(v, dict))
    if nested:
        raise ParameterError(f"{nested[0]}: a table; a scene's parameters are plain key = value lines")
    study = data.pop("study", None)
    if not isinstance(study, str):
        raise ParameterError(f"study: the scene file {path} must name its study (study = \"dam_break\")")
    return study, data


def _toml_key(path: Path, message: str) -> str:
    """'KEY: ' of the line a TOML error points at (e.g. a key given twice), else ''."""
    match = re.search(r"line (\d+)", message)
    if not match:
        return ""
    try:
        line = path.read_text(encoding="utf-8").splitlines()[int(match.group(1)) - 1]
    except (OSError, IndexError, UnicodeDecodeError):
        return ""
    key = line.split("=", 1)[0].strip() if "=" in line else ""
    return f"{key}: " if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", key) else ""


def parse_floats(field: str, text: str, unit: str) -> tuple[float, ...]:
    """Comma-separated numbers of a string parameter (e.g. gauge positions in m, times in s)."""
    try:
        return tuple(float(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise ParameterError(f"{field}: expected comma-separated values in {unit}, got {text!r}") from None


def require(condition: bool, field: str, reason: str) -> None:
    """Raise ParameterError naming ``field`` unless ``condition``."""
    if not condition:
        raise ParameterError(f"{field}: {reason}")
