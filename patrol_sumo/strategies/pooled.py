"""Strategies that pool idleness tables and avoid others' targets (MNS family, spec §2.3 step 5)."""

from __future__ import annotations

from abc import abstractmethod
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Inbox
from patrol_sumo.strategies.base import AgentContext, Decision, DecisionView, Strategy
from patrol_sumo.strategies.books import IdlenessEstimate, TargetBook
from patrol_sumo.strategies.messages import GoingTo, IdleTable
from patrol_sumo.strategies.paths import ShortestPaths

#: Subtracted from a vertex's priority once per other agent heading there.
TARGET_PENALTY = 9999.0
#: Priority MAGESim gives every vertex that is not a neighbour (see :func:`choose_neighbour`).
NOT_A_NEIGHBOUR = -99999.0


def with_idleness(idleness: NDArray[np.float64], delta: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(ι, δ)`` per vertex: idleness over its maximum, and the normalised distances ``δ``.

    A zero maximum idleness gives all-zero ``ι`` (see :func:`normalised_distances` for ``δ``).
    """
    out = np.empty((len(delta), 2))
    out[:, 1] = delta
    imax = float(idleness.max())
    if imax > 0:
        np.divide(idleness, imax, out=out[:, 0])
    else:
        out[:, 0] = 0.0
    return out


def normalised_distances(distances: NDArray[np.float64]) -> NDArray[np.float64]:
    """``δ``: distances over their maximum, unreachable vertices as the farthest reachable one."""
    d = np.asarray(distances, dtype=float)
    finite = np.isfinite(d)
    if not finite.all():
        d = d.copy()
        d[~finite] = d[finite].max() if finite.any() else 0.0
    dmax = float(d.max())
    return d / dmax if dmax > 0 else np.zeros(len(d))


def choose_neighbour(
    priority: NDArray[np.float64], neighbours: tuple[int, ...], targeted: NDArray[np.int64]
) -> int:
    """Penalise others' targets, keep only neighbours, take the first maximum by vertex id.

    ``targeted[k]`` counts the teammates heading for ``neighbours[k]``. MAGESim sets non-neighbours
    to :data:`NOT_A_NEIGHBOUR` and takes the argmax over all vertices. That is the same choice as
    the argmax over the neighbours alone whenever a neighbour scores above it, which holds unless
    ten or more teammates target every neighbour; then MAGESim would pick a vertex that is not a
    neighbour (or the agent's own), so the choice stays among the neighbours here (large teams,
    e.g. 5,000 agents on 200 vertices, reach that case).
    """
    y = priority[list(neighbours)] - TARGET_PENALTY * targeted
    return neighbours[int(y.argmax())]  # the method: np.argmax's dispatch costs more than the argmax


class PooledTableStrategy(Strategy):
    """Base: share the whole idleness table and the next target on every decision.

    Receivers pool tables by minimum and remember each sender's target; the decision is the
    neighbour of highest priority after the coordination penalties. Subclasses give the priority.
    """

    def __init__(self, params: object, context: AgentContext) -> None:
        super().__init__(params, context)
        self.targets = TargetBook(context.team_size, context.agent, context.intention_timeout)
        self.paths = ShortestPaths()
        self._delta_of: tuple[
            NDArray[np.float64] | None, dict[int, tuple[NDArray[np.float64], list[float]]]
        ] = (
            None,
            {},
        )

    def receive(self, inbox: Inbox, idleness: IdlenessEstimate) -> None:  # noqa: D102
        idleness.pool_tables(inbox, self.context.agent)
        self.targets.hear(inbox, GoingTo, "target")

    @abstractmethod
    def priorities(self, view: DecisionView) -> NDArray[np.float64]:
        """Priority of every vertex (higher is better)."""

    def certain_choice(
        self, view: DecisionView, idleness: NDArray[np.float64], counts: list[int]
    ) -> int | None:
        """A shortcut to the decision, or ``None`` when only :meth:`priorities` can settle it.

        Subclasses whose full priorities are costly may score the neighbours alone, in a cheaper
        arithmetic, and return the choice only when its margin over every other neighbour exceeds
        the cheaper arithmetic's error bound: the choice is then the one the full priorities make
        (see :func:`certain_argmax`). The default has no shortcut.

        Args:
            view: The decision view.
            idleness: ``view.idleness.at(view.time)``.
            counts: Teammates heading for each neighbour (``view.neighbours[k]``'s at ``k``).
        """
        return None

    def features(self, view: DecisionView) -> NDArray[np.float64]:
        """``(ι, δ)`` of every vertex from the agent's idleness and believed distances."""
        return with_idleness(view.idleness.at(view.time), self.deltas(view)[0])

    def deltas(self, view: DecisionView) -> tuple[NDArray[np.float64], list[float]]:
        """``δ`` of every vertex from ``view.vertex``, and the same at its neighbours as floats."""
        # δ depends only on the belief matrix and the vertex: kept per vertex until the matrix changes
        if view.weights is not self._delta_of[0]:
            self._delta_of = (view.weights, {})
        delta = self._delta_of[1].get(view.vertex)
        if delta is None:
            d = normalised_distances(self.paths.distances(view.weights, view.vertex))
            delta = self._delta_of[1][view.vertex] = (d, d[list(view.neighbours)].tolist())
        return delta

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        idleness = view.idleness.at(view.time)
        counts = self.targets.counts_at(view.neighbours, view.time)
        target = self.certain_choice(view, idleness, counts)
        if target is None:
            y = self.priorities(view)
            target = choose_neighbour(y, view.neighbours, np.array(counts, dtype=np.int64))
        return Decision(target, [IdleTable.snapshot(idleness), GoingTo(target)])


#: How far :func:`rounding_bound` stays above the textbook bound on floating-point rounding.
ROUNDING_MARGIN = 2.0**9


def rounding_bound(magnitude: float, operations: int) -> float:
    """A bound on how far one evaluation of a network's score may be from its exact value.

    Each floating-point operation rounds its result by at most ``u = 2^-53`` of it, so ``n``
    operations on values whose absolute terms sum to at most ``magnitude`` stay within
    ``γ_n · magnitude``, ``γ_n = n·u / (1 - n·u)`` (Higham, *Accuracy and Stability of Numerical
    Algorithms*, §3.1). Two evaluations of the same arithmetic in another order or fusion (plain
    floats here, torch's kernels in the network) are then within twice that of each other, which
    :func:`certain_argmax` allows for. :data:`ROUNDING_MARGIN` covers what the count leaves out
    (the inputs' own division, a leaky unit's slope near zero).

    Args:
        magnitude: A bound on the sum of the absolute values of the terms, from the weights and
            the inputs' range.
        operations: The operations on the longest way from the inputs to the score.
    """
    n_u = operations * 2.0**-53
    return ROUNDING_MARGIN * magnitude * n_u / (1.0 - n_u)


def certain_argmax(
    scores: list[float], counts: list[int], error: float, same_inputs: Callable[[int, int], bool]
) -> int | None:
    """The index :func:`choose_neighbour` would pick, when ``scores`` are within ``error`` of its own.

    ``scores`` approximate the priorities at the neighbours, each within ``error`` of the exact
    value; ``same_inputs(j, k)`` says whether scores ``j`` and ``k`` come from the same inputs. The
    penalised scores are compared as :func:`choose_neighbour` does. The first maximum is returned
    if it beats every other neighbour by more than twice the error (plus the rounding of the
    penalty), so that the exact priorities, wherever they are within the bound, rank it first as
    well; a neighbour with the same inputs and count ties exactly in both arithmetics, and the
    first maximum wins that tie in both. Otherwise ``None``: a near tie that only the exact
    priorities can settle.
    """
    penalised = [y - TARGET_PENALTY * c for y, c in zip(scores, counts, strict=True)]
    best = max(penalised)
    k = penalised.index(best)
    for j, u in enumerate(penalised):
        # each side may be off by the error, and the penalty's subtraction rounds each by half an ulp
        near = j != k and best - u <= 2.0 * error + 4e-16 * (abs(best) + abs(u))
        if near and (counts[j] != counts[k] or not same_inputs(j, k)):
            return None
    return k
