"""The typed, frozen scenario a run is made from."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from patrol_sumo.dynamics import DynamicsSource, source_name
from patrol_sumo.dynamics.generated import NoDynamics
from patrol_sumo.graph.sources import SOURCES, GraphSource
from patrol_sumo.world.vehicles import VehicleSpec


@dataclass(frozen=True)
class SumoSettings:
    """How SUMO runs.

    Attributes:
        step_length: Simulation step (s).
        time_to_teleport: SUMO's jam teleport time (s); negative disables teleports.
        additional: Extra SUMO additional files (``-a``).
        route_files: Extra SUMO route files (``-r``), e.g. background traffic.
        extra_args: More SUMO command-line arguments.
    """

    step_length: float = 1.0
    time_to_teleport: float = -1.0
    additional: tuple[Path, ...] = ()
    route_files: tuple[Path, ...] = ()
    extra_args: tuple[str, ...] = ()


@dataclass(frozen=True)
class TeamSettings:
    """The patrol team.

    Attributes:
        size: Number of agents.
        starts: Start vertex per agent, or ``None`` to draw distinct starts from the run seed.
    """

    size: int = 1
    starts: tuple[int, ...] | None = None


@dataclass(frozen=True)
class Component:
    """A registered strategy or belief with its validated parameters.

    Attributes:
        name: Registry name.
        params: The component's parameter dataclass instance.
    """

    name: str
    params: Any


@dataclass(frozen=True)
class PriorSettings:
    """The belief every agent starts from (and the lazy belief keeps).

    Attributes:
        kind: ``"free-flow"``: the stop-to-stop trip time SUMO gives each edge with no dynamics
            (acceleration and braking included, whole steps); ``"nominal"``: length / speed (the
            paper's L, lower than any trip SUMO measures).
        noise: σ of a fixed multiplicative noise ``1 + σZ`` per undirected edge, shared by the team
            (the paper's noise test); 0 for none.
        noise_floor: Lowest multiplier (negative weights would break the strategies).
        noise_redraw: Draw a multiplier again instead of raising it to the floor.
    """

    kind: str = "free-flow"
    noise: float = 0.0
    noise_floor: float = 0.05
    noise_redraw: bool = False


@dataclass(frozen=True)
class CommsSettings:
    """Communication between agents.

    Attributes:
        latency: Message delivery delay (s).
        range: Largest sender-receiver distance (m, straight line between the vehicles at the send
            time) at which a message arrives; ``None`` (the TOML default, or ``inf``) is unlimited.
        loss: Probability that a broadcast is lost for every receiver (one seeded draw per broadcast).
    """

    latency: float = 0.0
    range: float | None = None
    loss: float = 0.0


@dataclass(frozen=True)
class OutputSettings:
    """What a run writes.

    Attributes:
        dir: Results root; ``results/<scenario>/<run-id>/`` goes under it (relative to the working directory).
        idleness_interval: Sampling interval of the idleness time series (s).
        plot: Also write an idleness-over-time PNG.
        record_edges: Patrol edges whose true and believed weights are recorded at every decision
            (``weights.parquet``), as ``(u, v)`` pairs; empty records none.
    """

    dir: Path = Path("results")
    idleness_interval: float = 10.0
    plot: bool = False
    record_edges: tuple[tuple[int, int], ...] = ()


@dataclass(frozen=True)
class Scenario:
    """A validated scenario.

    Attributes:
        folder: The scenario folder.
        name: Scenario name (the folder name unless set).
        description: Free text.
        duration: Simulated time T (s).
        seed: Run seed; every random draw of the run derives from it.
        graph: Where the patrol graph comes from.
        vehicle: Patrol vehicle dynamics.
        sumo: SUMO settings.
        team: Team size and starts.
        strategy: The strategy and its parameters.
        belief: The belief and its parameters.
        comms: Communication settings.
        output: Output settings.
        prior: The agents' starting belief.
        dynamics: Where the run's dynamics come from.
    """

    folder: Path
    name: str
    description: str
    duration: float
    seed: int
    graph: GraphSource
    vehicle: VehicleSpec
    sumo: SumoSettings
    team: TeamSettings
    strategy: Component
    belief: Component
    comms: CommsSettings
    output: OutputSettings
    prior: PriorSettings = PriorSettings()
    dynamics: DynamicsSource = NoDynamics()

    def replace(self, **changes: Any) -> Scenario:
        """A copy with some fields changed."""
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict of the resolved scenario (paths as strings)."""
        doc: dict[str, Any] = _jsonable(dataclasses.asdict(self))
        return doc | {
            "graph": {"source": _source_name(self.graph), **_jsonable(dataclasses.asdict(self.graph))},
            "dynamics": {
                "source": source_name(self.dynamics),
                **_jsonable(dataclasses.asdict(self.dynamics)),
            },
        }


def _source_name(source: GraphSource) -> str:
    return next(name for name, cls in SOURCES.items() if isinstance(source, cls))


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_jsonable(v) for v in x]
    if isinstance(x, Path):
        return str(x)
    return x
