"""How soon a scenario on a large road network is ready: ``validate`` cold, against SUMO loading the network.

Builds (or takes, ``--net``) a network of about 20,000 roads as OpenStreetMap cities bring them
(a netgenerate random city: two lanes each way, sidewalks, traffic lights, 6,700 iterations), then
for each POI count of ``--pois`` (spread over the roads, ``pois = N``), alternating, ``--repeats``
times:

- **validate**: ``patrol-sumo validate`` as a whole process (interpreter and imports included)
  with an empty cache: the network read, the POIs spread and snapped, every patrol edge routed;
- **SUMO**: ``sumo -n NET --end 0``, SUMO loading the same network and stopping (a whole process).

Prints the medians (wall seconds) and the median ratio of the pairs.

    .venv/bin/python tools/bench/startup.py [--pois 200,1000] [--repeats 3] [--net NET]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(Path(__file__).resolve().parent))
PATROL = REPO / ".venv" / "bin" / "patrol-sumo"


def build(folder: Path) -> Path:
    """The netgenerate city of about 20,000 roads."""
    from real_city import random_city

    return random_city(folder, 6700)


def wall(cmd: list[str], env: dict[str, str]) -> float:
    """Wall seconds of a whole process (which must succeed)."""
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env=env)
    return time.perf_counter() - t0


def main() -> int:
    """Print the start-up figures."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pois", default="200,1000", help="POI counts, comma-separated")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--net", type=Path, help="a network of your own (default: build the 20,000-road city)")
    args = ap.parse_args()
    from dense_city import installed_like

    from patrol_sumo.graph.road_model import read_road_model
    from patrol_sumo.sumo_env import sumo_binary

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        net = args.net.resolve() if args.net is not None else build(folder)
        roads = len(read_road_model(net).ids)
        print(f"{net.name}: {roads:,} roads, {net.stat().st_size / 1e6:.0f} MB; {args.repeats} repeats, wall")
        quiet = ["--no-step-log", "true", "--no-warnings", "true"]
        load = [str(sumo_binary("sumo")), "-n", str(net), "--end", "0", *quiet]
        compiled = [sys.executable, "-m", "compileall", "-q", str(REPO / "patrol_sumo")]
        subprocess.run(compiled, check=True, env=installed_like(folder))  # as a pip install has them
        for pois in (int(p) for p in args.pois.split(",")):
            scenario = folder / f"s{pois}"
            scenario.mkdir()
            (scenario / "scenario.toml").write_text(
                f'[scenario]\nduration = 1800.0\n[graph]\nsource = "sumo_net"\nnet = "{net}"\npois = {pois}\n'
                '[team]\nsize = 16\n[strategy]\nname = "sebs"\n'
            )
            ours, sumo = [], []
            for k in range(args.repeats):
                # patrol-sumo's caches empty each time; Python's compiled modules kept, as installed
                env = installed_like(folder) | {"PATROL_SUMO_CACHE": str(folder / f"cache-{pois}-{k}")}
                ours.append(wall([str(PATROL), "validate", str(scenario)], env))
                sumo.append(wall(load, env))
            ratios = [a / b for a, b in zip(ours, sumo, strict=True)]
            print(
                f"  {pois:>5} POIs: validate (cold) {statistics.median(ours):.2f} s "
                f"({min(ours):.2f}-{max(ours):.2f}); SUMO loading the network "
                f"{statistics.median(sumo):.2f} s; ratio {statistics.median(ratios):.2f}"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
