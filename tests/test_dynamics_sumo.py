"""Dynamics on SUMO: speed edits, beliefs reacting to a blocked edge, background traffic, reuse."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest

from conftest import REPO, write_scenario
from patrol_sumo.errors import InputError
from patrol_sumo.run import run_scenario, write_run
from patrol_sumo.run.runner import RunResult
from patrol_sumo.scenario import load_scenario
from test_sumo_runs import GRID, ring_scenario


def run(folder: Path, **overrides: Any) -> RunResult:
    return run_scenario(load_scenario(folder, overrides))


def ring_edges(k: int) -> list[list[int]]:
    return [[i, (i + 1) % k] for i in range(k)]


def test_speed_factor_tenth_makes_trips_ten_times_longer(tmp_path: Path) -> None:
    folder = ring_scenario(tmp_path, 6, 20.0, 2500.0)
    free = run(folder, **{"scenario.duration": 300.0}).visits
    slow = run(
        folder, **{"dynamics.source": "closures", "dynamics.edges": ring_edges(6), "dynamics.factor": 0.1}
    )
    trips = slow.visits[slow.visits["trip_time"] > 0]["trip_time"].iloc[1:]  # the first has an insertion step
    nominal = 20.0  # length / speed
    # at 0.1 m/s the 0.1 m ramps are negligible: 200.1 s, reported at the next whole step
    assert len(trips) >= 10 and (trips / nominal).between(10.0, 10.1).all()
    assert (free[free["trip_time"] > 0]["trip_time"].iloc[1:] == 21.0).all()  # 20 s cruise + 1 s of ramps
    assert slow.summary["speed_edits"] == 12  # each of the 12 directed roads once, at t = 0


def test_factor_above_one_lets_vehicles_drive_faster(tmp_path: Path) -> None:
    folder = ring_scenario(tmp_path, 6, 20.0, 300.0)
    fast = run(
        folder, **{"dynamics.source": "closures", "dynamics.edges": ring_edges(6), "dynamics.factor": 2.0}
    )
    trips = fast.visits[fast.visits["trip_time"] > 0]["trip_time"].iloc[1:]
    # 2 m/s with 1 m/s² ramps: 20/2 + 2/2 + 2/2 = 12 s
    assert (trips == 12.0).all()


def test_only_changed_roads_are_edited(tmp_path: Path) -> None:
    folder = ring_scenario(tmp_path, 6, 20.0, 600.0)
    r = run(
        folder,
        **{
            "dynamics.source": "closures",
            "dynamics.edges": [[0, 1]],
            "dynamics.start": 100,
            "dynamics.end": 400,
        },
    )
    assert r.summary["speed_edits"] == 4  # roads 0->1 and 1->0, slowed at 100 s and restored at 400 s


@pytest.fixture(scope="module")
def small_grid_with_a_blocked_edge(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_scenario(
        tmp_path_factory.mktemp("blocked"),
        """
        [scenario]
        duration = 2500.0
        [graph]
        source = "grid"
        rows = 3
        cols = 3
        [team]
        size = 2
        [strategy]
        name = "sebs"
        [dynamics]
        source = "closures"
        edges = [[0, 1]]
        factor = 0.1
        """,
    )


def traversals(result: RunResult, u: int, v: int) -> int:
    f, t = result.visits["from_vertex"], result.visits["vertex"]
    return int((((f == u) & (t == v)) | ((f == v) & (t == u))).sum())


@pytest.mark.parametrize("strategy", ["sebs", "er"])
def test_beliefs_that_learn_avoid_a_blocked_edge(small_grid_with_a_blocked_edge: Path, strategy: str) -> None:
    counts = {}
    for belief in ("lazy", "simple", "decay", "omniscient"):
        counts[belief] = sum(
            traversals(
                run(
                    small_grid_with_a_blocked_edge,
                    **{"strategy.name": strategy, "belief.name": belief, "scenario.seed": seed},
                ),
                0,
                1,
            )
            for seed in (1, 2, 3)
        )
    # measured (seeds 1-3 summed): sebs lazy 72, simple 3, decay 31, omniscient 2; er lazy 168,
    # simple 23, decay 56, omniscient 20. Decay is the slowest learner (it relaxes back towards the
    # mean belief), at 0.43 and 0.33 of lazy; 0.6 leaves room for seed-to-seed spread.
    assert counts["lazy"] >= 40, counts
    for belief in ("simple", "decay", "omniscient"):
        assert counts[belief] < 0.6 * counts["lazy"], counts


def test_background_traffic_slows_patrol_trips(city: Path) -> None:
    base = {"strategy.name": "sebs", "scenario.duration": 1800.0}
    free = run(city, **base).summary
    busy = run(city, **base, **{"dynamics.source": "traffic", "dynamics.period": 1.0}).summary
    # measured: 45.2 s without, 74.9 s with one background car a second (ratio 1.66)
    assert busy["mean_trip_time"] > 1.3 * free["mean_trip_time"], (
        free["mean_trip_time"],
        busy["mean_trip_time"],
    )
    assert busy["dynamics"] == "traffic" and busy["profile_digest"] is None


def test_omniscient_belief_is_the_profile_truth() -> None:
    r = run(
        GRID,
        **{
            "strategy.name": "sebs",
            "belief.name": "omniscient",
            "dynamics.source": "blockages",
            "dynamics.seed": 5,
            "output.record_edges": [[0, 1], [5, 10], [12, 13]],
            "scenario.duration": 800.0,
        },
    )
    w = r.weights
    assert len(w) == 3 * (len(r.visits)) and (w["believed"] == w["true"]).all()
    assert r.profile is not None
    idx = r.profile.index
    for row in w.sample(40, random_state=0).itertuples():
        blocked = r.profile.at(row.time)[idx[(row.from_vertex, row.to_vertex)]] < 0.5
        # 5.7 m at 0.1 m/s: 57 s + 0.1 s of ramps -> 58 s; free flow 5.7 + 1 -> 7 s
        assert row.true == (58.0 if blocked else 7.0)


def test_lazy_belief_keeps_the_prior_while_the_truth_moves() -> None:
    r = run(
        GRID,
        **{
            "dynamics.source": "fast-walk",
            "dynamics.seed": 2,
            "output.record_edges": [[0, 1]],
            "scenario.duration": 400.0,
        },
    )
    w = r.weights
    assert (w["believed"] == 7.0).all() and w["true"].nunique() > 5


def test_matched_runs_share_one_profile_instance(tmp_path: Path) -> None:
    def digest(**o: Any) -> str:
        return str(
            run(GRID, **{"dynamics.source": "smooth-walk", "scenario.duration": 200.0, **o}).summary[
                "profile_digest"
            ]
        )

    fixed = digest(**{"dynamics.seed": 9})
    assert digest(**{"dynamics.seed": 9, "strategy.name": "mns", "belief.name": "decay"}) == fixed
    assert digest(**{"dynamics.seed": 9, "scenario.seed": 2}) == fixed  # another start set, same instance
    assert digest(**{"scenario.seed": 1}) != digest(**{"scenario.seed": 2})  # unset: follows the run seed


def test_a_saved_profile_replays_the_same_run(tmp_path: Path) -> None:
    first = run(GRID, **{"strategy.name": "sebs", "dynamics.source": "blockages", "dynamics.seed": 4})
    folder = write_run(first, tmp_path / "results")
    saved = folder / "profile.parquet"
    assert saved.exists() and json.loads((folder / "summary.json").read_text())["profile_digest"]
    again = run(GRID, **{"strategy.name": "sebs", "dynamics.source": "file", "dynamics.file": str(saved)})
    assert again.summary["profile_digest"] == first.summary["profile_digest"]
    pd.testing.assert_frame_equal(again.visits, first.visits)


def test_noisy_prior_is_shared_by_the_team_and_recorded() -> None:
    r = run(
        GRID,
        **{"belief.noise": 0.4, "output.record_edges": [[0, 1], [1, 2]], "scenario.duration": 300.0},
    )
    assert r.summary["prior_noise"] == 0.4 and 0 <= r.summary["prior_noise_clipped_fraction"] < 0.05
    per_agent = r.weights.groupby(["from_vertex", "to_vertex"])["believed"].nunique()
    assert (per_agent == 1).all()  # lazy + one shared draw: every agent believes the same value
    believed = r.weights.groupby(["from_vertex", "to_vertex"])["believed"].first().to_numpy()
    assert not np.allclose(believed, 7.0)


def test_dynamics_settings_are_validated(tmp_path: Path) -> None:
    body = (GRID / "scenario.toml").read_text() + '\n[dynamics]\nsource = "blockages"\nopen_man = 3\n'
    with pytest.raises(InputError) as err:
        load_scenario(write_scenario(tmp_path / "a", body))
    assert "dynamics.open_man: unknown parameter" in str(err.value)
    body = (GRID / "scenario.toml").read_text() + '\n[dynamics]\nsource = "replay"\nfile = "nope.csv"\n'
    with pytest.raises(InputError, match="dynamics.file: file not found: nope.csv"):
        load_scenario(write_scenario(tmp_path / "b", body))
    with pytest.raises(InputError, match="dynamics.source: expected one of blockages, closures, fast-walk"):
        load_scenario(GRID, {"dynamics.source": "rain"})


@pytest.mark.parametrize(
    ("folder", "settings"),
    [
        ("bristol", []),
        ("synthetic/grid", ["dynamics.source=blockages", "dynamics.seed=2", "scenario.duration=600"]),
    ],
)
def test_plot_profile_shows_the_profile_the_run_applies(
    folder: str, settings: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from patrol_sumo.cli.main import main, parse_setting

    scenario_dir = REPO / "scenarios" / folder
    sets = [x for s in settings for x in ("--set", s)]
    assert main(["plot-profile", str(scenario_dir), "-o", str(tmp_path / "p.png"), *sets]) == 0
    printed = capsys.readouterr().out
    overrides = dict(parse_setting(s) for s in settings) | {"scenario.duration": 600.0}
    run = run_scenario(load_scenario(scenario_dir, overrides))
    assert f"digest {run.summary['profile_digest']}" in printed


@pytest.mark.slow
@pytest.mark.parametrize("folder", [GRID, REPO / "scenarios" / "bristol" / "roads"])
def test_speeds_written_only_for_used_roads_give_the_same_run(folder: Path) -> None:
    from patrol_sumo.run.simulation import Simulation

    faults = [{"kind": "breakdown", "agent": 1, "at": 300.5, "until": 700.0}]
    over: dict[str, Any] = {"scenario.duration": 1200.0, "faults": faults}
    if folder == GRID:
        over |= {"strategy.name": "sebs", "dynamics.source": "smooth-walk", "dynamics.seed": 2}
    runs = []
    for extra in ((), ("--max-depart-delay", "-1")):  # any extra SUMO argument: every road's speed written
        with Simulation(load_scenario(folder, over | {"sumo.extra_args": list(extra)})) as sim:
            sim.run()
            stats = sim._world._stats  # type: ignore[union-attr]
            runs.append((sim.result(), stats.speed_edits, stats.speed_calls))
    (deferred, edits, calls), (everywhere, edits_all, calls_all) = runs
    assert edits == edits_all == calls_all > 0 and calls < edits * (0.5 if folder == GRID else 0.8)
    pd.testing.assert_frame_equal(deferred.visits, everywhere.visits)
    assert deferred.summary["mean_idleness"] == everywhere.summary["mean_idleness"]
