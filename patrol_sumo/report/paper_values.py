"""Published numbers of Ward, Richards & Hunt (shared/spec/paper.tex), to print beside ours."""

from __future__ import annotations

STRATEGIES = ("sebs", "er", "mns")
PROFILES = ("blockages", "fast-walk", "smooth-walk")
METHODS = ("simple", "decay", "omniscient")

#: Table 1: lazy, idleness relative to no dynamics; [profile][n] -> (SEBS, ER, MNS).
RELATIVE_TO_NO_DYNAMICS: dict[str, dict[int, tuple[float, float, float]]] = {
    "blockages": {
        1: (3.10, 2.54, 2.49),
        2: (3.01, 2.67, 2.84),
        4: (3.06, 3.12, 2.97),
        8: (3.40, 3.76, 3.12),
        16: (3.37, 4.26, 2.98),
    },
    "fast-walk": {
        1: (4.14, 3.71, 3.65),
        2: (4.66, 5.12, 5.07),
        4: (5.77, 5.38, 5.47),
        8: (5.94, 6.28, 5.86),
        16: (7.20, 7.70, 6.70),
    },
    "smooth-walk": {
        1: (1.19, 1.18, 1.13),
        2: (1.20, 1.22, 1.19),
        4: (1.22, 1.22, 1.26),
        8: (1.30, 1.37, 1.28),
        16: (1.27, 1.45, 1.26),
    },
}

#: Table 2: relative to lazy by profile; [method][profile] -> (SEBS, ER, MNS).
BY_PROFILE: dict[str, dict[str, tuple[float, float, float]]] = {
    "simple": {
        "blockages": (0.78, 0.79, 0.97),
        "fast-walk": (1.05, 1.09, 1.01),
        "smooth-walk": (0.89, 0.86, 0.96),
    },
    "decay": {
        "blockages": (0.77, 0.79, 0.96),
        "fast-walk": (0.99, 1.02, 1.01),
        "smooth-walk": (0.89, 0.87, 0.97),
    },
    "omniscient": {
        "blockages": (0.68, 0.71, 0.93),
        "fast-walk": (0.82, 0.86, 0.95),
        "smooth-walk": (0.86, 0.84, 0.96),
    },
}

#: Table 3: relative to lazy by team size; [method][n] -> (SEBS, ER, MNS).
BY_TEAM_SIZE: dict[str, dict[int, tuple[float, float, float]]] = {
    "simple": {
        1: (1.01, 1.01, 0.98),
        2: (0.99, 1.00, 0.98),
        4: (0.93, 0.97, 1.01),
        8: (0.83, 0.83, 0.98),
        16: (0.79, 0.76, 0.95),
    },
    "decay": {
        1: (0.95, 0.97, 0.99),
        2: (0.94, 0.96, 1.01),
        4: (0.90, 0.94, 0.99),
        8: (0.84, 0.82, 0.98),
        16: (0.79, 0.76, 0.94),
    },
    "omniscient": {
        1: (0.87, 0.91, 0.92),
        2: (0.86, 0.90, 0.93),
        4: (0.81, 0.83, 0.98),
        8: (0.71, 0.71, 0.97),
        16: (0.71, 0.66, 0.93),
    },
}

#: Table 4: lazy, no dynamics, relative to no noise; sigma -> (SEBS, ER, MNS).
NOISE: dict[float, tuple[float, float, float]] = {
    0.05: (1.00, 0.99, 1.00),
    0.10: (1.00, 0.99, 0.99),
    0.20: (1.00, 0.99, 0.99),
    0.40: (1.06, 1.04, 0.98),
    0.80: (1.09, 1.10, 0.99),
    1.60: (1.14, 1.16, 0.99),
}

#: Grand means relative to lazy, and the Wilcoxon p of decay vs simple.
GRAND_MEANS = {"simple": 0.934, "decay": 0.920, "omniscient": 0.846}
WILCOXON_DECAY_VS_SIMPLE_P = 0.038

#: Table 5 (real-world): lazy relative to no dynamics; n -> (SEBS, ER, MNS).
REAL_RELATIVE_TO_NO_DYNAMICS: dict[int, tuple[float, float, float]] = {
    1: (1.33, 1.33, 1.35),
    2: (1.24, 1.27, 1.30),
    4: (1.27, 1.31, 1.29),
    8: (1.29, 1.28, 1.31),
}

#: Table 6 (real-world): relative to lazy by team size; [method][n] -> (SEBS, ER, MNS).
REAL_BY_TEAM_SIZE: dict[str, dict[int, tuple[float, float, float]]] = {
    "simple": {1: (1.00, 1.00, 1.05), 2: (1.20, 1.18, 1.05), 4: (1.18, 1.13, 1.05), 8: (1.06, 1.14, 1.01)},
    "decay": {1: (0.94, 0.94, 1.01), 2: (1.04, 1.01, 1.00), 4: (1.07, 1.00, 1.01), 8: (0.97, 1.04, 1.00)},
    "omniscient": {
        1: (0.94, 0.94, 1.01),
        2: (1.01, 0.99, 1.01),
        4: (0.99, 0.96, 1.00),
        8: (0.98, 0.96, 0.99),
    },
}

#: The paper's mean inter-edge correlation of its real-world profile.
REAL_CORRELATION = 0.736
#: Kinds of dynamics that are city travel-time profiles (the real-world tables apply).
CITY_PROFILES = ("synthetic-city", "travel-times")

#: The paper's maps as a dataset names them: (map, vertices, directed edges).
MAPS = {("grid", 25, 80), ("DIAG_floor1", 60, 126), ("pois", 16, 78)}
#: The paper's team sizes.
TEAM_SIZES = (1, 2, 4, 8, 16)
