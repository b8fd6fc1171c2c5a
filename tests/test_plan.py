"""``plan``: the smallest team meeting a target, against a brute-force sweep of every size, on SUMO.

The search itself is checked on made-up metrics (no SUMO): it must find what a brute force over
every size finds, with fewer runs, stop early where a size is clearly decided, and confirm the
neighbour below. Then on real SUMO runs of the grid: the same answer as a sweep of every size
(and the same run ids), a killed plan resumed to the same answer with no run done twice, and the
cost columns of a scenario with background traffic against its runs without the fleet.
"""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import patrol_sumo
from patrol_sumo.errors import InputError
from patrol_sumo.planning import Target, TeamSearch, Verdict, bound, parse_target, parse_teams
from patrol_sumo.sweep import LocalExecutor, load_sweep, run_sweep

GRID = """[scenario]
name = "plan-grid"
duration = 1000.0
seed = 1
[graph]
source = "grid"
rows = 4
cols = 4
spacing = 5.7
[vehicle]
type = "robot"
[sumo]
step_length = 1.0
[team]
size = 2
[strategy]
name = "cr"
"""


# --- targets --------------------------------------------------------------------------------------


def test_targets_parse_with_their_direction() -> None:
    t = parse_target("p95_vertex_interval<=900")
    assert (t.metric, t.value, t.higher_is_better) == ("p95_vertex_interval", 900.0, False)
    assert t.met_by(900.0) and not t.met_by(900.5)
    s = parse_target("share_within:900 >= 95%")
    assert (s.metric, s.within, s.name) == ("share_within", 900.0, "share_within_900")
    assert s.value == pytest.approx(0.95)
    assert s.met_by(0.96) and not s.met_by(0.94)
    assert parse_teams("2..16") == (2, 16) and parse_teams("5") == (5, 5)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("idleness<=3", "unknown metric 'idleness'"),
        ("mean_idleness>=3", "better lower"),
        ("share_within:900<=0.9", "better higher"),
        ("share_within>=0.9", "SECONDS"),
        ("share_within:900>=1.5", "share in (0, 1]"),
        ("mean_idleness<=", "mean_idleness<=VALUE"),
        ("mean_idleness<=-3", "number >= 0"),
    ],
)
def test_a_malformed_target_says_what_was_expected(text: str, words: str) -> None:
    with pytest.raises(InputError) as err:
        parse_target(text)
    assert words in str(err.value) and "--target" in str(err.value)


# --- the search on made-up metrics ----------------------------------------------------------------


def _drive(search: TeamSearch, metric) -> int:  # type: ignore[no-untyped-def]
    """Run ``search`` on ``metric(size, replication)``; return the runs it asked for."""
    runs = 0
    while (ask := search.request()) is not None:
        size, reps = ask
        runs += reps - len(search.values.get(size, []))
        search.record(size, [metric(size, r) for r in range(1, reps + 1)])
    return runs


def _brute(metric, target: Target, lo: int, hi: int, reps: int, conf: float) -> int | None:  # type: ignore[no-untyped-def]
    for size in range(lo, hi + 1):
        b = bound([metric(size, r) for r in range(1, reps + 1)], conf)
        if target.met_by(b.low if target.higher_is_better else b.high):
            return size
    return None


def _noisy(size: int, r: int) -> float:
    rng = np.random.default_rng([size, r])
    return 3000.0 / size + 40.0 * rng.standard_normal()


@pytest.mark.parametrize("ceiling", [250.0, 400.0, 600.0, 1100.0, 3100.0])
def test_the_search_finds_what_a_brute_force_finds_with_fewer_runs(ceiling: float) -> None:
    target = Target("mean_idleness", ceiling)
    search = TeamSearch(target, 1, 32, replications=6, confidence=0.95)
    runs = _drive(search, _noisy)
    assert search.answer == _brute(_noisy, target, 1, 32, 6, 0.95)
    assert runs == search.runs < 32 * 6
    answer = search.answer
    assert answer is not None and len(search.values[answer]) == 6  # the answer has every replication
    if answer > 1:
        assert len(search.values[answer - 1]) == 6 and search.verdict(answer - 1) is Verdict.NOT_MET


def test_the_search_doubles_then_bisects_and_stops_early_on_clear_sizes() -> None:
    target = Target("mean_idleness", 400.0)
    search = TeamSearch(target, 1, 32, replications=6, confidence=0.95)
    _drive(search, _noisy)
    # 3000/k against 400: 1, 2, 4 clearly fail, 8 clearly passes; bisection 6 and 7 both fail
    assert search.tried[:4] == [1, 2, 4, 8] and search.answer == 8
    assert search.verdict(1) is Verdict.CLEARLY_NOT_MET and len(search.values[1]) == 3
    assert len(search.values[4]) == 3  # clearly decided: no more replications


def test_a_share_is_a_floor() -> None:
    target = parse_target("share_within:60>=0.9")
    search = TeamSearch(target, 1, 20, replications=4, confidence=0.9)

    def share(size: int, r: int) -> float:
        return min(1.0, 0.1 * size + 0.01 * r)

    _drive(search, share)
    assert search.answer == _brute(share, target, 1, 20, 4, 0.9) == 9


def test_a_flip_on_the_last_replications_moves_the_answer() -> None:
    # size 5's first three replications clearly pass; its last three do not: the answer is 6
    target = Target("mean_idleness", 100.0)

    def metric(size: int, r: int) -> float:
        if size == 5:
            return 80.0 + (0.1 * r if r <= 3 else 40.0)
        return 200.0 if size < 5 else 50.0 + r

    search = TeamSearch(target, 1, 8, replications=6, confidence=0.95)
    _drive(search, metric)
    assert search.verdict(5) is Verdict.NOT_MET
    assert search.answer == 6 == _brute(metric, target, 1, 8, 6, 0.95)


def test_a_target_no_size_meets_says_the_best_bound() -> None:
    target = Target("mean_idleness", 10.0)
    search = TeamSearch(target, 1, 8, replications=3, confidence=0.95)
    _drive(search, _noisy)
    assert search.answer is None and search.tried == [1, 2, 4, 8]
    best = search.best()
    assert best is not None and best[0] == 8


def test_bounds_are_students_t() -> None:
    b = bound([10.0, 12.0, 14.0], 0.95)
    # mean 12, s = 2, t(0.95, 2) = 2.919986: 12 ± 2.919986 * 2 / sqrt(3)
    assert b.mean == 12.0 and b.high == pytest.approx(12 + 2.919986 * 2 / math.sqrt(3), rel=1e-6)
    assert bound([math.inf, 3.0], 0.95).high == math.inf


# --- on SUMO --------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def brute(tmp_path_factory: pytest.TempPathFactory) -> dict[str, object]:
    """Every size 1..6 with 4 seeds, as an ordinary sweep: each size's bound and the brute answer."""
    root = tmp_path_factory.mktemp("plan")
    scenario = root / "grid"
    scenario.mkdir()
    (scenario / "scenario.toml").write_text(GRID, encoding="utf-8")
    sweep = root / "brute"
    sweep.mkdir()
    (sweep / "sweep.toml").write_text(
        '[sweep]\nname = "brute"\nscenarios = ["../grid"]\n'
        '[factors]\n"team.size" = [1, 2, 3, 4, 5, 6]\n"scenario.seed" = [1, 2, 3, 4]\n',
        encoding="utf-8",
    )
    outcome = run_sweep(load_sweep(sweep), LocalExecutor(2), output=root / "results")
    assert outcome.failed == 0 and outcome.finished == 24
    runs = pd.read_parquet(outcome.folder / "runs.parquet")
    per_size = {k: g.sort_values("seed")["mean_idleness"].tolist() for k, g in runs.groupby("agents")}
    highs = {k: bound(v, 0.95).high for k, v in per_size.items()}
    # a ceiling between the bounds of 2 and 3 robots, so the answer is not at an end of the range
    ceiling = (highs[2] + highs[3]) / 2
    answer = next((k for k in sorted(highs) if highs[k] <= ceiling), None)
    return {
        "root": root,
        "scenario": scenario,
        "runs": runs,
        "per_size": per_size,
        "ceiling": ceiling,
        "answer": answer,
    }


@pytest.fixture(scope="module")
def planned(brute: dict[str, object]) -> patrol_sumo.PlanResult:
    root = brute["root"]
    assert isinstance(root, Path)
    return patrol_sumo.plan(
        brute["scenario"],  # type: ignore[arg-type]
        target=f"mean_idleness<={brute['ceiling']!r}",
        teams=(1, 6),
        replications=4,
        output=root / "plan",
        executor=LocalExecutor(2),
    )


@pytest.mark.slow
def test_a_plan_answers_as_a_sweep_of_every_size_with_fewer_runs(
    brute: dict[str, object], planned: patrol_sumo.PlanResult
) -> None:
    assert planned.answers == {"cr": brute["answer"]} and brute["answer"] == 3
    assert planned.runs < 24 == planned.brute_force_runs
    runs = brute["runs"]
    assert isinstance(runs, pd.DataFrame)
    # the plan's runs are the sweep's: the same run ids, the same figures
    plan_runs = pd.read_parquet(planned.folder / "runs.parquet")
    assert set(plan_runs["run_id"]) <= set(runs["run_id"])
    merged = plan_runs.merge(runs, on="run_id", suffixes=("", "_brute"))
    assert len(merged) == len(plan_runs) and (merged["mean_idleness"] == merged["mean_idleness_brute"]).all()
    per_size = brute["per_size"]
    assert isinstance(per_size, dict)
    for row in planned.table.itertuples():
        values = per_size[row.team_size][: row.replications]
        assert row.mean == pytest.approx(float(np.mean(values)))
    # the table is plan.csv; the answer is its sentence
    csv = pd.read_csv(planned.folder / "plan.csv")
    assert list(csv["team_size"]) == list(planned.table["team_size"])
    assert csv.loc[csv["answer"], "team_size"].tolist() == [3]
    assert planned.sentences["cr"].startswith("3 cars (cr) keep mean_idleness <= ")
    assert "; 2 cars do not: upper bound" in planned.sentences["cr"]
    assert (planned.folder / "plan.png").stat().st_size > 10_000
    per_run = pd.read_csv(planned.folder / "plan_runs.csv")
    assert len(per_run) == planned.runs and set(per_run["run_id"]) == set(plan_runs["run_id"])
    assert "3 cars (cr) keep" in (planned.folder / "plan.md").read_text(encoding="utf-8")


def _summaries(folder: Path) -> dict[Path, int]:
    """Finished runs' summaries (a run being written sits in a hidden temporary folder until renamed)."""
    found = {}
    for p in (folder / "runs").rglob("summary.json"):
        if any(part.startswith(".") for part in p.relative_to(folder).parts):
            continue
        try:
            found[p] = p.stat().st_mtime_ns
        except FileNotFoundError:  # renamed away as we looked
            continue
    return found


@pytest.mark.slow
def test_a_killed_plan_resumes_to_the_same_answer_running_nothing_twice(
    brute: dict[str, object], planned: patrol_sumo.PlanResult, tmp_path: Path
) -> None:
    out = tmp_path / "plan"
    cmd = [
        sys.executable, "-m", "patrol_sumo.cli.main", "plan", str(brute["scenario"]),
        "--target", f"mean_idleness<={brute['ceiling']!r}", "--teams", "1..6", "--replications", "4",
        "--jobs", "1", "--no-progress", "--output", str(out),
    ]  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    deadline = time.monotonic() + 120
    while len(_summaries(out)) < 5 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    before = _summaries(out)
    assert 5 <= len(before) < planned.runs, "the plan was not stopped part-way"
    done = subprocess.run(cmd, capture_output=True, text=True, check=True)
    after = _summaries(out)
    assert {p: after[p] for p in before} == before  # no run done before was run again
    assert len(after) == planned.runs
    assert f"({planned.runs - len(before)} run now;" in done.stdout
    assert planned.sentences["cr"] + "." in done.stdout.splitlines()
    resumed = pd.read_csv(out / "plan.csv")
    pd.testing.assert_frame_equal(resumed, pd.read_csv(planned.folder / "plan.csv"))


@pytest.mark.slow
def test_the_cost_to_traffic_is_paired_with_runs_without_the_fleet(tmp_path: Path) -> None:
    sys.path.insert(0, str(Path(__file__).parent))
    from user_scenarios import patrol_folder, seeded_config

    folder = patrol_folder(tmp_path / "scenario", seeded_config(tmp_path / "city"), "city")
    result = patrol_sumo.plan(
        folder, "mean_idleness<=1000", teams="1..2", replications=2, output=tmp_path / "p",
        executor=LocalExecutor(2),
    )  # fmt: skip
    assert result.answers == {"sebs": 1} and result.baseline_runs == 2
    runs = pd.read_parquet(tmp_path / "p" / "runs.parquet")
    base = runs[runs["agents"] == 0].set_index("seed")
    assert sorted(base.index) == [3, 4] and (base["traffic_departed"] > 0).all()
    fleet = runs[runs["agents"] == 1].set_index("seed")
    row = result.table.set_index("team_size").loc[1]
    added = (fleet["traffic_mean_travel_time"] - base["traffic_mean_travel_time"]).mean()
    assert row["added_travel_time_s"] == pytest.approx(added)
    pct = 100 * added / base["traffic_mean_travel_time"].mean()
    assert row["added_travel_time_pct"] == pytest.approx(pct)
    assert row["traffic_teleports"] == pytest.approx(fleet["traffic_teleports"].mean())
    hours = fleet["duration"] / 3600
    assert row["fleet_km_per_h"] == pytest.approx((fleet["patrol_distance"] / 1000 / hours).mean())
    assert row["fleet_co2_kg_per_h"] == pytest.approx((fleet["patrol_co2"] / 1000 / hours).mean())
    assert row["fleet_km_per_h"] > 0
    md = (tmp_path / "p" / "plan.md").read_text(encoding="utf-8")
    assert "traffic +s" in md and "2 without the fleet" in md
    summary = json.loads(next((tmp_path / "p" / "runs").rglob("summary.json")).read_text(encoding="utf-8"))
    assert "p95_vertex_interval" in summary


def test_a_sweep_folder_is_planned_at_each_level_of_its_other_factors(tmp_path: Path) -> None:
    (tmp_path / "grid").mkdir()
    (tmp_path / "grid" / "scenario.toml").write_text(GRID, encoding="utf-8")
    (tmp_path / "study").mkdir()
    (tmp_path / "study" / "sweep.toml").write_text(
        '[sweep]\nname = "study"\nscenarios = ["../grid"]\n[factors]\n"belief.name" = ["lazy", "simple"]\n'
        '"team.size" = [4]\nstart_set = [1, 2, 3, 4, 5]\n[fixed]\n"scenario.duration" = 600.0\n',
        encoding="utf-8",
    )
    result = patrol_sumo.plan(
        tmp_path / "study", "mean_idleness<=1000", teams="1..2", replications=2, output=tmp_path / "p",
        executor=LocalExecutor(2),
    )  # fmt: skip
    # one answer per belief; the team size is the plan's, the start sets are its replications
    assert result.answers == {"cr, belief=lazy": 1, "cr, belief=simple": 1}
    runs = pd.read_parquet(tmp_path / "p" / "runs.parquet")
    assert set(runs["belief"]) == {"lazy", "simple"} and set(runs["start_set"]) == {1, 2}
    assert set(runs["agents"]) == {1} and (runs["duration"] == 600.0).all()
    from patrol_sumo.run.start_sets import magesim_start_set

    for row in runs.itertuples():
        assert row.starts == ",".join(str(v) for v in magesim_start_set("grid", 16, 1, row.start_set))


def test_a_size_that_does_worse_than_a_smaller_one_does_not_end_the_search() -> None:
    # 8 cars do worse than 4 (a gridlock in their runs, say): the sizes between 4 and 8 are searched
    target = Target("mean_idleness", 700.0)

    def metric(size: int, r: int) -> float:
        return 2000.0 + 10 * r if size == 8 else _noisy(size, r) / 5 * 4 + 100

    search = TeamSearch(target, 1, 16, replications=5, confidence=0.95)
    _drive(search, metric)
    brute = _brute(metric, target, 1, 16, 5, 0.95)
    assert brute is not None and brute < 8 and search.answer == brute
    assert search.runs < 16 * 5
