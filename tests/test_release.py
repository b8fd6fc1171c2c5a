"""The release checks itself: the wheel built from this tree, installed into a fresh venv elsewhere,
lists its examples, copies one and runs it from an empty folder (and the grid with no folder)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPO


@pytest.mark.slow
def test_the_built_wheel_runs_its_examples_from_an_empty_folder(tmp_path: Path) -> None:
    dist = tmp_path / "dist"
    subprocess.run(
        [sys.executable, "-m", "build", "--wheel", "--outdir", str(dist), str(REPO)],
        check=True,
        capture_output=True,
    )
    (wheel,) = dist.glob("patrol_sumo-*.whl")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    (site,) = (venv / "lib").glob("python*/site-packages")
    # SUMO, numpy, torch … from this environment: the test is of the wheel, not of PyPI (a .pth adds
    # those folders without running their .pth files, so this checkout's editable install stays out)
    deps = [p for p in sys.path if p.endswith("site-packages")]
    (site / "deps.pth").write_text("\n".join(deps) + "\n", encoding="utf-8")
    pip = [str(venv / "bin" / "python"), "-m", "pip", "install", "-q", "--no-deps", str(wheel)]
    subprocess.run(pip, check=True, capture_output=True)
    cli = str(venv / "bin" / "patrol-sumo")
    empty = tmp_path / "empty"
    empty.mkdir()

    def run(*args: str) -> str:
        done = subprocess.run([cli, *args], cwd=empty, capture_output=True, text=True, check=True)
        return done.stdout

    where = subprocess.run(
        [str(venv / "bin" / "python"), "-c", "import patrol_sumo; print(patrol_sumo.__file__)"],
        cwd=empty, capture_output=True, text=True, check=True,
    ).stdout  # fmt: skip
    assert where.startswith(str(venv)), where  # the wheel's copy, not this checkout
    assert run("--version").strip() == "patrol-sumo 0.1.0"
    listed = run("examples")
    assert "synthetic/grid" in listed and "bristol/roads-peak" in listed
    assert "patrol-sumo run mine" in run("example", "grid", "mine")
    assert "results:" in run("run", "mine", "--duration", "60", "--no-progress")
    assert "running the shipped example synthetic/grid" in run("run", "--duration", "60", "--no-progress")
    assert len(list((empty / "results" / "grid").glob("*/summary.json"))) == 1  # the same run twice: one id
