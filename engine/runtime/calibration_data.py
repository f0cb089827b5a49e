"""A fitted calibration: each yes/no prompt's threshold and KNOWNO's q-hat, for one domain and model.

Written by ``bt-action calibrate`` to ``domains/<domain>/calibrated/<model>.yaml`` and found there by a
session for the model it runs. Each entry carries the fingerprint of the prompt it was fitted for and the
file the hash of the labelled data, so a changed prompt or data set is reported as stale, not trusted.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import yaml

from ..config.prompts import PromptSet
from ..errors import ConfigError, did_you_mean

CALIBRATED_DIR = "calibrated"
DATA_FILE = "calibration.yaml"


@dataclass
class NodeFit:
    """A yes/no prompt's fitted threshold and how much signal the model has on it."""

    threshold: float
    n: int
    auc: float | None
    auc_ci: tuple[float, float] | None
    informative: bool
    prompt_hash: str
    accuracy_at_half: float | None = None
    accuracy_calibrated: float | None = None


@dataclass
class KnownoFit:
    """A KNOWNO prompt's fitted q-hat, with its held-out coverage, set size and help rate."""
    qhat: float
    n: int
    prompt_hash: str
    permutations: int = 1
    coverage: float | None = None
    set_size: float | None = None
    help_rate: float | None = None


@dataclass
class TextFit:
    """How well the model writes a text prompt: how many of its texts on calibration examples were usable
    (passed the guard and named what they had to)."""

    passed: int
    n: int
    usable: bool
    prompt_hash: str


@dataclass
class Calibration:
    """A model's fitted thresholds and q-hats on one domain, as saved in its calibration file."""
    model: str
    domain: str
    epsilon: float
    date: str
    data_hash: str
    nodes: dict[str, NodeFit] = field(default_factory=dict)
    knowno: dict[str, KnownoFit] = field(default_factory=dict)
    objective: str = "balanced_accuracy"
    texts: dict[str, TextFit] = field(default_factory=dict)
    path: Path | None = None

    def save(self, path: Path) -> Path:
        """Write the calibration as YAML to ``path`` (remembering it); the path."""
        data = asdict(self)
        data.pop("path")
        data = json.loads(json.dumps(data))  # tuples -> lists, for plain YAML
        path.parent.mkdir(parents=True, exist_ok=True)
        header = (f"# Fitted by `bt-action calibrate --domain {self.domain} --model {self.model} "
                  f"--epsilon {self.epsilon}`; do not edit by hand.\n")
        path.write_text(header + yaml.safe_dump(data, sort_keys=False, width=110), encoding="utf-8")
        self.path = path
        return path

    @classmethod
    def load(cls, path: Path) -> Calibration:
        """Read a calibration file; ``ValueError`` says what is wrong with it (never another exception)."""
        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8"))
            if not isinstance(data, dict):
                raise ValueError("not a mapping")
            nodes = {str(k): _node_fit(v) for k, v in _table(data.pop("nodes", None)).items()}
            knowno = {str(k): _knowno_fit(v) for k, v in _table(data.pop("knowno", None)).items()}
            texts = {str(k): TextFit(int(v["passed"]), int(v["n"]), bool(v["usable"]), str(v["prompt_hash"]))
                     for k, v in _table(data.pop("texts", None)).items()}
            known = {"model", "domain", "epsilon", "date", "data_hash", "objective"}
            unknown = set(data) - known
            if unknown:
                raise ValueError(f"unknown keys {sorted(unknown)}")
            calibration = cls(str(data["model"]), str(data["domain"]), _probability(data["epsilon"]),
                              str(data["date"]), str(data["data_hash"]), nodes, knowno,
                              str(data.get("objective", "balanced_accuracy")), texts, path)
        except (OSError, UnicodeDecodeError, yaml.YAMLError, KeyError, TypeError, ValueError,
                AttributeError) as exc:
            raise ValueError(f"{path}: invalid calibration file ({type(exc).__name__}: {exc}); re-run "
                             f"`bt-action calibrate`") from None
        return calibration


def _table(value: Any) -> dict:
    if value is None:
        return {}
    if not isinstance(value, dict) or not all(isinstance(v, dict) for v in value.values()):
        raise ValueError("nodes, knowno and texts must map prompt names to mappings")
    return value


def _probability(value: Any) -> float:
    number = float(value)
    if not (math.isfinite(number) and 0 <= number <= 1):
        raise ValueError(f"{value!r} is not a number between 0 and 1")
    return number


def _optional(value: Any) -> float | None:
    return None if value is None else _probability(value)


def _node_fit(v: dict) -> NodeFit:
    ci = v.get("auc_ci")
    if ci is not None and (not isinstance(ci, list) or len(ci) != 2):
        raise ValueError("auc_ci must be two numbers")
    return NodeFit(_probability(v["threshold"]), int(v["n"]), _optional(v.get("auc")),
                   (_probability(ci[0]), _probability(ci[1])) if ci else None, bool(v["informative"]),
                   str(v["prompt_hash"]), _optional(v.get("accuracy_at_half")), _optional(v.get("accuracy_calibrated")))


def _knowno_fit(v: dict) -> KnownoFit:
    qhat = _probability(v["qhat"])
    if qhat == 0:
        raise ValueError("qhat must be above 0")
    permutations = int(v.get("permutations", 1))
    if not 1 <= permutations <= 5:
        raise ValueError("permutations must be 1 to 5")
    return KnownoFit(qhat, int(v["n"]), str(v["prompt_hash"]), permutations, _optional(v.get("coverage")),
                     None if v.get("set_size") is None else float(v["set_size"]), _optional(v.get("help_rate")))


def model_slug(model: str) -> str:
    """A file name for a model string: ``embedded/smollm2`` -> ``embedded--smollm2``."""
    model = model.removeprefix("replay:")
    return "".join(c if c.isalnum() or c in "-_." else "-" for c in model.replace("/", "--"))


def calibration_path(domain_path: Path, model: str) -> Path:
    """Where the calibration of ``model`` for the domain at ``domain_path`` lives."""
    return domain_path.parent / CALIBRATED_DIR / f"{model_slug(model)}.yaml"


def data_hash(path: Path) -> str:
    """A short hash of the file's bytes ("" when there is no file)."""
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16] if path.is_file() else ""


def prompt_fingerprint(prompts: PromptSet, name: str) -> str:
    """Hash of what a prompt sends apart from the conversation: system template, template, examples."""
    prompt = prompts.prompts[name]
    blob = json.dumps([prompts.system, prompt.user, prompt.examples], sort_keys=True, ensure_ascii=False)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


@dataclass
class Attached:
    """A calibration as one session uses it: what applies, and what was found stale or missing."""

    calibration: Calibration | None
    prompts: PromptSet | None
    warnings: list[str] = field(default_factory=list)
    model: str = ""  # whose calibration was looked for, and for which domain (``elsewhere``)
    domain_path: Path | None = None

    @cached_property
    def elsewhere(self) -> list[Calibration]:
        """The model's calibrations on the other shipped domains, read the first time they are needed (only
        where this domain has none of its own)."""
        return calibrated_elsewhere(self.model, self.domain_path) if self.calibration is None and self.model else []

    def node(self, prompt: str) -> tuple[NodeFit | None, str]:
        """The fit of a yes/no prompt and its status: calibrated, stale (...) or uncalibrated (...)."""
        return self._entry(self.calibration.nodes if self.calibration else {}, prompt)

    def qhat(self, prompt: str) -> tuple[KnownoFit | None, str]:
        """The KNOWNO fit of ``prompt`` if it applies, and where the q-hat comes from."""
        return self._entry(self.calibration.knowno if self.calibration else {}, prompt)

    def _entry(self, table: dict[str, Any], prompt: str) -> tuple[Any, str]:
        if self.calibration is None:
            return None, "uncalibrated"
        fit = table.get(prompt)
        if fit is None:
            return None, "uncalibrated (not in the calibration file)"
        if self.prompts and prompt in self.prompts.prompts and \
                fit.prompt_hash != prompt_fingerprint(self.prompts, prompt):
            return None, "uncalibrated (stale: the prompt changed since calibration)"
        return fit, "calibrated"


def calibrated_elsewhere(model: str, domain_path: Path | None) -> list[Calibration]:
    """The model's calibrations on the shipped domains other than the one at ``domain_path``: what is known of
    it where this domain has not measured it (unreadable files are skipped)."""
    from ..config.resources import domains_dir

    here = domain_path.resolve().parent if domain_path else None
    found = []
    for folder in sorted(p for p in domains_dir().iterdir() if (p / "domain.yaml").is_file()):
        path = calibration_path(folder / "domain.yaml", model)
        if folder.resolve() != here and path.is_file():
            try:
                found.append(Calibration.load(path))
            except ValueError:
                continue
    return found


def attach(domain_path: Path | None, model: str, prompts: PromptSet | None,
           explicit: Calibration | Path | str | None = None) -> Attached:
    """Find and check the calibration for ``model``: an explicit file, or the domain's file for the model."""
    if isinstance(explicit, Calibration):
        calibration = explicit
    else:
        path = Path(explicit) if explicit else (calibration_path(domain_path, model) if domain_path else None)
        if path is None or not path.is_file():
            where = f" ({path})" if path else ""
            return Attached(None, prompts, [f"no calibration for model {model.removeprefix('replay:')}{where}: "
                                            f"every yes/no node uses P(yes) >= 0.5; run `bt-action calibrate`"],
                            model=model, domain_path=domain_path)
        try:
            calibration = Calibration.load(path)
        except ValueError as exc:
            return Attached(None, prompts, [f"{exc}; every yes/no node uses P(yes) >= 0.5 meanwhile"])
    attached = Attached(calibration, prompts)
    if domain_path is not None:
        current = data_hash(domain_path.parent / DATA_FILE)
        if current and calibration.data_hash != current:
            attached.warnings.append(f"calibration {calibration.path} is stale: {DATA_FILE} changed since it "
                                     f"was fitted; re-run `bt-action calibrate`")
    for name in [*calibration.nodes, *calibration.knowno]:
        _, status = attached.node(name) if name in calibration.nodes else attached.qhat(name)
        if "stale" in status:
            attached.warnings.append(f"calibration of prompt '{name}' is stale (the prompt changed); "
                                     f"it is used uncalibrated")
    uninformative = sorted(name for name, fit in calibration.nodes.items() if not fit.informative)
    if uninformative:
        attached.warnings.append(f"model {calibration.model} carries no signal on: {', '.join(uninformative)} "
                                 f"(AUC interval includes 0.5); see each node's `when_uninformative`")
    return attached


def check_examples(doc: Any, domain: Any) -> list[ConfigError]:
    """Unique ids, and task ids the ``engine.domain.Domain`` knows, in schema-valid calibration data."""
    errors, seen = [], set()
    for index, raw in enumerate(doc.data["examples"]):
        if raw["id"] in seen:
            errors.append(doc.error(f"/examples/{index}/id", f"duplicate example id '{raw['id']}'",
                                    "make ids unique"))
        seen.add(raw["id"])
        task = raw.get("task")
        if task is not None and task not in domain.tasks:
            errors.append(doc.error(f"/examples/{index}/task", f"unknown task '{task}'",
                                    did_you_mean(task, domain.tasks)))
        for name, message, hint in domain.tasks[task].value_problems(raw.get("params") or {}) \
                if task in domain.tasks else []:
            errors.append(doc.error(f"/examples/{index}/params/{name}", message, hint))
        if raw.get("params") and task is None:
            errors.append(doc.error(f"/examples/{index}/params", "'params' are the values of a task's parameters, "
                                    "but this example names no task", "add `task:`, or remove 'params'", key=True))
        errors += [doc.error(f"/examples/{index}/fits/{k}", f"unknown task '{t}'", did_you_mean(t, domain.tasks))
                   for k, t in enumerate(raw.get("fits", ())) if t not in domain.tasks]
        if raw.get("fits") and raw.get("category", "ambiguous") != "ambiguous":
            errors.append(doc.error(f"/examples/{index}/fits", "'fits' lists the tasks an ambiguous request "
                                    f"could mean, but this example is '{raw['category']}'",
                                    "set category: ambiguous, or remove 'fits'"))
    return errors
