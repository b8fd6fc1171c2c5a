"""Patrol on a city with background traffic, against the same SUMO run with the traffic alone.

The 20 x 20 grid city of ``scale.py`` with 40 POIs and randomTrips background traffic; 8 patrol cars.
For each case it runs the patrol, then SUMO alone with the very command the patrol run started (same
network, same traffic, same seed, no patrol vehicles) stepped to the same end, in this process, and
prints the wall-time ratio patrol / bare (medians of ``--repeats``):

- ``traffic``: congestion from the background vehicles only;
- ``traffic + smooth-walk``: a smooth-walk speed profile applied on top of the same traffic.

For the profile case it also runs SUMO alone with the same speed edits (those the patrol run made,
recorded, each given to libsumo before the same step in a bare loop): the cheapest way to drive the
same simulated world from Python. ``(bare + edits) / bare`` is what the profile itself costs (the
calls, timed on their own, and SUMO's work on the changed speeds), and ``patrol / (bare + edits)``
what the patrol adds on top of it.

    .venv/bin/python tools/bench/city.py [--duration 1800] [--period 0.5] [--agents 8] [--repeats 3]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from collections import deque
from collections.abc import Sequence
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(REPO))

from scale import build_city  # noqa: E402

Edits = tuple[float, list[str], list[float]]  # a step's start time, the roads and their new speeds


def bare(command: list[str], duration: float, edits: Sequence[Edits] = ()) -> tuple[float, float]:
    """SUMO alone with ``command`` to ``duration`` on its clock (libsumo), ``edits`` before their steps.

    Returns the wall time, and the part of it spent in the edit calls themselves (through the
    world's own setter, the cheapest call there is). The patrol run's trip records went to a folder
    it removed; SUMO alone writes its (empty) file to a temporary one.
    """
    import libsumo

    from patrol_sumo.world.connection import SumoConnection

    set_speed = SumoConnection(libsumo, "libsumo").edge_speed_setter()
    records = tempfile.TemporaryDirectory()
    if "--tripinfo-output" in command:
        k = command.index("--tripinfo-output")
        command = [*command[: k + 1], str(Path(records.name) / "tripinfo.xml"), *command[k + 2 :]]
    t0 = time.perf_counter()
    libsumo.start(command)
    k, in_edits = 0, 0.0
    try:
        while (now := libsumo.simulation.getTime()) < duration:
            if k < len(edits):
                e0 = time.perf_counter()
                while k < len(edits) and edits[k][0] <= now + 1e-9:
                    deque(map(set_speed, edits[k][1], edits[k][2]), maxlen=0)
                    k += 1
                in_edits += time.perf_counter() - e0
            libsumo.simulationStep()
    finally:
        libsumo.close()
        records.cleanup()
    return time.perf_counter() - t0, in_edits


def patrol(
    folder: Path, overrides: dict[str, Any], record: bool = False
) -> tuple[float, list[str], list[Edits]]:
    """Wall time of the patrol run, the SUMO command it used, and (``record``) its speed edits."""
    import libsumo

    from patrol_sumo.run import run_scenario
    from patrol_sumo.scenario import load_scenario
    from patrol_sumo.world.connection import SumoConnection

    sc = load_scenario(folder, None, overrides)
    by_time: dict[float, tuple[list[str], list[float]]] = {}
    setter = SumoConnection.edge_speed_setter
    if record:  # the same calls, noted with the time SUMO is at (the next step starts there)

        def recording(conn: SumoConnection) -> Any:
            raw = setter(conn)

            def set_and_note(edge: str, speed: float) -> None:
                roads, speeds = by_time.setdefault(libsumo.simulation.getTime(), ([], []))
                roads.append(edge)
                speeds.append(speed)
                raw(edge, speed)

            return set_and_note

        setattr(SumoConnection, "edge_speed_setter", recording)  # noqa: B010 (a method replaced)
    try:
        t0 = time.perf_counter()
        result = run_scenario(sc)
        wall = time.perf_counter() - t0
    finally:
        setattr(SumoConnection, "edge_speed_setter", setter)  # noqa: B010 (restored)
    edits = [(t, *by_time[t]) for t in sorted(by_time)]
    return wall, list(result.manifest["sumo_command"]), edits


def main() -> int:
    """Print the patrol / bare ratios."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=1800.0)
    ap.add_argument("--period", type=float, default=0.5, help="seconds between background departures")
    ap.add_argument("--agents", type=int, default=8)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    from patrol_sumo.dynamics.traffic import random_trips

    with tempfile.TemporaryDirectory() as tmp:
        folder = build_city(Path(tmp), 40)
        trips = random_trips(
            folder / "city.net.xml", begin=0.0, end=args.duration, period=args.period, seed=1
        )
        (folder / "traffic.rou.xml").write_bytes(trips.read_bytes())
        base = {"strategy.name": "sebs", "team.size": args.agents, "scenario.duration": args.duration,
                "sumo.route_files": ["traffic.rou.xml"]}  # fmt: skip
        cases = {
            "traffic": base,
            "traffic + smooth-walk": base | {"dynamics.source": "smooth-walk", "dynamics.seed": 1},
        }
        what = f"{args.agents} sebs cars, {args.duration:g} s, a car every {args.period:g} s"
        print(f"city 20x20, 40 POIs, {what}")
        for label, overrides in cases.items():
            profiled = "dynamics.source" in overrides
            _, _, edits = patrol(folder, overrides, record=profiled)  # warm-up, and the edits to replay
            walls: dict[str, list[float]] = {"patrol": [], "bare": [], "edits": [], "calls": []}
            for _ in range(args.repeats):  # alternating, so a slow spell of the machine hits all
                wall, command, _ = patrol(folder, overrides)
                walls["patrol"].append(wall)
                walls["bare"].append(bare(command, args.duration)[0])
                if profiled:
                    wall, calls = bare(command, args.duration, edits)
                    walls["edits"].append(wall)
                    walls["calls"].append(calls)
            w, b = statistics.median(walls["patrol"]), statistics.median(walls["bare"])
            line = f"{label:<22} patrol {w:7.2f} s  bare {b:7.2f} s  ratio {w / b:.3f}"
            if profiled:
                e, c = statistics.median(walls["edits"]), statistics.median(walls["calls"])
                calls = sum(len(roads) for _, roads, _ in edits)
                line += (
                    f"\n{'':<22} bare + the patrol run's {calls:,} speed edits {e:7.2f} s, of it"
                    f" {c:.2f} s in the edit calls: (bare + edits) / bare {e / b:.3f}, the calls alone"
                    f" {c / b:.3f} of bare; patrol / (bare + edits) {w / e:.3f}"
                )
            print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
