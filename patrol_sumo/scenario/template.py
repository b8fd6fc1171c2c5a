"""A ``scenario.toml`` written from the section dataclasses' defaults (``import-map`` and friends)."""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any

from patrol_sumo.catalog import field_defaults
from patrol_sumo.scenario.model import RunSettings
from patrol_sumo.scenario.validate import DEFAULT_COMPONENTS


def _value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int | float):
        return repr(float(v)) if isinstance(v, float) else str(v)
    if isinstance(v, list | tuple):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    return json.dumps(str(v), ensure_ascii=False)  # a TOML basic string is a JSON string


def scenario_template(sections: Mapping[str, Mapping[str, Any]], comment: str = "") -> str:
    """TOML text: ``[scenario]`` with its defaults, the given sections, then strategy and belief.

    Args:
        sections: Tables to write, e.g. ``{"scenario": {"name": "diag"}, "graph": {...}}``; values
            given for ``scenario`` replace its defaults (``None`` leaves the key out).
        comment: A first comment line.
    """
    run = {k: v for k, v in field_defaults(RunSettings).items() if v is not None and v != ""}
    given = run | dict(sections.get("scenario", {}))
    tables: dict[str, dict[str, Any]] = {"scenario": {k: v for k, v in given.items() if v is not None}}
    tables |= {k: dict(v) for k, v in sections.items() if k != "scenario"}
    for kind, name in DEFAULT_COMPONENTS.items():
        tables.setdefault(kind, {"name": name})
    lines = [f"# {comment}"] if comment else []
    for name, table in tables.items():
        lines += ([""] if lines else []) + [f"[{name}]"]
        lines += [f"{k} = {_value(v)}" for k, v in table.items()]
    return "\n".join(lines) + "\n"
