"""The heads file: a domain's fitted heads (``domains/<d>/calibrated/heads.yaml``) or the cross-domain prior
shipped beside the domains (``domains/prior-heads.yaml``). Plain YAML numbers; checked when loaded.

Heads do not depend on the LLM, so one file serves every model; the per-model calibration file records
which scorer decides each node for that model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from ..config.resources import domains_dir
from .features import NEIGHBOURS, SCALARS, feature_names
from .heads import Head
from .knowno import TaskModel

HEADS_FILE = "heads.yaml"
PRIOR_PATH = domains_dir() / "prior-heads.yaml"


@dataclass
class NodeHead:
    """A yes/no node's head, its threshold (fitted on out-of-fold scores) and how much signal it carries."""

    head: Head
    threshold: float
    n: int
    auc: float | None
    auc_ci: tuple[float, float] | None
    informative: bool
    accuracy: float | None = None

    def as_dict(self) -> dict[str, Any]:
        """The node head as plain data."""
        return {"threshold": self.threshold, "n": self.n, "auc": self.auc,
                "auc_ci": list(self.auc_ci) if self.auc_ci else None, "informative": self.informative,
                "accuracy": self.accuracy, "head": self.head.as_dict()}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> NodeHead:
        """The node head from plain data."""
        ci = data.get("auc_ci")
        return cls(Head.from_dict(data["head"]), _probability(data["threshold"]), int(data["n"]),
                   None if data.get("auc") is None else float(data["auc"]),
                   (float(ci[0]), float(ci[1])) if ci else None, bool(data["informative"]),
                   None if data.get("accuracy") is None else float(data["accuracy"]))


@dataclass
class KnownoHead:
    """KNOWNO by similarity for one prompt: the task model and its q-hat, with held-out figures."""

    model: TaskModel
    qhat: float
    n: int
    coverage: float | None = None
    set_size: float | None = None
    clear_set_size: float | None = None
    help_rate: float | None = None

    def as_dict(self) -> dict[str, Any]:
        """The KNOWNO head as plain data."""
        return {"qhat": self.qhat, "n": self.n, "coverage": self.coverage, "set_size": self.set_size,
                "clear_set_size": self.clear_set_size, "help_rate": self.help_rate, "model": self.model.as_dict()}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> KnownoHead:
        """The KNOWNO head from plain data."""
        figures = {k: None if data.get(k) is None else float(data[k])
                   for k in ("coverage", "set_size", "clear_set_size", "help_rate")}
        return cls(TaskModel.from_dict(data["model"]), _probability(data["qhat"]), int(data["n"]), **figures)


def _probability(value: Any) -> float:
    number = float(value)
    if not (math.isfinite(number) and 0 <= number <= 1):
        raise ValueError(f"{value!r} is not a probability")
    return number


@dataclass
class HeadSet:
    """Every head fitted for one domain (or, for the prior, on several)."""

    encoder: str
    trained_on: list[str]
    data_hash: str
    date: str
    features: list[str] = field(default_factory=lambda: list(SCALARS))  # the heads' inputs, in order
    nodes: dict[str, NodeHead] = field(default_factory=dict)
    knowno: dict[str, KnownoHead] = field(default_factory=dict)
    seed: int = 0
    path: Path | None = None
    shortlist: dict[str, Any] = field(default_factory=dict)  # k, recall, n: the retrieval's fitted size

    @property
    def is_prior(self) -> bool:
        """Whether this is the cross-domain prior (the shipped one, or fitted on several domains)."""
        return self.path == PRIOR_PATH or len(self.trained_on) > 1

    def save(self, path: Path, command: str) -> Path:
        """Write the heads as YAML to ``path`` (remembering it), naming ``command`` in the header; the path."""
        data = {"encoder": self.encoder, "trained_on": self.trained_on, "data_hash": self.data_hash,
                "date": self.date, "seed": self.seed, "features": self.features,
                "nodes": {k: v.as_dict() for k, v in self.nodes.items()},
                "knowno": {k: v.as_dict() for k, v in self.knowno.items()},
                **({"shortlist": self.shortlist} if self.shortlist else {})}
        path.parent.mkdir(parents=True, exist_ok=True)
        header = f"# Fitted by `{command}`; do not edit by hand.\n"
        path.write_text(header + yaml.safe_dump(data, sort_keys=False, width=110, default_flow_style=None),
                        encoding="utf-8")
        self.path = path
        return path

    @classmethod
    def load(cls, path: Path) -> HeadSet:
        """Read and check a heads file; ValueError says what is wrong with it."""
        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8"))
            if not isinstance(data, dict):
                raise ValueError("not a mapping")
            features = [str(f) for f in data["features"]]
            if features not in (feature_names(False), feature_names(True)):
                raise ValueError("fitted on other features than this engine computes; re-run `bt-action "
                                 "calibrate --heads-only`")
            heads = cls(str(data["encoder"]), [str(d) for d in data["trained_on"]], str(data["data_hash"]),
                        str(data["date"]), features,
                        {str(k): NodeHead.from_dict(v) for k, v in (data.get("nodes") or {}).items()},
                        {str(k): KnownoHead.from_dict(v) for k, v in (data.get("knowno") or {}).items()},
                        int(data.get("seed", 0)), path, _shortlist(data.get("shortlist")))
        except (OSError, UnicodeDecodeError, yaml.YAMLError, KeyError, TypeError, ValueError, IndexError,
                AttributeError) as exc:
            raise ValueError(f"{path}: invalid heads file ({type(exc).__name__}: {exc})") from exc
        heads_inputs = [n.head for n in heads.nodes.values()] + [k.model.none for k in heads.knowno.values()]
        if any(len(h.coef) != len(features) for h in heads_inputs):
            raise ValueError(f"{path}: a head's inputs do not match its {len(features)} features")
        return heads

    @property
    def uses_neighbours(self) -> bool:
        """Whether the features end with the neighbour features."""
        return self.features[-len(NEIGHBOURS):] == list(NEIGHBOURS)


def _shortlist(data: Any) -> dict[str, Any]:
    """The fitted shortlist size from plain data: ``k`` a whole number from 1 to 1000, ``recall`` a
    probability, ``n`` a count; ValueError otherwise."""
    if data is None:
        return {}
    if not isinstance(data, dict) or isinstance(data.get("k"), bool) or not isinstance(data.get("k"), int) \
            or not 1 <= data["k"] <= 1000:
        raise ValueError("shortlist.k must be a whole number from 1 to 1000")
    return {"k": data["k"], "recall": _probability(data.get("recall", 0)), "n": int(data.get("n", 0))}


def heads_path(domain_path: Path) -> Path:
    """Where a domain's heads live: beside its per-model calibration files."""
    return domain_path.parent / "calibrated" / HEADS_FILE
