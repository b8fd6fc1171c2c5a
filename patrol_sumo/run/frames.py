"""Tables of a run's records, built column by column."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd


def typed_columns(columns: Mapping[str, Sequence[Any]], dtypes: dict[str, str]) -> pd.DataFrame:
    """A DataFrame with the columns of ``dtypes``, in its order, from ``columns`` (absent: empty)."""
    return pd.DataFrame({name: np.array(columns.get(name, ()), dtype=dt) for name, dt in dtypes.items()})


def typed_frame(rows: Sequence[tuple[Any, ...]], dtypes: dict[str, str]) -> pd.DataFrame:
    """``rows`` (one tuple per row, fields in the order of ``dtypes``) as a DataFrame of those dtypes.

    The table ``pd.DataFrame(rows, columns=...).astype(dtypes)`` gives, built from one array per
    column: a run's thousands of visits in a fraction of the time pandas needs to infer the columns
    of a list of tuples.
    """
    return typed_columns(dict(zip(dtypes, zip(*rows, strict=True), strict=True)) if rows else {}, dtypes)
