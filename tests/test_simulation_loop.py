"""The run loop (Simulation) on a fake world: known values, stepping, manual speed changes. No SUMO."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fake_world import FakeWorld, fake_layout, ring_mean_idleness
from patrol_sumo import Scenario, Simulation
from patrol_sumo.errors import SimulationError


def ring(tmp_path: Path, duration: float = 1260.0, **team: object) -> Scenario:
    data = {
        "scenario": {"duration": duration},
        "graph": {"source": "ring", "vertices": 6, "edge_length": 20.0},
        "team": {"size": 1, "starts": [0]} | team,
        "strategy": {"name": "cr"},
    }
    return Scenario.from_dict(data, tmp_path)


def fake_sim(sc: Scenario) -> Simulation:
    layout = fake_layout(sc.patrol_graph().graph)
    return Simulation(sc, world_factory=FakeWorld, layout=layout)


def test_one_robot_round_a_ring_gives_the_exact_idleness(tmp_path: Path) -> None:
    # a robot (1 m/s, 1 m/s^2) needs 20 + 1 = 21 s per 20 m edge; CR goes round the ring
    with fake_sim(ring(tmp_path)) as sim:
        result = sim.run()
    trips = result.visits[result.visits["trip_time"] > 0]
    assert (trips["trip_time"] == 21.0).all() and len(trips) == 1260 // 21
    assert result.summary["mean_idleness"] == pytest.approx(ring_mean_idleness(6, 21.0, 1260.0), abs=1e-9)
    assert result.summary["max_idleness"] == 126.0  # a lap


def test_step_returns_the_next_arrivals_and_run_until_stops_on_time(tmp_path: Path) -> None:
    with fake_sim(ring(tmp_path)) as sim:
        assert sim.time == 0.0 and [a.vertex for a in sim.agents] == [0]
        first = sim.step()
        assert [(a.time, a.from_vertex) for a in first] == [(21.0, 0)] and sim.time == 21.0
        assert sim.step(dt=10.0) == [] and sim.time == 31.0  # the next arrival is at 42 s
        sim.run_until(100.0)
        assert sim.time == 100.0
        view = sim.agents[0]
        assert view.vertex == 4 or view.vertex == 2  # 84 s: four edges round, either way
        assert view.target != view.vertex and not view.estimated_idleness.flags.writeable
        assert view.trip_elapsed == 16.0  # left at 84 s, now 100 s
        truth = sim.true_idleness
        assert truth[view.vertex] == 16.0 and truth.max() <= 100.0  # reached at 84 s, now 100 s
        assert np.isnan(view.believed_weights[0, 2]) and view.believed_weights[0, 1] == 21.0  # 0-2: no edge
        assert np.isfinite(view.position).all()


def test_set_edge_factor_slows_later_trips_and_the_truth_and_is_recorded(tmp_path: Path) -> None:
    with fake_sim(ring(tmp_path, duration=600.0)) as sim:
        sim.run_until(200.0)
        before = sim.true_weights
        sim.set_edge_factor(0, 1, 0.5)
        sim.set_edge_factor(1, 0, 0.5)
        after = sim.true_weights
        assert before[0, 1] == 21.0 and after[0, 1] == 41.0 and after[1, 2] == 21.0  # 40 s + 0.5 s ramp
        result = sim.run()
    slow = result.visits[(result.visits["time"] > 241.0) & (result.visits["trip_time"] > 0)]
    on_edge = slow[slow[["from_vertex", "vertex"]].apply(tuple, axis=1).isin([(0, 1), (1, 0)])]
    assert len(on_edge) > 0 and (on_edge["trip_time"] == 41.0).all()
    profile = result.profile
    assert profile is not None and profile.kind == "manual"
    row = profile.edges.index((0, 1))
    assert profile.at(199.0)[row] == 1.0 and profile.at(200.0)[row] == 0.5
    assert result.summary["profile_digest"] == profile.digest()


def test_bad_manual_changes_and_a_closed_simulation_say_what_is_wrong(tmp_path: Path) -> None:
    sim = fake_sim(ring(tmp_path))
    with pytest.raises(SimulationError, match="not open"):
        sim.step()
    with sim:
        with pytest.raises(SimulationError, match="has not advanced"):
            sim.result()
        with pytest.raises(ValueError, match=r"\(0, 3\) is not a patrol edge"):
            sim.set_edge_factor(0, 3, 0.5)
        with pytest.raises(ValueError, match="factor must be in"):
            sim.set_edge_factor(0, 1, 0.0)
        sim.run_until(50.0)
    with pytest.raises(SimulationError, match="closed"):
        sim.step()
    assert sim.result().summary["trips"] == 2  # results stay readable after closing (21 s, 42 s)


def test_the_loop_matches_for_two_agents_whatever_the_step_size(tmp_path: Path) -> None:
    sc = ring(tmp_path, duration=900.0, size=2, starts=[0, 3])
    with fake_sim(sc) as sim:
        whole = sim.run()
    with fake_sim(sc) as sim:
        while not sim.done:
            sim.step(dt=7.0)
        stepped = sim.result()
    assert np.array_equal(whole.visits.to_numpy(), stepped.visits.to_numpy())
    assert whole.summary == stepped.summary


def test_parameters_of_another_strategy_are_refused_before_the_run(tmp_path: Path) -> None:
    from patrol_sumo import InputError
    from patrol_sumo.scenario import Component

    sc = ring(tmp_path)
    sebs = Scenario.from_dict({"graph": {"source": "ring"}, "strategy": {"name": "sebs"}}, tmp_path)
    mixed = sc.replace(strategy=Component("sebs", sc.strategy.params))  # cr's parameters, sebs' name
    with pytest.raises(InputError, match="strategy.params: expected SebsParams of strategy 'sebs', got"):
        fake_sim(mixed).open()
    assert type(sebs.strategy.params).__name__ == "SebsParams"
