"""The travel-time profile format: one row per directed patrol edge and departure slot.

Columns: ``origin, destination, slot, time_s, departure_time, duration_s, static_duration_s,
distance_m`` and, for fetched data, ``fallback`` (the server fell back to a traffic-unaware mode) and
``error``. Metadata (source, traffic model, fetch time, whether it is synthetic) travels with the
table: in the Parquet schema, and in ``<file>.meta.json`` beside a CSV.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from patrol_sumo.atomic import atomic_path, write_text_atomic
from patrol_sumo.errors import InputError, Problem

COLUMNS = (
    "origin",
    "destination",
    "slot",
    "time_s",
    "departure_time",
    "duration_s",
    "static_duration_s",
    "distance_m",
)
_META_KEY = b"patrol_sumo.travel"


@dataclass
class TravelTimeTable:
    """A validated travel-time profile.

    Attributes:
        frame: The rows, sorted by slot, origin, destination.
        meta: Source, traffic model, fetch time, ``synthetic`` flag, slot length, day and time zone.
    """

    frame: pd.DataFrame
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        keys = [c for c in ("slot", "origin", "destination") if c in self.frame.columns]
        # the file's line of each row (header = line 1), for messages after sorting
        self._lines = np.arange(len(self.frame)) + 2
        if keys:
            try:
                order = self.frame.sort_values(keys, kind="stable").index.to_numpy()
            except TypeError:  # ids mixed with names: validate() says which row
                return
            self.frame = self.frame.loc[order].reset_index(drop=True)
            self._lines = order + 2

    @property
    def edges(self) -> list[tuple[int, int]]:
        """The directed edges, sorted."""
        pairs = self.frame[["origin", "destination"]].drop_duplicates()
        return sorted((int(u), int(v)) for u, v in pairs.itertuples(index=False))

    @property
    def slots(self) -> int:
        """Number of departure slots."""
        return int(self.frame["slot"].max()) + 1

    def matrix(self, column: str = "duration_s") -> tuple[list[tuple[int, int]], np.ndarray]:
        """``(edges, values)`` with ``values[e, slot]``."""
        wide = self.frame.pivot(index=["origin", "destination"], columns="slot", values=column).sort_index()
        return [(int(u), int(v)) for u, v in wide.index], wide.to_numpy(dtype=float)

    def validate(self, file: str, edges: list[tuple[int, int]] | None = None) -> None:
        """Check completeness and values.

        Raises:
            InputError: Naming the file, the column and the first bad row.
        """
        df = self.frame
        missing = [c for c in COLUMNS if c not in df.columns]
        if missing:
            raise InputError([Problem(file, missing[0], f"missing column (expected {', '.join(COLUMNS)})")])
        for col in ("duration_s", "static_duration_s"):
            v = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
            bad = ~np.isfinite(v) | (v <= 0)
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                got = df[col].iloc[i]
                msg = f"row {self._lines[i]}: expected a positive finite number of seconds, got {got!r}"
                raise InputError([Problem(file, col, msg)])
        for col in ("origin", "destination", "slot", "time_s"):
            v = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
            bad = ~np.isfinite(v) | (v < 0) | ((v % 1 != 0) if col != "time_s" else np.zeros(len(v), bool))
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                what = "seconds >= 0" if col == "time_s" else "an id (an integer >= 0)"
                got = df[col].iloc[i]
                raise InputError([Problem(file, col, f"row {self._lines[i]}: expected {what}, got {got!r}")])
        times = df.groupby(df["slot"].astype(int))["time_s"].agg(["min", "max"])
        if (times["min"] != times["max"]).any():
            raise InputError([Problem(file, "time_s", "a slot has rows with different start times")])
        start = times["min"].to_numpy(dtype=float)
        if start[0] != 0 or (np.diff(start) <= 0).any():
            raise InputError(
                [
                    Problem(
                        file, "time_s", f"slot times must start at 0 and increase, got {start[:3].tolist()}…"
                    )
                ]
            )
        k = int(df["slot"].max()) + 1
        if edges is not None:
            unknown = sorted(set(self.edges) - set(edges))
            if unknown:
                raise InputError(
                    [Problem(file, "origin,destination", f"not patrol edges of the graph: {unknown[:5]}")]
                )
        have = set(
            zip(df["origin"].astype(int), df["destination"].astype(int), df["slot"].astype(int), strict=True)
        )
        if len(have) != len(df):
            raise InputError([Problem(file, "slot", "an edge has two rows for the same slot")])
        want_edges = edges if edges is not None else self.edges
        absent = [(u, v, s) for u, v in want_edges for s in range(k) if (u, v, s) not in have]
        if absent:
            u, v, s = absent[0]
            msg = f"{len(absent)} edge-slots missing, e.g. {u}->{v} in slot {s} (every edge needs every slot)"
            raise InputError([Problem(file, "slot", msg)])

    # --- files ----------------------------------------------------------------------------
    def save(self, path: Path) -> None:
        """Write ``.parquet`` (metadata inside) or ``.csv`` (metadata in ``<file>.meta.json``), atomically."""
        if path.suffix == ".parquet":
            table = pa.Table.from_pandas(self.frame, preserve_index=False)
            table = table.replace_schema_metadata(
                {**(table.schema.metadata or {}), _META_KEY: json.dumps(self.meta).encode()}
            )
            with atomic_path(path) as tmp:
                pq.write_table(table, tmp)
        else:
            with atomic_path(path) as tmp:
                self.frame.to_csv(tmp, index=False)
            write_text_atomic(path.with_name(path.name + ".meta.json"), json.dumps(self.meta, indent=2))

    @classmethod
    def load(cls, path: Path, edges: list[tuple[int, int]] | None = None) -> TravelTimeTable:
        """Read and validate a table written by :meth:`save` (or by hand in the same format).

        Raises:
            InputError: If unreadable, incomplete or with bad values.
        """
        try:
            if path.suffix == ".parquet":
                t = pq.read_table(path)
                meta = json.loads((t.schema.metadata or {}).get(_META_KEY, b"{}"))
                df = t.to_pandas()
            else:
                df = pd.read_csv(path)
                side = path.with_name(path.name + ".meta.json")
                meta = json.loads(side.read_text(encoding="utf-8")) if side.exists() else {}
        except (OSError, ValueError, pa.ArrowInvalid) as exc:
            raise InputError([Problem(str(path), "", f"cannot read a travel-time profile: {exc}")]) from None
        table = cls(df, meta)
        table.validate(str(path), edges)
        return table


def mean_pairwise_correlation(values: np.ndarray) -> float:
    """Mean Pearson correlation between the rows' time series (constant rows left out)."""
    keep = values.std(axis=1) > 0
    if keep.sum() < 2:
        return math.nan
    c = np.corrcoef(values[keep])
    return float(c[np.triu_indices_from(c, 1)].mean())
