"""MNS and SUNS: neural priority networks with MNS-style coordination (spec §2.3)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.errors import InputError
from patrol_sumo.params import Described
from patrol_sumo.strategies.base import STRATEGIES, AgentContext, DecisionView
from patrol_sumo.strategies.network_weights import mns_weights, suns_weights
from patrol_sumo.strategies.pooled import PooledTableStrategy, certain_argmax, rounding_bound

#: Up to this many vertices, MNS's shortcut reads the idleness as Python floats (the same values).
IDLENESS_AS_FLOATS_UP_TO = 64


#: A network's weights: a shipped set by name, or a weight file.
Weights = Annotated[
    Literal["published", "retrained"] | Path,
    Described("'published', 'retrained' or a weight file (JSON)"),
]


def _checked(file: Path | str, read: Any) -> None:
    """Read the weight file now, so that a bad one is refused when the scenario is read."""
    try:
        read(file)
    except InputError as exc:  # a parameter's check: "field: what is wrong"
        raise ValueError(f"weights: {exc.problems[0]}") from None


@dataclass(frozen=True)
class MnsParams:
    """Parameters of MNS.

    Attributes:
        weights: ``"published"`` (the paper's), ``"retrained"`` (trained here under dynamic
            environments, ``results/learning/``), or a weight file (JSON with an ``mns`` table:
            ``hidden``, one ``[w_idleness, w_distance]`` row per hidden unit, and
            ``negative_slopes``, one per unit), e.g. one ``patrol-sumo train`` wrote.
    """

    weights: Weights = "published"

    def __post_init__(self) -> None:
        _checked(self.weights, mns_weights)


@dataclass(frozen=True)
class SunsParams:
    """Parameters of SUNS.

    Attributes:
        weights: ``"published"`` (the paper's) or a weight file (JSON with a ``suns`` table:
            ``negative_slope``, ``self_hidden``, ``self_out``, ``edge_hidden``, ``edge_out``,
            ``combine``), e.g. one ``patrol-sumo train --strategy suns`` wrote.
    """

    weights: Weights = "published"

    def __post_init__(self) -> None:
        _checked(self.weights, suns_weights)


@STRATEGIES.register("mns")
class MinimalNetworkStrategy(PooledTableStrategy):
    """MNS: a three-neuron network scores every vertex from normalised idleness and distance.

    Distances are shortest paths on the belief matrix; tables are pooled by minimum and other
    agents' targets are avoided.
    """

    Params = MnsParams
    summary = "Minimal Network Strategy: 3-neuron net on (idleness, distance), pooled tables, avoids targets"

    def __init__(self, params: MnsParams, context: AgentContext) -> None:
        super().__init__(params, context)
        import torch  # only neural strategies pay for importing torch

        from patrol_sumo.strategies.networks import DTYPE, MinimalNetwork

        self._torch, self._dtype = torch, DTYPE
        self.network = MinimalNetwork(mns_weights(params.weights)).eval()
        # the layer's weight without autograd, transposed: x @ W^T is what the layer computes
        self._weight_t = self.network.hidden.weight.detach().t()
        self._slopes = self.network.get_buffer("slopes").numpy()
        self._buffers: dict[int, tuple[NDArray[np.float64], Any, NDArray[np.float64], Any]] = {}
        # the units as (w_ι, w_δ, slope) floats for scoring a few neighbours in plain arithmetic
        units = [
            (float(a), float(b), float(s))
            for (a, b), s in zip(self._weight_t.t().tolist(), self._slopes, strict=True)
        ]
        self._units = units
        # the terms of y for features of magnitude <= 1, and the operations on a score's way (per
        # unit two products, their sum, the slope and the sum over the units)
        self._magnitude = sum(max(1.0, abs(s)) * (abs(a) + abs(b)) for a, b, s in units)
        self._operations = 5 * len(units)

    def _hidden(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        """The hidden layer's pre-activations ``x W^T`` by torch's kernel, in buffers kept per size.

        The features are copied into a tensor that shares memory with a numpy array and the product
        is written into another: no tensor is created per call (a decision is a few microseconds).
        """
        n = len(x)
        buffers = self._buffers.get(n)
        if buffers is None:
            x_np = np.empty((n, 2))
            z_np = np.empty((n, self._weight_t.shape[1]))
            to_tensor = self._torch.from_numpy
            buffers = self._buffers[n] = (x_np, to_tensor(x_np), z_np, to_tensor(z_np))
        x_np, x_t, z_np, z_t = buffers
        x_np[...] = x
        self._torch.mm(x_t, self._weight_t, out=z_t)
        return z_np

    def certain_choice(  # noqa: D102
        self, view: DecisionView, idleness: NDArray[np.float64], counts: list[int]
    ) -> int | None:
        # the network at the neighbours only, in Python floats: the choice when its margin is certain
        delta = self.deltas(view)[1]
        if len(idleness) <= IDLENESS_AS_FLOATS_UP_TO:  # Python floats beat numpy's per-call cost
            values = idleness.tolist()
            imax = max(values)
            iota = [values[j] / imax for j in view.neighbours] if imax > 0 else [0.0] * len(delta)
        else:
            imax = float(idleness.max())
            iota = (idleness[list(view.neighbours)] / imax).tolist() if imax > 0 else [0.0] * len(delta)
        units = self._units
        scores = []
        for i, d in zip(iota, delta, strict=True):
            y = 0.0  # the units summed in the network's order
            for a, b, s in units:
                z = i * a + d * b
                y += z if z > 0 else z * s
            scores.append(y)
        # ι <= 1 (divided by the largest), δ in [0, 1]
        error = rounding_bound(self._magnitude * max(1.0, -min(iota)), self._operations)

        def same_inputs(j: int, k: int) -> bool:
            return iota[j] == iota[k] and delta[j] == delta[k]

        k = certain_argmax(scores, counts, error, same_inputs)
        return None if k is None else view.neighbours[k]

    def priorities(self, view: DecisionView) -> NDArray[np.float64]:  # noqa: D102
        # The network's own hidden layer (torch's kernel, so the same rounding), then its leaky units
        # and their sum in numpy: the same operations in the same order, without torch's per-op cost
        # (tests/test_strategies.py checks this against MinimalNetwork.forward bit for bit).
        z = self._hidden(self.features(view))
        z = np.where(z > 0, z, z * self._slopes)  # a new array: the buffer is free for the next call
        y = z[:, 0].copy()
        for unit in range(1, z.shape[1]):  # summed in the network's order
            y += z[:, unit]
        return y


@dataclass(frozen=True)
class _SunsLocal:
    """What SUNS needs to score the neighbours of one vertex under one belief matrix.

    Rows are the ``k`` neighbours' self terms, then one row per message into a neighbour, grouped
    by neighbour in the order the network sums them. Each row's hidden pre-activations are
    ``ι_row · slope + offset``: everything but the idleness is fixed until the matrix changes.
    """

    rows: NDArray[np.int64]  # the vertex whose idleness enters each row
    slope: NDArray[np.float64]  # (rows, units): the hidden units' weights on ι
    offset: NDArray[np.float64]  # (rows, units): the rest of their pre-activations
    out: NDArray[np.float64]  # (rows, units): each row's output weights (the narrower branch padded with 0)
    messages: list[tuple[int, int]]  # per neighbour: its message rows, a slice (start, stop)
    fixed: NDArray[np.float64]  # (rows, 2): each row's inputs other than ι, (δ, A) (A = 0: self)
    magnitude: float  # bound on |y| over the neighbours for ι in [0, 1] (for the error bound)
    operations: int  # operations on the longest way to a neighbour's score (for the error bound)

    def same_inputs(self, iota: NDArray[np.float64], i: int, j: int) -> bool:
        """Whether neighbours ``i`` and ``j`` are scored from the same numbers (an exact tie)."""
        (a, b), (c, d) = self.messages[i], self.messages[j]
        if b - a != d - c or iota[i] != iota[j] or (self.fixed[i] != self.fixed[j]).any():
            return False
        return bool((iota[a:b] == iota[c:d]).all() and (self.fixed[a:b] == self.fixed[c:d]).all())


@STRATEGIES.register("suns")
class SunsStrategy(PooledTableStrategy):
    """SUNS: the larger graph network; nodes also hear their in-neighbours over the edge weights.

    Edge weights are the belief matrix divided by its mean non-zero entry.
    """

    Params = SunsParams
    summary = "SUNS graph network on (idleness, distance) and normalised edge times, MNS coordination"

    def __init__(self, params: SunsParams, context: AgentContext) -> None:
        super().__init__(params, context)
        import torch

        from patrol_sumo.strategies.networks import DTYPE, SunsNetwork, message_edges

        self._torch, self._dtype, self._message_edges = torch, DTYPE, message_edges
        self.network = SunsNetwork(suns_weights(params.weights)).eval()
        self._edges_of: tuple[NDArray[np.float64], Any] | None = None
        self._local_of: tuple[NDArray[np.float64] | None, dict[int, _SunsLocal]] = (None, {})
        self._scale_of: tuple[NDArray[np.float64] | None, float] = (None, 1.0)
        net = self.network

        def weight(layer: Any) -> NDArray[np.float64]:
            return np.asarray(layer.weight.detach().numpy(), dtype=float)

        self._self_hidden, self._self_out = weight(net.self_hidden), weight(net.self_out)[0]
        self._edge_hidden, self._edge_out = weight(net.edge_hidden), weight(net.edge_out)[0]
        self._combine = tuple(float(c) for c in weight(net.combine)[0])
        # a row's weights on ι and δ (and A), and its output weights, both branches as wide as the wider
        self._width = width = max(len(self._self_out), len(self._edge_out))

        def padded(rows: tuple[NDArray[np.float64], ...]) -> tuple[NDArray[np.float64], ...]:
            return tuple(np.pad(u, (0, width - len(u))) for u in rows)

        self._self_rows = padded((*self._self_hidden.T, self._self_out))
        self._edge_rows = padded((*self._edge_hidden.T, self._edge_out))
        # |output| per unit of input magnitude; a leaky unit grows a value by at most max(1, |slope|)
        grow = max(1.0, abs(net.slope))
        self._self_gain = grow**2 * float(np.abs(self._self_out) @ np.abs(self._self_hidden).sum(axis=1))
        self._edge_gain = grow**2 * float(np.abs(self._edge_out) @ np.abs(self._edge_hidden).sum(axis=1))
        self._combine_gain = grow
        # leaky with a slope in [0, 1] is the larger of z and slope·z (one numpy call, not where)
        self._leaky_is_max = 0.0 <= net.slope <= 1.0
        # per row: up to 3 products and 2 sums into each unit, its slope and output weight, the sum
        # over the units and the row's slope
        self._row_operations = 7 * width + 1

    def _scale(self, weights: NDArray[np.float64]) -> float:
        """The mean non-zero entry of ``weights`` (kept while the matrix is the same)."""
        if self._scale_of[0] is not weights:
            nonzero = weights[weights > 0]
            self._scale_of = (weights, float(nonzero.mean()) if nonzero.size else 1.0)
        return self._scale_of[1]

    def edges(self, weights: NDArray[np.float64]) -> Any:
        """SUNS's message edges of ``A = Ŵ / mean non-zero Ŵ``, rebuilt only when the belief changes."""
        if self._edges_of is None or self._edges_of[0] is not weights:
            scale = self._scale(weights)
            self._edges_of = (weights, self._message_edges(self._torch.from_numpy(weights / scale)))
        return self._edges_of[1]

    def _local(self, view: DecisionView) -> _SunsLocal:
        """The neighbours' rows for ``view.vertex`` (kept until the belief matrix changes)."""
        w = view.weights
        if w is not self._local_of[0]:
            self._local_of = (w, {})
        local = self._local_of[1].get(view.vertex)
        if local is not None:
            return local
        delta, nbrs = self.deltas(view)[0], np.array(view.neighbours, dtype=np.int64)
        k = len(nbrs)
        # n_v = Σ_q B_vq e_qv with f_qv = (ι_q, δ_q, A_qv): the pairs in the network's order
        # (torch.nonzero of A, row-major: by receiver, then sender), A as the network divides it
        scale = self._scale(w)
        group, senders = np.nonzero(w[nbrs] / scale)
        a_in = w[senders, nbrs[group]] / scale
        m = len(senders)
        rows = np.concatenate([nbrs, senders])
        width = self._width
        slope, offset, out = (np.empty((k + m, width)) for _ in range(3))
        (s_iota, s_delta, s_out), (e_iota, e_delta, e_a, e_out) = self._self_rows, self._edge_rows
        slope[:k], slope[k:] = s_iota, e_iota
        np.multiply(delta[nbrs][:, None], s_delta, out=offset[:k])
        offset[k:] = delta[senders][:, None] * e_delta + a_in[:, None] * e_a
        out[:k], out[k:] = s_out, e_out
        per_neighbour = np.bincount(group, minlength=k)
        stops = k + np.cumsum(per_neighbour)
        messages = list(zip((stops - per_neighbour).tolist(), stops.tolist(), strict=True))
        fixed = np.stack([delta[rows], np.concatenate([np.zeros(k), a_in])], axis=1)
        c_self, c_in = (abs(c) for c in self._combine)
        per_message = np.bincount(group, weights=np.maximum(1.0, a_in), minlength=k)
        magnitude = self._combine_gain * float(
            (c_self * self._self_gain + c_in * self._edge_gain * per_message).max()
        )
        # the self row and every message of the busiest neighbour, their sum, the combination
        most = int(per_neighbour.max()) if k else 0
        operations = (1 + most) * self._row_operations + most + 4
        local = self._local_of[1][view.vertex] = _SunsLocal(
            rows, slope, offset, out, messages, fixed, magnitude, operations
        )
        return local

    def certain_choice(  # noqa: D102
        self, view: DecisionView, idleness: NDArray[np.float64], counts: list[int]
    ) -> int | None:
        # the network at the neighbours only, in plain arithmetic: the choice if it is certain
        local, slope = self._local(view), self.network.slope
        imax = float(idleness.max())
        iota = idleness[local.rows] / imax if imax > 0 else np.zeros(len(local.rows))
        h = iota[:, None] * local.slope + local.offset
        h = np.maximum(h, h * slope) if self._leaky_is_max else np.where(h > 0, h, h * slope)
        z = [x if x > 0 else x * slope for x in (h * local.out).sum(axis=1).tolist()]
        c_self, c_in = self._combine
        scores = []
        for i, (start, stop) in enumerate(local.messages):
            y = c_self * z[i] + c_in * sum(z[start:stop])
            scores.append(y if y > 0 else y * slope)
        scale = max(1.0, -float(iota.min()))
        error = rounding_bound(local.magnitude * scale, local.operations)
        choice = certain_argmax(scores, counts, error, lambda i, j: local.same_inputs(iota, i, j))
        return None if choice is None else view.neighbours[choice]

    def priorities(self, view: DecisionView) -> NDArray[np.float64]:  # noqa: D102
        torch = self._torch
        with torch.inference_mode():
            x = torch.from_numpy(self.features(view))
            y = self.network.output(*self.network.branches_on(x, self.edges(view.weights)))
            return np.asarray(y.numpy(), dtype=float)
