"""patrol-sumo train: CMA-ES over MNS's and SUNS's weights on the graph world, resumable."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import networkx as nx
import numpy as np
import pytest

from conftest import write_scenario
from patrol_sumo.cli.main import main
from patrol_sumo.graph.generators import random_planar_graph
from patrol_sumo.strategies.network_weights import MnsWeights, mns_weights, suns_weights

PUBLISHED = Path(__file__).resolve().parent.parent / "patrol_sumo" / "data" / "network_weights.json"


def _map_scenario(folder: Path, map_seed: int, dynamics: str = "blockages") -> Path:
    return write_scenario(
        folder,
        f"""
        [scenario]
        name = "random-{map_seed}"
        duration = 400.0
        seed = 1
        [graph]
        source = "random"
        vertices = 16
        seed = {map_seed}
        [vehicle]
        type = "robot"
        [team]
        size = 3
        [strategy]
        name = "sebs"
        [belief]
        name = "decay"
        [dynamics]
        source = "{dynamics}"
        seed = 1
        [comms]
        latency = 1.0
        """,
    )


@pytest.fixture(scope="module")
def training_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("training")
    _map_scenario(root / "a", 3)
    _map_scenario(root / "b", 4, "fast-walk")
    return root


def _train(folder: Path, out: Path, *extra: str) -> int:
    return main(["train", str(folder), "--out", str(out), "--no-progress", *extra])


def test_weight_vectors_round_trip_the_published_tables() -> None:
    published = json.loads(PUBLISHED.read_text())
    for read, name in ((mns_weights, "mns"), (suns_weights, "suns")):
        w = read(None)
        again = w.with_vector(w.vector())
        assert again.table() == published[name]
        x = w.vector() + 1.0
        assert np.array_equal(w.with_vector(x).vector(), x)
    assert len(mns_weights().vector()) == 9  # 3 units x (w_idleness, w_distance, slope)


def test_random_maps_are_connected_and_the_seed_alone_decides_them() -> None:
    a, b = random_planar_graph(30, 40, 30, seed=7), random_planar_graph(30, 40, 30, seed=7)
    c = random_planar_graph(30, 40, 30, seed=8)
    assert a.n == 30
    assert a.edges == b.edges and a.edges != c.edges
    assert nx.is_strongly_connected(a.graph)
    degrees = [len(a.neighbours(v)) for v in a.vertices]
    assert 2 <= np.mean(degrees) <= 6  # a planar map, not a clique


def test_corridor_maps_are_a_shortest_spanning_tree_plus_the_loops_asked_for() -> None:
    full = random_planar_graph(60, 80, 50, seed=15, min_separation=3.0)
    undirected = nx.Graph()
    undirected.add_weighted_edges_from((u, v, full.length(u, v)) for u, v in full.undirected_edges())
    shortest_tree = sum(d["weight"] for *_, d in nx.minimum_spanning_tree(undirected).edges(data=True))
    for loops, extra in ((0.0, 0), (0.05, 3), (0.1, 6)):
        g = random_planar_graph(60, 80, 50, seed=15, min_separation=3.0, loops=loops)
        edges = g.undirected_edges()
        assert len(edges) == 59 + extra  # a tree on 60 vertices has 59 edges
        assert set(edges) <= set(full.undirected_edges()) and g.is_strongly_connected()
        assert np.array_equal(g.positions, full.positions)
        if loops == 0.0:  # the tree alone: the shortest spanning one
            assert sum(g.length(u, v) for u, v in edges) == pytest.approx(shortest_tree)


@pytest.mark.slow
def test_training_is_deterministic_improves_on_its_set_and_the_weights_run(
    training_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = ("--budget", "12", "--population", "4", "--jobs", "2", "--seed", "5")
    assert _train(training_dir, tmp_path / "one.json", *args) == 0
    out = capsys.readouterr().out
    assert "2 training runs per candidate, 4 candidates per generation" in out
    assert _train(training_dir, tmp_path / "two.json", *args) == 0
    one, two = (json.loads((tmp_path / f).read_text()) for f in ("one.json", "two.json"))
    assert one["mns"] == two["mns"]
    about = one["_about"]
    assert about["evaluations"] == 12 and about["generations"] == 3
    assert about["training_set"]["runs"] == 2 and about["training_set"]["world"] == "graph"
    assert about["fitness"] < 1.0  # better than the published weights on its own runs
    curve = (tmp_path / "one.training" / "curve.csv").read_text().splitlines()
    assert len(curve) == 4 and curve[0].startswith("generation,evaluations,best")
    best = [float(line.split(",")[2]) for line in curve[1:]]
    assert best == sorted(best, reverse=True)  # the best so far never gets worse
    assert (tmp_path / "one.training" / "curve.png").stat().st_size > 5000
    trained = mns_weights(tmp_path / "one.json")
    assert not np.array_equal(trained.vector(), mns_weights().vector())
    assert not (tmp_path / "one.training" / "candidates").exists()
    # the trained weights in an ordinary run, by their file
    code = main(
        [
            "run",
            str(training_dir / "a"),
            "--backend",
            "graph",
            "--strategy",
            "mns",
            "--set",
            f"strategy.params.weights={json.dumps(str(tmp_path / 'one.json'))}",
            "--output",
            str(tmp_path / "runs"),
        ]
    )
    assert code == 0
    summary = json.loads(next((tmp_path / "runs").rglob("summary.json")).read_text())
    assert summary["strategy"] == "mns" and summary["unvisited_vertices"] == 0


@pytest.mark.slow
def test_a_killed_training_resumes_to_the_same_weights(training_dir: Path, tmp_path: Path) -> None:
    args = ["--budget", "24", "--population", "4", "--seed", "2", "--no-progress"]
    assert _train(training_dir, tmp_path / "whole.json", *args[:-1]) == 0
    command = [sys.executable, "-m", "patrol_sumo.cli.main", "train", str(training_dir)]
    killed = subprocess.Popen([*command, "--out", str(tmp_path / "cut.json"), *args])
    curve = tmp_path / "cut.training" / "curve.csv"
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and killed.poll() is None:
        if curve.exists() and len(curve.read_text().splitlines()) >= 3:  # two generations done
            break
        time.sleep(0.05)
    killed.send_signal(signal.SIGKILL)
    killed.wait()
    assert killed.returncode == -signal.SIGKILL, "the training finished before it could be killed"
    assert not (tmp_path / "cut.json").exists()
    # without --resume it is refused, not overwritten
    assert _train(training_dir, tmp_path / "cut.json", *args) == 2
    # another seed's checkpoint is not resumed
    other = [*args[:4], "--seed", "3", "--no-progress", "--resume"]
    assert _train(training_dir, tmp_path / "cut.json", *other) == 2
    assert _train(training_dir, tmp_path / "cut.json", *args, "--resume") == 0
    whole, cut = (json.loads((tmp_path / f).read_text()) for f in ("whole.json", "cut.json"))
    assert cut["mns"] == whole["mns"]
    assert cut["_about"]["evaluations"] == whole["_about"]["evaluations"] == 24


@pytest.mark.slow
def test_suns_trains_too(training_dir: Path, tmp_path: Path) -> None:
    args = ("--strategy", "suns", "--budget", "4", "--population", "4", "--sigma", "0.1")
    assert _train(training_dir / "a", tmp_path / "suns.json", *args) == 0
    doc = json.loads((tmp_path / "suns.json").read_text())
    assert set(doc) == {"_about", "suns"}
    assert len(suns_weights(tmp_path / "suns.json").vector()) == len(suns_weights().vector())


def test_bad_training_inputs_are_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "empty").mkdir()
    assert _train(tmp_path / "empty", tmp_path / "w.json") == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "expected a sweep.toml, a scenario.toml or scenario folders" in err
    _map_scenario(tmp_path / "one", 3)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"mns": {"hidden": [[1, 2, 3]], "negative_slopes": [0.1]}}))
    assert _train(tmp_path / "one", tmp_path / "w.json", "--start", str(bad)) == 2
    err = capsys.readouterr().err
    assert "bad.json: mns.hidden: expected one [w_idleness, w_distance] row per hidden unit" in err


@pytest.mark.slow
def test_mns_weights_of_any_unit_count_train(tmp_path: Path) -> None:
    start = tmp_path / "five.json"
    w = MnsWeights(np.array([[1.0, -0.5]] * 5) * np.arange(1, 6)[:, None], np.full(5, 0.1))
    start.write_text(json.dumps({"mns": w.table()}))
    _map_scenario(tmp_path / "one", 5)
    args = ("--start", str(start), "--budget", "4", "--population", "4")
    assert _train(tmp_path / "one", tmp_path / "w.json", *args) == 0
    assert mns_weights(tmp_path / "w.json").hidden.shape == (5, 2)


def test_the_shipped_sets_load_by_name_and_a_missing_table_is_one_line() -> None:
    from patrol_sumo.errors import InputError

    assert np.array_equal(mns_weights("published").vector(), mns_weights().vector())
    retrained = mns_weights("retrained")
    assert retrained.hidden.shape == mns_weights().hidden.shape
    assert not np.array_equal(retrained.vector(), mns_weights().vector())
    doc = json.loads((PUBLISHED.parent / "network_weights_retrained.json").read_text())
    assert doc["_about"]["method"].startswith("CMA-ES")
    with pytest.raises(InputError) as info:
        suns_weights("retrained")
    assert str(info.value) == (
        "patrol_sumo/data/network_weights_retrained.json: suns: "
        "expected a table of the SUNS network's weights"
    )


def test_workers_are_kept_inside_with_and_stopped_after(training_dir: Path) -> None:
    import multiprocessing

    from patrol_sumo.sweep import LocalExecutor
    from patrol_sumo.train import load_training_set

    runs = list(load_training_set(training_dir).runs)
    done: list[str] = []
    executor = LocalExecutor(2)
    with executor:
        executor.run(runs, lambda run, result, error: done.append(run.key))
        kept = {w.process.pid for w in executor._kept or []}
        executor.run(runs, lambda run, result, error: done.append(run.key))
        assert {w.process.pid for w in executor._kept or []} == kept and len(kept) == 2
    assert len(done) == 4
    assert not multiprocessing.active_children()


def test_mns_sensitivity_is_the_mean_gradient_over_the_inputs() -> None:
    # one unit z = ι - 2δ with slope 0.5 below zero: z > 0 on a quarter of [0, 1]²
    w = MnsWeights(np.array([[1.0, -2.0]]), np.array([0.5]))
    s = w.sensitivity(points=401)
    assert s["idleness"] == pytest.approx(0.25 + 0.75 * 0.5, abs=0.01)
    assert s["distance"] == pytest.approx(2 * s["idleness"])
    assert w.input_weights() == {"idleness": 1.0, "distance": 2.0}


def test_a_shipped_set_by_name_has_the_run_id_of_its_file(tmp_path: Path) -> None:
    from patrol_sumo.run.setup import run_id
    from patrol_sumo.scenario import load_scenario
    from patrol_sumo.strategies.network_weights import shipped_file

    folder = _map_scenario(tmp_path / "m", 3)
    by = {w: load_scenario(folder, {"strategy.name": "mns", "strategy.params.weights": w}) for w in
          ("published", "retrained", str(shipped_file("retrained")))}  # fmt: skip
    # edited weights behind the name give new ids (a resumed sweep reruns them); the default keeps old ids
    assert run_id(by["retrained"]) == run_id(by[str(shipped_file("retrained"))])
    assert run_id(by["published"]) == run_id(load_scenario(folder, {"strategy.name": "mns"}))
    assert run_id(by["published"]) != run_id(by["retrained"])
