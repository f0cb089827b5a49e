"""Small statistics for calibration: AUC with a bootstrap interval, and fitting a yes/no threshold.

Scores are P(yes) values, labels booleans. Pure Python: calibration sets have tens to hundreds of examples.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass

Scored = Sequence[tuple[float, bool]]  # (P(yes), label)


def auc(scored: Scored) -> float | None:
    """Area under the ROC curve (Mann-Whitney: P(score of a yes > score of a no), ties count half).

    None when one class is missing.
    """
    pos = [s for s, y in scored if y]
    neg = [s for s, y in scored if not y]
    if not pos or not neg:
        return None
    ranked = sorted(scored, key=lambda pair: pair[0])
    ranks: dict[float, float] = {}
    i = 0
    while i < len(ranked):  # average rank of each group of tied scores
        j = i
        while j + 1 < len(ranked) and ranked[j + 1][0] == ranked[i][0]:
            j += 1
        ranks[ranked[i][0]] = (i + j) / 2 + 1
        i = j + 1
    rank_sum = sum(ranks[s] for s in pos)
    return (rank_sum - len(pos) * (len(pos) + 1) / 2) / (len(pos) * len(neg))


def bootstrap_auc(scored: Scored, *, rounds: int = 1000, level: float = 0.95,
                  seed: int = 0) -> tuple[float, float] | None:
    """Percentile bootstrap interval of the AUC (resampling yes and no examples separately)."""
    pos = [pair for pair in scored if pair[1]]
    neg = [pair for pair in scored if not pair[1]]
    if not pos or not neg:
        return None
    rng = random.Random(seed)
    values: list[float] = []
    for _ in range(rounds):
        value = auc(rng.choices(pos, k=len(pos)) + rng.choices(neg, k=len(neg)))
        assert value is not None  # every resample has both classes
        values.append(value)
    values.sort()
    low = values[int((1 - level) / 2 * rounds)]
    high = values[min(rounds - 1, int((1 + level) / 2 * rounds))]
    return low, high


@dataclass(frozen=True)
class Rates:
    """The true and false positive rates at one threshold."""
    tpr: float  # share of yes examples decided yes
    fpr: float  # share of no examples decided yes

    @property
    def balanced_accuracy(self) -> float:
        """The mean of the true positive and true negative rates."""
        return (self.tpr + 1 - self.fpr) / 2


def rates(scored: Scored, threshold: float) -> Rates:
    """The true and false positive rates of deciding yes at ``threshold``."""
    pos = [s for s, y in scored if y]
    neg = [s for s, y in scored if not y]
    tpr = sum(s >= threshold for s in pos) / len(pos) if pos else 0.0
    fpr = sum(s >= threshold for s in neg) / len(neg) if neg else 0.0
    return Rates(tpr, fpr)


def accuracy(scored: Scored, threshold: float) -> float:
    """The share of examples decided right by yes at ``threshold`` (0 when there are none)."""
    return sum((s >= threshold) == y for s, y in scored) / len(scored) if scored else 0.0


def candidate_thresholds(scored: Scored) -> list[float]:
    """Midpoints between consecutive distinct scores, plus one above all (never yes) and 0 (always yes)."""
    values = sorted({s for s, _ in scored})
    mids = [(a + b) / 2 for a, b in zip(values, values[1:])]
    return [0.0, *mids, values[-1] + 1e-6 if values else 1.0]


def fit_threshold(scored: Scored, max_false_yes: float | None = None) -> float:
    """The threshold tau of the rule P(yes) >= tau.

    Default: maximise balanced accuracy (ties: the tau nearest 0.5). With ``max_false_yes``: the tau with
    the highest true-yes rate whose false-yes rate is at most that target.
    """
    if not scored:
        raise ValueError("no labelled scores")
    candidates = candidate_thresholds(scored)
    if max_false_yes is None:
        return max(candidates, key=lambda t: (round(rates(scored, t).balanced_accuracy, 12), -abs(t - 0.5)))
    allowed = [t for t in candidates if rates(scored, t).fpr <= max_false_yes]
    return max(allowed, key=lambda t: (rates(scored, t).tpr, -t))
