"""SUMO trouble: teleports are counted and logged, lost vehicles come back, SUMO closes on errors."""

from __future__ import annotations

import logging

import pytest

from conftest import REPO
from patrol_sumo.errors import PluginError
from patrol_sumo.run import run_scenario
from patrol_sumo.run.setup import run_id
from patrol_sumo.scenario import load_scenario
from patrol_sumo.strategies import STRATEGIES, Decision, DecisionView, Strategy

GRID = REPO / "scenarios" / "synthetic" / "grid"


def test_patrol_teleports_are_counted_logged_and_survived(caplog: pytest.LogCaptureFixture) -> None:
    # 16 robots that dwell 20 s at every vertex block the lanes; a 3 s teleport time makes SUMO teleport them
    sc = load_scenario(
        GRID,
        {"team.size": 16, "scenario.duration": 400.0, "vehicle.dwell": 20.0, "sumo.time_to_teleport": 3.0},
    )
    with caplog.at_level(logging.WARNING, logger="patrol_sumo.world.sumo"):
        result = run_scenario(sc)
    s = result.summary
    assert s["teleports"] >= 1 and s["patrol_teleports"] == s["teleports"]
    warned = [r for r in caplog.records if "teleported" in r.getMessage()]
    assert len(warned) == s["patrol_teleports"]
    # every agent is still patrolling at the end: a teleported vehicle was put back before its stop
    last_visit = result.visits.groupby("agent")["time"].max()
    assert len(last_visit) == 16 and (last_visit > 300).all()


@STRATEGIES.register("test-crash-after-5")
class CrashingStrategy(Strategy):
    """Raises on its sixth decision (a stand-in for a buggy plug-in)."""

    calls = 0

    def decide(self, view: DecisionView) -> Decision:
        CrashingStrategy.calls += 1
        if CrashingStrategy.calls > 5:
            raise RuntimeError("plug-in bug")
        return Decision(view.neighbours[0])


def test_sumo_is_closed_when_a_run_fails() -> None:
    sc = load_scenario(GRID, {"strategy.name": "test-crash-after-5", "team.size": 1})
    with pytest.raises(PluginError) as caught:
        run_scenario(sc)
    # one line: the run, the strategy with its file, when, who, where, what it raised and at which line
    line = str(caught.value)
    assert line.startswith(f"run grid/{run_id(sc)}: strategy CrashingStrategy (tests/test_world_failures.py)")
    assert (
        "agent 0 at vertex" in line and "raised RuntimeError: plug-in bug (at test_world_failures.py:" in line
    )
    assert isinstance(caught.value.__cause__, PluginError) and "\n" not in line
    # libsumo holds one simulation per process: this works only if the failed run closed its SUMO
    again = load_scenario(GRID, {"scenario.duration": 100.0})
    assert run_scenario(again).summary["visits"] > 4


def test_a_plugins_traceback_is_shown_only_when_asked(capsys: pytest.CaptureFixture[str]) -> None:
    from patrol_sumo.cli.main import main

    args = ["run", str(GRID), "--strategy", "test-crash-after-5", "--agents", "1", "--no-progress"]
    CrashingStrategy.calls = 0
    assert main(args) == 2
    quiet = capsys.readouterr().err.strip().splitlines()
    assert len(quiet) == 1 and quiet[0].startswith("error: run grid/") and "plug-in bug" in quiet[0]
    CrashingStrategy.calls = 0
    assert main(["-v", *args]) == 2
    loud = capsys.readouterr().err
    assert "Traceback (most recent call last)" in loud and 'raise RuntimeError("plug-in bug")' in loud
    assert loud.strip().splitlines()[-1] == quiet[0]
