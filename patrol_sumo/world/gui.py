"""What sumo-gui shows of a patrol, and screenshots of it.

The view is zoomed to the patrol area, vehicles are large enough to see with their agent id, every
patrol vertex is coloured by its current idleness, a text line gives the time and the mean idleness,
and slowed or closed roads are drawn in red.

Nothing here changes the simulation: it only adds POIs and polygons and sets colours and the view.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.clock import format_clock
from patrol_sumo.graph.patrol_graph import PatrolGraph

log = logging.getLogger("patrol_sumo.world.gui")

VIEW = "View #0"
#: The colour scale of a vertex's idleness: 0 -> green, half the scale -> yellow, the scale -> red.
SCALE_COLOURS = ((0.0, (0, 170, 0)), (0.5, (255, 210, 0)), (1.0, (220, 0, 0)))
#: Size on screen the vertices and the vehicles are drawn at (pixels), whatever the zoom.
TARGET_PIXELS = 28.0
VEHICLE_PIXELS = 48.0
WINDOW = (1280, 900)


@dataclass(frozen=True)
class GuiOptions:
    """How the live view looks.

    Attributes:
        delay_ms: sumo-gui's delay between steps (ms).
        start: Run at once; otherwise sumo-gui waits, paused, until the user presses play.
        idleness_scale: Idleness (s) at which a vertex is drawn fully red; ``None``: twice the time
            the team needs to cover the graph once (vertices × mean free-flow edge time / agents).
        refresh: Simulated seconds between colour updates.
        screenshot_at: Simulation times (s) at which to save a screenshot.
        screenshot_dir: Where the screenshots go (``screenshot_<t>.png``).
    """

    delay_ms: float = 100.0
    start: bool = False
    idleness_scale: float | None = None
    refresh: float = 5.0
    screenshot_at: tuple[float, ...] = ()
    screenshot_dir: Path | None = None


def idleness_colour(idleness: float, scale: float) -> tuple[int, int, int, int]:
    """RGBA of a vertex with ``idleness`` on the green-yellow-red scale that is red at ``scale``."""
    x = min(max(idleness / scale, 0.0), 1.0) if scale > 0 else 1.0
    for (x0, c0), (x1, c1) in zip(SCALE_COLOURS, SCALE_COLOURS[1:], strict=False):
        if x <= x1:
            w = (x - x0) / (x1 - x0)
            r, g, b = (round(a + w * (b_ - a)) for a, b_ in zip(c0, c1, strict=True))
            return (r, g, b, 255)
    return (*SCALE_COLOURS[-1][1], 255)


def default_scale(graph: PatrolGraph, free_flow: NDArray[np.float64], agents: int) -> float:
    """Twice the time the team needs to cover the graph once: 2 · V · mean edge time / agents."""
    times = free_flow[free_flow > 0]
    mean_edge = float(times.mean()) if times.size else 1.0
    return max(2.0 * graph.n * mean_edge / max(agents, 1), 1.0)


def view_settings(extent: float, vehicle_length: float, delay_ms: float) -> str:
    """A sumo-gui settings file: vehicles scaled to be seen at this zoom, their names and POI types shown."""
    metres_per_pixel = extent / WINDOW[0]
    exaggerate = min(max(VEHICLE_PIXELS * metres_per_pixel / max(vehicle_length, 0.1), 1.0), 200.0)
    return (
        "<viewsettings>\n"
        f'  <delay value="{delay_ms:g}"/>\n'
        '  <scheme name="patrol-sumo">\n'
        f'    <vehicles vehicleQuality="2" vehicle_minSize="1.00" vehicle_exaggeration="{exaggerate:.2f}" '
        'vehicleName_show="1" vehicleName_size="40.00" vehicleName_color="0,0,0" '
        'vehicleName_bgColor="255,255,255,200" vehicleName_constantSize="1"/>\n'
        '    <pois poiType_show="1" poiType_size="40.00" poiType_color="0,0,0" '
        'poiType_bgColor="255,255,255,200" poiType_constantSize="1"/>\n'
        "  </scheme>\n"
        "</viewsettings>\n"
    )


class GuiView:
    """Draws the patrol into a running sumo-gui (traci).

    Args:
        api: The traci connection.
        graph: The patrol graph (vertex positions in network metres).
        scale: Idleness (s) drawn fully red.
        options: The view's options.
        begin: SUMO's clock at the run's t = 0 (shown beside t when not 0).
    """

    def __init__(
        self, api: Any, graph: PatrolGraph, scale: float, options: GuiOptions, begin: float = 0.0
    ) -> None:
        self.api, self.graph, self.scale, self.options = api, graph, scale, options
        self.begin = begin  # SUMO's clock at t = 0
        self._highlighted: dict[str, tuple[tuple[str, ...], list[str]]] = {}  # key -> (roads, polygons)
        self._shots = sorted(options.screenshot_at)
        self.screenshots: list[Path] = []

    @staticmethod
    def area(graph: PatrolGraph) -> tuple[float, float, float, float]:
        """The patrol area with a margin: ``(xmin, ymin, xmax, ymax)``."""
        xy = graph.positions
        lo, hi = xy.min(axis=0), xy.max(axis=0)
        margin = max(float((hi - lo).max()) * 0.08, 2.0)
        return (lo[0] - margin, lo[1] - margin, hi[0] + margin, hi[1] + 2.5 * margin)

    def setup(self) -> None:
        """Zoom to the patrol area and add a POI per vertex and the text line."""
        xmin, ymin, xmax, ymax = self.area(self.graph)
        gui, poi = self.api.gui, self.api.poi
        gui.setSchema(VIEW, "patrol-sumo")
        gui.setBoundary(VIEW, xmin, ymin, xmax, ymax)
        size = max(xmax - xmin, ymax - ymin) * TARGET_PIXELS / WINDOW[0]
        for v in self.graph.vertices:
            x, y = self.graph.position(v)
            poi.add(f"vertex{v}", x, y, idleness_colour(0.0, self.scale), poiType=str(self.graph.label(v)),
                    layer=10, width=size, height=size)  # fmt: skip
        poi.add("status", xmin + 0.5 * size, ymax - 1.5 * size, (0, 0, 0, 0), poiType="", layer=11)
        self.show(0.0, np.zeros(self.graph.n))

    def show(self, t: float, idleness: NDArray[np.float64]) -> None:
        """Colour every vertex by its idleness at ``t`` and write the text line."""
        poi = self.api.poi
        for v, value in enumerate(idleness.tolist()):
            poi.setColor(f"vertex{v}", idleness_colour(value, self.scale))
        worst = float(idleness.max()) if len(idleness) else 0.0
        clock = f" ({format_clock(self.begin + t)})" if self.begin else ""
        poi.setType(
            "status",
            f"t = {t:.0f} s{clock}   mean idleness {float(idleness.mean()):.1f} s   max {worst:.0f} s   "
            f"(vertex colour: green 0 s, yellow {self.scale / 2:.0f} s, red >= {self.scale:.0f} s)",
        )

    def highlight(self, key: str, roads: Iterable[str]) -> None:
        """Draw ``roads`` in red under ``key`` (replacing what ``key`` showed before, if it differs)."""
        wanted = tuple(roads)
        if key in self._highlighted and self._highlighted[key][0] == wanted:
            return  # a profile edits speeds every step; the slowed roads rarely change
        self.clear(key)
        names = []
        for road in wanted:
            try:
                shape = self.api.lane.getShape(f"{road}_0")
                width = float(self.api.lane.getWidth(f"{road}_0"))
            except Exception:  # not a road of the network (a junction-internal id)
                continue
            name = f"highlight_{key}_{road}"
            self.api.polygon.add(name, list(shape), (230, 0, 0, 200), fill=False, layer=5, lineWidth=width)
            names.append(name)
        self._highlighted[key] = (wanted, names)

    def clear(self, key: str) -> None:
        """Remove what :meth:`highlight` drew under ``key``."""
        for name in self._highlighted.pop(key, ((), []))[1]:
            self.api.polygon.remove(name)

    def next_screenshot(self) -> float:
        """Time of the next screenshot due (``inf``: none)."""
        return self._shots[0] if self._shots else math.inf

    def take_due_screenshots(self, t: float) -> None:
        """Save the screenshots due by ``t`` (sumo-gui writes each when it next draws the view)."""
        folder = self.options.screenshot_dir or Path.cwd()
        while self._shots and self._shots[0] <= t + 1e-9:
            at = self._shots.pop(0)
            folder.mkdir(parents=True, exist_ok=True)
            path = folder / f"screenshot_{at:g}.png"
            self.api.gui.screenshot(VIEW, str(path))
            self.screenshots.append(path)
            log.info("screenshot at t=%g s: %s", t, path)


def slowed_roads(roads: Sequence[str], applied: NDArray[np.float64], base: NDArray[np.float64]) -> list[str]:
    """The roads driven at half their nominal speed or less (closures, blockages)."""
    return [r for r, a, b in zip(roads, applied.tolist(), base.tolist(), strict=True) if a <= 0.5 * b]
