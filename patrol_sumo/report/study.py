"""The study report: ``report.md`` with the paper's tables beside ours, CSV tables and figures.

The numbers come from :mod:`patrol_sumo.report.tables`; this module lays them out.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from patrol_sumo.atomic import atomic_path, write_text_atomic
from patrol_sumo.report import paper_values as paper
from patrol_sumo.report.factors import write_factor_report
from patrol_sumo.report.figures import figures, profile_statistics, run_maps
from patrol_sumo.report.tables import (
    ALL_METHODS,
    BOUND,
    METHODS,
    OURS,
    ROBUSTNESS,
    _paper_index,
    _pivot,
    load_runs,
    main_part,
    markdown_table,
    relative_to_lazy,
    relative_to_no_dynamics,
    relative_to_no_noise,
    wilcoxon_tests,
)

log = logging.getLogger("patrol_sumo.report")


def _cell(ours: float | None, theirs: float | None) -> str:
    if ours is None or not np.isfinite(ours):
        return "–"
    return f"{ours:.2f}" + (f" ({theirs:.2f})" if theirs is not None else "")


def write_report(
    results: Path,
    output: Path | None = None,
    report: dict[str, Any] | None = None,
    report_from: str = "",
) -> Path:
    """Write ``report.md`` with CSV tables and PNG figures for a sweep's results.

    Args:
        results: The sweep's results folder (``runs.parquet``, ``runs/``, ``manifest.json``).
        output: Where to write (default ``results/report``).
        report: The ``[report]`` table to follow (default: the manifest's, as the sweep last ran).
        report_from: Where ``report`` came from, for the report's header.

    Returns:
        The report folder.
    """
    df = load_runs(results)
    out = output or results / "report"
    (out / "tables").mkdir(parents=True, exist_ok=True)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    manifest = _read_json(results / "manifest.json")
    if report is not None:  # [report] as sweep.toml says it now (the caller read it)
        manifest = manifest | {"report": report}
    settings_from = report_from or (
        "from the manifest (as the sweep last ran)" if "report" in manifest else "the defaults"
    )
    md: list[str] = [f"# Study report: {manifest.get('sweep', results.name)}", ""]
    paper_ok = paper_like(df)
    md += _header(df, manifest, paper_ok)
    md.insert(len(md) - 1, f"- `[report]` settings: {settings_from}")
    plugins = _load_plugins(manifest, results)
    if plugins:
        md.insert(len(md) - 1, f"- plug-ins: {plugins}")
    md += write_factor_report(df, results, out, manifest)
    not_made: list[str] = []

    def theirs_if(value: Any) -> Any:
        return value if paper_ok else None  # the paper's numbers only beside runs like the paper's

    strategies = [s for s in ("sebs", "er", "mns") if s in set(df["strategy"])] or sorted(set(df["strategy"]))
    profiles = [p for p in ("blockages", "fast-walk", "smooth-walk") if p in set(df["dynamics"])]
    profiles += sorted(set(df["dynamics"]) - {"none", *profiles})

    # Table 1
    rel_none = main_part(relative_to_no_dynamics(df))
    if not rel_none.empty:
        t1 = _pivot(rel_none, "agents", ["dynamics", "strategy"])
        _save_csv(t1, out / "tables" / "relative_to_no_dynamics.csv")
        rows = []
        for n in t1.index:
            row = [str(n)]
            for p in profiles:
                for s in strategies:
                    k = _paper_index(s)
                    theirs = (
                        paper.REAL_RELATIVE_TO_NO_DYNAMICS.get(int(n))
                        if p in paper.CITY_PROFILES
                        else paper.RELATIVE_TO_NO_DYNAMICS.get(p, {}).get(int(n))
                    )
                    theirs = theirs_if(theirs)
                    row.append(_cell(_get(t1, n, (p, s)), theirs[k] if theirs and k is not None else None))
            rows.append(row)
        md += [
            "## Lazy baseline: idleness relative to no dynamics"
            + (" (paper Table 1; Table 5 for city profiles)" if paper_ok else ""),
            "",
            "Mean over maps and start sets of (mean idleness under the profile) / (same run, no dynamics).",
            "",
            markdown_table(["n", *[f"{p} {s.upper()}" for p in profiles for s in strategies]], rows),
            "",
        ]

    rel = relative_to_lazy(df)
    dyn_all = rel[rel["dynamics"] != "none"]
    dyn = main_part(dyn_all)  # extra profile instances (robustness) get their own section
    robust = dyn_all[dyn_all["part"] == ROBUSTNESS] if "part" in dyn_all else dyn_all.iloc[:0]
    if not dyn.empty:
        t2 = _pivot(dyn, "dynamics", ["belief", "strategy"])
        _save_csv(t2, out / "tables" / "relative_to_lazy_by_profile.csv")
        rows = []
        for p in profiles:
            row = [p]
            for m in METHODS:
                for s in strategies:
                    k = _paper_index(s)
                    theirs = theirs_if(paper.BY_PROFILE.get(m, {}).get(p))
                    row.append(_cell(_get(t2, p, (m, s)), theirs[k] if theirs and k is not None else None))
            rows.append(row)
        md += [
            "## Idleness relative to lazy by profile" + (" (paper Table 2)" if paper_ok else ""),
            "",
            "Mean over maps, team sizes and start sets of (method) / (lazy, same run)"
            + ("; paper in brackets." if paper_ok else "."),
            "",
            markdown_table(["profile", *[f"{m} {s.upper()}" for m in METHODS for s in strategies]], rows),
            "",
        ]
        city = set(profiles) <= set(paper.CITY_PROFILES)
        t3 = _pivot(dyn, "agents", ["belief", "strategy"])
        _save_csv(t3, out / "tables" / "relative_to_lazy_by_team_size.csv")
        rows = []
        for n in t3.index:
            row = [str(n)]
            for m in METHODS:
                for s in strategies:
                    k = _paper_index(s)
                    table = paper.REAL_BY_TEAM_SIZE if city else paper.BY_TEAM_SIZE
                    theirs = theirs_if(table.get(m, {}).get(int(n)))
                    row.append(_cell(_get(t3, n, (m, s)), theirs[k] if theirs and k is not None else None))
            rows.append(row)
        md += [
            "## Idleness relative to lazy by team size"
            + ((" (paper Table 6)" if city else " (paper Table 3)") if paper_ok else ""),
            "",
            "Mean over maps, profiles and start sets.",
            "",
            markdown_table(["n", *[f"{m} {s.upper()}" for m in METHODS for s in strategies]], rows),
            "",
        ]
        grand = dyn.groupby("belief")["ratio"].mean()
        if not paper_ok:
            paper_grand: dict[str, float] = {}
        elif city:  # the paper gives no grand means for its real-world scenario: average its Table 6
            paper_grand = {m: float(np.mean(list(paper.REAL_BY_TEAM_SIZE[m].values()))) for m in METHODS}
        else:
            paper_grand = dict(paper.GRAND_MEANS)
        by_map = dyn.pivot_table(index="map", columns="belief", values="ratio", aggfunc="mean")
        _save_csv(grand.to_frame("relative_to_lazy"), out / "tables" / "grand_means.csv")
        bound = grand.get(BOUND)
        md += [
            "## Grand means relative to lazy",
            "",
            "Over every profile, strategy, team size, map and start set"
            + (" (paper: the mean of its Table 6)." if city else ".")
            + (
                " Share of the bound's gain: (1 − method) / (1 − oracle), how much of what a belief "
                "that knew every future trip time gains over lazy the method gets."
                if bound is not None
                else ""
            ),
            "",
            markdown_table(
                ["method", "ours", "paper", *[f"ours, {m}" for m in by_map.index]]
                + (["share of the bound's gain"] if bound is not None else []),
                [
                    [m, f"{grand[m]:.3f}", f"{paper_grand[m]:.3f}" if m in paper_grand else "–"]
                    + [f"{by_map.loc[x, m]:.3f}" if m in by_map else "–" for x in by_map.index]
                    + ([_share(grand[m], bound)] if bound is not None else [])
                    for m in ALL_METHODS
                    if m in grand
                ],
            ),
            "",
        ]
        tests = wilcoxon_tests(dyn)
        _save_csv(tests, out / "tables" / "wilcoxon.csv", index=False)
        if not tests.empty:
            md += [
                "## Wilcoxon signed-rank tests on matched runs",
                "",
                "Pairs: relative idleness (method / lazy) of the same matched run, all profiles; against "
                "lazy the ratio is tested against 1. One-sided: the first method lower. Effect: "
                "matched-pairs rank-biserial correlation (positive = first lower). "
                + (
                    ""
                    if not paper_ok
                    else "The paper reports no test for its real-world scenario."
                    if city
                    else f"Paper: decay vs simple p = {paper.WILCOXON_DECAY_VS_SIMPLE_P}."
                ),
                "",
                *_test_table(tests, two_sided=True),
                "",
            ]
    if not dyn.empty and set(OURS) & set(dyn["belief"]):
        md += _beyond_the_paper(dyn, robust, out)
    nodyn = main_part(rel[rel["dynamics"] == "none"])
    if not nodyn.empty:
        t0 = _pivot(nodyn, "belief", ["strategy"])
        _save_csv(t0, out / "tables" / "relative_to_lazy_no_dynamics.csv")
        md += [
            "## Methods with no dynamics (relative to lazy)",
            "",
            markdown_table(
                ["method", *[s.upper() for s in strategies]],
                [
                    [m, *[_cell(_get(t0, m, s), None) for s in strategies]]
                    for m in ALL_METHODS
                    if m in t0.index
                ],
            ),
            "",
        ]
    rel_noise = relative_to_no_noise(df)
    if not rel_noise.empty:
        t4 = _pivot(rel_noise, "prior_noise", ["strategy"])
        _save_csv(t4, out / "tables" / "noise.csv")
        rows = []
        for sigma in t4.index:
            theirs = theirs_if(paper.NOISE.get(round(float(sigma), 2)))
            rows.append(
                [f"{sigma:g}"]
                + [
                    _cell(
                        _get(t4, sigma, s),
                        theirs[k] if theirs and (k := _paper_index(s)) is not None else None,
                    )
                    for s in strategies
                ]
            )
        md += [
            "## Noisy prior: idleness relative to no noise" + (" (paper Table 4)" if paper_ok else ""),
            "",
            "Lazy, no dynamics; mean over maps, team sizes and start sets.",
            "",
            markdown_table(["σ", *[s.upper() for s in strategies]], rows),
            "",
        ]
    if not dyn.empty:
        md += profile_statistics(df, results, profiles)
        md += figures(dyn, df, results, out, profiles)
    not_made += _not_made(df, rel_none, dyn, nodyn, rel_noise)
    why: list[str] = []
    maps = run_maps(df, results, out, why)
    not_made += [f"maps: {line}" for line in why]
    if not maps and not why:
        not_made.append("maps: no run's folder is in runs/ (rerun the sweep: it resumes and writes them)")
    md += maps
    from patrol_sumo.report.diagnosed import diagnose_section

    diagnosed, missing = diagnose_section(df, results, out)
    md += diagnosed
    not_made += missing
    if not_made:
        md += ["## Not made", "", *[f"- {line}" for line in not_made], ""]
    write_text_atomic(out / "report.md", "\n".join(md) + "\n")
    return out


def paper_like(df: pd.DataFrame) -> bool:
    """Whether every run is on one of the paper's maps with its dynamics and team sizes (its values apply)."""
    maps: set[Any]
    known: set[Any]
    if {"vertices", "edges"} <= set(df.columns):
        maps = {
            (str(m), int(v), int(e)) for m, v, e in df[["map", "vertices", "edges"]].itertuples(index=False)
        }
        known = paper.MAPS
    else:  # a dataset without the graph's size: by name
        maps, known = set(df["map"]), {m for m, _, _ in paper.MAPS}
    dynamics = set(df["dynamics"]) - {"none"}
    return (
        maps <= known
        and dynamics <= {*paper.PROFILES, *paper.CITY_PROFILES}
        and set(int(a) for a in df["agents"]) <= set(paper.TEAM_SIZES)
    )


def _not_made(
    df: pd.DataFrame, rel_none: pd.DataFrame, dyn: pd.DataFrame, nodyn: pd.DataFrame, noise: pd.DataFrame
) -> list[str]:
    """One line for each of the paper's comparisons this sweep cannot make, and why."""
    beliefs = ", ".join(sorted(set(df["belief"])))
    dynamics = ", ".join(sorted(set(df["dynamics"])))
    lazy = "lazy" in set(df["belief"])
    out = []
    if rel_none.empty:
        out.append(
            "idleness relative to no dynamics (the paper's Table 1): it needs lazy runs with and without "
            f"dynamics, matched (beliefs: {beliefs}; dynamics: {dynamics})"
        )
    if dyn.empty:
        why = "no lazy run to pair with" if not lazy else "no lazy and other belief under the same dynamics"
        out.append(
            "beliefs relative to lazy under dynamics (the paper's Tables 2, 3 and 6, the grand means and its "
            f"Wilcoxon tests): {why} (beliefs: {beliefs}; dynamics: {dynamics}); the paired comparisons "
            "above compare every level with the sweep's own baseline"
        )
    if nodyn.empty and "none" in set(df["dynamics"]) and not dyn.empty:
        out.append(
            "beliefs relative to lazy with no dynamics: no lazy and other belief both without dynamics"
        )
    if noise.empty:
        out.append("noisy prior (the paper's Table 4): the sweep varies no belief.noise with lazy runs")
    return out


def _share(value: float, bound: float | None) -> str:
    if bound is None or not np.isfinite(bound) or bound >= 1:
        return "–"
    return f"{(1 - value) / (1 - bound):.0%}"


def _beyond_the_paper(dyn: pd.DataFrame, robust: pd.DataFrame, out: Path) -> list[str]:
    """Our layers beside the paper's and the oracle: by profile, against decay, on more instances."""
    md = [
        "## Beyond the paper: our belief layers and the oracle bound",
        "",
        "`decay-prior` relaxes each edge towards its own prior, `kalman` filters each edge's log "
        "slowdown, `kalman-adaptive` does so with a spread that grows only with evidence that edges "
        "change (see the README); `oracle` knows the trip time a vehicle leaving now will need, "
        "the bound. Mean relative idleness (method / lazy, matched runs) by profile:",
        "",
    ]
    profiles = sorted(set(dyn["dynamics"]))
    present = [m for m in ALL_METHODS if m in set(dyn["belief"])]
    t = dyn.pivot_table(index="belief", columns="dynamics", values="ratio", aggfunc="mean")
    grand = dyn.groupby("belief")["ratio"].mean()
    error = dyn.groupby("belief")["belief_trip_error"].mean() if "belief_trip_error" in dyn else None
    _save_csv(t, out / "tables" / "beyond_the_paper_by_profile.csv")
    md += [
        markdown_table(
            ["method", *profiles, "all", *(["trip-time error"] if error is not None else [])],
            [
                [m, *[f"{t.loc[m, p]:.3f}" for p in profiles], f"{grand[m]:.3f}"]
                + ([f"{error.get(m, np.nan):.1%}"] if error is not None else [])
                for m in present
            ],
        ),
        "",
        "Trip-time error: mean |believed − measured| / measured over every trip along one edge, the "
        "belief taken when the edge was chosen, the time SUMO then measured.",
        "",
    ]
    challengers = [m for m in (*OURS, BOUND) if m in present]
    tests = wilcoxon_tests(dyn, [(m, "decay") for m in challengers])
    _save_csv(tests, out / "tables" / "wilcoxon_beyond_the_paper.csv", index=False)
    md += [
        "Against decay (one-sided: the first lower), on the same matched runs:",
        "",
        *_test_table(tests),
        "",
    ]
    if not robust.empty:
        rg = robust.groupby("belief")["ratio"].mean()
        rt = wilcoxon_tests(robust, [(m, "decay") for m in challengers])
        _save_csv(rt, out / "tables" / "wilcoxon_robustness.csv", index=False)
        seeds = sorted(set(robust["dynamics_seed"].dropna().astype(int))) if "dynamics_seed" in robust else []
        sizes = ", ".join(str(int(a)) for a in sorted(set(robust["agents"])))
        md += [
            "### Robustness: more profile instances",
            "",
            f"The `{ROBUSTNESS}` part: profile instances {', '.join(map(str, seeds)) or '(other seeds)'}, "
            f"n = {sizes}; grand means relative to lazy:",
            "",
            markdown_table(
                ["method", "relative to lazy"], [[m, f"{rg[m]:.3f}"] for m in ALL_METHODS if m in rg]
            ),
            "",
            *_test_table(rt),
            "",
        ]
    return md


def _test_table(tests: pd.DataFrame, two_sided: bool = False) -> list[str]:
    """The Wilcoxon rows of :func:`wilcoxon_tests` as a Markdown table (with the two-sided p if asked)."""
    if tests.empty:
        return []
    head = ["comparison", "pairs", "mean A", "mean B", "A lower"]
    head += ["p two-sided"] * two_sided + ["p one-sided", "effect"]
    rows = [
        [r.comparison, str(r.pairs), f"{r.mean_a:.3f}", f"{r.mean_b:.3f}", f"{100 * r.a_lower_fraction:.0f}%"]
        + [f"{r.p_two_sided:.3g}"] * two_sided
        + [f"{r.p_one_sided_a_lower:.3g}", f"{r.rank_biserial:+.3f}"]
        for r in tests.itertuples()
    ]
    return [markdown_table(head, rows)]


def _get(t: pd.DataFrame, row: Any, col: Any) -> float | None:
    try:
        v = t.loc[row, col]
    except KeyError:
        return None
    return float(v)


def _save_csv(t: pd.DataFrame, path: Path, index: bool = True) -> None:
    """A table as tidy CSV: a pivot's column levels become columns, one row per cell with a value."""
    if index and (t.columns.nlevels > 1 or t.columns.name is not None):
        value = "ratio"
        t = t.stack(list(range(t.columns.nlevels))).rename(value).reset_index().dropna(subset=[value])
        index = False
    with atomic_path(path) as tmp:
        t.to_csv(tmp, index=index)


def _read_json(path: Path) -> dict[str, Any]:
    if not path.exists():
        return {}
    doc: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    return doc


def _load_plugins(manifest: dict[str, Any], results: Path) -> str:
    """Import the plug-ins the sweep recorded (before its runs' names are read); what the header says."""
    from patrol_sumo.errors import InputError
    from patrol_sumo.plugins import import_recorded

    recorded = [str(p) for p in manifest.get("plugins") or []]
    if not recorded:
        return ""
    try:
        import_recorded(recorded, results, str(results / "manifest.json"))
    except InputError as exc:  # the tables need no plug-in; the maps will name the reason again
        log.warning("%s", exc.problems[0])
        return ", ".join(recorded) + f" (not all loaded: {exc.problems[0].message})"
    return ", ".join(recorded)


def _duration(seconds: float) -> str:
    """``12.3 s`` under a minute, else ``4.5 min`` (a study of small runs is not ``0.0 min``)."""
    return f"{seconds:.1f} s" if seconds < 60 else f"{seconds / 60:.1f} min"


def _header(df: pd.DataFrame, manifest: dict[str, Any], paper_ok: bool = True) -> list[str]:
    wall = manifest.get("wall_time_s")
    lines = [
        f"- runs: {len(df)} finished"
        + (
            f" of {manifest['runs']} ({manifest.get('failed', 0)} failed in the last invocation)"
            if "runs" in manifest
            else ""
        ),
        f"- command: `{manifest['command']}`" if manifest.get("command") else "- command: run from Python",
        f"- SUMO {manifest.get('sumo_version', '?')}, patrol-sumo {manifest.get('package_version', '?')}, "
        f"Python {manifest.get('python_version', '?')}, git {manifest.get('git_commit', '?')}",
    ]
    if wall is not None:  # the study's own time first: a resume that ran nothing took no time itself
        ran = manifest.get("finished")
        last = (
            f"the last invocation ran nothing ({manifest.get('skipped', len(df))} runs were done before)"
            if ran == 0
            else f"the last invocation took {_duration(wall)} with {manifest.get('jobs', '?')} jobs"
            + (f" for {ran} runs" if ran is not None else "")
        )
        lines.append(
            f"- run time of the study: {_duration(df['wall_time_s'].sum())} of runs in all, "
            f"{df['wall_time_s'].mean():.2f} s per run on average; {last}"
        )
    lines += [
        "- maps: "
        + ", ".join(sorted(set(df["map"])))
        + "; strategies: "
        + ", ".join(sorted(set(df["strategy"]))),
        "- ratios are formed per matched run (same map, strategy, team size, start set, profile instance), "
        "then averaged (arithmetic mean); "
        + (
            "paper values in brackets where the paper has one"
            if paper_ok
            else "no paper values: the runs' maps, dynamics or team sizes are not the paper's"
        ),
        "",
    ]
    return lines
