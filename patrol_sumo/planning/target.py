"""A plan's target (``METRIC<=VALUE``), its team-size range, and the confidence bound it is judged by."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from patrol_sumo.errors import InputError, Problem

#: Summary figures a plan can hold under a ceiling (lower is better; s unless said), with what each is.
METRICS: dict[str, str] = {
    "mean_idleness": "time-average idleness over vertices (s)",
    "max_idleness": "longest any vertex waited (s)",
    "p95_vertex_interval": "95th percentile over vertices of each vertex's longest gap (s)",
    "worst_vertex_interval": "largest per-vertex mean visit interval (s)",
    "avg_interval_idleness": "mean over vertices of the per-vertex mean visit interval (s)",
    "median_vertex_interval": "median of the per-vertex mean visit intervals (s)",
    "global_interval_mean": "mean of all visit intervals (s)",
    "global_interval_max": "longest visit interval (s)",
    "unvisited_vertices": "vertices never visited",
}
#: ``share_within:VALUE``: the share of vertices whose longest gap stays within VALUE s (higher is better).
SHARE = "share_within"

_TARGET = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)(?::\s*([^<>=\s]+))?\s*(<=|>=|<|>|=)?\s*(.*?)\s*$")


@dataclass(frozen=True)
class Target:
    """What a plan must meet: ``metric <= value`` (or ``share_within:within >= value``).

    Attributes:
        metric: A :data:`METRICS` name, or :data:`SHARE`.
        value: The ceiling (or, for a share, the floor, as a fraction 0..1).
        within: For :data:`SHARE`, the longest gap (s) a vertex may have to count.
        text: The target as the user wrote it.
    """

    metric: str
    value: float
    within: float | None = None
    text: str = ""

    @property
    def higher_is_better(self) -> bool:
        """Whether the target is a floor (a share of vertices) rather than a ceiling."""
        return self.metric == SHARE

    @property
    def name(self) -> str:
        """The metric as tables name it: ``p95_vertex_interval``, ``share_within_900``."""
        return f"{SHARE}_{self.within:g}" if self.metric == SHARE else self.metric

    @property
    def op(self) -> str:
        """``>=`` or ``<=``."""
        return ">=" if self.higher_is_better else "<="

    def met_by(self, bound: float) -> bool:
        """Whether a confidence bound (the lower one for a share, else the upper one) meets it."""
        return bound >= self.value if self.higher_is_better else bound <= self.value

    def shown(self, x: float) -> str:
        """A metric value as the answer writes it: ``1,032 s``, ``93.8 %``, ``2 vertices``."""
        if not math.isfinite(x):
            return "∞" if x > 0 else "-∞"
        if self.higher_is_better:
            return f"{100 * x:.1f} %"
        digits = 0 if abs(x) >= 100 else 1
        if self.metric == "unvisited_vertices":
            return f"{x:,.{digits}f} vertices"
        return f"{x:,.{digits}f} s"

    def describe(self) -> str:
        """``p95_vertex_interval <= 900 s``, ``share_within:900 >= 95 %``."""
        if self.higher_is_better:
            return f"{SHARE}:{self.within:g} >= {self.shown(self.value)}"
        return f"{self.metric} <= {self.shown(self.value)}"


def _number(text: str) -> float | None:
    try:
        x = float(text)
    except ValueError:
        return None
    return x if math.isfinite(x) else None


def parse_target(text: str, where: str = "--target") -> Target:
    """``"p95_vertex_interval<=900"``, ``"share_within:900>=0.95"`` (or ``>=95%``) as a :class:`Target`.

    Raises:
        InputError: Naming ``where`` and what was expected.
    """
    known = ", ".join([*METRICS, f"{SHARE}:SECONDS"])

    def bad(message: str) -> InputError:
        return InputError([Problem(where, text, message)])

    m = _TARGET.match(text)
    if m is None:
        raise bad(f"expected METRIC<=VALUE or {SHARE}:SECONDS>=SHARE (metrics: {known})")
    metric, within_text, op, value_text = m.groups()
    if metric != SHARE and metric not in METRICS:
        raise bad(f"unknown metric {metric!r}: expected one of {known}")
    if op is None or not value_text:
        want = ">=" if metric == SHARE else "<="
        raise bad(f"expected {metric}{':SECONDS' if metric == SHARE else ''}{want}VALUE")
    if metric == SHARE:
        within = _number(within_text) if within_text is not None else None
        if within is None or within <= 0:
            raise bad(f"expected {SHARE}:SECONDS with a positive number of seconds, e.g. {SHARE}:900>=0.95")
        if op != ">=":
            raise bad(f"a share of vertices is better higher: expected {SHARE}:{within_text}>=SHARE")
        percent = value_text.endswith("%")
        value = _number(value_text.removesuffix("%").strip())
        if value is not None and percent:
            value /= 100
        if value is None or not 0 < value <= 1:
            raise bad(f"expected a share in (0, 1] (or a percentage), got {value_text!r}")
        return Target(SHARE, value, within, text)
    if within_text is not None:
        raise bad(f"{metric} takes no ':' argument (only {SHARE}:SECONDS does)")
    if op != "<=":
        raise bad(f"{metric} is better lower: expected {metric}<=VALUE, got {op!r}")
    value = _number(value_text)
    if value is None or value < 0:
        raise bad(f"expected a number >= 0 after <=, got {value_text!r}")
    return Target(metric, value, None, text)


def parse_teams(text: str, where: str = "--teams") -> tuple[int, int]:
    """``"1..16"`` (or a single size ``"6"``) as ``(1, 16)``.

    Raises:
        InputError: For anything but ``LO..HI`` with 1 <= LO <= HI.
    """
    lo_text, sep, hi_text = text.partition("..")
    try:
        lo, hi = int(lo_text), int(hi_text if sep else lo_text)
    except ValueError:
        raise InputError([Problem(where, text, "expected LO..HI, team sizes like 1..16")]) from None
    if lo < 1:
        raise InputError([Problem(where, text, f"expected LO >= 1 (a team of {lo} patrols nothing)")])
    if hi < lo:
        raise InputError([Problem(where, text, f"an empty range: HI {hi} is below LO {lo}")])
    return lo, hi


def check_confidence(confidence: float, where: str = "--confidence") -> float:
    """``confidence`` if it is in (0, 1), else an :class:`InputError`."""
    if not (isinstance(confidence, int | float) and 0 < confidence < 1):
        raise InputError([Problem(where, str(confidence), "expected a confidence in (0, 1), e.g. 0.95")])
    return float(confidence)


@dataclass(frozen=True)
class Bound:
    """A one-sided Student-t bound of a metric's mean over replications.

    Attributes:
        n: Replications.
        mean: Their mean.
        low: Lower bound at the confidence (``-inf`` with one replication).
        high: Upper bound at the confidence (``inf`` with one replication).
    """

    n: int
    mean: float
    low: float
    high: float


def bound(values: Sequence[float], confidence: float) -> Bound:
    """The one-sided ``confidence`` bounds of the mean of ``values``: mean ∓ t(C, n−1)·s/√n.

    A run without the figure (``None``: no interval was measured) counts as infinitely bad for a
    ceiling, which the caller encodes as ``inf``.
    """
    from scipy import stats

    x = np.asarray(values, dtype=float)
    n = len(x)
    if n == 0:
        raise ValueError("no replications")
    if not np.all(np.isfinite(x)):
        mean = float(np.mean(x)) if not np.any(np.isnan(x)) else math.inf
        return Bound(n, mean, mean, mean)
    mean = float(x.mean())
    if n == 1:
        return Bound(1, mean, -math.inf, math.inf)
    half = float(stats.t.ppf(confidence, n - 1) * x.std(ddof=1) / math.sqrt(n))
    return Bound(n, mean, mean - half, mean + half)


def run_value(target: Target, summary: dict[str, Any], folder: Path) -> float:
    """The target's metric of one finished run (its ``summary.json`` and results folder).

    A share is computed from the run's visits (``visits.parquet``), so any threshold can be asked
    of runs already done; a figure the run could not measure (``None``) is ``inf`` (a ceiling
    it does not meet).
    """
    if target.metric != SHARE:
        x = summary.get(target.metric)
        return math.inf if x is None else float(x)
    import pandas as pd

    from patrol_sumo.monitor import IdlenessMonitor

    visits = pd.read_parquet(folder / "visits.parquet", columns=["time", "vertex", "agent"])
    monitor = IdlenessMonitor.from_visits(int(summary["vertices"]), visits.itertuples(index=False))
    longest = monitor.longest_gaps(float(summary["duration"]))
    assert target.within is not None
    return float(np.mean(longest <= target.within))
