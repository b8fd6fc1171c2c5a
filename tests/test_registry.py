from __future__ import annotations

import sys
from pathlib import Path

import pytest

from patrol_sumo.registry import Registry
from patrol_sumo.strategies import STRATEGIES, Strategy

PLUGIN = """
from patrol_sumo.strategies import Decision, Strategy

class FirstNeighbour(Strategy):
    summary = "always the lowest-numbered neighbour"

    def decide(self, view):
        return Decision(view.neighbours[0])
"""


def test_entry_point_plugins_are_found_by_name(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "my_plugin.py").write_text(PLUGIN)
    dist = tmp_path / "my_plugin-0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: my-plugin\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text(
        "[test.patrol.strategies]\nfirst = my_plugin:FirstNeighbour\n"
        "broken = my_plugin:DoesNotExist\ncr = my_plugin:FirstNeighbour\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    reg: Registry[Strategy] = Registry("strategy", "test.patrol.strategies", "patrol_sumo.strategies.builtin")
    reg.register("cr")(STRATEGIES.get("cr"))
    cls = reg.get("first")
    assert cls.summary == "always the lowest-numbered neighbour"
    assert "broken" not in reg  # a broken plug-in is skipped with a warning, not fatal
    assert reg.get("cr") is STRATEGIES.get("cr")  # a plug-in cannot shadow a built-in
    with pytest.raises(KeyError, match="unknown strategy 'nope'; known: cr, first"):
        reg.get("nope")
    sys.modules.pop("my_plugin", None)


def test_builtin_catalogue_lists_parameters(capsys: pytest.CaptureFixture[str]) -> None:
    from patrol_sumo.cli.main import main

    assert main(["strategies"]) == 0
    out = capsys.readouterr().out
    assert "cr " in out and "random " in out
    assert "start_offset (a number >= 0, default 0.1)" in out  # the domain is shown
    assert main(["beliefs"]) == 0
    assert "lazy" in capsys.readouterr().out


def test_the_catalogues_list_a_plugin(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from patrol_sumo.cli.main import main

    plugin = tmp_path / "catalogued.py"
    plugin.write_text(
        "from patrol_sumo.strategies import STRATEGIES, Decision, Strategy\n\n\n"
        '@STRATEGIES.register("catalogued-one")\nclass Catalogued(Strategy):\n'
        '    summary = "listed with --plugin"\n\n    def decide(self, view):\n'
        "        return Decision(view.neighbours[0])\n"
    )
    assert main(["strategies", "--plugin", str(plugin)]) == 0
    listed = capsys.readouterr().out
    assert "catalogued-one" in listed and "listed with --plugin" in listed
