"""How many workers a sweep starts, and where: the CPUs this process may use, or a Ray cluster's."""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import textwrap
from collections.abc import Iterator
from pathlib import Path

import pandas as pd
import pytest

from conftest import REPO
from patrol_sumo.sweep import LocalExecutor, load_sweep, run_sweep
from patrol_sumo.sweep.executors import available_cpus

GRID = REPO / "scenarios" / "synthetic" / "grid"
METRICS = ["run_id", "status", "mean_idleness", "max_idleness", "visits", "trips"]

# A strategy that kills the process it runs in the first time any process uses it (a Ray actor
# lost mid-sweep), and otherwise is SEBS.
DIE_ONCE = """
import os
from patrol_sumo.strategies import STRATEGIES
from patrol_sumo.strategies.sebs import SebsStrategy

@STRATEGIES.register("sebs-die-once")
class DieOnce(SebsStrategy):
    summary = "SEBS, but kills its process the first time it is used anywhere"
    def __init__(self, params, context):
        super().__init__(params, context)
        try:
            os.close(os.open(os.environ["DIE_ONCE_MARKER"], os.O_CREAT | os.O_EXCL))
        except FileExistsError:
            return
        os._exit(9)
"""


def _sweep(folder: Path, strategies: list[str], plugins: list[str] | None = None) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copytree(GRID, folder / "grid", dirs_exist_ok=True)
    plugin_line = f"plugins = {json.dumps(plugins)}" if plugins else ""
    (folder / "sweep.toml").write_text(
        textwrap.dedent(
            f"""
            [sweep]
            name = "workers"
            scenarios = ["grid"]
            {plugin_line}
            [factors]
            "strategy.name" = {json.dumps(strategies)}
            "scenario.seed" = [1, 2, 3]
            [fixed]
            "scenario.duration" = 200.0
            """
        ),
        encoding="utf-8",
    )
    return folder


def _cli(*args: str, env: dict[str, str] | None = None, cpus: set[int] | None = None) -> list[str]:
    def pin() -> None:
        if cpus is not None:
            os.sched_setaffinity(0, cpus)

    out = subprocess.run(
        [sys.executable, "-m", "patrol_sumo.cli.main", *args],
        capture_output=True,
        text=True,
        env=env,
        preexec_fn=pin,
        timeout=600,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    return out.stdout.splitlines()


def _rows(results: Path) -> pd.DataFrame:
    df = pd.read_csv(results / "runs.csv")
    return df.sort_values("run_id")[METRICS].reset_index(drop=True)


@pytest.mark.slow
@pytest.mark.skipif(not hasattr(os, "sched_setaffinity"), reason="needs CPU affinity (Linux)")
def test_local_workers_default_to_the_cpus_this_process_may_use(tmp_path: Path) -> None:
    assert LocalExecutor().jobs == len(os.sched_getaffinity(0)) == available_cpus()
    assert LocalExecutor(3).jobs == 3
    folder = _sweep(tmp_path / "s", ["sebs"])
    one_cpu = _cli("sweep", str(folder), "--output", str(tmp_path / "one"), "--no-progress", cpus={0})
    assert one_cpu[0] == "sweep workers: 3 runs, 0 finished before, 3 to do on 1 local worker"
    every = _cli("sweep", str(folder), "--output", str(tmp_path / "all"), "--no-progress")
    n = min(available_cpus(), 3)
    assert every[0] == f"sweep workers: 3 runs, 0 finished before, 3 to do on {n} local worker{'s' * (n > 1)}"
    assert json.loads((tmp_path / "all" / "workers" / "manifest.json").read_text())["jobs"] == n
    pd.testing.assert_frame_equal(_rows(tmp_path / "one" / "workers"), _rows(tmp_path / "all" / "workers"))


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture
def ray_cluster(tmp_path: Path) -> Iterator[tuple[str, dict[str, str]]]:
    """A real two-node Ray cluster on this machine (``ray start``): 2 CPUs on the head, 1 on the other."""
    pytest.importorskip("ray", reason="the ray extra is not installed")
    ray = str(Path(sys.executable).with_name("ray"))
    plugins = tmp_path / "plugins"
    plugins.mkdir()
    (plugins / "die_once_plugin.py").write_text(DIE_ONCE)
    env = os.environ | {
        "PYTHONPATH": os.pathsep.join([str(plugins), os.environ.get("PYTHONPATH", "")]),
        "DIE_ONCE_MARKER": str(tmp_path / "died"),
        "RAY_USAGE_STATS_ENABLED": "0",
    }
    address = f"127.0.0.1:{_free_port()}"
    common = ["--disable-usage-stats"]
    try:
        subprocess.run(
            [ray, "start", "--head", "--port", address.split(":")[1], "--num-cpus", "2",
             "--include-dashboard=false", *common],
            env=env, check=True, capture_output=True, timeout=180,
        )  # fmt: skip
        subprocess.run(
            [ray, "start", "--address", address, "--num-cpus", "1", *common],
            env=env, check=True, capture_output=True, timeout=180,
        )  # fmt: skip
        yield address, env
    finally:
        subprocess.run([ray, "stop", "--force"], env=env, capture_output=True, timeout=180)


@pytest.mark.slow
def test_a_ray_cluster_gives_its_cpus_and_a_killed_actor_loses_nothing(
    tmp_path: Path, ray_cluster: tuple[str, dict[str, str]], monkeypatch: pytest.MonkeyPatch
) -> None:
    address, env = ray_cluster
    folder = _sweep(tmp_path / "s", ["sebs-die-once", "cr"], plugins=["die_once_plugin"])
    ray_args = ["--executor", "ray", "--address", address, "--no-progress"]
    lines = _cli("sweep", str(folder), "--output", str(tmp_path / "ray"), *ray_args, env=env)
    # the cluster's 3 CPUs on its 2 nodes, by default
    assert lines[0] == "sweep workers: 6 runs, 0 finished before, 6 to do on 3 Ray actors on 2 nodes"
    assert Path(env["DIE_ONCE_MARKER"]).exists()  # an actor did die under a run
    ray_rows = _rows(tmp_path / "ray" / "workers")
    assert len(ray_rows) == 6 and ray_rows["run_id"].is_unique and (ray_rows["status"] == "ok").all()
    assert not (tmp_path / "ray" / "workers" / "failures").exists() or not any(
        (tmp_path / "ray" / "workers" / "failures").iterdir()
    )
    # --jobs caps the count
    capped = _cli(
        "sweep", str(folder), "--output", str(tmp_path / "capped"), *ray_args, "--jobs", "1", env=env
    )
    assert capped[0].endswith("6 to do on 1 Ray actor on 2 nodes")
    # the same rows as a clean local sweep (the marker is there: nobody dies)
    for key in ("DIE_ONCE_MARKER", "PYTHONPATH"):
        monkeypatch.setenv(key, env[key])
    monkeypatch.syspath_prepend(env["PYTHONPATH"].split(os.pathsep)[0])
    local = load_sweep(folder)
    run_sweep(local, LocalExecutor(2, None, local.plugins), output=tmp_path / "local")
    pd.testing.assert_frame_equal(ray_rows, _rows(tmp_path / "local" / "workers"))
    pd.testing.assert_frame_equal(ray_rows, _rows(tmp_path / "capped" / "workers"))
