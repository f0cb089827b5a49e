"""Planning leaves: KNOWNO task mapping, plan validation and execution."""

from __future__ import annotations

import random
import zlib

from py_trees.common import Status

from ..domain.plan import check_plan, parse_plan
from ..grounding.decide import task_items, tasks_using
from ..grounding.values import with_values
from ..grounding.words import stem
from ..registry import Port
from ..runtime.conformal import average, prediction_set
from ..runtime.retrieval import MAX_K, option_labels, rank
from ..runtime.scoring import UNCALIBRATED_SINGLETON
from .base import PROMPT, EngineBehaviour, leaf
from .dialogue import CATEGORY

NONE_OF_THESE = "none of these"
MAX_OFFERED = 4  # the most tasks one question offers (the prediction set's likeliest)
KNOWNO_QHAT = {"type": "number", "exclusiveMinimum": 0, "maximum": 1,
               "description": "Fixed q-hat for the LLM's letter probabilities; overrides calibration and heads "
                              "(uncalibrated default 0.8)."}


def task_dict(task) -> dict:
    """A known task as the blackboard holds it: id, title, description."""
    return {"id": task.id, "title": task.title, "description": task.description, "doing": task.doing}


def shortlisted(node: EngineBehaviour, top_k: int | None = None) -> list:
    """The tasks of the message's shortlist (see :mod:`engine.runtime.retrieval`), cut to the node's
    ``top_k`` likeliest where it sets one."""
    retrieved = node.runtime.retrieved()
    ids = list(retrieved.tasks)
    if top_k and len(ids) > top_k:
        if retrieved.whole:  # the whole catalogue in its own order: keep its likeliest, in that order
            ranked, _ = rank(node.runtime.domain, node.runtime.conversation().user_input,
                             node.runtime.conversation().previous_robot)
            keep = set(ranked[:top_k])
            ids = [t for t in ids if t in keep]
        else:
            ids = ids[:top_k]
    return [node.runtime.domain.tasks[t] for t in ids]


def shortlist_note(node: EngineBehaviour) -> str:
    """What the trace says of the message's shortlist: its size, the catalogue's, how it was ranked."""
    retrieved = node.runtime.retrieved()
    return "every task" if retrieved.whole else f"{len(retrieved.tasks)} of {retrieved.total} ({retrieved.source})"


def option_orders(tasks: list, seed_text: str, permutations: int) -> list[list]:
    """Deterministic option orders (seeded by the request), so a replayed call sees the same prompt."""
    rng = random.Random(zlib.crc32(seed_text.encode()))
    return [rng.sample(tasks, len(tasks)) for _ in range(max(1, permutations))]


def option_runs(node: EngineBehaviour, tasks: list, permutations: int) -> list[dict[str | None, float]]:
    """P(option) for each task id and ``None`` (none of these), one map per option order."""
    runtime = node.runtime
    runs = []
    for order in option_orders(tasks, runtime.conversation().user_input, permutations):
        options = [task_dict(t) for t in order] + [{"id": None, "title": NONE_OF_THESE, "description": ""}]
        letters = option_labels(len(options))
        listed = [{"letter": letter, **option} for letter, option in zip(letters, options)]
        probs = runtime.llm.choice(node.path, runtime.messages(node, node.params["prompt"], {"options": listed}),
                                   letters)
        runs.append({option["id"]: probs[letter] for letter, option in zip(letters, options)})
    return runs


@leaf("knowno", "action",
      "KNOWNO: score the known tasks (plus 'none of these') by option letter and keep the conformal "
      "prediction set (options with p >= 1 - q-hat); succeed with one task, fail otherwise (the tasks in "
      "the set are left as candidates for the follow-up question).",
      params={"prompt": PROMPT,
              "qhat": KNOWNO_QHAT,
              "permutations": {"type": "integer", "minimum": 1, "maximum": 5,
                               "description": "Average the option probabilities over this many option orders "
                                              "(one LLM call each; default: as calibrated, else 1)."},
              "top_k": {"type": "integer", "minimum": 2, "maximum": MAX_K,
                        "description": "Offer the model at most this many of the message's shortlist (the "
                                       "likeliest tasks by encoder similarity and grounding; default: the "
                                       "whole shortlist, whose size calibration fits)."}},
      required=("prompt",), prompt_params=("prompt",), template_vars=("options",),
      ports=(Port("task", "out", "The single task chosen.", "task"),
             Port("candidates", "out", "Tasks in the prediction set when it is not a singleton.", "candidates")),
      llm=True, answers="options")
class KnowNo(EngineBehaviour):
    """``knowno``: the conformal prediction set over the known tasks."""
    def run(self) -> Status:
        """SUCCESS with the task when the prediction set holds one; else FAILURE, the set's tasks as candidates."""
        runtime = self.runtime
        domain = runtime.domain
        probs, qhat, scorer, source, permutations = task_probabilities(self, self.params.get("top_k"))
        chosen = prediction_set(probs, qhat)
        if scorer == "llm" and source.startswith("uncalibrated") and len(chosen) == 1 and \
                probs[chosen[0]] < UNCALIBRATED_SINGLETON:
            # an uncalibrated model's weak favourite is no reason to act: ask among its top options instead
            chosen = sorted(probs, key=probs.get, reverse=True)[:3]
            source += f", no singleton below P {UNCALIBRATED_SINGLETON}"
        likeliest = set(sorted((t for t in chosen if t is not None), key=probs.get, reverse=True)[:MAX_OFFERED])
        real = [task_dict(domain.tasks[t]) for t in chosen if t in likeliest]  # an offer names at most four
        title = {t.id: t.title for t in domain.tasks.values()}
        runtime.note(self, probs={title.get(k, NONE_OF_THESE): round(v, 4) for k, v in probs.items()},
                     qhat=round(qhat, 4), qhat_source=source, scorer=scorer, permutations=permutations,
                     prediction_set=[title.get(k, NONE_OF_THESE) for k in chosen], shortlist=shortlist_note(self))
        if len(chosen) == 1 and real:
            self.write("task", real[0])
            self.write("candidates", [])
            return Status.SUCCESS
        self.write("candidates", real)
        return Status.FAILURE


def task_probabilities(node: EngineBehaviour, top_k: int | None):
    """P(option) for the known tasks (and None), by whichever scorer decides: (probs, q-hat, scorer, source,
    option orders asked)."""
    runtime = node.runtime
    tasks = shortlisted(node)
    by_similarity = runtime.scorers.options(node, runtime, tasks)
    if by_similarity is not None:
        probs, qhat, scorer, source = by_similarity
        return probs, qhat, scorer, source, 0
    tasks = shortlisted(node, top_k)
    qhat, source, permutations = runtime.qhat(node)
    return average(option_runs(node, tasks, permutations)), qhat, "llm", source, permutations


@leaf("shortlist", "action",
      "Write the known tasks the request most likely means (KNOWNO's prediction set, padded or cut to "
      "`least`..`most` by probability), to offer them by name; always succeeds.",
      params={"prompt": PROMPT,
              "least": {"type": "integer", "minimum": 1, "maximum": 10, "default": 2,
                        "description": "Offer at least this many tasks."},
              "most": {"type": "integer", "minimum": 1, "maximum": 10, "default": 4,
                       "description": "Offer at most this many tasks."},
              "qhat": KNOWNO_QHAT},
      required=("prompt",), prompt_params=("prompt",), template_vars=("options",),
      ports=(Port("candidates", "out", "The tasks to offer, most likely first.", "candidates"),
             Port("grounding", "in", "The grounding written by ground_request: when the request names items "
                                     "but no task, the tasks that use them (and not those it leaves out) "
                                     "come first.", "grounding")), llm=True,
      answers="letter")
class Shortlist(EngineBehaviour):
    """``shortlist``: the tasks the request most likely means, to offer by name."""
    def run(self) -> Status:
        """Write the prediction set's tasks, padded or cut to ``least``..``most``; SUCCESS."""
        domain = self.runtime.domain
        probs, qhat, scorer, source, _ = task_probabilities(self, None)
        ranked = [t for t in sorted(probs, key=probs.get, reverse=True) if t is not None]
        kept = [t for t in prediction_set(probs, qhat) if t is not None]
        least, most = self.params.get("least", 2), self.params.get("most", 4)
        grounding = self.read("grounding") or {}
        doing = doing_what_is_said(ranked, grounding, domain)
        if doing and len(doing) < len(ranked):  # "bring me something": the tasks that bring come first
            ranked, kept = doing + [t for t in ranked if t not in doing], doing + [t for t in kept if t not in doing]
        kind = of_a_kind_said(ranked, grounding, domain)
        if kind and len(kind) < len(ranked):  # "just a coffee": the tasks using an item of that kind first
            ranked, kept = kind + [t for t in ranked if t not in kind], [t for t in kept if t in kind] or kind
        fitting = using_what_is_named(ranked, grounding, domain)
        if fitting and len(fitting) < len(ranked):  # the tasks that use what it names come first
            ranked, kept = fitting + [t for t in ranked if t not in fitting], fitting
        chosen = [t for t in ranked if t in kept][:most]
        chosen += [t for t in ranked if t not in chosen][:max(0, least - len(chosen))]
        self.write("candidates", [task_dict(domain.tasks[t]) for t in chosen])
        self.runtime.note(self, scorer=scorer, qhat_source=source,
                          shortlist=[domain.tasks[t].title for t in chosen], retrieved=shortlist_note(self))
        return Status.SUCCESS


def doing_what_is_said(tasks: list[str], grounding: dict, domain) -> list[str]:
    """Of ``tasks``, in order, those whose title begins with a verb the request says ("bring me something":
    the tasks that bring); empty when the request names a task."""
    if grounding.get("tasks"):
        return []
    said = {stem(w) for w in grounding.get("words", [])}
    return [t for t in tasks if domain.tasks[t].doing and stem(domain.tasks[t].title.split()[0]) in said]


def of_a_kind_said(tasks: list[str], grounding: dict, domain) -> list[str]:
    """Of ``tasks``, those using an item of a kind the request names ("just a coffee": the drinks made with an
    item of kind coffee), plainest first: a request that names only the kind says nothing of what else goes
    in, so the tasks that use the fewest items are its likeliest readings (ties keep ``tasks``' order);
    empty when the request names a task or an item."""
    if grounding.get("tasks") or grounding.get("items"):
        return []
    said = {stem(w) for w in grounding.get("words", [])}
    kinds = {k for k in domain.item_kinds if stem(k) in said}
    wanted = {name for name, item in domain.items.items() if item.kind in kinds}
    members = [t for t in tasks if task_items(t, domain) & wanted] if wanted else []
    return sorted(members, key=lambda t: len(task_items(t, domain)))


def using_what_is_named(tasks: list[str], grounding: dict, domain) -> list[str]:
    """Of ``tasks``, in order, those whose steps use every item a request names without naming a task ("the
    one with the lid", "something with ice") and none it leaves out ("anything without X"); empty when the
    request names a task or no item."""
    if grounding.get("tasks"):
        return []
    removed = [c["item"] for c in grounding.get("changes", []) if c.get("op") == "remove" and c.get("item")]
    wanted = [i for i in grounding.get("items", []) if i not in removed]
    return tasks_using(wanted, domain, tasks, without=removed) if wanted or removed else []


@leaf("validate_plan", "condition",
      "Check a plan against the domain (actions, arguments, bounds, item flow, how plans end); "
      "succeed when valid, else write the problems.",
      ports=(Port("plan", "in", "The plan to check.", "plan"),
             Port("errors", "out", "Where to write the problems found.", "plan_errors"),
             Port("output", "out", "Where to copy the plan once it passes (e.g. the proposal awaiting "
                                   "confirmation), so a draft that fails never looks proposed.")))
class ValidatePlan(EngineBehaviour):
    """``validate_plan``: check a plan against the domain."""
    def run(self) -> Status:
        """SUCCESS when the plan checks (written to output); else FAILURE, the problems written."""
        value = self.read("plan")
        plan = None
        try:
            plan = parse_plan(value)
            problems = check_plan(plan, self.runtime.domain).messages()
        except ValueError as exc:
            problems = [str(exc)]
        self.runtime.propose(plan, problems)
        self.write("errors", problems)
        if not problems:
            self.write("output", value)
        self.runtime.note(self, valid=not problems, problems=problems)
        return Status.FAILURE if problems else Status.SUCCESS


@leaf("execute", "action",
      "Hand a known task or a validated plan to the robot's executor; the task is done.",
      params={"category": CATEGORY},
      ports=(Port("task", "in", "Key of a known task id to run.", None),
             Port("plan", "in", "Key of a validated plan to run.", None),
             Port("bound", "in", "Key of the task's bound parameter values (written by fill_parameters); the "
                                  "task's when `task` is not given. Without it a task runs with its defaults.",
                  None)))
class Execute(EngineBehaviour):
    """``execute``: hand a known task or a validated plan to the executor."""
    def run(self) -> Status:
        """Execute the task or plan and say so; FAILURE when there is none or the runtime refuses it."""
        domain = self.runtime.domain
        task_value = self.read("task") if "task" in self.params else None
        plan_value = self.read("plan") if "plan" in self.params else None
        bound = self.read("bound") if "bound" in self.params else None
        bound = bound if isinstance(bound, dict) else {}
        task_value = task_value or (bound.get("task") if "task" not in self.params else None)
        task = domain.tasks.get(task_value["id"] if isinstance(task_value, dict) else task_value) \
            if task_value else None
        plan = parse_plan(plan_value) if plan_value else None
        if task is None and plan is None:
            self.runtime.note(self, error="nothing to execute")
            return Status.FAILURE
        values = dict(bound.get("values") or {}) if task is not None and bound.get("task") == task.id else None
        if not self.runtime.execute(self, plan, task, self.params.get("category"), params=values):
            return Status.FAILURE  # refused (not what the user was shown, or not valid): the robot said why
        what = task.title if task else ((plan.title if plan else None) or "the new plan")
        if task is not None and task.params and plan is None:
            what += f" ({with_values(task, task.complete(values))})"
        doing = task.doing if task is not None else \
            any(t.doing and what.startswith(t.title + " ") for t in domain.tasks.values()) or \
            any(f"{what} ".startswith(a.replace("_", " ") + " ") for a in domain.actions)  # "tidy ... without X"
        self.runtime.say(f"Great, I will {what} now." if doing else f"Great, I will start on {what} now.")
        return Status.SUCCESS
