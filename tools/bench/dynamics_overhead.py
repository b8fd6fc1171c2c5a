"""Cost of the dynamics: a run with speed edits against the same run without dynamics.

fast-walk and smooth-walk edit nearly every road every second (the worst case); blockages edits a
few roads rarely. The ratio is wall time with dynamics / without, medians of the repeats.

    .venv/bin/python tools/bench/dynamics_overhead.py [--agents 4] [--repeats 3] [--belief lazy]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from patrol_sumo.run import run_scenario
from patrol_sumo.scenario import load_scenario

GRID = Path(__file__).resolve().parents[2] / "scenarios" / "synthetic" / "grid"


def timed(overrides: dict[str, object], repeats: int) -> tuple[float, dict[str, object]]:
    sc = load_scenario(GRID, overrides)
    run_scenario(sc)  # warm-up: builds and caches the network
    times, summary = [], {}
    for _ in range(repeats):
        t0 = time.perf_counter()
        summary = run_scenario(sc).summary
        times.append(time.perf_counter() - t0)
    return statistics.median(times), summary


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--agents", type=int, default=4)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--belief", default="lazy")
    ap.add_argument("--strategy", default="sebs")
    args = ap.parse_args()
    common = {"team.size": args.agents, "belief.name": args.belief, "strategy.name": args.strategy}
    base, _ = timed(common, args.repeats)
    print(f"grid, {args.strategy}/{args.belief}, n={args.agents}, 2500 s, median of {args.repeats}")
    print(f"{'dynamics':<12} {'wall s':>8} {'ratio':>6} {'speed edits':>12}")
    print(f"{'none':<12} {base:>8.3f} {1.0:>6.2f} {0:>12}")
    for source in ("blockages", "smooth-walk", "fast-walk"):
        t, s = timed(common | {"dynamics.source": source, "dynamics.seed": 1}, args.repeats)
        print(f"{source:<12} {t:>8.3f} {t / base:>6.2f} {s['speed_edits']:>12}")


if __name__ == "__main__":
    main()
