"""Imports point one way: strategies never see SUMO or beliefs, beliefs never see strategies."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from conftest import REPO

PACKAGE = REPO / "patrol_sumo"
SUMO = ("libsumo", "traci", "sumolib", "sumo")
DRIVES_SUMO = ("libsumo", "traci")


def pkgs(*names: str) -> tuple[str, ...]:
    return tuple(f"patrol_sumo.{n}" for n in names)


# What each package may never import, following the data flow (scenario -> world -> agents ->
# monitor -> run -> sweep/report -> cli); every package of patrol_sumo must be listed.
ABOVE_RUN = pkgs("run", "sweep", "report", "planning", "cli")
FORBIDDEN = {
    "comms": (*SUMO, *pkgs("world", "strategies", "beliefs", "agents", "scenario", "dynamics"), *ABOVE_RUN),
    "strategies": (*SUMO, *pkgs("world", "beliefs", "agents", "scenario", "dynamics", "graph"), *ABOVE_RUN),
    "beliefs": (*SUMO, *pkgs("world", "strategies", "agents", "scenario", "dynamics", "graph"), *ABOVE_RUN),
    "agents": (*SUMO, *pkgs("world", "scenario", "dynamics"), *ABOVE_RUN),
    "monitor": (*SUMO, *pkgs("world", "strategies", "beliefs", "agents", "scenario", "dynamics"), *ABOVE_RUN),
    # dynamics may read networks with sumolib, but never drives SUMO
    "dynamics": (*DRIVES_SUMO, *pkgs("world", "strategies", "beliefs", "agents", "scenario"), *ABOVE_RUN),
    "travel": (*SUMO, *pkgs("world", "strategies", "beliefs", "agents", "scenario", "dynamics"), *ABOVE_RUN),
    "graph": (
        *DRIVES_SUMO,
        *pkgs("world", "strategies", "beliefs", "agents", "scenario", "dynamics"),
        *ABOVE_RUN,
    ),
    "world": (*pkgs("strategies", "beliefs", "agents", "scenario", "dynamics", "monitor"), *ABOVE_RUN),
    # scenario reads the vehicle presets (world.vehicles) but never a simulator
    "scenario": (
        *DRIVES_SUMO,
        *pkgs("world.sumo_world", "world.connection", "world.layout", "strategies", "beliefs", "agents"),
        *ABOVE_RUN,
    ),
    "run": pkgs("sweep", "planning", "cli"),
    "env": pkgs("sweep", "report", "planning", "cli"),
    "sweep": pkgs("cli", "report", "planning", "train"),
    # training runs candidates through the sweep's executors; the CLI draws its curve
    "train": (*DRIVES_SUMO, *pkgs("report", "planning", "cli", "env")),
    "report": (*DRIVES_SUMO, *pkgs("world", "strategies", "beliefs", "agents", "sweep", "planning", "cli")),
    # a plan is sweeps on top of runs: it reads their results, never a simulator or an agent
    "planning": (*DRIVES_SUMO, *pkgs("world", "strategies", "beliefs", "agents", "train", "env", "cli")),
    # a diagnosis runs a pilot and reads runs' records; the report sets it beside measured gains
    "diagnosis": (
        *DRIVES_SUMO,
        *pkgs(
            "world", "strategies", "beliefs", "agents", "sweep", "planning", "train", "env", "report", "cli"
        ),
    ),
    "cli": (),
}
MODULES = {
    "__init__",
    "atomic",
    "catalog",
    "clock",
    "errors",
    "kinematics",
    "params",
    "plugins",
    "registry",
    "shipped",
    "sumo_env",
}


def imports_of(path: Path) -> set[str]:
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
    return out


def test_every_package_has_its_rules() -> None:
    found = {p.name for p in PACKAGE.iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    assert found == set(FORBIDDEN)
    assert {p.stem for p in PACKAGE.glob("*.py")} == MODULES


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_imports_point_one_way(package: str) -> None:
    files = sorted((PACKAGE / package).rglob("*.py"))
    assert files
    for f in files:
        for name in imports_of(f):
            bad = [x for x in FORBIDDEN[package] if name == x or name.startswith(x + ".")]
            assert not bad, f"{f.relative_to(REPO)} imports {name}"


# the design card, plus examples/ (issue 11: complete examples a test runs) and docs/images/ (the
# README's pictures, made by tools/figures/readme_images.py)
TOP_LEVEL = {"pyproject.toml", "patrol_sumo", "scenarios", "tools", "tests", "results", "examples", "docs",
             "mkdocs.yml"}  # fmt: skip
TOP_LEVEL_DOCS = {"README.md", "DEVELOPERS.md", "DATA.md", "CHANGELOG.md", "LICENSE"}
BUILD_LEFTOVERS = ("build", "__pycache__", "site", "dist")  # git ignores them; a local build may leave them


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


def test_every_image_a_readme_shows_is_in_the_repository() -> None:
    import re

    readmes = [REPO / "README.md", REPO / "DEVELOPERS.md", *REPO.glob("results/*/README.md"),
               *REPO.glob("docs/*.md"), *REPO.glob("scenarios/**/README.md"),
               REPO / "tools" / "bench" / "README.md"]  # fmt: skip
    shown = 0
    for readme in readmes:
        for target in re.findall(r"!\[[^\]]*\]\(([^)\s]+)\)", readme.read_text(encoding="utf-8")):
            if target.startswith(("http://", "https://")):
                continue
            assert (readme.parent / target).is_file(), (
                f"{readme.relative_to(REPO)} shows {target}: not in the repository"
            )
            shown += 1
    assert shown >= 4  # the README's own four pictures at least
