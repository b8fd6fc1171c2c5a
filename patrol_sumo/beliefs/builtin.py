"""Imports every built-in belief so that each registers itself."""

from patrol_sumo.beliefs import decay, lazy, omniscient, simple  # noqa: F401
