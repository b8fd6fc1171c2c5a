"""Build a SUMO network for a patrol graph: a junction per vertex, a road per directed edge.

Plain XML goes through ``netconvert`` with options that keep short indoor edges at their exact
length and give every vertex a U-turn (``sumo-notes.md`` §1 and the indoor addendum). Built
networks are cached under a content hash, so a graph is converted once per machine.
"""

from __future__ import annotations

import hashlib
import logging
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from patrol_sumo.errors import SimulationError
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.sumo_env import default_cache_dir, sumo_binary, sumo_version

log = logging.getLogger("patrol_sumo.graph.sumo_net")

# fmt: off
NETCONVERT_OPTIONS = (
    "--no-turnarounds.geometry", "false",  # U-turns at degree-2 vertices too (grid corners)
    "--no-internal-links", "true",  # junctions add no length or turn-speed limits
    "--junctions.corner-detail", "0",
    "--default.junctions.radius", "0.1",  # so junction shapes do not eat short edges
    "--offset.disable-normalization", "true",  # network coordinates = patrol graph metres
    "--no-warnings", "true",
)
# fmt: on


def vertex_node_id(v: int) -> str:
    """SUMO node id of patrol vertex ``v``."""
    return f"v{v}"


def edge_id(u: int, v: int) -> str:
    """SUMO edge id of patrol edge ``(u, v)``."""
    return f"v{u}_v{v}"


@dataclass(frozen=True)
class RoadStyle:
    """How patrol edges look as SUMO roads.

    Attributes:
        speed: Lane speed limit in m/s (the nominal speed; dynamics scale it).
        width: Lane width in metres.
    """

    speed: float
    width: float


def plain_xml(graph: PatrolGraph, style: RoadStyle) -> tuple[str, str]:
    """The ``.nod.xml`` and ``.edg.xml`` texts for ``graph``."""
    nodes = ["<nodes>"]
    for v in graph.vertices:
        x, y = graph.position(v)
        nodes.append(f'  <node id="{vertex_node_id(v)}" x="{x:.6f}" y="{y:.6f}" type="priority"/>')
    nodes.append("</nodes>\n")
    edges = ["<edges>"]
    for u, v in graph.edges:
        edges.append(
            f'  <edge id="{edge_id(u, v)}" from="{vertex_node_id(u)}" to="{vertex_node_id(v)}" numLanes="1" '
            f'speed="{style.speed:.6f}" length="{graph.length(u, v):.6f}" width="{style.width:.3f}" '
            f'priority="1" spreadType="center" name={quoteattr(f"{graph.label(u)}->{graph.label(v)}")}/>'
        )
    edges.append("</edges>\n")
    return "\n".join(nodes), "\n".join(edges)


def netconvert_cached(
    nodes: str, edges: str, options: tuple[str, ...], name: str, label: str, cache_dir: Path | None = None
) -> Path:
    """Run netconvert on plain-XML nodes and edges once; later calls with the same input reuse it.

    The network is built in a temporary folder beside the cache entry and renamed into place, so
    concurrent builders (sweep workers) never see a half-written file.

    Args:
        nodes: ``.nod.xml`` text.
        edges: ``.edg.xml`` text.
        options: netconvert options.
        name: File name of the network (``patrol.net.xml``).
        label: What is being built, for messages.
        cache_dir: Cache root (:func:`default_cache_dir` if omitted).

    Raises:
        SimulationError: If netconvert fails.
    """
    key = hashlib.sha256("\0".join([nodes, edges, *options, sumo_version()]).encode()).hexdigest()[:20]
    root = (cache_dir or default_cache_dir()) / "nets"
    final = root / key
    net = final / name
    if net.exists():
        return net
    root.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{key}.", dir=root))
    try:
        (tmp / "in.nod.xml").write_text(nodes, encoding="utf-8")
        (tmp / "in.edg.xml").write_text(edges, encoding="utf-8")
        cmd = [str(sumo_binary("netconvert")), "-n", str(tmp / "in.nod.xml"), "-e", str(tmp / "in.edg.xml")]
        log.info("building SUMO network for %s", label)
        proc = subprocess.run(
            [*cmd, *options, "-o", str(tmp / name)], capture_output=True, text=True, check=False
        )
        if proc.returncode != 0:
            detail = (proc.stderr or proc.stdout).strip().splitlines()
            raise SimulationError(
                f"netconvert failed for {label}: {detail[-1] if detail else proc.returncode}"
            )
        (tmp / "in.nod.xml").unlink()
        (tmp / "in.edg.xml").unlink()
        try:
            os.replace(tmp, final)
        except OSError:  # another process built the same network first
            if not net.exists():
                raise
        return net
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)


def build_sumo_net(graph: PatrolGraph, style: RoadStyle, cache_dir: Path | None = None) -> Path:
    """Return a SUMO ``.net.xml`` for ``graph``, building it with netconvert if not cached.

    Args:
        graph: The patrol graph.
        style: Lane speed and width.
        cache_dir: Cache root; :func:`default_cache_dir` if omitted.

    Returns:
        Path of the cached network file.

    Raises:
        SimulationError: If netconvert fails.
    """
    nod, edg = plain_xml(graph, style)
    return netconvert_cached(
        nod, edg, NETCONVERT_OPTIONS, "patrol.net.xml", f"{graph.name} ({graph.n} vertices)", cache_dir
    )
