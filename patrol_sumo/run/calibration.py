"""Patrol edges' trip times measured in SUMO with nothing else on the roads, cached by content.

On real roads a trip costs more than its roads' length / speed (junctions, traffic lights, turns,
lane changes, leaving a parking stop). Two measurements, each run once per network, POI list and
vehicle (the results are cached by content):

- :func:`measure_free_flow`, for replaying travel times by speed edits per road: each batch sends
  one car from each origin along one of its patrol edges, the first trip after insertion.
- :func:`driven_times`, the ``"driven"`` prior: one run in which a car at every POI drives out
  along each of its patrol edges and back, laps over, so that every edge is driven several times
  from a stop, as a patrol drives it, at different moments of the traffic lights' cycles; each
  edge's time is the mean of its trips.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.atomic import write_text_atomic
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.sumo_env import default_cache_dir, sumo_version
from patrol_sumo.world.layout import Layout, RoadLayout
from patrol_sumo.world.sumo_world import SumoOptions, SumoWorld
from patrol_sumo.world.vehicles import VehicleSpec

log = logging.getLogger("patrol_sumo.run.calibration")


def measure_free_flow(
    layout: RoadLayout, vehicle: VehicleSpec, step: float = 1.0, cache_dir: Path | None = None
) -> dict[tuple[int, int], float]:
    """Stop-to-stop trip time of every patrol edge with no traffic and no dynamics (s)."""
    road = layout.road
    key_doc = json.dumps(
        [
            hashlib.sha256(layout.net_file.read_bytes()).hexdigest(),
            [(s.edge, s.pos) for s in road.stops],
            sorted((f"{u},{v}", r) for (u, v), r in road.routes.items()),
            vehicle.__dict__,
            step,
            sumo_version(),
        ],
        sort_keys=True,
    )
    key = hashlib.sha256(key_doc.encode()).hexdigest()[:20]
    cache = (cache_dir or default_cache_dir()) / "calibration" / f"{key}.json"
    if cache.exists():
        raw = json.loads(cache.read_text(encoding="utf-8"))
        return {(int(k.split(",")[0]), int(k.split(",")[1])): float(v) for k, v in raw.items()}
    by_origin: dict[int, list[int]] = {}
    for u, v in sorted(road.routes):
        by_origin.setdefault(u, []).append(v)
    out: dict[tuple[int, int], float] = {}
    batches = max(len(d) for d in by_origin.values())
    log.info(
        "calibrating free-flow trips on %s: %d patrol edges in %d batches",
        layout.net_file.name,
        len(road.routes),
        batches,
    )
    for k in range(batches):
        pairs = [(u, d[k]) for u, d in by_origin.items() if k < len(d)]
        with SumoWorld(layout, vehicle, SumoOptions(step_length=step)) as world:
            world.start([u for u, _ in pairs])
            for i, (_, v) in enumerate(pairs):
                world.dispatch(i, v)
            pending = set(range(len(pairs)))
            while pending and world.time < 7200:
                for a in world.advance(until=7200):
                    if a.agent in pending:
                        # the first trip after insertion carries SUMO's insertion step
                        out[pairs[a.agent]] = a.trip_time - step
                        pending.discard(a.agent)
                    world.dispatch(
                        a.agent, a.from_vertex
                    )  # keep it busy (and out of the way) until the batch ends
    write_text_atomic(cache, json.dumps({f"{u},{v}": t for (u, v), t in out.items()}))
    return out


#: SUMO options that name demand (route files): a calibration leaves them out.
_DEMAND = ("-r", "--route-files", "--routes")
_DEMAND_WITH_VALUE = tuple(f"{option}=" for option in _DEMAND)  # ``--route-files=a.rou.xml``


def without_demand(args: tuple[str, ...]) -> tuple[str, ...]:
    """SUMO arguments less the route files they name (``-r a,b`` and its synonyms)."""
    out: list[str] = []
    skip = False
    for arg in args:
        if skip:
            skip = False
        elif arg in _DEMAND:
            skip = True
        elif not arg.startswith(_DEMAND_WITH_VALUE):
            out.append(arg)
    return tuple(out)


def _digested(arg: str) -> str:
    """An argument with every existing file it names (comma-separated lists too) as its content digest."""
    parts = arg.split(",")
    if not all(part and Path(part).is_file() for part in parts):
        return arg
    return ",".join(hashlib.sha256(Path(part).read_bytes()).hexdigest()[:16] for part in parts)


@contextlib.contextmanager
def _quiet(logger: logging.Logger) -> Iterator[None]:
    """``logger``'s warnings held back: a calibration car's teleport is no news to the user."""
    level = logger.level
    logger.setLevel(logging.ERROR)
    try:
        yield
    finally:
        logger.setLevel(level)


#: How many times the ``driven`` calibration drives each car's round of its patrol edges.
DRIVEN_LAPS = 2
#: Seconds between the calibration cars' departures.
DRIVEN_STAGGER = 7.0
#: The calibration's jam teleport time (s): SUMO's default.
DRIVEN_TELEPORT = 300.0
#: Bump when how the driven times are measured changes (cached measurements are then made again).
DRIVEN_METHOD = 1


def driven_times(
    layout: Layout,
    vehicle: VehicleSpec,
    options: SumoOptions | None = None,
    cache_dir: Path | None = None,
    where: str = "",
) -> NDArray[np.float64]:
    """Every patrol edge's stop-to-stop trip time as SUMO drives it with no other traffic (s).

    One SUMO run: a car at every POI drives to each of its neighbours and back, :data:`DRIVEN_LAPS`
    times over; every trip along one patrol edge from a stop is a sample (the first trip after a
    car's insertion is not), and an edge's time is the mean of its samples. SUMO runs with the
    run's own options (its signal programs and driving models in additional files and
    configuration options included), less its demand: no route files, every other vehicle scaled
    away (``--scale 0``). Cached by the contents of the network, the POIs' stops and routes, the
    options' files, the vehicle and the step.

    Args:
        layout: The patrol graph on its network.
        vehicle: The patrol vehicle.
        options: The run's SUMO options (default: SUMO's, a 1 s step).
        cache_dir: Where measurements are cached (default: the patrol-sumo cache).
        where: The scenario file, for the problem of an edge that cannot be driven.

    Returns:
        The times in ``layout.graph.edges`` order.

    Raises:
        InputError: If some patrol edge's trip never finished in the calibration run.
    """
    graph = layout.graph
    given = options or SumoOptions()
    # the run's options less its demand, teleports on: a calibration never waits for ever in a jam
    options = replace(
        given,
        backend="libsumo",
        gui=False,
        view=None,
        log_file=None,
        fleet_figures=False,
        time_to_teleport=DRIVEN_TELEPORT,
        extra_args=(*without_demand(given.extra_args), "--scale", "0"),
    )
    step = options.step_length
    key_doc = json.dumps(
        [
            "driven",
            DRIVEN_METHOD,
            DRIVEN_LAPS,
            hashlib.sha256(layout.net_file.read_bytes()).hexdigest(),
            [(s.edge, s.pos, s.lane) for s in layout.road.stops] if isinstance(layout, RoadLayout) else None,
            sorted(f"{u},{v}:{','.join(layout.sumo_edges(u, v))}" for u, v in graph.edges),
            vehicle.__dict__,
            [step, options.begin, options.seed, options.collision_action, options.speed_headroom],
            [_digested(arg) for arg in options.extra_args],
            sumo_version(),
        ],
        sort_keys=True,
        default=str,
    )
    key = hashlib.sha256(key_doc.encode()).hexdigest()[:20]
    cache = (cache_dir or default_cache_dir()) / "calibration" / f"driven-{key}.json"
    if cache.exists():
        return np.array(json.loads(cache.read_text(encoding="utf-8")), dtype=float)
    plans = [
        [w for _ in range(DRIVEN_LAPS) for v in graph.neighbours(u) for w in (v, u)] for u in graph.vertices
    ]
    cars = [u for u in graph.vertices if plans[u]]
    samples: dict[tuple[int, int], list[float]] = {e: [] for e in graph.edges}
    row = {e: i for i, e in enumerate(graph.edges)}
    free_flow = layout.free_flow_times(vehicle, step)
    # every car's round at free-flow speed, many times over, before an edge counts as undrivable
    rounds = [sum(float(free_flow[row[(u, v)]]) + vehicle.dwell for v in graph.neighbours(u)) for u in cars]
    limit = 20.0 * 2 * DRIVEN_LAPS * max(rounds, default=0.0) + 600.0
    log.info(
        "measuring the driven prior on %s: %d patrol edges, %d cars",
        layout.net_file.name,
        len(row),
        len(cars),
    )
    limit += DRIVEN_STAGGER * len(cars)
    # teleports as SUMO's default: cars that lock each other in a junction are freed (and their
    # trips left out), where with teleports off they would wait for ever
    with _quiet(logging.getLogger("patrol_sumo.world.sumo")), SumoWorld(layout, vehicle, options) as world:
        world.start(cars)
        first = [True] * len(cars)
        jumps = world.stats.agent_teleports
        driving = set(range(len(cars)))
        left = [0] * len(cars)  # each car's teleports when its trip began
        waiting = 0  # cars set off one after another: they neither meet at every light nor share its phase
        while driving and world.time < limit:
            while waiting < len(cars) and world.time >= waiting * DRIVEN_STAGGER - 1e-9:
                world.dispatch(waiting, plans[cars[waiting]].pop(0))
                waiting += 1
            until = waiting * DRIVEN_STAGGER if waiting < len(cars) else limit
            for a in world.advance(until=until):
                jumped = jumps.get(a.agent, 0) != left[a.agent]
                if not (first[a.agent] or a.interrupted or jumped) and graph.has_edge(
                    a.from_vertex, a.vertex
                ):
                    samples[(a.from_vertex, a.vertex)].append(a.trip_time)
                first[a.agent] = False
                plan = plans[cars[a.agent]]
                left[a.agent] = jumps.get(a.agent, 0)
                if plan:
                    world.dispatch(a.agent, plan.pop(0))
                else:  # its round is done: off the road (a car with no stop ahead would drive off its route)
                    world.remove(a.agent)
                    driving.discard(a.agent)
        if world.stats.patrol_teleports:
            log.info("%d calibration trips ended in a teleport (left out)", world.stats.patrol_teleports)
    missing = [e for e, times in samples.items() if not times]
    if missing:
        u, v = missing[0]
        what = (
            f'"driven": {len(missing)} of {len(row)} patrol edges could not be driven in SUMO with no '
            f"other traffic in {limit:.0f} s (e.g. {graph.label(u)} -> {graph.label(v)}): check the "
            'roads and signals on its route, or set belief.prior = "free-flow"'
        )
        raise InputError([Problem(where or str(layout.net_file), "belief.prior", what)])
    times = [float(np.mean(samples[e])) for e in graph.edges]
    write_text_atomic(cache, json.dumps(times))
    return np.array(times, dtype=float)
