"""The contract of a dynamics source, and the registry that finds sources by name.

A source is a frozen dataclass of its parameters (validated like strategy parameters, documented
in its ``Attributes:``) with a ``build`` method that turns it into a :class:`DynamicsPlan` for one
run. Built-in sources register with ``@DYNAMICS.register(name)``; plug-ins through the entry-point
group ``patrol_sumo.dynamics``.
"""

from __future__ import annotations

import dataclasses
from abc import ABC, abstractmethod
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, ClassVar

from patrol_sumo.dynamics.profile import SpeedProfile
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.registry import Registry

if TYPE_CHECKING:
    from patrol_sumo.dynamics.road_fit import RoadFit
    from patrol_sumo.graph.road_net import RoadNetwork
    from patrol_sumo.travel.table import TravelTimeTable


@dataclass(frozen=True)
class BuildContext:
    """What a source needs to build a run's dynamics.

    Attributes:
        graph: The patrol graph.
        duration: The run's horizon (s).
        seed: The run seed (a profile's seed defaults to it).
        net_file: The SUMO network.
        cache_dir: Cache root for generated files.
        vehicle: ``(max speed, accel, decel)`` of the patrol vehicle, to match trip times exactly.
        road: The road-network binding (routes and stops) when patrol edges are routed over roads.
        free_flow_trips: Measured free-flow stop-to-stop trip time per patrol edge on that network.
        begin: SUMO's clock at the run's t = 0 (s since midnight). A source whose times are times
            of day (``clock_times``) builds them on that clock, and the run sees them from ``begin``.
    """

    graph: PatrolGraph
    duration: float
    seed: int
    net_file: Path | None = None
    cache_dir: Path | None = None
    vehicle: tuple[float, float, float] | None = None
    road: RoadNetwork | None = None
    free_flow_trips: dict[tuple[int, int], float] | None = None
    begin: float = 0.0


@dataclass(frozen=True)
class DynamicsPlan:
    """A run's dynamics.

    Attributes:
        profile: Speed factors to apply as SUMO speed edits, or ``None``.
        route_files: Background traffic for SUMO (``-r``).
        traffic: Whether congestion comes from SUMO traffic (the omniscient belief then reads SUMO's
            current edge travel times).
        truth_window: Averaging time constant for those readings (s).
        road_fit: Per-road speed factors to apply instead of ``profile`` (whose per-patrol-edge
            factors then only describe the truth), on a real road network.
        table: The travel-time table the profile was made from, for table sources.
    """

    profile: SpeedProfile | None = None
    route_files: tuple[Path, ...] = ()
    traffic: bool = False
    truth_window: float = 60.0
    road_fit: RoadFit | None = None
    table: TravelTimeTable | None = None

    def from_clock(self, begin: float) -> DynamicsPlan:
        """This plan's profile and fit, built on SUMO's clock, as a run that begins at ``begin`` sees them."""
        if not begin or self.profile is None:
            return self
        k = self.profile.slot(begin)
        fit = self.road_fit.window(k, begin) if self.road_fit is not None else None
        return dataclasses.replace(self, profile=self.profile.window(begin), road_fit=fit)


@dataclass(frozen=True)
class DynamicsSource(ABC):
    """Base of the sources; ``summary`` is the catalogue line."""

    summary: ClassVar[str] = ""
    #: Whether the run's speeds are known in advance (a profile), so an oracle can look ahead.
    future_known: ClassVar[bool] = True
    #: Whether the profile's times are times of day (SUMO's clock) rather than the run's own times:
    #: a run beginning at 07:00 then sees the profile from 07:00 on.
    clock_times: ClassVar[bool] = False

    def __post_init__(self) -> None:
        # a source built in code may be handed strings where paths are declared
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if f.type in ("Path", Path) and isinstance(value, str):
                object.__setattr__(self, f.name, Path(value))
            elif f.type in ("tuple[Path, ...]",) and any(isinstance(v, str) for v in value):
                object.__setattr__(self, f.name, tuple(Path(v) for v in value))
        later = getattr(super(), "__post_init__", None)  # a parameter mixin's own checks
        if later is not None:
            later()

    def check(self, ctx: BuildContext) -> None:  # noqa: B027 (optional: most sources read no file)
        """Open and check every file the source reads against the graph; raise :class:`InputError`.

        Called by validation (``validate``, ``run`` and ``sweep`` before any run) with the patrol
        graph, the duration and the seed only, so it must not need SUMO. Sources that read no file
        need nothing here.
        """

    @abstractmethod
    def build(self, ctx: BuildContext) -> DynamicsPlan:
        """The dynamics of one run."""


#: Dynamics sources by the name a scenario's ``[dynamics] source`` uses.
DYNAMICS: Registry[DynamicsSource] = Registry(
    "dynamics source", "patrol_sumo.dynamics", "patrol_sumo.dynamics.builtin"
)


def source_name(source: DynamicsSource) -> str:
    """The registry name of ``source``."""
    return next(name for name, cls in DYNAMICS if type(source) is cls)


def undirected_edges(graph: PatrolGraph) -> list[tuple[int, int]]:
    """Each edge once, as ``(min, max)``, sorted (synthetic profiles draw one stream per pair)."""
    return sorted({(min(u, v), max(u, v)) for u, v in graph.edges})
