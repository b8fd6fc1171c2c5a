"""The examples shipped in the package: listed, copied into a folder to edit, and the grid run by default."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from patrol_sumo.cli.main import main
from patrol_sumo.errors import InputError
from patrol_sumo.scenario import load_scenario
from patrol_sumo.shipped import copy_example, examples_root, find_example, list_examples


def test_the_examples_are_the_repositorys_scenarios_listed_one_line_each() -> None:
    repo = Path(__file__).resolve().parents[1]
    assert (repo / "scenarios").resolve() == examples_root()  # one copy: the checkout's scenarios/ is it
    names = {e.name for e in list_examples()}
    assert {"synthetic/grid", "bristol/roads-peak", "synthetic/paper-constructed", "bristol"} <= names
    grid = find_example("grid")  # the short name where a deeper copy of a grid also exists
    assert grid.name == "synthetic/grid" and grid.kind == "scenario" and "5x5" in grid.description
    assert find_example("roads-peak").kind == "scenario + sweep"


def test_an_example_is_copied_whole_with_the_files_it_reads(tmp_path: Path) -> None:
    folder, inside = copy_example("synthetic/grid", tmp_path / "mine")
    assert folder == inside == tmp_path / "mine" and (inside / "scenario.toml").is_file()
    # roads-peak reads ../roads and ../pois.csv: its group comes with it, and it loads from the copy
    folder, inside = copy_example("roads-peak", tmp_path / "city")
    assert inside == tmp_path / "city" / "roads-peak" and (folder / "pois.csv").is_file()
    sc = load_scenario(inside)
    assert sc.name == "bristol-roads-peak" and Path(sc.graph.net).resolve().is_relative_to(folder.resolve())
    with pytest.raises(InputError, match="already exists"):
        copy_example("grid", tmp_path / "mine")
    with pytest.raises(InputError, match="is not an example"):
        find_example("nowhere")


def test_run_without_a_folder_runs_the_shipped_grid(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["run", "--duration", "30", "--no-progress"]) == 0
    (summary,) = tmp_path.glob("results/grid/*/summary.json")
    assert json.loads(summary.read_text(encoding="utf-8"))["agents"] == 4
