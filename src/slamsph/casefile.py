"""Case files: a case as TOML, read back into the case's frozen dataclass.

A case file has a top-level ``case = "name"`` key, the case's scalar fields and the tables
``[scheme]`` and ``[output]``::

    case = "dam-break"
    preset = "buchner"      # a case with presets: fields in the file override the preset's
    dx = 0.01

    [scheme]
    kernel = "wendland"

Missing fields keep their defaults. Every problem -- invalid TOML, an unknown key or table
(with the nearest valid name), a value of the wrong type, a value out of range -- raises
``ConfigError`` naming the field, the value and what is allowed, before any particle is made.
``template(name)`` is the commented file of all fields with their defaults and units, and the
run folder's ``config.toml`` (``runner.case_config_text``) loads back to an equal case object.
"""

from __future__ import annotations

import dataclasses
import difflib
import re
import tomllib
import types
import typing
from pathlib import Path

from .config import ConfigError, toml_value
from .io.toml import dumps as toml_dumps

_ANY = object()


def _type_name(hint) -> str:
    if hint is float:
        return "a number"
    if hint is int:
        return "an integer"
    if hint is bool:
        return "true or false"
    if hint is str:
        return "a string"
    origin = typing.get_origin(hint)
    if origin is tuple:
        inner = _type_name(typing.get_args(hint)[0]).split(" ", 1)[-1]
        return f"a list of {inner}s"
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_type_name(a) for a in typing.get_args(hint) if a is not type(None))
    return getattr(hint, "__name__", str(hint))


def _coerce(name: str, value, hint):
    """``value`` (as TOML gives it) converted to the field's type, or ConfigError."""
    def bad():
        return ConfigError(f"{name} = {toml_value(value)} has the wrong type: expected {_type_name(hint)}")

    if hint is bool:
        if not isinstance(value, bool):
            raise bad()
        return value
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise bad()
        try:
            return float(value)
        except OverflowError:
            raise ConfigError(f"{name} = {toml_value(value)} is too large for a float") from None
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise bad()
        return value
    if hint is str:
        if not isinstance(value, str):
            raise bad()
        return value
    origin = typing.get_origin(hint)
    if origin is tuple:
        args = typing.get_args(hint)
        if not isinstance(value, list):
            raise bad()
        inner = args[0] if args else _ANY
        if inner is _ANY:
            return tuple(value)
        return tuple(_coerce(f"{name}[{k}]", v, inner) for k, v in enumerate(value))
    if origin in (typing.Union, types.UnionType):
        options = [a for a in typing.get_args(hint) if a is not type(None)]
        for opt in options:
            try:
                return _coerce(name, value, opt)
            except ConfigError:
                continue
        raise bad()
    return value  # a type this loader does not know: the case's validate() checks it


def _suggest(key: str, allowed, prefix: str = "") -> str:
    near = difflib.get_close_matches(key, list(allowed), n=1, cutoff=0.6)
    return f"; did you mean '{prefix}{near[0]}'?" if near else ""


def _fields_from_table(cls, table: dict, prefix: str) -> dict:
    """Coerced constructor arguments of dataclass ``cls`` from a TOML table."""
    hints = typing.get_type_hints(cls)
    flds = {f.name: f for f in dataclasses.fields(cls)}
    out = {}
    for key, value in table.items():
        dotted = f"{prefix}{key}"
        if key not in flds:
            raise ConfigError(f"unknown key {dotted!r}{_suggest(key, flds, prefix)} "
                              f"(valid keys: {', '.join(flds)})")
        hint = hints[key]
        if dataclasses.is_dataclass(hint):
            if not isinstance(value, dict):
                raise ConfigError(f"{dotted} = {toml_value(value)} must be a table [{dotted}]")
            out[key] = hint(**_fields_from_table(hint, value, dotted + "."))
            continue
        if isinstance(value, dict):
            raise ConfigError(f"[{dotted}] is a table, but {dotted} is a single value "
                              f"({_type_name(hint)})")
        out[key] = _coerce(dotted, value, hint)
    return out


def case_from_dict(data: dict, *, source: str = "case file"):
    """The validated case object described by ``data`` (a parsed case file)."""
    from .cases import case_class

    if "case" not in data:
        raise ConfigError(f"{source}: missing the top-level key case = \"NAME\" "
                          f"(see 'slamsph cases')")
    name = data["case"]
    if not isinstance(name, str):
        raise ConfigError(f"case = {toml_value(name)} must be a string naming a built-in case")
    cls = case_class(name)
    fields = _fields_from_table(cls, {k: v for k, v in data.items() if k != "case"}, "")
    if hasattr(cls, "preset_fields"):
        default_preset = {f.name: f.default for f in dataclasses.fields(cls)}.get("preset")
        base = cls.preset_fields(fields.get("preset", default_preset))
        base.update(fields)
        fields = base
    try:
        case = cls(**fields)
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"{source}: {exc}") from None
    return case.validate()


def loads_case(text: str, *, source: str = "case file", preset: str | None = None):
    """Parse case-file text (TOML) into a validated case object; ``preset`` replaces the
    file's preset (the file's other fields still override the preset's values)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{source} is not valid TOML: {exc}") from None
    if preset is not None:
        data["preset"] = preset
    return case_from_dict(data, source=source)


def loads_saved_case(text: str, *, source: str = "the saved configuration"):
    """A configuration slamsph wrote (a run folder's config.toml, a checkpoint's), which names
    every field: a field it lacks was added since, and takes the value the case class's
    ``FORMER_DEFAULTS`` gives (the behaviour of the code that wrote it), not today's default."""
    from .cases import case_class

    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{source} is not valid TOML: {exc}") from None
    if isinstance(data.get("case"), str):
        try:
            cls = case_class(data["case"])
        except Exception:
            cls = None
        for key, value in getattr(cls, "FORMER_DEFAULTS", {}).items():
            data.setdefault(key, value)
    return case_from_dict(data, source=source)


def load_case_file(path: str | Path, *, preset: str | None = None):
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"case file {path} does not exist") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"case file {path} cannot be read: {exc}") from None
    return loads_case(text, source=str(path), preset=preset)


def looks_like_file(arg: str) -> bool:
    """Whether the ``run`` argument names a case file rather than a built-in case."""
    return arg.endswith(".toml") or Path(arg).is_file()


# -- documentation of the fields, from the dataclasses' docstrings ------------------------------
_DOC_LINE = re.compile(r"^(\s*)([A-Za-z_][A-Za-z0-9_]*(?:\s*,\s*[A-Za-z_][A-Za-z0-9_]*)*)\s{2,}(\S.*)$")


def field_docs(cls) -> dict[str, str]:
    """Field name -> description, from docstring lines ``name   description`` (continuation
    lines indented further), over the class and its bases (the subclass wins)."""
    docs: dict[str, str] = {}
    for klass in reversed(cls.__mro__):
        doc = klass.__dict__.get("__doc__") or ""
        current: list[str] = []
        indent = None
        for line in doc.splitlines():
            m = _DOC_LINE.match(line)
            if m and (indent is None or len(m.group(1)) <= indent):
                names = [s.strip() for s in m.group(2).split(",")]
                indent = len(m.group(1))
                current = names
                for n in names:
                    docs[n] = m.group(3).strip()
            elif current and line.strip() and indent is not None and len(line) - len(line.lstrip()) > indent:
                for n in current:
                    docs[n] += " " + line.strip()
            else:
                current = []
    return docs


def template(name: str, *, preset: str | None = None) -> str:
    """A commented case file of every field of case ``name`` with its default and units."""
    from . import __version__
    from .cases import make_case

    case = make_case(name, preset=preset)
    comments = {}
    for prefix, obj in [("", case)] + [(f.name + ".", getattr(case, f.name))
                                        for f in dataclasses.fields(case)
                                        if dataclasses.is_dataclass(getattr(case, f.name))]:
        docs = field_docs(type(obj))
        for f in dataclasses.fields(obj):
            if f.name in docs:
                comments[prefix + f.name] = docs[f.name]
    doc = (type(case).__doc__ or "").strip().splitlines()[0]
    head = [f"# slamsph {__version__} case file: {case.name} -- {doc}",
            "# Run it with: slamsph run THIS_FILE.toml [--set NAME=VALUE ...]",
            "# Lengths in m, times in s, speeds in m/s, densities in kg/m^3, pressures in Pa.",
            "# A line left out keeps its default; commented '(unset)' lines are optional."]
    if hasattr(type(case), "preset_fields"):
        head.append("# The fields below override the defaults of the preset named by 'preset'.")
    return "\n".join(head) + f'\ncase = "{case.name}"\n' + toml_dumps(case, comments=comments)

