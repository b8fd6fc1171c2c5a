"""One edge's true and believed trip time over time, for every belief layer (a figure).

Runs the constructed grid (SEBS, 4 agents, the study's first start set and profile instance) once
per layer with ``output.record_edges`` on one edge (by default the one the profile slows most), and
draws, per layer, what agent 0 believed of that edge at each of its decisions against the truth: the
instantaneous free-flow trip time at the current speed factor (what omniscient sees) and the time a
vehicle leaving then needs (what the oracle sees), with the trip times measured on the edge as dots.

    .venv/bin/python tools/figures/belief_traces.py [--profile blockages] [--edge U V] [-o PNG]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))
GRID = REPO / "scenarios" / "synthetic" / "paper-constructed" / "grid"
LAYERS = ("lazy", "simple", "decay", "omniscient", "decay-prior", "kalman", "kalman-adaptive", "oracle")


def main() -> int:
    """Run the layers and write the figure."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from patrol_sumo.atomic import atomic_path
    from patrol_sumo.run import run_scenario
    from patrol_sumo.run.setup import build_layout
    from patrol_sumo.run.start_sets import magesim_start_set
    from patrol_sumo.run.truth import TripOracle
    from patrol_sumo.scenario import load_scenario

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--profile", default="blockages")
    ap.add_argument("--edge", type=int, nargs=2, help="default: the edge the profile slows most")
    ap.add_argument("--duration", type=float, default=2500.0)
    ap.add_argument(
        "-o",
        "--output",
        type=Path,
        default=REPO / "results" / "paper-constructed" / "report" / "figures" / "belief_traces.png",
    )
    args = ap.parse_args()
    base = {
        "strategy.name": "sebs",
        "team.size": 4,
        "team.starts": list(magesim_start_set("grid", 25, 4, 1)),
        "scenario.duration": args.duration,
        "dynamics.source": args.profile,
        "dynamics.seed": 1,
    }
    if args.edge is None:  # the edge with the lowest mean speed factor in this instance
        from patrol_sumo.run.setup import build_plan

        probe = load_scenario(GRID, base)
        profile = build_plan(probe, build_layout(probe)).profile
        assert profile is not None
        args.edge = list(profile.edges[int(profile.factors.mean(axis=1).argmin())])
    u, v = args.edge
    base["output.record_edges"] = [[u, v]]
    fig, axes = plt.subplots(len(LAYERS), 1, figsize=(10, 1.6 * len(LAYERS) + 0.8), dpi=110, sharex=True)
    for ax, layer in zip(axes, LAYERS, strict=True):
        sc = load_scenario(GRID, base | {"belief.name": layer})
        result = run_scenario(sc)
        w = result.weights
        mine = w[(w["agent"] == 0) & (w["from_vertex"] == u) & (w["to_vertex"] == v)]
        ax.step(mine["time"], mine["true"], where="post", color="0.6", linewidth=0.9, label="true now")
        if layer == "lazy" and result.profile is not None:
            oracle = TripOracle(
                build_layout(sc), sc.vehicle, sc.sumo.step_length, result.profile, sc.duration
            )
            row = list(result.profile.edges).index((u, v))
            ts = list(range(0, int(args.duration), 5))
            ax.plot(ts, [oracle.trip_times(float(t))[row] for t in ts], color="k", linewidth=0.7,
                    label="leaving now (oracle)")  # fmt: skip
        ax.step(
            mine["time"],
            mine["believed"],
            where="post",
            color="C0",
            linewidth=1.2,
            label="believed (agent 0)",
        )
        trips = result.visits[(result.visits["from_vertex"] == u) & (result.visits["vertex"] == v)]
        trips = trips[trips["trip_time"] > 0]
        ax.plot(trips["time"], trips["trip_time"], ".", color="C3", markersize=4, label="measured trips")
        idle = result.summary["mean_idleness"]
        ax.set_ylabel(f"{layer}\n(s)", fontsize=8)
        ax.set_title(f"{layer}: mean idleness {idle:.1f} s", fontsize=8, loc="left")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=4, loc="upper right")
    axes[-1].set_xlabel("simulation time (s)")
    fig.suptitle(f"grid, SEBS, n = 4, {args.profile} (instance 1): edge {u} -> {v}", fontsize=10)
    fig.tight_layout()
    args.output.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(args.output) as tmp:
        fig.savefig(tmp, format="png")
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
