"""From a scenario's statistics to each belief layer's expected gain over ``lazy``.

The model is a ridge regression per belief layer on features of :class:`Statistics`, fitted by
``tools/fit_diagnose.py`` on the committed studies (the constructed maps' and Bristol's runs: the
measured gain of each map × profile × strategy × team size) and shipped as
``patrol_sumo/data/diagnose_model.json``. Its range is the spread of its errors on scenarios it was
not fitted to (grouped cross-validation: every map × profile instance left out in turn).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.diagnosis.statistics import Statistics

#: The layers a diagnosis predicts, against ``lazy``.
LAYERS = ("simple", "decay", "kalman-adaptive")

#: Gains smaller than this are not worth a layer's cost of messages: lazy is recommended.
WORTH = 0.01

MODEL_FILE = Path(__file__).resolve().parent.parent / "data" / "diagnose_model.json"


def _finite(value: float, otherwise: float) -> float:
    return value if math.isfinite(value) else otherwise


def _log_ratio(s: Statistics) -> float:
    r = s.timescale_to_revisit
    return float(np.clip(math.log10(r), -2.0, 2.0)) if r and math.isfinite(r) else 0.0


#: What a model can read of a scenario's statistics. A statistic the pilot could not give takes
#: the value that means "nothing to learn" (correlation 1, τ 1, autocorrelation 0).
FEATURE_FUNCTIONS: dict[str, Callable[[Statistics], float]] = {
    "log_timescale_to_revisit": _log_ratio,
    "mean_edge_correlation": lambda s: _finite(s.mean_edge_correlation, 1.0),
    "rank_stability": lambda s: _finite(s.rank_stability, 1.0),
    "route_spread": lambda s: s.route_spread,
    "revisit_autocorrelation": lambda s: _finite(s.revisit_autocorrelation, 0.0),
    "dynamics_amplitude": lambda s: s.dynamics_amplitude,
}

#: The shipped model's features unless its file says otherwise.
FEATURES = ("log_timescale_to_revisit", "mean_edge_correlation", "rank_stability", "route_spread")


def features(s: Statistics, names: tuple[str, ...] = FEATURES) -> NDArray[np.float64]:
    """The model's inputs, in ``names`` order (see :data:`FEATURE_FUNCTIONS`)."""
    return np.array([FEATURE_FUNCTIONS[n](s) for n in names])


@dataclass(frozen=True)
class Gain:
    """A predicted gain: the share of lazy's mean idleness the layer saves (0.06 = 6 % less).

    Attributes:
        gain: The prediction (negative where the layer costs).
        low: Its low end (the 10th percentile of the model's held-out errors added).
        high: Its high end (the 90th percentile).
    """

    gain: float
    low: float
    high: float

    def as_dict(self) -> dict[str, float]:
        """``{"gain": g, "low": l, "high": h}``."""
        return {"gain": round(self.gain, 4), "low": round(self.low, 4), "high": round(self.high, 4)}


@dataclass(frozen=True)
class LayerFit:
    """One layer's ridge regression on standardised features, and its held-out error quantiles."""

    intercept: float
    coefficients: tuple[float, ...]
    error_low: float
    error_high: float

    def predict(self, z: NDArray[np.float64]) -> Gain:
        """The gain at standardised features ``z``, with the held-out error range."""
        g = float(self.intercept + z @ np.array(self.coefficients))
        return Gain(g, g + self.error_low, g + self.error_high)


@dataclass(frozen=True)
class GainModel:
    """The fitted model: feature scaling, a fit per layer, and what it was fitted on."""

    mean: tuple[float, ...]
    scale: tuple[float, ...]
    layers: dict[str, LayerFit]
    fitted_on: dict[str, Any] = field(default_factory=dict)
    names: tuple[str, ...] = FEATURES

    def predict(self, s: Statistics) -> dict[str, Gain]:
        """Each layer's expected gain over lazy."""
        z = (features(s, self.names) - np.array(self.mean)) / np.array(self.scale)
        return {name: fit.predict(z) for name, fit in self.layers.items()}

    @classmethod
    def fit(
        cls,
        x: NDArray[np.float64],
        gains: dict[str, NDArray[np.float64]],
        groups: NDArray[Any],
        alpha: float = 1.0,
        fitted_on: dict[str, Any] | None = None,
        names: tuple[str, ...] = FEATURES,
    ) -> tuple[GainModel, dict[str, NDArray[np.float64]]]:
        """Fit every layer; also return each row's held-out prediction (its group left out).

        Args:
            x: One row of :func:`features` per training scenario.
            gains: Per layer, the measured gain of each row.
            groups: Each row's group (a map × profile instance), left out together.
            alpha: The ridge penalty on standardised features.
            fitted_on: A description of the training data, kept in the model.
            names: The features ``x``'s columns are.
        """
        mean, scale = x.mean(axis=0), x.std(axis=0)
        scale[scale == 0] = 1.0
        z = (x - mean) / scale
        layers, held_out = {}, {}
        for name, y in gains.items():
            ok = np.isfinite(y)
            intercept, coef = _ridge(z[ok], y[ok], alpha)
            pred = np.full(len(y), np.nan)
            for g in np.unique(groups[ok]):
                out = ok & (groups == g)
                train = ok & (groups != g)
                b0, b = _ridge(z[train], y[train], alpha)
                pred[out] = b0 + z[out] @ b
            errors = (y - pred)[ok]
            low, high = np.quantile(errors, [0.1, 0.9])
            layers[name] = LayerFit(float(intercept), tuple(float(c) for c in coef), float(low), float(high))
            held_out[name] = pred
        model = cls(
            tuple(float(m) for m in mean), tuple(float(s) for s in scale), layers, fitted_on or {}, names
        )
        return model, held_out

    def to_json(self) -> str:
        """The model as the JSON file it ships as."""
        doc = {
            "features": list(self.names),
            "mean": list(self.mean),
            "scale": list(self.scale),
            "layers": {
                name: {
                    "intercept": f.intercept,
                    "coefficients": list(f.coefficients),
                    "error_low": f.error_low,
                    "error_high": f.error_high,
                }
                for name, f in self.layers.items()
            },
            "fitted_on": self.fitted_on,
        }
        return json.dumps(doc, indent=2) + "\n"

    @classmethod
    def load(cls, path: Path = MODEL_FILE) -> GainModel:
        """The shipped model (or one written by ``tools/fit_diagnose.py``)."""
        doc = json.loads(path.read_text(encoding="utf-8"))
        layers = {
            name: LayerFit(d["intercept"], tuple(d["coefficients"]), d["error_low"], d["error_high"])
            for name, d in doc["layers"].items()
        }
        names = tuple(doc.get("features", FEATURES))
        return cls(tuple(doc["mean"]), tuple(doc["scale"]), layers, doc.get("fitted_on", {}), names)


def _ridge(z: NDArray[np.float64], y: NDArray[np.float64], alpha: float) -> tuple[float, NDArray[np.float64]]:
    """Ridge regression with an unpenalised intercept."""
    y0 = y.mean()
    zc = z - z.mean(axis=0)
    coef = np.linalg.solve(zc.T @ zc + alpha * np.eye(z.shape[1]), zc.T @ (y - y0))
    return float(y0 - z.mean(axis=0) @ coef), coef


def recommend(predicted: dict[str, Gain]) -> str:
    """The layer with the largest predicted gain, or ``lazy`` where none gains :data:`WORTH`."""
    best = max(predicted, key=lambda k: predicted[k].gain, default="lazy")
    return best if best != "lazy" and predicted[best].gain >= WORTH else "lazy"


def sentences(s: Statistics) -> list[str]:
    """One sentence per statistic: what it implies for handling the dynamics."""
    out = []
    corr = s.mean_edge_correlation
    if math.isfinite(corr):
        if corr >= 0.5:
            out.append(
                f"Edges move together (mean correlation {corr:.3f}; the paper's city traffic 0.736): the "
                "order of edges by time hardly changes, so a snapshot decides almost as well as a belief."
            )
        else:
            out.append(
                f"Edges move independently (mean correlation {corr:.3f}): what one edge does says little "
                "about the others, so each edge must be observed to be known."
            )
    ratio, kept = s.timescale_to_revisit, s.revisit_autocorrelation
    if math.isfinite(ratio):
        lasting = (
            f"Edge times last about {s.dynamics_timescale:.0f} s and the team drives an edge again every "
            f"{s.revisit_interval:.0f} s (ratio {ratio:.2f}"
            + (f"; autocorrelation one revisit on {kept:.2f}" if math.isfinite(kept) else "")
            + ")"
        )
        stale = (kept < 0.2) if math.isfinite(kept) else ratio < 0.5
        out.append(
            lasting
            + (
                ": an observation is stale before the team uses it again."
                if stale
                else ": what one agent sees still holds when another arrives."
            )
        )
    if s.dynamics_amplitude > 0:
        out.append(
            f"An edge's time varies by a coefficient of {s.dynamics_amplitude:.2f} over the run"
            + (
                ": much to know, if it can be known in time."
                if s.dynamics_amplitude >= 0.3
                else ": little to know."
            )
        )
    tau = s.rank_stability
    if math.isfinite(tau):
        out.append(
            f"Over one revisit interval the order of edges by time keeps a Kendall τ of {tau:.2f}"
            + (": the fast and slow edges stay the same." if tau >= 0.8 else ": it reshuffles.")
        )
    out.append(
        f"Free-flow times vary by a coefficient of {s.route_spread:.2f}"
        + (
            ": decay's relaxation towards the mean belief makes long edges look short."
            if s.route_spread >= 0.3
            else ": the edges are alike, so decay's relaxation towards the mean costs little."
        )
    )
    return out
