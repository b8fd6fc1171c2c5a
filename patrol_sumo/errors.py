"""Errors that reach the user as one clear line each."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path


class PatrolSumoError(Exception):
    """Base class of the errors the CLI reports without a traceback (exit status 2)."""


@dataclass(frozen=True)
class Problem:
    """One problem with the user's input: where it is and what was expected.

    Attributes:
        file: The file the problem is in (as given by the user, or relative to the scenario).
        key: The dotted key inside the file (``team.size``), or ``""`` for the whole file.
        message: What is wrong and what was expected.
    """

    file: str
    key: str
    message: str

    def __str__(self) -> str:
        where = f"{self.file}: {self.key}" if self.key else self.file
        return f"{where}: {self.message}"


class InputError(PatrolSumoError):
    """Bad input: carries every problem found, so the user can fix them all at once."""

    def __init__(self, problems: Iterable[Problem]) -> None:
        self.problems: tuple[Problem, ...] = tuple(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class SimulationError(PatrolSumoError):
    """SUMO failed or behaved in a way the run cannot recover from."""


class PluginError(PatrolSumoError):
    """A strategy or belief broke its contract during a run, or raised: one line naming who, when, where.

    Attributes:
        plugin: What broke it, e.g. ``"strategy NoBacktrackStrategy (examples/no_backtrack.py)"``.
        at: The simulated time (s, the run's).
        agent: The agent whose strategy or belief it was.
        vertex: The vertex the agent stood on.
        what: What was wrong (for a raise: the exception, with the plug-in's file and line).
        run: The run it happened in (``scenario/run-id``), once the run loop knows it.
    """

    def __init__(self, plugin: str, at: float, agent: int, vertex: int, what: str, run: str = "") -> None:
        self.plugin, self.at, self.agent, self.vertex, self.what, self.run = (
            plugin,
            at,
            agent,
            vertex,
            what,
            run,
        )
        where = f"run {run}: " if run else ""
        super().__init__(f"{where}{plugin} at t = {at:g} s, agent {agent} at vertex {vertex}: {what}")

    def in_run(self, run: str) -> PluginError:
        """The same error, saying which run it stopped."""
        return PluginError(self.plugin, self.at, self.agent, self.vertex, self.what, run)


def read_text(path: Path, label: str | None = None) -> str:
    """A UTF-8 text file's contents, or an :class:`InputError` naming it (unreadable, or not text).

    Args:
        path: The file.
        label: How the file is named in the message (default: the path).
    """
    name = label or str(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise InputError([Problem(name, "", f"cannot read: {exc.strerror or exc}")]) from None
    if b"\0" in data[:8192]:
        raise InputError([Problem(name, "", "a binary file: expected UTF-8 text")])
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(
            [
                Problem(
                    name,
                    "",
                    f"not UTF-8 text (byte {data[exc.start]:#04x} at offset {exc.start}): expected UTF-8",
                )
            ]
        ) from None
