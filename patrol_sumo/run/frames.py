"""Tables of a run's records, built column by column."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd


def typed_frame(rows: Sequence[tuple[Any, ...]], dtypes: dict[str, str]) -> pd.DataFrame:
    """``rows`` (one tuple per row, fields in the order of ``dtypes``) as a DataFrame of those dtypes.

    The table ``pd.DataFrame(rows, columns=...).astype(dtypes)`` gives, built from one array per
    column: a run's thousands of visits in a fraction of the time pandas needs to infer the columns
    of a list of tuples.
    """
    names = list(dtypes)
    columns = list(zip(*rows, strict=True)) if rows else [()] * len(names)
    arrays = {name: np.array(values, dtype=dtypes[name]) for name, values in zip(names, columns, strict=True)}
    return pd.DataFrame(arrays)
