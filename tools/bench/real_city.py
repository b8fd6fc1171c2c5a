"""A user's own city scenario: how soon its patrol graph is ready, and what a patrol costs on top of SUMO.

Builds a netgenerate random city of about 6,700 roads with what OpenStreetMap cities bring (two lanes
each way with a sidewalk as lane 0, traffic lights at the busy junctions), a morning demand from
07:00 (randomTrips, routed once by duarouter) and a ``.sumocfg`` naming both with its time window;
then measures, in this process:

- **ready**: the patrol graph of ``--pois`` POIs (Delaunay, about six patrol edges per POI) as
  ``validate`` and every run load it: with an empty cache, and again from the cache; beside SUMO
  loading the same network alone (libsumo ``start`` and ``close``), and the ratio of the two. Then
  ``patrol-sumo validate`` as a whole process (interpreter and imports included), cold and warm.
- **run**: a patrol of ``--agents`` cars on 20 of the POIs through the ``.sumocfg``
  (``[sumo] config``), against SUMO running the same configuration alone with the very command the
  patrol run started; alternating, medians of ``--repeats``, and the ratio patrol / SUMO alone.

    .venv/bin/python tools/bench/real_city.py [--pois 200] [--agents 8] [--duration 1200] [--repeats 3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(REPO))

from city import bare  # noqa: E402

BEGIN = 25200  # 07:00


def random_city(folder: Path, iterations: int) -> Path:
    """``folder/city.net.xml``: a netgenerate random city of ``iterations`` junctions (about 3 roads
    each) with two lanes each way, a sidewalk as lane 0 and traffic lights at the busy junctions."""
    from patrol_sumo.sumo_env import sumo_binary

    net = folder / "city.net.xml"
    subprocess.run(
        [str(sumo_binary("netgenerate")), "--rand", "--rand.iterations", str(iterations),
         "--rand.max-distance", "250", "--rand.min-distance", "100", "--rand.connectivity", "0.95",
         "--seed", "7", "--default.lanenumber", "2", "--default.speed", "13.89", "--tls.guess", "true",
         "--sidewalks.guess", "true", "--no-turnarounds.geometry", "false", "-o", str(net)],
        check=True, capture_output=True,
    )  # fmt: skip
    return net


def city_config(folder: Path, begin: float, end: float, processing: str = "") -> Path:
    """``folder/city.sumocfg`` naming ``city.net.xml`` and ``demand.rou.xml`` over ``[begin, end)``."""
    config = folder / "city.sumocfg"
    config.write_text(
        "<configuration>\n"
        '  <input><net-file value="city.net.xml"/><route-files value="demand.rou.xml"/></input>\n'
        f'  <time><begin value="{begin:g}"/><end value="{end:g}"/></time>\n'
        + (f"  <processing>{processing}</processing>\n" if processing else "")
        + "</configuration>\n"
    )
    return config


def build(folder: Path, pois: int, duration: float) -> Path:
    """The city, its demand, its ``.sumocfg`` and a POI list; returns the configuration."""
    from patrol_sumo.graph.road_model import read_road_model
    from patrol_sumo.sumo_env import sumo_home

    net = random_city(folder, 2200)
    subprocess.run(
        [sys.executable, str(sumo_home() / "tools" / "randomTrips.py"), "-n", str(net), "-b", str(BEGIN),
         "-e", f"{BEGIN + duration:g}", "-p", "1.5", "--seed", "3", "--prefix", "bg",
         "--vehicle-class", "passenger", "--fringe-factor", "5", "--min-distance", "1000",
         "--trip-attributes", 'departLane="best" departSpeed="max"',
         "-o", str(folder / "demand.trips.xml"), "-r", str(folder / "demand.rou.xml")],
        check=True, capture_output=True, cwd=folder,
    )  # fmt: skip
    processing = '<ignore-route-errors value="true"/><time-to-teleport value="300"/>'
    config = city_config(folder, BEGIN, BEGIN + duration, processing)
    # POIs a few metres off random roads of the drivable part
    model = read_road_model(net)
    rows = np.flatnonzero(model.largest_part("passenger") & (model.length > 30))
    chosen = np.random.default_rng(1).choice(rows, size=pois, replace=False)
    lines = ["name,x,y"]
    for k, e in enumerate(chosen):
        shape = model.edge_shape(int(e), junctions=False)
        (x1, y1), (x2, y2) = shape[0], shape[-1]
        lines.append(f"P{k},{(x1 + x2) / 2 + 3:.2f},{(y1 + y2) / 2 + 2:.2f}")
    (folder / "pois.csv").write_text("\n".join(lines) + "\n")
    (folder / "pois20.csv").write_text("\n".join(lines[:21]) + "\n")
    return config


def scenario(folder: Path, config: Path, pois: str, agents: int) -> Path:
    out = folder / f"patrol-{pois.split('.')[0]}"
    out.mkdir(exist_ok=True)
    (out / "scenario.toml").write_text(
        f'[graph]\nsource = "sumo_net"\npois = "../{pois}"\n[sumo]\nconfig = "../{config.name}"\n'
        f'route_files = []\n[team]\nsize = {agents}\n[strategy]\nname = "sebs"\n'
        f'[dynamics]\nsource = "traffic"\nroute_files = ["../demand.rou.xml"]\n'
    )
    return out


def sumo_load(net: Path) -> float:
    """SUMO loading the network alone: libsumo start and close, no vehicles."""
    import libsumo

    from patrol_sumo.sumo_env import sumo_binary

    t0 = time.perf_counter()
    libsumo.start(
        [str(sumo_binary("sumo")), "-n", str(net), "--no-step-log", "true", "--no-warnings", "true"]
    )
    libsumo.close()
    return time.perf_counter() - t0


def ready(folder: Path, cache: Path) -> float:
    """Loading the patrol graph as validation does (``cache`` is where it is cached)."""
    os.environ["PATROL_SUMO_CACHE"] = str(cache)
    from patrol_sumo.graph.sources import load_graph
    from patrol_sumo.scenario import load_scenario

    load_graph.cache_clear()  # this process's memo: only the disk cache may help
    t0 = time.perf_counter()
    load_scenario(folder, None).patrol_graph()
    return time.perf_counter() - t0


def validate_process(folder: Path, cache: Path) -> float:
    env = os.environ | {"PATROL_SUMO_CACHE": str(cache)}
    t0 = time.perf_counter()
    subprocess.run([str(REPO / ".venv" / "bin" / "patrol-sumo"), "validate", str(folder)], check=True,
                   capture_output=True, env=env)  # fmt: skip
    return time.perf_counter() - t0


def patrol(folder: Path) -> tuple[float, list[str], float]:
    """Wall time of the patrol run, the SUMO command it used, and the run's end on SUMO's clock."""
    from patrol_sumo.run import run_scenario
    from patrol_sumo.scenario import load_scenario

    sc = load_scenario(folder, None)
    t0 = time.perf_counter()
    result = run_scenario(sc)
    return time.perf_counter() - t0, list(result.manifest["sumo_command"]), sc.begin + sc.duration


def main() -> int:
    """Print the readiness figures and the run's ratio."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pois", type=int, default=200)
    ap.add_argument("--agents", type=int, default=8)
    ap.add_argument("--duration", type=float, default=1200.0)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    from patrol_sumo.graph.road_model import read_road_model

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        config = build(folder, args.pois, args.duration)
        net = folder / "city.net.xml"
        roads = len(read_road_model(net).ids)
        many = scenario(folder, config, "pois.csv", args.agents)
        print(f"city: {roads:,} roads ({net.stat().st_size / 1e6:.0f} MB), {args.pois} POIs")
        colds, warms, loads, pc, pw = [], [], [], [], []
        for k in range(args.repeats):
            cache = folder / f"cache{k}"
            loads.append(sumo_load(net))
            colds.append(ready(many, cache))
            warms.append(ready(many, cache))
            pc.append(validate_process(many, folder / f"pcache{k}"))
            pw.append(validate_process(many, folder / f"pcache{k}"))
        cold, warm, load = statistics.median(colds), statistics.median(warms), statistics.median(loads)
        print(
            f"ready: patrol graph {cold:.2f} s with an empty cache (goal <= 3 s), {warm:.3f} s from it; "
            f"SUMO loading the network alone {load:.2f} s: ratio {cold / load:.2f} (cold), "
            f"{warm / load:.3f} (warm)"
        )
        print(
            f"       patrol-sumo validate as a process: {statistics.median(pc):.2f} s cold, "
            f"{statistics.median(pw):.2f} s warm"
        )
        run = scenario(folder, config, "pois20.csv", args.agents)
        os.environ["PATROL_SUMO_CACHE"] = str(folder / "run-cache")
        patrol(run)  # warm-up: builds and caches the patrol graph
        walls: dict[str, list[float]] = {"patrol": [], "bare": []}
        for _ in range(args.repeats):
            wall, command, end = patrol(run)
            walls["patrol"].append(wall)
            walls["bare"].append(bare(command, end)[0])
        w, b = statistics.median(walls["patrol"]), statistics.median(walls["bare"])
        print(
            f"run: {args.agents} sebs cars on 20 POIs, {args.duration:g} s from 07:00 with the demand: "
            f"patrol {w:.2f} s, SUMO alone {b:.2f} s, ratio {w / b:.3f} (goal <= 1.1)"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
