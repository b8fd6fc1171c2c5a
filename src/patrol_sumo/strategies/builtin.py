"""Imports every built-in strategy so that each registers itself."""

from patrol_sumo.strategies import conscientious, random_walk, sebs  # noqa: F401
