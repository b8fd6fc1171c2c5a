"""MkDocs hooks: the reference pages written from the code, so they cannot drift from it.

A page holds a marker (``<!-- generated: cli -->``, ``scenario-keys``, ``catalogue``) that is
replaced, at build time, by text made from the same declarations the program reads: the argument
parser, the scenario's section dataclasses and the registries of strategies, beliefs and dynamics.
"""

from __future__ import annotations

import argparse
import json
import re
from typing import Any

MARKER = re.compile(r"<!-- generated: ([a-z-]+) -->")


def _cell(text: Any) -> str:
    from patrol_sumo.cli.main import plain

    return plain(str(text)).replace("|", "\\|").replace("\n", " ")


def _default(value: Any) -> str:
    return "–" if value is None else f"`{json.dumps(value, default=str)}`"


def _cli() -> str:
    from patrol_sumo.cli.main import _parser

    parser = _parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    helps = {c.dest: c.help for c in sub._choices_actions}
    out = []
    for name, p in sub.choices.items():
        out += [f"### `patrol-sumo {name}`", "", _cell(helps.get(name, "")), ""]
        usage = p.format_usage().removeprefix("usage: ").strip()
        out += ["```text", usage, "```", "", "| argument | what it does |", "|---|---|"]
        for action in p._actions:
            if action.help in (argparse.SUPPRESS, None) or isinstance(action, argparse._HelpAction):
                continue
            flag = ", ".join(action.option_strings) or action.dest
            default = (
                f" (default {action.default})"
                if action.default not in (None, False, [], (), argparse.SUPPRESS)
                and action.option_strings
                and "default" not in (action.help or "")
                else ""
            )
            out.append(f"| `{flag}` | {_cell(action.help)}{_cell(default)} |")
        out.append("")
    return "\n".join(out)


def _table(cls: type[Any]) -> list[str]:
    from patrol_sumo.catalog import describe_params

    rows = ["| key | type | default | what it is |", "|---|---|---|---|"]
    for name, kind, default, doc in describe_params(cls):
        rows.append(f"| `{name}` | {_cell(kind)} | {_default(default)} | {_cell(doc)} |")
    return rows


def _scenario_keys() -> str:
    from patrol_sumo.graph.sources import SOURCES
    from patrol_sumo.scenario.model import (
        CommsSettings,
        FaultSettings,
        OutputSettings,
        PriorSettings,
        RunSettings,
        SumoSettings,
        TeamSettings,
        VehicleSettings,
    )

    out: list[str] = []
    for title, cls in (
        ("[scenario]", RunSettings),
        ("[vehicle]", VehicleSettings),
        ("[sumo]", SumoSettings),
        ("[team]", TeamSettings),
        (
            "[belief] (the prior: `prior`, `noise`, …; the belief's own keys are in the catalogue)",
            PriorSettings,
        ),
        ("[comms]", CommsSettings),
        ("[output]", OutputSettings),
        ("[[faults]]", FaultSettings),
    ):
        out += [f"### `{title.split(' ', 1)[0]}`{title[len(title.split(' ', 1)[0]) :]}", "", *_table(cls), ""]
    out += ["### `[graph]`", "", "`source` picks where the patrol graph comes from; each source's keys:", ""]
    for name, cls in SOURCES.items():
        out += [
            f'#### `source = "{name}"`',
            "",
            _cell((cls.__doc__ or "").strip().splitlines()[0]),
            "",
            *_table(cls),
            "",
        ]
    return "\n".join(out)


def _catalogue() -> str:
    from patrol_sumo.beliefs import BELIEFS
    from patrol_sumo.dynamics import DYNAMICS
    from patrol_sumo.strategies import STRATEGIES

    out: list[str] = []
    for title, registry, params_of in (
        ("Strategies (`[strategy] name`, `[strategy.params]`)", STRATEGIES, lambda c: c.Params),
        ("Beliefs (`[belief] name`, `[belief.params]`)", BELIEFS, lambda c: c.Params),
        ("Dynamics sources (`[dynamics] source`)", DYNAMICS, lambda c: c),
    ):
        out += [f"### {title}", ""]
        for name, cls in registry:
            out += [f"#### `{name}`", "", _cell(cls.summary), ""]
            rows = _table(params_of(cls))
            out += [*(rows if len(rows) > 2 else ["No parameters."]), ""]
    return "\n".join(out)


GENERATORS = {"cli": _cli, "scenario-keys": _scenario_keys, "catalogue": _catalogue}


def on_page_markdown(markdown: str, **kwargs: Any) -> str:
    """Replace each marker with its generated text."""
    return MARKER.sub(lambda m: GENERATORS[m.group(1)](), markdown)
