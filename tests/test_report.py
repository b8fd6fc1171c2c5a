"""The study report: matched ratios by hand, the Wilcoxon tests, and the tiny study end to end."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy.stats import wilcoxon

from conftest import REPO
from patrol_sumo.errors import InputError
from patrol_sumo.report.study import write_report
from patrol_sumo.report.tables import relative_to_lazy, relative_to_no_dynamics, wilcoxon_tests
from patrol_sumo.sweep import LocalExecutor, load_sweep, run_sweep

TINY = REPO / "scenarios" / "synthetic" / "paper-constructed-tiny"


def fake_runs() -> pd.DataFrame:
    rng = np.random.default_rng(0)
    rows = []
    for starts in ("1", "2", "3", "4", "5", "6"):
        lazy_none = 20.0 + rng.random()
        lazy_block = 2.5 * lazy_none
        base = {"map": "grid", "strategy": "sebs", "agents": 4, "starts": starts, "duration": 2500.0}
        rows.append(base | {"belief": "lazy", "dynamics": "none", "mean_idleness": lazy_none})
        for belief, f in (
            ("lazy", 1.0),
            ("simple", 0.9 + 0.01 * rng.random()),
            ("decay", 0.8),
            ("omniscient", 0.7),
        ):
            rows.append(base | {"belief": belief, "dynamics": "blockages", "mean_idleness": lazy_block * f})
    df = pd.DataFrame(rows)
    df["prior_noise"] = 0.0
    df["profile_digest"] = np.where(df["dynamics"] == "none", "-", "abc")
    return df


def test_ratios_are_formed_per_matched_run() -> None:
    df = fake_runs()
    rel = relative_to_lazy(df)
    block = rel[rel["dynamics"] == "blockages"]
    assert block.groupby("belief")["ratio"].mean()["decay"] == pytest.approx(0.8)
    assert block.groupby("belief")["ratio"].mean()["omniscient"] == pytest.approx(0.7)
    none = relative_to_no_dynamics(df)
    assert none["ratio"].to_numpy() == pytest.approx(np.full(6, 2.5))


def test_wilcoxon_on_matched_ratios() -> None:
    rel = relative_to_lazy(fake_runs())
    tests = wilcoxon_tests(rel[rel["dynamics"] != "none"]).set_index("comparison")
    wide = rel.pivot_table(index="starts", columns="belief", values="ratio")
    expected = wilcoxon(wide["decay"], wide["simple"])
    assert tests.loc["decay vs simple", "p_two_sided"] == pytest.approx(expected.pvalue)
    assert tests.loc["decay vs simple", "pairs"] == 6
    assert tests.loc["decay vs simple", "rank_biserial"] == pytest.approx(1.0)  # decay lower in every pair
    assert tests.loc["decay vs simple", "p_one_sided_a_lower"] < tests.loc["decay vs simple", "p_two_sided"]
    assert tests.loc["omniscient vs lazy", "mean_a"] == pytest.approx(0.7)


@pytest.mark.slow
def test_tiny_study_end_to_end(tmp_path: Path) -> None:
    spec = load_sweep(TINY)
    out = run_sweep(spec, LocalExecutor(2, spec.timeout), output=tmp_path)
    assert out.failed == 0 and out.finished == out.total == 28
    runs = pd.read_parquet(out.folder / "runs.parquet")
    assert {"strategy", "belief", "dynamics", "agents", "start_set", "prior_noise", "seed", "starts"} <= set(
        runs
    )
    assert (out.folder / "runs.csv").exists() and (out.folder / "manifest.json").exists()
    report = write_report(out.folder)
    text = (report / "report.md").read_text()
    for heading in (
        "paper Table 1",
        "paper Table 2",
        "paper Table 3",
        "paper Table 4",
        "Grand means",
        "Wilcoxon",
    ):
        assert heading in text
    for f in ("relative_idleness.png", "idleness_over_time.png", "profile_blockages.png", "map_grid.png"):
        assert (report / "figures" / f).stat().st_size > 5000
    grand = pd.read_csv(report / "tables" / "grand_means.csv", index_col=0)["relative_to_lazy"]
    # by hand: omniscient / lazy per matched run (strategy, start set), then the mean
    ok = runs[runs["dynamics"] == "blockages"]
    piv = ok.pivot_table(index=["strategy", "starts"], columns="belief", values="mean_idleness")
    assert grand["omniscient"] == pytest.approx((piv["omniscient"] / piv["lazy"]).mean())
    assert "0.846" in text  # the paper's value printed beside ours
    # the report works on a copy of the results elsewhere (paths are relative to the folder)
    copy = tmp_path / "copy"
    shutil.copytree(out.folder, copy)
    assert (write_report(copy) / "report.md").read_text().count("|") == text.count("|")


def test_report_shows_our_layers_against_decay_and_the_bound(tmp_path: Path) -> None:
    rng = np.random.default_rng(1)
    rows = []
    for part, digest in (("dynamics", "abc"), ("robustness", "def")):
        for starts in map(str, range(1, 9)):
            base = {"map": "grid", "strategy": "sebs", "agents": 4, "starts": starts, "duration": 2500.0}
            lazy = 50.0 + rng.random()
            factors = {"lazy": 1.0, "simple": 0.95, "decay": 0.94, "omniscient": 0.9, "decay-prior": 0.93}
            factors |= {"kalman": 0.92 - 0.01 * rng.random(), "oracle": 0.8}
            for belief, f in factors.items():
                run = {"part": part, "belief": belief, "dynamics": "blockages", "profile_digest": digest}
                rows.append(base | run | {"mean_idleness": lazy * f, "belief_trip_error": 1 - f})
    df = pd.DataFrame(rows).assign(status="ok", prior_noise=0.0, scenario="grid", run_id="x", wall_time_s=1.0)
    df.to_parquet(tmp_path / "runs.parquet")
    text = (write_report(tmp_path) / "report.md").read_text()
    assert "Beyond the paper" in text and "Robustness" in text
    grand = pd.read_csv(tmp_path / "report" / "tables" / "grand_means.csv", index_col=0)["relative_to_lazy"]
    assert grand["decay"] == pytest.approx(0.94) and grand["oracle"] == pytest.approx(0.8)  # main part only
    assert "| decay-prior | 0.930 | – |" in text  # no paper value for our layers
    assert "35%" in text  # decay-prior gets (1 - 0.93) / (1 - 0.8) of the bound's gain
    tests = pd.read_csv(tmp_path / "report" / "tables" / "wilcoxon_beyond_the_paper.csv").set_index(
        "comparison"
    )
    assert (
        tests.loc["kalman vs decay", "p_one_sided_a_lower"] < 0.01
        and tests.loc["kalman vs decay", "pairs"] == 8
    )
    robust = pd.read_csv(tmp_path / "report" / "tables" / "wilcoxon_robustness.csv").set_index("comparison")
    assert robust.loc["oracle vs decay", "pairs"] == 8


def test_idleness_over_time_draws_every_start_set_of_each_method_on_one_profile_instance() -> None:
    from patrol_sumo.report.figures import matched_runs

    base = {"map": "grid", "strategy": "sebs", "agents": 4, "dynamics": "blockages"}
    rows = [
        base | {"belief": b, "profile_digest": d, "prior_noise": 0.0, "starts": s, "run_id": f"{b}{d}{s}{k}"}
        for d, beliefs in (("i2", ("lazy", "decay")), ("i1", ("lazy", "decay", "kalman")))
        for b in beliefs
        for s in ("1,2", "3,4")
        for k in range(2)  # the same run twice (e.g. from two parts)
    ]
    lazy = {"belief": "lazy", "profile_digest": "i1", "starts": "1,2"}
    rows.append(base | lazy | {"prior_noise": 0.2, "run_id": "noisy"})
    rows.append(base | lazy | {"prior_noise": 0.0, "run_id": "x", "agents": 8})  # another team
    df = pd.DataFrame(rows)
    picked = matched_runs(df, df.iloc[0], "blockages")
    assert sorted(picked["belief"].unique()) == ["decay", "kalman", "lazy"]  # a line per method
    assert set(picked["profile_digest"]) == {"i1"}  # the instance with every method, only it
    starts = picked.groupby("belief")["starts"].apply(sorted).to_dict()
    assert starts == {b: ["1,2", "3,4"] for b in ("decay", "kalman", "lazy")}
    assert len(picked) == 6  # each start set once: the band is over start sets


def _user_sweep(folder: Path, body: str, rows: int = 5) -> Path:
    """A sweep folder of the user's: a rows x 6 grid (not the paper's 5 x 5), a sweep.toml."""
    import textwrap

    grid = folder / "grid6"
    grid.mkdir(parents=True)
    (grid / "scenario.toml").write_text(
        f'[scenario]\nduration = 300.0\n[graph]\nsource = "grid"\nrows = {rows}\ncols = 6\n[team]\nsize = 4\n'
    )
    (folder / "sweep.toml").write_text(textwrap.dedent(body))
    return folder


def _tidy(path: Path, columns: set[str]) -> pd.DataFrame:
    table = pd.read_csv(path)
    assert columns <= set(table.columns), (path.name, list(table.columns))
    assert not table.columns.str.startswith("Unnamed").any()  # one header row: a tidy table
    return table


def test_a_plugin_strategy_against_sebs_gets_its_comparison(tmp_path: Path) -> None:
    plugin = REPO / "examples" / "no_backtrack_strategy.py"
    folder = _user_sweep(
        tmp_path / "s",
        f"""
        [sweep]
        name = "mine"
        scenarios = ["grid6"]
        plugins = ["{plugin}"]
        [factors]
        "strategy.name" = ["no-backtrack", "sebs"]
        start_set = [1, 2, 3]
        [report]
        baseline = {{ "strategy.name" = "sebs" }}
        """,
        rows=6,
    )
    spec = load_sweep(folder)
    out = run_sweep(spec, LocalExecutor(2, None, spec.plugins), output=tmp_path / "r")
    assert out.finished == 6
    report = write_report(out.folder)
    md = (report / "report.md").read_text()
    assert "Factors: strategy (2 levels); replications: start_set (3)" in md
    assert "**strategy** against sebs (paired by start_set" in md
    paired = _tidy(report / "tables" / "paired_strategy.csv", {"strategy", "baseline", "pairs", "mean_ratio",
                                                               "p_two_sided", "rank_biserial"})  # fmt: skip
    runs = pd.read_parquet(out.folder / "runs.parquet").set_index(["strategy", "start_set"])["mean_idleness"]
    ratios = [runs["no-backtrack", k] / runs["sebs", k] for k in (1, 2, 3)]
    row = paired.set_index("strategy").loc["no-backtrack"]
    assert row["pairs"] == 3 and row["mean_ratio"] == pytest.approx(np.mean(ratios))
    by = _tidy(
        report / "tables" / "by_strategy.csv",
        {"strategy", "runs", "mean_idleness_mean", "mean_idleness_ci95_low"},
    )
    assert by.set_index("strategy").loc["sebs", "mean_idleness_mean"] == pytest.approx(runs["sebs"].mean())
    for figure in ("paired_ratios.png", "idleness_over_time_by_strategy.png"):
        assert (report / "figures" / figure).stat().st_size > 10_000 and f"figures/{figure}" in md
    # a 6 x 6 grid is not the paper's map: no paper numbers anywhere, and the paper's comparisons say why
    assert "no paper values: the runs' maps, dynamics or team sizes are not the paper's" in md
    assert "paper in brackets" not in md and "paper Table" not in md
    assert "beliefs relative to lazy under dynamics" in md.split("## Not made")[1]
    # a run's folder gone (a sweep copied without them): its factor's picture is not drawn from the rest
    import shutil

    shutil.rmtree(next((out.folder / "runs").glob("*/*")))
    md = (write_report(out.folder, output=tmp_path / "partial") / "report.md").read_text()
    assert "figures/idleness_over_time_by_strategy.png" not in md
    assert "Idleness over time by strategy not drawn: some of the runs' folders are not in" in md
    assert not (tmp_path / "partial" / "figures" / "idleness_over_time_by_strategy.png").exists()


@pytest.mark.slow
def test_a_plugin_belief_against_decay_without_lazy(tmp_path: Path) -> None:
    plugin = REPO / "examples" / "ewma_belief.py"
    folder = _user_sweep(
        tmp_path / "b",
        f"""
        [sweep]
        name = "layers"
        scenarios = ["grid6"]
        plugins = ["{plugin}"]
        [factors]
        "belief.name" = ["decay", "ewma"]
        dynamics = [{{ source = "blockages", seed = 1 }}]
        start_set = [1, 2, 3, 4]
        [fixed]
        "strategy.name" = "sebs"
        """,
    )
    spec = load_sweep(folder)
    out = run_sweep(spec, LocalExecutor(2, None, spec.plugins), output=tmp_path / "r")
    assert out.finished == 8
    report = write_report(out.folder)
    md = (report / "report.md").read_text()
    assert "**belief** against decay (paired by start_set" in md  # the first level: no [report] needed
    paired = _tidy(report / "tables" / "paired_belief.csv", {"belief", "baseline", "pairs", "mean_ratio"})
    assert paired.set_index("belief").loc["ewma", "pairs"] == 4
    assert "figures/idleness_over_time_by_belief.png" in md and "figures/paired_ratios.png" in md
    assert "no lazy run to pair with (beliefs: decay, ewma" in md


def test_a_part_of_extra_instances_pairs_with_the_baseline_runs_of_another_part() -> None:
    from patrol_sumo.report.factors import Factor, paired, pairing_keys

    # a main part with no dynamics and seed 1; a part with seed 2 only (its baseline lives in "main")
    rows = [("main", "none", None, k, 10.0 + k) for k in (1, 2, 3)]
    rows += [("main", "blockages", 1, k, 20.0 + k) for k in (1, 2, 3)]
    rows += [("extra", "blockages", 2, k, 30.0 + 2 * k) for k in (1, 2, 3)]
    df = pd.DataFrame(rows, columns=["part", "dynamics", "dynamics_seed", "start_set", "mean_idleness"])
    levels = (("none", None), ("blockages", 1), ("blockages", 2))
    dynamics = Factor("dynamics", ("dynamics", "dynamics_seed"), levels, ("none", None))
    starts = Factor("start_set", ("start_set",), ((1,), (2,), (3,)))
    assert pairing_keys(df, dynamics, [starts]) == ["start_set"]
    table, ratios = paired(df, dynamics, [starts], "mean_idleness")
    assert table["pairs"].tolist() == [3, 3]
    assert ratios[("blockages", 2)] == pytest.approx([32 / 11, 34 / 12, 36 / 13])
    # baseline runs alike in every factor but from two parts (a fixed value differs): pair within parts
    twice = pd.concat([df, df[df["dynamics"] == "none"].assign(part="extra", mean_idleness=40.0)])
    assert pairing_keys(twice, dynamics, [starts]) == ["start_set", "part"]
    _, within = paired(twice, dynamics, [starts], "mean_idleness")
    assert within[("blockages", 2)] == pytest.approx([32 / 40, 34 / 40, 36 / 40])


@pytest.mark.slow
def test_within_repeats_the_comparison_in_each_level_of_another_factor(tmp_path: Path) -> None:
    folder = _user_sweep(
        tmp_path / "w",
        """
        [sweep]
        name = "within"
        scenarios = ["grid6"]
        [factors]
        "strategy.name" = ["sebs", "cr"]
        "belief.name" = ["lazy", "decay"]
        dynamics = [{ source = "blockages", seed = 1 }]
        start_set = [1, 2, 3]
        [report]
        within = ["belief.name"]
        """,
    )
    spec = load_sweep(folder)
    out = run_sweep(spec, LocalExecutor(2), output=tmp_path / "r")
    md = (write_report(out.folder) / "report.md").read_text()
    assert (
        "**strategy** against sebs within each belief.name (`tables/paired_strategy_within_belief.csv`)" in md
    )
    table = _tidy(
        out.folder / "report" / "tables" / "paired_strategy_within_belief.csv",
        {"belief", "strategy", "baseline", "pairs", "mean_ratio", "p_two_sided"},
    )
    runs = (
        pd.read_parquet(out.folder / "runs.parquet")
        .set_index(["belief", "strategy", "start_set"])
        .sort_index()
    )
    for belief in ("lazy", "decay"):
        row = table.set_index("belief").loc[belief]
        idle = runs.loc[belief, "mean_idleness"]
        ratios = [idle["cr", k] / idle["sebs", k] for k in (1, 2, 3)]
        assert row["pairs"] == 3 and row["mean_ratio"] == pytest.approx(np.mean(ratios))


def test_within_must_name_factors_of_the_sweep(tmp_path: Path) -> None:
    folder = _user_sweep(
        tmp_path / "bad",
        """
        [sweep]
        scenarios = ["grid6"]
        [factors]
        "strategy.name" = ["sebs", "cr"]
        [report]
        within = [["strategy.name", "belief.nme"], 3]
        """,
    )
    with pytest.raises(InputError) as info:
        load_sweep(folder)
    text = str(info.value)
    assert "report.within[0]: 'belief.nme' is not a factor of the sweep (strategy.name)" in text
    assert "report.within[1]: expected a factor, or a list of factors, of the sweep" in text
