"""Tune our belief layers' constants on generated maps that the evaluation never uses.

The constructed study runs on the grid (5 x 5 lattice, 5.7 m) and DIAG; like the paper, which tuned
its decay rate on maps it did not test on, we tune on generated maps with profile instances of other
seeds than the study's: ``--kind lattice`` (lattices of other shapes and spacings than the grid's:
4 x 7 at 8 m, 6 x 4 at 4.5 m, 3 x 9 at 6.5 m) or ``--kind delaunay`` (random Delaunay maps: POIs
drawn uniformly in a box, at least ``--min-gap`` metres apart). Robots at 1 m/s. For each candidate
setting every (map, profile, strategy, team size) run is compared with lazy on the same run; the
mean of those ratios under the profiles is printed (lowest wins) beside the mean with no dynamics
(where a layer should not be worse than lazy).

    .venv/bin/python tools/tuning/tune_beliefs.py [--kind lattice] [--maps 3] [--duration 2500] [--jobs 2]
"""

from __future__ import annotations

import argparse
import itertools
import statistics
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

#: The candidates: belief name -> list of parameter settings.
CANDIDATES: dict[str, list[dict[str, Any]]] = {
    # the paper's layers and the bounds, for reference
    "simple": [{}],
    "decay": [{}],
    "omniscient": [{}],
    "oracle": [{}],
    "decay-prior": [{"mode": "code", "factor": f} for f in (0.9, 0.95, 0.975)]
    + [{"mode": "paper", "phi": phi} for phi in (0.001, 0.0015, 0.0025, 0.0035, 0.005, 0.01)],
    "kalman": [
        {"tau": tau, "sigma": sigma, "noise": noise, "jump": jump}
        for tau, sigma, noise, jump in itertools.product(
            (100.0, 200.0, 300.0, 600.0, 1000.0, 2000.0), (0.5, 1.0, 1.5, 2.0), (0.1, 0.3), (0.0, 2.0)
        )
    ],
    # tau, sigma, noise and jump as kalman's; where the spread starts and ends growing, and how fast
    "kalman-adaptive": [
        {"calm": c, "moving": m, "rate": r}
        for (c, m), r in itertools.product(((0.003, 0.01), (0.005, 0.015), (0.01, 0.03)), (0.02, 0.05))
    ],
}
PROFILES = ("none", "blockages", "fast-walk", "smooth-walk")  # none: a layer must not hurt there
STRATEGIES = ("sebs", "er", "mns")
TEAMS = (4, 8)


def make_map(folder: Path, seed: int, vertices: int, min_gap: float) -> Path:
    """A scenario folder with ``vertices`` random POIs (lat/lon) and Delaunay patrol edges."""
    rng = np.random.default_rng(np.random.SeedSequence([7, seed]))
    points: list[tuple[float, float]] = []
    while len(points) < vertices:
        p = (float(rng.uniform(0, 60)), float(rng.uniform(0, 40)))
        if all((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 >= min_gap**2 for q in points):
            points.append(p)
    lat0, lon0 = 51.45, -2.6  # anywhere: only distances matter
    rows = ["name,lat,lon"] + [
        f"P{i},{lat0 + y / 111_195.0:.8f},{lon0 + x / (111_195.0 * np.cos(np.radians(lat0))):.8f}"
        for i, (x, y) in enumerate(points)
    ]
    d = folder / f"random{seed}"
    d.mkdir()
    (d / "pois.csv").write_text("\n".join(rows) + "\n")
    (d / "scenario.toml").write_text(
        f'[scenario]\nname = "random{seed}"\nduration = 2500.0\nseed = 1\n'
        '[graph]\nsource = "pois"\npois = "pois.csv"\nedges = "delaunay"\ndetour = 1.0\n'
        '[vehicle]\ntype = "robot"\n[team]\nsize = 4\n[comms]\nlatency = 1.0\n'
    )
    return d


#: The lattice tuning maps: rows, columns, spacing (m); none is the study's 5 x 5 grid at 5.7 m.
LATTICES = ((4, 7, 8.0), (6, 4, 4.5), (3, 9, 6.5))


def make_lattice(folder: Path, k: int) -> Path:
    """A scenario folder with the ``k``-th lattice of :data:`LATTICES`."""
    rows, cols, spacing = LATTICES[k % len(LATTICES)]
    d = folder / f"lattice{rows}x{cols}"
    d.mkdir()
    (d / "scenario.toml").write_text(
        f'[scenario]\nname = "lattice{rows}x{cols}"\nduration = 2500.0\nseed = 1\n'
        f'[graph]\nsource = "grid"\nrows = {rows}\ncols = {cols}\nspacing = {spacing}\n'
        '[vehicle]\ntype = "robot"\n[team]\nsize = 4\n[comms]\nlatency = 1.0\n'
    )
    return d


def one_run(job: tuple[str, dict[str, Any]]) -> float:
    """Mean idleness of one run."""
    from patrol_sumo.run import run_scenario
    from patrol_sumo.scenario import load_scenario

    folder, overrides = job
    result = run_scenario(load_scenario(Path(folder), overrides))
    return float(result.summary["mean_idleness"])


def main() -> int:
    """Print the mean idleness relative to lazy of every candidate setting."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kind", choices=("lattice", "delaunay"), default="lattice")
    ap.add_argument("--maps", type=int, default=3)
    ap.add_argument("--vertices", type=int, default=30)
    ap.add_argument("--min-gap", type=float, default=5.0)
    ap.add_argument("--duration", type=float, default=2500.0)
    ap.add_argument("--only", nargs="*", default=None, help="tune only these beliefs (lazy is always run)")
    ap.add_argument(
        "--where", nargs="*", default=[], metavar="KEY=VALUE", help="only settings with these values"
    )
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        if args.kind == "lattice":
            maps = [make_lattice(Path(tmp), k) for k in range(args.maps)]
        else:
            maps = [make_map(Path(tmp), s, args.vertices, args.min_gap) for s in range(1, args.maps + 1)]
        cases = [
            {
                "scenario.duration": args.duration,
                "dynamics.source": profile,
                **({"dynamics.seed": 100 + k} if profile != "none" else {}),  # never the study's seeds 1-4
                "strategy.name": strategy,
                "team.size": n,
            }
            for k, profile in enumerate(PROFILES)
            for strategy in STRATEGIES
            for n in TEAMS
        ]
        settings = [("lazy", {})] + [
            (b, p)
            for b, ps in CANDIDATES.items()
            if args.only is None or b in args.only
            for p in ps
            if all(str(p.get(k)) == v for k, v in (w.split("=", 1) for w in args.where))
        ]
        jobs = [
            (str(m), case | {"belief.name": belief} | {f"belief.params.{k}": v for k, v in params.items()})
            for belief, params in settings
            for m in maps
            for case in cases
        ]
        with ProcessPoolExecutor(max_workers=args.jobs) as pool:
            idle = list(pool.map(one_run, jobs, chunksize=4))
    per = len(maps) * len(cases)
    lazy = np.array(idle[:per])
    dynamic = np.array([case["dynamics.source"] != "none" for _ in maps for case in cases])
    what = "lattice" if args.kind == "lattice" else "random Delaunay"
    print(f"{len(maps)} {what} maps x {len(cases)} runs, {args.duration:g} s; mean idleness / lazy")
    profile_of = np.array([case["dynamics.source"] for _ in maps for case in cases])
    shown = [p for p in PROFILES if p != "none"]
    print(f"{'belief':<12} {'dynamics':>8} {'none':>7} " + " ".join(f"{p:>11}" for p in shown) + "  params")
    for k, (belief, params) in enumerate(settings[1:], start=1):
        ratio = np.array(idle[k * per : (k + 1) * per]) / lazy
        with_dynamics, without = statistics.fmean(ratio[dynamic]), statistics.fmean(ratio[~dynamic])
        each = " ".join(f"{statistics.fmean(ratio[profile_of == p]):>11.4f}" for p in shown)
        print(f"{belief:<12} {with_dynamics:>8.4f} {without:>7.4f} {each}  {params}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
