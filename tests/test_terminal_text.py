"""What the terminal shows is plain text: help and catalogues without reST markup, paths said."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from patrol_sumo.cli.main import main, plain

MARKUP = re.compile(r"``|:(class|func|meth|attr|mod|data|obj|exc):`")


def test_plain_turns_roles_and_literals_into_words() -> None:
    assert plain("a :class:`~patrol_sumo.run.RunResult` and ``VISITED``") == "a RunResult and VISITED"
    assert plain(":func:`patrol_sumo.plan`") == "patrol_sumo.plan"


@pytest.mark.parametrize(
    "command", [["strategies"], ["beliefs"], ["dynamics"], ["--help"], ["plan", "--help"]]
)
def test_help_and_catalogues_have_no_markup(command: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    try:
        status = main(command)
    except SystemExit as exc:  # --help exits through argparse
        status = int(exc.code or 0)
    out = capsys.readouterr().out
    assert status == 0 and out.strip() and not MARKUP.search(out), MARKUP.search(out)


def test_a_run_says_where_its_plot_went_and_what_its_wall_time_measures(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["run", "--duration", "30", "--no-progress", "--plot"]) == 0
    out = capsys.readouterr().out
    (line,) = [ln for ln in out.splitlines() if ln.startswith("plot: ")]
    assert Path(line.removeprefix("plot: ")).is_file() and line.endswith("idleness.png")
    assert "building the network, starting SUMO and simulating" in out and "for the whole command" in out
