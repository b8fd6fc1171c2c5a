"""Every strategy end to end on SUMO, the ordering the issue asks for, and comms on the grid."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd
import pytest

from conftest import DIAG_MAP, write_scenario
from patrol_sumo.run import run_scenario
from patrol_sumo.run.runner import RunResult
from patrol_sumo.scenario import load_scenario
from patrol_sumo.strategies import STRATEGIES
from test_sumo_runs import GRID

ALL_STRATEGIES = [name for name, cls in STRATEGIES if cls.__module__.startswith("patrol_sumo.")]
TEAM_SIZES = (1, 2, 4, 8, 16)


def run(folder: Path, **overrides: Any) -> RunResult:
    return run_scenario(load_scenario(folder, overrides))


@pytest.fixture(scope="module")
def diag(tmp_path_factory: pytest.TempPathFactory) -> Path:
    body = (GRID / "scenario.toml").read_text()
    body = body.replace(
        'source = "grid"\nrows = 5\ncols = 5\nspacing = 5.7',
        f'source = "patrolling_sim"\nfile = "{DIAG_MAP}"',
    ).replace('name = "grid"', 'name = "diag"')
    return write_scenario(tmp_path_factory.mktemp("diag"), body)


def check_patrol(result: RunResult, n: int) -> None:
    visits: pd.DataFrame = result.visits
    moved = visits[visits["trip_time"] > 0]
    assert sorted(moved["agent"].unique()) == list(range(n)), "every agent made trips"
    edges = set(zip(moved["from_vertex"], moved["vertex"], strict=True))
    graph_edges = {(u, v) for u, v in load_edges(result)}
    assert edges <= graph_edges, "every trip follows one edge of the patrol graph"
    assert (moved["trip_time"] >= 1).all()
    assert 0 < result.summary["mean_idleness"] < result.scenario.duration


def load_edges(result: RunResult) -> tuple[tuple[int, int], ...]:
    return result.scenario.patrol_graph().graph.edges


@pytest.mark.parametrize("n", TEAM_SIZES)
@pytest.mark.parametrize("strategy", ALL_STRATEGIES)
def test_every_strategy_patrols_the_grid(strategy: str, n: int) -> None:
    result = run(GRID, **{"strategy.name": strategy, "team.size": n, "scenario.duration": 150.0})
    check_patrol(result, n)


@pytest.mark.parametrize("n", TEAM_SIZES)
@pytest.mark.parametrize("strategy", ALL_STRATEGIES)
def test_every_strategy_patrols_diag_floor1(diag: Path, strategy: str, n: int) -> None:
    result = run(diag, **{"strategy.name": strategy, "team.size": n, "scenario.duration": 150.0})
    check_patrol(result, n)


@pytest.mark.parametrize("strategy", ["sebs", "er", "mns"])
def test_coordinating_strategies_beat_random_on_the_grid(strategy: str) -> None:
    # grid, 4 agents, lazy belief, no dynamics, 2500 s (the scenario's defaults), three seeds
    for seed in (1, 2, 3):
        ours = run(GRID, **{"strategy.name": strategy, "scenario.seed": seed}).summary["mean_idleness"]
        rand = run(GRID, **{"strategy.name": "random", "scenario.seed": seed}).summary["mean_idleness"]
        assert ours < rand, f"{strategy} seed {seed}: {ours:.2f} s vs random {rand:.2f} s"


def test_sebs_without_comms_range_is_less_coordinated() -> None:
    for seed in (1, 2, 3):
        full = run(GRID, **{"strategy.name": "sebs", "scenario.seed": seed})
        deaf = run(GRID, **{"strategy.name": "sebs", "scenario.seed": seed, "comms.range": 0.0})
        assert full.summary["messages_out_of_range"] == 0 and full.summary["messages_delivered"] > 0
        assert deaf.summary["messages_delivered"] == 0
        assert deaf.summary["messages_out_of_range"] == 3 * deaf.summary["messages_sent"]
        # without intentions and shared visits, agents crowd the same vertices: idleness goes up.
        # Measured on seeds 1-3: 38.99/33.32/38.64 s deaf against 24.40/25.14/25.22 s (x1.60, 1.33,
        # 1.53); 1.15 is below the smallest with margin, far above run-to-run noise (same seed: 0).
        assert deaf.summary["mean_idleness"] > 1.15 * full.summary["mean_idleness"]
        # losing every message is the same as hearing nobody
        lost = run(GRID, **{"strategy.name": "sebs", "scenario.seed": seed, "comms.loss": 1.0})
        pd.testing.assert_frame_equal(lost.visits, deaf.visits)


def test_finite_range_and_loss_are_seeded_and_in_between() -> None:
    a = run(GRID, **{"strategy.name": "sebs", "comms.range": 10.0, "comms.loss": 0.3})
    b = run(GRID, **{"strategy.name": "sebs", "comms.range": 10.0, "comms.loss": 0.3})
    pd.testing.assert_frame_equal(a.visits, b.visits)
    s = a.summary
    assert 0.2 < s["messages_lost"] / s["messages_sent"] < 0.4
    assert s["messages_out_of_range"] > 0 and s["messages_delivered"] > 0
