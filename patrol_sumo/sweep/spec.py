"""``sweep.toml``: factors as lists, fixed values and filters, expanded into runs with stable ids."""

from __future__ import annotations

import dataclasses
import itertools
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from patrol_sumo.errors import InputError, Problem, read_text
from patrol_sumo.run.start_sets import magesim_start_set

SWEEP_FILE = "sweep.toml"
#: Factor names that are not scenario keys.
SPECIAL = ("scenario", "start_set")
#: Dataset column of a factor key (the summary's own name where there is one).
COLUMN = {
    "strategy.name": "strategy",
    "belief.name": "belief",
    "dynamics.source": "dynamics",
    "team.size": "agents",
    "scenario.seed": "seed",
    "belief.noise": "prior_noise",
}


def column_of(key: str) -> str:
    """The dataset column of a factor."""
    return COLUMN.get(key, key.replace(".", "_"))


def flatten(factors: dict[str, Any]) -> dict[str, Any]:
    """Factor values with table values spread into dotted keys.

    A factor whose values are tables sets several keys together, e.g. ``dynamics = [{source =
    "none"}, {source = "blockages", seed = 1}]`` sets ``dynamics.source`` and ``dynamics.seed``.
    """
    out: dict[str, Any] = {}
    for k, v in factors.items():
        if isinstance(v, dict):
            out |= {f"{k}.{sub}": x for sub, x in v.items()}
        else:
            out[k] = v
    return out


@dataclass(frozen=True)
class Part:
    """One product of factors.

    Attributes:
        name: Label of the part (e.g. ``"main"``, ``"noise"``).
        factors: Factor key -> list of values.
        fixed: Scenario key -> value for every run of the part.
        exclude: Runs matching every key of one of these are dropped (a list value matches any of it).
        only: If given, only runs matching one of these are kept.
    """

    name: str
    factors: dict[str, list[Any]]
    fixed: dict[str, Any] = field(default_factory=dict)
    exclude: list[dict[str, Any]] = field(default_factory=list)
    only: list[dict[str, Any]] = field(default_factory=list)


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep.

    Attributes:
        folder: The folder holding ``sweep.toml``.
        name: Sweep name (results go to ``<output>/<name>/``).
        scenarios: Scenario folders by name (the ``scenario`` factor picks among them).
        parts: The products to expand.
        timeout: Wall-time limit per run (s), or ``None``.
        plugins: Modules imported in every worker before runs (to register plug-in strategies).
        output: Results root.
        report: The ``[report]`` table: ``baseline`` (factor key -> the level every other level is
            compared with; default: each factor's first level) and ``metrics`` (what the report
            tabulates; default: its main metrics).
    """

    folder: Path
    name: str
    scenarios: dict[str, Path]
    parts: tuple[Part, ...]
    timeout: float | None = None
    plugins: tuple[str, ...] = ()
    output: Path = Path("results")
    report: dict[str, Any] = field(default_factory=dict)

    @property
    def file(self) -> str:
        """The ``sweep.toml``, as problems name it."""
        return str(self.folder / SWEEP_FILE)

    def factors(self) -> dict[str, dict[str, list[Any]]]:
        """Each factor the sweep varies: its dataset columns and its levels in ``sweep.toml``'s order.

        A table-valued factor (``dynamics = [{source = …, seed = …}]``) is one factor of several
        columns; each level lists its columns' values (as the dataset holds them; ``None`` where a
        table leaves a key out).
        """
        out: dict[str, dict[str, list[Any]]] = {}
        for part in self.parts:
            for key, values in part.factors.items():
                entry = out.setdefault(key, {"columns": [], "levels": []})
                subs = list(dict.fromkeys(f"{key}.{sub}" for v in values if isinstance(v, dict) for sub in v))
                for col in [column_of(k) for k in subs or [key]]:
                    if col not in entry["columns"]:
                        entry["columns"].append(col)
                for v in values:
                    cells = (
                        {column_of(f"{key}.{k}"): x for k, x in v.items()}
                        if isinstance(v, dict)
                        else {column_of(key): v}
                    )
                    level = [flat_value(cells.get(c)) for c in entry["columns"]]
                    if level not in entry["levels"]:
                        entry["levels"].append(level)
        return out


@dataclass(frozen=True)
class Task:
    """One run of a sweep.

    Attributes:
        part: The part it comes from.
        scenario: Name of its scenario folder.
        folder: The scenario folder.
        factors: Its factor values (dotted key -> value; table-valued factors spread out).
        overrides: Scenario overrides that make it (dotted keys).
        origins: Where in ``sweep.toml`` each override comes from: ``(file, key)``, e.g.
            ``("…/sweep.toml", "part[1].factors.team.size")``, so problems are reported there.
    """

    part: str
    scenario: str
    folder: Path
    factors: dict[str, Any]
    overrides: dict[str, Any]
    origins: dict[str, tuple[str, str]] = field(default_factory=dict)


def flat_value(value: Any) -> Any:
    """A factor value as the dataset holds it (a list as ``"1,2,3"``)."""
    if isinstance(value, list | tuple):
        return ",".join(str(v) for v in value)
    return value


def _matches(values: dict[str, Any], rule: dict[str, Any]) -> bool:
    for k, want in rule.items():
        have = values.get(k)
        if isinstance(want, list) and not isinstance(have, list):
            if have not in want:
                return False
        elif have != want:
            return False
    return True


def load_sweep(folder: Path) -> SweepSpec:
    """Read and check ``folder/sweep.toml``.

    Raises:
        InputError: Listing every problem (file, key, what was expected).
    """
    folder = Path(folder)
    file = folder / SWEEP_FILE
    label = str(file)
    if not file.is_file():
        raise InputError([Problem(label, "", "expected a sweep folder holding sweep.toml")])
    try:
        doc = tomllib.loads(read_text(file, label))
    except tomllib.TOMLDecodeError as exc:
        raise InputError([Problem(label, "", f"not valid TOML: {exc}")]) from None
    problems: list[Problem] = []
    allowed = {"sweep", "factors", "fixed", "exclude", "only", "part", "report"}
    problems += [
        Problem(label, k, f"unknown section (allowed: {', '.join(sorted(allowed))})")
        for k in doc
        if k not in allowed
    ]
    head = doc.get("sweep", {})
    if not isinstance(head, dict):
        problems.append(
            Problem(label, "sweep", f"expected a [sweep] table (name, scenarios, …), got {head!r}")
        )
        head = {}
    for k in head:
        if k not in {"name", "scenarios", "timeout", "plugins", "output"}:
            problems.append(
                Problem(
                    label, f"sweep.{k}", "unknown key (allowed: name, output, plugins, scenarios, timeout)"
                )
            )
    name = head.get("name", folder.resolve().name)
    scen_list = head.get("scenarios", ["."])
    scenarios: dict[str, Path] = {}
    if not isinstance(scen_list, list) or not all(isinstance(s, str) for s in scen_list):
        problems.append(Problem(label, "sweep.scenarios", "expected a list of scenario folders"))
        scen_list = []
    for i, s in enumerate(scen_list):
        path = (folder / s).resolve()
        if not (path / "scenario.toml").is_file():
            problems.append(Problem(label, f"sweep.scenarios[{i}]", f"no scenario.toml in {s}"))
        scenarios[path.name if s != "." else path.name] = path
    timeout = head.get("timeout")
    if timeout is not None and (not isinstance(timeout, int | float) or timeout <= 0):
        problems.append(
            Problem(label, "sweep.timeout", f"expected a positive number of seconds, got {timeout!r}")
        )
    plugins = head.get("plugins", [])
    if not isinstance(plugins, list) or not all(isinstance(p, str) for p in plugins):
        problems.append(Problem(label, "sweep.plugins", "expected a list of module names or .py files"))
        plugins = []
    # a plug-in's file is found from the sweep's folder, as its scenarios are (not the working directory)
    resolved_plugins = []
    for i, p in enumerate(plugins):
        if p.endswith(".py"):
            path = (folder / p).resolve()
            if not path.is_file():
                problems.append(
                    Problem(
                        label,
                        f"sweep.plugins[{i}]",
                        f"{p}: file not found (looked for {path}, from the sweep's folder)",
                    )
                )
            p = str(path)
        resolved_plugins.append(p)
    plugins = resolved_plugins

    raw_parts = doc.get("part")
    if raw_parts is None:
        raw_parts = [
            {k: doc[k] for k in ("factors", "fixed", "exclude", "only") if k in doc} | {"name": "main"}
        ]
    elif any(k in doc for k in ("factors", "fixed", "exclude", "only")):
        problems.append(
            Problem(label, "factors", "use either top-level [factors] or [[part]] tables, not both")
        )
    if not isinstance(raw_parts, list) or not all(isinstance(rp, dict) for rp in raw_parts):
        problems.append(
            Problem(label, "part", "expected [[part]] tables (name, factors, fixed, exclude, only)")
        )
        raw_parts = []
    parts = []
    for i, rp in enumerate(raw_parts):
        where = f"part[{i}]" if "part" in doc else ""
        pre = f"{where}." if where else ""
        for k in rp:
            if k not in {"name", "factors", "fixed", "exclude", "only"}:
                problems.append(
                    Problem(label, f"{pre}{k}", "unknown key (allowed: name, factors, fixed, exclude, only)")
                )
        factors = rp.get("factors", {})
        if not isinstance(factors, dict) or not factors:
            problems.append(
                Problem(label, f"{pre}factors", "expected a table of factors, each a list of values")
            )
            factors = {}
        for k, v in factors.items():
            if not isinstance(v, list) or not v:
                problems.append(Problem(label, f"{pre}factors.{k}", f"expected a non-empty list, got {v!r}"))
        if isinstance(factors.get("start_set"), list):
            bad = [r for r in factors["start_set"] if not isinstance(r, int) or isinstance(r, bool) or r < 1]
            if bad:
                problems.append(
                    Problem(label, f"{pre}factors.start_set", f"expected start sets 1, 2, …, got {bad[0]!r}")
                )
        if isinstance(factors.get("scenario"), list):
            for s in factors["scenario"]:
                if s not in scenarios:
                    problems.append(
                        Problem(label, f"{pre}factors.scenario", f"{s!r} is not one of {sorted(scenarios)}")
                    )
        known = set(flatten({k: v[0] for k, v in factors.items() if isinstance(v, list) and v}))
        known |= {
            f"{k}.{sub}"
            for k, v in factors.items()
            if isinstance(v, list)
            for x in v
            if isinstance(x, dict)
            for sub in x
        }
        known |= set(factors)
        for rule_kind in ("exclude", "only"):
            rules = rp.get(rule_kind, [])
            if not isinstance(rules, list) or not all(isinstance(r, dict) for r in rules):
                problems.append(
                    Problem(label, f"{pre}{rule_kind}", "expected [[...]] tables of factor values")
                )
                continue
            for j, rule in enumerate(rules):
                for key, want in rule.items():
                    if key not in known:
                        problems.append(
                            Problem(
                                label,
                                f"{pre}{rule_kind}[{j}].{key}",
                                f"not a factor of this part (factors: {', '.join(sorted(known))})",
                            )
                        )
                        continue
                    values = _factor_values(factors, key)
                    unmatched = [w for w in (want if isinstance(want, list) else [want]) if w not in values]
                    if unmatched:
                        shown = ", ".join(repr(v) for v in values)
                        problems.append(
                            Problem(
                                label,
                                f"{pre}{rule_kind}[{j}].{key}",
                                f"{unmatched[0]!r} matches no run: not a value of the factor ({shown})",
                            )
                        )
        fixed = rp.get("fixed", {})
        if not isinstance(fixed, dict):
            problems.append(
                Problem(label, f"{pre}fixed", f"expected a table of scenario keys, got {fixed!r}")
            )
        parts.append(
            Part(
                name=str(rp.get("name", f"part{i + 1}")),
                factors={k: v for k, v in factors.items() if isinstance(v, list)},
                fixed=dict(fixed) if isinstance(fixed, dict) else {},
                exclude=list(rp.get("exclude", [])),
                only=list(rp.get("only", [])),
            )
        )
    report = doc.get("report", {})
    factor_keys = {k for p in parts for k in p.factors}
    if not isinstance(report, dict):
        problems.append(Problem(label, "report", "expected a [report] table (baseline, metrics, within)"))
        report = {}
    for k in report:
        if k not in ("baseline", "metrics", "within"):
            problems.append(Problem(label, f"report.{k}", "unknown key (allowed: baseline, metrics, within)"))
    within = report.get("within", [])
    if not isinstance(within, list):
        within = [within]
    for i, entry in enumerate(within):
        keys = [entry] if isinstance(entry, str) else entry
        if not isinstance(keys, list) or not keys or not all(isinstance(k, str) for k in keys):
            problems.append(
                Problem(label, f"report.within[{i}]", "expected a factor, or a list of factors, of the sweep")
            )
            continue
        for key in keys:
            if key not in factor_keys:
                shown = ", ".join(sorted(factor_keys))
                problems.append(
                    Problem(label, f"report.within[{i}]", f"{key!r} is not a factor of the sweep ({shown})")
                )
    baseline = report.get("baseline", {})
    if not isinstance(baseline, dict):
        problems.append(
            Problem(label, "report.baseline", "expected a table: factor = the level to compare with")
        )
    else:
        for key, level in baseline.items():
            levels = [v for p in parts for v in p.factors.get(key, [])]
            if key not in factor_keys:
                shown = ", ".join(sorted(factor_keys))
                problems.append(
                    Problem(label, f"report.baseline.{key}", f"not a factor of the sweep ({shown})")
                )
            elif level not in levels:
                shown = ", ".join(repr(v) for v in levels)
                problems.append(
                    Problem(
                        label, f"report.baseline.{key}", f"{level!r} is not a level of the factor ({shown})"
                    )
                )
    metrics = report.get("metrics", [])
    if not isinstance(metrics, list) or not all(isinstance(m, str) for m in metrics):
        problems.append(Problem(label, "report.metrics", "expected a list of summary metric names"))
    if problems:
        raise InputError(problems)
    out = head.get("output", "results")
    return SweepSpec(
        folder=folder.resolve(),
        name=str(name),
        scenarios=scenarios,
        parts=tuple(parts),
        timeout=float(timeout) if timeout is not None else None,
        plugins=tuple(plugins),
        output=Path(out),
        report=dict(report),
    )


def expand(spec: SweepSpec) -> list[Task]:
    """Every run of the sweep: the product of each part's factors, filtered, in a stable order."""
    tasks = []
    several = len(spec.parts) > 1
    for i, part in enumerate(spec.parts):
        pre = f"part[{i}]." if several else ""
        keys = list(part.factors)
        for combo in itertools.product(*(part.factors[k] for k in keys)):
            values = flatten(dict(zip(keys, combo, strict=True)))
            if any(_matches(values, r) for r in part.exclude):
                continue
            if part.only and not any(_matches(values, r) for r in part.only):
                continue
            scenario = values.get("scenario", next(iter(spec.scenarios)))
            overrides = dict(part.fixed) | {k: v for k, v in values.items() if k not in SPECIAL}
            where = {k: (spec.file, _origin(part, pre, k)) for k in overrides}
            tasks.append(Task(part.name, scenario, spec.scenarios[scenario], values, overrides, where))
    return tasks


def _factor_values(factors: dict[str, Any], key: str) -> list[Any]:
    """The values a factor key takes over a part's runs (a table factor's key: its entries' values)."""
    if key in factors and isinstance(factors[key], list):
        return list(factors[key])
    table, _, sub = key.partition(".")
    if isinstance(factors.get(table), list):
        return [x[sub] for x in factors[table] if isinstance(x, dict) and sub in x]
    return []


def _origin(part: Part, pre: str, key: str) -> str:
    """The ``sweep.toml`` key an override comes from: its factor (a table factor's, for its keys) or fixed."""
    if key in part.factors:
        return f"{pre}factors.{key}"
    table = next((f for f in part.factors if key.startswith(f + ".")), None)
    return f"{pre}factors.{table}" if table is not None else f"{pre}fixed.{key}"


def resolve_start_set(task: Task, map_name: str, n_vertices: int, team_size: int) -> Task:
    """Turn a ``start_set`` factor into ``team.starts`` for the task's map and team size."""
    r = task.factors.get("start_set")
    if r is None:
        return task
    if not isinstance(r, int):
        raise InputError([Problem(SWEEP_FILE, "factors.start_set", f"expected integers 1..5, got {r!r}")])
    starts = list(magesim_start_set(map_name, n_vertices, team_size, r))
    overrides = task.overrides | {"team.starts": starts}
    return dataclasses.replace(task, overrides=overrides)


def in_the_graph_world(spec: SweepSpec) -> SweepSpec:
    """``spec`` with every run in the graph world (``scenario.world = "graph"``), named ``<name>-graph``.

    Its runs have their own ids (the world is part of the configuration), so its results sit beside
    the SUMO study's without mixing with them.
    """
    import dataclasses

    parts = tuple(dataclasses.replace(p, fixed={**p.fixed, "scenario.world": "graph"}) for p in spec.parts)
    return dataclasses.replace(spec, name=f"{spec.name}-graph", parts=parts)
