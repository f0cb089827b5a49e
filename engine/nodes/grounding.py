"""Catalogue-grounding leaves: parse the request against the domain (no LLM call) and guard on the result."""

from __future__ import annotations

from py_trees.common import Status

from ..domain.edit import Edit
from ..domain.planner import PlanError, apply_edit
from ..grounding import Decision, decide, ground, similarity, sound, stem, tokenize
from ..grounding.actions import action_verbs, verb_forms
from ..grounding.decide import asks_about_something_else, asks_for_options, lacking, revision, social
from ..grounding.lexicon import lexicon
from ..grounding.parse import PARTICLES
from ..grounding.words import CHATTER, FILLER, GLUE, OPS_WORDS, VAGUE, is_vague
from ..registry import Port
from ..runtime.context import Conversation
from .base import EngineBehaviour, leaf
from .planning import task_dict

DECIDES = ["clear", "modification", "infeasible", "ambiguous", "fallback"]  # fallback: small talk alone
LOOSE = ["stray", "unnamed", "doubts", "edit_words", "tasks", "unknown", "items", "changes", "quantities", "only"]
# Edit words that change a task whatever follows them; "with", "no", "just", "more" also sit in task names
# and everyday requests, so alone they say nothing.
EDIT_WORDS = OPS_WORDS - {"with", "no", "just", "more", "hold", "leave", "change", "rather", "times", "topped",
                          "plus"}


@leaf("ground_request", "action",
      "Parse the user's latest message against the domain's catalogue (tasks, items, quantities, edit words, "
      "offered options) without an LLM call, and write the grounding with its decision (null when unsure; "
      "fallback for small talk alone, whose kinds go in 'social').",
      ports=(Port("output", "out", "Where to write the grounding (a plain dict with a 'decision').", "grounding"),
           Port("offered", "in", "Key holding the tasks just offered (task dicts or ids); by default the tasks "
                                 "named in the robot's previous message.")))
class GroundRequest(EngineBehaviour):
    """``ground_request``: parse the request against the catalogue, with no LLM call."""
    def run(self) -> Status:
        """Write the grounding of the latest message with its strict and lenient decisions; SUCCESS."""
        conversation, domain = self.runtime.conversation(), self.runtime.domain
        offered = self.read("offered")
        ids = [o["id"] if isinstance(o, dict) else str(o) for o in offered] if offered else None
        previous = _previous_robot(conversation)
        grounding = ground(conversation.user_input, domain, offered=ids, previous=previous)
        talk, asks = social(grounding, domain), asks_for_options(grounding, domain)
        decision = decide(grounding, domain)
        if talk and decision is not None and decision.category == "infeasible":
            decision = None  # "have a good day" asks for no day to be made
        decision = decision or _answer(conversation.user_input, previous, domain) or \
            (Decision("fallback") if talk or asks_about_something_else(grounding, domain) else None)
        decision = _beyond_limits(decision, domain)
        lenient = decision or decide(grounding, domain, lenient=True)
        beyond = _beyond_limits(lenient, domain) if lenient is not decision else lenient  # the sure one is checked
        limits = beyond if beyond is not lenient else None
        named = lenient if lenient and _names_its_task(grounding, lenient, domain) else None
        self.write("output", {**grounding.as_dict(), "decision": decision.as_dict() if decision else None,
                              "lenient": lenient.as_dict() if lenient else None,
                              "named": named.as_dict() if named else None,
                              "limits": limits.as_dict() if limits else None, "social": list(talk),
                              **{reading: Decision("ambiguous").as_dict() if asks == reading else None
                                 for reading in ("catalogue", "pick")},
                              "in_part": _named_in_part(grounding, domain), "lacking": lacking(grounding, domain)})
        self.runtime.note(self, tasks=[m.task for m in grounding.tasks], items=list(grounding.items),
                          changes=list(grounding.changes), unknown=[u["text"] for u in grounding.unknown],
                          doubts=list(grounding.doubts), stray=list(grounding.stray),
                          decision=decision.category if decision else None)
        return Status.SUCCESS


def _names_its_task(grounding, decision: Decision, domain) -> bool:
    """Whether a best reading rests on the task the message names (not on an analogy) and the message has no
    vague word ("something with nuts"), so that it may be proposed before any check is asked."""
    vague = VAGUE | lexicon(domain).vague
    toks = list(grounding.words)
    return decision.task in {m.task for m in grounding.tasks} and \
        not any(is_vague(toks, k) or stem(t) in vague for k, t in enumerate(toks))


def _named_in_part(grounding, domain) -> dict | None:
    """Ambiguous among the tasks a message names only in part ("the X one or the Y one"), when it names two
    to four of them and no task in full: the candidates to offer once no plan or check settled it. One task
    is asked about ("Did you mean the X?") where two or more words of its title are said and no change was
    asked of it (a change the planner could not make is declined with its reason)."""
    tasks = list(dict.fromkeys([*grounding.partial, *grounding.heads]))
    if grounding.tasks or not 1 <= len(tasks) <= 4:
        return None
    if len(tasks) == 1:
        said = {stem(w) for w in grounding.words if w not in FILLER | GLUE}
        title = {stem(w) for w in domain.tasks[tasks[0]].title.lower().split()}
        if grounding.changes or len(title & said) < 2:
            return None
    return Decision("ambiguous", candidates=tuple(tasks)).as_dict()


def _beyond_limits(decision: Decision | None, domain) -> Decision | None:
    """A change whose plan would ask for more than the domain's limits or stock allow is infeasible, with why
    ("this would need 10 bags and there are only 4 in stock"); any other decision as it is."""
    if decision is None or decision.category != "modification" or decision.edit is None:
        return decision
    try:
        apply_edit(decision.edit, domain)
    except PlanError as exc:
        if exc.limit:
            why = str(exc).split(";")[0]
            return Decision("infeasible", decision.task, decision.edit, reason=why[:1].upper() + why[1:])
    return decision


PREVIOUS_CHARS = 2000  # of the robot's previous message, read for the options it offered (~70 ms at most)


def _answer(text: str, previous: str | None, domain) -> Decision | None:
    """A plain "yes" to a robot message that named exactly one task ("Did you mean the X?"): that task."""
    try:
        from ..semantic.intent import read_intent, referent
    except ImportError:  # pragma: no cover - the semantic extra is installed by ./setup.sh
        return None
    task = referent(text, previous, domain)
    if isinstance(task, str) and read_intent(text).kind == "accept":
        return Decision("clear", task)
    return None


def _previous_robot(conversation: Conversation) -> str | None:
    """The robot's message just before the user's latest one, if that is how the conversation stands (its
    first ``PREVIOUS_CHARS`` characters: offers are short, and a model's endless answer must not stall
    the next turn)."""
    previous = conversation.previous_robot
    return previous[:PREVIOUS_CHARS] if previous is not None else None


@leaf("catalogue_guard", "condition",
      "Succeed when catalogue grounding decided the given category (no LLM call), writing what goes with it; "
      "fail otherwise, also when grounding was unsure.",
      params={"decides": {"enum": DECIDES, "description": "The category this guard lets through."},
              "reading": {"enum": ["sure", "lenient", "named", "limits", "catalogue", "pick", "in_part"],
                          "default": "sure",
                          "description": "Grounding's sure decision; or its best reading despite doubts (to "
                                         "propose an edit once a check has found the request is a change); or "
                                         "that reading where it rests on the task the message names and no vague "
                                         "word (to propose before any check); or the best reading's change found "
                                         "beyond the domain's limits or stock (infeasible, with why); or a "
                                         "message asking for the choices ('what can you do?'; catalogue) or "
                                         "for a pick among them ('anything sweet?', 'what would you "
                                         "suggest?'; pick), read as ambiguous with no candidates; or "
                                         "the two to four tasks a message names only in part, as candidates "
                                         "(ambiguous; to offer them once nothing else settled the request)."}},
      required=("decides",),
      ports=(Port("grounding", "in", "The grounding written by ground_request.", "grounding"),
             Port("task", "out", "The known task (clear, modification).", "task"),
             Port("edit", "out", "The edit of the task (modification).", "edit"),
             Port("candidates", "out", "The candidate tasks (ambiguous).", "candidates"),
             Port("reason", "out", "Why it cannot be done, in words (infeasible).", "reason")))
class CatalogueGuard(EngineBehaviour):
    """``catalogue_guard``: succeed when grounding decided the given category."""
    def run(self) -> Status:
        """SUCCESS, writing the task, edit, candidates and reason, when the decision is ``decides``."""
        wanted = self.params["decides"]
        reading = self.params.get("reading", "sure")
        reading = "decision" if reading == "sure" else reading  # the blackboard's key of the sure decision
        decision = (self.read("grounding") or {}).get(reading)
        if not decision or decision["category"] != wanted:
            self.runtime.note(self, decides=wanted, decision=decision["category"] if decision else None)
            return Status.FAILURE
        tasks = self.runtime.domain.tasks
        if decision["task"]:
            self.write("task", task_dict(tasks[decision["task"]]))
        if decision["edit"]:
            self.write("edit", decision["edit"])
        if wanted in ("clear", "ambiguous"):
            self.write("candidates", [task_dict(tasks[t]) for t in decision["candidates"]])
        if decision["reason"]:
            self.write("reason", decision["reason"])
        self.runtime.note(self, decides=wanted, decision=wanted, task=decision["task"],
                          candidates=decision["candidates"], reason=decision["reason"] or None)
        return Status.SUCCESS


@leaf("revise_proposal", "condition",
      "Succeed when the answer to a proposed edit asks a change of it and names no other task ('yes, but "
      "without the X too', 'with oat milk instead'), writing the revised edit; with `as_it_is`, only when the "
      "answer comes back to the task as it is ('no, make it plain'); fail otherwise (no LLM call).",
      params={"as_it_is": {"type": "boolean", "default": False,
                           "description": "Succeed only when the revised edit changes nothing: the answer asks "
                                          "for the known task itself; otherwise only when it changes something."}},
      ports=(Port("edit", "in", "The edit proposed.", "edit"),
             Port("output", "out", "Where to write the revised edit.", "edit"),
             Port("task", "out", "The task the edit changes.", "task")))
class ReviseProposal(EngineBehaviour):
    """``revise_proposal``: an answer to a proposal that changes it."""
    def run(self) -> Status:
        """SUCCESS with the revised edit written, else FAILURE."""
        domain = self.runtime.domain
        proposed = self.read("edit")
        if not proposed:
            self.runtime.note(self, revised=None, why="no edit was proposed")
            return Status.FAILURE
        edit = Edit.from_dict(proposed) if isinstance(proposed, dict) else proposed
        revised = revision(edit, ground(self.runtime.conversation().user_input, domain), domain)
        self.runtime.note(self, revised=revised.as_dict() if revised else None)
        if revised is None or revised.is_empty != bool(self.params.get("as_it_is")):
            return Status.FAILURE
        self.write("output", revised.as_dict())
        self.write("task", task_dict(domain.tasks[revised.base_task]))
        return Status.SUCCESS


@leaf("asks_anew", "condition",
      "Succeed when the answer to a proposal names a known task in full: a new request ('no wait, the X "
      "instead'), so the tree drops the proposal and takes the message as one; fail otherwise (no LLM call).")
class AsksAnew(EngineBehaviour):
    """``asks_anew``: an answer to a proposal that is a new request."""
    def run(self) -> Status:
        """SUCCESS when the message names a known task in full, else FAILURE."""
        named = [m.task for m in ground(self.runtime.conversation().user_input, self.runtime.domain).tasks]
        self.runtime.note(self, names=named)
        return Status.SUCCESS if named else Status.FAILURE


@leaf("grounding_accounts", "condition",
      "Succeed when catalogue grounding placed every word of the request and the request names the task, at "
      "least in part (no stray words, unknown things, doubts, edit words, other tasks or items outside the "
      "task): a decision made by a head or a model may then be acted on at once; fail otherwise, so the tree "
      "asks before it acts.",
      params={"ignore": {"type": "array", "items": {"enum": LOOSE}, "uniqueItems": True,
                         "description": "Kinds of loose ends that do not count (e.g. [stray, doubts]: only a "
                                        "change or a thing the task lacks makes the guard fail)."},
              "always": {"type": "boolean", "default": False,
                         "description": "Look at grounding also where the model decides every node (scorers: "
                                        "llm), which the guard otherwise trusts."}},
      ports=(Port("grounding", "in", "The grounding written by ground_request.", "grounding"),
             Port("task", "in", "The task about to be acted on (its items are accounted for).", "task"),
             Port("others", "out", "Where to write the other tasks the request names in part (to ask about "
                                   "them too: \"the X, or the Y?\").", None)))
class GroundingAccounts(EngineBehaviour):
    """``grounding_accounts``: succeed when grounding accounts for every word of the request."""
    def run(self) -> Status:
        """SUCCESS when nothing is left loose (or the model decides every node), else FAILURE."""
        ends = self.loose_ends()
        tasks = self.runtime.domain.tasks
        others = [task_dict(tasks[t]) for t in ends["unnamed"] if t in tasks and t != _task_id(self.read("task"))
                  and self._shares_a_name_word(tasks[t])][:3]
        self.write("others", others)
        if self.runtime.scorers.mode == "llm" and not self.params.get("always"):  # the model decides every node
            self.runtime.note(self, unplaced={}, trusted="the model decides (scorers: llm)")
            return Status.SUCCESS
        loose = {kind: found for kind, found in ends.items() if found and kind not in self.params.get("ignore", ())}
        self.runtime.note(self, unplaced=loose, **({"others": [o["title"] for o in others]} if others else {}))
        return Status.FAILURE if loose else Status.SUCCESS

    def _shares_a_name_word(self, task) -> bool:
        """Whether the request says a word of the task's names that is more than a verb or a particle ("tea"
        of a chai tea latte, not "put" or "away")."""
        said = {stem(w) for w in (self.read("grounding") or {}).get("words", [])}
        plain = GLUE | FILLER | PARTICLES | lexicon(self.runtime.domain).verbs
        return bool((_name_words(task) & said) - plain)

    def loose_ends(self) -> dict[str, list[str]]:
        """What grounding could not tie to the task, by kind (see ``LOOSE``)."""
        g = self.read("grounding") or {}
        task_id = _task_id(self.read("task")) or ""
        steps = self.runtime.domain.tasks[task_id].steps if task_id in self.runtime.domain.tasks else ()
        used = {str(a) for step in steps for a in step.args}
        names = _name_words(self.runtime.domain.tasks[task_id]) if task_id in self.runtime.domain.tasks else set()
        strays = [w for w in g.get("stray", []) if w.lower() not in CHATTER and not _sounds_like_any(w, names)]
        changes = g.get("changes", [])
        ops = [w for w in tokenize(g.get("text", "")) if w in EDIT_WORDS] if not changes else []
        mentioned = {m["task"] for m in g.get("tasks", [])}
        named = mentioned | set(g.get("partial", [])) | set(g.get("heads", []))
        return {"stray": strays, "doubts": list(g.get("doubts", [])), "edit_words": ops,
                "only": _only_some(g.get("text", ""), steps, self.runtime.domain),
                "unnamed": ([] if task_id in named else [str(task_id)]) +
                           ([] if task_id in mentioned else sorted(named - {task_id})),  # others it may be
                "tasks": sorted(mentioned - {task_id}),
                "unknown": [u["text"] for u in g.get("unknown", [])],
                "items": [i for i in g.get("items", []) if i not in used],
                "changes": [str(c.get("op")) for c in g.get("changes", [])],
                "quantities": [q.get("text") or str(q.get("value")) for q in g.get("quantities", [])
                               if not (q.get("of") == "task" and q.get("value") == 1)]}


def _task_id(task: dict | str | None) -> str | None:
    """The id of a task port's value (a task's dict or its id)."""
    return task["id"] if isinstance(task, dict) else task


def _only_some(text: str, steps, domain) -> list[str]:
    """ "just"/"only" before the verb of one of the task's actions when the task does more than that ("just sand
    the board" of a task that sands and paints): the words, else nothing."""
    verbs = {a: v for a, v in action_verbs(domain).items() if a in {s.action for s in steps}}
    toks = tokenize(text)
    found = []
    for i, word in enumerate(toks[:-1]):
        named = {a for a, v in verbs.items() if verb_forms(stem(toks[i + 1])) & v}
        if word in ("just", "only") and named and len(verbs) > len(named):
            found.append(f"{word} {toks[i + 1]}")
    return found


def _name_words(task) -> set[str]:
    """The stemmed words of a task's names."""
    texts = [task.id.replace("_", " "), task.title, *task.aliases]
    return {stem(t) for text in texts for t in tokenize(text) if t.isalpha()}


def _sounds_like_any(word: str, words: set[str]) -> bool:
    """A speech-to-text slip of one of ``words`` (a task's names: "stares" for "stairs"), a filler word, or a
    misspelt one of five letters or more that sounds or starts like it; a word that only sounds like a filler
    ("thingy" like "think"), a short word one letter off one ("kids" and "kind") or another word one letter
    off ("small" and "shall") is not noise."""
    said = stem(word.lower())
    key = sound(said)
    if any(said == w or similarity(said, w) >= 0.8 or (len(said) >= 4 and len(key) >= 3 and key == sound(w))
           for w in words):
        return True
    if word.lower() in FILLER or said in FILLER:
        return True
    return len(said) >= 5 and any(similarity(said, w) >= 0.8 and (sound(w) == key or said[:2] == w[:2])
                                  for w in FILLER)  # "pleese"; "kids" is no "kind", "small" no "shall"
