"""Fetch a travel-time profile from the Google Maps Routes API (computeRouteMatrix).

One request per origin and slot asks for exactly the patrol edges leaving that origin, so only the
patrol edges are billed. Requests are paced under the elements-per-minute limit, retried with
exponential backoff on HTTP 429/5xx and timeouts, and every successful response is cached on disk,
so an interrupted fetch resumes without paying twice. The API key is read from the environment and
is never written to a file, a log line or an error message.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from datetime import UTC, date, datetime, timedelta
from pathlib import Path
from typing import Any
from zoneinfo import ZoneInfo

import pandas as pd
import requests

from patrol_sumo.atomic import write_text_atomic
from patrol_sumo.errors import PatrolSumoError
from patrol_sumo.travel.table import TravelTimeTable

log = logging.getLogger("patrol_sumo.travel.google")

URL = "https://routes.googleapis.com/distanceMatrix/v2:computeRouteMatrix"
FIELD_MASK = (
    "originIndex,destinationIndex,status,condition,distanceMeters,duration,staticDuration,fallbackInfo"
)
#: Elements per request: 100 with TRAFFIC_AWARE_OPTIMAL, 625 otherwise.
MAX_ELEMENTS = {"TRAFFIC_AWARE_OPTIMAL": 100, "TRAFFIC_AWARE": 625, "TRAFFIC_UNAWARE": 625}


class FetchError(PatrolSumoError):
    """The fetch could not complete (the cache keeps what was fetched)."""


@dataclass(frozen=True)
class FetchSettings:
    """How to fetch.

    Attributes:
        day: The (future) day whose departures are asked for, in ``timezone``.
        timezone: IANA zone of the day (slots are local times).
        slot_minutes: Slot length (min); 10 gives 144 slots a day.
        routing_preference: ``TRAFFIC_AWARE_OPTIMAL`` (needed for a traffic model) or ``TRAFFIC_AWARE``.
        traffic_model: ``BEST_GUESS``, ``PESSIMISTIC`` or ``OPTIMISTIC`` (optimal routing only).
        elements_per_minute: Pacing limit (Google's default quota is 3,000).
        max_attempts: Tries per request before giving up.
        backoff: First retry delay (s); doubles each retry.
        timeout: Per-request timeout (s).
        url: The endpoint (a local server in tests).
    """

    day: date
    timezone: str = "Europe/London"
    slot_minutes: int = 10
    routing_preference: str = "TRAFFIC_AWARE_OPTIMAL"
    traffic_model: str = "BEST_GUESS"
    elements_per_minute: float = 2500.0
    max_attempts: int = 6
    backoff: float = 1.0
    timeout: float = 60.0
    url: str = URL

    def departures(self) -> list[datetime]:
        """Every slot's departure time (aware, local) of the day."""
        zone = ZoneInfo(self.timezone)
        start = datetime(self.day.year, self.day.month, self.day.day, tzinfo=zone)
        n = 24 * 60 // self.slot_minutes
        # add in UTC so a clock change does not shift the slots
        return [
            (start.astimezone(UTC) + timedelta(minutes=self.slot_minutes * k)).astimezone(zone)
            for k in range(n)
        ]


@dataclass(frozen=True)
class FetchPlan:
    """The requests a fetch makes.

    Attributes:
        requests: ``(slot, origin, destinations)`` per request.
        elements: Billable elements.
    """

    requests: list[tuple[int, int, tuple[int, ...]]]
    elements: int


def plan(edges: Sequence[tuple[int, int]], slots: int, routing_preference: str) -> FetchPlan:
    """One request per (slot, origin) with that origin's patrol destinations, split at the element limit."""
    limit = MAX_ELEMENTS.get(routing_preference, 100)
    by_origin: dict[int, list[int]] = {}
    for u, v in sorted(edges):
        by_origin.setdefault(u, []).append(v)
    reqs = []
    for s in range(slots):
        for u, dests in by_origin.items():
            for k in range(0, len(dests), limit):
                reqs.append((s, u, tuple(dests[k : k + limit])))
    return FetchPlan(reqs, sum(len(d) for _, _, d in reqs))


def _waypoint(lat: float, lon: float) -> dict[str, Any]:
    return {"waypoint": {"location": {"latLng": {"latitude": lat, "longitude": lon}}}}


def _seconds(value: Any) -> float:
    return float(str(value).rstrip("s")) if value is not None else math.nan


class RoutesFetcher:
    """Fetches matrices for patrol edges, paced, retried and cached.

    Args:
        api_key: The key (kept in memory only).
        settings: How to fetch.
        cache_dir: Where successful responses are kept (the user's cache, never the repository).
        session: A ``requests`` session (tests pass their own).
        sleep: The sleep function (tests speed it up).
    """

    def __init__(
        self,
        api_key: str,
        settings: FetchSettings,
        cache_dir: Path,
        session: requests.Session | None = None,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        self._key = api_key
        self.settings = settings
        self.cache_dir = cache_dir
        self.session = session or requests.Session()
        self.sleep = sleep
        self.sent = 0
        self._window: list[tuple[float, int]] = []  # (time, elements) of recent requests

    def body(
        self, lat_lon: Sequence[tuple[float, float]], origin: int, dests: Sequence[int], when: datetime
    ) -> dict[str, Any]:
        """The JSON body of one request."""
        st = self.settings
        out: dict[str, Any] = {
            "origins": [_waypoint(*lat_lon[origin])],
            "destinations": [_waypoint(*lat_lon[d]) for d in dests],
            "travelMode": "DRIVE",
            "routingPreference": st.routing_preference,
            "departureTime": when.astimezone(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        }
        if st.routing_preference == "TRAFFIC_AWARE_OPTIMAL":
            out["trafficModel"] = st.traffic_model
        return out

    def _pace(self, elements: int) -> None:
        limit = self.settings.elements_per_minute
        while True:
            now = time.monotonic()
            self._window = [(t, e) for t, e in self._window if now - t < 60.0]
            if sum(e for _, e in self._window) + elements <= limit or not self._window:
                self._window.append((now, elements))
                return
            self.sleep(max(60.0 - (now - self._window[0][0]), 0.05))

    def _scrub(self, text: str) -> str:
        """``text`` without the API key (a server might echo it)."""
        return text.replace(self._key, "***") if self._key else text

    def _post(self, body: dict[str, Any]) -> list[dict[str, Any]]:
        st = self.settings
        headers = {
            "Content-Type": "application/json",
            "X-Goog-Api-Key": self._key,
            "X-Goog-FieldMask": FIELD_MASK,
        }
        delay = st.backoff
        last = ""
        for attempt in range(1, st.max_attempts + 1):
            self._pace(len(body["destinations"]))
            try:
                r = self.session.post(st.url, json=body, headers=headers, timeout=st.timeout)
                self.sent += 1
            except requests.RequestException as exc:  # timeouts and connection errors: retry
                last = type(exc).__name__
            else:
                if r.status_code == 200:
                    data = r.json()
                    if not isinstance(data, list):
                        raise FetchError(
                            "the Routes API answered with something other than a list of elements"
                        )
                    return data
                if r.status_code != 429 and r.status_code < 500:
                    raise FetchError(
                        self._scrub(f"the Routes API refused the request: HTTP {r.status_code} {_reason(r)}")
                    )
                last = f"HTTP {r.status_code}"
            if attempt < st.max_attempts:
                log.warning(
                    "Routes API: %s, retrying in %.1f s (attempt %d of %d)",
                    last,
                    delay,
                    attempt,
                    st.max_attempts,
                )
                self.sleep(delay)
                delay *= 2
        raise FetchError(
            f"the Routes API kept failing ({last}) after {st.max_attempts} attempts; rerun to resume"
        )

    def _cached(self, body: dict[str, Any]) -> tuple[Path, list[dict[str, Any]] | None]:
        key = hashlib.sha256(
            json.dumps([self.settings.url, FIELD_MASK, body], sort_keys=True).encode()
        ).hexdigest()
        path = self.cache_dir / key[:2] / f"{key}.json"
        if path.exists():
            return path, json.loads(path.read_text(encoding="utf-8"))
        return path, None

    def fetch(
        self, lat_lon: Sequence[tuple[float, float]], edges: Sequence[tuple[int, int]]
    ) -> TravelTimeTable:
        """Every patrol edge at every slot of the day.

        Args:
            lat_lon: ``(latitude, longitude)`` of every vertex.
            edges: The directed patrol edges.

        Raises:
            FetchError: If a departure is in the past or the API keeps failing.
        """
        st = self.settings
        departures = st.departures()
        if departures[0].astimezone(UTC) <= datetime.now(UTC):
            raise FetchError(f"departure times must be in the future: {st.day} {st.timezone} has begun")
        p = plan(edges, len(departures), st.routing_preference)
        rows = []
        for s, u, dests in p.requests:
            body = self.body(lat_lon, u, dests, departures[s])
            path, elements = self._cached(body)
            if elements is None:
                elements = self._post(body)
                write_text_atomic(path, json.dumps(elements))
            got: dict[int, dict[str, Any]] = {}
            for el in elements:  # elements arrive in any order: key them by index
                if el.get("originIndex", 0) != 0:
                    continue
                got[int(el.get("destinationIndex", 0))] = el
            for j, v in enumerate(dests):
                el = got.get(j, {})
                status = el.get("status") or {}
                error = None
                if not el:
                    error = "missing element"
                elif status.get("code"):
                    error = f"status {status.get('code')}: {status.get('message', '')}".strip()
                elif el.get("condition", "ROUTE_EXISTS") != "ROUTE_EXISTS":
                    error = str(el.get("condition"))
                rows.append(
                    {
                        "origin": u,
                        "destination": v,
                        "slot": s,
                        "time_s": s * st.slot_minutes * 60.0,
                        "departure_time": departures[s].isoformat(),
                        "duration_s": _seconds(el.get("duration")) if error is None else math.nan,
                        "static_duration_s": _seconds(el.get("staticDuration"))
                        if error is None
                        else math.nan,
                        "distance_m": float(el.get("distanceMeters", 0)) if error is None else math.nan,
                        "fallback": "fallbackInfo" in el,
                        "error": error,
                    }
                )
        meta = {
            "source": "google-routes-api",
            "synthetic": False,
            "routing_preference": st.routing_preference,
            "traffic_model": st.traffic_model if st.routing_preference == "TRAFFIC_AWARE_OPTIMAL" else None,
            "day": st.day.isoformat(),
            "timezone": st.timezone,
            "slot_seconds": st.slot_minutes * 60,
            "fetched_at": datetime.now(UTC).isoformat(),
            "requests_sent": self.sent,
            "elements": p.elements,
            "attribution": "Powered by Google",
        }
        return TravelTimeTable(pd.DataFrame(rows), meta)


def _reason(r: requests.Response) -> str:
    try:
        msg = r.json().get("error", {}).get("message", "")
    except (ValueError, AttributeError):
        msg = ""
    return str(msg)[:200]
