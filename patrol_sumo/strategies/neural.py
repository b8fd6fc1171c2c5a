"""MNS and SUNS: neural priority networks with MNS-style coordination (spec §2.3)."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.strategies.base import STRATEGIES, AgentContext, DecisionView
from patrol_sumo.strategies.pooled import PooledTableStrategy


@STRATEGIES.register("mns")
class MinimalNetworkStrategy(PooledTableStrategy):
    """MNS: a three-neuron network scores every vertex from normalised idleness and distance.

    Distances are shortest paths on the belief matrix; tables are pooled by minimum and other
    agents' targets are avoided.
    """

    summary = "Minimal Network Strategy: 3-neuron net on (idleness, distance), pooled tables, avoids targets"

    def __init__(self, params: Any, context: AgentContext) -> None:
        super().__init__(params, context)
        import torch  # only neural strategies pay for importing torch

        from patrol_sumo.strategies.networks import DTYPE, MinimalNetwork

        self._torch, self._dtype = torch, DTYPE
        self.network = MinimalNetwork().eval()
        # the layer's weight without autograd, transposed: x @ W^T is what the layer computes
        self._weight_t = self.network.hidden.weight.detach().t()
        self._slopes = self.network.get_buffer("slopes").numpy()
        self._buffers: dict[int, tuple[NDArray[np.float64], Any, NDArray[np.float64], Any]] = {}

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

    def priorities(self, view: DecisionView) -> NDArray[np.float64]:  # noqa: D102
        # The network's own hidden layer (torch's kernel, so the same rounding), then its leaky units
        # and their sum in numpy: the same operations in the same order, without torch's per-op cost
        # (tests/test_strategies.py checks this against MinimalNetwork.forward bit for bit).
        z = self._hidden(self.features(view))
        z = np.where(z > 0, z, z * self._slopes)  # a new array: the buffer is free for the next call
        return np.asarray((z[:, 0] + z[:, 1]) + z[:, 2])


@STRATEGIES.register("suns")
class SunsStrategy(PooledTableStrategy):
    """SUNS: the larger graph network; nodes also hear their in-neighbours over the edge weights.

    Edge weights are the belief matrix divided by its mean non-zero entry.
    """

    summary = "SUNS graph network on (idleness, distance) and normalised edge times, MNS coordination"

    def __init__(self, params: Any, context: AgentContext) -> None:
        super().__init__(params, context)
        import torch

        from patrol_sumo.strategies.networks import DTYPE, SunsNetwork, message_edges

        self._torch, self._dtype, self._message_edges = torch, DTYPE, message_edges
        self.network = SunsNetwork().eval()
        self._edges_of: tuple[NDArray[np.float64], Any] | None = None

    def edges(self, weights: NDArray[np.float64]) -> Any:
        """SUNS's message edges of ``A = Ŵ / mean non-zero Ŵ``, rebuilt only when the belief changes."""
        if self._edges_of is None or self._edges_of[0] is not weights:
            nonzero = weights[weights > 0]
            scale = float(nonzero.mean()) if nonzero.size else 1.0
            self._edges_of = (weights, self._message_edges(self._torch.from_numpy(weights / scale)))
        return self._edges_of[1]

    def priorities(self, view: DecisionView) -> NDArray[np.float64]:  # noqa: D102
        torch = self._torch
        with torch.inference_mode():
            x = torch.from_numpy(self.features(view))
            y = self.network.output(*self.network.branches_on(x, self.edges(view.weights)))
            return np.asarray(y.numpy(), dtype=float)
