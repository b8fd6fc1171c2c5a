"""Large teams on a city: how much of a run is spent outside SUMO, and the controller's memory per agent.

Builds a 20 x 20 netgenerate grid city (150 m blocks, 13.89 m/s), puts POIs on random roads (seeded),
patrols them with Delaunay neighbours, and for each strategy and team size prints the run's wall time,
the share of it spent outside SUMO (two readings: outside ``start``, which loads the network,
``simulationStep`` and ``close``; and outside any call into libsumo, which also counts the world's
commands such as ``setRouteID``, ``setStop`` and ``setMaxSpeed`` as SUMO's work), both timed in this
process, and the Python memory the run allocates per agent (tracemalloc peak over a short run,
divided by the team size).

    .venv/bin/python tools/bench/scale.py [--pois 200] [--agents 100 1000] [--duration 1800]
                                          [--strategies cr sebs] [--memory-duration 60]
"""

from __future__ import annotations

import argparse
import gc
import math
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[2]


def build_city(folder: Path, pois: int, seed: int = 1) -> Path:
    """A netgenerate grid and ``pois`` POIs on distinct roads; returns the scenario folder."""
    import sumolib

    from patrol_sumo.sumo_env import sumo_binary

    net = folder / "city.net.xml"
    subprocess.run(
        [str(sumo_binary("netgenerate")), "--grid", "--grid.number", "20", "--grid.length", "150",
         "--default.lanenumber", "1", "--default.speed", "13.89", "--no-turnarounds.geometry", "false",
         "-o", str(net)],
        check=True, capture_output=True,
    )  # fmt: skip
    roads = [e for e in sumolib.net.readNet(str(net)).getEdges() if e.getLength() > 60]
    rng = np.random.default_rng(np.random.SeedSequence(seed))
    chosen = rng.choice(len(roads), size=min(pois, len(roads)), replace=False)
    rows = ["id,name,x,y"]
    for i, k in enumerate(chosen):
        (x1, y1), (x2, y2) = roads[k].getShape()[0], roads[k].getShape()[-1]
        rows.append(f"{i},P{i},{(x1 + x2) / 2:.2f},{(y1 + y2) / 2:.2f}")
    (folder / "pois.csv").write_text("\n".join(rows) + "\n")
    (folder / "scenario.toml").write_text(
        '[scenario]\nname = "city"\n[graph]\nsource = "sumo_net"\nnet = "city.net.xml"\npois = "pois.csv"\n'
        'edges = "delaunay"\n[vehicle]\ntype = "car"\n[team]\nsize = 1\n'
    )
    return folder


_DOMAINS = ("vehicle", "simulation", "edge", "lane", "route", "vehicletype", "poi", "gui", "junction")


def timed_run(folder: Path, strategy: str, n: int, duration: float) -> tuple[float, float, float, int]:
    """Wall time, time in SUMO's own work (start, steps, close), time in any libsumo call, trips."""
    import libsumo

    from patrol_sumo.run import run_scenario
    from patrol_sumo.scenario import load_scenario

    sc = load_scenario(
        folder, None, {"strategy.name": strategy, "team.size": n, "scenario.duration": duration}
    )
    own = {"simulationStep", "start", "close"}
    spent = {"own": 0.0, "any": 0.0}
    depth = [0]  # libsumo's top-level start and close call the simulation domain's: time each once
    patched: list[tuple[Any, str, Any]] = []

    def counted(call: Any, is_own: bool) -> Any:
        def timed(*args: Any, **kwargs: Any) -> Any:
            if depth[0]:
                return call(*args, **kwargs)
            depth[0] += 1
            t0 = time.perf_counter()
            try:
                return call(*args, **kwargs)
            finally:
                depth[0] -= 1
                dt = time.perf_counter() - t0
                spent["any"] += dt
                if is_own:
                    spent["own"] += dt

        return timed

    for name in own:
        patched.append((libsumo, name, getattr(libsumo, name)))
    for domain in _DOMAINS:
        holder = getattr(libsumo, domain)
        for name, call in vars(holder).items():
            if not name.startswith("_") and callable(call):
                patched.append((holder, name, getattr(holder, name)))
    for holder, name, call in patched:
        setattr(holder, name, counted(call, holder is libsumo and name in own))
    try:
        t0 = time.perf_counter()
        result = run_scenario(sc)
        wall = time.perf_counter() - t0
    finally:
        for holder, name, call in patched:
            setattr(holder, name, call)
    return wall, spent["own"], spent["any"], int(result.summary["trips"])


def memory_per_agent(folder: Path, strategy: str, n: int, duration: float) -> float:
    """Peak Python allocation of a short run per agent (MB): the controller's share, not SUMO's."""
    from patrol_sumo.run import run_scenario
    from patrol_sumo.scenario import load_scenario

    sc = load_scenario(
        folder, None, {"strategy.name": strategy, "team.size": n, "scenario.duration": duration}
    )
    gc.collect()
    tracemalloc.start()
    run_scenario(sc)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak / n / 1e6


def main() -> int:
    """Print the figures per strategy and team size."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pois", type=int, default=200)
    ap.add_argument("--agents", type=int, nargs="+", default=[100, 1000])
    ap.add_argument("--duration", type=float, default=1800.0)
    ap.add_argument("--strategies", nargs="+", default=["cr", "sebs"])
    ap.add_argument("--memory-duration", type=float, default=60.0, help="0: skip the memory run")
    args = ap.parse_args()
    sys.path.insert(0, str(REPO))
    with tempfile.TemporaryDirectory() as tmp:
        folder = build_city(Path(tmp), args.pois)
        print(
            f"city: 20x20 grid, {args.pois} POIs, {args.duration:g} s; "
            "outside = 1 - SUMO (start + steps + close) / wall; "
            "outside any = 1 - (every libsumo call) / wall"
        )
        head = ("strategy", "n", "wall s", "SUMO s", "outside", "outside any", "trips", "MB/agent")
        print(f"{head[0]:<10} " + " ".join(f"{h:>8}" for h in head[1:]))
        for strategy in args.strategies:
            for n in args.agents:
                wall, inside, anywhere, trips = timed_run(folder, strategy, n, args.duration)
                mem = (
                    memory_per_agent(folder, strategy, n, args.memory_duration)
                    if args.memory_duration
                    else math.nan
                )
                share, share_any = (wall - inside) / wall, (wall - anywhere) / wall
                print(
                    f"{strategy:<10} {n:>6} {wall:>8.2f} {inside:>8.2f} {share:>8.1%} "
                    f"{share_any:>11.1%} {trips:>8} {mem:>9.3f}"
                )
    return 0


if __name__ == "__main__":
    sys.exit(main())
