"""The MNS and SUNS priority networks as torch modules, made from their weights.

Kept apart from the strategies so that torch is imported only when a neural strategy is built.
"""

from __future__ import annotations

import numpy as np
import torch
from numpy.typing import NDArray
from torch import nn

from patrol_sumo.strategies.network_weights import MnsWeights, SunsWeights, mns_weights, suns_weights

DTYPE = torch.float64


def _linear(w: NDArray[np.float64]) -> nn.Linear:
    """A bias-free layer with weights ``w`` (``(outputs, inputs)``, or one output's ``(inputs,)``)."""
    weight = torch.tensor(np.atleast_2d(w), dtype=DTYPE)
    layer = nn.Linear(weight.shape[1], weight.shape[0], bias=False, dtype=DTYPE)
    with torch.no_grad():
        layer.weight.copy_(weight)
    layer.requires_grad_(False)
    return layer


def leaky(z: torch.Tensor, negative_slope: torch.Tensor | float) -> torch.Tensor:
    """``z`` where ``z > 0``, else ``slope · z`` (the if/else form: slopes may be negative or > 1)."""
    return torch.where(z > 0, z, z * negative_slope)


class MinimalNetwork(nn.Module):
    """MNS: bias-free hidden units on ``(ι, δ)`` with per-unit leaky slopes, summed.

    Args:
        weights: The network's weights (default: the published ones).
    """

    def __init__(self, weights: MnsWeights | None = None) -> None:
        super().__init__()
        w = weights or mns_weights()
        self.hidden = _linear(w.hidden)
        self.register_buffer("slopes", torch.tensor(w.slopes, dtype=DTYPE))

    def forward(self, features: torch.Tensor) -> torch.Tensor:
        """Priorities ``y`` (shape ``(n,)``) from features ``(n, 2)`` = ``(ι, δ)``."""
        out: torch.Tensor = leaky(self.hidden(features), self.get_buffer("slopes")).sum(dim=-1)
        return out


def message_edges(adjacency: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The terms of SUNS's aggregation: ``(v, q, A_qv)`` for every ``B_vq = 1``.

    Only these pairs carry messages, so SUNS costs O(edges) per decision, not O(n²).
    """
    receiver, sender = torch.nonzero(adjacency, as_tuple=True)
    return receiver, sender, adjacency[sender, receiver]


class SunsNetwork(nn.Module):
    """SUNS: a self branch on ``(ι, δ)`` plus messages from in-neighbours over the edge weight.

    Args:
        weights: The network's weights (default: the published ones).
    """

    def __init__(self, weights: SunsWeights | None = None) -> None:
        super().__init__()
        w = weights or suns_weights()
        self.slope = w.slope
        self.self_hidden = _linear(w.self_hidden)
        self.self_out = _linear(w.self_out)
        self.edge_hidden = _linear(w.edge_hidden)
        self.edge_out = _linear(w.edge_out)
        self.combine = _linear(w.combine)

    def branches(self, features: torch.Tensor, adjacency: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The self term ``s`` and the aggregated incoming messages ``n`` of every vertex.

        Args:
            features: ``(n, 2)`` node features ``(ι, δ)``.
            adjacency: ``(n, n)`` normalised travel times ``A``; zero where there is no edge.
        """
        return self.branches_on(features, message_edges(adjacency))

    def branches_on(
        self, features: torch.Tensor, edges: tuple[torch.Tensor, torch.Tensor, torch.Tensor]
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """:meth:`branches` with the message edges from :func:`message_edges` (reusable per matrix)."""
        a = self.slope
        s = leaky(self.self_out(leaky(self.self_hidden(features), a)), a).squeeze(-1)
        receiver, sender, weight = edges
        # e_qv from f_qv = (ι_q, δ_q, A_qv); n_v = Σ_q B_vq e_qv
        pair = torch.cat([features[sender], weight.unsqueeze(-1)], dim=-1)
        e = leaky(self.edge_out(leaky(self.edge_hidden(pair), a)), a).squeeze(-1)
        incoming = torch.zeros(features.shape[0], dtype=features.dtype).index_add_(0, receiver, e)
        return s, incoming

    def forward(self, features: torch.Tensor, adjacency: torch.Tensor) -> torch.Tensor:
        """Priorities ``y`` (shape ``(n,)``); arguments as in :meth:`branches`."""
        return self.output(*self.branches(features, adjacency))

    def output(self, s: torch.Tensor, incoming: torch.Tensor) -> torch.Tensor:
        """``y = φ(c_s·s + c_n·n)`` from the two branches."""
        out: torch.Tensor = leaky(self.combine(torch.stack([s, incoming], dim=-1)), self.slope).squeeze(-1)
        return out
