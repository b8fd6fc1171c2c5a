"""A speed-factor profile: one factor per directed patrol edge over time."""

from __future__ import annotations

import bisect
import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.atomic import atomic_path
from patrol_sumo.errors import InputError, Problem

if TYPE_CHECKING:  # pandas and pyarrow load when a table is read or written, not with every scenario
    import pandas as pd

Interpolation = Literal["hold", "linear"]

#: A factor at or below this counts as blocked in the statistics (the blockage profile uses 0.1).
BLOCKED = 0.1 + 1e-9


@dataclass(frozen=True, eq=False)
class SpeedProfile:
    """Speed factors ``s_e(t)`` of directed patrol edges; actual speed = nominal speed × factor.

    Attributes:
        edges: The directed patrol edges, one row of ``factors`` each.
        times: Sample times (s), ascending, the first at 0.
        factors: ``(len(edges), len(times))`` factors, all > 0.
        interpolation: ``"hold"`` keeps each sample until the next (sample-and-hold); ``"linear"``
            interpolates between samples. After the last sample the last value holds.
        kind: Where the profile came from (``"blockages"``, ``"replay"``, ...).
    """

    edges: tuple[tuple[int, int], ...]
    times: NDArray[np.float64]
    factors: NDArray[np.float64]
    interpolation: Interpolation = "hold"
    kind: str = ""
    _times: list[float] = field(init=False, repr=False, compare=False)  # times as a list, for slot()

    def __post_init__(self) -> None:
        if self.factors.shape != (len(self.edges), len(self.times)):
            raise ValueError(f"factors shape {self.factors.shape} != ({len(self.edges)}, {len(self.times)})")
        if len(self.times) == 0 or self.times[0] != 0 or np.any(np.diff(self.times) <= 0):
            raise ValueError("profile times must start at 0 and increase")
        if not np.all(self.factors > 0):
            raise ValueError("speed factors must be > 0")
        self.times.setflags(write=False)
        self.factors.setflags(write=False)
        object.__setattr__(self, "_times", self.times.tolist())

    @property
    def index(self) -> dict[tuple[int, int], int]:
        """Row of each edge."""
        return {e: i for i, e in enumerate(self.edges)}

    def slot(self, t: float) -> int:
        """Index of the last sample at or before ``t``."""
        return max(bisect.bisect_right(self._times, t + 1e-9) - 1, 0)  # as np.searchsorted(side="right")

    def at(self, t: float) -> NDArray[np.float64]:
        """Factors of every edge at time ``t``."""
        k = self.slot(t)
        if self.interpolation == "hold" or k + 1 >= len(self.times):
            return np.asarray(self.factors[:, k])
        t0, t1 = self.times[k], self.times[k + 1]
        w = (t - t0) / (t1 - t0)
        return np.asarray((1 - w) * self.factors[:, k] + w * self.factors[:, k + 1])

    def next_change(self, t: float, step: float) -> float:
        """When the factors next change after ``t`` (every ``step`` while interpolating linearly)."""
        k = self.slot(t)
        if k + 1 >= len(self.times):
            return float("inf")
        if self.interpolation == "linear":
            return t + step
        return float(self.times[k + 1])

    def window(self, begin: float) -> SpeedProfile:
        """The profile from ``begin`` on, its times counted from ``begin`` (the same speeds, later).

        The sample in force at ``begin`` (interpolated, when linear) becomes the one at 0.
        """
        if begin == 0:
            return self
        k = self.slot(begin)
        later = self.times[k + 1 :] - begin
        first = (
            self.at(begin)[:, None]
            if self.interpolation == "linear" and k + 1 < len(self.times)
            else self.factors[:, k : k + 1]
        )
        return SpeedProfile(
            self.edges,
            np.concatenate([[0.0], later]),
            np.concatenate([first, self.factors[:, k + 1 :]], axis=1),
            self.interpolation,
            self.kind,
        )

    def digest(self) -> str:
        """A short content hash, equal for equal profiles (to check that matched runs share one)."""
        h = hashlib.sha256()
        h.update(json.dumps([self.edges, self.interpolation]).encode())
        h.update(np.ascontiguousarray(self.times).tobytes())
        h.update(np.ascontiguousarray(self.factors).tobytes())
        return h.hexdigest()[:12]

    def inverse_mean(self, horizon: float | None = None) -> float:
        """Time-average of ``1/s`` over edges and time (the slow-down a lazy agent would see)."""
        return float(np.mean(self._time_weighted(1.0 / self.factors, horizon)))

    def blocked_fraction(self, horizon: float | None = None) -> float:
        """Fraction of edge-time at factor 0.1 or below."""
        return float(np.mean(self._time_weighted((self.factors <= BLOCKED).astype(float), horizon)))

    def _time_weighted(self, values: NDArray[np.float64], horizon: float | None) -> NDArray[np.float64]:
        end = float(
            horizon
            if horizon is not None
            else self.times[-1] + (self.times[-1] - self.times[-2] if len(self.times) > 1 else 1.0)
        )
        # samples after the horizon weigh nothing, and the one before it only up to the horizon
        widths = np.diff(np.minimum(np.append(self.times, end), end)).clip(min=0)
        return np.asarray((values * widths).sum(axis=1) / widths.sum())

    # --- files ----------------------------------------------------------------------------
    def to_frame(self) -> pd.DataFrame:
        """Long format: ``time, from_vertex, to_vertex, factor``."""
        import pandas as pd

        e = np.array(self.edges, dtype=np.int32).reshape(-1, 2)
        k = len(self.times)
        return pd.DataFrame(
            {
                "time": np.tile(self.times, len(self.edges)),
                "from_vertex": np.repeat(e[:, 0], k),
                "to_vertex": np.repeat(e[:, 1], k),
                "factor": self.factors.reshape(-1),
            }
        )

    def save(self, path: Path) -> None:
        """Write a Parquet file (atomically); ``interpolation`` and ``kind`` go in its metadata."""
        data = self.to_parquet_bytes()
        with atomic_path(path) as tmp:
            tmp.write_bytes(data)

    def to_parquet_bytes(self) -> bytes:
        """The Parquet file :meth:`save` writes, as bytes."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pandas(self.to_frame(), preserve_index=False)
        meta = {
            b"patrol_sumo.profile": json.dumps(
                {"interpolation": self.interpolation, "kind": self.kind}
            ).encode()
        }
        table = table.replace_schema_metadata({**(table.schema.metadata or {}), **meta})
        sink = pa.BufferOutputStream()
        pq.write_table(table, sink)
        return bytes(sink.getvalue().to_pybytes())

    @classmethod
    def load(cls, path: Path) -> SpeedProfile:
        """Read a file written by :meth:`save`.

        Raises:
            InputError: If the file is missing, unreadable or not a profile.
        """
        import pyarrow as pa
        import pyarrow.parquet as pq

        try:
            table = pq.read_table(path)
        except (OSError, pa.ArrowInvalid) as exc:
            raise InputError([Problem(str(path), "", f"cannot read a profile: {exc}")]) from None
        meta = json.loads((table.schema.metadata or {}).get(b"patrol_sumo.profile", b"{}"))
        df = table.to_pandas()
        need = {"time", "from_vertex", "to_vertex", "factor"}
        if not need <= set(df.columns):
            raise InputError(
                [Problem(str(path), "", f"expected columns {sorted(need)}, got {list(df.columns)}")]
            )
        return from_long_frame(
            df, "factor", str(path), meta.get("interpolation", "hold"), meta.get("kind", "file")
        )


def from_long_frame(
    df: pd.DataFrame, value: str, file: str, interpolation: Interpolation, kind: str
) -> SpeedProfile:
    """A profile from a long table ``time, from_vertex, to_vertex, <value>`` (every edge at every time).

    Raises:
        InputError: If some edge lacks a time the others have, or values are not positive.
    """
    import pandas as pd

    if df.empty:
        raise InputError([Problem(file, "", "no rows: expected a value per edge and time")])
    if df.duplicated(["from_vertex", "to_vertex", "time"]).any():
        raise InputError([Problem(file, "time", "an edge has two rows at one time: expected one")])
    if not np.isfinite(pd.to_numeric(df[value], errors="coerce")).all():
        raise InputError([Problem(file, value, "expected finite numbers")])
    wide = df.pivot_table(index=["from_vertex", "to_vertex"], columns="time", values=value, aggfunc="first")
    if wide.isna().any().any():
        raise InputError([Problem(file, value, "every edge needs a value at every time of the table")])
    times = np.asarray(wide.columns, dtype=float)
    values = wide.to_numpy(dtype=float)
    if not np.all(values > 0):
        raise InputError([Problem(file, value, "expected positive values")])
    if times[0] != 0:
        raise InputError([Problem(file, "time", f"expected the first time to be 0, got {times[0]:g}")])
    edges = tuple((int(u), int(v)) for u, v in wide.index)
    return SpeedProfile(edges, times, values, interpolation, kind)


def with_changes(
    base: SpeedProfile | None,
    edges: tuple[tuple[int, int], ...],
    changes: list[tuple[float, int, float]],
) -> SpeedProfile | None:
    """``base`` with manual changes laid over it: ``(time, edge row, factor)`` holds from ``time`` on.

    A later change of the same edge replaces an earlier one; a change overrides ``base`` for that
    edge from its time to the end. Without changes, ``base`` itself is returned.

    Args:
        base: The profile the run applies (``None``: every edge at factor 1).
        edges: The patrol edges, in the graph's order (``base.edges`` when there is a base).
        changes: The manual changes, in time order.
    """
    if not changes:
        return base
    change_times = {t for t, _, _ in changes}
    times = set(change_times) | {0.0}
    if base is not None:
        times |= {float(t) for t in base.times}
        if base.interpolation == "linear":
            # keep the base's ramp up to a change, then jump: a point just before each change
            times |= {t - 1e-6 for t in change_times if t > 1e-6}
    grid = np.array(sorted(times))
    factors = np.ones((len(edges), len(grid)))
    if base is not None:
        for k, t in enumerate(grid):
            factors[:, k] = base.at(float(t))
    for t, row, factor in changes:
        factors[row, grid >= t - 1e-9] = factor
    interpolation: Interpolation = base.interpolation if base is not None else "hold"
    kind = f"{base.kind}+manual" if base is not None else "manual"
    return SpeedProfile(edges, grid, factors, interpolation, kind)
