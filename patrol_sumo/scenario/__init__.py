"""Scenario folders: ``scenario.toml`` validated into a frozen, typed :class:`Scenario`."""

from patrol_sumo.scenario.loader import SCENARIO_FILE, Catalog, load_scenario
from patrol_sumo.scenario.model import (
    CommsSettings,
    Component,
    OutputSettings,
    Scenario,
    SumoSettings,
    TeamSettings,
)

__all__ = [
    "SCENARIO_FILE",
    "Catalog",
    "CommsSettings",
    "Component",
    "OutputSettings",
    "Scenario",
    "SumoSettings",
    "TeamSettings",
    "load_scenario",
]
