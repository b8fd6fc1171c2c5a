"""Run one scenario on SUMO: :func:`run_scenario` is a whole :class:`Simulation` run."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from patrol_sumo.run.results import RunResult
from patrol_sumo.run.setup import LANE_WIDTH, build_layout, build_plan, run_id
from patrol_sumo.run.simulation import Simulation
from patrol_sumo.scenario import Scenario
from patrol_sumo.world.gui import GuiOptions

__all__ = ["LANE_WIDTH", "RunResult", "build_layout", "build_plan", "run_id", "run_scenario"]


def run_scenario(
    scenario: Scenario,
    *,
    backend: str = "auto",
    gui: bool | GuiOptions = False,
    progress: Callable[[float], None] | None = None,
    cache_dir: Path | None = None,
    sumo_log: Path | None = None,
) -> RunResult:
    """Run ``scenario`` on SUMO from start to end.

    Args:
        scenario: The validated scenario.
        backend: ``"auto"`` (the cheaper for the run), ``"libsumo"`` or ``"traci"`` (``gui``
            forces traci); every one gives the same simulation.
        gui: Show sumo-gui (``True``, or the view's :class:`GuiOptions`).
        progress: Called with the simulation time as the run advances.
        cache_dir: Where built networks are cached.
        sumo_log: File for SUMO's own messages.

    Returns:
        The run's results.
    """
    sim = Simulation(
        scenario, backend=backend, gui=gui, progress=progress, cache_dir=cache_dir, sumo_log=sumo_log
    )
    with sim:
        return sim.run()
