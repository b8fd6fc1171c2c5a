"""``patrol-sumo diagnose``: statistics on hand-worked series, the model, SUMO pilots, the report."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import REPO, sweep_in_the_graph_world
from patrol_sumo.diagnosis import GainModel, Statistics, diagnose, measure, recorded_run, run_pilot
from patrol_sumo.diagnosis.model import Gain, recommend
from patrol_sumo.diagnosis.statistics import edge_timescales, rank_stability, revisit_intervals
from patrol_sumo.errors import InputError
from patrol_sumo.scenario import load_scenario

GRID = REPO / "scenarios" / "synthetic" / "paper-constructed" / "grid"


def _statistics(**given: float) -> Statistics:
    """Statistics of a made-up pilot: the given fields, plausible values for the rest."""
    base = dict(
        mean_edge_correlation=0.1, dynamics_timescale=200.0, revisit_interval=200.0, timescale_to_revisit=1.0,
        rank_stability=0.7, route_spread=0.4, revisit_autocorrelation=0.4, dynamics_amplitude=0.3,
        changing_edges=10, edges=10, edges_driven=10, edges_driven_twice=10, timescale_censored=0.0,
        pilot_seconds=1000.0,
        sample_interval=1.0,
    )  # fmt: skip
    base |= given
    base["timescale_to_revisit"] = base["dynamics_timescale"] / base["revisit_interval"]
    return Statistics(**base)


def test_the_timescale_of_a_step_is_where_its_autocorrelation_falls_below_one_over_e() -> None:
    # two blocks of 50 samples: demeaned ±0.5, so the biased autocorrelation at lag k is 1 − 3k/100,
    # below 1/e = 0.3679 first at k = 22; with 5 s between samples: 110 s
    step = np.array([[1.0] * 50 + [2.0] * 50, [3.0] * 100])
    lags, never = edge_timescales(step, 5.0)
    assert lags.tolist() == [110.0] and never.tolist() == [False]  # the constant edge is left out


def test_the_revisit_interval_is_the_mean_gap_between_trip_starts_over_an_edge() -> None:
    trips = pd.DataFrame(
        {  # starts on (0, 1) at 10, 40 and 100 s (two agents), one trip on (1, 0), one start row
            "time": [20.0, 45.0, 110.0, 60.0, 0.0],
            "trip_time": [10.0, 5.0, 10.0, 8.0, 0.0],
            "from_vertex": [0, 0, 0, 1, 2],
            "vertex": [1, 1, 1, 0, 2],
            "agent": [0, 1, 0, 1, 0],
        }
    )
    gaps = revisit_intervals(trips, [(0, 1), (1, 0), (1, 2)])
    assert gaps[0] == 45.0 and math.isnan(gaps[1]) and math.isnan(gaps[2])


def test_rank_stability_is_one_for_a_fixed_order_and_minus_one_for_a_reversed_one() -> None:
    fixed = np.array([[1.0, 1.1, 1.2, 1.3], [2.0, 2.1, 2.2, 2.3], [3.0, 3.1, 3.2, 3.3]])
    assert rank_stability(fixed, 1) == pytest.approx(1.0)
    flip = np.array([[1.0, 3.0], [2.0, 2.0], [3.0, 1.0]])
    assert rank_stability(flip, 1) == pytest.approx(-1.0)
    assert math.isnan(rank_stability(flip, 5))  # a lag longer than the record


def test_measure_puts_them_together() -> None:
    series = np.array([[1.0, 2.0, 1.0, 2.0], [2.0, 1.0, 2.0, 1.0]])  # anti-correlated
    trips = pd.DataFrame(  # (0, 1) starts at 1 and 5 s, (1, 0) at 2 and 8 s: gaps 4 and 6 s
        {
            "time": [2.0, 6.0, 3.0, 9.0],
            "trip_time": [1.0] * 4,
            "from_vertex": [0, 0, 1, 1],
            "vertex": [1, 1, 0, 0],
        }
    )
    s = measure(series, 2.0, np.array([1.0, 3.0]), trips, [(0, 1), (1, 0)])
    assert s.mean_edge_correlation == pytest.approx(-1.0)
    assert s.route_spread == pytest.approx(0.5)  # std 1 over mean 2
    assert s.revisit_interval == 5.0 and s.edges_driven_twice == 2 and s.edges == 2
    assert s.dynamics_amplitude == pytest.approx(1 / 3)  # each edge: std 0.5 over mean 1.5
    # the revisit (5 s) is 2 samples of 2 s on; over 4 samples the autocorrelation at lag 2 is
    # (0.25 + 0.25) / 1 = 0.5 (±0.5 twice over a sum of squares of 1)
    assert s.revisit_autocorrelation == pytest.approx(0.5)
    # an edge driven once counts as the longest: with two of three, the median is the larger;
    # an edge never driven is not part of the patrol
    once = pd.concat(
        [trips, pd.DataFrame({"time": [4.0], "trip_time": [1.0], "from_vertex": [1], "vertex": [2]})]
    )
    three = measure(np.vstack([series, series[:1]]), 2.0, np.ones(3), once, [(0, 1), (1, 0), (1, 2)])
    assert three.revisit_interval == 6.0 and three.edges_driven == 3
    unused = measure(np.vstack([series, series[:1]]), 2.0, np.ones(3), trips, [(0, 1), (1, 0), (1, 2)])
    assert unused.revisit_interval == 5.0 and unused.edges_driven == 2
    assert s.pilot_seconds == 8.0 and s.changing_edges == 2


def test_the_model_fits_a_linear_truth_exactly_and_recommends_lazy_below_its_worth(tmp_path: Path) -> None:
    rng = np.random.default_rng(np.random.SeedSequence(7))
    x = rng.normal(size=(40, 4))
    y = 0.05 + x @ np.array([0.02, -0.01, 0.03, -0.04])
    groups = np.repeat(np.arange(8), 5)
    model, held_out = GainModel.fit(x, {"decay": y}, groups, alpha=1e-9)
    assert np.allclose(held_out["decay"], y, atol=1e-6)
    fit = model.layers["decay"]
    assert abs(fit.error_low) < 1e-6 and abs(fit.error_high) < 1e-6
    (tmp_path / "model.json").write_text(model.to_json(), encoding="utf-8")  # the JSON keeps every number
    again = GainModel.load(tmp_path / "model.json")
    s = _statistics(mean_edge_correlation=0.2, dynamics_timescale=300.0, revisit_interval=150.0)
    assert again.predict(s) == model.predict(s)
    assert json.loads(model.to_json())["features"][0] == "log_timescale_to_revisit"
    assert recommend({"simple": Gain(0.004, -0.1, 0.1), "decay": Gain(0.009, -0.1, 0.1)}) == "lazy"
    assert recommend({"simple": Gain(0.004, -0.1, 0.1), "decay": Gain(0.05, -0.1, 0.1)}) == "decay"


def test_a_pilot_on_sumo_measures_blockages_and_is_deterministic() -> None:
    sc = load_scenario(GRID, {"dynamics.source": "blockages", "scenario.duration": 1200.0})
    first, second = diagnose(sc), diagnose(sc)
    assert first.statistics == second.statistics
    s = first.statistics
    from patrol_sumo.run.setup import build_plan

    profile = build_plan(sc).profile
    within = profile.factors[:, profile.times < 1200.0]
    assert s.edges == 80 and s.changing_edges == int((within.min(axis=1) != within.max(axis=1)).sum()) > 20
    assert abs(s.mean_edge_correlation) < 0.2  # independent per edge, as the paper makes them
    assert 100 < s.dynamics_timescale < 400 and 100 < s.revisit_interval < 600
    assert s.route_spread == pytest.approx(0.0, abs=1e-9)  # every grid edge is alike
    doc = first.as_dict()
    for key in ("mean_edge_correlation", "dynamics_timescale", "revisit_interval", "rank_stability",
                "route_spread", "predicted_gain", "recommended_belief", "pilot_seconds"):  # fmt: skip
        assert key in doc
    assert set(doc["predicted_gain"]) == {"simple", "decay", "kalman-adaptive"}
    assert doc["recommended_belief"] in {"lazy", "simple", "decay", "kalman-adaptive"}
    assert doc["pilot_seconds"] == 1200.0


def test_a_recorded_run_gives_the_pilots_numbers(tmp_path: Path) -> None:
    from patrol_sumo.run import run_scenario, write_run

    sc = load_scenario(
        GRID, {"dynamics.source": "smooth-walk", "scenario.duration": 800.0, "scenario.world": "graph"}
    )
    folder = write_run(run_scenario(sc), tmp_path)
    recorded = recorded_run(folder)
    assert recorded is not None
    assert recorded.statistics() == run_pilot(sc).statistics()


def test_no_dynamics_is_a_statement_and_a_short_pilot_says_how_long_it_needs() -> None:
    none = diagnose(load_scenario(GRID, {"scenario.world": "graph"}))
    assert not none.dynamics and none.recommended_belief == "lazy"
    assert "every belief layer equals lazy here" in none.sentences[0]
    assert all(g.gain == 0.0 for g in none.predicted_gain.values())
    sc = load_scenario(GRID, {"dynamics.source": "blockages", "scenario.world": "graph"})
    short = r"--duration: 60: a pilot of 60 s let the team drive \d+ of the \d+ patrol edges it drove twice "
    with pytest.raises(InputError, match=short + r".*it needs about \d+ s: give --duration \d+"):
        diagnose(sc, 60.0)


def test_the_shipped_model_is_the_fitted_one() -> None:
    model = GainModel.load()
    assert set(model.layers) == {"simple", "decay", "kalman-adaptive"}
    assert model.fitted_on["configurations"] == len(
        pd.read_csv(REPO / "results" / "diagnose" / "training.csv")
    )
    s = _statistics(
        mean_edge_correlation=0.9, dynamics_timescale=5000.0, revisit_interval=1000.0, route_spread=0.8
    )
    p = model.predict(s)
    assert all(g.low <= g.gain <= g.high for g in p.values())


def test_a_grid_of_another_size_gets_distinct_starts_for_every_start_set() -> None:
    from patrol_sumo.run.start_sets import magesim_start_set

    for r in range(1, 6):  # MAGESim's 5 x 5 lists are not a 4 x 6 grid's (25 would wrap onto 1)
        starts = magesim_start_set("grid", 24, 8, r)
        assert len(set(starts)) == 8 and all(0 <= v < 24 for v in starts)
    assert magesim_start_set("grid", 25, 4, 1) == (7, 9, 12, 19)  # MAGESim's own, shifted by 1


@pytest.mark.slow
def test_the_report_diagnoses_a_studys_configurations_beside_their_gains(tmp_path: Path) -> None:
    from patrol_sumo.cli.main import main

    (tmp_path / "study").mkdir()
    (tmp_path / "study" / "sweep.toml").write_text(
        f'[sweep]\nname = "d"\nscenarios = ["{GRID}"]\n[factors]\n'
        '"belief.name" = ["lazy", "decay", "simple"]\n"team.size" = [2, 4]\nstart_set = [1, 2]\n'
        '[fixed]\n"dynamics.source" = "blockages"\n"scenario.duration" = 1500.0\n',
        encoding="utf-8",
    )
    results = sweep_in_the_graph_world(tmp_path / "study", tmp_path / "results")
    assert main(["report", str(results)]) == 0
    text = (results / "report" / "report.md").read_text(encoding="utf-8")
    assert "## Does handling dynamics pay here? (diagnose)" in text
    table = pd.read_csv(results / "report" / "tables" / "diagnose.csv")
    assert len(table) == 4 and set(table["belief"]) == {"decay", "simple"}  # 2 team sizes x 2 layers
    runs = pd.read_parquet(results / "runs.parquet")
    lazy = runs[runs["belief"] == "lazy"].set_index(["agents", "start_set"])["mean_idleness"]
    decay = runs[runs["belief"] == "decay"].set_index(["agents", "start_set"])["mean_idleness"]
    want = (1 - decay / lazy).groupby("agents").mean()
    got = table[table["belief"] == "decay"].set_index("agents")["gain"]
    assert np.allclose(got.sort_index().to_numpy(), want.sort_index().to_numpy())
    assert (results / "report" / "figures" / "diagnose.png").stat().st_size > 10_000


def test_the_cli_prints_one_json_object_or_a_table(capsys: pytest.CaptureFixture[str]) -> None:
    from patrol_sumo.cli.main import main

    args = ["diagnose", str(GRID), "--set", "scenario.world=graph", "--set", "dynamics.source=smooth-walk"]
    assert main([*args, "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["pilot_seconds"] == 2500.0 and doc["dynamics"] is True
    assert doc["recommended_belief"] in {"lazy", "simple", "decay", "kalman-adaptive"}
    assert set(doc["predicted_gain"]["decay"]) == {"gain", "low", "high"}
    assert main([*args, "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("grid: a 2,500 s pilot (sebs, 4 agents, lazy) took ")
    assert f"recommended belief: {doc['recommended_belief']}" in out
    assert main(["diagnose", str(GRID), "--set", "scenario.world=graph", "--no-progress"]) == 0
    assert "No dynamics" in capsys.readouterr().out


@pytest.mark.slow
def test_a_users_sumo_demand_is_the_truth_of_its_pilot(tmp_path: Path) -> None:
    import sys

    sys.path.insert(0, str(Path(__file__).parent))
    from user_scenarios import jam_config, patrol_folder

    # too much demand for a small grid: queues
    sc = load_scenario(patrol_folder(tmp_path / "scenario", jam_config(tmp_path / "city"), "jam"))
    assert sc.dynamics.__class__.__name__ == "NoDynamics"  # no dynamics source: the demand is the user's
    record = run_pilot(sc)
    assert record.interval == 30.0 and record.series.shape[1] == math.ceil(sc.duration / 30.0)
    s = record.statistics()
    assert s.changing_edges > 0  # the queues are seen, not free flow
    assert (record.series >= record.free_flow[:, None] * 0.999).all()  # delays only add
