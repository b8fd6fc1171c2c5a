"""Batch studies: sweeps over scenario factors, run by long-lived workers, streamed to disk."""

from patrol_sumo.sweep.executors import EXECUTORS, Executor, LocalExecutor, RayExecutor
from patrol_sumo.sweep.runner import DATASET, SweepOutcome, run_sweep, sweep_folder
from patrol_sumo.sweep.spec import SweepSpec, Task, expand, load_sweep
from patrol_sumo.sweep.work import PreparedRun, prepare

__all__ = [
    "DATASET",
    "EXECUTORS",
    "Executor",
    "LocalExecutor",
    "PreparedRun",
    "RayExecutor",
    "SweepOutcome",
    "SweepSpec",
    "Task",
    "expand",
    "load_sweep",
    "prepare",
    "run_sweep",
    "sweep_folder",
]
