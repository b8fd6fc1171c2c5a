"""The parameter catalogue of the registered strategies and beliefs (built-ins and plug-ins).

Scenario validation checks ``[strategy.params]`` and ``[belief.params]`` against it; it lives here,
beside the registries rather than in ``scenario``, so that the scenario package never imports them.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any


def default_catalog() -> Mapping[str, Mapping[str, type[Any]]]:
    """``{"strategy": {name: Params}, "belief": {name: Params}}`` of everything registered."""
    from patrol_sumo.beliefs import BELIEFS
    from patrol_sumo.strategies import STRATEGIES

    return {
        "strategy": {name: cls.Params for name, cls in STRATEGIES},
        "belief": {name: cls.Params for name, cls in BELIEFS},
    }
