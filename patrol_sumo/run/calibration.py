"""Measured free-flow trip times of every patrol edge on a road network (one short SUMO run per batch).

On real roads a trip costs more than its roads' length / speed (junctions, turns, leaving a parking
stop); replaying travel times by speed edits needs that overhead. Each batch sends one car from
each origin along one of its patrol edges with nothing else on the roads; results are cached by
content, so the calibration runs once per network, POI list and vehicle.
"""

from __future__ import annotations

import hashlib
import json
import logging
from pathlib import Path

from patrol_sumo.atomic import write_text_atomic
from patrol_sumo.graph.sumo_net import default_cache_dir
from patrol_sumo.sumo_env import sumo_version
from patrol_sumo.world.layout import RoadLayout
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
