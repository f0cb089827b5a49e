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
from typing import Any

import numpy as np

from ..domain import Domain
from .calibration_data import Attached
from .conformal import UNCALIBRATED_QHAT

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
        """Whether P(yes) reaches the threshold."""
        return self.p_yes >= self.threshold


class Scorers:
    """One session's scorers (the semantic layer is loaded only when a head exists and mode is auto)."""

    def __init__(self, domain: Domain, calibration: Attached, mode: str = "auto", heads: Any = None):
        if mode not in MODES:
            raise ValueError(f"scorers must be one of {MODES}, not {mode!r}")
        self.domain, self.calibration, self.mode = domain, calibration, mode
        # HeadSets (semantic.store, imported only when a head is used)
        self.heads: Any = None
        self.prior: Any = None
        self.warnings: list[str] = []
        self._cache: dict[tuple, Any] = {}
        self._bank_cache: tuple[Any, list] | None = None
        if heads is not None:  # given (calibration measures a tree with heads that never saw the example)
            self.heads, self.heads_source = heads, "given"
        elif mode == "auto":
            self._load_heads()

    # -- loading ---------------------------------------------------------------------------------

    def _load_heads(self) -> None:
        try:
            from ..semantic.store import PRIOR_PATH, HeadSet, heads_path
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
            if what != "its own heads":
                self.prior = heads
                if self.heads is not None:
                    return
            self.heads, self.heads_source = heads, what
            if what == "its own heads":
                self.warnings.append(f"decisions use {self.domain.name}'s heads ({path}); the model decides a "
                                     f"check only where its calibration shows more signal")
            if what != "its own heads":
                self.warnings.append(f"domain {self.domain.name} has no heads of its own ({own}): decisions use "
                                     f"the cross-domain prior; run `bt-action calibrate --domain "
                                     f"{self.domain.name} --heads-only`")

    # -- the situation ---------------------------------------------------------------------------

    def _situation(self, runtime: Any, heads: Any = None):
        from ..semantic.encoder import default_encoder
        from ..semantic.features import Situation, embeddings, featurize, neighbours

        conversation = runtime.conversation()
        heads = heads or self.heads
        key = (conversation.user_input, conversation.previous_robot, heads.uses_neighbours)
        if key not in self._cache:
            self._cache.clear()
            situation = Situation(*key[:2])
            encoder = default_encoder()
            features, embedding = featurize([situation], self.domain, encoder)[0], embeddings([situation], encoder)
            if heads.uses_neighbours:
                bank, categories = self._bank(encoder)
                features = np.concatenate([features, neighbours(embedding, bank, categories)[0]])
            self._cache[key] = (features, embedding[0])
        return self._cache[key]

    def use_bank(self, embeddings: Any, categories: list) -> None:
        """Take these labelled requests as the neighbour bank (calibration: those of the other folds only)."""
        self._bank_cache = (embeddings, categories)
        self._cache.clear()

    def _bank(self, encoder: Any):
        """The domain's labelled calibration requests and the shipped small talk, embedded (for the neighbour
        features)."""
        if self._bank_cache is None:
            from ..evaluation.fit_llm import load_examples
            from ..semantic.small_talk import CATEGORY, small_talk

            examples, _ = load_examples(self.domain)
            chatter = small_talk()
            self._bank_cache = (encoder.embed([*(e.user for e in examples), *chatter]),
                                [*(e.category for e in examples), *[CATEGORY] * len(chatter)])
        return self._bank_cache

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
        head, heads = self._node_head(prompt)
        fit, _ = self.calibration.node(prompt)
        if head is None or _llm_beats(fit, head):
            return None
        features, _ = self._situation(runtime, heads)
        p = float(head.head.p(features)[0])
        scorer = "prior" if heads.is_prior else "head"
        source = "fitted on the domain's calibration data" if scorer == "head" else \
            f"cross-domain prior ({', '.join(heads.trained_on)})"
        return Evidence(p, head.threshold, scorer, source, head.informative, head.auc)

    def _node_head(self, prompt: str):
        """The domain's head for a prompt, or the prior's where the domain's carries no signal and the prior's
        does; with the head set it belongs to."""
        own = self.heads.nodes.get(prompt) if self.heads else None
        prior = self.prior.nodes.get(prompt) if self.prior else None
        if own is not None and (own.informative or prior is None or not prior.informative):
            return own, self.heads
        if prior is not None:
            return prior, self.prior
        return None, None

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
        from ..grounding import ground
        from ..semantic.intent import hesitates, read_intent

        text = runtime.conversation().user_input
        g = ground(text, self.domain)
        intent = read_intent(text, bool(g.tasks or g.items or g.changes))
        if hesitates(intent, text):  # nothing runs on a "hmm, I'm not so sure", whatever a head makes of it
            return Evidence(0.0, 0.5, "intent", "the reply hesitates: it is no acceptance", True)
        if intent.kind is None:
            return None
        return Evidence(1.0 if intent.kind == "accept" else 0.0, 0.5, "intent",
                        f"the reply reads as {intent.kind}", True)

    # -- what the model writes ------------------------------------------------------------------------------------

    def model_writes(self, prompt: str, checked: bool = False) -> tuple[bool, str]:
        """Whether what the model writes for this prompt (a text to say, an edit or a plan as JSON) is worth
        asking for: no where its calibration found its texts unusable, or found it carrying signal on fewer
        than half of its checks; a model this domain never measured is judged by its calibrations on the
        other shipped domains (its texts are not said where it carried signal on fewer than half of their
        checks on every one), except for what is ``checked`` (plans and edits, which the checker validates
        before anyone sees them); a model measured nowhere is trusted (its text still passes the guard, its
        plans the checker). In ``llm`` mode the model is always asked."""
        if self.mode == "llm":
            return True, "the model decides (scorers: llm)"
        calibration = self.calibration.calibration
        fit = calibration.texts.get(prompt) if calibration else None
        if fit is not None:
            return fit.usable, f"calibration: {fit.passed}/{fit.n} of the model's texts usable"
        if calibration is not None and calibration.nodes and _weak(calibration):
            informative = sum(f.informative for f in calibration.nodes.values())
            return False, (f"the model carries signal on only {informative} of its {len(calibration.nodes)} "
                           f"calibrated checks: its text is not trusted either")
        elsewhere = [c for c in self.calibration.elsewhere if c.nodes] if calibration is None and not checked else []
        if elsewhere and all(_weak(c) for c in elsewhere):
            return False, (f"not calibrated on this domain, and on {', '.join(c.domain for c in elsewhere)} the "
                           f"model carries signal on fewer than half of its checks: its text is not trusted")
        return True, "not measured"

    # -- KNOWNO ----------------------------------------------------------------------------------

    def options(self, node: Any, runtime: Any, tasks: list) -> tuple[dict, float, str, str] | None:
        """(P per task id and None, q-hat, scorer, source) by similarity, or None: ask the LLM."""
        prompt = node.params["prompt"]
        if self.mode == "llm" or node.params.get("qhat") is not None or self.heads is None:
            return None
        fitted, heads = self._knowno_head(prompt)
        if fitted is None:
            return None
        from ..semantic.encoder import default_encoder
        from ..semantic.features import domain_texts

        referent = self._bare_reply(runtime)
        if referent is not False:  # "yes" / "that one": the task it refers to, or none
            probs = {t.id: float(t.id == referent) for t in tasks}
            probs[None] = float(referent is None)
            return probs, fitted.qhat, "intent", "a bare reply: the task the robot's last message named, if one"
        features, embedding = self._situation(runtime, heads)
        texts = domain_texts(self.domain, default_encoder())
        wanted = [t.id for t in tasks]
        index = {t: i for i, t in enumerate(texts.task_ids)}
        rows = texts.tasks[[index[t] for t in wanted]]
        probs = fitted.model.probs(features, embedding, wanted, rows)
        return probs, fitted.qhat, "prior" if heads.is_prior else "head", \
            "similarity, q-hat fitted on out-of-fold scores"

    def _knowno_head(self, prompt: str):
        """The domain's KNOWNO model, or the prior's where the prior keeps coverage with smaller sets."""
        own = self.heads.knowno.get(prompt) if self.heads else None
        prior = self.prior.knowno.get(prompt) if self.prior else None

        def key(k):
            return (k.coverage or 0) >= 0.85, -(k.set_size or 99)

        if own is not None and (prior is None or key(own) >= key(prior)):
            return own, self.heads
        return (prior, self.prior) if prior is not None else (None, None)

    def _bare_reply(self, runtime: Any) -> str | None | bool:
        """See :func:`engine.semantic.intent.referent`."""
        from ..semantic.intent import referent

        conversation = runtime.conversation()
        return referent(conversation.user_input, conversation.previous_robot, self.domain)

    def llm_qhat(self, node: Any) -> tuple[float, str, int]:
        """KNOWNO's q-hat for the LLM (fixed, calibrated, or the uncalibrated default) and its option orders."""
        if node.params.get("qhat") is not None:
            return float(node.params["qhat"]), "fixed", node.params.get("permutations", 1)
        fit, status = self.calibration.qhat(node.params["prompt"])
        if fit is None:
            return UNCALIBRATED_QHAT, status, node.params.get("permutations", 1)
        return fit.qhat, status, node.params.get("permutations", fit.permutations)


def _llm_beats(fit: Any, head: Any) -> bool:
    """Whether the calibrated LLM decides a check instead of its head: it carries signal where the head does
    not, or its AUC is higher while it carries signal or the head does not either."""
    if fit is None:
        return False
    higher = (fit.auc or 0) > (head.auc or 0)
    return (fit.informative and (not head.informative or higher)) or (not head.informative and higher)


def _weak(calibration) -> bool:
    """Whether a model's calibration found signal on fewer than half of its checks."""
    return sum(f.informative for f in calibration.nodes.values()) * 2 < len(calibration.nodes)
