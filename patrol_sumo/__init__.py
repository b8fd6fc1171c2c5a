"""patrol-sumo: decentralised multi-robot patrol on the SUMO traffic simulator.

The package follows the data flow of one run: a scenario folder is validated into a
:class:`~patrol_sumo.scenario.Scenario`, its patrol graph is built into a SUMO network, a
:class:`~patrol_sumo.world.World` drives the vehicles, agents (strategy + belief + comms) choose
where to go on every arrival, and an :class:`~patrol_sumo.monitor.IdlenessMonitor` measures
ground-truth idleness into a :class:`~patrol_sumo.run.RunResult`.
"""

from importlib.metadata import PackageNotFoundError, version
from typing import TYPE_CHECKING, Any


def _version() -> str:
    try:
        return version("patrol-sumo")
    except PackageNotFoundError:  # running from a source tree that was never installed
        return "0.0.0+unknown"


# The public names load on first use, so that `import patrol_sumo` (and the CLI's --help) stays light.
_PUBLIC = {
    "AgentView": "patrol_sumo.run.simulation",
    "Diagnosis": "patrol_sumo.diagnosis",
    "InputError": "patrol_sumo.errors",
    "PlanResult": "patrol_sumo.planning.runner",
    "RunResult": "patrol_sumo.run.results",
    "Scenario": "patrol_sumo.scenario.model",
    "Simulation": "patrol_sumo.run.simulation",
    "diagnose": "patrol_sumo.diagnosis",
    "load_scenario": "patrol_sumo.scenario.loader",
    "plan": "patrol_sumo.planning.runner",
    "run_scenario": "patrol_sumo.run.runner",
    "write_run": "patrol_sumo.run.results",
}

if TYPE_CHECKING:
    __version__: str
    from patrol_sumo.diagnosis import Diagnosis, diagnose
    from patrol_sumo.errors import InputError
    from patrol_sumo.planning.runner import PlanResult, plan
    from patrol_sumo.run.results import RunResult, write_run
    from patrol_sumo.run.runner import run_scenario
    from patrol_sumo.run.simulation import AgentView, Simulation
    from patrol_sumo.scenario.loader import load_scenario
    from patrol_sumo.scenario.model import Scenario


def __getattr__(name: str) -> Any:
    if name == "__version__":  # read from the installed metadata on first use (~50 ms)
        value = _version()
        globals()["__version__"] = value
        return value
    if name in _PUBLIC:
        import importlib

        return getattr(importlib.import_module(_PUBLIC[name]), name)
    raise AttributeError(f"module 'patrol_sumo' has no attribute {name!r}")


__all__ = [
    "AgentView",
    "Diagnosis",
    "InputError",
    "PlanResult",
    "RunResult",
    "Scenario",
    "Simulation",
    "__version__",
    "diagnose",
    "load_scenario",
    "plan",
    "run_scenario",
    "write_run",
]
