"""A run's ``config.json`` (the resolved scenario) back into a :class:`Scenario`, to run it again."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from patrol_sumo.errors import InputError, Problem, read_text
from patrol_sumo.scenario.model import Scenario
from patrol_sumo.scenario.validate import PRIOR_KEYS, Catalog


def _given(table: dict[str, Any]) -> dict[str, Any]:
    """The keys that have a value (``None`` in a config is a default left unset)."""
    return {k: v for k, v in table.items() if v is not None}


def scenario_dict_from_config(config: dict[str, Any]) -> dict[str, Any]:
    """The ``scenario.toml``-shaped dict of a run's ``config.json`` (see :meth:`Scenario.to_dict`)."""
    vehicle = dict(config["vehicle"])
    kind = vehicle.pop("kind")
    belief = {"name": config["belief"]["name"], "params": config["belief"]["params"]}
    belief |= {toml: config["prior"][key] for toml, key in PRIOR_KEYS.items()}
    faults = [_given(f) for f in config.get("faults", [])]
    return {
        "scenario": {
            "name": config["name"],
            "description": config["description"],
            "duration": config["duration"],
            "seed": config["seed"],
            "begin": config.get("begin", 0.0),
        },
        "graph": _given(config["graph"]),
        "vehicle": {"type": kind, **vehicle},
        "sumo": config["sumo"],
        "team": _given(config["team"]),
        "strategy": {"name": config["strategy"]["name"], "params": config["strategy"]["params"]},
        "belief": belief,
        "comms": _given(config["comms"]),
        "output": config["output"],
        "dynamics": _given(config["dynamics"]),
        **({"faults": faults} if faults else {}),
    }


def load_run_scenario(run_dir: Path, catalog: Catalog | None = None) -> Scenario:
    """The scenario a finished run used, from its ``config.json``.

    Raises:
        InputError: If the folder is not a run's, or its inputs (maps, tables) are gone.
    """
    file = run_dir / "config.json"
    if not file.is_file():
        raise InputError([Problem(str(run_dir), "", "expected a run folder holding config.json")])
    manifest = run_dir / "manifest.json"
    missing: InputError | None = None
    if manifest.is_file():  # the plug-ins the run was made with, before its names are read
        from patrol_sumo.plugins import import_recorded

        try:
            recorded = json.loads(read_text(manifest)).get("plugins", [])
        except json.JSONDecodeError:
            recorded = []
        try:
            import_recorded(recorded, run_dir, str(manifest))
        except InputError as exc:  # the reason, if the names it registers are not known otherwise (--plugin)
            missing = exc
    try:
        config = json.loads(read_text(file))
        data = scenario_dict_from_config(config)
    except (json.JSONDecodeError, KeyError, TypeError, AttributeError) as exc:
        raise InputError(
            [Problem(str(file), "", f"not a run's config ({type(exc).__name__}: {exc})")]
        ) from None
    try:
        return Scenario.from_dict(data, Path(config.get("folder", run_dir)), catalog=catalog, file=str(file))
    except InputError:
        if missing is not None:
            raise missing from None
        raise
