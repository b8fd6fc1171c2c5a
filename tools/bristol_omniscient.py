"""Why omniscient is worse than lazy on Bristol: a measurement.

Runs the Bristol scenario (24 h, the synthetic city profile) with SEBS, ER and MNS, 4 agents and
the study's five start sets, under lazy, omniscient, and omniscient with ``scale_free = true`` (the
truth divided by its mean ratio to the prior at each moment: it still says which edges are slower
than the others, but not that the whole city is). For each it prints the mean idleness relative to
lazy on the same runs and how far the believed trip times were from the measured ones.

    .venv/bin/python tools/bristol_omniscient.py [--jobs 2] [--agents 4]
"""

from __future__ import annotations

import argparse
import statistics
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
BRISTOL = REPO / "scenarios" / "bristol"
VARIANTS: dict[str, dict[str, Any]] = {
    "lazy": {"belief.name": "lazy"},
    "omniscient": {"belief.name": "omniscient"},
    "omniscient, scale-free": {"belief.name": "omniscient", "belief.params.scale_free": True},
}


def one_run(overrides: dict[str, Any]) -> dict[str, Any]:
    """The summary of one Bristol run."""
    from patrol_sumo.run import run_scenario
    from patrol_sumo.scenario import load_scenario

    return dict(run_scenario(load_scenario(BRISTOL, overrides)).summary)


def main() -> int:
    """Print idleness relative to lazy and the belief's trip-time error per variant and strategy."""
    from patrol_sumo.run.start_sets import magesim_start_set
    from patrol_sumo.scenario import load_scenario

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--agents", type=int, default=4)
    args = ap.parse_args()
    sc = load_scenario(BRISTOL, {})
    graph = sc.patrol_graph().graph
    strategies = ("sebs", "er", "mns")
    jobs = []
    for strategy in strategies:
        for r in range(1, 6):
            starts = list(magesim_start_set(graph.name, graph.n, args.agents, r))
            for variant in VARIANTS.values():
                jobs.append(
                    {"strategy.name": strategy, "team.size": args.agents, "team.starts": starts} | variant
                )
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        out = list(pool.map(one_run, jobs))
    k = len(VARIANTS)
    print(f"Bristol, 24 h, synthetic-city profile, n = {args.agents}, start sets 1-5")
    print(f"{'strategy':<8} {'belief':<24} {'idleness / lazy':>15} {'trip-time error':>16} {'bias':>7}")
    for s_i, strategy in enumerate(strategies):
        block = out[s_i * 5 * k : (s_i + 1) * 5 * k]
        lazy = [block[r * k]["mean_idleness"] for r in range(5)]
        for v_i, name in enumerate(VARIANTS):
            runs = [block[r * k + v_i] for r in range(5)]
            ratio = statistics.fmean(x["mean_idleness"] / y for x, y in zip(runs, lazy, strict=True))
            err = statistics.fmean(x["belief_trip_error"] for x in runs)
            bias = statistics.fmean(x["belief_trip_bias"] for x in runs)
            print(f"{strategy:<8} {name:<24} {ratio:>15.3f} {err:>15.1%} {bias:>+7.1%}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
