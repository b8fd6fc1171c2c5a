"""The MNS and SUNS networks' weights, read from a weight file and checked (no torch needed).

A weight file is JSON with an ``"mns"`` and/or a ``"suns"`` table. Two sets are shipped, by name:
``"published"`` (``patrol_sumo/data/network_weights.json``, the paper's MNS and SUNS) and
``"retrained"`` (``patrol_sumo/data/network_weights_retrained.json``, MNS trained here under
dynamic environments with ``patrol-sumo train``; see ``results/learning/README.md``). Rows are output units,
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

#: The weight sets shipped with the package: name -> file under ``patrol_sumo/``.
SHIPPED = {"published": "data/network_weights.json", "retrained": "data/network_weights_retrained.json"}
#: A weight set: a shipped one by name, or a weight file.
WeightSet = Path | str | None
PUBLISHED = f"patrol_sumo/{SHIPPED['published']}"


@dataclass(frozen=True)
class MnsWeights:
    """MNS: ``y = Σ_u leaky_u(hidden_u · (ι, δ))``.

    Attributes:
        hidden: ``(units, 2)``: each hidden unit's weights on ``(ι, δ)``.
        slopes: ``(units,)``: each unit's slope below zero.
    """

    hidden: NDArray[np.float64]
    slopes: NDArray[np.float64]

    def vector(self) -> NDArray[np.float64]:
        """Every weight in one vector: ``hidden`` row by row, then ``slopes`` (what training varies)."""
        return np.concatenate([self.hidden.ravel(), self.slopes])

    def with_vector(self, x: NDArray[np.float64]) -> MnsWeights:
        """Weights of this network's shape with the values of ``x`` (as :meth:`vector` orders them)."""
        units = len(self.slopes)
        x = np.asarray(x, dtype=float)
        return MnsWeights(x[: 2 * units].reshape(units, 2).copy(), x[2 * units : 3 * units].copy())

    def table(self) -> dict[str, Any]:
        """The weight file's ``mns`` table."""
        return {"hidden": self.hidden.tolist(), "negative_slopes": self.slopes.tolist()}

    def input_weights(self) -> dict[str, float]:
        """How strongly the network reads each input: the summed ``|w|`` over its units."""
        a = np.abs(self.hidden)
        return {"idleness": float(a[:, 0].sum()), "distance": float(a[:, 1].sum())}

    def sensitivity(self, points: int = 101) -> dict[str, float]:
        """The mean ``|∂y/∂ι|`` and ``|∂y/∂δ|`` over the inputs' square ``[0, 1]²`` (a grid).

        A unit's slope multiplies its weights where it is negative, so the raw weights alone do not
        say how much a decision moves with each input; this does.
        """
        grid = np.linspace(0.0, 1.0, points)
        iota, delta = (a.ravel() for a in np.meshgrid(grid, grid))
        z = np.outer(iota, self.hidden[:, 0]) + np.outer(delta, self.hidden[:, 1])
        gain = np.where(z > 0, 1.0, self.slopes)  # d leaky(z) / dz per point and unit
        return {
            "idleness": float(np.abs(gain @ self.hidden[:, 0]).mean()),
            "distance": float(np.abs(gain @ self.hidden[:, 1]).mean()),
        }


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

    def _parts(self) -> list[NDArray[np.float64]]:
        return [np.array([self.slope]), self.self_hidden, self.self_out, self.edge_hidden, self.edge_out]

    def vector(self) -> NDArray[np.float64]:
        """Every weight in one vector: the slope, then each table row by row, ``combine`` last."""
        return np.concatenate([p.ravel() for p in self._parts()] + [self.combine])

    def with_vector(self, x: NDArray[np.float64]) -> SunsWeights:
        """Weights of this network's shape with the values of ``x`` (as :meth:`vector` orders them)."""
        x = np.asarray(x, dtype=float)
        out, start = [], 0
        for p in [*self._parts(), self.combine]:
            out.append(x[start : start + p.size].reshape(p.shape).copy())
            start += p.size
        return SunsWeights(float(out[0][0]), *out[1:])

    def table(self) -> dict[str, Any]:
        """The weight file's ``suns`` table."""
        return {
            "negative_slope": self.slope,
            "self_hidden": self.self_hidden.tolist(),
            "self_out": self.self_out.tolist(),
            "edge_hidden": self.edge_hidden.tolist(),
            "edge_out": self.edge_out.tolist(),
            "combine": self.combine.tolist(),
        }

    def input_weights(self) -> dict[str, float]:
        """How strongly the network reads each input: the summed ``|w|`` of its first layers.

        ``edge`` is the message branch's weight on the normalised edge time ``A_qv``.
        """
        s, e = np.abs(self.self_hidden), np.abs(self.edge_hidden)
        return {
            "idleness": float(s[:, 0].sum() + e[:, 0].sum()),
            "distance": float(s[:, 1].sum() + e[:, 1].sum()),
            "edge": float(e[:, 2].sum()),
        }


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
    """The weight file's JSON and the name problems use (a shipped set by name; ``None``: published)."""
    if file is None or file in SHIPPED:
        name = SHIPPED[file or "published"]
        text = resources.files("patrol_sumo").joinpath(name).read_text(encoding="utf-8")
        return json.loads(text), f"patrol_sumo/{name}"
    try:
        doc = json.loads(Path(file).read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError([Problem(file, "", f"cannot read the weight file: {exc.strerror}")]) from None
    except json.JSONDecodeError as exc:
        raise InputError([Problem(file, "", f"not JSON: {exc.msg} at line {exc.lineno}")]) from None
    if not isinstance(doc, dict):
        raise InputError([Problem(file, "", "expected a JSON object with an 'mns' or 'suns' table")])
    return doc, file


def shipped_file(name: str) -> Path:
    """The file a shipped weight set's name stands for (what a run id digests for it)."""
    return Path(str(resources.files("patrol_sumo").joinpath(SHIPPED[name])))


def _table(file: WeightSet, name: str) -> tuple[dict[str, Any], str]:
    doc, where = _document(None if file is None else str(file))
    table = doc.get(name)
    if not isinstance(table, dict):
        raise InputError([Problem(where, name, f"expected a table of the {name.upper()} network's weights")])
    return table, where


def write_weight_file(file: Path, tables: dict[str, MnsWeights | SunsWeights], about: dict[str, Any]) -> Path:
    """Write a weight file (atomically): ``_about`` (where the weights come from) and one table each.

    Args:
        file: Where to write it.
        tables: ``"mns"`` and/or ``"suns"`` -> the weights.
        about: What made them (method, budget, training set, …).
    """
    from patrol_sumo.atomic import write_text_atomic

    doc: dict[str, Any] = {"_about": about} | {name: w.table() for name, w in tables.items()}
    write_text_atomic(file, json.dumps(doc, indent=2) + "\n")
    return file


def mns_weights(file: WeightSet = None) -> MnsWeights:
    """The MNS weights of ``file`` (a shipped set's name, or a file; default: published), shapes checked."""
    t, where = _table(file, "mns")
    hidden = _array(t, "mns.hidden", (None, 2), where, "one [w_idleness, w_distance] row per hidden unit")
    units = len(hidden)
    slopes = _array(t, "mns.negative_slopes", (units,), where, f"{units} slopes, one per hidden unit")
    return MnsWeights(hidden, slopes)


def suns_weights(file: WeightSet = None) -> SunsWeights:
    """The SUNS weights of ``file`` (a shipped set's name, or a file; default: published), shapes checked."""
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
