"""Task parameters: bind the chosen known task's parameters from what the user says, asking about one that is
left open (no default, several values) before anything runs."""

from __future__ import annotations

from py_trees.common import Status

from ..domain.model import Param, Task, or_list
from ..grounding import ground
from ..grounding.values import counted, read_values, say_value
from ..registry import Port
from .base import EngineBehaviour, leaf

REPLY_OPENERS = {"yes", "yeah", "yep", "yup", "sure", "ok", "okay", "no", "nope", "nah"}  # a reply to a question


def question(task: Task, param: Param) -> str:
    """What the robot asks about an open parameter: "Which box: the small box or the large box?",
    "How many slices (1 to 6)?" (a count by what it counts: "How many hangers (1 to 8)?")."""
    name = param.name.replace("_", " ")
    allowed = list(task.allowed.get(param.name, ()))
    if param.type == "number":
        return f"How many {counted(task, param)} ({param.min} to {param.max})?"
    article = "the " if param.type == "item" else ""
    shown = [article + say_value(param, v) for v in allowed]
    return f"Which {name}: {or_list(shown)}?" if len(shown) <= 6 else \
        f"Which {name}: {', '.join(shown[:6])} or another?"


def beyond_bounds(task: Task, param: Param, value: int) -> str:
    """Why a number said for a task's parameter cannot be done, with its bounds, worded as an action's measure
    beyond its bounds is ("11 hangers is outside what I can bring (1 to 8 hangers)")."""
    thing = counted(task, param)
    verb = task.title.split()[0].lower() if task.doing else "do"
    return f"{value} {thing} is outside what I can {verb} ({param.min} to {param.max} {thing})"


@leaf("fill_parameters", "action",
      "Bind the parameters of the chosen known task from the user's message without an LLM call (an item's "
      "name or synonym, a choice's value, a number before its name or unit; a parameter it does not name takes "
      "its default) and write them for `execute`; succeed once each is bound. A parameter left open (no default "
      "and several values, or several named) is asked about, and the robot waits (RUNNING). With `answering: "
      "true` the node reads the answer to that question (also 'the large one', 'the second'): it fails when "
      "no question waits, or when the answer gives no value (the question is dropped: the message is a new "
      "request).",
      params={"answering": {"type": "boolean", "default": False,
                            "description": "Read the answer to a question this node asked in the turn before, "
                                           "instead of the request's task."}},
      ports=(Port("task", "in", "The known task chosen (a task dict or id); not read when answering.", "task"),
             Port("output", "out", "Where to write the bound values, {task: id, values: {name: value}}, which "
                                   "`execute` reads through its `bound` port.", "task_params"),
             Port("pending", "out", "Where the open question waits for its answer (the task, the values read "
                                    "so far and the parameter asked).", "param_question")))
class FillParameters(EngineBehaviour):
    """``fill_parameters``: the chosen task's parameter values, said, defaulted or asked for."""

    def run(self) -> Status:
        """SUCCESS with every parameter bound; RUNNING after asking about an open one; FAILURE with no task
        (or, answering, no question waiting or no value in the answer)."""
        runtime, domain = self.runtime, self.runtime.domain
        text = runtime.conversation().user_input
        pending = self.read("pending")
        asking = None
        if self.params.get("answering"):
            if not isinstance(pending, dict) or pending.get("task") not in domain.tasks:
                return Status.FAILURE
            self._forget_question()
            task, asking = domain.tasks[pending["task"]], pending.get("asking")
            read = read_values(ground(text, domain), task, domain, asking=asking)
            if asking in read.beyond and asking not in read.values:
                return self._decline(task, dict(pending.get("values") or {}), {asking: read.beyond[asking]}, asking)
            if asking not in read.values:
                runtime.note(self, unanswered=asking)
                return Status.FAILURE  # not an answer to the question: the tree takes it as a new request
            values = {**dict(pending.get("values") or {}), **read.values}
        else:
            value = self.read("task")
            chosen = domain.tasks.get(value["id"] if isinstance(value, dict) else value) if value else None
            if chosen is None:
                runtime.note(self, error="no task to bind")
                return Status.FAILURE
            task = chosen
            if pending is not None:
                self._forget_question()
            grounding = ground(text, domain)
            read = read_values(grounding, task, domain)
            if grounding.words[:1] and grounding.words[0] in REPLY_OPENERS:
                # "yes, a feather one" (to "Did you mean bring a pillow?"): an answer, read as one about the
                # first parameter left open
                opened = [p.name for p in task.open_params(read.values) if p.type != "number"]
                if opened:
                    again = read_values(grounding, task, domain, asking=opened[0])
                    read = again if opened[0] in again.values else read
            values = dict(read.values)
        beyond = {name: n for name, n in read.beyond.items() if name not in values}
        if beyond and not self.params.get("answering"):
            return self._decline(task, values, beyond)
        unsettled = [p for p in task.params if p.name not in values and (p.name in read.several or p.name in read.beyond)]
        open_params = unsettled + [p for p in task.open_params(values) if p not in unsettled]
        if open_params:
            param = open_params[0]
            self.write("pending", {"task": task.id, "values": values, "asking": param.name})
            runtime.say(question(task, param), "ambiguous")
            runtime.turn.waiting = True
            runtime.note(self, task=task.id, asks=param.name, values=dict(values))
            return Status.RUNNING
        bound = task.complete(values)
        self.write("output", {"task": task.id, "values": bound})
        if task.params:
            runtime.note(self, task=task.id, params=dict(bound), said=sorted(values))
        return Status.SUCCESS

    def _decline(self, task: Task, values: dict, beyond: dict[str, int], asking: str | None = None) -> Status:
        """Decline a number said beyond its parameter's bounds, saying the bounds (infeasible), and wait; an
        answer beyond them leaves the question open, asked again."""
        runtime = self.runtime
        name, value = next(iter(beyond.items()))
        param = task.param(name)
        if param is None:
            return Status.FAILURE
        said = f"I'm sorry, but I can't do that. {beyond_bounds(task, param, value)}."
        if asking is not None:
            self.write("pending", {"task": task.id, "values": values, "asking": asking})
            said += " " + question(task, param)
        runtime.say(said, "infeasible")
        runtime.turn.waiting = True
        runtime.note(self, task=task.id, beyond={name: value}, values=dict(values))
        return Status.RUNNING

    def _forget_question(self) -> None:
        key = self.port_key(next(p for p in self.manifest.ports if p.name == "pending"))
        if key and self.bb.exists(key):
            self.bb.unset(key)

