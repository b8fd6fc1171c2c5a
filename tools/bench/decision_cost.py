"""Cost of one decision per strategy, against `random` deciding on the same views in the same run.

Strategies are built on a generated grid (no SUMO), each fed the same sequence of decision views:
random idleness tables at random vertices, with one belief matrix for the whole sequence (as under
the lazy belief) or a new matrix every decision (``--changing-beliefs``, the worst case for caches).
The ratio is the strategy's median time per decision over random's.

    .venv/bin/python tools/bench/decision_cost.py [--size 5 10] [--decisions 2000] [--changing-beliefs]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from patrol_sumo.graph.generators import grid_graph
from patrol_sumo.strategies import STRATEGIES, AgentContext, DecisionView, IdlenessEstimate


def views(size: int, count: int, changing: bool, seed: int = 0) -> list[DecisionView]:
    g = grid_graph(size, size)
    rng = np.random.default_rng(seed)
    nominal = g.nominal_matrix()
    nominal.setflags(write=False)
    out = []
    for k in range(count):
        w = nominal
        if changing:
            w = nominal * rng.uniform(0.8, 1.5, nominal.shape)
            w.setflags(write=False)
        u = int(rng.integers(g.n))
        est = IdlenessEstimate(g.n)
        est.last_visit[:] = k - rng.uniform(0, 300, g.n)
        est.visit(u, float(k))
        out.append(DecisionView(float(k), u, u, g.neighbours(u), est, w))
    return out


def time_strategy(name: str, vs: list[DecisionView], team: int, repeats: int) -> float:
    g_n = len(vs[0].weights)
    neighbours = tuple(tuple(int(j) for j in np.flatnonzero(row > 0)) for row in vs[0].weights)
    best = []
    for _ in range(repeats):
        cls = STRATEGIES.get(name)
        ctx = AgentContext(0, team, neighbours, np.zeros((g_n, 2)), np.random.default_rng(1))
        strategy = cls(cls.Params(), ctx)
        t0 = time.perf_counter()
        for v in vs:
            strategy.decide(v)
        best.append((time.perf_counter() - t0) / len(vs))
    return statistics.median(best)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, nargs="+", default=[5, 10], help="grid side (vertices = size²)")
    ap.add_argument("--decisions", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--team", type=int, default=4)
    ap.add_argument("--changing-beliefs", action="store_true")
    args = ap.parse_args()
    names = [n for n, cls in STRATEGIES if cls.__module__.startswith("patrol_sumo.")]
    beliefs = "a new belief matrix every decision" if args.changing_beliefs else "one belief matrix"
    print(f"{args.decisions} decisions, {beliefs}, median of {args.repeats}; ratio = time / random's")
    for size in args.size:
        vs = views(size, args.decisions, args.changing_beliefs)
        time_strategy("random", vs, args.team, 1)  # warm-up, so the baseline is not the cold run
        base = time_strategy("random", vs, args.team, args.repeats)
        print(f"\ngrid {size}x{size} ({size * size} vertices): random {base * 1e6:.1f} µs/decision")
        print(f"{'strategy':<12} {'µs/decision':>12} {'ratio':>8}")
        for name in names:
            t = time_strategy(name, vs, args.team, args.repeats)
            print(f"{name:<12} {t * 1e6:>12.1f} {t / base:>8.1f}")


if __name__ == "__main__":
    main()
