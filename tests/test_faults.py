"""Agent failures: breakdowns that return, comms blackouts, vehicles SUMO loses, stale intentions."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pytest

from conftest import REPO, write_scenario
from patrol_sumo.comms import Inbox, Message
from patrol_sumo.run import run_scenario
from patrol_sumo.scenario import load_scenario
from patrol_sumo.strategies import GoingTo, TargetBook

GRID = REPO / "scenarios" / "synthetic" / "grid"
BREAKDOWN = {"kind": "breakdown", "agent": 1, "at": 600.0, "until": 1200.0}


def test_one_of_four_agents_breaks_down_and_returns() -> None:
    sc = load_scenario(GRID, {"strategy.name": "sebs", "faults": [BREAKDOWN]})
    result = run_scenario(sc)
    s, v = result.summary, result.visits
    mine = v[v["agent"] == 1]
    assert not ((mine["time"] > 600.0) & (mine["time"] <= 1200.0)).any()  # off the road meanwhile
    after = mine[mine["time"] > 1200.0]
    assert len(after) > 100  # patrolling again to the end
    resumed = after.iloc[0]
    assert resumed["trip_time"] > 600.0  # the trip it broke down on, resumed where it stopped
    assert s["agents_lost"] == 0 and s["agent_downtime"] == [0.0, 600.0, 0.0, 0.0]
    for other in (0, 2, 3):  # the others never stopped
        times = v[v["agent"] == other]["time"].to_numpy()
        assert np.diff(times).max() < 20.0


def test_a_breakdown_for_good_counts_as_lost_and_the_team_goes_on() -> None:
    fault = {"kind": "breakdown", "agent": 2, "at": 600.0}
    s = run_scenario(load_scenario(GRID, {"strategy.name": "er", "faults": [fault]})).summary
    assert s["agents_lost"] == 1 and s["lost_agents"] == [2] and s["agent_downtime"][2] == 1900.0
    assert s["agents"] == 4  # the team it started with; agents_lost says how many it ended without


def test_a_vaporized_patrol_vehicle_is_reported_lost(
    tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    folder = write_scenario(tmp_path / "vap", (GRID / "scenario.toml").read_text())
    # a vaporizer on the road east of vertex 6 removes every vehicle that tries to drive it
    (folder / "vap.add.xml").write_text(
        '<additional>\n  <vaporizer id="v6_v7" begin="0" end="3000"/>\n</additional>\n'
    )
    sc = load_scenario(folder, {"sumo.additional": ["vap.add.xml"], "scenario.duration": 500.0})
    with caplog.at_level(logging.WARNING, logger="patrol_sumo"):
        result = run_scenario(sc)
    s = result.summary
    assert s["agents_lost"] == 1 and s["patrol_reinserted"] >= 1
    (lost,) = s["lost_agents"]
    last = result.visits[result.visits["agent"] == lost]["time"].max()
    assert 300.0 < s["agent_downtime"][lost] < 500.0  # lost well before the end
    assert last < 500.0 - s["agent_downtime"][lost] + 1.0  # no visit after it was lost
    assert any(f"agent {lost} is lost" in r.getMessage() for r in caplog.records)


def test_a_blackout_stops_messages_to_and_from_that_agent() -> None:
    base = {"strategy.name": "sebs", "scenario.duration": 1000.0}
    full = run_scenario(load_scenario(GRID, base)).summary
    dark = {"kind": "blackout", "agent": 0, "at": 200.0, "until": 800.0}
    one = run_scenario(load_scenario(GRID, base | {"faults": [dark]})).summary
    everyone = {"kind": "blackout", "at": 0.0}
    none = run_scenario(load_scenario(GRID, base | {"faults": [everyone]})).summary
    assert full["messages_delivered"] > one["messages_delivered"] > 0 and one["messages_blacked_out"] > 0
    assert none["messages_delivered"] == 0 and none["messages_blacked_out"] == 3 * none["messages_sent"]


def _announce(book: TargetBook, sender: int, target: int, t: float) -> None:
    book.hear(Inbox.holding([Message(sender, t, GoingTo(target))]), GoingTo, "target")


def test_intentions_of_a_silent_teammate_expire_after_the_timeout() -> None:
    book = TargetBook(3, me=0, timeout=60.0)
    _announce(book, 1, 5, t=100.0)
    _announce(book, 2, 5, t=150.0)
    assert book.count(8, now=155.0)[5] == 2
    assert book.count(8, now=170.0)[5] == 1  # agent 1 said it 70 s ago: no longer counts
    assert book.count(8, now=220.0)[5] == 0
    forever = TargetBook(3, me=0)
    _announce(forever, 1, 5, t=0.0)
    assert forever.count(8, now=1e9)[5] == 1


@pytest.mark.parametrize("team", [9, 300])  # the list count and the bincount
def test_counts_at_are_the_counts_at_those_vertices(team: int) -> None:
    import numpy as np

    rng = np.random.default_rng(team)
    book = TargetBook(team, me=0, timeout=60.0)
    for k in range(4 * team):
        _announce(book, int(rng.integers(team)), int(rng.integers(12)), t=k / team * 100.0)
    for now in (50.0, 120.0, 400.0):
        for vertices in ((3,), (0, 11), (5, 2, 7, 9), tuple(range(12))):
            assert book.counts_at(vertices, now) == book.count(12, now)[list(vertices)].tolist()
    assert sum(book.counts_at(tuple(range(12)), 120.0)) > 0


def test_sebs_stops_avoiding_a_broken_down_teammates_target_with_a_timeout() -> None:
    fault = {"kind": "breakdown", "agent": 1, "at": 300.0}
    base = {"strategy.name": "sebs", "faults": [fault], "scenario.duration": 2500.0}
    stale = run_scenario(load_scenario(GRID, base)).summary["mean_idleness"]
    fresh = run_scenario(load_scenario(GRID, base | {"comms.intention_timeout": 60.0})).summary
    # the broken agent's last intention keeps one vertex discounted forever without a timeout
    assert fresh["mean_idleness"] <= stale * 1.02, (fresh["mean_idleness"], stale)


@pytest.mark.parametrize(
    ("fault", "expect"),
    [
        ({"kind": "breakdown", "at": 10.0}, "faults[0].agent: missing: a breakdown needs the agent"),
        ({"kind": "breakdown", "agent": 7, "at": 10.0}, "faults[0].agent: agent 7 is not in the team"),
        ({"kind": "blackout", "at": 50.0, "until": 20.0}, "faults[0].until: 20 is not after at (50)"),
        ({"kind": "meteor", "at": 1.0}, "faults[0].kind: expected one of 'breakdown', 'blackout'"),
        ({"kind": "blackout"}, "faults[0].at: missing"),
    ],
)
def test_bad_faults_are_named(fault: dict[str, object], expect: str) -> None:
    from patrol_sumo.errors import InputError

    with pytest.raises(
        InputError,
        match=expect.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[").replace("]", r"\]"),
    ):
        load_scenario(GRID, {"faults": [fault]})


def test_sumo_dying_mid_run_names_the_time() -> None:
    from patrol_sumo import Simulation
    from patrol_sumo.errors import SimulationError

    sc = load_scenario(GRID, {"scenario.duration": 500.0})
    with Simulation(sc, backend="traci") as sim:
        sim.run_until(100.0)
        sim._world._conn._proc.kill()  # type: ignore[union-attr]  # SUMO goes away under the run
        sim._world._conn._proc.wait()  # type: ignore[union-attr]
        with pytest.raises(SimulationError, match=r"SUMO stopped at t = 100 s"):
            sim.run_until(200.0)
