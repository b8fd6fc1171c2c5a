"""Scenario folders: ``scenario.toml`` validated into a frozen, typed :class:`Scenario`."""

from patrol_sumo.scenario.loader import load_scenario
from patrol_sumo.scenario.model import (
    CommsSettings,
    Component,
    FaultSettings,
    OutputSettings,
    Scenario,
    SumoSettings,
    TeamSettings,
)
from patrol_sumo.scenario.validate import SCENARIO_FILE, Catalog

__all__ = [
    "SCENARIO_FILE",
    "Catalog",
    "CommsSettings",
    "Component",
    "FaultSettings",
    "OutputSettings",
    "Scenario",
    "SumoSettings",
    "TeamSettings",
    "load_scenario",
]
