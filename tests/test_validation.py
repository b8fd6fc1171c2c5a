from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPO, write_scenario
from patrol_sumo.errors import InputError
from patrol_sumo.scenario import load_scenario

TWO_ISLANDS = (
    "4\n100 100\n0.1\n0\n0\n0 10 10 1 1 E 10\n1 20 10 1 0 W 10\n2 10 50 1 3 E 10\n3 20 50 1 2 W 10\n"
)


def test_validate_lists_every_mistake_and_exits_2(tmp_path: Path) -> None:
    folder = write_scenario(
        tmp_path / "broken",
        """
        [scenario]
        duration = "long"            # wrong type
        [graph]
        source = "patrolling_sim"
        file = "islands.graph"       # a disconnected graph
        [sumo]
        additional = ["missing.add.xml"]   # bad path
        [team]
        size = 2
        starts = [0, 99]             # vertex 99 is not in the graph
        colour = "red"               # unknown key
        """,
    )
    (folder / "islands.graph").write_text(TWO_ISLANDS)
    proc = subprocess.run(
        [sys.executable, "-m", "patrol_sumo.cli.main", "validate", str(folder)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 5, proc.stderr
    text = proc.stderr
    assert "scenario.duration: expected a positive number, got 'long'" in text
    assert "sumo.additional.0: file not found: missing.add.xml" in text
    assert "team.colour: unknown key" in text
    assert "team.starts[1]: vertex 99 is not in the graph" in text
    # the map's own problem is named at the map file, the others at scenario.toml
    (island,) = [ln for ln in lines if "not connected" in ln]
    at_the_map = f"error: {folder / 'islands.graph'}: the patrol graph is not connected (2 parts;"
    assert island.startswith(at_the_map)
    assert all(ln.startswith(f"error: {folder / 'scenario.toml'}") for ln in lines if ln != island)


def test_unknown_strategy_and_bad_params_are_reported(tmp_path: Path) -> None:
    folder = write_scenario(
        tmp_path / "s",
        """
        [graph]
        source = "grid"
        [strategy]
        name = "cr"
        params = { start_offset = "soon", speed = 3 }
        [belief]
        name = "psychic"
        """,
    )
    with pytest.raises(InputError) as err:
        load_scenario(folder)
    text = str(err.value)
    assert "strategy.params.start_offset: expected a number >= 0, got 'soon'" in text
    assert "strategy.params.speed: unknown parameter 'speed' (known: start_offset)" in text
    assert "belief.name: unknown belief 'psychic'" in text


def test_overrides_are_validated_like_the_file() -> None:
    grid = REPO / "scenarios" / "synthetic" / "grid"
    sc = load_scenario(grid, {"team.size": 8, "strategy.name": "random", "scenario.seed": 7})
    assert (sc.team.size, sc.strategy.name, sc.seed) == (8, "random", 7)
    with pytest.raises(InputError, match="team.size: expected an integer >= 0"):
        load_scenario(grid, {"team.size": -1})
    with pytest.raises(InputError, match="team.starts: has 1 entries but team.size is 2"):
        load_scenario(grid, {"team.size": 2, "team.starts": [3]})
    cli = subprocess.run(
        [sys.executable, "-m", "patrol_sumo.cli.main", "run", str(grid), "--duration", "-5"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert cli.returncode == 2 and "scenario.duration: expected a positive number, got -5.0" in cli.stderr


def test_missing_folder_is_one_clear_line(tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "patrol_sumo.cli.main", "validate", str(tmp_path / "nope")],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "expected a scenario folder holding scenario.toml" in proc.stderr


def test_run_id_does_not_depend_on_where_the_folder_is(tmp_path: Path) -> None:
    import shutil

    from patrol_sumo.run.runner import run_id

    grid = REPO / "scenarios" / "synthetic" / "grid"
    copy = tmp_path / "elsewhere" / "grid"
    shutil.copytree(grid, copy)
    a, b = load_scenario(grid), load_scenario(copy)
    assert run_id(a) == run_id(b)
    assert run_id(a) != run_id(load_scenario(grid, {"scenario.seed": 2}))
    assert run_id(a).startswith("cr-lazy-n4-seed1-")


def test_set_options_are_toml_values_applied_after_a_new_strategy_name() -> None:
    from patrol_sumo.cli.main import parse_setting

    assert parse_setting("comms.range=10") == ("comms.range", 10)
    assert parse_setting("comms.range = inf")[1] == float("inf")
    assert parse_setting("strategy.name=sebs") == ("strategy.name", "sebs")  # bare word: a string
    assert parse_setting("team.starts=[1, 2]") == ("team.starts", [1, 2])
    with pytest.raises(InputError, match="KEY=VALUE"):
        parse_setting("junk")
    grid = REPO / "scenarios" / "synthetic" / "grid"
    # params given with a new name survive, whatever the order on the command line
    sc = load_scenario(grid, {"strategy.params.variant": "patrolling_sim", "strategy.name": "sebs"})
    assert sc.strategy.name == "sebs" and sc.strategy.params.variant == "patrolling_sim"


def test_cli_set_reports_bad_values_with_exit_2() -> None:
    grid = REPO / "scenarios" / "synthetic" / "grid"
    proc = subprocess.run(
        [sys.executable, "-m", "patrol_sumo.cli.main", "validate", str(grid), "--set", "comms.loss=2"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2
    # the mistake is in the command, not in the scenario's file
    assert proc.stderr.strip() == "error: --set: comms.loss: expected a probability in [0, 1], got 2"


def test_a_demand_naming_roads_with_spaces_round_them_is_for_this_network(tmp_path: Path) -> None:
    # SUMO trims attribute values: from=" v0_v1" names road v0_v1
    folder = tmp_path / "grid"
    folder.mkdir()
    (folder / "scenario.toml").write_text('[graph]\nsource = "grid"\nrows = 3\ncols = 3\n[team]\nsize = 1\n')
    (folder / "demand.rou.xml").write_text(
        '<routes><flow id="f" from=" v0_v1" to="v1_v2 " begin="0" end="100" number="3"/></routes>\n'
    )
    sc = load_scenario(folder, {"sumo.route_files": ["demand.rou.xml"]})
    assert sc.sumo.route_files == ((folder / "demand.rou.xml").resolve(),)


def test_keys_added_later_keep_the_ids_of_runs_made_before_them() -> None:
    # the grid scenario's id as every run of it has had it since the ids were first given out; a new
    # key at its "as before" value (begin, vclass, routing, fleet_figures, ...) leaves it alone
    from patrol_sumo.run.setup import run_id

    grid = REPO / "scenarios" / "synthetic" / "grid"
    assert run_id(load_scenario(grid)) == "cr-lazy-n4-seed1-a97fe5a7"
    for key, value in (
        ("scenario.begin", "07:00"),
        ("vehicle.routing", "fastest"),
        ("output.fleet_figures", True),
    ):
        assert run_id(load_scenario(grid, {key: value})) != "cr-lazy-n4-seed1-a97fe5a7", key


def test_a_dict_given_in_code_is_named_as_such() -> None:
    from patrol_sumo import Scenario

    with pytest.raises(InputError) as caught:
        Scenario.from_dict({"graph": {"source": "grid"}, "team": {"size": -1}})
    assert str(caught.value) == "Scenario.from_dict(data): team.size: expected an integer >= 0, got -1"


def test_a_refused_sweep_says_each_problem_once_and_how_many_more() -> None:
    from patrol_sumo.errors import Problem
    from patrol_sumo.sweep.work import grouped_problems

    same = [Problem("s.toml", "factors.x", f"bad (in the run x={k})") for k in range(30)]
    many = [Problem("s.toml", f"factors.y{k}", "bad") for k in range(60)]
    out = grouped_problems(same + many, limit=50)
    assert out[0] == Problem("s.toml", "factors.x", "bad (in 30 runs, e.g. the run x=0)")
    assert len(out) == 50 and out[-1].message == "and 12 more problems"  # 61 in all, 49 shown
