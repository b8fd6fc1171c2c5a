"""Every case of the malformed-input corpus: its exit status, one error line naming it, no traceback,
and nothing half-written (no results, no temporary files) — through the patrol-sumo command line."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

from malformed_corpus import CASES, GRID_TOML, Case
from patrol_sumo.cli.main import main


def test_the_corpus_is_large_and_names_are_unique() -> None:
    assert len(CASES) >= 60
    assert len({c.name for c in CASES}) == len(CASES)


def every_file(folder: Path) -> set[Path]:
    """What a command may not leave behind: every path but Python's bytecode of a plug-in it imported."""
    return {p for p in folder.rglob("*") if "__pycache__" not in p.parts}


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.name)
def test_malformed_input_is_one_clear_line(
    case: Case, tmp_path: Path, capfd: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    files = {"scenario.toml": GRID_TOML} | case.files if case.args[0] != "sweep" else case.files
    if case.args[0] == "sweep":
        (tmp_path / "grid").mkdir()
        (tmp_path / "grid" / "scenario.toml").write_text(GRID_TOML)
        files = {"sweep.toml": files["sweep.toml"]}
        head = files["sweep.toml"]
        if isinstance(head, str):
            files["sweep.toml"] = head.replace('name = "s"\n', 'name = "s"\nscenarios = ["grid"]\n', 1)
    for name, body in files.items():
        target = tmp_path / name
        target.write_bytes(body) if isinstance(body, bytes) else target.write_text(body, encoding="utf-8")
    if case.prepare is not None:
        case.prepare(tmp_path)
    before = every_file(tmp_path)
    args = [a.replace("{dir}", str(tmp_path)) for a in case.args]
    args += [x for s in case.sets for x in ("--set", s)]
    status = _exit_status(args)  # argparse exits through SystemExit
    out = capfd.readouterr()
    lines = [ln for ln in out.err.splitlines() if ln.strip()]
    assert status == case.status, out.err
    assert "Traceback" not in out.err and len(lines) == 1, out.err
    assert lines[0].startswith("error: ") and case.expect in lines[0], lines[0]
    assert every_file(tmp_path) == before, "something was left behind"
    assert not any(p.name.endswith((".tmp", ".old")) for p in every_file(tmp_path))


def _exit_status(args: list[str]) -> int:
    # argparse exits through SystemExit
    try:
        return main(args)
    except SystemExit as exc:
        return int(exc.code or 0)


def test_a_run_that_starts_sumo_after_a_fault_still_works(tmp_path: Path) -> None:
    # SUMO refusing its options must not leave libsumo half-open for the next run in the process
    (tmp_path / "scenario.toml").write_text(GRID_TOML)
    assert main(["run", str(tmp_path), "--no-progress", "--set", 'sumo.extra_args=["--bogus"]']) == 2
    assert (
        main(["run", str(tmp_path), "--no-progress", "--duration", "20", "--output", str(tmp_path / "o")])
        == 0
    )
    assert os.listdir(tmp_path / "o" / "case") and sys.platform


def test_results_are_readable_by_others(tmp_path: Path) -> None:
    (tmp_path / "scenario.toml").write_text(GRID_TOML)
    old = os.umask(0o022)
    try:
        assert (
            main(["run", str(tmp_path), "--no-progress", "--duration", "20", "--output", str(tmp_path / "o")])
            == 0
        )
    finally:
        os.umask(old)
    run = next((tmp_path / "o" / "case").iterdir())
    assert run.stat().st_mode & 0o777 == 0o755
    assert {f.stat().st_mode & 0o777 for f in run.iterdir()} == {0o644}


@pytest.mark.parametrize(
    ("code", "said"),
    [
        (28, "no space left on the device"),
        (30, "read-only file system"),
        (13, "permission denied (read-only?)"),
    ],
)
def test_a_full_or_read_only_disk_is_one_line_with_exit_1(
    code: int, said: str, tmp_path: Path, capfd: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # root ignores permissions and no test may fill a disk: the OS error is raised where results are written
    import errno

    import patrol_sumo.run.results as results

    assert code in (errno.ENOSPC, errno.EROFS, errno.EACCES)
    (tmp_path / "scenario.toml").write_text(GRID_TOML)
    target = tmp_path / "o"

    def refuse(path: Path):  # type: ignore[no-untyped-def]
        raise OSError(code, os.strerror(code), str(path))

    monkeypatch.setattr(results, "atomic_directory", refuse)
    assert main(["run", str(tmp_path), "--no-progress", "--duration", "20", "--output", str(target)]) == 1
    err = capfd.readouterr().err.strip().splitlines()
    assert (
        len(err) == 1 and err[0] == f"error: {target / 'case'}/{err[0].split('/')[-1].split(':')[0]}: {said}"
    )
    assert not target.exists() or not any(target.rglob("*.json"))


def test_a_full_disk_names_the_folder_being_written(tmp_path: Path) -> None:
    # pyarrow's writers raise ENOSPC without a file name; the atomic writers name the destination
    import errno

    from patrol_sumo.atomic import atomic_directory, atomic_path
    from patrol_sumo.cli.main import _os_error

    for target, writer in ((tmp_path / "run", atomic_directory), (tmp_path / "t.csv", atomic_path)):
        with pytest.raises(OSError) as caught, writer(target):
            raise OSError(errno.ENOSPC, "No space left on device")
        assert _os_error(caught.value) == f"{target}: no space left on the device"
        assert not target.exists() and not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


@pytest.mark.slow
def test_output_piped_into_head_stops_quietly() -> None:
    # a BrokenPipeError is an OSError: it must not be reported as a file-system fault
    import subprocess

    repo = Path(__file__).resolve().parents[1]
    cli = Path(sys.executable).with_name("patrol-sumo")
    sweep = repo / "scenarios" / "synthetic" / "learning"  # 720 runs: more than a pipe's buffer
    command = f"'{cli}' sweep '{sweep}' --dry-run | head -1"
    done = subprocess.run(command, shell=True, capture_output=True, text=True, check=False)
    assert done.stdout.count("\n") == 1 and "start_set=1" in done.stdout
    assert done.stderr == "", done.stderr
