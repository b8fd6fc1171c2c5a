"""PatrolEnv: the PettingZoo API, determinism, learners beside scripted teammates."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from pettingzoo.test import api_test

from patrol_sumo.env import PatrolEnv
from patrol_sumo.scenario import load_scenario
from test_examples import GRID


def grid(**over: Any) -> Any:
    return load_scenario(GRID, {"scenario.duration": 300.0, "team.size": 3, "strategy.name": "sebs"} | over)


def episode(env: PatrolEnv, seed: int, policy: Callable[[dict[str, np.ndarray]], int]) -> tuple[int, float]:
    env.reset(seed=seed)
    steps, total = 0, 0.0
    for _ in env.agent_iter():
        obs, reward, terminated, truncated, _ = env.last()
        total += reward
        env.step(None if terminated or truncated else policy(obs))
        steps += 1
    return steps, total


def most_idle(obs: dict[str, np.ndarray]) -> int:
    """The most idle neighbour no teammate heads for (any, if they all are)."""
    idle, heading = obs["observation"][:, 0], obs["observation"][:, 2]
    free = (obs["action_mask"] == 1) & (heading == 0)
    usable = free if free.any() else obs["action_mask"] == 1
    return int(np.argmax(np.where(usable, idle, -np.inf)))


def test_the_pettingzoo_api_test_passes() -> None:
    env = PatrolEnv(grid(), learners=[0, 1])
    api_test(env, num_cycles=200, verbose_progress=False)
    env.close()


def test_an_episode_is_the_same_for_the_same_seed_and_a_policy_that_looks_beats_random() -> None:
    env = PatrolEnv(grid(**{"scenario.duration": 1500.0, "team.size": 4}))  # every agent learns
    assert env.possible_agents == ["agent_0", "agent_1", "agent_2", "agent_3"] and env.degree == 4
    one, two = episode(env, 3, most_idle), episode(env, 3, most_idle)
    assert one == two and one[0] > 800  # ~1,000 decisions of 6 s trips, each agent's turn on arrival
    looking = env.sim.result().summary["mean_idleness"]
    rng = np.random.default_rng(0)
    episode(env, 3, lambda o: int(rng.choice(np.flatnonzero(o["action_mask"]))))
    blind = env.sim.result().summary["mean_idleness"]
    assert looking < 0.7 * blind  # most idle free neighbour by what the agent knows, against random
    env.close()


def test_learners_beside_scripted_teammates_see_their_intentions() -> None:
    env = PatrolEnv(grid(), learners=[2])  # agents 0 and 1 run SEBS, whose ARRIVE the learner reads
    env.reset(seed=1)
    seen, rewards = 0, []
    for _ in env.agent_iter():
        obs, reward, terminated, truncated, _ = env.last()
        rewards.append(reward)
        seen += int(obs["observation"][:, 2].sum() > 0)  # some neighbour a teammate heads for
        assert obs["action_mask"].sum() == (obs["observation"][:, 1] > 0).sum()  # an edge time per slot
        env.step(None if terminated or truncated else most_idle(obs))
    assert env.possible_agents == ["agent_2"] and seen > 0 and min(rewards) < 0 and max(rewards) <= 0
    summary = env.sim.result().summary
    assert summary["messages_delivered"] > 0 and summary["world"] == "graph"
    env.close()
