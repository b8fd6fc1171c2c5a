"""The shipped data files are exactly what tools/data/build_data.py makes from ../shared.

These are the tools' own tests (not under the README's test command): they read ../shared, the
conversion's input, and skip only where it is absent.
"""

from __future__ import annotations

import gzip
import importlib.util
import os
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SHARED = Path(os.environ.get("PATROL_SUMO_SHARED", REPO.parent / "shared"))
spec = importlib.util.spec_from_file_location("build_data", REPO / "tools" / "data" / "build_data.py")
assert spec is not None and spec.loader is not None
build_data = importlib.util.module_from_spec(spec)
sys.modules["build_data"] = build_data  # dataclasses look their module up
spec.loader.exec_module(build_data)

needs_shared = pytest.mark.skipif(
    not (SHARED / "maps" / "DIAG_floor1.graph").exists(), reason=f"the shared data is not at {SHARED}"
)


@needs_shared
@pytest.mark.parametrize("product", [p.name for p in build_data.PRODUCTS])
def test_shipped_files_equal_a_fresh_conversion(product: str) -> None:
    first = build_data.build([product], SHARED)
    again = build_data.build([product], SHARED)
    assert first and first == again  # deterministic: the same input gives the same bytes
    for rel, data in first.items():
        assert (REPO / rel).read_bytes() == data, f"{rel} differs from a fresh conversion: rerun the tool"


@needs_shared
def test_the_road_network_carries_its_attribution_and_no_date() -> None:
    text = gzip.decompress((REPO / "scenarios/bristol/roads/roads.net.xml.gz").read_bytes()).decode()
    assert "OpenStreetMap contributors, ODbL 1.0" in text[:300] and "generated on" not in text


def test_data_md_lists_every_output_with_a_licence() -> None:
    data_md = (REPO / "DATA.md").read_text(encoding="utf-8")
    outputs = {rel for p in build_data.PRODUCTS for rel in build_data.OUTPUTS[p.name]}
    for rel in outputs:
        assert f"`{rel}`" in data_md, f"DATA.md does not list {rel}"
        assert (REPO / rel).exists()
    for licence in ("ODbL 1.0", "BSD", "Open Government Licence v3.0"):
        assert licence in data_md


def test_check_mode_reports_a_missing_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert build_data.main(["--check", "--shared", str(tmp_path), "maps"]) == 2
    assert "maps/DIAG_floor1.graph: input of 'maps' not found" in capsys.readouterr().err
