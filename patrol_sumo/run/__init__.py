"""One run wired together: scenario → SUMO world → agents → monitor → results."""

from patrol_sumo.run.results import write_run
from patrol_sumo.run.runner import RunResult, catalog, run_scenario

__all__ = ["RunResult", "catalog", "run_scenario", "write_run"]
