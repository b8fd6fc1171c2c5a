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


def test_a_class_defined_again_takes_its_name_over_and_another_class_is_refused() -> None:
    reg: Registry[Strategy] = Registry("strategy", "test.patrol.none", "patrol_sumo.strategies.builtin")
    cell = "from patrol_sumo.strategies import Decision, Strategy\n" + "\n".join(
        [
            "@reg.register('mine')",
            "class Mine(Strategy):",
            "    def decide(self, view):",
            "        return Decision(view.neighbours[{k}])",
        ]
    )
    first: dict[str, object] = {"reg": reg, "__name__": "notebook"}
    exec(cell.format(k=0), first)  # a notebook cell, run twice: the second definition wins
    again: dict[str, object] = {"reg": reg, "__name__": "notebook"}
    exec(cell.format(k=-1), again)
    assert reg.get("mine") is again["Mine"] and reg.get("mine") is not first["Mine"]
    other: dict[str, object] = {"reg": reg, "__name__": "elsewhere"}
    with pytest.raises(ValueError) as caught:
        exec(cell.format(k=0), other)
    assert str(caught.value) == (
        "strategy 'mine' is registered already, by notebook.Mine: elsewhere.Mine needs another name"
    )
    assert reg.get("mine") is again["Mine"]


def test_a_plugin_file_taking_a_builtin_name_is_one_line(
    tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    from patrol_sumo.cli.main import main

    plugin = tmp_path / "takes_sebs.py"
    plugin.write_text(
        "from patrol_sumo.strategies import STRATEGIES, Decision, Strategy\n\n\n"
        '@STRATEGIES.register("sebs")\nclass Mine(Strategy):\n'
        "    def decide(self, view):\n        return Decision(view.neighbours[0])\n"
    )
    assert main(["strategies", "--plugin", str(plugin)]) == 2
    err = capfd.readouterr().err.strip()
    assert err == (
        f"error: --plugin: {plugin}: cannot import: ValueError: strategy 'sebs' is registered already, by "
        "patrol_sumo.strategies.sebs.SebsStrategy: takes_sebs.Mine needs another name"
    )
    sys.modules.pop("takes_sebs", None)
