"""Imports point one way: strategies never see SUMO or beliefs, beliefs never see strategies."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from conftest import REPO

PACKAGE = REPO / "src" / "patrol_sumo"
SUMO = ("libsumo", "traci", "sumolib", "sumo")

WORLD_AND_UP = ("patrol_sumo.world", "patrol_sumo.strategies", "patrol_sumo.beliefs", "patrol_sumo.run")
FORBIDDEN = {
    # dynamics may read networks with sumolib, but never drives SUMO
    "dynamics": ("libsumo", "traci", *WORLD_AND_UP),
    "travel": (*SUMO, *WORLD_AND_UP),
    "strategies": (
        *SUMO,
        "patrol_sumo.world",
        "patrol_sumo.beliefs",
        "patrol_sumo.agents",
        "patrol_sumo.run",
    ),
    "beliefs": (
        *SUMO,
        "patrol_sumo.world",
        "patrol_sumo.strategies",
        "patrol_sumo.agents",
        "patrol_sumo.run",
    ),
    "graph": ("patrol_sumo.strategies", "patrol_sumo.beliefs", "patrol_sumo.agents", "patrol_sumo.run"),
    "world": ("patrol_sumo.strategies", "patrol_sumo.beliefs", "patrol_sumo.agents", "patrol_sumo.run"),
    "monitor": (
        *SUMO,
        "patrol_sumo.world",
        "patrol_sumo.strategies",
        "patrol_sumo.beliefs",
        "patrol_sumo.run",
    ),
}


def imports_of(path: Path) -> set[str]:
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
    return out


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_imports_point_one_way(package: str) -> None:
    files = sorted((PACKAGE / package).rglob("*.py"))
    assert files
    for f in files:
        for name in imports_of(f):
            bad = [x for x in FORBIDDEN[package] if name == x or name.startswith(x + ".")]
            assert not bad, f"{f.relative_to(REPO)} imports {name}"
