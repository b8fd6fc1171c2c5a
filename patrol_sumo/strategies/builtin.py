"""Imports every built-in strategy so that each registers itself."""

from patrol_sumo.strategies import (  # noqa: F401
    cbls,
    conscientious,
    dta,
    er,
    greedy,
    heuristic,
    neural,
    random_walk,
    sebs,
)
