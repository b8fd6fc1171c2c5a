"""The examples under examples/ run as documented, and their plug-ins compute what they say."""

from __future__ import annotations

import dataclasses
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import REPO
from patrol_sumo.beliefs import BELIEFS, BeliefContext
from patrol_sumo.dynamics import DYNAMICS, BuildContext
from patrol_sumo.graph import grid_graph
from patrol_sumo.plugins import import_plugin
from patrol_sumo.strategies import STRATEGIES
from strategy_views import build, view, weights_of

EXAMPLES = REPO / "examples"
GRID = REPO / "scenarios" / "synthetic" / "grid"


def cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "patrol_sumo.cli.main", *args],
        capture_output=True,
        text=True,
        check=False,
        cwd=cwd,
    )


def test_step_by_step_agents_that_learn_avoid_the_closed_road(tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, str(EXAMPLES / "step_by_step.py")],
        capture_output=True,
        text=True,
        check=True,
        cwd=tmp_path,
    )
    assert proc.stdout.count("believed 7 s") == 8  # 4 agents x 2 teams printed at 300 s, free-flow prior
    m = re.search(r"simple (\d+), lazy (\d+)$", proc.stdout.strip())
    assert m is not None, proc.stdout
    learning, lazy = int(m.group(1)), int(m.group(2))
    assert lazy >= 5 and learning * 3 <= lazy  # learners use the crawling road far less


def test_step_by_step_is_short_and_imports_from_the_package_root() -> None:
    text = (EXAMPLES / "step_by_step.py").read_text(encoding="utf-8")
    code = [
        line
        for line in text.split('"""', 2)[2].splitlines()
        if line.strip() and not line.strip().startswith("#")
    ]
    code = [line for line in code if not line.strip().startswith('"""')]
    assert len(code) < 30
    imports = [line for line in code if line.startswith(("import ", "from "))]
    assert imports == ["from patrol_sumo import Scenario, Simulation"]


@pytest.mark.parametrize(
    ("example", "option", "name"),
    [
        ("no_backtrack_strategy.py", "--strategy", "no-backtrack"),
        pytest.param("ewma_belief.py", "--belief", "ewma", marks=pytest.mark.slow),
        pytest.param("rush_hour_dynamics.py", "--dynamics", "rush-hour", marks=pytest.mark.slow),
    ],
)
def test_plugin_examples_run_through_the_cli(example: str, option: str, name: str, tmp_path: Path) -> None:
    plugin = str(EXAMPLES / example)
    assert cli("validate", str(GRID), "--plugin", plugin).returncode == 0
    key = {"--strategy": "strategy.name", "--belief": "belief.name", "--dynamics": "dynamics.source"}[option]
    chosen = cli("validate", str(GRID), "--plugin", plugin, "--set", f"{key}={name}")  # with it chosen
    assert chosen.returncode == 0, chosen.stderr
    assert option == "--dynamics" or name in chosen.stdout  # "ok: ... (grid: cr/ewma, ...)"
    proc = cli("run", str(GRID), "--plugin", plugin, option, name, "--duration", "300", "--no-progress",
               "--output", str(tmp_path))  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(next(tmp_path.rglob("summary.json")).read_text())
    key = {"--strategy": "strategy", "--belief": "belief", "--dynamics": "dynamics"}[option]
    assert summary[key] == name and summary["trips"] > 0
    # without the plug-in the name is unknown: one line, exit 2
    bad = cli("run", str(GRID), option, name, "--duration", "300", "--no-progress", "--output", str(tmp_path))
    assert bad.returncode == 2 and name in bad.stderr and "Traceback" not in bad.stderr


def test_the_example_plugins_compute_their_documented_values() -> None:
    for f in ("no_backtrack_strategy.py", "ewma_belief.py", "rush_hour_dynamics.py"):
        import_plugin(str(EXAMPLES / f))
    # no-backtrack: at 1 between 0 (idle 100, just left) and 2 (idle 30): 100 * 0.25 < 30
    w = weights_of(3, {(0, 1): 5.0, (1, 2): 5.0})
    cls = STRATEGIES.get("no-backtrack")
    v = dataclasses.replace(view(w, 1, {0: 100.0, 2: 30.0}), previous=0)
    assert build(cls, w).decide(v).target == 2
    assert build(cls, w, cls.Params(backtrack=1.0)).decide(v).target == 0
    # ewma: prior 7, observed 17, alpha 0.5 -> 12 both ways; a new array, the old one untouched
    prior = weights_of(2, {(0, 1): 7.0})
    belief = BELIEFS.get("ewma")(
        BELIEFS.get("ewma").Params(), BeliefContext(0, prior, True, np.random.default_rng(0))
    )
    before = belief.weights(0.0)
    belief.observe((0, 1), 17.0, 10.0, own=True)
    after = belief.weights(10.0)
    assert after is not before and after[0, 1] == after[1, 0] == 12.0 and before[0, 1] == 7.0
    # rush hour: 20 % of the time at 0.2 -> E[1/s] = 0.2 * 5 + 0.8 * 1 = 1.8
    profile = DYNAMICS.get("rush-hour")(factor=0.2).build(BuildContext(grid_graph(3, 3), 2500.0, 0)).profile
    assert profile is not None
    assert profile.inverse_mean(2000.0) == pytest.approx(1.8)
    assert profile.at(450.0)[0] == 0.2 and profile.at(650.0)[0] == 1.0


def test_a_plugin_that_does_not_import_is_one_line() -> None:
    proc = cli("validate", str(GRID), "--plugin", "no_such_module_here")
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1
    assert "--plugin: no_such_module_here: cannot import: ModuleNotFoundError" in proc.stderr


def test_the_manuals_python_example_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    text = (REPO / "docs" / "getting-started.md").read_text(encoding="utf-8")
    section = text.split("## From Python", 1)[1]
    code = section.split("```python", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(tmp_path)
    namespace: dict[str, object] = {}
    exec(compile(code, "getting-started.md", "exec"), namespace)  # noqa: S102 - our own documentation
    result = namespace["result"]
    assert result.summary["strategy"] == "sebs" and result.summary["trips"] > 100  # type: ignore[attr-defined]


def _readme_block(after: str, page: str = "plugins.md") -> str:
    """The first ```python block of a manual page after the line containing ``after``."""
    text = (REPO / "docs" / page).read_text(encoding="utf-8")
    start = text.index("```python\n", text.index(after)) + len("```python\n")
    return text[start : text.index("```", start)]


def test_the_readmes_messaging_strategy_runs_as_written(tmp_path: Path) -> None:
    """Written from the README alone: it receives through the path the built-in strategies use."""
    from patrol_sumo import Scenario, run_scenario
    from patrol_sumo.comms import Inbox, Message
    from patrol_sumo.strategies import AgentContext, Arrive, DecisionView, IdlenessEstimate
    from strategy_views import neighbours_of

    plugin = tmp_path / "polite.py"  # the README's block, saved as a user would save it
    plugin.write_text(_readme_block("A strategy that shares its visits"), encoding="utf-8")
    import_plugin(str(plugin))
    polite = STRATEGIES.get("polite")
    claim = sys.modules[polite.__module__].Claim

    # its receive, as the agent calls it: a teammate's visit and claim, then the choice avoids the claim
    w = weights_of(4, {(0, 1): 5.0, (0, 2): 5.0, (0, 3): 5.0})
    ctx = AgentContext(0, 3, neighbours_of(w), np.zeros((4, 2)), np.random.default_rng(0))
    s, est = polite(polite.Params(), ctx), IdlenessEstimate(4)
    s.receive(Inbox.holding([Message(1, 40.0, Arrive(2, 0)), Message(2, 40.0, claim(3))]), est)
    assert est.last_visit.tolist() == [0.0, 0.0, 40.0, 0.0]  # vertex 2 visited at 40 s
    decision = s.decide(DecisionView(50.0, 0, 0, (1, 2, 3), est, w))
    assert decision.target == 1  # 3 is claimed, 2 was just visited
    assert decision.messages == [Arrive(0, 1), claim(1)]

    # and in a run on SUMO, its messages delivered to every teammate
    sc = Scenario.from_dict({"graph": {"source": "grid"}, "team": {"size": 4}, "strategy": {"name": "polite"},
                             "scenario": {"duration": 600.0}})  # fmt: skip
    summary = run_scenario(sc).summary
    sent, trips = summary["messages_sent"], summary["trips"]
    assert trips > 40 and sent % 2 == 0 and sent >= 2 * trips  # two payloads on every decision
    # each read by the three others, but for the last decisions' (at most two of each agent's)
    assert 3 * sent - 3 * 2 * 2 * 4 <= summary["messages_delivered"] <= 3 * sent
    assert summary["unvisited_vertices"] == 0


@pytest.mark.slow
def test_the_training_example_learns_a_policy_that_beats_random() -> None:
    proc = subprocess.run(
        [sys.executable, str(EXAMPLES / "train_patrol_policy.py"), "--iterations", "8", "--episodes", "2",
         "--duration", "300"],
        capture_output=True, text=True, timeout=600, check=False,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    m = re.search(r"trained: mean idleness ([\d.]+) s; random: ([\d.]+) s", proc.stdout)
    assert m is not None, proc.stdout
    trained, random = float(m.group(1)), float(m.group(2))
    assert trained < 0.8 * random  # the learned weights look at idleness and at teammates' intentions


@pytest.mark.slow
def test_the_manuals_pettingzoo_loop_gives_the_number_it_states(monkeypatch: pytest.MonkeyPatch) -> None:
    code = _readme_block("## Learning: a PettingZoo environment", page="learning.md")
    monkeypatch.chdir(REPO)
    namespace: dict[str, object] = {}
    exec(compile(code, "learning.md", "exec"), namespace)  # noqa: S102 - our own documentation
    env = namespace["env"]
    assert round(env.sim.result().summary["mean_idleness"], 2) == 52.77  # type: ignore[attr-defined]
