"""The MNS and SUNS priority networks as torch modules, loaded with the published weights.

Kept apart from the strategies so that torch is imported only when a neural strategy is built.
"""

from __future__ import annotations

import json
from functools import cache
from importlib import resources
from typing import Any

import torch
from torch import nn

DTYPE = torch.float64


@cache
def published_weights() -> dict[str, Any]:
    """The shipped weights (``patrol_sumo/data/network_weights.json``)."""
    text = resources.files("patrol_sumo").joinpath("data/network_weights.json").read_text(encoding="utf-8")
    doc: dict[str, Any] = json.loads(text)
    return doc


def _linear(rows: list[list[float]] | list[float]) -> nn.Linear:
    w = torch.tensor(rows, dtype=DTYPE)
    if w.dim() == 1:
        w = w.unsqueeze(0)
    layer = nn.Linear(w.shape[1], w.shape[0], bias=False, dtype=DTYPE)
    with torch.no_grad():
        layer.weight.copy_(w)
    layer.requires_grad_(False)
    return layer


def leaky(z: torch.Tensor, negative_slope: torch.Tensor | float) -> torch.Tensor:
    """``z`` where ``z > 0``, else ``slope · z`` (the if/else form: slopes may be negative or > 1)."""
    return torch.where(z > 0, z, z * negative_slope)


class MinimalNetwork(nn.Module):
    """MNS: three bias-free hidden units on ``(ι, δ)`` with per-unit leaky slopes, summed."""

    def __init__(self) -> None:
        super().__init__()
        w = published_weights()["mns"]
        self.hidden = _linear(w["hidden"])
        self.register_buffer("slopes", torch.tensor(w["negative_slopes"], dtype=DTYPE))

    def forward(self, features: torch.Tensor) -> torch.Tensor:
        """Priorities ``y`` (shape ``(n,)``) from features ``(n, 2)`` = ``(ι, δ)``."""
        out: torch.Tensor = leaky(self.hidden(features), self.get_buffer("slopes")).sum(dim=-1)
        return out


class SunsNetwork(nn.Module):
    """SUNS: a self branch on ``(ι, δ)`` plus messages from in-neighbours over the edge weight."""

    def __init__(self) -> None:
        super().__init__()
        w = published_weights()["suns"]
        self.slope = float(w["negative_slope"])
        self.self_hidden = _linear(w["self_hidden"])
        self.self_out = _linear(w["self_out"])
        self.edge_hidden = _linear(w["edge_hidden"])
        self.edge_out = _linear(w["edge_out"])
        self.combine = _linear(w["combine"])

    def branches(self, features: torch.Tensor, adjacency: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The self term ``s`` and the aggregated incoming messages ``n`` of every vertex.

        Args:
            features: ``(n, 2)`` node features ``(ι, δ)``.
            adjacency: ``(n, n)`` normalised travel times ``A``; zero where there is no edge.
        """
        a = self.slope
        s = leaky(self.self_out(leaky(self.self_hidden(features), a)), a).squeeze(-1)
        n = features.shape[0]
        # f_qv = (ι_q, δ_q, A_qv) for every ordered pair; e_qv is the message q sends to v
        pair = torch.cat([features.unsqueeze(1).expand(n, n, 2), adjacency.unsqueeze(-1)], dim=-1)
        e = leaky(self.edge_out(leaky(self.edge_hidden(pair), a)), a).squeeze(-1)
        # n_v = Σ_q B_vq e_qv, B the 0/1 pattern of A
        pattern = (adjacency != 0).to(DTYPE)
        return s, (pattern.T * e).sum(dim=0)

    def forward(self, features: torch.Tensor, adjacency: torch.Tensor) -> torch.Tensor:
        """Priorities ``y`` (shape ``(n,)``); arguments as in :meth:`branches`."""
        s, incoming = self.branches(features, adjacency)
        out: torch.Tensor = leaky(self.combine(torch.stack([s, incoming], dim=-1)), self.slope).squeeze(-1)
        return out
