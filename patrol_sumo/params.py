"""Typed parameter blocks: a TOML table (or a plain dict) checked against a frozen dataclass.

One mechanism validates every table of a scenario: its sections, and the parameters of
strategies, beliefs and dynamics sources. A dataclass declares each field's type and default, and
may declare its domain next to the type with ``Annotated[float, Range(gt=0)]``; paths are typed
:class:`~pathlib.Path` and resolved against the scenario folder (and must be files), unless marked
``Annotated[Path, OUTPUT]``. Unknown keys, wrong types, values outside their domain and missing
files are problems, each naming its key; nothing is silently ignored.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import types
import typing
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from patrol_sumo.errors import Problem

P = TypeVar("P")


@dataclasses.dataclass(frozen=True)
class NoParams:
    """A parameter block with no parameters."""


@dataclass(frozen=True)
class Range:
    """The domain of a number: bounds (open ``gt``/``lt`` or closed ``ge``/``le``), finite unless said.

    Attributes:
        gt: Lower bound, excluded.
        ge: Lower bound, included.
        lt: Upper bound, excluded.
        le: Upper bound, included.
        finite: Reject ``inf`` and ``nan``.
        what: How to say it in messages (default: from the bounds).
    """

    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    finite: bool = True
    what: str = ""

    def ok(self, value: float) -> bool:
        """Whether ``value`` is in the domain."""
        if math.isnan(value) or (self.finite and math.isinf(value)):
            return False
        return not (
            (self.gt is not None and not value > self.gt)
            or (self.ge is not None and not value >= self.ge)
            or (self.lt is not None and not value < self.lt)
            or (self.le is not None and not value <= self.le)
        )

    def describe(self, kind: str = "a number") -> str:
        """``"a positive number"``, ``"an integer >= 1"``, ``"a number in [0, 1]"``, ..."""
        if self.what:
            return self.what
        low = (f"({self.gt:g}" if self.gt is not None else None) or (
            f"[{self.ge:g}" if self.ge is not None else None
        )
        high = (f"{self.lt:g})" if self.lt is not None else None) or (
            f"{self.le:g}]" if self.le is not None else None
        )
        if low and high:
            return f"{kind} in {low}, {high}"
        if self.gt == 0 and not high:
            return "a positive " + kind.removeprefix("a ").removeprefix("an ")
        if low:
            return f"{kind} {'>' if self.gt is not None else '>='} {low[1:]}"
        if high:
            return f"{kind} {'<' if self.lt is not None else '<='} {high[:-1]}"
        return f"a finite {kind.removeprefix('a ').removeprefix('an ')}" if self.finite else kind


@dataclass(frozen=True)
class Described:
    """How a field's expected value is said in messages, where the type alone says it badly.

    Attributes:
        text: E.g. ``"a list of vertex ids"``.
    """

    text: str


@dataclass(frozen=True)
class _Output:
    """Marks a path that is written, not read: resolved by the user's working directory, not checked."""


#: ``Annotated[Path, OUTPUT]``: a path a run writes to (not checked for existence).
OUTPUT = _Output()

#: Number domains used throughout.
POSITIVE = Range(gt=0)
FINITE = Range()
NON_NEGATIVE = Range(ge=0)
FRACTION = Range(ge=0, le=1)


@dataclass(frozen=True)
class Rules:
    """How a table is read.

    Attributes:
        file: File name for problems.
        key: Dotted key of the table (``"strategy.params"``).
        folder: Where relative paths start; ``None`` for the working directory.
        unknown: Message for an unknown key: ``"parameter"`` (``unknown parameter 'x' (known: …)``) or
            ``"key"`` (``unknown key 'x' (allowed: …)``).
        aliases: Table key -> field name, where they differ.
        extra_keys: Keys of the table that belong to someone else (allowed, not read).
    """

    file: str
    key: str
    folder: Path | None = None
    unknown: str = "parameter"
    aliases: dict[str, str] = dataclasses.field(default_factory=dict)
    extra_keys: frozenset[str] = frozenset()


def _strip(hint: Any) -> tuple[Any, list[Any]]:
    """``Annotated[T, m...]`` -> ``(T, [m...])``."""
    if typing.get_origin(hint) is typing.Annotated:
        base, *meta = typing.get_args(hint)
        return base, meta
    return hint, []


def _type_ok(value: Any, hint: Any) -> bool:
    hint, _ = _strip(hint)
    origin = typing.get_origin(hint)
    if hint is float:
        return isinstance(value, int | float) and not isinstance(value, bool)
    if hint is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if hint is bool or hint is str:
        return isinstance(value, hint)
    if hint is Path:
        return isinstance(value, str | Path) and str(value) != ""
    if origin is typing.Literal:
        return value in typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        return any(_type_ok(value, arg) for arg in typing.get_args(hint))
    if hint is type(None):
        return value is None
    if origin is tuple:
        args = typing.get_args(hint)
        if not isinstance(value, list | tuple):
            return False
        if len(args) == 2 and args[1] is Ellipsis:
            return all(_type_ok(x, args[0]) for x in value)
        return len(value) == len(args) and all(_type_ok(x, a) for x, a in zip(value, args, strict=True))
    return True


def describe_type(hint: Any, optional_note: bool = True) -> str:
    """A short description of a type hint (with its domain) for messages and catalogues.

    Args:
        hint: The type hint.
        optional_note: Say ", optional" for a field that may be left out (catalogues do; error
            messages about a value that was given do not).
    """
    hint, meta = _strip(hint)
    said = next((m for m in meta if isinstance(m, Described)), None)
    if said is not None:
        return said.text
    domain = next((m for m in meta if isinstance(m, Range)), None)
    origin = typing.get_origin(hint)
    if domain is not None and hint in (int, float):
        return domain.describe("an integer" if hint is int else "a number")
    if origin is typing.Literal:
        return "one of " + ", ".join(repr(a) for a in typing.get_args(hint))
    if origin is tuple:
        args = typing.get_args(hint)
        if len(args) == 2 and args[1] is Ellipsis:
            return f"a list of {_plural(describe_type(args[0]))}"
        return f"[{', '.join(describe_type(a) for a in args)}]"
    if origin in (typing.Union, types.UnionType):
        # TOML has no null: an optional parameter is one you may leave out
        args = typing.get_args(hint)
        kinds = [describe_type(_annotate(a, meta), optional_note) for a in args if a is not type(None)]
        return " or ".join(kinds) + (", optional" if type(None) in args and optional_note else "")
    if hint is Path:
        return "a path"
    names = {float: "a number", int: "an integer", bool: "true or false", str: "a string"}
    return names.get(hint, str(hint))


def _plural(what: str) -> str:
    """``"an integer >= 1"`` -> ``"integers >= 1"``, ``"a positive number"`` -> ``"positive numbers"``."""
    words = what.split(" ")
    if words[0] not in ("a", "an"):
        return what
    words = words[1:]
    for i, w in enumerate(words):
        if w in ("integer", "number", "string", "path"):
            words[i] = w + "s"
            break
    return " ".join(words)


def _annotate(hint: Any, meta: list[Any]) -> Any:
    return typing.Annotated[hint, *meta] if meta and hint in (int, float) else hint


def _domain_ok(value: Any, hint: Any) -> bool:
    """Whether ``value`` (of the right type) is inside every domain declared on ``hint``."""
    hint, meta = _strip(hint)
    number = isinstance(value, int | float) and not isinstance(value, bool)
    if number and any(isinstance(m, Range) and not m.ok(float(value)) for m in meta):
        return False
    if typing.get_origin(hint) is tuple and isinstance(value, list | tuple):
        args = typing.get_args(hint)
        inner = [args[0]] * len(value) if len(args) == 2 and args[1] is Ellipsis else list(args)
        return all(_domain_ok(x, a) for x, a in zip(value, inner, strict=False))
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        fitting = [a for a in typing.get_args(hint) if _type_ok(value, a)]
        return any(_domain_ok(value, _annotate(a, meta)) for a in fitting)
    return True


def _path_fields(hint: Any) -> tuple[bool, bool]:
    """``(is a path or list of paths, is an output path)`` for a field's hint."""
    base, meta = _strip(hint)
    output = any(isinstance(m, _Output) for m in meta)
    if base is Path:
        return True, output
    if typing.get_origin(base) is tuple and typing.get_args(base)[:1] == (Path,):
        return True, output
    if typing.get_origin(base) in (typing.Union, types.UnionType) and Path in typing.get_args(base):
        return True, output
    return False, output


def _resolve(value: Any, hint: Any, rules: Rules, key: str, problems: list[Problem]) -> Any:
    """Paths as absolute, checked files (an output path as given); other values unchanged."""
    is_path, output = _path_fields(hint)
    if not is_path:
        return _tuples(value)
    if isinstance(value, list | tuple):
        out = [_resolve(v, Path, rules, f"{key}.{i}", problems) for i, v in enumerate(value)]
        return tuple(o for o in out if o is not None)
    if not isinstance(value, str | Path):  # a literal choice beside the path (edges = "delaunay")
        return value
    base, _ = _strip(hint)
    if typing.get_origin(base) in (typing.Union, types.UnionType):
        literals = [a for a in typing.get_args(base) if typing.get_origin(a) is typing.Literal]
        if any(value in typing.get_args(lit) for lit in literals):
            return value
    if output:
        return Path(value)
    raw = Path(value).expanduser()
    path = (raw if raw.is_absolute() or rules.folder is None else rules.folder / raw).resolve()
    if not path.is_file():
        problems.append(Problem(rules.file, key, f"file not found: {value} (looked for {path})"))
        return None
    return path


def build_params(
    cls: type[P],
    raw: Any,
    file: str,
    key: str,
    folder: Path | None = None,
    rules: Rules | None = None,
    partial: bool = False,
) -> tuple[P | None, list[Problem]]:
    """Check ``raw`` against dataclass ``cls`` and build it.

    Args:
        cls: A dataclass; fields without a default are required.
        raw: The table (a dict), or ``None`` for all defaults.
        file: File name for problems.
        key: Dotted key of the table for problems.
        folder: Where relative paths start.
        rules: More reading rules (``file``, ``key`` and ``folder`` are taken from it if given).
        partial: With problems, still build from the good values (defaults for the rest) where
            possible, so that later checks can look at the rest of the document.

    Returns:
        The parameters (``None`` if there were problems, unless ``partial``) and the problems.
    """
    rules = rules or Rules(file, key, folder)
    file, key = rules.file, rules.key
    if raw is None:
        raw = {}
    if not isinstance(raw, dict):
        what = "a table of parameters" if key.endswith("params") else "a table"
        return None, [Problem(file, key, f"expected {what}")]
    hints, fields = _schema(cls)  # type: ignore[arg-type]
    reverse = {name: alias for alias, name in rules.aliases.items()}
    table_keys = {reverse.get(f, f): f for f in fields}  # table key -> field
    problems: list[Problem] = []
    values: dict[str, Any] = {}
    for name, value in raw.items():
        dotted = f"{key}.{name}" if key else name
        if name in rules.extra_keys:
            continue
        if name not in table_keys:
            shown = sorted({*table_keys, *rules.extra_keys})
            if rules.unknown == "key":
                problems.append(Problem(file, dotted, f"unknown key {name!r} (allowed: {', '.join(shown)})"))
            else:  # the key's name said in the message too: a sweep reports the problem at its factor
                known = ", ".join(sorted(table_keys)) or "none"
                problems.append(Problem(file, dotted, f"unknown parameter {name!r} (known: {known})"))
            continue
        field = table_keys[name]
        hint = hints[field]
        if not _type_ok(value, hint) or not _domain_ok(value, hint):
            problems.append(Problem(file, dotted, f"expected {describe_type(hint, False)}, got {value!r}"))
            continue
        resolved = _resolve(value, hint, rules, dotted, problems)
        if resolved is not None:
            values[field] = resolved
    wrong_defaults = _wrong_defaults(cls)  # type: ignore[arg-type]
    for name, f in fields.items():
        required = f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
        alias = reverse.get(name, name)
        if name in wrong_defaults and alias not in raw:  # the class's own default breaks its domain
            where, what = wrong_defaults[name]
            problems.append(Problem(where, f"{key}.{alias}" if key else alias, what))
        if required and alias not in raw:
            dotted = f"{key}.{alias}" if key else alias
            is_path = _path_fields(hints[name])[0]
            expected = "a path relative to the scenario folder" if is_path else describe_type(hints[name])
            problems.append(Problem(file, dotted, f"missing: expected {expected}"))
    if problems and not partial:
        return None, problems
    try:
        return cls(**values), problems
    except (TypeError, ValueError) as exc:
        # a check across fields may name the field first: "field: what is wrong"
        text = str(exc)
        head, sep, rest = text.partition(": ")
        where = f"{key}.{head}" if sep and head in fields else key
        return None, problems or [Problem(file, where, rest if where != key else text)]


def value_problems(instance: Any, file: str, key: str) -> list[Problem]:
    """Each field of the dataclass ``instance`` whose value is outside its declared type or domain.

    What :func:`build_params` checks in a table, for a dataclass built in code
    (``TeamSettings(size=0)``, ``SebsParams(g1=5)``).

    Args:
        instance: A parameter or section dataclass.
        file: File name for problems.
        key: Dotted key of its table (``"team"``, ``"strategy.params"``).
    """
    if not dataclasses.is_dataclass(instance) or isinstance(instance, type):
        return []
    hints, fields = _schema(type(instance))
    out = []
    for name in fields:
        value, hint = getattr(instance, name), hints[name]
        if not _type_ok(value, hint) or not _domain_ok(value, hint):
            out.append(
                Problem(file, f"{key}.{name}", f"expected {describe_type(hint, False)}, got {value!r}")
            )
    return out


@functools.cache
def _wrong_defaults(cls: Any) -> dict[str, tuple[str, str]]:
    """Fields whose default is outside their own declared type or domain: ``name -> (file, what)``.

    A plug-in's parameter class is checked like the values a user gives (once per class).
    """
    import inspect

    hints, fields = _schema(cls)
    out = {}
    for name, f in fields.items():
        if f.default is dataclasses.MISSING:
            continue
        hint = hints[name]
        if not _type_ok(f.default, hint) or not _domain_ok(f.default, hint):
            try:
                file = inspect.getsourcefile(cls) or cls.__module__
            except TypeError:
                file = cls.__module__
            what = (
                f"the default of {cls.__name__}.{name}, {f.default!r}, is not {describe_type(hint, False)}: "
                "its parameter class must declare a default inside its own domain"
            )
            out[name] = (file, what)
    return out


@functools.cache
def _schema(cls: type[Any]) -> tuple[dict[str, Any], dict[str, dataclasses.Field[Any]]]:
    """A dataclass's resolved type hints and fields (resolving hints is slow; sweeps read thousands)."""
    return typing.get_type_hints(cls, include_extras=True), {f.name: f for f in dataclasses.fields(cls)}


def _tuples(value: Any) -> Any:
    """TOML arrays as (nested) tuples, so parameter blocks stay immutable and hashable."""
    return tuple(_tuples(v) for v in value) if isinstance(value, list) else value
