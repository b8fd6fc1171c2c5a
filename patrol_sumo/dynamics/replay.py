"""Replayed dynamics: a measured travel-time CSV per directed edge, or a saved ``profile.parquet``."""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, ClassVar, Literal

import numpy as np

from patrol_sumo.dynamics.base import DYNAMICS, BuildContext, DynamicsPlan, DynamicsSource
from patrol_sumo.dynamics.profile import Interpolation, SpeedProfile, from_long_frame

if TYPE_CHECKING:  # pandas loads when a table is read, not with every scenario
    import pandas as pd
from patrol_sumo.errors import InputError, Problem, read_text
from patrol_sumo.params import NON_NEGATIVE, POSITIVE


@DYNAMICS.register("replay")
@dataclass(frozen=True)
class ReplaySource(DynamicsSource):
    """Replay a travel-time table: ``from,to,time,travel_time`` rows per directed patrol edge.

    Each edge's factor is ``reference / travel_time(t)`` with the reference its fastest time in the
    table (or the graph's nominal time). ``time`` is the time of day in SUMO seconds (less
    ``time_offset``), e.g. every 600 s for 10-minute slots, the first at 0: a run that begins at
    ``scenario.begin`` replays the table from there. Every edge needs a row at every time.

    Attributes:
        file: The CSV table.
        interpolation: ``"hold"`` (sample-and-hold each slot) or ``"linear"``.
        reference: ``"min"`` (each edge's fastest time) or ``"nominal"`` (the graph's nominal time).
        time_offset: Seconds subtracted from the table's times (a table whose clock is not SUMO's).
        update_interval: With linear interpolation, how often speeds are edited (s).
    """

    summary: ClassVar[str] = "replay measured travel times per directed edge (e.g. 10-minute slots)"
    clock_times: ClassVar[bool] = True  # the table's times are times of day
    file: Path
    interpolation: Interpolation = "hold"
    reference: Literal["min", "nominal"] = "min"
    time_offset: Annotated[float, NON_NEGATIVE] = 0.0
    update_interval: Annotated[float, POSITIVE] = 10.0

    def read(self) -> pd.DataFrame:
        """The table, checked: UTF-8 text, the four columns, finite numbers, positive times.

        Raises:
            InputError: Naming the file, the column and the first bad row.
        """
        import pandas as pd

        name = str(self.file)
        text = read_text(self.file)
        header = next(csv.reader(io.StringIO(text)), [])
        need = ["from", "to", "time", "travel_time"]
        missing = [c for c in need if c not in header]
        if missing:
            raise InputError([Problem(name, missing[0], f"missing column (expected {', '.join(need)})")])
        try:
            df = pd.read_csv(io.StringIO(text), dtype=str, keep_default_na=False)  # as written, for messages
        except ValueError as exc:
            raise InputError([Problem(name, "", f"not a CSV table: {exc}")]) from None
        if df.empty:
            raise InputError([Problem(name, "", "no rows: expected from,to,time,travel_time for every edge")])
        for col in need:
            values = pd.to_numeric(df[col], errors="coerce")
            bad = values.isna() | ~np.isfinite(values.fillna(0.0))
            if col in ("from", "to"):
                bad |= values.fillna(0.5) % 1 != 0
            if col == "travel_time":
                bad |= values.fillna(1.0) <= 0
            if bad.any():
                row = int(bad.to_numpy().nonzero()[0][0])
                what = {"from": "a vertex id", "to": "a vertex id", "time": "a time in seconds"}.get(
                    col, "a positive travel time in seconds"
                )
                raise InputError(
                    [Problem(name, col, f"row {row + 2}: expected {what}, got {df[col].iloc[row]!r}")]
                )
            df[col] = values
        dup = df.duplicated(["from", "to", "time"])
        if dup.any():
            r = df[dup].iloc[0]
            at = f"{int(r['from'])}->{int(r['to'])} at time {r['time']:g}"
            raise InputError(
                [Problem(name, "time", f"{at} appears twice: expected one row per edge and time")]
            )
        return df

    def check(self, ctx: BuildContext) -> None:
        """Read and check the table against the graph (before SUMO starts)."""
        self.build(ctx)

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        name = str(self.file)
        df = self.read()
        df = df.assign(time=df["time"] - self.time_offset)
        df = df[df["time"] >= 0]
        unknown = sorted(
            {(int(u), int(v)) for u, v in zip(df["from"], df["to"], strict=True)} - set(ctx.graph.edges)
        )
        if unknown:
            raise InputError([Problem(name, "from,to", f"not patrol edges of the graph: {unknown[:5]}")])
        have = {(int(u), int(v)) for u, v in zip(df["from"], df["to"], strict=True)}
        absent = [e for e in ctx.graph.edges if e not in have]
        if absent:
            u, v = absent[0]
            msg = f"{len(absent)} patrol edges have no rows, e.g. {u}->{v} (every edge is needed)"
            raise InputError([Problem(name, "from,to", msg)])
        frame = df.rename(columns={"from": "from_vertex", "to": "to_vertex"})
        times = from_long_frame(frame, "travel_time", name, self.interpolation, "replay")
        if self.reference == "min":
            ref = times.factors.min(axis=1, keepdims=True)
        else:
            ref = np.array([[ctx.graph.nominal_time(u, v)] for u, v in times.edges])
        factors = ref / times.factors
        # edges without data keep their nominal speed
        known = dict(zip(times.edges, factors, strict=True))
        edges = ctx.graph.edges
        full = np.array([known.get(e, np.ones(len(times.times))) for e in edges])
        profile = SpeedProfile(edges, times.times, full, self.interpolation, "replay")
        return DynamicsPlan(profile)


@DYNAMICS.register("file")
@dataclass(frozen=True)
class ProfileFileSource(DynamicsSource):
    """A saved profile (``profile.parquet`` from an earlier run's results), replayed as it is.

    Attributes:
        file: The Parquet file.
    """

    summary: ClassVar[str] = "a saved profile.parquet (reuse one instance across runs)"
    file: Path

    def check(self, ctx: BuildContext) -> None:
        """Read the profile and check its edges against the graph (before SUMO starts)."""
        self.build(ctx)

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        profile = SpeedProfile.load(self.file)
        unknown = sorted(set(profile.edges) - set(ctx.graph.edges))
        if unknown:
            raise InputError([Problem(str(self.file), "", f"profile edges not in the graph: {unknown[:5]}")])
        known = dict(zip(profile.edges, profile.factors, strict=True))
        full = np.array([known.get(e, np.ones(len(profile.times))) for e in ctx.graph.edges])
        return DynamicsPlan(
            SpeedProfile(ctx.graph.edges, profile.times.copy(), full, profile.interpolation, profile.kind)
        )
