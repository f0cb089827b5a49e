"""Which evidence decides a node: the LLM, a fitted head, or grounding -- a fitted fact, not a tree edit.

A yes/no node (``llm_check``, ``confirm``) and KNOWNO ask :class:`Scorers`. In ``auto`` mode (the product):
a fixed ``threshold``/``qhat`` in the YAML means the LLM at that value; else the scorer with the most signal
decides -- the domain's heads (fitted from its ``calibration.yaml``) or, for a domain without them, the
cross-domain prior, and the LLM where its calibration shows more signal than the head. An uncalibrated LLM
never decides where a head exists, and never executes on a weak guess. In ``llm`` mode (test doubles that
script every node, the oracle) the LLM decides everything, as in the paper.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .calibration import Attached
from .conformal import UNCALIBRATED_QHAT
from .domain import Domain

MODES = ("auto", "llm")
UNCALIBRATED_SINGLETON = 0.5  # an uncalibrated LLM's KNOWNO runs a task only at P >= this


@dataclass
class Evidence:
    """A yes/no decision and where it came from (all of it goes on the trace)."""

    p_yes: float
    threshold: float
    scorer: str  # llm, head, prior, intent
    source: str  # calibrated, fixed, uncalibrated (...), cross-domain prior...
    informative: bool
    auc: float | None = None

    @property
    def decision(self) -> bool:
        return self.p_yes >= self.threshold


class Scorers:
    """One session's scorers (the semantic layer is loaded only when a head exists and mode is auto)."""

    def __init__(self, domain: Domain, calibration: Attached, mode: str = "auto"):
        if mode not in MODES:
            raise ValueError(f"scorers must be one of {MODES}, not {mode!r}")
        self.domain, self.calibration, self.mode = domain, calibration, mode
        self.heads = None
        self.warnings: list[str] = []
        self._cache: dict[tuple[str, str | None], Any] = {}
        if mode == "auto":
            self._load_heads()

    # -- loading ---------------------------------------------------------------------------------

    def _load_heads(self) -> None:
        try:
            from .semantic.store import PRIOR_PATH, HeadSet, heads_path
        except ImportError:  # pragma: no cover - ./setup.sh installs the semantic extra
            self.warnings.append("the semantic layer is not installed (pip install 'bt-action[semantic]'): "
                                 "the LLM decides alone")
            return
        own = heads_path(self.domain.path) if self.domain.path else None
        for path, what in ((own, "its own heads"), (PRIOR_PATH, "the cross-domain prior")):
            if path is None or not path.is_file():
                continue
            try:
                heads = HeadSet.load(path)
            except ValueError as exc:
                self.warnings.append(f"{exc}; ignored")
                continue
            if what == "its own heads" and self.domain.name not in heads.trained_on:
                self.warnings.append(f"{path} was fitted for {', '.join(heads.trained_on)}, not "
                                     f"{self.domain.name}; ignored")
                continue
            self.heads, self.heads_source = heads, what
            if what != "its own heads":
                self.warnings.append(f"domain {self.domain.name} has no heads of its own ({own}): decisions use "
                                     f"the cross-domain prior; run `bt-action calibrate --domain "
                                     f"{self.domain.name} --heads-only`")
            return

    @property
    def head_scorer(self) -> str:
        return "head" if getattr(self, "heads_source", "") == "its own heads" else "prior"

    # -- the situation ---------------------------------------------------------------------------

    def _situation(self, runtime: Any):
        from .semantic.encoder import default_encoder
        from .semantic.features import Situation, embeddings, featurize

        conversation = runtime.conversation()
        key = (conversation.user_input, conversation.previous_robot)
        if key not in self._cache:
            self._cache.clear()
            situation = Situation(*key)
            encoder = default_encoder()
            self._cache[key] = (featurize([situation], self.domain, encoder)[0],
                                embeddings([situation], encoder)[0])
        return self._cache[key]

    # -- yes/no ----------------------------------------------------------------------------------

    def yes_no(self, node: Any, runtime: Any) -> Evidence | None:
        """The deciding evidence when it is not the LLM; None means: ask the LLM (see :meth:`llm_rule`)."""
        prompt = node.params["prompt"]
        if self.mode == "llm" or node.params.get("threshold") is not None:
            return None
        if node.manifest.type == "confirm":
            intent = self.intent(runtime)
            if intent is not None:
                return intent
        head = self.heads.nodes.get(prompt) if self.heads else None
        fit, status = self.calibration.node(prompt)
        llm_wins = fit is not None and fit.informative and (head is None or not head.informative or
                                                           (fit.auc or 0) > (head.auc or 0))
        if head is None or llm_wins:
            return None
        if not head.informative and fit is not None and (fit.auc or 0) > (head.auc or 0):
            return None
        features, _ = self._situation(runtime)
        p = float(head.head.p(features)[0])
        scorer = self.head_scorer
        source = "fitted on the domain's calibration data" if scorer == "head" else \
            f"cross-domain prior ({', '.join(self.heads.trained_on)})"
        return Evidence(p, head.threshold, scorer, source, head.informative, head.auc)

    def llm_rule(self, node: Any) -> tuple[float, str, bool]:
        """The LLM's threshold, its source and whether the model is informative on the node."""
        if node.params.get("threshold") is not None:
            return float(node.params["threshold"]), "fixed", True
        fit, status = self.calibration.node(node.params["prompt"])
        if fit is None:
            return 0.5, status, True
        return fit.threshold, status, fit.informative

    def intent(self, runtime: Any) -> Evidence | None:
        """An answer to a proposal that reads as a plain yes or no (grounding of the reply, no model)."""
        from .grounding import ground
        from .semantic.intent import read_intent

        text = runtime.conversation().user_input
        g = ground(text, self.domain)
        intent = read_intent(text, bool(g.tasks or g.items or g.changes))
        if intent.kind is None:
            return None
        return Evidence(1.0 if intent.kind == "accept" else 0.0, 0.5, "intent",
                        f"the reply reads as {intent.kind}", True)

    # -- text ------------------------------------------------------------------------------------

    def text_usable(self, prompt: str) -> tuple[bool, str]:
        """Whether the model writes this prompt's text well enough to say it (its calibration measured
        that); a model never measured is trusted, and its text still passes the guard."""
        calibration = self.calibration.calibration
        fit = calibration.texts.get(prompt) if calibration else None
        if fit is None:
            return True, "not measured"
        return fit.usable, f"calibration: {fit.passed}/{fit.n} of the model's texts usable"

    # -- KNOWNO ----------------------------------------------------------------------------------

    def options(self, node: Any, runtime: Any, tasks: list) -> tuple[dict, float, str, str] | None:
        """(P per task id and None, q-hat, scorer, source) by similarity, or None: ask the LLM."""
        prompt = node.params["prompt"]
        if self.mode == "llm" or node.params.get("qhat") is not None or self.heads is None:
            return None
        fitted = self.heads.knowno.get(prompt)
        if fitted is None:
            return None
        from .semantic.encoder import default_encoder
        from .semantic.features import domain_texts

        features, embedding = self._situation(runtime)
        texts = domain_texts(self.domain, default_encoder())
        wanted = [t.id for t in tasks]
        index = {t: i for i, t in enumerate(texts.task_ids)}
        rows = texts.tasks[[index[t] for t in wanted]]
        probs = fitted.model.probs(features, embedding, wanted, rows)
        return probs, fitted.qhat, self.head_scorer, "similarity, q-hat fitted on out-of-fold scores"

    def llm_qhat(self, node: Any) -> tuple[float, str, int]:
        """KNOWNO's q-hat for the LLM (fixed, calibrated, or the uncalibrated default) and its option orders."""
        if node.params.get("qhat") is not None:
            return float(node.params["qhat"]), "fixed", node.params.get("permutations", 1)
        fit, status = self.calibration.qhat(node.params["prompt"])
        if fit is None:
            return UNCALIBRATED_QHAT, status, node.params.get("permutations", 1)
        return fit.qhat, status, node.params.get("permutations", fit.permutations)


def describe(scorers: Scorers) -> str:
    """One line for ``calibrate`` and the session's warnings: what decides in this domain."""
    if scorers.heads is None:
        return "the LLM alone (no heads)"
    path = scorers.heads.path or Path("?")
    return f"{scorers.heads_source} ({path})"
