"""Step a patrol from Python: a scenario from a dict, a road closed mid-run, agents that learn avoid it.

Run it with ``.venv/bin/python examples/step_by_step.py``.
"""

from patrol_sumo import Scenario, Simulation

CLOSED = [(12, 13), (13, 12)]  # the road east of the grid's centre, both ways


def patrol(belief: str) -> int:
    """Patrol the grid with SEBS, close a road at 300 s; return the trips over it after that."""
    scenario = Scenario.from_dict(
        {
            "scenario": {"name": "step-by-step", "duration": 2500.0},
            "graph": {"source": "grid"},
            "team": {"size": 4},
            "strategy": {"name": "sebs"},
            "belief": {"name": belief},
        }
    )
    with Simulation(scenario) as sim:
        sim.run_until(300.0)
        for a in sim.agents:
            print(f"{belief}: {a.index} at {a.vertex}, 12-13 believed {a.believed_weights[12, 13]:.0f} s")
        for u, v in CLOSED:
            sim.set_edge_factor(u, v, 0.05)  # a crawl: 20 times slower
        result = sim.run()
    after = result.visits[result.visits["time"] > 300.0]
    over = sum(((after["from_vertex"] == u) & (after["vertex"] == v)).sum() for u, v in CLOSED)
    print(
        f"{belief}: mean idleness {result.summary['mean_idleness']:.1f} s, {over} trips over the closed road"
    )
    return int(over)


if __name__ == "__main__":
    learning, lazy = patrol("simple"), patrol("lazy")
    print(f"trips over the closed road after 300 s: simple {learning}, lazy {lazy}")
