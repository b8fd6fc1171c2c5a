"""Scenario.from_dict: the same rules and messages as a TOML file; a Scenario cannot be built invalid."""

from __future__ import annotations

import dataclasses
import tomllib
from pathlib import Path

import pytest

from conftest import REPO
from patrol_sumo import Scenario
from patrol_sumo.errors import InputError
from patrol_sumo.scenario import TeamSettings, load_scenario

SHIPPED = sorted(p.parent for p in (REPO / "scenarios").rglob("scenario.toml"))


def test_every_shipped_scenario_is_covered() -> None:
    assert len(SHIPPED) >= 6 and REPO / "scenarios" / "bristol" / "roads" in SHIPPED


@pytest.mark.parametrize("folder", SHIPPED, ids=lambda p: str(p.relative_to(REPO / "scenarios")))
def test_from_dict_of_a_shipped_file_equals_loading_it(folder: Path) -> None:
    data = tomllib.loads((folder / "scenario.toml").read_text(encoding="utf-8"))
    assert Scenario.from_dict(data, folder) == load_scenario(folder)


def test_a_dict_built_in_code_gets_defaults_from_the_dataclasses(tmp_path: Path) -> None:
    sc = Scenario.from_dict({"graph": {"source": "grid"}, "team": {"size": 2}}, tmp_path)
    assert (sc.name, sc.duration, sc.seed, sc.team.size) == (tmp_path.name, 2500.0, 1, 2)
    assert (sc.graph.rows, sc.graph.cols, sc.graph.spacing) == (5, 5, 5.7)  # type: ignore[union-attr]
    assert (sc.strategy.name, sc.belief.name, sc.vehicle.kind) == ("cr", "lazy", "robot")


def test_a_bad_dict_lists_every_problem_with_its_key() -> None:
    bad = {
        "scenario": {"duration": float("inf")},
        "graph": {"source": "grid", "rows": 0, "spacing": "wide"},
        "team": {"size": 3, "starts": [0, 1]},
        "strategy": {"name": "sebs", "params": {"g1": "x"}},
        "comms": {"loss": 2},
        "weather": {},
    }
    with pytest.raises(InputError) as err:
        Scenario.from_dict(bad)
    keys = [p.key for p in err.value.problems]
    assert keys == [
        "weather",
        "scenario.duration",
        "graph.rows",
        "graph.spacing",
        "team.starts",
        "strategy.params.g1",
        "comms.loss",
    ], err.value.problems
    text = str(err.value)
    assert "graph.rows: expected an integer >= 1, got 0" in text
    assert "scenario.duration: expected a positive number, got inf" in text
    assert "team.starts: has 2 entries but team.size is 3" in text
    assert "comms.loss: expected a probability in [0, 1], got 2" in text


def test_a_scenario_cannot_be_made_inconsistent_in_code(tmp_path: Path) -> None:
    sc = Scenario.from_dict({"graph": {"source": "grid"}, "team": {"size": 2}}, tmp_path)
    with pytest.raises(ValueError, match="starts: has 2 entries but team.size is 3"):
        TeamSettings(size=3, starts=(0, 1))
    with pytest.raises(InputError, match="strategy.params: expected the parameter dataclass"):
        dataclasses.replace(sc, strategy=dataclasses.replace(sc.strategy, params={"start_offset": 1.0}))
    with pytest.raises(InputError, match="scenario.duration: expected a positive number"):
        sc.replace(duration=float("inf"))


@pytest.mark.parametrize("folder", SHIPPED, ids=lambda p: p.name)
def test_a_runs_config_gives_its_scenario_back(folder: Path) -> None:
    """``watch`` and ``plot-map`` rebuild a run's scenario from its config.json."""
    import json

    from patrol_sumo.scenario.config import scenario_dict_from_config

    sc = load_scenario(folder)
    config = json.loads(json.dumps(sc.to_dict()))  # as written to config.json
    assert Scenario.from_dict(scenario_dict_from_config(config), Path(config["folder"])) == sc


def test_a_scenario_changed_in_code_is_checked_as_a_file_is() -> None:
    from patrol_sumo.scenario.model import Component, TeamSettings
    from patrol_sumo.strategies.sebs import SebsParams

    sc = Scenario.from_dict({"graph": {"source": "grid"}, "strategy": {"name": "sebs"}})
    assert sc.replace(seed=3).seed == 3
    for change, line in (
        (
            {"team": TeamSettings(size=-1)},
            "Scenario.replace(team=...): team.size: expected an integer >= 0, got -1",
        ),
        (
            {"strategy": Component("sebs", SebsParams(g1=5))},
            "Scenario.replace(strategy=...): strategy.params.g1: expected a number in (0, 1), got 5",
        ),
        ({"duration": -1.0}, "Scenario.replace(duration=...): scenario.duration: expected a positive number"),
    ):
        with pytest.raises(InputError) as info:
            sc.replace(**change)
        assert str(info.value).startswith(line), str(info.value)


def test_grid_vertices_are_numbered_column_by_column_from_the_top_left() -> None:
    from patrol_sumo.graph import grid_graph

    g = grid_graph(rows=5, cols=5)
    (x0, y0), (x4, y4), (x20, y20) = (g.position(v) for v in (0, 4, 20))
    assert x0 == x4 < x20 and y0 == y20 > y4  # 0 top-left, 4 bottom-left, 20 top-right
    assert g.position(2 * 5 + 3) == pytest.approx((x0 + 2 * 5.7, y0 - 3 * 5.7))  # column 2, row 3
