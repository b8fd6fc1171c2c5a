"""The MNS and SUNS networks' weights, read from a weight file and checked (no torch needed).

A weight file is JSON with an ``"mns"`` and/or a ``"suns"`` table (the shipped one,
``patrol_sumo/data/network_weights.json``, holds the published weights). Rows are output units,
columns inputs; there are no biases. The number of hidden units is the file's: every shape is read
from it and checked against the others, so any consistent file runs (on the fast path too) and an
inconsistent one is refused with a line naming the file and the key.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.errors import InputError, Problem

PUBLISHED = "patrol_sumo/data/network_weights.json"


@dataclass(frozen=True)
class MnsWeights:
    """MNS: ``y = Σ_u leaky_u(hidden_u · (ι, δ))``.

    Attributes:
        hidden: ``(units, 2)``: each hidden unit's weights on ``(ι, δ)``.
        slopes: ``(units,)``: each unit's slope below zero.
    """

    hidden: NDArray[np.float64]
    slopes: NDArray[np.float64]


@dataclass(frozen=True)
class SunsWeights:
    """SUNS: a self branch on ``(ι, δ)``, a message branch on ``(ι_q, δ_q, A_qv)``, combined.

    Attributes:
        slope: The leaky units' slope below zero (every unit's).
        self_hidden: ``(units, 2)``.
        self_out: ``(units,)``.
        edge_hidden: ``(units, 3)``.
        edge_out: ``(units,)``.
        combine: ``(2,)``: the weights of the self term and of the summed messages.
    """

    slope: float
    self_hidden: NDArray[np.float64]
    self_out: NDArray[np.float64]
    edge_hidden: NDArray[np.float64]
    edge_out: NDArray[np.float64]
    combine: NDArray[np.float64]


def _array(
    doc: dict[str, Any], key: str, shape: tuple[int | None, ...], where: str, what: str
) -> NDArray[np.float64]:
    """``doc[key]`` as a float array of ``shape`` (``None``: any length), or the problem named."""
    value = doc.get(key.rsplit(".", 1)[-1])
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError):
        array = np.zeros((0,))
    ok = array.ndim == len(shape) and all(
        s is None or s == n for s, n in zip(shape, array.shape, strict=True)
    )
    if not ok or array.size == 0 or not np.isfinite(array).all():
        raise InputError([Problem(where, key, f"expected {what}, got {value!r}"[:300])])
    return array


@cache
def _document(file: str | None) -> tuple[dict[str, Any], str]:
    """The weight file's JSON and the name problems use (the shipped file for ``None``)."""
    if file is None:
        text = (
            resources.files("patrol_sumo").joinpath("data/network_weights.json").read_text(encoding="utf-8")
        )
        return json.loads(text), PUBLISHED
    try:
        doc = json.loads(Path(file).read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError([Problem(file, "", f"cannot read the weight file: {exc.strerror}")]) from None
    except json.JSONDecodeError as exc:
        raise InputError([Problem(file, "", f"not JSON: {exc.msg} at line {exc.lineno}")]) from None
    if not isinstance(doc, dict):
        raise InputError([Problem(file, "", "expected a JSON object with an 'mns' or 'suns' table")])
    return doc, file


def _table(file: Path | None, name: str) -> tuple[dict[str, Any], str]:
    doc, where = _document(None if file is None else str(file))
    table = doc.get(name)
    if not isinstance(table, dict):
        raise InputError([Problem(where, name, f"expected a table of the {name.upper()} network's weights")])
    return table, where


def mns_weights(file: Path | None = None) -> MnsWeights:
    """The MNS weights of ``file`` (default: the published ones), their shapes checked."""
    t, where = _table(file, "mns")
    hidden = _array(t, "mns.hidden", (None, 2), where, "one [w_idleness, w_distance] row per hidden unit")
    units = len(hidden)
    slopes = _array(t, "mns.negative_slopes", (units,), where, f"{units} slopes, one per hidden unit")
    return MnsWeights(hidden, slopes)


def suns_weights(file: Path | None = None) -> SunsWeights:
    """The SUNS weights of ``file`` (default: the published ones), their shapes checked."""
    t, where = _table(file, "suns")
    slope = _array(t, "suns.negative_slope", (), where, "one number, the leaky units' slope")
    self_hidden = _array(t, "suns.self_hidden", (None, 2), where, "one [w_idleness, w_distance] row per unit")
    n_self = len(self_hidden)
    self_out = _array(t, "suns.self_out", (n_self,), where, f"{n_self} weights, one per self_hidden unit")
    edge_hidden = _array(
        t, "suns.edge_hidden", (None, 3), where, "one [w_idleness, w_distance, w_edge] row per unit"
    )
    n_edge = len(edge_hidden)
    edge_out = _array(t, "suns.edge_out", (n_edge,), where, f"{n_edge} weights, one per edge_hidden unit")
    combine = _array(t, "suns.combine", (2,), where, "[w_self, w_messages]")
    return SunsWeights(float(slope), self_hidden, self_out, edge_hidden, edge_out, combine)
