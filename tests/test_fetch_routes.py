"""fetch-routes against a local HTTP server on 127.0.0.1 that speaks the Routes API matrix format."""

from __future__ import annotations

import json
import logging
import random
import threading
from datetime import date, timedelta
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

import pytest

from patrol_sumo.travel.google_routes import FIELD_MASK, FetchError, FetchSettings, RoutesFetcher, plan
from patrol_sumo.travel.table import TravelTimeTable

KEY = "test-key-AIzaSy-never-in-output"
LAT_LON = [(51.4784, -2.6229), (51.4800, -2.6205), (51.4590, -2.6030), (51.4523, -2.6154)]
EDGES = [(0, 1), (1, 0), (0, 2), (2, 0), (1, 2), (2, 1), (2, 3), (3, 2)]


class RoutesServer:
    """A fake computeRouteMatrix endpoint: shuffled elements, scripted failures, request log."""

    def __init__(self) -> None:
        self.requests: list[dict[str, Any]] = []
        self.script: list[int] = []  # HTTP statuses to answer before answering normally
        self.always: int | None = None
        self.not_found: set[tuple[int, int]] = set()
        outer = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args: Any) -> None:
                pass

            def do_POST(self) -> None:  # noqa: N802
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                outer.requests.append({"headers": dict(self.headers), "body": body, "path": self.path})
                status = outer.always or (outer.script.pop(0) if outer.script else 200)
                if status != 200:
                    self.send_response(status)
                    self.end_headers()
                    self.wfile.write(b'{"error": {"message": "try later"}}')
                    return
                elements = []
                hour = int(body["departureTime"][11:13])
                o = body["origins"][0]["waypoint"]["location"]["latLng"]
                for j, d in enumerate(body["destinations"]):
                    ll = d["waypoint"]["location"]["latLng"]
                    base = 100 + 1000 * (
                        abs(o["latitude"] - ll["latitude"]) + abs(o["longitude"] - ll["longitude"])
                    )
                    el: dict[str, Any] = {
                        "originIndex": 0,
                        "destinationIndex": j,
                        "condition": "ROUTE_EXISTS",
                    }
                    el |= {"duration": f"{base * (1.5 if 7 <= hour < 9 else 1.0):.1f}s"}
                    el |= {"staticDuration": f"{base:.1f}s", "distanceMeters": int(base * 10)}
                    if j == 0:
                        del el["originIndex"]  # proto3 JSON leaves out zero values
                        del el["destinationIndex"]
                    key = (round(o["latitude"], 4), round(ll["latitude"], 4))
                    if key in outer.not_found:
                        el = {"originIndex": 0, "destinationIndex": j, "condition": "ROUTE_NOT_FOUND"}
                    if len(outer.requests) == 1 and j == len(body["destinations"]) - 1:
                        el["fallbackInfo"] = {"routingMode": "FALLBACK_TRAFFIC_UNAWARE"}
                    elements.append(el)
                random.Random(len(outer.requests)).shuffle(elements)  # any order
                data = json.dumps(elements).encode()
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.httpd.server_port}/distanceMatrix/v2:computeRouteMatrix"
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()

    def close(self) -> None:
        self.httpd.shutdown()


@pytest.fixture
def server() -> Any:
    s = RoutesServer()
    yield s
    s.close()


def settings(url: str, **kw: Any) -> FetchSettings:
    tomorrow = date.today() + timedelta(days=2)
    return FetchSettings(day=tomorrow, slot_minutes=240, url=url, backoff=0.01, **kw)  # 6 slots


def test_requests_bodies_batching_and_order(server: RoutesServer, tmp_path: Path) -> None:
    f = RoutesFetcher(KEY, settings(server.url), tmp_path / "cache")
    table = f.fetch(LAT_LON, EDGES)
    # one request per origin and slot, for that origin's patrol destinations only
    assert len(server.requests) == 4 * 6 == plan(EDGES, 6, "TRAFFIC_AWARE_OPTIMAL").requests.__len__()
    r = server.requests[0]
    assert r["headers"]["X-Goog-Api-Key"] == KEY and r["headers"]["X-Goog-FieldMask"] == FIELD_MASK
    assert r["headers"]["Content-Type"] == "application/json"
    b = r["body"]
    assert b["travelMode"] == "DRIVE" and b["routingPreference"] == "TRAFFIC_AWARE_OPTIMAL"
    assert b["trafficModel"] == "BEST_GUESS" and b["departureTime"].endswith("Z")
    assert len(b["origins"]) == 1 and len(b["destinations"]) == 2  # vertex 0 -> 1, 2
    table.validate("fetched", EDGES)  # every edge x slot, positive durations
    df = table.frame.set_index(["origin", "destination", "slot"])
    # out-of-order elements landed on the right edges: 0->2 is longer than 0->1 in the fake
    assert df.loc[(0, 2, 0), "duration_s"] > df.loc[(0, 1, 0), "duration_s"]
    assert df["fallback"].sum() > 0 and table.meta["source"] == "google-routes-api"
    assert not table.meta["synthetic"]


def test_element_limit_splits_requests() -> None:
    many = [(0, j) for j in range(1, 251)]
    p = plan(many, 1, "TRAFFIC_AWARE_OPTIMAL")
    assert [len(d) for _, _, d in p.requests] == [100, 100, 50] and p.elements == 250
    assert len(plan(many, 1, "TRAFFIC_AWARE").requests) == 1


def test_per_element_errors_are_recorded(server: RoutesServer, tmp_path: Path) -> None:
    server.not_found = {(51.4784, 51.459)}  # 0 -> 2
    table = RoutesFetcher(KEY, settings(server.url), tmp_path / "c").fetch(LAT_LON, EDGES)
    bad = table.frame[table.frame["error"].notna()]
    assert set(zip(bad["origin"], bad["destination"], strict=True)) == {(0, 2)}
    assert (bad["error"] == "ROUTE_NOT_FOUND").all() and len(bad) == 6
    out = tmp_path / "p.parquet"
    table.save(out)
    with pytest.raises(Exception, match="duration_s: row .*positive finite"):
        TravelTimeTable.load(out)


def test_429_then_success_and_resume_from_cache(server: RoutesServer, tmp_path: Path) -> None:
    server.script = [429, 503]
    f = RoutesFetcher(KEY, settings(server.url), tmp_path / "cache")
    first = f.fetch(LAT_LON, EDGES)
    assert len(server.requests) == 24 + 2
    again = RoutesFetcher(KEY, settings(server.url), tmp_path / "cache").fetch(LAT_LON, EDGES)
    assert len(server.requests) == 26  # all from the cache: nothing paid twice
    assert again.frame["duration_s"].tolist() == first.frame["duration_s"].tolist()


def test_a_500_storm_ends_in_a_clear_error_with_nothing_partial(
    server: RoutesServer, tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    caplog.set_level(logging.DEBUG)
    server.always = 500
    f = RoutesFetcher(KEY, settings(server.url, max_attempts=4), tmp_path / "cache")
    with pytest.raises(
        FetchError, match=r"kept failing \(HTTP 500\) after 4 attempts; rerun to resume"
    ) as err:
        f.fetch(LAT_LON, EDGES)
    assert len(server.requests) == 4
    assert not list((tmp_path / "cache").rglob("*.json"))  # nothing cached from failed calls
    assert KEY not in str(err.value) and KEY not in caplog.text


def test_the_key_never_reaches_files_logs_or_output(
    server: RoutesServer, tmp_path: Path, caplog: pytest.LogCaptureFixture, capsys: pytest.CaptureFixture[str]
) -> None:
    import os

    from patrol_sumo.cli.main import main

    caplog.set_level(logging.DEBUG)
    pois = tmp_path / "pois.csv"
    pois.write_text("id,name,lat,lon\n" + "".join(f"{i},P{i},{a},{b}\n" for i, (a, b) in enumerate(LAT_LON)))
    server.script = [429]
    os.environ["TEST_ROUTES_KEY"] = KEY
    try:
        day = (date.today() + timedelta(days=3)).isoformat()
        args = [
            "fetch-routes",
            str(pois),
            "--date",
            day,
            "--slot-minutes",
            "360",
            "--key-env",
            "TEST_ROUTES_KEY",
        ]
        args += ["--url", server.url, "--cache", str(tmp_path / "cache"), "--out", str(tmp_path / "prof.csv")]
        assert main(args) == 0
    finally:
        del os.environ["TEST_ROUTES_KEY"]
    out = capsys.readouterr()
    assert KEY not in out.out + out.err + caplog.text
    for f in tmp_path.rglob("*"):
        if f.is_file():
            assert KEY.encode() not in f.read_bytes(), f
    table = TravelTimeTable.load(tmp_path / "prof.csv")
    assert table.slots == 4 and table.meta["day"] == day


def test_past_days_are_refused(server: RoutesServer, tmp_path: Path) -> None:
    s = FetchSettings(day=date.today() - timedelta(days=1), url=server.url)
    with pytest.raises(FetchError, match="must be in the future"):
        RoutesFetcher(KEY, s, tmp_path).fetch(LAT_LON, EDGES)
    assert server.requests == []


def test_dry_run_counts_requests_and_elements(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    from patrol_sumo.cli.main import main

    pois = tmp_path / "pois.csv"
    pois.write_text("id,name,lat,lon\n" + "".join(f"{i},P{i},{a},{b}\n" for i, (a, b) in enumerate(LAT_LON)))
    day = (date.today() + timedelta(days=3)).isoformat()
    assert main(["fetch-routes", str(pois), "--edges", "complete", "--date", day, "--dry-run"]) == 0
    # 4 POIs, complete: 12 directed edges; 144 slots; one request per origin and slot
    assert (
        "12 directed patrol edges, 144 slots: 576 requests, 1728 billable elements" in capsys.readouterr().out
    )
