"""Errors that reach the user as one clear line each."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass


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
