"""``PatrolEnv``: a PettingZoo AEC environment in which the agent that has just arrived acts.

The run is a normal :class:`~patrol_sumo.run.Simulation` (any world; the graph world by default):
the learning agents' strategy hands each decision to the environment, the other agents run the
scenario's strategy. The simulation runs in a thread of its own that stops at every learner's
decision and waits for its action, so the environment steps it one decision at a time; only one of
the two threads runs at any moment, and the same seed gives the same episode.

- **Turn order**: the learner whose vehicle arrived acts; arrivals at the same step in agent
  order (the simulation's), and at t = 0 every learner in index order.
- **Action**: ``Discrete(D)``, ``D`` the largest out-degree of the patrol graph; action ``k`` is
  the ``k``-th neighbour of the agent's vertex in ascending order; ``action_mask`` marks the
  neighbours there are. A learner announces ``Arrive(vertex, target)`` on every decision (teammates
  running SEBS, g-ratio or CBLS read it), and hears the teammates' ``ARRIVE``s.
- **Observation** (what the agent knows): ``observation`` is ``(D, 4)`` per neighbour slot: its
  estimated idleness (s), the believed travel time of the edge to it (s), how many teammates
  announced it as their next vertex, 1 if it is the vertex the agent came from; zeros where
  ``action_mask`` is 0.
- **Reward** (``reward="idleness"``): minus the team's mean true idleness at the decision times
  the time since the agent's previous decision (the integral of the team's idleness since then,
  taken at its right end), in vertex-seconds; so a policy that keeps idleness low collects the least
  negative sum.
- **Truncation** at the scenario's duration; there is no termination.
"""

from __future__ import annotations

import queue
import threading
from typing import Any

import numpy as np

try:
    from gymnasium import spaces
    from pettingzoo import AECEnv
except ImportError as exc:  # an optional part: say how to get it
    raise ImportError("patrol_sumo.env needs PettingZoo: pip install 'patrol-sumo[rl]'") from exc

from patrol_sumo.run import Simulation
from patrol_sumo.scenario.model import Scenario
from patrol_sumo.strategies import AgentContext, Arrive, Decision, DecisionView, Strategy, TargetBook

FEATURES = 4
_END = object()  # the simulation ended (or failed)


class _Learner(Strategy):
    """A strategy whose decisions come from the environment."""

    summary = "decisions from a PatrolEnv"

    def __init__(self, context: AgentContext, env: PatrolEnv) -> None:
        super().__init__(None, context)
        self.env = env
        self.heading = TargetBook(context.team_size, context.agent, context.intention_timeout)

    def receive(self, inbox: Any, idleness: Any) -> None:  # noqa: D102
        idleness.hear_visits(inbox, Arrive, "vertex", at="sent_at")
        self.heading.hear(inbox, Arrive, "next")

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        target = self.env._ask(self.context.agent, view, self)  # blocks until the action comes
        return Decision(target, [Arrive(view.vertex, target)])


class PatrolEnv(AECEnv):  # type: ignore[misc]
    """A patrol run as an AEC environment (see the module for turn order, spaces and reward).

    Args:
        scenario: The scenario (its team, dynamics, comms and duration).
        learners: The agents the environment controls (default: all of them); the others run the
            scenario's strategy.
        reward: ``"idleness"`` (see the module).
        backend: ``"graph"`` (default: no SUMO) or ``"libsumo"``.
    """

    metadata = {"name": "patrol_sumo_v0", "render_modes": [], "is_parallelizable": False}

    def __init__(
        self,
        scenario: Scenario,
        *,
        learners: list[int] | None = None,
        reward: str = "idleness",
        backend: str = "graph",
    ) -> None:
        if reward != "idleness":
            raise ValueError(f"reward: expected 'idleness', got {reward!r}")
        super().__init__()
        self.scenario, self.backend = scenario, backend
        graph = scenario.patrol_graph().graph
        self._neighbours = [tuple(sorted(graph.neighbours(v))) for v in range(graph.n)]
        self.degree = max(len(n) for n in self._neighbours)
        team = range(scenario.team.size)
        self._learners = list(team) if learners is None else sorted(learners)
        self.possible_agents = [f"agent_{i}" for i in self._learners]
        self._obs_space = spaces.Dict(
            {
                "observation": spaces.Box(-np.inf, np.inf, (self.degree, FEATURES), np.float32),
                "action_mask": spaces.Box(0, 1, (self.degree,), np.int8),
            }
        )
        self._act_space = spaces.Discrete(self.degree)
        self._thread: threading.Thread | None = None

    def observation_space(self, agent: str) -> spaces.Space[Any]:  # noqa: D102
        return self._obs_space

    def action_space(self, agent: str) -> spaces.Space[Any]:  # noqa: D102
        return self._act_space

    # --- the simulation's side --------------------------------------------------------------
    def _ask(self, index: int, view: DecisionView, learner: _Learner) -> int:
        """Called in the simulation's thread at a learner's decision: hand it over, wait, return."""
        self._to_env.put((index, view, learner))
        action = self._to_sim.get()
        if action is _END:
            raise _StoppedError
        nbrs = view.neighbours
        return nbrs[action] if 0 <= action < len(nbrs) else nbrs[0]

    def _simulate(self, seed: int | None) -> None:
        sc = self.scenario if seed is None else self.scenario.replace(seed=int(seed))
        make = {i: (lambda ctx, env=self: _Learner(ctx, env)) for i in self._learners}
        try:
            self.sim = Simulation(sc, backend=self.backend, strategies=make)  # before its first decision
            with self.sim as sim:
                sim.run_until(sc.duration)
        except _StoppedError:
            pass
        except BaseException as exc:  # noqa: BLE001 (handed to the caller's thread)
            self._to_env.put(exc)
            return
        self._to_env.put(_END)

    # --- the environment's side -----------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None) -> None:  # noqa: D102
        self.close()
        self.agents = list(self.possible_agents)
        self.rewards = {a: 0.0 for a in self.agents}
        self._cumulative_rewards = {a: 0.0 for a in self.agents}
        self.terminations = {a: False for a in self.agents}
        self.truncations = {a: False for a in self.agents}
        self.infos: dict[str, dict[str, Any]] = {a: {} for a in self.agents}
        self._last_decision = {a: 0.0 for a in self.agents}
        self._observations = {a: self._empty() for a in self.agents}
        self._to_env: queue.Queue[Any] = queue.Queue()
        self._to_sim: queue.Queue[Any] = queue.Queue()
        self._thread = threading.Thread(target=self._simulate, args=(seed,), daemon=True)
        self._thread.start()
        self._next()

    def _empty(self) -> dict[str, np.ndarray]:
        return {
            "observation": np.zeros((self.degree, FEATURES), np.float32),
            "action_mask": np.zeros(self.degree, np.int8),
        }

    def _next(self) -> None:
        """Wait for the simulation's next learner decision (or its end) and select that agent."""
        item = self._to_env.get()
        if isinstance(item, BaseException):
            raise item
        if item is _END:
            self.rewards = {a: 0.0 for a in self.agents}
            for a in self.agents:
                self.truncations[a] = True
            self.agent_selection = self.agents[0] if self.agents else ""
            return
        index, view, learner = item
        name = f"agent_{index}"
        self._observations[name] = self._observe(view, learner)
        t = view.time
        self.rewards = {a: 0.0 for a in self.agents}
        self.rewards[name] = -float(self.sim.true_idleness.mean()) * (t - self._last_decision[name])
        self._last_decision[name] = t
        self._accumulate_rewards()
        self.agent_selection = name

    def _observe(self, view: DecisionView, learner: _Learner) -> dict[str, np.ndarray]:
        obs = self._empty()
        idle = view.idleness.at(view.time)
        heading = learner.heading.counts_at(view.neighbours, view.time)
        for k, j in enumerate(view.neighbours):
            obs["observation"][k] = (idle[j], view.weights[view.vertex, j], heading[k], j == view.previous)
            obs["action_mask"][k] = 1
        return obs

    def observe(self, agent: str) -> dict[str, np.ndarray]:  # noqa: D102
        return self._observations[agent]

    def step(self, action: int | None) -> None:  # noqa: D102
        agent = self.agent_selection
        if self.truncations.get(agent) or self.terminations.get(agent):
            self._was_dead_step(action)
            return
        self._cumulative_rewards[agent] = 0.0
        self._to_sim.put(int(action) if action is not None else 0)
        self._next()

    def close(self) -> None:  # noqa: D102
        thread = self._thread
        if thread is not None and thread.is_alive():
            self._to_sim.put(_END)  # the waiting decision ends the simulation
            thread.join(timeout=30)
        self._thread = None

    def render(self) -> None:  # noqa: D102
        return None


class _StoppedError(Exception):
    """The environment was closed or reset while the simulation waited for an action."""
