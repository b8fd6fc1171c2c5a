"""The catalogue: which strategies and beliefs exist, and how each parameter is described.

Scenario validation checks ``[strategy.params]`` and ``[belief.params]`` against the ``Params`` of
the classes in :func:`default_catalog` (the registered strategies and beliefs, built-ins and
plug-ins), and reads their declared capabilities (``Belief.needs_future``) there; it lives
here, beside the registries rather than in ``scenario``, so that the scenario package never
imports them. ``patrol-sumo strategies|beliefs|dynamics`` print :func:`describe_params`.
"""

from __future__ import annotations

import dataclasses
import typing
from collections.abc import Mapping
from typing import Any

from patrol_sumo.params import describe_type


def default_catalog() -> Mapping[str, Mapping[str, type[Any]]]:
    """``{"strategy": {name: class}, "belief": {name: class}}`` of everything registered."""
    from patrol_sumo.beliefs import BELIEFS
    from patrol_sumo.strategies import STRATEGIES

    return {
        "strategy": dict(STRATEGIES),
        "belief": dict(BELIEFS),
    }


def describe_params(cls: type[Any]) -> list[tuple[str, str, Any, str]]:
    """``(name, type, default, doc)`` for each parameter, for catalogues."""
    hints = typing.get_type_hints(cls, include_extras=True)
    docs = _attribute_docs(cls)
    out = []
    for f in dataclasses.fields(cls):
        default = f.default if f.default is not dataclasses.MISSING else None
        out.append((f.name, describe_type(hints[f.name]), default, docs.get(f.name, "")))
    return out


def field_defaults(cls: type[Any]) -> dict[str, Any]:
    """Each field's default (fields without one are left out)."""
    out = {}
    for f in dataclasses.fields(cls):
        if f.default is not dataclasses.MISSING:
            out[f.name] = f.default
        elif f.default_factory is not dataclasses.MISSING:
            out[f.name] = f.default_factory()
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
