"""Train a small patrol policy through PatrolEnv with torch (REINFORCE), then compare it with random.

The policy scores each neighbour by a linear function of its four observation features (scaled) and
picks by softmax over the neighbours the action mask allows; every agent shares it. A reward that a
decision receives is the cost of the agent's previous action (the team's idleness while it drove),
so each action is credited with the discounted rewards that come after it.

    .venv/bin/python examples/train_patrol_policy.py [--iterations 30] [--episodes 4] [--seed 1]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from patrol_sumo.env import PatrolEnv
from patrol_sumo.scenario import load_scenario

GRID = Path(__file__).resolve().parents[1] / "scenarios" / "synthetic" / "grid"
SCALE = torch.tensor([1 / 100.0, 1 / 10.0, 1.0, 1.0])  # idleness, edge time, teammates, came from


def logits(weights: torch.Tensor, obs: dict[str, np.ndarray]) -> torch.Tensor:
    """The policy's score of each neighbour slot; slots the mask forbids are -inf."""
    x = torch.as_tensor(obs["observation"], dtype=torch.float32) * SCALE
    mask = torch.as_tensor(obs["action_mask"], dtype=torch.bool)
    return (x @ weights).masked_fill(~mask, -torch.inf)


def episode(env: PatrolEnv, seed: int, act: object) -> tuple[list[torch.Tensor], list[float], float]:
    """One episode: the log-probabilities of the actions taken, their credited returns, the idleness."""
    env.reset(seed=seed)
    logps: dict[str, list[torch.Tensor]] = {a: [] for a in env.possible_agents}
    rewards: dict[str, list[float]] = {a: [] for a in env.possible_agents}
    for agent in env.agent_iter():
        obs, reward, terminated, truncated, _ = env.last()
        if logps[agent]:  # the reward of this agent's previous action
            rewards[agent].append(reward)
        if terminated or truncated:
            env.step(None)
            continue
        action, logp = act(obs)  # type: ignore[operator]
        if logp is not None:
            logps[agent].append(logp)
        env.step(action)
    out_logp, out_ret = [], []
    for a in env.possible_agents:
        g, returns = 0.0, []
        for r in reversed(rewards[a] + [0.0] * (len(logps[a]) - len(rewards[a]))):
            g = r + 0.95 * g
            returns.append(g)
        out_logp += logps[a]
        out_ret += list(reversed(returns))[: len(logps[a])]
    return out_logp, out_ret, float(env.sim.result().summary["mean_idleness"])


def main() -> int:
    """Train, then print the trained and the random policy's mean idleness on held-out seeds."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--iterations", type=int, default=30)
    ap.add_argument("--episodes", type=int, default=4, help="episodes per update")
    ap.add_argument("--duration", type=float, default=600.0)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    torch.manual_seed(args.seed)
    env = PatrolEnv(load_scenario(GRID, {"team.size": 4, "scenario.duration": args.duration}))
    weights = torch.zeros(4, requires_grad=True)
    optimiser = torch.optim.Adam([weights], lr=0.1)
    rng = np.random.default_rng(args.seed)

    def sample(obs: dict[str, np.ndarray]) -> tuple[int, torch.Tensor]:
        dist = torch.distributions.Categorical(logits=logits(weights, obs))
        action = dist.sample()
        return int(action), dist.log_prob(action)

    for it in range(args.iterations):
        logp: list[torch.Tensor] = []
        returns: list[float] = []
        idle = []
        for k in range(args.episodes):
            lp, ret, mean_idle = episode(env, 1000 + it * args.episodes + k, sample)
            logp += lp
            returns += ret
            idle.append(mean_idle)
        r = torch.tensor(returns)
        advantage = (r - r.mean()) / (r.std() + 1e-8)
        loss = -(torch.stack(logp) * advantage).sum() / args.episodes
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        w = weights.detach().numpy().round(2)
        print(f"iteration {it + 1:>3}: mean idleness {np.mean(idle):6.2f} s, weights {w}")

    def greedy(obs: dict[str, np.ndarray]) -> tuple[int, None]:
        return int(torch.argmax(logits(weights.detach(), obs))), None

    def uniform(obs: dict[str, np.ndarray]) -> tuple[int, None]:
        return int(rng.choice(np.flatnonzero(obs["action_mask"]))), None

    trained = np.mean([episode(env, s, greedy)[2] for s in range(5)])
    random = np.mean([episode(env, s, uniform)[2] for s in range(5)])
    print(f"trained: mean idleness {trained:.2f} s; random: {random:.2f} s (seeds 0-4, not trained on)")
    env.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
