"""The search over team sizes: doubling until the target is met, bisection, the neighbour below confirmed.

The search is pure bookkeeping: it asks for ``(size, replications)`` and is told each run's metric,
so it can be read, and tested, without SUMO. A size is first run with a few replications; where
that already decides it (its bound clearly passes, or even its optimistic bound fails) it is not
run further. The answer and the size below it always get every replication, so the answer's
figures are over all of them. The metric is noisy and need not fall with the team everywhere: a
failing size that did worse than a smaller one does not rule out the sizes below it, so the
bisection searches them too.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

from patrol_sumo.planning.target import Bound, Target, bound

#: Replications a size is first run with (all of them when fewer are asked for).
FIRST_REPLICATIONS = 3


class Verdict(Enum):
    """What a size's replications so far say of the target."""

    MET = "met"
    NOT_MET = "not met"
    CLEARLY_MET = "clearly met"
    CLEARLY_NOT_MET = "clearly not met"
    OPEN = "open"

    @property
    def met(self) -> bool | None:
        """True or False once decided; ``None`` while more replications are needed."""
        if self is Verdict.OPEN:
            return None
        return self in (Verdict.MET, Verdict.CLEARLY_MET)


@dataclass
class TeamSearch:
    """The smallest team size in ``lo..hi`` whose confidence bound meets ``target``.

    Args:
        target: What must be met.
        lo: Smallest size to consider.
        hi: Largest size to consider.
        replications: Replications of a decided size (at least 2: a bound needs a spread).
        confidence: One-sided confidence of the bound.
        first: Replications a size is first run with.

    Attributes:
        values: Each size's metric per replication so far (replication 1 first).
        tried: The sizes in the order they were first run.
    """

    target: Target
    lo: int
    hi: int
    replications: int
    confidence: float
    first: int = FIRST_REPLICATIONS
    values: dict[int, list[float]] = field(default_factory=dict)
    tried: list[int] = field(default_factory=list)

    def __post_init__(self) -> None:
        if not 1 <= self.lo <= self.hi:
            raise ValueError(f"expected 1 <= lo <= hi, got {self.lo}..{self.hi}")
        if self.replications < 2:
            raise ValueError("a bound needs at least 2 replications")
        self.first = max(2, min(self.first, self.replications))

    def record(self, size: int, values: list[float]) -> None:
        """The metric of ``size``'s replications 1..len(values)."""
        if size not in self.values:
            self.tried.append(size)
        self.values[size] = list(values)

    def bound(self, size: int) -> Bound:
        """The bound of ``size``'s replications so far, within the metric's range.

        Every metric is at least 0 and a share at most 1, so a bound past that is clipped to it
        (the true mean is inside: the clipped bound covers it as often).
        """
        b = bound(self.values[size], self.confidence)
        top = 1.0 if self.target.higher_is_better else b.high
        return Bound(b.n, b.mean, min(max(b.low, 0.0), top), min(b.high, top))

    def judged_by(self, b: Bound) -> float:
        """The side of a bound the target is judged by (upper for a ceiling, lower for a floor)."""
        return b.low if self.target.higher_is_better else b.high

    def verdict(self, size: int) -> Verdict:
        """What ``size``'s replications so far say."""
        b = self.bound(size)
        pessimistic = self.judged_by(b)
        if b.n >= self.replications:
            return Verdict.MET if self.target.met_by(pessimistic) else Verdict.NOT_MET
        optimistic = b.high if self.target.higher_is_better else b.low
        if self.target.met_by(pessimistic):
            return Verdict.CLEARLY_MET
        if not self.target.met_by(optimistic):
            return Verdict.CLEARLY_NOT_MET
        return Verdict.OPEN

    def request(self) -> tuple[int, int] | None:
        """The next ``(size, replications)`` to run, or ``None`` when the search is over."""
        verdicts = {s: self.verdict(s) for s in self.values}
        for s, v in verdicts.items():
            if v is Verdict.OPEN:
                return s, self.replications
        met = sorted(s for s, v in verdicts.items() if v.met)
        failed = [s for s, v in verdicts.items() if v.met is False]
        if not met:
            if not failed:
                return self.lo, self.first
            top = max(failed)
            return None if top >= self.hi else (min(2 * top, self.hi), self.first)
        best = met[0]
        below = max((s for s in failed if s < best and self._falling_to(s)), default=self.lo - 1)
        untried = [s for s in range(below + 1, best) if s not in self.values]
        if untried:  # bisect: the untried size nearest the middle
            middle = (below + best) / 2
            return min(untried, key=lambda s: (abs(s - middle), s)), self.first
        for s in (best, below):  # the answer and its neighbour below, with every replication
            if s >= self.lo and len(self.values[s]) < self.replications:
                return s, self.replications
        return None

    def _falling_to(self, size: int) -> bool:
        """Whether no smaller size tried did better than ``size``.

        Only then does its failing bound the sizes below it: a size that does worse than a smaller one
        is noise or a real rise, and the sizes between them are searched too.
        """
        sign = -1.0 if self.target.higher_is_better else 1.0
        mean = sign * self.bound(size).mean
        return not any(sign * self.bound(s).mean < mean for s in self.values if s < size)

    @property
    def answer(self) -> int | None:
        """The smallest size met, once the search is over (``None``: none in the range, or not over)."""
        if self.request() is not None:
            return None
        met = [s for s in self.values if self.verdict(s).met]
        return min(met) if met else None

    @property
    def runs(self) -> int:
        """Runs the search has used."""
        return sum(len(v) for v in self.values.values())

    def best(self) -> tuple[int, Bound] | None:
        """The size with the best judged bound, and that bound (for a target no size meets)."""
        if not self.values:
            return None
        sign = -1.0 if self.target.higher_is_better else 1.0
        size = min(self.values, key=lambda s: (sign * self.judged_by(self.bound(s)), s))
        return size, self.bound(size)
