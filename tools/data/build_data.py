"""Convert the public data in ``../shared`` into the files the shipped scenarios and tests read.

Every product is deterministic: the same input gives the same bytes (no timestamps, gzip with a
zero mtime, netconvert's dated header removed). Run from anywhere:

    .venv/bin/python tools/data/build_data.py                 # rebuild every product
    .venv/bin/python tools/data/build_data.py --check         # exit 1 if a shipped file differs
    .venv/bin/python tools/data/build_data.py bristol-roads   # one product
    .venv/bin/python tools/data/build_data.py --shared DIR    # the shared data elsewhere

``DATA.md`` at the top of the repository lists each output with its source, licence and attribution.
"""

from __future__ import annotations

import argparse
import csv
import gzip
import io
import re
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
DEFAULT_SHARED = REPO.parent / "shared"

# The Bristol study area: the residences' bounding box plus this margin (m), as the geojson graph
# source cuts it, so the shipped network is the one the scenario built from the whole extract.
BRISTOL_MARGIN_M = 1500.0


@dataclass(frozen=True)
class Product:
    """One converted data set: its outputs (repository paths) and how to make their bytes.

    Attributes:
        name: Command-line name.
        inputs: Paths under the shared folder that it reads.
        outputs: Repository paths that it writes.
        make: ``make(shared) -> {repository path: bytes}`` for exactly ``outputs``.
    """

    name: str
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    make: Callable[[Path], dict[str, bytes]]


def _maps(shared: Path) -> dict[str, bytes]:
    """patrolling_sim maps, validated by our reader and copied unchanged (the reader's format)."""
    from patrol_sumo.graph.patrolling_sim import read_patrolling_sim_graph

    out: dict[str, bytes] = {}
    targets = {
        "DIAG_floor1": DIAG_OUT,
        "grid": GRID_OUT,
    }
    for stem, target in targets.items():
        graph_file = shared / "maps" / f"{stem}.graph"
        graph = read_patrolling_sim_graph(graph_file)  # raises InputError if malformed
        text = graph_file.read_text(encoding="utf-8")
        # the .graph file carries the map resolution; it must agree with the map's .yaml
        yaml = (shared / "maps" / f"{stem}.yaml").read_text(encoding="utf-8")
        m = re.search(r"^resolution:\s*([0-9.]+)", yaml, flags=re.MULTILINE)
        if m is None or float(text.split()[3]) != float(m.group(1)):
            raise ValueError(f"{graph_file}: resolution differs from {stem}.yaml")
        if not graph.is_strongly_connected():
            raise ValueError(f"{graph_file}: the map is not strongly connected")
        out[target] = text.encode("utf-8")
    return out


def _pois(shared: Path) -> dict[str, bytes]:
    """The Bristol residences, checked for ids 0..n-1 and coordinates inside Bristol."""
    src = shared / "data" / "bristol" / "pois.csv"
    raw = src.read_bytes()
    rows = list(csv.DictReader(io.StringIO(raw.decode("utf-8"))))
    for i, row in enumerate(rows):
        lat, lon = float(row["lat"]), float(row["lon"])
        if int(row["id"]) != i or not (51.3 < lat < 51.6 and -2.8 < lon < -2.4):
            raise ValueError(f"{src}: row {i + 2}: expected id {i} and a point in Bristol")
    return {POIS_OUT: raw}


def _deterministic_gzip(data: bytes, name: str) -> bytes:
    buf = io.BytesIO()
    with gzip.GzipFile(filename=name, mode="wb", fileobj=buf, mtime=0, compresslevel=9) as gz:
        gz.write(data)
    return buf.getvalue()


def _bristol_roads(shared: Path) -> dict[str, bytes]:
    """The arterial roads around the residences as a SUMO network (our GeoJSON converter + netconvert)."""
    from patrol_sumo.graph.geojson_net import build_geojson_net, poi_box

    pois = shared / "data" / "bristol" / "pois.csv"  # the residences, shipped as scenarios/bristol/pois.csv
    bbox = poi_box(pois, BRISTOL_MARGIN_M)  # the box the geojson graph source cuts
    with tempfile.TemporaryDirectory() as cache:
        net = build_geojson_net(
            shared / "data" / "bristol" / "spdatalarge_bristol_ways.geojson", bbox, Path(cache)
        )
        text = net.read_text(encoding="utf-8")
    # netconvert's header comment holds the date and the temporary input paths: drop it
    text = re.sub(r"<!-- generated on .*?-->\n*", "", text, count=1, flags=re.DOTALL)
    attribution = (
        "<!-- Roads: (c) OpenStreetMap contributors, ODbL 1.0; made by tools/data/build_data.py -->\n"
    )
    text = text.replace("\n", "\n" + attribution, 1) if text.startswith("<?xml") else attribution + text
    return {ROADS_OUT: _deterministic_gzip(text.encode(), "roads.net.xml")}


def _csv_bytes(header: list[str], rows: list[list[str]]) -> bytes:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return buf.getvalue().encode("utf-8")


def _council(shared: Path) -> dict[str, bytes]:
    """Bristol City Council weekday journey times: the city-wide multiplier and per-section medians."""
    folder = shared / "data" / "bristol"
    with (folder / "bcc_weekday_multiplier_144.csv").open(newline="", encoding="utf-8") as fh:
        mult = list(csv.DictReader(fh))
    if [int(r["slot"]) for r in mult] != list(range(144)):
        raise ValueError(f"{folder / 'bcc_weekday_multiplier_144.csv'}: expected slots 0..143 in order")
    multiplier = _csv_bytes(
        ["slot", "hhmm", "ratio_median", "ratio_p25", "ratio_p75", "n_sections"],
        [
            [r["slot"], r["hhmm"], r["ratio_median"], r["ratio_p25"], r["ratio_p75"], r["n_sections"]]
            for r in mult
        ],
    )
    with (folder / "bcc_journey_time_profiles_144.csv").open(newline="", encoding="utf-8") as fh:
        prof = [r for r in csv.DictReader(fh) if r["daytype"] == "weekday"]
    prof.sort(key=lambda r: (r["section_key"], int(r["slot"])))
    for r in prof:
        if not float(r["tt_median_s"]) > 0:
            raise ValueError(f"{folder}: section {r['section_key']} slot {r['slot']}: no positive median")
    sections = _csv_bytes(
        ["section_key", "slot", "n", "tt_median_s"],
        [[r["section_key"], r["slot"], r["n"], r["tt_median_s"]] for r in prof],
    )
    return {
        MULTIPLIER_OUT: multiplier,
        SECTIONS_OUT: sections,
    }


DIAG_OUT = "scenarios/synthetic/paper-constructed/diag/DIAG_floor1.graph"
GRID_OUT = "tests/data/maps/grid.graph"
POIS_OUT = "scenarios/bristol/pois.csv"
ROADS_OUT = "scenarios/bristol/roads/roads.net.xml.gz"
MULTIPLIER_OUT = "scenarios/bristol/data/council_weekday_multiplier.csv"
SECTIONS_OUT = "scenarios/bristol/data/council_weekday_section_times.csv"
BRISTOL = "data/bristol/"

PRODUCTS = (
    Product("maps", ("maps/DIAG_floor1.graph", "maps/grid.graph"), (DIAG_OUT, GRID_OUT), _maps),
    Product("bristol-pois", (BRISTOL + "pois.csv",), (POIS_OUT,), _pois),
    Product(
        "bristol-roads",
        (BRISTOL + "spdatalarge_bristol_ways.geojson", BRISTOL + "pois.csv"),
        (ROADS_OUT,),
        _bristol_roads,
    ),
    Product(
        "bristol-council",
        (BRISTOL + "bcc_weekday_multiplier_144.csv", BRISTOL + "bcc_journey_time_profiles_144.csv"),
        (MULTIPLIER_OUT, SECTIONS_OUT),
        _council,
    ),
)
OUTPUTS = {p.name: p.outputs for p in PRODUCTS}


def build(names: list[str], shared: Path) -> dict[str, bytes]:
    """The outputs of the named products (all when ``names`` is empty), keyed by repository path.

    Raises:
        FileNotFoundError: If an input is missing from ``shared``.
    """
    chosen = [p for p in PRODUCTS if not names or p.name in names]
    out: dict[str, bytes] = {}
    for product in chosen:
        missing = [i for i in product.inputs if not (shared / i).exists()]
        if missing:
            raise FileNotFoundError(f"{shared / missing[0]}: input of {product.name!r} not found")
        made = product.make(shared)
        if set(made) != set(product.outputs):
            raise RuntimeError(f"{product.name} made {sorted(made)}, declared {sorted(product.outputs)}")
        out.update(made)
    return out


def _write_atomic(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile(dir=path.parent, prefix=f".{path.name}.", delete=False) as tmp:
        tmp.write(data)
    Path(tmp.name).chmod(0o644)
    Path(tmp.name).replace(path)


def main(argv: list[str] | None = None) -> int:
    """Build (or with ``--check`` compare) the shipped data files."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    names = [p.name for p in PRODUCTS]
    ap.add_argument(
        "products", nargs="*", metavar="PRODUCT", help=f"one of {', '.join(names)} (default: all)"
    )
    ap.add_argument("--shared", type=Path, default=DEFAULT_SHARED, help="the shared data folder")
    ap.add_argument("--check", action="store_true", help="compare with the repository; write nothing")
    args = ap.parse_args(argv)
    unknown = [n for n in args.products if n not in names]
    if unknown:
        ap.error(f"unknown product {unknown[0]!r}: expected one of {', '.join(names)}")
    sys.path.insert(0, str(REPO))  # our own package, also when run without an install
    try:
        outputs = build(args.products, args.shared)
    except (FileNotFoundError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    differ = []
    for rel, data in sorted(outputs.items()):
        path = REPO / rel
        same = path.exists() and path.read_bytes() == data
        if args.check:
            print(f"{'same' if same else 'DIFFERS'}  {rel}  ({len(data):,} bytes)")
            differ += [] if same else [rel]
        else:
            if not same:
                _write_atomic(path, data)
            print(f"{'unchanged' if same else 'wrote'}  {rel}  ({len(data):,} bytes)")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
