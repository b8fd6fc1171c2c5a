"""One switch between libsumo (in-process, fast) and traci (socket; needed for sumo-gui).

Both expose the same domain API (``conn.simulation``, ``conn.vehicle``, …), so the world code is
the same for either; only starting and closing differ.
"""

from __future__ import annotations

import contextlib
import io
import logging
import os
import subprocess
import sys
import tempfile
from collections.abc import Callable, Iterator
from typing import Any

from patrol_sumo.errors import SimulationError

log = logging.getLogger("patrol_sumo.world.connection")

BACKENDS = ("libsumo", "traci")


class SumoStartError(SimulationError):
    """SUMO refused to start; ``said`` holds what it printed (its ``Error:`` lines).

    Attributes:
        reason: The exception's text.
        said: SUMO's own messages.
    """

    def __init__(self, reason: str, said: str) -> None:
        self.reason, self.said = reason, said
        first = next((ln.strip() for ln in said.splitlines() if ln.strip()), "")
        detail = f"{first} {reason}".strip() if first and first not in reason else reason
        super().__init__(f"SUMO did not start: {detail}")


@contextlib.contextmanager
def _captured_stderr() -> Iterator[Callable[[], str]]:
    """Send file descriptor 2 (where SUMO's C++ core prints) to a temporary file for the block."""
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        os.dup2(tmp.fileno(), 2)
        text: list[str] = []
        try:
            yield lambda: "".join(text)
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            text.append(tmp.read().decode("utf-8", "replace"))


_libsumo_running = False  # libsumo holds one simulation per process; a second start would replace it


def _fatal(backend: str) -> type[BaseException]:
    """The exception a backend raises when SUMO has gone away."""
    if backend == "traci":
        import traci.exceptions

        gone: type[BaseException] = traci.exceptions.FatalTraCIError
        return gone
    import libsumo

    fatal: type[BaseException] = libsumo.FatalTraCIError
    return fatal


class SumoConnection:
    """A started SUMO simulation reached through libsumo or traci.

    Attributes:
        api: The object carrying the domains: the ``libsumo`` module or a traci ``Connection``.
        backend: ``"libsumo"`` or ``"traci"``.
    """

    def __init__(
        self, api: Any, backend: str, proc: subprocess.Popen[bytes] | None = None, stderr: Any = None
    ) -> None:
        self.api = api
        self.backend = backend
        self._proc = proc
        self._stderr = stderr  # traci: where the SUMO process writes its errors
        self._closed = False
        self._speed_setter: Any = None
        #: The exceptions that mean SUMO is gone (crashed, killed, its window closed).
        self.gone: tuple[type[BaseException], ...] = (_fatal(backend),)

    @property
    def constants(self) -> Any:
        """The backend's module of TraCI constants (``VAR_TIME``, …): libsumo's or traci's."""
        if self.backend == "libsumo":
            from libsumo import constants
        else:
            import traci.constants as constants
        return constants

    def said(self) -> str:
        """What the SUMO process wrote to its standard error (traci), its last line first; "" if nothing."""
        lines = [ln.strip() for ln in self.stderr_text().splitlines() if ln.strip()]
        return " ".join(reversed(lines[-2:]))

    def stderr_text(self) -> str:
        """Everything the SUMO process wrote to its standard error so far (traci); "" under libsumo."""
        if self._stderr is None or self._stderr.closed:
            return ""
        self._stderr.seek(0)
        return str(self._stderr.read().decode("utf-8", "replace"))

    @classmethod
    def open(cls, cmd: list[str], backend: str) -> SumoConnection:
        """Start SUMO with ``cmd`` (binary first) through ``backend``.

        Raises:
            SimulationError: If SUMO does not start, or a libsumo simulation is already running.
        """
        global _libsumo_running
        if backend == "libsumo":
            if _libsumo_running:
                raise SimulationError("a libsumo simulation is already running in this process")
            import libsumo

            with _captured_stderr() as said:
                try:
                    libsumo.start(cmd)
                except Exception as exc:  # libsumo raises its own TraCIException / FatalTraCIError
                    failure: Exception | None = exc
                else:
                    failure = None
            if failure is not None:
                raise SumoStartError(str(failure), said())
            replay = said()
            if replay:  # SUMO's warnings at start-up, shown as SUMO would have shown them
                sys.stderr.write(replay)
            _libsumo_running = True
            return cls(libsumo, backend)
        if backend == "traci":
            import sumolib
            import traci

            port = sumolib.miscutils.getFreeSocketPort()
            stderr = tempfile.TemporaryFile()  # noqa: SIM115 (SUMO's complaints; the connection closes it)
            proc = subprocess.Popen(
                [*cmd, "--remote-port", str(port)], stdout=subprocess.DEVNULL, stderr=stderr
            )
            label = f"patrol-sumo-{port}"
            try:
                # traci prints every connection retry; a short retry interval avoids its 1 s start-up sleep
                with contextlib.redirect_stdout(io.StringIO()):
                    traci.connect(port, proc=proc, waitBetweenRetries=0.01, numRetries=1000, label=label)
                conn = traci.getConnection(label)
            except Exception as exc:
                proc.kill()
                proc.wait()
                stderr.seek(0)
                complaint = stderr.read().decode("utf-8", "replace")
                stderr.close()
                raise SumoStartError(str(exc), complaint) from None
            return cls(conn, backend, proc, stderr)
        raise ValueError(f"backend must be one of {BACKENDS}")

    def edge_speed_setter(self) -> Any:
        """``f(edge_id, speed)`` setting a road's maximum speed, as cheap a call as the backend has.

        libsumo's own function without its Python wrapper (a third of the cost of an edit, and a
        profile edits hundreds of roads per step); traci's ``edge.setMaxSpeed`` otherwise.
        """
        if self._speed_setter is None:
            raw = getattr(getattr(self.api, "_libsumo", None), "edge_setMaxSpeed", None)
            self._speed_setter = (
                raw if self.backend == "libsumo" and raw is not None else self.api.edge.setMaxSpeed
            )
        return self._speed_setter

    def close(self) -> None:
        """Close the simulation; idempotent, and never raises on an already-dead SUMO."""
        global _libsumo_running
        if self._closed:
            return
        self._closed = True
        try:
            self.api.close()
        except Exception as exc:  # SUMO may already be gone (crash, user closed the GUI)
            log.debug("closing SUMO: %s", exc)
        finally:
            if self.backend == "libsumo":
                _libsumo_running = False
            if self._proc is not None:
                try:
                    self._proc.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    self._proc.kill()
            if self._stderr is not None:
                self._stderr.close()
