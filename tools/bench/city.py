"""Patrol on a city with background traffic, against the same SUMO run with the traffic alone.

The 20 x 20 grid city of ``scale.py`` with 40 POIs and randomTrips background traffic; 8 patrol cars.
For each case it runs the patrol, then SUMO alone with the very command the patrol run started (same
network, same traffic, same seed, no patrol vehicles) stepped to the same end, in this process, and
prints the wall-time ratio patrol / bare (medians of ``--repeats``):

- ``traffic``: congestion from the background vehicles only;
- ``traffic + smooth-walk``: a smooth-walk speed profile applied on top of the same traffic.

    .venv/bin/python tools/bench/city.py [--duration 1800] [--period 0.5] [--agents 8] [--repeats 3]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(REPO))

from scale import build_city  # noqa: E402


def bare(command: list[str], duration: float) -> float:
    """Wall time of SUMO alone with ``command`` to ``duration`` (libsumo, this process)."""
    import libsumo

    t0 = time.perf_counter()
    libsumo.start(command)
    try:
        while libsumo.simulation.getTime() < duration:
            libsumo.simulationStep()
    finally:
        libsumo.close()
    return time.perf_counter() - t0


def patrol(folder: Path, overrides: dict[str, Any]) -> tuple[float, list[str]]:
    """Wall time of the patrol run and the SUMO command it used."""
    from patrol_sumo.run import run_scenario
    from patrol_sumo.scenario import load_scenario

    sc = load_scenario(folder, None, overrides)
    t0 = time.perf_counter()
    result = run_scenario(sc)
    return time.perf_counter() - t0, list(result.manifest["sumo_command"])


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
            ratios, walls, bares = [], [], []
            for _ in range(args.repeats):
                wall, command = patrol(folder, overrides)
                alone = bare(command, args.duration)
                ratios.append(wall / alone)
                walls.append(wall)
                bares.append(alone)
            w, b = statistics.median(walls), statistics.median(bares)
            print(f"{label:<22} patrol {w:7.2f} s  bare {b:7.2f} s  ratio {statistics.median(ratios):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
