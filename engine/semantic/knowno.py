"""KNOWNO by similarity: P(option | request) over the known tasks and "none of these", without an LLM.

P(none) comes from a head over the domain-free features; the rest of the mass is shared among the tasks
by a softmax of ``beta`` times the cosine similarity of the request to each task's prototype (its text,
and, for a domain's own model, the calibration requests that meant it). q-hat is then fitted on these
probabilities exactly as on an LLM's letter probabilities.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .heads import Head, softmax

BETAS = tuple(float(b) for b in range(2, 62, 2))


@dataclass
class TaskModel:
    """What KNOWNO by similarity needs: the none-head, ``beta`` and (optionally) fitted task prototypes."""

    none: Head
    beta: float
    prototypes: dict[str, np.ndarray] = field(default_factory=dict)

    def probs(self, features: np.ndarray, embedding: np.ndarray, task_ids: list[str],
              task_embeddings: np.ndarray) -> dict[str | None, float]:
        """P(task) for each id in ``task_ids`` and P(None) (none of these)."""
        p_none = float(self.none.p(features)[0])
        protos = np.stack([self.prototypes.get(t, task_embeddings[i]) for i, t in enumerate(task_ids)])
        shares = softmax(self.beta * (protos @ embedding)) if task_ids else np.zeros(0)
        out: dict[str | None, float] = {t: (1 - p_none) * float(s) for t, s in zip(task_ids, shares)}
        out[None] = p_none
        return out

    def as_dict(self) -> dict[str, Any]:
        """The task model as plain data (rounded)."""
        return {"beta": self.beta, "none": self.none.as_dict(),
                "prototypes": {t: [round(float(v), 5) for v in p] for t, p in self.prototypes.items()}}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TaskModel:
        """The task model from plain data; ValueError when ``beta`` is out of range."""
        prototypes = {str(t): np.asarray(v, dtype=np.float64) for t, v in (data.get("prototypes") or {}).items()}
        beta = float(data["beta"])
        if not 0 < beta < 1000:
            raise ValueError("beta must be in (0, 1000)")
        return cls(Head.from_dict(data["none"]), beta, prototypes)


def prototypes(task_ids: list[str], task_embeddings: np.ndarray, example_tasks: list[str],
               example_embeddings: np.ndarray) -> dict[str, np.ndarray]:
    """Each task's unit prototype: the mean of its text's embedding and those of the requests that meant it."""
    out = {}
    for i, task in enumerate(task_ids):
        rows = [task_embeddings[i]] + [e for t, e in zip(example_tasks, example_embeddings) if t == task]
        mean = np.mean(rows, axis=0)
        out[task] = mean / (np.linalg.norm(mean) or 1.0)
    return out


def fit_beta(similarities: np.ndarray, truth: np.ndarray) -> float:
    """The ``beta`` that maximises the likelihood of the true task (rows: requests, columns: tasks)."""
    def loglik(beta: float) -> float:
        z = beta * similarities
        z = z - z.max(axis=1, keepdims=True)
        logp = z - np.log(np.exp(z).sum(axis=1, keepdims=True))
        return float(logp[np.arange(len(truth)), truth].sum())

    return max(BETAS, key=loglik) if len(truth) else 20.0
