"""Typed parameter blocks: a TOML table checked against a frozen dataclass.

Strategies and beliefs declare their parameters as a dataclass with defaults; a scenario's
``[strategy.params]`` table is checked against it here. Unknown keys and wrong types are
problems, never silently ignored.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from typing import Any, TypeVar

from patrol_sumo.errors import Problem

P = TypeVar("P")


@dataclasses.dataclass(frozen=True)
class NoParams:
    """A parameter block with no parameters."""


def _type_ok(value: Any, hint: Any) -> bool:
    origin = typing.get_origin(hint)
    if hint is float:
        return isinstance(value, int | float) and not isinstance(value, bool)
    if hint is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if hint is bool or hint is str:
        return isinstance(value, hint)
    if origin is typing.Literal:
        return value in typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        return any(_type_ok(value, arg) for arg in typing.get_args(hint))
    if hint is type(None):
        return value is None
    if origin is tuple:
        args = typing.get_args(hint)
        return isinstance(value, list | tuple) and all(_type_ok(x, args[0]) for x in value)
    return True


def describe_type(hint: Any) -> str:
    """A short description of a type hint for error messages."""
    if typing.get_origin(hint) is typing.Literal:
        return "one of " + ", ".join(repr(a) for a in typing.get_args(hint))
    if typing.get_origin(hint) is tuple:
        return f"a list of {describe_type(typing.get_args(hint)[0])}"
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        # TOML has no null: an optional parameter is one you may leave out
        kinds = [describe_type(a) for a in typing.get_args(hint) if a is not type(None)]
        return " or ".join(kinds) + (", optional" if type(None) in typing.get_args(hint) else "")
    return {float: "a number", int: "an integer", bool: "true or false", str: "a string"}.get(hint, str(hint))


def build_params(cls: type[P], raw: Any, file: str, key: str) -> tuple[P | None, list[Problem]]:
    """Check ``raw`` against dataclass ``cls`` and build it.

    Args:
        cls: A dataclass whose fields all have defaults.
        raw: The TOML table (a dict), or ``None`` for all defaults.
        file: File name for problems.
        key: Dotted key of the table for problems.

    Returns:
        The parameters (``None`` if there were problems) and the problems.
    """
    if raw is None:
        raw = {}
    if not isinstance(raw, dict):
        return None, [Problem(file, key, "expected a table of parameters")]
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    problems = []
    for name, value in raw.items():
        if name not in fields:
            known = ", ".join(sorted(fields)) or "none"
            problems.append(Problem(file, f"{key}.{name}", f"unknown parameter (known: {known})"))
        elif not _type_ok(value, hints[name]):
            problems.append(
                Problem(file, f"{key}.{name}", f"expected {describe_type(hints[name])}, got {value!r}")
            )
    if problems:
        return None, problems
    values = {k: _tuples(v) for k, v in raw.items()}
    try:
        return cls(**values), []
    except (TypeError, ValueError) as exc:
        return None, [Problem(file, key, str(exc))]


def _tuples(value: Any) -> Any:
    """TOML arrays as (nested) tuples, so parameter blocks stay immutable and hashable."""
    return tuple(_tuples(v) for v in value) if isinstance(value, list) else value


def describe_params(cls: type[Any]) -> list[tuple[str, str, Any, str]]:
    """``(name, type, default, doc)`` for each parameter, for catalogues."""
    hints = typing.get_type_hints(cls)
    docs = _attribute_docs(cls)
    out = []
    for f in dataclasses.fields(cls):
        default = f.default if f.default is not dataclasses.MISSING else None
        out.append((f.name, describe_type(hints[f.name]), default, docs.get(f.name, "")))
    return out


def _attribute_docs(cls: type[Any]) -> dict[str, str]:
    """Parse the ``Attributes:`` section of a Google-style class docstring."""
    doc = cls.__doc__ or ""
    out: dict[str, str] = {}
    in_attrs = False
    current = None
    for line in doc.splitlines():
        stripped = line.strip()
        if stripped == "Attributes:":
            in_attrs = True
            continue
        if in_attrs:
            if not stripped:
                current = None
                continue
            if ":" in stripped and not line.startswith(" " * 12):
                name, _, text = stripped.partition(":")
                current = name.strip()
                out[current] = text.strip()
            elif current:
                out[current] += " " + stripped
    return out
