"""Imports point one way: strategies never see SUMO or beliefs, beliefs never see strategies."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from conftest import REPO

PACKAGE = REPO / "patrol_sumo"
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


# the design card, plus examples/ (issue 11: complete examples a test runs)
TOP_LEVEL = {"pyproject.toml", "patrol_sumo", "scenarios", "tools", "tests", "results", "examples"}
TOP_LEVEL_DOCS = {"README.md", "DEVELOPERS.md", "DATA.md"}
BUILD_LEFTOVERS = ("build", "__pycache__")  # git ignores them; a local build may leave them


def test_top_level_is_the_design_cards() -> None:
    entries = {p.name for p in REPO.iterdir() if not p.name.startswith(".")}
    entries -= {e for e in entries if e.endswith(".egg-info") or e in BUILD_LEFTOVERS}
    assert entries == TOP_LEVEL | TOP_LEVEL_DOCS
    assert {p.name for p in (REPO / "scenarios").iterdir()} == {"synthetic", "bristol"}


def test_nothing_outside_tools_reads_the_shared_folder() -> None:
    # shipped data lives in the repository (DATA.md); only tools/ converts it from the shared folder
    places = [*PACKAGE.rglob("*.py"), *(REPO / "tests").rglob("*.py"), *(REPO / "scenarios").rglob("*.toml")]
    needles = ("../" + "shared", "PATROL_SUMO_" + "SHARED")  # split so this file does not match itself
    for f in places:
        text = f.read_text(encoding="utf-8")
        assert not any(n in text for n in needles), f.relative_to(REPO)
