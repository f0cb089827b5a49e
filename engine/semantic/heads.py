"""Heads: small linear classifiers over :mod:`.features`, fitted with scikit-learn, stored as plain data.

A head is its coefficients, intercept and the standardisation of its inputs (lists of floats, no pickles),
so a session needs only numpy to use one. ``cross_fit`` gives out-of-fold probabilities, on which
thresholds, AUCs and KNOWNO's q-hat are fitted, so no example is scored by a head that saw it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

DEFAULT_C = 0.5  # L2 strength (smaller = stronger); calibration sets have tens of examples per node
FOLDS = 5


@dataclass
class Head:
    """P(yes | features) = sigmoid(((x - mean) / scale) . coef + intercept)."""

    features: str
    coef: np.ndarray
    intercept: float
    mean: np.ndarray
    scale: np.ndarray

    def p(self, x: np.ndarray) -> np.ndarray:
        """P(yes) for each row of ``x`` (or for one vector)."""
        z = ((np.atleast_2d(x) - self.mean) / self.scale) @ self.coef + self.intercept
        return 1.0 / (1.0 + np.exp(-np.clip(z, -40, 40)))

    def as_dict(self) -> dict[str, Any]:
        """The head as plain data (rounded)."""
        return {"features": self.features, "intercept": round(float(self.intercept), 6),
                "coef": _floats(self.coef), "mean": _floats(self.mean), "scale": _floats(self.scale)}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Head:
        """The head from plain data; ValueError when its vectors are not usable."""
        coef, mean, scale = (np.asarray(data[k], dtype=np.float64) for k in ("coef", "mean", "scale"))
        if not (coef.ndim == mean.ndim == scale.ndim == 1 and len(coef) == len(mean) == len(scale)) \
                or not np.all(scale > 0) or not np.all(np.isfinite(coef)):
            raise ValueError("a head needs coef, mean and scale of one length, finite, scale > 0")
        return cls(str(data["features"]), coef, float(data["intercept"]), mean, scale)


def _floats(values: np.ndarray) -> list[float]:
    return [round(float(v), 5) for v in values]


def fit(x: np.ndarray, y: np.ndarray, features: str, c: float = DEFAULT_C) -> Head:
    """A class-balanced, L2-regularised logistic regression on standardised inputs."""
    from sklearn.linear_model import LogisticRegression

    mean = x.mean(axis=0)
    scale = x.std(axis=0)
    scale[scale < 1e-6] = 1.0
    model = LogisticRegression(C=c, class_weight="balanced", max_iter=5000)
    model.fit((x - mean) / scale, y.astype(int))
    return Head(features, model.coef_[0].astype(np.float64), float(model.intercept_[0]), mean, scale)


def folds(y: np.ndarray, k: int, seed: int) -> list[np.ndarray]:
    """Stratified fold indices (seeded): each class dealt round-robin after a shuffle."""
    rng = np.random.default_rng(seed)
    k = max(2, min(k, int(min(np.sum(y), np.sum(~y))) if y.dtype == bool else k))
    parts: list[list[int]] = [[] for _ in range(k)]
    for value in np.unique(y):
        members = rng.permutation(np.flatnonzero(y == value))
        for i, index in enumerate(members):
            parts[i % k].append(int(index))
    return [np.array(sorted(p), dtype=int) for p in parts if p]


def cross_fit(x: np.ndarray, y: np.ndarray, features: str, *, k: int = FOLDS, seed: int = 0,
              c: float = DEFAULT_C) -> np.ndarray:
    """Out-of-fold P(yes) for every example (each from a head fitted without its fold)."""
    out = np.full(len(y), 0.5)
    for test in folds(y, k, seed):
        train = np.setdiff1d(np.arange(len(y)), test)
        if len(np.unique(y[train])) < 2:
            continue
        out[test] = fit(x[train], y[train], features, c).p(x[test])
    return out


def softmax(z: np.ndarray) -> np.ndarray:
    """The softmax of ``z``."""
    z = z - z.max()
    e = np.exp(z)
    return e / e.sum()
