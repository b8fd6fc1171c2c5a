"""One run wired together: scenario → SUMO world → agents → monitor → results."""

from patrol_sumo.run.results import RunResult, patrol_warnings, write_run
from patrol_sumo.run.runner import run_scenario
from patrol_sumo.run.setup import build_plan
from patrol_sumo.run.simulation import AgentView, Simulation

__all__ = [
    "AgentView",
    "RunResult",
    "Simulation",
    "build_plan",
    "patrol_warnings",
    "run_scenario",
    "write_run",
]
