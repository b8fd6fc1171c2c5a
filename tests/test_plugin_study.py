"""A user's own study with plug-ins: swept from elsewhere with plug-in paths relative to sweep.toml,
then reported, mapped and plotted by commands that load the plug-ins the runs recorded."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPO, sweep_in_the_graph_world
from patrol_sumo.cli.main import main

GRID = (REPO / "scenarios" / "synthetic" / "grid" / "scenario.toml").read_text(encoding="utf-8")
SWEEP = """[sweep]
name = "mine"
scenarios = ["../grid"]
plugins = ["../plugins/rush_hour_dynamics.py", "../plugins/no_backtrack_strategy.py",
           "../plugins/ewma_belief.py"]
[factors]
"strategy.name" = ["no-backtrack"]
"belief.name" = ["ewma"]
"dynamics.source" = ["rush-hour"]
start_set = [1, 2]
[fixed]
"scenario.duration" = 300.0
"""


@pytest.mark.slow
def test_a_plugin_study_is_swept_from_elsewhere_and_reported_with_its_maps(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "plugins").mkdir()
    for name in ("rush_hour_dynamics.py", "no_backtrack_strategy.py", "ewma_belief.py"):
        shutil.copy(REPO / "examples" / name, tmp_path / "plugins" / name)
    (tmp_path / "grid").mkdir()
    (tmp_path / "grid" / "scenario.toml").write_text(GRID, encoding="utf-8")
    (tmp_path / "study").mkdir()
    (tmp_path / "study" / "sweep.toml").write_text(SWEEP, encoding="utf-8")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)  # plug-in paths are the sweep folder's, not the working directory's
    results = tmp_path / "results"
    assert (
        main(["sweep", str(tmp_path / "study"), "--jobs", "1", "--no-progress", "--output", str(results)])
        == 0
    )
    # validate checks the sweep's every run, its plug-ins loaded from the sweep's folder
    capsys.readouterr()
    assert main(["validate", str(tmp_path / "study")]) == 0
    assert capsys.readouterr().out.strip() == (
        f"ok: {tmp_path / 'study' / 'sweep.toml'} (mine: 2 runs over 1 scenario, grid; plug-ins "
        "rush_hour_dynamics.py, no_backtrack_strategy.py, ewma_belief.py)"
    )
    sweep_manifest = json.loads((results / "mine" / "manifest.json").read_text(encoding="utf-8"))
    assert sweep_manifest["plugins"] == [  # relative to the results folder
        "../../plugins/rush_hour_dynamics.py", "../../plugins/no_backtrack_strategy.py",
        "../../plugins/ewma_belief.py",
    ]  # fmt: skip
    (run,) = [p.parent for p in (results / "mine" / "runs").rglob("summary.json")][:1] or [None]
    manifest = json.loads((run / "manifest.json").read_text(encoding="utf-8"))
    # recorded relative to the run, so the study and its plug-ins can move together
    assert sorted(Path(p).name for p in manifest["plugins"]) == [
        "ewma_belief.py", "no_backtrack_strategy.py", "rush_hour_dynamics.py",
    ]  # fmt: skip
    assert all(not Path(p).is_absolute() for p in manifest["plugins"])
    # the report loads them (no --plugin): its maps are drawn
    assert main(["report", str(results / "mine")]) == 0
    report = (results / "mine" / "report" / "report.md").read_text(encoding="utf-8")
    assert "## Maps" in report and "- maps: map of" not in report
    assert "![map of grid: no-backtrack/ewma, 4 agents, 300 s](figures/map_grid.png)" in report
    assert "- plug-ins: ../../plugins/rush_hour_dynamics.py, ../../plugins/no_backtrack_strategy.py" in report
    assert main(["plot-map", str(run), "-o", str(tmp_path / "map.png")]) == 0
    assert (tmp_path / "map.png").stat().st_size > 10_000
    # the plug-in gone (a fresh process: this one has it registered): it is named as the reason
    (tmp_path / "plugins" / "rush_hour_dynamics.py").rename(tmp_path / "rush.py")

    def cli(*args: str) -> subprocess.CompletedProcess[str]:
        cmd = [sys.executable, "-m", "patrol_sumo.cli.main", *args]
        return subprocess.run(cmd, capture_output=True, text=True, cwd=elsewhere, check=False)

    gone = cli("plot-map", str(run), "-o", str(tmp_path / "map2.png"))
    assert gone.returncode == 2, gone.stderr
    assert "manifest.json: plugins: the plug-in" in gone.stderr
    assert "rush_hour_dynamics.py it was made with is not at" in gone.stderr
    assert cli("report", str(results / "mine")).returncode == 0
    report = (results / "mine" / "report" / "report.md").read_text(encoding="utf-8")
    assert "- maps: map of grid: " in report and "rush_hour_dynamics.py it was made with is not at" in report
    # and --plugin gives it back
    back = cli("plot-map", str(run), "--plugin", str(tmp_path / "rush.py"), "-o", str(tmp_path / "m3.png"))
    assert back.returncode == 0, back.stderr


@pytest.mark.slow
def test_an_edited_report_table_is_followed_without_running_again(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "grid").mkdir()
    (tmp_path / "grid" / "scenario.toml").write_text(GRID, encoding="utf-8")
    study = tmp_path / "study"
    study.mkdir()
    head = '[sweep]\nname = "two"\nscenarios = ["../grid"]\n[factors]\n"strategy.name" = ["cr", "random"]\n'
    body = 'start_set = [1, 2]\n[fixed]\n"scenario.duration" = 200.0\n'
    (study / "sweep.toml").write_text(head + body, encoding="utf-8")
    results = sweep_in_the_graph_world(study, tmp_path / "results")
    assert results.name == "two-graph"
    assert main(["report", str(results)]) == 0
    first = (results / "report" / "report.md").read_text(encoding="utf-8")
    assert f"- `[report]` settings: from {study / 'sweep.toml'} as it is now" in first
    # a resume that runs nothing: the header gives the study's run time, and says the last ran nothing
    assert sweep_in_the_graph_world(study, tmp_path / "results") == results
    assert main(["report", str(results)]) == 0
    header = (results / "report" / "report.md").read_text(encoding="utf-8")
    # 4 short runs: seconds, not "0.0 min"
    assert re.search(r"- run time of the study: \d+\.\d s of runs in all, \d+\.\d\d s per run", header)
    assert "the last invocation ran nothing (4 runs were done before)" in header
    assert "**strategy** against cr " in first  # the first level by default
    # 2 start sets: 2 pairs, and a test that cannot go below p = 0.5 says so
    assert (
        "Too few pairs for the tests to show much (random): with 2 pairs the smallest p a Wilcoxon "
        "signed-rank test can give is 0.5 two-sided and 0.25 one-sided" in first
    )
    # the baseline edited in sweep.toml: the report follows it, no run again
    (study / "sweep.toml").write_text(
        head + body + '[report]\nbaseline = { "strategy.name" = "random" }\n', encoding="utf-8"
    )
    before = {p: p.stat().st_mtime_ns for p in results.rglob("summary.json")}
    assert main(["report", str(results)]) == 0
    second = (results / "report" / "report.md").read_text(encoding="utf-8")
    assert "**strategy** against random " in second and "**strategy** against cr " not in second
    assert {p: p.stat().st_mtime_ns for p in results.rglob("summary.json")} == before
    # the sweep's folder gone: the manifest's copy, said so
    shutil.rmtree(study)
    assert main(["report", str(results)]) == 0
    third = (results / "report" / "report.md").read_text(encoding="utf-8")
    assert "- `[report]` settings: from the manifest (as the sweep last ran; " in third


@pytest.mark.slow
def test_a_sweep_of_parts_is_reported_part_by_part_first(tmp_path: Path) -> None:
    (tmp_path / "grid").mkdir()
    (tmp_path / "grid" / "scenario.toml").write_text(GRID, encoding="utf-8")
    (tmp_path / "study").mkdir()
    (tmp_path / "study" / "sweep.toml").write_text(
        '[sweep]\nname = "parts"\nscenarios = ["../grid"]\n'
        '[[part]]\nname = "four"\nfactors = { "strategy.name" = ["cr", "random"], start_set = [1, 2] }\n'
        'fixed = { "scenario.duration" = 200.0 }\n'
        '[[part]]\nname = "two"\nfactors = { "strategy.name" = ["cr"], start_set = [1, 2] }\n'
        'fixed = { "scenario.duration" = 200.0, "team.size" = 2 }\n',
        encoding="utf-8",
    )
    results = sweep_in_the_graph_world(tmp_path / "study", tmp_path / "results")
    assert main(["report", str(results)]) == 0
    text = (results / "report" / "report.md").read_text(encoding="utf-8")
    assert text.index("## By part") < text.index("### Part four (4 runs)") < text.index("## All parts pooled")
    assert "### Part two (2 runs)" in text and "Only replications vary: mean idleness " in text
    assert (results / "report" / "parts" / "four" / "tables" / "by_strategy.csv").is_file()


@pytest.mark.slow
def test_a_training_on_a_scenario_with_a_plugin_source_takes_plugin(tmp_path: Path) -> None:
    shutil.copy(REPO / "examples" / "rush_hour_dynamics.py", tmp_path / "rush_hour_dynamics.py")
    folder = tmp_path / "grid"
    folder.mkdir()
    (folder / "scenario.toml").write_text(
        GRID.replace("duration = 2500.0", "duration = 200.0") + '\n[dynamics]\nsource = "rush-hour"\n',
        encoding="utf-8",
    )

    def train(*extra: str) -> subprocess.CompletedProcess[str]:  # a fresh process: nothing registered
        cmd = [sys.executable, "-m", "patrol_sumo.cli.main", "train", "grid", "--out", "w.json"]
        cmd += ["--budget", "2", "--population", "2", "--jobs", "1", "--no-progress", *extra]
        return subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path, check=False)

    without = train()
    assert without.returncode == 2
    assert "dynamics.source: expected one of blockages" in without.stderr
    assert "got 'rush-hour'; a plug-in's is known once it is imported: --plugin" in without.stderr
    given = train("--plugin", "rush_hour_dynamics.py")
    assert given.returncode == 0, given.stderr
    assert json.loads((tmp_path / "w.json").read_text(encoding="utf-8"))
