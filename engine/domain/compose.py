"""The composer: steps asked for by action ("sand the oak plank": ``sand_board(oak_plank)``), alone or
after a known task, -> a plan that checks. What a step needs and nothing before it makes is made first by
the action that makes it (the sander fetched), what a plan must not keep at the end (``plans.use_up``) is
given back by the action that uses it up (the sander put away), and the plan closes as the domain's plans
close (``plans.end_with``). Raises ``PlanError`` saying why when that does not settle.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from .calls import Arg
from .model import Action, Domain
from .params import arg_choices, high, low
from .plan import Plan, check_plan
from .planner import PlanError, PlanStep, text
from .simulation import item_named, makers, run, users


def compose(wanted: Sequence[PlanStep], domain: Domain, base: Sequence[PlanStep] = (), title: str = "",
            drop: Sequence[str] = ()) -> Plan:
    """The plan doing ``base`` (a known task's steps, without its closing steps and the steps of the actions
    in ``drop``, with what only those needed) and then ``wanted``."""
    ends = set(domain.plan_end)
    kept = [s for s in base if s[0] not in ends and s[0] not in drop]
    if not wanted and len(kept) == len([s for s in base if s[0] not in ends]):
        raise PlanError("no step was asked for")
    needed = {i for s in base if s[0] in drop for i in domain.actions[s[0]].bind(s[1])[0]}
    steps = _settle(_without_helpers(kept, needed, domain) + list(wanted), domain)
    close = _closing(base, wanted, domain)
    if close and not (steps and steps[-1][0] in ends):
        steps.append((close, tuple(arg_choices(p, domain.items)[0] for p in domain.actions[close].params)))
    steps = _settle(steps, domain)
    if len(steps) > domain.limits.max_steps:
        raise PlanError(f"that takes {len(steps)} steps, more than the {domain.limits.max_steps} one plan may have",
                        limit=True)
    plan = Plan([text(s) for s in steps], title)
    report = check_plan(plan, domain)
    if not report.valid:
        raise PlanError("; ".join(report.messages()))
    return plan


def _closing(base: Sequence[PlanStep], wanted: Sequence[PlanStep], domain: Domain) -> str | None:
    """The closing action (one of ``plans.end_with``): the base task's, else the one closing most of the known
    tasks that use the asked actions (a repair ends by handing the bike back, a check by a report), else the first."""
    if not domain.plan_end:
        return None
    if base and base[-1][0] in domain.plan_end:
        return base[-1][0]
    asked = {name for name, _ in wanted}
    votes = [task.steps[-1].action for task in domain.tasks.values()
             if task.steps and asked & {s.action for s in task.steps} and task.steps[-1].action in domain.plan_end]
    return max(domain.plan_end, key=votes.count)


def _without_helpers(steps: list[PlanStep], needed: set[str], domain: Domain) -> list[PlanStep]:
    """``steps`` without those that only made or gave back what dropped steps needed (the tool fetched for
    them and put away after): every step left touching such an item makes it or uses it up. Steps that would
    leave nothing of the task are no helpers but the task itself (the books checked in and shelved, when only
    their sorting is dropped)."""
    out = list(steps)
    for item in needed:
        touching = [s for s in out if item in domain.actions[s[0]].net(s[1])]
        if touching and all(domain.actions[s[0]].net(s[1])[item] != 0 for s in touching) and \
                not any(item in consumes and item in produces for consumes, produces in
                        (domain.actions[name].bind(args) for name, args in out)):
            out = [s for s in out if s not in touching]
    return out or list(steps)


def _settle(steps: list[PlanStep], domain: Domain) -> list[PlanStep]:
    """``steps`` with each shortage made before it is needed and each leftover given back after its last use."""
    for _ in range(4 * len(steps) + 20):
        result = run([(domain.actions[n], a) for n, a in steps], domain.items, domain.plan_use_up)
        if result.shortages:
            short = result.shortages[0]
            step = _step(makers(short.item, domain.actions, domain.items), short.item,
                         short.needed - short.available, "produces", domain)
            if step is None:
                raise PlanError(f"{text(steps[short.step - 1])} needs {short.item.replace('_', ' ')}, which "
                                "nothing can make")
            steps = steps[:short.step - 1] + [step] + steps[short.step - 1:]
        elif result.leftovers:
            left = result.leftovers[0]
            step = _step(users(left.item, domain.actions, domain.items), left.item, left.amount, "consumes", domain)
            if step is None:
                raise PlanError(f"nothing can use up the {left.item.replace('_', ' ')} it would leave")
            last = max(i for i, s in enumerate(steps) if left.item in domain.actions[s[0]].net(s[1]))
            ends = [i for i, s in enumerate(steps) if s[0] in domain.plan_end and i > last]
            at = ends[0] if ends else last + 1
            steps = steps[:at] + [step] + steps[at:]
        else:
            return steps
    raise PlanError("the steps do not settle")


def _step(candidates: list[tuple[Action, dict[str, str]]], item: str, amount: int, section: str,
          domain: Domain) -> PlanStep | None:
    """A step of the first candidate action whose arguments can all be fixed, moving ``amount`` of ``item``
    (a count parameter sized to it where one says how much), and that makes nothing a plan must use up."""
    use_up = set(domain.plan_use_up)
    for action, values in candidates:
        args = _arguments(action, values, item, amount, section, domain.items)
        if args is None:
            continue
        consumes, produces = action.bind(args)
        if section == "consumes" and any(domain.items[i].kind in use_up and produces[i] > consumes.get(i, 0)
                                         for i in produces if i in domain.items):
            continue
        return action.name, tuple(args)
    return None


def _arguments(action: Action, values: Mapping[str, str], item: str, amount: int, section: str,
               items: Mapping) -> list[Arg] | None:
    """Arguments for a new step: the item parameters ``values`` fixes (or with one choice), the count that
    ``item``'s quantity names set to ``amount`` (within its bounds), other numbers at their minimum."""
    effects = getattr(action, section)
    sized = next((q[1:] for key, q in effects.items() if isinstance(q, str) and q.startswith("$")
                  and item_named(key, values) == item), None)
    args: list[Arg] = []
    for param in action.params:
        if param.name in values:
            args.append(values[param.name])
        elif param.type == "number" and param.name == sized:
            args.append(max(low(param), min(high(param), amount)))
        elif param.type == "number":
            args.append(low(param))
        else:
            choices = arg_choices(param, items)
            if len(choices) != 1:
                return None
            args.append(choices[0])
    return args

