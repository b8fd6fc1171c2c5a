"""End to end on a real SUMO (libsumo): rings, the grid, determinism, the CLI."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import REPO, write_scenario
from patrol_sumo.run import run_scenario, write_run
from patrol_sumo.scenario import load_scenario
from patrol_sumo.world.layout import STOP_BEFORE_END
from patrol_sumo.world.vehicles import VehicleSpec

GRID = REPO / "scenarios" / "synthetic" / "grid"


def ring_scenario(tmp_path: Path, k: int, length: float, duration: float, step: float = 1.0) -> Path:
    return write_scenario(
        tmp_path / f"ring{k}",
        f"""
        [scenario]
        duration = {duration}
        seed = 4
        [graph]
        source = "ring"
        vertices = {k}
        edge_length = {length}
        [vehicle]
        type = "robot"
        [sumo]
        step_length = {step}
        [team]
        size = 1
        starts = [0]
        [strategy]
        name = "cr"
        """,
    )


def hand_mean_idleness(k: int, first: float, trip: float, horizon: float) -> float:
    """Mean idleness of a single agent going round a k-ring: vertex 0 at t=0, then one vertex per trip."""
    total = 0.0
    for i in range(k):
        times = [0.0] if i == 0 else []
        t = first + (i - 1) * trip if i > 0 else first + (k - 1) * trip
        while t <= horizon:
            times.append(t)
            t += k * trip
        points = [0.0, *times, horizon]
        total += sum((b - a) ** 2 / 2 for a, b in zip(points, points[1:], strict=False))
    return total / (k * horizon)


def test_single_cr_agent_goes_round_a_ring_and_matches_hand_idleness(tmp_path: Path) -> None:
    k, length, T, step = 6, 20.0, 2000.0, 1.0
    sc = load_scenario(ring_scenario(tmp_path, k, length, T, step))
    result = run_scenario(sc)
    seq = result.visits["vertex"].tolist()
    direction = (seq[1] - seq[0]) % k
    assert direction in (1, k - 1)
    assert all((b - a) % k == direction for a, b in zip(seq, seq[1:], strict=False)), "not cyclic"

    # By hand: rest-to-rest over L with v=1 m/s, a=b=1 m/s² takes L/v + v/2a + v/2b = 21 s. The first trip
    # starts on the road (not at the previous stop), so it is STOP_BEFORE_END shorter, plus the step in
    # which SUMO inserts the vehicle.
    robot = VehicleSpec.preset("robot")
    trip = robot.rest_to_rest_time(length)
    first = robot.rest_to_rest_time(length - STOP_BEFORE_END) + step
    assert trip == pytest.approx(21.0)
    measured_trips = result.visits["trip_time"].iloc[2:]
    # Tolerance: SUMO advances in whole steps, so each trip is within one step of the kinematic time.
    assert (measured_trips - trip).abs().max() <= step
    expected = hand_mean_idleness(k, first, trip, T)
    # The hand schedule may drift by at most one step per lap from SUMO's; over the run that moves the
    # time-average by well under half a step, so 0.5 s (< 1 % of ~63 s) is the tolerance.
    assert result.summary["mean_idleness"] == pytest.approx(expected, abs=0.5)
    assert expected == pytest.approx(k * trip / 2, rel=0.05)  # the steady sawtooth, as a sanity bound


def test_grid_visit_intervals_are_sums_of_measured_trips() -> None:
    sc = load_scenario(GRID, {"team.size": 2, "scenario.duration": 600.0, "team.starts": [6, 18]})
    result = run_scenario(sc)
    visits = result.visits
    robot = sc.vehicle
    trips = visits[visits["trip_time"] > 0]
    # every trip covers one 5.7 m edge: at least the kinematic time, at most a few steps more (U-turns)
    assert trips["trip_time"].min() >= robot.rest_to_rest_time(5.7) - 1.0
    assert trips["trip_time"].max() <= robot.rest_to_rest_time(5.7) + 3.0
    for _agent, own in visits.groupby("agent"):
        own = own.sort_values("time")
        # an agent's visit times are its start plus the running sum of its measured trips (no dwell)
        assert own["time"].iloc[1:].tolist() == pytest.approx(own["trip_time"].iloc[1:].cumsum().tolist())
        assert (own["from_vertex"].iloc[1:].to_numpy() == own["vertex"].iloc[:-1].to_numpy()).all()
    # the monitor's per-vertex intervals are the gaps between the visit times of that vertex
    pooled = []
    for _, per_vertex in visits.groupby("vertex"):
        pooled += per_vertex["time"].sort_values().diff().dropna().tolist()
    assert result.summary["interval_count"] == len(pooled)
    assert result.summary["global_interval_mean"] == pytest.approx(sum(pooled) / len(pooled))
    # one agent cannot come back to a vertex faster than out and back over its shortest edge
    shortest = trips["trip_time"].min()
    for _, own in visits.groupby(["agent", "vertex"]):
        assert (own["time"].sort_values().diff().dropna() >= 2 * shortest - 1e-9).all()


def test_same_seed_same_summary_and_random_seeds_differ(tmp_path: Path) -> None:
    def summary(seed: int) -> str:
        sc = load_scenario(
            GRID, {"strategy.name": "random", "scenario.seed": seed, "scenario.duration": 500.0}
        )
        folder = write_run(run_scenario(sc), tmp_path / f"out{seed}-{len(list(tmp_path.iterdir()))}")
        return (folder / "summary.json").read_text()

    a, b, c = summary(1), summary(1), summary(2)
    assert a == b
    assert json.loads(a)["mean_idleness"] != json.loads(c)["mean_idleness"]
    assert json.loads(a)["starts"] != json.loads(c)["starts"]  # the seed draws the start vertices too


def test_traci_backend_gives_the_libsumo_results() -> None:
    sc = load_scenario(GRID, {"scenario.duration": 300.0})
    lib = run_scenario(sc, backend="libsumo")
    tra = run_scenario(sc, backend="traci")
    assert lib.summary == tra.summary
    pd.testing.assert_frame_equal(lib.visits, tra.visits)


def test_cli_run_on_the_grid_writes_readable_results(tmp_path: Path) -> None:
    out = tmp_path / "results"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "patrol_sumo.cli.main",
            "run",
            str(GRID),
            "--agents",
            "4",
            "--output",
            str(out),
            "--plot",
            "--no-progress",
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    assert "mean idleness" in proc.stdout
    (run_dir,) = (out / "grid").iterdir()
    summary = json.loads((run_dir / "summary.json").read_text())
    assert summary["agents"] == 4 and summary["duration"] == 2500.0 and len(summary["starts"]) == 4
    visits = pd.read_parquet(run_dir / "visits.parquet")
    idleness = pd.read_parquet(run_dir / "idleness.parquet")
    assert list(visits.columns) == ["time", "agent", "vertex", "from_vertex", "trip_time"]
    assert sorted(visits["agent"].unique()) == [0, 1, 2, 3]
    assert list(idleness.columns) == ["time", "vertex", "idleness"]
    assert idleness["time"].nunique() == 251 and idleness["vertex"].nunique() == 25
    # the sampled series agrees with the exact time-average within the sampling error
    assert idleness["idleness"].mean() == pytest.approx(summary["mean_idleness"], rel=0.1)
    manifest = json.loads((run_dir / "manifest.json").read_text())
    assert manifest["sumo_version"] == "1.28.0" and manifest["seed"] == 1
    for key in ("python_version", "package_version", "started_at", "finished_at", "git_commit", "cpu"):
        assert key in manifest
    assert manifest["libraries"]["numpy"] == np.__version__  # what can move a result's last bits
    assert (run_dir / "idleness.png").stat().st_size > 10_000
    assert json.loads((run_dir / "config.json").read_text())["team"]["size"] == 4
    assert not [p for p in (out / "grid").iterdir() if p.name.startswith(".")]  # no temp leftovers
