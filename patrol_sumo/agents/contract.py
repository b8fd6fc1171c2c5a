"""What a strategy and a belief promise the run, checked as it goes (built-in or plug-in alike).

A decision is a :class:`~patrol_sumo.strategies.base.Decision` naming a neighbour of the agent's
vertex; the weights a belief hands a strategy are an ``n × n`` array, finite and positive on every
patrol edge (checked once per array: beliefs hand out a new one when their values change). A
strategy's or belief's exception becomes the same one line, with the file and line it raised at.
"""

from __future__ import annotations

import inspect
import os
import traceback
from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.errors import PluginError


def describe(kind: str, obj: object) -> str:
    """``"strategy NoBacktrackStrategy (examples/no_backtrack_strategy.py)"``."""
    cls = type(obj)
    return f"{kind} {cls.__name__} ({_where(cls)})"


def _where(cls: type) -> str:
    try:
        file = inspect.getsourcefile(cls) or "?"
    except TypeError:  # a class made where there is no file
        return "?"
    try:
        rel = os.path.relpath(file)
    except ValueError:  # another drive
        return file
    return rel if not rel.startswith("..") else file


def raised(
    exc: Exception, parts: dict[str, object], at: float, agent: int, vertex: int
) -> PluginError | None:
    """The plug-in error for ``exc`` if it was raised inside one of ``parts`` (kind -> object), else ``None``.

    The innermost frame in the part's own file names the line.
    """
    frames = traceback.extract_tb(exc.__traceback__)
    files = {kind: _file(obj) for kind, obj in parts.items()}
    for frame in reversed(frames):
        for kind, file in files.items():
            if file is not None and frame.filename == file:
                name = os.path.basename(file)
                what = f"raised {type(exc).__name__}: {exc} (at {name}:{frame.lineno})"
                return PluginError(describe(kind, parts[kind]), at, agent, vertex, what)
    return None


def _file(obj: object) -> str | None:
    try:
        return inspect.getsourcefile(type(obj))
    except TypeError:
        return None


def bad_decision(decision: Any, neighbours: tuple[int, ...], vertex: int) -> str | None:
    """What is wrong with a strategy's decision at ``vertex`` (``None``: nothing)."""
    from patrol_sumo.strategies.base import Decision

    if not isinstance(decision, Decision):
        return f"decide returned {type(decision).__name__}: expected a Decision(target, messages)"
    target = decision.target
    if target in neighbours:
        return None
    if target == vertex:
        return f"chose to stay at vertex {vertex}: expected one of its neighbours {list(neighbours)}"
    return f"chose vertex {target!r}, not a neighbour of vertex {vertex} (its neighbours: {list(neighbours)})"


def trusted(obj: object) -> bool:
    """Whether ``obj`` is one of patrol-sumo's own (tested) strategies or beliefs, not a plug-in."""
    return type(obj).__module__.startswith("patrol_sumo.")


def bad_weights(weights: Any, flat: NDArray[np.int64], n: int) -> str | None:
    """What is wrong with a belief's weights (``None``: an ``n × n`` array, finite and > 0 on the edges).

    Args:
        weights: What the belief handed over.
        flat: The patrol edges as flat indices ``u * n + v``.
        n: The number of vertices.
    """
    if not isinstance(weights, np.ndarray) or weights.shape != (n, n):
        shape = getattr(weights, "shape", None)
        got = f"{type(weights).__name__} of shape {shape}" if shape is not None else type(weights).__name__
        return f"weights were {got}: expected an {n} x {n} numpy array"
    w = weights.take(flat)
    if w.min() > 0 and w.max() < np.inf:  # NaN fails both
        return None
    bad = np.flatnonzero(~(np.isfinite(w) & (w > 0)))
    u, v = divmod(int(flat[bad[0]]), n)
    more = f" (and {len(bad) - 1} more edges)" if len(bad) > 1 else ""
    return (
        f"handed the strategy weight {float(w[bad[0]])!r} for edge ({u}, {v}){more}: "
        "expected finite, positive trip times"
    )
