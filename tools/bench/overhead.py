"""Controller overhead: a patrol run against bare SUMO driving the same vehicles on the same routes.

For each team size the patrol run (libsumo, the grid scenario) is run once; its visits are then
turned into fixed routes with the same stops, and bare SUMO (libsumo step loop, no controller) drives
them for the same duration. Patrol and bare runs then alternate, so that a slow spell of the machine
hits both. The ratio is patrol wall time / bare wall time, medians of the repeats.

    .venv/bin/python tools/bench/overhead.py [--agents 1 4 16] [--repeats 7] [--duration 2500] [--strategy cr]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import libsumo

from patrol_sumo.run import run_scenario
from patrol_sumo.run.runner import build_layout
from patrol_sumo.scenario import load_scenario
from patrol_sumo.world.layout import JunctionLayout
from patrol_sumo.world.sumo_world import VTYPE

GRID = Path(__file__).resolve().parents[2] / "scenarios" / "synthetic" / "grid"


def fixed_routes(result, layout: JunctionLayout, path: Path) -> int:
    """Write one vehicle per agent with the route and stops the patrol run drove; return the stop count."""
    spec = result.scenario.vehicle
    lines = [
        "<routes>",
        f'  <vType id="{VTYPE}" length="{spec.length}" minGap="{spec.min_gap}" width="{spec.width}" '
        f'accel="{spec.accel}" decel="{spec.decel}" maxSpeed="{spec.max_speed}" sigma="0" speedDev="0"/>',
    ]
    stops = 0
    for agent, own in result.visits.sort_values("time").groupby("agent"):
        verts = own["vertex"].tolist()
        trip = layout.first_trip(verts[0], verts[1])
        edges, trip_stops = list(trip.edges), [trip]
        for a, b in zip(verts[1:], verts[2:], strict=False):
            trip = layout.trip(edges[-1], a, b)
            edges += list(trip.edges[1:])
            trip_stops.append(trip)
        lines.append(
            f'  <vehicle id="patrol{agent}" type="{VTYPE}" depart="0" departPos="0" departSpeed="0" '
            'departLane="0">'
        )
        lines.append(f'    <route edges="{" ".join(edges)}"/>')
        for t in trip_stops:
            lines.append(
                f'    <stop lane="{t.stop_edge}_0" endPos="{t.stop_pos:.3f}" duration="{spec.dwell}"/>'
            )
        lines.append("  </vehicle>")
        stops += len(trip_stops)
    lines.append("</routes>\n")
    path.write_text("\n".join(lines))
    return stops


def bare_run(net: Path, routes: Path, duration: float, step: float) -> tuple[float, int]:
    """Wall time of libsumo stepping the fixed routes, and the stops it reached."""
    t0 = time.perf_counter()
    libsumo.start(
        [
            "sumo",
            "-n",
            str(net),
            "-r",
            str(routes),
            "--step-length",
            str(step),
            "--no-step-log",
            "true",
            "--no-warnings",
            "true",
            "--time-to-teleport",
            "-1",
            "--duration-log.disable",
            "true",
        ]
    )
    stops = 0
    while libsumo.simulation.getTime() < duration:
        libsumo.simulationStep()
        stops += len(libsumo.simulation.getStopStartingVehiclesIDList())
    libsumo.close()
    return time.perf_counter() - t0, stops


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--agents", type=int, nargs="+", default=[1, 4, 16])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--duration", type=float, default=2500.0)
    ap.add_argument("--strategy", default="cr", help="registered strategy of the patrol run")
    args = ap.parse_args()
    print(f"grid, {args.strategy}/lazy, {args.duration:g} s, libsumo, median of {args.repeats}")
    print(f"{'n':>3} {'patrol s':>9} {'bare s':>8} {'ratio':>6} {'trips':>6} {'bare stops':>10}")
    for n in args.agents:
        sc = load_scenario(
            GRID,
            {"team.size": n, "scenario.duration": args.duration, "strategy.name": args.strategy},
        )
        layout = build_layout(sc)
        assert isinstance(layout, JunctionLayout)
        result = run_scenario(sc)  # the routes the bare run drives (and a warm-up)
        patrol_times, bare_times = [], []
        with tempfile.TemporaryDirectory() as tmp:
            routes = Path(tmp) / "fixed.rou.xml"
            fixed_routes(result, layout, routes)
            for _ in range(args.repeats):
                t0 = time.perf_counter()
                run_scenario(sc)
                patrol_times.append(time.perf_counter() - t0)
                wall, bare_stops = bare_run(layout.net_file, routes, args.duration, sc.sumo.step_length)
                bare_times.append(wall)
        p, b = statistics.median(patrol_times), statistics.median(bare_times)
        print(f"{n:>3} {p:>9.3f} {b:>8.3f} {p / b:>6.2f} {result.summary['trips']:>6} {bare_stops:>10}")


if __name__ == "__main__":
    main()
