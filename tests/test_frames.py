"""Run tables built column by column equal pandas' own construction from rows."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from patrol_sumo.run.frames import typed_frame

DTYPES = {"time": "float64", "agent": "int32", "vertex": "int32", "trip_time": "float64"}


@pytest.mark.parametrize("n", [0, 1, 2000])
def test_typed_frame_is_pandas_frame_of_the_rows(n: int) -> None:
    rng = np.random.default_rng(n)
    rows = [
        (float(rng.random() * 1e4), int(rng.integers(5000)), int(rng.integers(200)), float(rng.random()))
        for _ in range(n)
    ]
    expected = pd.DataFrame(rows, columns=list(DTYPES)).astype(DTYPES)
    got = typed_frame(rows, DTYPES)
    pd.testing.assert_frame_equal(got, expected)
    assert got.dtypes.astype(str).tolist() == list(DTYPES.values())


@pytest.mark.parametrize("n", [0, 3, 500])
def test_visits_table_has_every_visit_in_its_columns(n: int) -> None:
    from patrol_sumo.monitor import IdlenessMonitor
    from patrol_sumo.run.results import visits_frame

    rng = np.random.default_rng(n)
    monitor = IdlenessMonitor(12)
    rows = []
    for k in range(n):
        v, a, f, trip = (
            int(rng.integers(12)),
            int(rng.integers(4)),
            int(rng.integers(12)),
            float(rng.random()),
        )
        monitor.visit(v, float(k), a, f, trip)
        rows.append((float(k), a, v, f, trip))
    cols = ["time", "agent", "vertex", "from_vertex", "trip_time"]
    dtypes = {
        "time": "float64",
        "agent": "int32",
        "vertex": "int32",
        "from_vertex": "int32",
        "trip_time": "float64",
    }
    expected = pd.DataFrame(rows, columns=cols).astype(dtypes)
    pd.testing.assert_frame_equal(visits_frame(monitor), expected)
