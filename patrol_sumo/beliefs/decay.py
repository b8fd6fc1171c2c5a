"""Decay: observed edges take the observation, the others relax towards the mean belief (spec §3.3-§3.5)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated, Any, Literal

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.beliefs.base import BELIEFS, BeliefContext, MatrixBelief, Observation
from patrol_sumo.params import Range


@dataclass(frozen=True)
class DecayParams:
    """Parameters of the decay belief.

    Attributes:
        mode: ``"code"``: on each own arrival every edge moves ``1 - factor`` of the way to the mean,
            received observations only overwrite (MAGESim, what produced the paper's tables);
            ``"paper"``: at every update, own or received, every edge moves by ``1 - (1 - phi)^Δt``
            with Δt the seconds since the last update, and once more before a decision.
        factor: Per-arrival retention of the code mode.
        phi: Decay rate per second of the paper mode.
    """

    mode: Literal["code", "paper"] = "code"
    factor: Annotated[float, Range(gt=0, le=1)] = 0.975
    phi: Annotated[float, Range(ge=0, lt=1)] = 0.0025


def relax(w: NDArray[np.float64], mask: NDArray[np.bool_], retain: float) -> NDArray[np.float64]:
    """``W̄ + retain·(W - W̄)`` on the edges, with ``W̄`` the mean belief over the edges (a new array)."""
    out = w.copy()
    mean = float(w[mask].mean())
    out[mask] = mean + retain * (w[mask] - mean)
    return out


def relax_to(
    w: NDArray[np.float64], target: NDArray[np.float64], mask: NDArray[np.bool_], retain: float
) -> NDArray[np.float64]:
    """``T + retain·(W - T)`` on the edges, edge by edge towards ``target`` (a new array)."""
    out = w.copy()
    out[mask] = target[mask] + retain * (w[mask] - target[mask])
    return out


@BELIEFS.register("decay")
class DecayBelief(MatrixBelief):
    """Observed edges take the measured time; every other edge relaxes towards the mean belief.

    The mean is over this agent's own beliefs of all edges (each direction once), before the new
    observation is written.
    """

    Params = DecayParams
    summary = "observed edges take the trip time, the others relax towards the mean belief (Roth-Erev)"

    def __init__(self, params: DecayParams, context: BeliefContext) -> None:
        super().__init__(params, context)
        self.last_update: float | None = 0.0  # the prior holds from time 0

    def _relax(self, w: NDArray[np.float64], retain: float) -> NDArray[np.float64]:
        """Move every edge ``1 - retain`` of the way to where this layer decays to (the mean belief)."""
        return relax(w, self.edge_mask, retain)

    def _decay_to(self, t: float) -> NDArray[np.float64]:
        w = self._weights
        if self.last_update is not None and t > self.last_update:
            w = self._relax(w, (1.0 - self.params.phi) ** (t - self.last_update))
        self.last_update = t
        return w

    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:  # noqa: D102
        p: Any = self.params
        if p.mode == "code":
            if not own:
                self.overwrite(edge, weight)
                return
            w = self._relax(self._weights, p.factor)
        else:
            w = self._decay_to(t)
            w = w.copy() if w is self._weights else w
        self.write_edge(w, edge, weight)
        self.set_weights(w)

    def observe_received(self, received: list[tuple[Observation, float]]) -> None:  # noqa: D102
        if self.params.mode == "code":
            self.overwrite_many(received)  # received observations only overwrite: one copy per inbox
        else:
            super().observe_received(received)

    def weights(self, t: float) -> NDArray[np.float64]:  # noqa: D102
        if self.params.mode == "paper" and self.last_update is not None and t > self.last_update:
            self.set_weights(self._decay_to(t))  # catch-up decay before a decision between updates
        return self._weights


@dataclass(frozen=True)
class DecayPriorParams(DecayParams):
    """Parameters of the decay-to-prior belief (tuned on generated lattice maps, see the README).

    Attributes:
        mode: As for decay: ``"paper"`` (per second of time, the default here) or ``"code"`` (per own
            arrival).
        factor: Per-arrival retention of the code mode.
        phi: Decay rate per second of the paper mode (0.0015: an observation's excess halves in 462 s).
    """

    mode: Literal["code", "paper"] = "paper"
    factor: Annotated[float, Range(gt=0, le=1)] = 0.975
    phi: Annotated[float, Range(ge=0, lt=1)] = 0.0015


@BELIEFS.register("decay-prior")
class DecayToPriorBelief(DecayBelief):
    """Decay as the paper's, but each edge relaxes towards its own prior, not the graph's mean belief.

    The paper's rule pulls every edge to one mean, which on a graph whose edges differ in length
    makes long edges look short and short ones long; here an edge nobody has measured for a while
    is believed at its prior, as lazy would, and a measurement wears off edge by edge.
    """

    Params = DecayPriorParams
    summary = "observed edges take the trip time, the others relax towards their own prior"

    def _relax(self, w: NDArray[np.float64], retain: float) -> NDArray[np.float64]:
        return relax_to(w, self.context.prior, self.edge_mask, retain)
