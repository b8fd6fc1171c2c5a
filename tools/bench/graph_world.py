"""The graph world against SUMO: the same grid run in both, alternating, medians of the repeats.

Two ratios per team size: the whole run (``run_scenario``, everything the two share included: the
strategies, beliefs, comms, monitor and results) and the world alone (SUMO's start, steps and close
against the graph world's ``advance``, timed around the world's calls).

    .venv/bin/python tools/bench/graph_world.py [--agents 1 4 16] [--repeats 5] [--strategy cr]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))
GRID = REPO / "scenarios" / "synthetic" / "grid"


def timed_world(cls: Any) -> tuple[type, list[float]]:
    """A subclass of the world ``cls`` that adds the time spent in its calls to a list."""
    spent: list[float] = [0.0]

    def timing(name: str) -> Any:
        inner = getattr(cls, name)

        def call(self: Any, *args: Any, **kwargs: Any) -> Any:
            t = time.perf_counter()
            try:
                return inner(self, *args, **kwargs)
            finally:
                spent[0] += time.perf_counter() - t

        return call

    names = ("start", "dispatch", "advance", "apply_speed_factors", "close")
    return type(f"Timed{cls.__name__}", (cls,), {n: timing(n) for n in names}), spent


def one(scenario: Any, world: str) -> tuple[float, float]:
    """Wall time of the whole run and of the world's own calls."""
    from patrol_sumo import Simulation
    from patrol_sumo.world.graph_world import GraphWorld
    from patrol_sumo.world.sumo_world import SumoWorld

    cls, spent = timed_world(GraphWorld if world == "graph" else SumoWorld)
    t = time.perf_counter()
    with Simulation(scenario.replace(world=world), world_factory=cls) as sim:
        sim.run()
    return time.perf_counter() - t, spent[0]


def main() -> int:
    """Print the ratios."""
    from patrol_sumo.scenario import load_scenario

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--agents", type=int, nargs="+", default=[1, 4, 16])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--strategy", default="cr")
    args = ap.parse_args()
    print(f"grid, {args.strategy}/lazy, 2,500 s, median of {args.repeats}; SUMO / graph world")
    print(f"{'n':>3} {'sumo run s':>10} {'graph run s':>11} {'run ratio':>9} {'sumo world s':>12} "
          f"{'graph world s':>13} {'world ratio':>11}")  # fmt: skip
    for n in args.agents:
        sc = load_scenario(GRID, {"strategy.name": args.strategy, "team.size": n})
        one(sc, "sumo"), one(sc, "graph")  # warm-up: the network cache, imports
        sumo, graph = [], []
        for _ in range(args.repeats):
            sumo.append(one(sc, "sumo"))
            graph.append(one(sc, "graph"))
        s_run, g_run = (statistics.median(x[0] for x in r) for r in (sumo, graph))
        s_w, g_w = (statistics.median(x[1] for x in r) for r in (sumo, graph))
        print(f"{n:>3} {s_run:>10.3f} {g_run:>11.3f} {s_run / g_run:>9.1f} {s_w:>12.3f} {g_w:>13.4f} "
              f"{s_w / g_w:>11.1f}")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
