"""Imports every built-in belief so that each registers itself."""

from patrol_sumo.beliefs import decay, kalman, lazy, omniscient, oracle, simple  # noqa: F401
