"""Read ``scenario.toml``: TOML into a dict, overrides applied, then :meth:`Scenario.from_dict`.

Validation itself lives with the model (:mod:`patrol_sumo.scenario.validate`), so a scenario built
in code and one read from a file meet the same rules and messages.
"""

from __future__ import annotations

import logging
import tomllib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from patrol_sumo.errors import InputError, Problem, read_text
from patrol_sumo.scenario.model import Scenario, named_where_given
from patrol_sumo.scenario.validate import SCENARIO_FILE, Catalog

log = logging.getLogger("patrol_sumo.scenario")


def _set_dotted(doc: dict[str, Any], dotted: str, value: Any) -> None:
    """Set a dotted key; ``None`` removes it (back to the default)."""
    *parents, last = dotted.split(".")
    node = doc
    for p in parents:
        node = node.setdefault(p, {})
    if value is None:
        node.pop(last, None)
    else:
        node[last] = value


def load_scenario(
    folder: Path,
    overrides: Mapping[str, Any] | None = None,
    *,
    origins: Mapping[str, tuple[str, str]] | None = None,
    catalog: Catalog | None = None,
) -> Scenario:
    """Load and validate the scenario in ``folder``.

    Args:
        folder: The scenario folder (holding ``scenario.toml``).
        overrides: Dotted keys replacing file values (``{"team.size": 4}``), validated like the file;
            a ``None`` value removes the key. Overriding ``strategy.name`` or ``belief.name`` with a
            different name drops the file's parameters for the old one.
        origins: Where each override came from, ``(file, key)`` (``("--set", "team.size")``, a
            sweep's ``("sweep.toml", "factors.team.size")``): a problem with an override's key is
            reported there, not in ``scenario.toml``. Default: ``--set`` and the key.
        catalog: Parameter classes of the strategies and beliefs (default: the registered ones).

    Returns:
        The scenario.

    Raises:
        InputError: With every problem found.
    """
    folder = Path(folder)
    file = folder / SCENARIO_FILE
    label = str(file)
    if not file.is_file():
        raise InputError(
            [Problem(label, "", f"not found: expected a scenario folder holding {SCENARIO_FILE}")]
        )
    try:
        doc = tomllib.loads(read_text(file, label))
    except tomllib.TOMLDecodeError as exc:
        raise InputError([Problem(label, "", f"not valid TOML: {exc}")]) from None
    # a new strategy/belief name or dynamics source drops the file's parameters first, so
    # parameters given with it survive
    renames = ("strategy.name", "belief.name", "dynamics.source")
    ordered = sorted((overrides or {}).items(), key=lambda kv: kv[0] not in renames)
    for dotted, value in ordered:
        section, _, key = dotted.partition(".")
        if dotted == "dynamics.source" and isinstance(doc.get("dynamics"), dict):
            old_dyn = doc["dynamics"]
            if old_dyn.get("source", "none") != value and set(old_dyn) - {"source"}:
                log.info("dynamics changed to %r: dropping the file's dynamics keys", value)
                doc["dynamics"] = {}
        if key == "name" and section in ("strategy", "belief"):
            old = doc.get(section, {}) if isinstance(doc.get(section), dict) else {}
            if old.get("name") != value and "params" in old:
                log.info("%s changed to %r: dropping the file's %s.params", section, value, section)
                del old["params"]
        _set_dotted(doc, dotted, value)

    given = dict(origins) if origins is not None else {k: ("--set", k) for k in overrides or {}}
    try:
        scenario = Scenario.from_dict(doc, folder, catalog=catalog, file=label)
    except InputError as exc:
        raise InputError([named_where_given(p, label, given) for p in exc.problems]) from None
    return scenario.replace(given=given) if given else scenario
