"""KNOWNO-style conformal prediction over option letters (Ren et al., 2023)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

UNCALIBRATED_QHAT = 0.8  # used only until `bt-action calibrate` has fitted q-hat; the trace says so


def quantile(scores: Sequence[float], epsilon: float) -> float:
    """q-hat: the ceil((n+1)(1-epsilon))/n empirical quantile of the nonconformity scores."""
    n = len(scores)
    if n == 0:
        raise ValueError("no calibration scores")
    rank = math.ceil((n + 1) * (1 - epsilon))
    if rank > n:
        return 1.0  # too few examples for this epsilon: every option is kept
    return sorted(scores)[rank - 1]


def prediction_set(probs: dict, qhat: float) -> list:
    """Options whose probability is at least 1 - q-hat (never empty: the top option is always kept)."""
    keep = [option for option, p in probs.items() if p >= 1 - qhat - 1e-12]  # tolerate float rounding
    return keep or [max(probs, key=probs.__getitem__)]


# An option is a task id, or None for "none of them".
def nonconformity(probs: Mapping[str | None, float], true_option: str | None) -> float:
    """1 - the probability the model gave the true option."""
    return 1.0 - probs.get(true_option, 0.0)


def average(runs: Sequence[Mapping[str | None, float]]) -> dict[str | None, float]:
    """Per-option mean of several probability maps (e.g. one per option order)."""
    options = runs[0].keys()
    return {option: sum(run[option] for run in runs) / len(runs) for option in options}
