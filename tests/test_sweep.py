"""Sweeps: expansion and ids, resume after SIGKILL, crash and timeout isolation, jobs and executors agree."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pandas as pd
import pytest

from conftest import REPO
from patrol_sumo.errors import InputError
from patrol_sumo.run.start_sets import magesim_start_set
from patrol_sumo.sweep import LocalExecutor, expand, load_sweep, prepare, run_sweep

GRID = REPO / "scenarios" / "synthetic" / "grid"
METRICS = ["run_id", "mean_idleness", "max_idleness", "visits", "trips", "starts"]


def make_sweep(folder: Path, body: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copytree(GRID, folder / "grid", dirs_exist_ok=True)
    (folder / "sweep.toml").write_text(textwrap.dedent(body), encoding="utf-8")
    return folder


SMALL = """
    [sweep]
    name = "small"
    scenarios = ["grid"]
    [factors]
    "strategy.name" = ["sebs", "cr"]
    "team.size" = [1, 2, 4]
    "scenario.seed" = [1, 2]
    [fixed]
    "scenario.duration" = 300.0
    [[exclude]]
    "strategy.name" = "cr"
    "team.size" = [1, 2]
"""


def test_product_expansion_filters_and_stable_ids(tmp_path: Path) -> None:
    spec = load_sweep(make_sweep(tmp_path / "a", SMALL))
    tasks = expand(spec)
    assert len(tasks) == 2 * 3 * 2 - 2 * 2  # cr with 1 or 2 agents excluded
    assert all(t.overrides["scenario.duration"] == 300.0 for t in tasks)
    ids = [r.key for r in prepare(spec)]
    assert len(set(ids)) == len(ids) == 8
    # the same sweep elsewhere gives the same ids
    moved = load_sweep(make_sweep(tmp_path / "elsewhere" / "b", SMALL))
    assert [r.key for r in prepare(moved)] == ids
    only = load_sweep(make_sweep(tmp_path / "c", SMALL + '\n[[only]]\n"team.size" = 4\n'))
    assert len(expand(only)) == 4


def test_table_valued_factors_set_keys_together(tmp_path: Path) -> None:
    body = """
        [sweep]
        scenarios = ["grid"]
        [factors]
        dynamics = [{ source = "none" }, { source = "blockages", seed = 3 }]
        start_set = [1, 2]
    """
    tasks = expand(load_sweep(make_sweep(tmp_path / "t", body)))
    assert [t.overrides.get("dynamics.seed") for t in tasks] == [None, None, 3, 3]
    runs = prepare(load_sweep(tmp_path / "t"))
    # start set 1 for the grid with 4 agents: MAGESim base [7, 9, 12, 19] shifted by 1 (0-based ids)
    assert runs[0].overrides["team.starts"] == [7, 9, 12, 19]


def test_magesim_start_sets() -> None:
    # spec §7: grid n = 1 uses 14, 16, 19, 23, 3 (1-based)
    assert [magesim_start_set("grid", 25, 1, r)[0] + 1 for r in range(1, 6)] == [14, 16, 19, 23, 3]
    assert magesim_start_set("DIAG_floor1", 60, 2, 2) == (11, 52)
    assert magesim_start_set("grid", 25, 16, 1) == tuple(range(1, 17))  # fallback 1..16 shifted by 1


def test_bad_sweeps_list_every_problem(tmp_path: Path) -> None:
    body = """
        [sweep]
        scenarios = ["grid", "nowhere"]
        timeout = -1
        [factors]
        "strategy.name" = ["sebs", "nope"]
        "team.size" = 4
    """
    with pytest.raises(InputError) as err:
        prepare(load_sweep(make_sweep(tmp_path / "bad", body)))
    text = str(err.value)
    assert "sweep.scenarios[1]: no scenario.toml in nowhere" in text
    assert "sweep.timeout" in text and "factors.team.size: expected a non-empty list" in text
    body_ok = body.replace(', "nowhere"', "").replace("timeout = -1", "").replace('"team.size" = 4', "")
    with pytest.raises(
        InputError, match=r"strategy.name: unknown strategy 'nope'.*\(in the run strategy.name=nope\)"
    ):
        prepare(load_sweep(make_sweep(tmp_path / "bad2", body_ok)))


def summaries(folder: Path) -> pd.DataFrame:
    df = pd.read_parquet(folder / "runs.parquet")
    return df.sort_values("run_id")[METRICS].reset_index(drop=True)


@pytest.mark.slow
def test_jobs_one_and_two_give_identical_results(tmp_path: Path) -> None:
    spec = load_sweep(make_sweep(tmp_path / "s", SMALL))
    one = run_sweep(spec, LocalExecutor(1), output=tmp_path / "r1")
    two = run_sweep(spec, LocalExecutor(2), output=tmp_path / "r2")
    assert one.finished == two.finished == 8 and one.failed == two.failed == 0
    pd.testing.assert_frame_equal(summaries(one.folder), summaries(two.folder))
    again = run_sweep(spec, LocalExecutor(2), output=tmp_path / "r2")
    assert again.skipped == 8 and again.finished == 0  # resumed: nothing left to do


PLUGIN = """
import os, time
from patrol_sumo.strategies import STRATEGIES, Decision, Strategy

@STRATEGIES.register("test-raise")
class Raise(Strategy):
    summary = "raises at its third decision"
    def __init__(self, params, context):
        super().__init__(params, context)
        self.k = 0
    def decide(self, view):
        self.k += 1
        if self.k == 3:
            raise RuntimeError("boom")
        return Decision(view.neighbours[0])

@STRATEGIES.register("test-die")
class Die(Strategy):
    summary = "kills its process"
    def decide(self, view):
        os._exit(3)

@STRATEGIES.register("test-hang")
class Hang(Strategy):
    summary = "never decides"
    def decide(self, view):
        time.sleep(600)
"""


@pytest.mark.slow
def test_crashes_and_timeouts_are_recorded_and_the_sweep_goes_on(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "plugins").mkdir()
    (tmp_path / "plugins" / "crashy_plugin.py").write_text(PLUGIN)
    monkeypatch.syspath_prepend(str(tmp_path / "plugins"))
    monkeypatch.setenv(
        "PYTHONPATH", str(tmp_path / "plugins") + os.pathsep + os.environ.get("PYTHONPATH", "")
    )
    body = """
        [sweep]
        scenarios = ["grid"]
        plugins = ["crashy_plugin"]
        timeout = 8
        [factors]
        "strategy.name" = ["cr", "test-raise", "test-die", "test-hang", "sebs"]
        [fixed]
        "scenario.duration" = 200.0
    """
    spec = load_sweep(make_sweep(tmp_path / "crash", body))
    out = run_sweep(spec, LocalExecutor(2, spec.timeout, spec.plugins), output=tmp_path / "r")
    assert (out.finished, out.failed) == (2, 3)
    df = pd.read_parquet(out.folder / "runs.parquet").set_index("strategy")
    assert df.loc["cr", "status"] == df.loc["sebs", "status"] == "ok"
    raised = df.loc["test-raise", "error"]
    assert df.loc["test-raise", "status"] == "failed" and raised.startswith(
        "run grid/test-raise-lazy-n4-seed1-"
    )
    assert "strategy Raise (" in raised and "raised RuntimeError: boom (at crashy_plugin.py:14)" in raised
    assert "worker died (exit code 3)" in df.loc["test-die", "error"]
    assert re.fullmatch(
        r"run grid/test-hang-lazy-n4-seed1-\w{8}: timed out after 8 s", df.loc["test-hang", "error"]
    )
    docs = [json.loads(p.read_text()) for p in (out.folder / "failures").glob("*.json")]
    assert len(docs) == 3
    boom = next(d for d in docs if "boom" in d["error"])  # the one line, and its traceback beside it
    assert "Traceback" in boom["traceback"] and 'raise RuntimeError("boom")' in boom["traceback"]
    assert set(out.errors.values()) == set(df[df["status"] == "failed"]["error"])


def test_failed_runs_alike_are_grouped_into_one_line() -> None:
    from patrol_sumo.sweep.runner import grouped_errors

    keys = [f"grid/x-n4-seed{k}-{k}a{k}b{k}c{k}d" for k in range(1, 6)]
    errors = {
        key: f"run {key}: strategy S (s.py) at t = {10 * k} s, agent {k} at vertex {k + 1}: chose vertex 9"
        for k, key in enumerate(keys, start=1)
    } | {"diag/y": "run diag/y: timed out after 8 s"}
    lines = grouped_errors(errors)
    assert len(lines) == 2 and lines[1] == "run diag/y: timed out after 8 s"
    assert lines[0].startswith("run grid/x-n4-seed1-1a1b1c1d: strategy S (s.py) at t = 10 s")
    assert lines[0].endswith("(and 4 more runs alike: grid/x-n4-seed2-2a2b2c2d, grid/x-n4-seed3-3a3b3c3d, "
                             "grid/x-n4-seed4-4a4b4c4d and 1 more)")  # fmt: skip


def test_sumo_refusing_a_factors_options_is_named_at_the_factor(tmp_path: Path) -> None:
    body = """
        [sweep]
        scenarios = ["grid"]
        [factors]
        "sumo.extra_args" = [["--bogus"]]
        [fixed]
        "scenario.duration" = 20.0
    """
    spec = load_sweep(make_sweep(tmp_path / "bogus", body))
    out = run_sweep(spec, LocalExecutor(1, spec.timeout, spec.plugins), output=tmp_path / "r")
    ((key, error),) = out.errors.items()
    where = f"{tmp_path / 'bogus' / 'sweep.toml'}: factors.sumo.extra_args"
    assert error.startswith(f"run {key}: {where}: SUMO rejected its options ['--bogus']"), error


KILL_SWEEP = """
    [sweep]
    name = "killed"
    scenarios = ["grid"]
    [factors]
    "strategy.name" = ["sebs", "cr", "random"]
    "scenario.seed" = [1, 2, 3, 4, 5, 6]
"""


@pytest.mark.slow
def test_resume_after_sigkill_gives_exactly_the_uninterrupted_results(tmp_path: Path) -> None:
    folder = make_sweep(tmp_path / "k", KILL_SWEEP)
    cmd = [sys.executable, "-m", "patrol_sumo.cli.main", "sweep", str(folder), "--jobs", "2", "--no-progress"]
    killed_root = tmp_path / "killed-results"
    proc = subprocess.Popen(
        [*cmd, "--output", str(killed_root)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE
    )
    runs_dir = killed_root / "killed" / "runs" / "grid"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if runs_dir.exists() and len([p for p in runs_dir.iterdir() if not p.name.startswith(".")]) >= 4:
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    finished_before = len([p for p in runs_dir.iterdir() if not p.name.startswith(".")])
    assert 4 <= finished_before < 18, "the sweep was killed in the middle"
    time.sleep(1.0)  # orphaned workers notice the driver is gone and exit
    resumed = subprocess.run([*cmd, "--output", str(killed_root)], capture_output=True, text=True, check=True)
    assert "already done" in resumed.stdout
    clean = subprocess.run(
        [*cmd, "--output", str(tmp_path / "clean")], capture_output=True, text=True, check=True
    )
    assert clean.returncode == 0
    a, b = summaries(killed_root / "killed"), summaries(tmp_path / "clean" / "killed")
    assert len(a) == 18 and a["run_id"].is_unique
    pd.testing.assert_frame_equal(a, b)
    leftovers = [p for p in runs_dir.iterdir() if p.name.startswith(".")]
    assert leftovers == [] and all((p / "summary.json").exists() for p in runs_dir.iterdir())


@pytest.mark.slow
def test_ray_executor_gives_the_local_rows(tmp_path: Path) -> None:
    pytest.importorskip("ray", reason="the ray extra is not installed")
    from patrol_sumo.sweep import RayExecutor

    # n = 4 only: the exclusion of small cr teams would match nothing, which a sweep refuses
    body = SMALL.replace('"team.size" = [1, 2, 4]', '"team.size" = [4]').split("[[exclude]]")[0]
    spec = load_sweep(make_sweep(tmp_path / "ray", body))
    local = run_sweep(spec, LocalExecutor(2), output=tmp_path / "local")
    ray = run_sweep(spec, RayExecutor(2), output=tmp_path / "ray-results")
    assert ray.finished == local.finished == 4
    pd.testing.assert_frame_equal(summaries(local.folder), summaries(ray.folder))


def test_an_edited_input_file_reruns_exactly_the_runs_that_read_it(tmp_path: Path) -> None:
    from patrol_sumo.graph import grid_graph

    folder = make_sweep(
        tmp_path / "s",
        """
        [sweep]
        name = "edited"
        scenarios = ["grid"]
        [factors]
        "strategy.name" = ["cr", "sebs"]
        dynamics = [{ source = "none" }, { source = "replay", file = "times.csv" }]
        [fixed]
        "scenario.duration" = 300.0
        """,
    )
    edges = grid_graph().edges

    def write_table(slow: float) -> None:
        rows = [
            f"{u},{v},{t},{7.0 * (slow if (u, v) == (6, 7) and t else 1.0)}"
            for u, v in edges
            for t in (0, 100)
        ]
        (folder / "grid" / "times.csv").write_text("from,to,time,travel_time\n" + "\n".join(rows) + "\n")

    write_table(1.0)
    spec = load_sweep(folder)
    first = run_sweep(spec, LocalExecutor(1), output=tmp_path / "r")
    assert first.finished == 4
    before = pd.read_parquet(first.folder / "runs.parquet").set_index("run_id")
    write_table(20.0)  # same path, new contents
    again = run_sweep(load_sweep(folder), LocalExecutor(1), output=tmp_path / "r")
    assert again.skipped == 2 and again.finished == 2  # the two replay runs, not the two without dynamics
    after = pd.read_parquet(again.folder / "runs.parquet").set_index("run_id")
    replay_ids = set(after.index[after["dynamics"] == "replay"])
    assert set(after.index[after["dynamics"] == "none"]) <= set(before.index)
    assert not replay_ids & set(before.index)
