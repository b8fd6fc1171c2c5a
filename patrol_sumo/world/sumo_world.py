"""The SUMO world: patrol vehicles that stop at every vertex they are sent to.

Each vehicle always has a pending stop at its target, so it never runs off its route. Arrivals
come from one subscription on the simulation domain per step (stop starts, plus teleports,
collisions and vehicles that left the network), never from polling vehicles.
"""

from __future__ import annotations

import contextlib
import functools
import logging
import math
import tempfile
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.errors import SimulationError
from patrol_sumo.sumo_env import sumo_binary
from patrol_sumo.world.base import Arrival, PatrolFigures, World, WorldStats
from patrol_sumo.world.connection import SumoConnection, SumoStartError
from patrol_sumo.world.gui import GuiOptions, GuiView, default_scale, slowed_roads, view_settings
from patrol_sumo.world.layout import Layout, Trip
from patrol_sumo.world.vehicles import VehicleSpec

log = logging.getLogger("patrol_sumo.world.sumo")

VTYPE = "patrol"
#: The simulation's variables read each step, by their names in the backend's constants (libsumo's
#: or traci's: the same values; a traci run need not load libsumo), in the order ``advance`` unpacks them.
_SUBSCRIBED = (
    "VAR_TIME",  # with the step's reply: under traci, no round trip of its own
    "VAR_STOP_STARTING_VEHICLES_IDS",
    "VAR_TELEPORT_STARTING_VEHICLES_IDS",
    "VAR_TELEPORT_ENDING_VEHICLES_IDS",
    "VAR_COLLIDING_VEHICLES_IDS",
    "VAR_ARRIVED_VEHICLES_IDS",
    "VAR_DEPARTED_VEHICLES_IDS",
)
#: SUMO options that say where trip records go; a user who sets them gets our patrol figures from them.
_TRIPINFO = "--tripinfo-output"
# tab10: one colour per agent in sumo-gui
_PALETTE = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
    (188, 189, 34),
    (23, 190, 207),
]


@dataclass(frozen=True)
class SumoOptions:
    """How SUMO is run.

    Attributes:
        step_length: Simulation step (s).
        seed: SUMO's random seed.
        backend: ``"libsumo"`` or ``"traci"``.
        gui: Run sumo-gui (needs traci).
        time_to_teleport: SUMO's jam teleport time (s); negative disables teleports.
        collision_action: SUMO's ``--collision.action`` (``None``: leave it to SUMO, or to a
            configuration among ``extra_args``).
        extra_args: More SUMO command-line arguments.
        log_file: Where SUMO writes its messages (none if ``None``).
        speed_headroom: Patrol vehicles may drive this many times their nominal maximum speed where
            a speed factor above 1 raises an edge's limit (1: never faster than nominal).
        view: How sumo-gui shows the patrol (with ``gui``; default :class:`GuiOptions`).
        other_vehicles: Whether vehicles other than the patrol may drive (route or additional files,
            extra arguments): every road's speed then matters. Without them a speed change is
            written to SUMO only for roads on a patrol vehicle's current route, the others when a
            route first includes them (the same simulation: an empty road's speed moves nobody).
        begin: SUMO's clock at the run's time 0 (s since midnight; SUMO's ``--begin``).
        fleet_figures: Equip the patrol vehicles with SUMO's trip-info and emission devices, whose
            records give each one's distance, waiting time, CO2 and fuel (a little work every step).
    """

    step_length: float = 1.0
    seed: int = 1
    backend: str = "libsumo"
    gui: bool = False
    time_to_teleport: float = -1.0
    collision_action: str | None = "warn"
    extra_args: tuple[str, ...] = ()
    log_file: Path | None = None
    speed_headroom: float = 1.0
    view: GuiOptions | None = None
    other_vehicles: bool = True
    begin: float = 0.0
    fleet_figures: bool = False


@dataclass
class _EdgeMap:
    """Which SUMO roads each patrol edge drives on, their nominal speeds and the speeds applied."""

    roads: list[str]
    names: NDArray[np.object_]  # the roads as an array, to pick the changed ones at once
    owner: NDArray[np.int64]  # per (patrol edge, road) pair: the road's index
    patrol: NDArray[np.int64]  # per pair: the patrol edge's index
    count: NDArray[np.float64]  # patrol edges per road
    base_speed: NDArray[np.float64]
    length: NDArray[np.float64]
    applied: NDArray[np.float64]  # the speeds the dynamics set (each road has it while it is used)
    cruise: NDArray[np.float64]  # per patrol edge: nominal cruise time of its roads
    index: dict[str, int] = field(default_factory=dict)  # road -> row
    users: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, dtype=np.int64))  # routes on it
    stale: NDArray[np.bool_] = field(default_factory=lambda: np.zeros(0, dtype=bool))  # SUMO lacks applied
    one_to_one: bool = False  # pair i is road i of patrol edge i

    @classmethod
    def build(cls, layout: Layout, api: Any) -> _EdgeMap:
        index: dict[str, int] = {}
        owner, patrol = [], []
        for i, (u, v) in enumerate(layout.graph.edges):
            for road in layout.sumo_edges(u, v):
                owner.append(index.setdefault(road, len(index)))
                patrol.append(i)
        roads = list(index)
        base = np.array([api.lane.getMaxSpeed(f"{r}_0") for r in roads])
        length = np.array([api.lane.getLength(f"{r}_0") for r in roads])
        o, p = np.array(owner, dtype=np.int64), np.array(patrol, dtype=np.int64)
        cruise = np.asarray(
            np.bincount(p, weights=(length / base)[o], minlength=len(layout.graph.edges)), dtype=float
        )
        return cls(
            roads=roads,
            names=np.array(roads, dtype=object),
            owner=o,
            patrol=p,
            count=np.bincount(o, minlength=len(roads)).astype(float),
            base_speed=base,
            length=length,
            applied=base.copy(),
            cruise=cruise,
            index=index,
            users=np.zeros(len(roads), dtype=np.int64),
            stale=np.zeros(len(roads), dtype=bool),
            one_to_one=bool(
                len(roads) == len(o) and np.array_equal(o, np.arange(len(o))) and np.array_equal(p, o)
            ),
        )

    def rows(self, edges: Sequence[str]) -> NDArray[np.int64]:
        """The rows of the roads among ``edges`` (each once; roads no patrol edge uses are left out)."""
        index = self.index
        return np.unique(np.array([index[r] for r in edges if r in index], dtype=np.int64))

    def slowdown(self, n_edges: int) -> NDArray[np.float64]:
        """Per patrol edge, cruise time at the applied speeds over cruise time at nominal (1 = nominal)."""
        slowed = np.bincount(self.patrol, weights=(self.length / self.applied)[self.owner], minlength=n_edges)
        return np.asarray(slowed / np.where(self.cruise > 0, self.cruise, 1.0))


@dataclass
class _Vehicle:
    vid: str
    at: int
    target: int | None = None
    edge: str = ""
    dispatched_at: float = 0.0
    trip: Trip | None = field(default=None, repr=False)
    down: tuple[tuple[str, ...], float] | None = None  # removed: (rest of its route, lane position)
    interrupted: bool = False  # the trip under way was broken off and resumed
    back_at: float | None = None  # re-inserted at this time; must be on the road within a few steps
    lost: bool = False
    route: tuple[str, ...] = ()  # the roads of its current route (it may drive on them)
    added_at: float | None = None  # handed to SUMO then, not yet on the road


def _sumo_calls(method: Callable[..., Any]) -> Callable[..., Any]:
    """``method`` of the world, with SUMO gone away (crashed, killed, its window closed) as one line.

    Its exception would otherwise surface from whichever call first noticed it.
    """

    @functools.wraps(method)
    def calling(self: SumoWorld, *args: Any, **kwargs: Any) -> Any:
        try:
            return method(self, *args, **kwargs)
        except SimulationError:
            raise
        except Exception as exc:
            conn = self._conn
            if conn is None or not isinstance(exc, conn.gone):
                raise
            said = conn.said()
            raise SimulationError(
                f"SUMO stopped at t = {self._time:g} s: {exc}" + (f" (SUMO said: {said})" if said else "")
            ) from None

    return calling


#: How long a re-inserted patrol vehicle may wait to get back on the road before it counts as lost (s).
REINSERT_PATIENCE = 120.0


class SumoWorld(World):
    """A :class:`World` in SUMO over libsumo (default) or traci (``gui=True`` needs it).

    Args:
        layout: Where vertices are on the network and how to drive between them.
        vehicle: Patrol vehicle dynamics.
        options: SUMO options.
    """

    def __init__(self, layout: Layout, vehicle: VehicleSpec, options: SumoOptions) -> None:
        if options.gui and options.backend != "traci":
            raise ValueError("sumo-gui needs the traci backend")
        self.layout = layout
        self.vehicle = vehicle
        self.options = options
        self._conn: SumoConnection | None = None
        self._vars: tuple[int, ...] = ()  # the subscribed variables' ids (the backend's constants)
        self._vehicles: list[_Vehicle] = []
        self._by_id: dict[str, int] = {}
        self._stats = WorldStats()
        self._time = 0.0
        self._positions: tuple[float, NDArray[np.float64]] | None = None  # (time, positions) cache
        self._edges: _EdgeMap | None = None
        self._edge_times: tuple[float, NDArray[np.float64]] | None = None
        self._routes: dict[tuple[str, ...], str] = {}  # SUMO route id of every trip's edges, added once
        self._trips: dict[tuple[str, int, int], tuple[Trip, str]] = {}
        self._pending = False  # vehicles were put back and are not yet seen on the road
        self._view: GuiView | None = None
        self._view_options = options.view or GuiOptions()  # used only with gui
        self._road_rows: tuple[tuple[str, ...], NDArray[np.int64]] | None = None  # apply_road_factors' rows
        self._route_rows: dict[tuple[str, ...], NDArray[np.int64]] = {}
        # speed changes wait for a road to be on a route (exact only when nobody else drives, and
        # while routes are the layout's)
        self._defer_speeds = not (options.gui or options.other_vehicles or vehicle.routing == "fastest")
        self._fastest = vehicle.routing == "fastest"
        self._settings_dir: tempfile.TemporaryDirectory[str] | None = None
        self._next_view = math.inf
        self._background: dict[str, float] = {}  # other vehicles on the road: id -> departure time
        self._teleporting: set[str] = set()  # other vehicles in a teleport now

    # --- lifecycle -----------------------------------------------------------------------
    def command(self) -> list[str]:
        """The SUMO command line this world starts."""
        o = self.options
        cmd = [
            str(sumo_binary("sumo-gui" if o.gui else "sumo")),
            "-n",
            str(self.layout.net_file),
            *(["--begin", f"{o.begin:g}"] if o.begin else []),
            "--step-length",
            f"{o.step_length:g}",
            "--seed",
            str(o.seed),
            "--time-to-teleport",
            f"{o.time_to_teleport:g}",
            *(["--collision.action", o.collision_action] if o.collision_action is not None else []),
            "--no-step-log",
            "true",
            "--duration-log.disable",
            "true",
        ]
        if o.log_file is not None:
            cmd += ["--log", str(o.log_file)]
        else:
            cmd += ["--no-warnings", "true"]
        if o.gui:
            cmd += ["--delay", f"{self._view_options.delay_ms:g}", "--quit-on-end", "true"]
            cmd += ["--window-size", "1280,900", "--gui-settings-file", str(self._settings_file())]
            if self._view_options.start:
                cmd += ["--start", "true"]
        return cmd + self._tripinfo_args() + list(o.extra_args)

    def _tripinfo_args(self) -> list[str]:
        """SUMO's trip records of the patrol vehicles (distance, waiting, emissions), unfinished ones too.

        Only the patrol vehicles carry the devices (their type says so; everybody else's chance is
        0), unless the user's own options ask SUMO for trip records: those then hold ours too.
        """
        extra = self.options.extra_args
        if not self.options.fleet_figures:
            return []
        if _TRIPINFO in extra:
            unfinished = "--tripinfo-output.write-unfinished"
            return [] if unfinished in extra else [unfinished, "true"]
        # only the patrol's type carries the devices, unless the user's options equip others
        devices = [
            arg
            for device in ("tripinfo", "emissions")
            if f"--device.{device}.probability" not in extra
            for arg in (f"--device.{device}.probability", "0")
        ]
        return [_TRIPINFO, str(self._tripinfo_file()), "--tripinfo-output.write-unfinished", "true", *devices]

    def _tripinfo_file(self) -> Path | None:
        """Where SUMO writes the patrol vehicles' trip records (the user's file, if they asked for one)."""
        extra = self.options.extra_args
        if not self.options.fleet_figures:
            return None
        if _TRIPINFO in extra:
            return Path(extra[extra.index(_TRIPINFO) + 1])
        return Path(self._work_dir()) / "patrol.tripinfo.xml"

    def _work_dir(self) -> str:
        """A folder of this world's own (sumo-gui's settings, SUMO's trip records), removed on close."""
        if self._settings_dir is None:
            self._settings_dir = tempfile.TemporaryDirectory(prefix="patrol-sumo-")
        return self._settings_dir.name

    def _settings_file(self) -> Path:
        """sumo-gui's settings for this network (vehicle size, labels), written once per world."""
        path = Path(self._work_dir()) / "view.xml"
        if not path.exists():
            xmin, ymin, xmax, ymax = GuiView.area(self.layout.graph)
            extent = max(xmax - xmin, ymax - ymin)
            path.write_text(view_settings(extent, self.vehicle.length, self._view_options.delay_ms))
        return path

    def start(self, starts: Sequence[int]) -> None:  # noqa: D102
        if self._conn is not None:
            raise SimulationError("world already started")
        for v in starts:
            if not 0 <= v < self.layout.graph.n:
                raise ValueError(f"start vertex {v} is not in the graph")
        conn = self._conn = SumoConnection.open(self.command(), self.options.backend)
        try:
            api = conn.api
            self._define_vtype(api)
            self._vars = tuple(getattr(conn.constants, name) for name in _SUBSCRIBED)
            api.simulation.subscribe(list(self._vars))
            self._vehicles = [_Vehicle(f"patrol{i}", at=v) for i, v in enumerate(starts)]
            self._by_id = {veh.vid: i for i, veh in enumerate(self._vehicles)}
            self._time = float(api.simulation.getTime()) - self.options.begin
            if self.options.gui:
                self._open_view(api, len(starts))
        except conn.gone as exc:
            # traci connects before SUMO has read its route files; a file it then rejects ends
            # the process at the first command, which is SUMO refusing to start as libsumo reports it
            said = conn.stderr_text()
            self.close()
            raise SumoStartError(str(exc), said) from None
        except Exception:
            self.close()
            raise

    def _define_vtype(self, api: Any) -> None:
        vt = api.vehicletype
        s = self.vehicle
        vt.copy("DEFAULT_VEHTYPE", VTYPE)
        vt.setMaxSpeed(VTYPE, s.max_speed * max(self.options.speed_headroom, 1.0))
        vt.setAccel(VTYPE, s.accel)
        vt.setDecel(VTYPE, s.decel)
        vt.setLength(VTYPE, s.length)
        vt.setMinGap(VTYPE, s.min_gap)
        vt.setWidth(VTYPE, s.width)
        vt.setImperfection(VTYPE, 0.0)  # sigma = 0: no random dawdling
        vt.setSpeedDeviation(VTYPE, 0.0)
        if s.vclass != "passenger":  # the default type's class
            vt.setVehicleClass(VTYPE, s.vclass)
        for device in ("tripinfo", "emissions") if self.options.fleet_figures else ():
            vt.setParameter(VTYPE, f"has.{device}.device", "true")  # for the patrol vehicles only

    def _open_view(self, api: Any, agents: int) -> None:
        view = self._view_options
        free_flow = self.layout.free_flow_times(self.vehicle, self.options.step_length)
        scale = view.idleness_scale or default_scale(self.layout.graph, free_flow, agents)
        self._view = GuiView(api, self.layout.graph, scale, view, self.options.begin)
        self._view.setup()
        self._next_view = 0.0

    # --- the live view (sumo-gui only) ---------------------------------------------------------
    def next_view(self) -> float:  # noqa: D102
        if self._view is None:
            return math.inf
        return min(self._next_view, self._view.next_screenshot())

    def show(self, idleness: NDArray[np.float64]) -> None:  # noqa: D102
        if self._view is None:
            return
        self._view.show(self._time, idleness)
        self._view.take_due_screenshots(self._time)
        step = self._view_options.refresh
        self._next_view = (math.floor(self._time / step + 1e-9) + 1) * step

    def vertex_colours(self) -> list[tuple[int, ...]]:
        """The colour sumo-gui draws each vertex in now (RGBA, read back over TraCI; sumo-gui only)."""
        if self._view is None:
            raise SimulationError("no live view: vertex colours exist only with gui")
        return [tuple(self._api.poi.getColor(f"vertex{v}")) for v in self.layout.graph.vertices]

    @property
    def screenshots(self) -> list[Path]:
        """Screenshots taken so far (sumo-gui only)."""
        return list(self._view.screenshots) if self._view is not None else []

    def close(self) -> None:  # noqa: D102
        if self._conn is not None:
            self._conn.close()  # SUMO writes its trip records now
            self._conn = None
            self._read_patrol_figures()
        if self._settings_dir is not None:
            self._settings_dir.cleanup()
            self._settings_dir = None

    # --- driving -------------------------------------------------------------------------
    @property
    def _api(self) -> Any:
        if self._conn is None:
            raise SimulationError("world is not started")
        return self._conn.api

    @_sumo_calls
    def dispatch(self, agent: int, vertex: int) -> None:  # noqa: D102
        veh = self._vehicles[agent]
        if vertex == veh.at:
            raise ValueError(f"agent {agent} is already at vertex {vertex}")
        v = self._api.vehicle
        if veh.edge == "":  # not inserted yet: it appears at its start vertex
            trip = self.layout.first_trip(veh.at, vertex)
            self._insert(veh, f"{veh.vid}_start", trip.edges, f"{trip.depart_pos:.3f}", trip.depart_lane)
            if self.options.gui:
                v.setColor(veh.vid, (*_PALETTE[agent % len(_PALETTE)], 255))
        else:
            key = (veh.edge, veh.at, vertex)
            known = self._trips.get(key)
            if known is None:  # the layout's routes never change within a run
                trip = self.layout.trip(veh.edge, veh.at, vertex)
                known = self._trips[key] = (trip, self._route_id(trip.edges))
            trip = known[0]
            self._reroute(veh, trip.edges, known[1])
        self._stop_at(veh, trip)
        if self._fastest:  # to the same stop by the roads that are fastest now (speeds not deferred)
            v.rerouteTraveltime(veh.vid, True)
        veh.target = vertex
        veh.trip = trip
        veh.dispatched_at = self._time

    def _route_id(self, edges: tuple[str, ...]) -> str:
        rid = self._routes.get(edges)
        if rid is None:
            rid = self._routes[edges] = f"trip{len(self._routes)}"
            self._api.route.add(rid, list(edges))
        return rid

    def _insert(self, veh: _Vehicle, route_id: str, edges: Sequence[str], depart_pos: str, lane: int) -> None:
        """Add ``veh`` to the network now, at rest on lane ``lane`` of ``edges[0]`` at ``depart_pos``.

        SUMO lets it onto the road at the next step, or later if the road is jammed (the wait is
        counted when it departs).
        """
        self._account(veh, tuple(edges))
        self._api.route.add(route_id, list(edges))
        self._api.vehicle.add(
            veh.vid,
            route_id,
            typeID=VTYPE,
            depart="now",
            departPos=depart_pos,
            departSpeed="0",
            departLane=str(lane),
        )
        veh.added_at = self._time

    # A vehicle's route changes in SUMO only in _insert, _reroute and _leave, which keep the count of
    # routes on each road (_account): a road's deferred speed is written before a route takes it.
    def _reroute(self, veh: _Vehicle, route: tuple[str, ...], route_id: str) -> None:
        """Give ``veh``, on the road, the route ``route`` (SUMO's route ``route_id``)."""
        self._account(veh, route)
        self._api.vehicle.setRouteID(veh.vid, route_id)

    def _leave(self, veh: _Vehicle) -> None:
        """Take ``veh`` off the network (it may be in SUMO's insertion queue, or gone already)."""
        self._account(veh, ())
        with contextlib.suppress(Exception):
            self._api.vehicle.remove(veh.vid)

    def _account(self, veh: _Vehicle, route: tuple[str, ...]) -> None:
        """``veh`` is given ``route`` (() when it leaves the network): keep the used roads' speeds current."""
        old, veh.route = veh.route, route
        m = self._edges
        if m is None or not self._defer_speeds:
            return
        if old:
            m.users[self._rows_of(old)] -= 1
        if route:
            rows = self._rows_of(route)
            m.users[rows] += 1
            self._write_speeds(m, rows[m.stale[rows]])

    def _rows_of(self, route: tuple[str, ...]) -> NDArray[np.int64]:
        rows = self._route_rows.get(route)
        if rows is None:
            assert self._edges is not None
            rows = self._route_rows[route] = self._edges.rows(route)
        return rows

    def _stop_at(self, veh: _Vehicle, trip: Trip) -> None:
        """Give ``veh`` its pending stop at the end of ``trip`` (so it never runs off its route)."""
        self._api.vehicle.setStop(
            veh.vid,
            trip.stop_edge,
            pos=trip.stop_pos,
            laneIndex=trip.stop_lane,
            duration=self.vehicle.dwell,
            flags=1 if self.layout.parking else 0,
        )

    @_sumo_calls
    def advance(self, until: float) -> list[Arrival]:  # noqa: D102
        api = self._api
        sim = api.simulation
        step = api.simulationStep
        by_id = self._by_id
        eps = self.options.step_length * 1e-3
        begin = self.options.begin
        time_, stops, teleport_starts, teleport_ends, collisions, arrived, departed_ = self._vars
        while self._time < until - eps:
            try:
                step()
                res = sim.getSubscriptionResults()
                now = float(res[time_])
            except Exception as exc:  # SUMO died or refused to go on (libsumo/traci raise their own)
                said = self._conn.said() if self._conn is not None else ""
                more = f" (SUMO said: {said})" if said else ""
                raise SimulationError(f"SUMO stopped at t = {self._time:g} s: {exc}{more}") from None
            self._stats.steps += 1
            self._time = now - begin
            stopped = res[stops]
            teleported = res[teleport_starts]
            if teleported:
                self._on_teleports(teleported)
            if self._teleporting:
                self._teleporting.difference_update(res[teleport_ends])
            collided = res[collisions]
            if collided:
                self._stats.collisions += len(collided)
            departed = res[departed_]
            if departed:
                self._on_departed(departed)
            gone = res[arrived]
            if gone:
                self._on_arrived(gone)
            if self._pending:
                self._check_back()
            if stopped:
                arrivals = [self._arrive(by_id[vid]) for vid in stopped if vid in by_id]
                if arrivals:
                    arrivals.sort(key=lambda a: a.agent)
                    return arrivals
        return []

    def _arrive(self, agent: int) -> Arrival:
        veh = self._vehicles[agent]
        if veh.target is None or veh.trip is None:
            raise SimulationError(f"agent {agent} stopped without a target")
        arrival = Arrival(agent, veh.target, veh.at, self._time, veh.dispatched_at, veh.interrupted)
        veh.at, veh.edge, veh.target, veh.interrupted = veh.target, veh.trip.stop_edge, None, False
        return arrival

    def _on_departed(self, vids: Sequence[str]) -> None:
        """Vehicles that entered the network this step: background traffic, or a patrol vehicle let in."""
        by_id, step = self._by_id, self.options.step_length
        for vid in vids:
            agent = by_id.get(vid)
            if agent is None:
                self._background[vid] = self._time
                self._stats.traffic_departed += 1
                continue
            veh = self._vehicles[agent]
            if veh.added_at is not None:
                wait = self._time - veh.added_at - step  # inserted at the next step when the road is free
                if wait > 1e-9:
                    self._stats.insertion_wait[agent] = self._stats.insertion_wait.get(agent, 0.0) + wait
                    log.info("patrol vehicle %s waited %.0f s to enter the road (jammed)", vid, wait)
                veh.added_at = None

    def _on_arrived(self, vids: Sequence[str]) -> None:
        """Vehicles that left the network this step: background trips end, patrol vehicles are put back."""
        by_id, background = self._by_id, self._background
        patrol = []
        for vid in vids:
            if vid in by_id:
                patrol.append(vid)
            elif vid in background:
                # a vehicle whose teleport ends past its route's end arrived a step before SUMO lists it
                late = self.options.step_length if vid in self._teleporting else 0.0
                self._teleporting.discard(vid)
                self._stats.traffic_arrived += 1
                self._stats.traffic_travel_time += self._time - late - background.pop(vid)
        if patrol:
            self._on_left_network(patrol)

    def _read_patrol_figures(self) -> None:
        """Each patrol vehicle's distance, waiting time, CO2 and fuel from SUMO's trip records."""
        file = self._tripinfo_file()
        if file is None or not file.is_file() or not self._vehicles:
            return
        import xml.etree.ElementTree as ET

        sums: dict[int, list[float]] = {}
        try:
            for _, el in ET.iterparse(file):
                if el.tag != "tripinfo":
                    continue
                agent = self._by_id.get(el.get("id", ""))
                if agent is not None:  # a vehicle put back is a second record
                    emissions = el.find("emissions")
                    mg = (
                        (float(emissions.get("CO2_abs", 0)), float(emissions.get("fuel_abs", 0)))
                        if emissions is not None
                        else (0.0, 0.0)
                    )
                    row = sums.setdefault(agent, [0.0, 0.0, 0.0, 0.0])
                    row[0] += float(el.get("routeLength", 0))
                    row[1] += float(el.get("waitingTime", 0))
                    row[2] += mg[0] / 1000.0
                    row[3] += mg[1] / 1000.0
                el.clear()
        except (ET.ParseError, OSError, ValueError) as exc:  # SUMO died before writing them whole
            log.warning("could not read SUMO's trip records %s: %s", file, exc)
            return
        self._stats.patrol = {a: PatrolFigures(*sums.get(a, [0.0] * 4)) for a in range(len(self._vehicles))}

    def _on_teleports(self, vids: Sequence[str]) -> None:
        self._stats.teleports += len(vids)
        for vid in vids:
            if vid in self._background:
                self._teleporting.add(vid)
            elif vid in self._by_id:
                agent = self._by_id[vid]
                self._stats.patrol_teleports += 1
                self._stats.agent_teleports[agent] = self._stats.agent_teleports.get(agent, 0) + 1
                log.warning("patrol vehicle %s teleported at t=%.1f (jammed)", vid, self._time)

    def _on_left_network(self, vids: Sequence[str]) -> None:
        """Put back patrol vehicles that left the network (a teleport can skip a stop)."""
        for vid in vids:
            agent = self._by_id[vid]
            veh = self._vehicles[agent]
            if veh.trip is None or veh.down is not None or veh.lost:
                continue
            if veh.back_at is not None:  # it was put back and left again: give up on it
                self._lose(agent, "left the network again after being put back")
                continue
            self._stats.patrol_reinserted += 1
            veh.back_at = self._time
            self._pending = True
            log.warning(
                "patrol vehicle %s left the network at t=%.1f; re-inserting it before its stop",
                vid,
                self._time,
            )
            back = (veh.trip.stop_edge,)
            self._insert(veh, f"{vid}_back{self._stats.patrol_reinserted}", back, "0", veh.trip.stop_lane)
            self._stop_at(veh, veh.trip)

    def _check_back(self) -> None:
        """A re-inserted vehicle must be on the road within 120 s (SUMO may refuse to insert it for good).

        A jam delays an insertion by a few seconds; a vaporizer or a closed road never lets it in.
        """
        v = self._api.vehicle
        waiting = False
        for agent, veh in enumerate(self._vehicles):
            if veh.back_at is None or veh.lost or veh.down is not None:
                continue
            try:
                on_road = v.getRoadID(veh.vid) != ""
            except Exception:  # not known (yet): still in the insertion queue
                on_road = False
            if on_road:
                veh.back_at = None
            elif self._time - veh.back_at > REINSERT_PATIENCE:
                self._lose(agent, "could not be put back on the road", since=veh.back_at)
            else:
                waiting = True
        self._pending = waiting

    def _lose(self, agent: int, why: str, since: float | None = None) -> None:
        """Give up on ``agent``'s vehicle; it is off patrol from ``since`` (default: now)."""
        veh = self._vehicles[agent]
        veh.lost, veh.target, veh.trip, veh.back_at = True, None, None, None
        self._stats.lost[agent] = self._time if since is None else since
        log.warning("patrol vehicle %s %s at t=%.1f: agent %d is lost", veh.vid, why, self._time, agent)
        self._leave(veh)

    @_sumo_calls
    def remove(self, agent: int) -> None:  # noqa: D102
        veh = self._vehicles[agent]
        if veh.down is not None or veh.lost:
            return
        v = self._api.vehicle
        if veh.trip is None:  # never sent anywhere: it breaks down at its start vertex
            veh.down = ((), 0.0)
            return
        try:
            road = v.getRoadID(veh.vid)
        except Exception:  # added but not inserted yet
            road = ""
        if self._view is not None:  # the road the vehicle broke down on
            self._view.highlight(f"down{agent}", [road or veh.edge or veh.trip.edges[0]])
        if road == "":
            veh.down = (veh.trip.edges, veh.trip.depart_pos)
        else:
            edges = list(v.getRoute(veh.vid))
            index = v.getRouteIndex(veh.vid)
            on_junction = road.startswith(":")  # resume at the start of the next road
            pos = 0.0 if on_junction else float(v.getLanePosition(veh.vid))
            veh.down = (tuple(edges[max(index + on_junction, 0) :]), pos)
        self._leave(veh)

    @_sumo_calls
    def restore(self, agent: int) -> None:  # noqa: D102
        veh = self._vehicles[agent]
        if veh.down is None or veh.lost:
            return
        rest, pos = veh.down
        veh.down = None
        if self._view is not None:
            self._view.clear(f"down{agent}")
        if not rest or veh.trip is None:  # it never left its start vertex
            return
        veh.interrupted = True
        lane = self.layout.lane(rest[0])
        self._insert(veh, f"{veh.vid}_resume{self._stats.steps}", rest, f"{pos:.3f}", lane)
        self._stop_at(veh, veh.trip)
        veh.back_at = self._time
        self._pending = True

    # --- dynamics ------------------------------------------------------------------------
    def _edge_map(self) -> _EdgeMap:
        if self._edges is None:
            m = self._edges = _EdgeMap.build(self.layout, self._api)
            if self._defer_speeds:  # routes given before the map existed
                for veh in self._vehicles:
                    if veh.route:
                        m.users[self._rows_of(veh.route)] += 1
        return self._edges

    @_sumo_calls
    def apply_speed_factors(self, factors: NDArray[np.float64]) -> None:  # noqa: D102
        m = self._edge_map()
        # a road shared by several patrol edges' routes takes the mean of their factors
        if m.one_to_one:  # every road is one patrol edge's (a junction layout): no mean to take
            speeds = m.base_speed * np.asarray(factors)[m.patrol]
        else:
            per_road = np.bincount(m.owner, weights=np.asarray(factors)[m.patrol], minlength=len(m.roads))
            speeds = m.base_speed * per_road / m.count
        changed = np.flatnonzero(np.abs(speeds - m.applied) > 1e-9)
        self._set_speeds(m, changed, speeds[changed])

    def _set_speeds(self, m: _EdgeMap, rows: NDArray[np.int64], speeds: NDArray[np.float64]) -> None:
        """Set the maximum speed of the roads at ``rows`` of ``m`` (hundreds a step: no Python loop)."""
        m.applied[rows] = speeds
        self._stats.speed_edits += len(rows)
        if self._defer_speeds:
            used = m.users[rows] > 0
            m.stale[rows[~used]] = True
            rows = rows[used]
        self._write_speeds(m, rows)
        if self._view is not None and len(rows):
            self._view.highlight("slowed", slowed_roads(m.roads, m.applied, m.base_speed))

    def _write_speeds(self, m: _EdgeMap, rows: NDArray[np.int64]) -> None:
        """Give the roads at ``rows`` their applied speeds in SUMO."""
        if not len(rows):
            return
        assert self._conn is not None
        speeds = m.applied[rows]
        deque(map(self._conn.edge_speed_setter(), m.names[rows].tolist(), speeds.tolist()), maxlen=0)
        m.stale[rows] = False
        self._stats.speed_calls += len(rows)

    @_sumo_calls
    def apply_road_factors(self, roads: tuple[str, ...], factors: NDArray[np.float64]) -> None:  # noqa: D102
        m = self._edge_map()
        if self._road_rows is None or self._road_rows[0] != roads:  # the same roads every step
            index = {r: i for i, r in enumerate(m.roads)}
            self._road_rows = (roads, np.array([index[r] for r in roads], dtype=np.int64))
        idx = self._road_rows[1]
        speeds = m.base_speed[idx] * np.asarray(factors)
        changed = np.flatnonzero(np.abs(speeds - m.applied[idx]) > 1e-9)
        self._set_speeds(m, idx[changed], speeds[changed])

    @_sumo_calls
    def current_edge_times(self) -> NDArray[np.float64]:  # noqa: D102
        if self._edge_times is not None and self._edge_times[0] == self._time:
            return self._edge_times[1]
        m = self._edge_map()
        travel = self._api.edge.getTraveltime
        tt = np.array([travel(r) for r in m.roads])
        free = m.length / m.applied
        # a queue that stands still reads as near-infinite time: cap at 10x, the profiles' 0.1 floor
        delay = np.clip(tt - free, 0.0, 9.0 * free)
        per_patrol = np.bincount(m.patrol, weights=delay[m.owner], minlength=len(self.layout.graph.edges))
        slowdown = m.slowdown(len(self.layout.graph.edges))
        free_flow = self.layout.free_flow_times(self.vehicle, self.options.step_length, 1.0 / slowdown)
        times = free_flow + per_patrol
        times.setflags(write=False)
        self._edge_times = (self._time, times)
        return times

    @_sumo_calls
    def agent_positions(self) -> NDArray[np.float64]:  # noqa: D102
        # queried only when a finite comms range needs it, at most once per step
        if self._positions is not None and self._positions[0] == self._time:
            return self._positions[1]
        api = self._api
        live = set(api.vehicle.getIDList())
        graph = self.layout.graph
        pos = np.empty((len(self._vehicles), 2))
        for i, veh in enumerate(self._vehicles):
            # not yet inserted, or waiting to be put back: it stands at its last vertex
            pos[i] = api.vehicle.getPosition(veh.vid) if veh.vid in live else graph.position(veh.at)
        pos.setflags(write=False)
        self._positions = (self._time, pos)
        return pos

    @property
    def time(self) -> float:  # noqa: D102
        return self._time

    @property
    def stats(self) -> WorldStats:  # noqa: D102
        return self._stats
