"""patrol-sumo: decentralised multi-robot patrol on the SUMO traffic simulator.

The package follows the data flow of one run: a scenario folder is validated into a
:class:`~patrol_sumo.scenario.Scenario`, its patrol graph is built into a SUMO network, a
:class:`~patrol_sumo.world.World` drives the vehicles, agents (strategy + belief + comms) choose
where to go on every arrival, and an :class:`~patrol_sumo.monitor.IdlenessMonitor` measures
ground-truth idleness into a :class:`~patrol_sumo.run.RunResult`.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("patrol-sumo")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
