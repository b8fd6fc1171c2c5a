"""The start sets of MAGESim's constructed-scenario experiments (spec §7)."""

from __future__ import annotations

#: MAGESim's base start lists (1-based vertex ids) by map and team size.
MAGESIM_BASE: dict[str, dict[int, tuple[int, ...]]] = {
    "grid": {1: (13,), 2: (7, 19), 4: (7, 9, 12, 19), 8: (1, 5, 8, 12, 14, 18, 21, 25)},
    "DIAG_floor1": {1: (31,), 2: (9, 50), 4: (9, 22, 38, 59), 8: (7, 9, 16, 28, 34, 41, 50, 55)},
}

#: How many vertices MAGESim's maps have: a map of the same name but another size (a 4 x 6 grid)
#: is not MAGESim's, and its lists would name vertices twice or not at all.
MAGESIM_VERTICES = {"grid": 25, "DIAG_floor1": 60}


def magesim_start_set(map_name: str, n_vertices: int, team_size: int, r: int) -> tuple[int, ...]:
    """Start vertices (0-based) of MAGESim's run ``r`` (1..5) for a map and team size.

    MAGESim overwrites its list on every run with ``((prev + r - 1) mod N) + 1``, so the shifts
    accumulate: run r uses the base shifted by ``r(r+1)/2`` (1, 3, 6, 10, 15). Maps and team sizes
    without a listed base (and a map of MAGESim's name but not its size) use vertices 1..n.
    """
    if r < 1:
        raise ValueError("start sets are numbered from 1")
    ours = MAGESIM_VERTICES.get(map_name) == n_vertices
    base = MAGESIM_BASE.get(map_name, {}).get(team_size) if ours else None
    base = base or tuple(range(1, team_size + 1))
    shift = r * (r + 1) // 2
    return tuple((b - 1 + shift) % n_vertices for b in base)
