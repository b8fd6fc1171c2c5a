"""The example scenarios and studies shipped with the package (``patrol-sumo examples`` and ``example``).

They live in ``patrol_sumo/examples/`` (a repository checkout reaches the same folder as
``scenarios/``). An example is any folder there holding a ``scenario.toml`` or a ``sweep.toml``,
named by its path (``synthetic/grid``, ``bristol/roads-peak``) or, where unique, its last part.
"""

from __future__ import annotations

import shutil
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from patrol_sumo.errors import InputError, Problem

#: The scenario ``patrol-sumo run`` runs without a folder.
DEFAULT_EXAMPLE = "synthetic/grid"


def examples_root() -> Path:
    """The folder of the shipped examples."""
    return Path(__file__).resolve().parent / "examples"


@dataclass(frozen=True)
class Example:
    """One shipped scenario or study.

    Attributes:
        name: Its path under the examples (``bristol/roads-peak``).
        folder: Where it is installed.
        kind: ``scenario``, ``sweep`` or ``scenario + sweep``.
        description: Its one line (the scenario's ``description``, else the file's first comment).
        needs_group: Whether it reads files beside it (``../roads``): it is copied with its group.
    """

    name: str
    folder: Path
    kind: str
    description: str
    needs_group: bool


def _first_comment(text: str, width: int = 100) -> str:
    """The first sentence of the file's opening comment, cut to ``width`` characters."""
    lines = []
    for line in text.splitlines():
        if not line.startswith("#") or not line.lstrip("#").strip():
            break
        lines.append(line.lstrip("#").strip())
    sentence = " ".join(lines).split(". ", 1)[0].split(": ", 1)[0].rstrip(".")
    return sentence if len(sentence) <= width else sentence[: width - 1].rstrip() + "…"


def _reaches_out(value: Any) -> bool:
    """Whether a TOML value names a file outside its folder (``../x``)."""
    if isinstance(value, str):
        return value.startswith("..") or "/../" in value
    if isinstance(value, dict):
        return any(_reaches_out(v) for v in value.values())
    if isinstance(value, list):
        return any(_reaches_out(v) for v in value)
    return False


def list_examples(root: Path | None = None) -> list[Example]:
    """Every shipped example, sorted by name."""
    root = root or examples_root()
    folders = sorted({p.parent for pattern in ("scenario.toml", "sweep.toml") for p in root.rglob(pattern)})
    out = []
    for folder in folders:
        files = [f for f in ("scenario.toml", "sweep.toml") if (folder / f).is_file()]
        texts = {f: (folder / f).read_text(encoding="utf-8") for f in files}
        docs = {f: tomllib.loads(t) for f, t in texts.items()}
        description = docs.get("scenario.toml", {}).get("scenario", {}).get("description", "")
        if not description:
            description = _first_comment(texts[files[0]])
        out.append(
            Example(
                name=folder.relative_to(root).as_posix(),
                folder=folder,
                kind=" + ".join(f.removesuffix(".toml") for f in files),
                description=description,
                needs_group=any(_reaches_out(d) for d in docs.values()),
            )
        )
    return out


def find_example(name: str, root: Path | None = None) -> Example:
    """The example called ``name`` (its path, or the last part of it where that is unique).

    Raises:
        InputError: An unknown or ambiguous name, listing the examples.
    """
    examples = list_examples(root)
    exact = [e for e in examples if e.name == name.strip("/")]
    matches = exact or [e for e in examples if e.name.rsplit("/", 1)[-1] == name]
    if len(matches) > 1:  # "grid" is synthetic/grid, not a study's own copy of it deeper down
        shallow = [e for e in matches if e.name.count("/") <= 1]
        matches = shallow if len(shallow) == 1 else matches
    if len(matches) == 1:
        return matches[0]
    names = ", ".join(e.name for e in (matches or examples))
    what = "is more than one example" if matches else "is not an example"
    raise InputError([Problem("example", name, f"{what}: expected one of {names} (patrol-sumo examples)")])


def copy_example(name: str, dest: Path | None = None, root: Path | None = None) -> tuple[Path, Path]:
    """Copy an example into ``dest`` to edit (default: a folder named after it, here).

    An example that reads files beside it (Bristol's scenarios share their roads and POIs) is
    copied with its whole group (``bristol/``), so its relative paths still hold.

    Returns:
        The folder written, and the example's scenario (or sweep) folder inside it.

    Raises:
        InputError: An unknown name, or a ``dest`` that already exists.
    """
    ex = find_example(name, root)
    root = root or examples_root()
    source = root / ex.name.split("/", 1)[0] if ex.needs_group else ex.folder
    target = Path(dest) if dest is not None else Path(source.name)
    if target.exists():
        raise InputError(
            [Problem(str(target), "", "already exists: give a new folder to copy the example into")]
        )
    partial = target.with_name(f".{target.name}.tmp")
    shutil.rmtree(partial, ignore_errors=True)
    shutil.copytree(source, partial, ignore=shutil.ignore_patterns("__pycache__"))
    partial.rename(target)  # whole or not at all
    inside = target / ex.folder.relative_to(source) if ex.needs_group else target
    return target, inside
