from __future__ import annotations

import numpy as np

from patrol_sumo.agents import Agent, CommsBus
from patrol_sumo.beliefs import BELIEFS, BeliefContext
from patrol_sumo.graph import ring_graph
from patrol_sumo.strategies import STRATEGIES, AgentContext


def make_agent(name: str, index: int, bus: CommsBus, seed: int, n_agents: int = 1) -> Agent:
    g = ring_graph(5, 10.0)
    nbrs = tuple(g.neighbours(v) for v in g.vertices)
    rng = np.random.default_rng(seed)
    ctx = AgentContext(agent=index, team_size=n_agents, neighbours=nbrs, positions=g.positions, rng=rng)
    strategy = STRATEGIES.get(name)(STRATEGIES.get(name).Params(), ctx)
    belief = BELIEFS.get("lazy")(
        BELIEFS.get("lazy").Params(), BeliefContext(index, g.nominal_matrix(), True, rng)
    )
    return Agent(ctx, strategy, belief, bus)


def test_bus_delivers_after_latency_to_others_only() -> None:
    bus = CommsBus(3, latency=2.0)
    bus.broadcast(0, 1.0, "a")
    bus.broadcast(1, 1.5, "b")
    assert bus.collect(0, 2.9).messages == []
    got = bus.collect(2, 3.0).messages
    assert [m.payload for m in got] == ["a"] and got[0].delivered_at == 3.0
    assert [m.payload for m in bus.collect(2, 10.0).messages] == ["b"]
    assert [m.payload for m in bus.collect(0, 10.0).messages] == ["b"]  # its own message never comes back
    assert [m.payload for m in bus.collect(1, 10.0).messages] == ["a"]


def test_cr_goes_to_most_idle_neighbour_and_not_back() -> None:
    agent = make_agent("cr", 0, CommsBus(1), seed=3)
    first = agent.begin(0, 0.0)
    assert first in (1, 4)
    # on a ring, CR keeps going round in the direction it started
    step = 1 if first == 1 else -1
    v, t = first, 0.0
    for _ in range(12):
        t += 10.0
        nxt = agent.arrive(v, (v - step) % 5, t, 10.0)
        assert nxt == (v + step) % 5
        v = nxt


def test_random_strategy_uses_its_own_seeded_generator() -> None:
    def walk(seed: int) -> list[int]:
        agent = make_agent("random", 0, CommsBus(1), seed=seed)
        v, prev, path = 0, 0, []
        nxt = agent.begin(0, 0.0)
        for k in range(30):
            prev, v = v, nxt
            path.append(v)
            nxt = agent.arrive(v, prev, float(k + 1), 1.0)
        return path

    assert walk(1) == walk(1)
    assert walk(1) != walk(2)
