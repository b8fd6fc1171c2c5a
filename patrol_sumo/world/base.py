"""The world interface every backend implements, and what it reports."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass, field
from types import TracebackType
from typing import NamedTuple, Self

import numpy as np
from numpy.typing import NDArray


class Arrival(NamedTuple):
    """An agent reached the stop of the vertex it was sent to (a named tuple: one per trip).

    Attributes:
        agent: Agent index.
        vertex: The vertex reached.
        from_vertex: The vertex the trip started from.
        time: Simulation time of the arrival (s).
        departed_at: Simulation time of the dispatch that started the trip (s).
        interrupted: The trip was broken off (a breakdown) and resumed: its time is no measurement.
    """

    agent: int
    vertex: int
    from_vertex: int
    time: float
    departed_at: float
    interrupted: bool = False

    @property
    def trip_time(self) -> float:
        """Measured trip time: arrival time minus dispatch time (s)."""
        return self.time - self.departed_at


@dataclass(frozen=True)
class PatrolFigures:
    """What SUMO measured of one patrol vehicle over the run (its tripinfo and emissions devices).

    Attributes:
        distance: Distance driven (m).
        waiting_time: Time stopped in traffic or at lights, not at its own stops (s).
        co2: CO2 emitted (g; SUMO's default emission model for the vehicle's class).
        fuel: Fuel used (g).
    """

    distance: float
    waiting_time: float
    co2: float
    fuel: float


@dataclass
class WorldStats:
    """Counts of things that went wrong in the simulator, and what it measured of the traffic.

    Attributes:
        teleports: Teleports of any vehicle.
        patrol_teleports: Teleports of patrol vehicles (each is also logged as a warning).
        agent_teleports: Per agent, how often its vehicle teleported.
        collisions: Vehicles involved in collisions (a collision of two vehicles counts 2).
        patrol_reinserted: Patrol vehicles that left the network and were put back.
        lost: Agents whose vehicle left the network and could not be put back, with the time.
        steps: Simulation steps taken.
        speed_edits: Road speed changes the dynamics made.
        speed_calls: Road speeds actually written to SUMO: fewer than ``speed_edits`` where only
            the roads a vehicle is about to drive need their current speed (see ``SumoWorld``).
        traffic_departed: Vehicles other than the patrol that entered the network.
        traffic_arrived: Vehicles other than the patrol that reached their destination.
        traffic_travel_time: Summed travel time of those that arrived (s).
        insertion_wait: Per agent, seconds its vehicle waited to be let onto a road (jams) beyond
            SUMO's one insertion step.
        patrol: Per agent, what SUMO measured of its vehicle (filled when the world closes).
    """

    teleports: int = 0
    patrol_teleports: int = 0
    agent_teleports: dict[int, int] = field(default_factory=dict)
    collisions: int = 0
    patrol_reinserted: int = 0
    steps: int = 0
    speed_edits: int = 0
    speed_calls: int = 0
    lost: dict[int, float] = field(default_factory=dict)
    traffic_departed: int = 0
    traffic_arrived: int = 0
    traffic_travel_time: float = 0.0
    insertion_wait: dict[int, float] = field(default_factory=dict)
    patrol: dict[int, PatrolFigures] = field(default_factory=dict)


class World(ABC):
    """A world that moves agents between patrol vertices and reports their arrivals.

    Lifecycle: :meth:`start` places agent ``i`` at ``starts[i]`` at time 0; the run then calls
    :meth:`dispatch` for each agent and loops on :meth:`advance`, dispatching every agent that
    arrived; :meth:`close` ends the simulation (also on errors; use the world as a context manager).
    """

    @abstractmethod
    def start(self, starts: Sequence[int]) -> None:
        """Start the simulation with agent ``i`` standing at vertex ``starts[i]``."""

    @abstractmethod
    def dispatch(self, agent: int, vertex: int) -> None:
        """Send ``agent`` from where it stands to ``vertex`` (which must differ from it)."""

    @abstractmethod
    def advance(self, until: float) -> list[Arrival]:
        """Advance until at least one agent arrives or the time reaches ``until``.

        Returns:
            The arrivals of the last step, ordered by agent index (empty if ``until`` was reached).
        """

    @abstractmethod
    def remove(self, agent: int) -> None:
        """Take ``agent``'s vehicle off the network where it is (a breakdown); its trip is held."""

    @abstractmethod
    def restore(self, agent: int) -> None:
        """Put a removed vehicle back where it was; it goes on to its target (an interrupted trip)."""

    @abstractmethod
    def apply_speed_factors(self, factors: NDArray[np.float64]) -> None:
        """Set every patrol edge's speed to nominal × factor (``factors`` in the graph's edge order).

        Only edges whose speed changes are edited; the new speeds hold from the next step on.
        """

    @abstractmethod
    def apply_road_factors(self, roads: tuple[str, ...], factors: NDArray[np.float64]) -> None:
        """Set simulator roads' speeds to nominal × factor (roads of a real network, by id)."""

    @abstractmethod
    def current_edge_times(self) -> NDArray[np.float64]:
        """The simulator's current travel-time estimate of every patrol edge (graph edge order, s).

        Free-flow trip time plus the delay the simulator sees on the edge's roads now (traffic),
        each road's delay capped at 9× its free-flow time (a standing queue reads as infinite).
        """

    @abstractmethod
    def agent_positions(self) -> NDArray[np.float64]:
        """Where every agent is now, ``(n_agents, 2)`` in metres (its vertex if it is not driving)."""

    @property
    @abstractmethod
    def time(self) -> float:
        """Current time of the run (s since its begin; SUMO's clock is the begin plus this)."""

    @property
    @abstractmethod
    def stats(self) -> WorldStats:
        """Counts of teleports, collisions and recoveries so far."""

    @abstractmethod
    def close(self) -> None:
        """End the simulation; safe to call twice."""

    def next_view(self) -> float:
        """When a live view next wants :meth:`show` (``inf``: there is no view)."""
        return float("inf")

    def show(self, idleness: NDArray[np.float64]) -> None:  # noqa: B027 (optional hook)
        """Show the ground-truth idleness of every vertex now in a live view, if there is one."""

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()
