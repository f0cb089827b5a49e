"""The planner: a known task plus an intended edit (``engine.domain.edit.Edit``) -> a plan, from the actions'
effects. The LLM (or deterministic grounding) only says what to change; the steps are written here.

- remove X: drops the steps that use X and those that use what was made from it; where a dropped step
  turned X and one other made item into Z, that item takes Z's place ("without the topping": the base).
- add X: places X (one, or ``set`` many) before the last step, with whatever makes it; adding an X the
  task already places adds one more.
- swap X for Y: Y as the argument where the task passes X and the action takes Y, else Y's steps where X
  was placed, in the same amount.
- scale / set: how much of an item is placed (or, for what remains at the end, made); ``*`` scales every
  quantity of the task.

Afterwards the quantities are balanced: what runs short is made by raising (or adding) the step that
makes it, what would be left over by lowering (or removing) that step, within each parameter's bounds (a
step beyond its bound is split). The result always passes ``check_plan``; an edit that cannot be applied
raises ``PlanError`` saying why.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..errors import EngineError, did_you_mean
from .calls import Arg
from .edit import ALL, Edit
from .model import Action, Domain, Task, allowed_items, resolve_item_ref
from .params import arg_choices, high, low, placer_spot, placing
from .plan import Plan, check_plan
from .simulation import makers, over_limits, run, users

PlanStep = tuple[str, tuple[Arg, ...]]


class PlanError(EngineError):
    """An edit that cannot be applied to its task, with what to do instead; ``limit``: because it asks for
    more than the domain's limits or stock allow (so the request itself cannot be done)."""

    def __init__(self, message: str, limit: bool = False):
        super().__init__(message)
        self.limit = limit


def apply_edit(edit: Edit, domain: Domain) -> Plan:
    """The plan for ``edit``; raises ``PlanError`` when it cannot be done in ``domain``."""
    planner = Planner(domain, edit.base_task)
    unknown = sorted(i for i in edit.items() if i not in domain.items)
    if unknown:
        raise PlanError(f"unknown item {unknown[0]!r} ({did_you_mean(unknown[0], domain.items)})")
    steps = planner.base
    for item in edit.remove:
        steps = planner.remove(steps, item)
    for old, new in edit.swap:
        steps = planner.swap(steps, old, new)
    for item in edit.add:
        steps = planner.add(steps, item, edit.set.get(item))
    for item, count in edit.set.items():
        if item not in edit.add:
            steps = planner.set(steps, item, count)
    for item, factor in edit.scale.items():
        steps = planner.scale_all(steps, factor) if item == ALL else planner.scale(steps, item, factor)
    planner.check_totals(steps)
    for task_id in edit.then:
        steps = _followed_by(steps, Planner(domain, task_id).base, domain)
    plan = Plan([text(s) for s in steps], edit.describe(domain.tasks[edit.base_task].title))
    report = check_plan(plan, domain)
    if not report.valid:  # a planner bug, never the user's: say so plainly
        raise PlanError("the edited plan does not check out: " + "; ".join(report.messages()))
    return plan


def _followed_by(first: list[PlanStep], then: list[PlanStep], domain: Domain) -> list[PlanStep]:
    """One plan doing ``first`` and then ``then``: ``first``'s closing steps (``plans.end_with`` actions)
    are left out where ``then`` ends the same way, so the combined plan ends once; what such a step counted
    ("serve 1 drink") joins the count of ``then``'s closing step of the same action ("serve 2 drinks")."""
    ends = set(domain.plan_end)
    trimmed, closing = list(first), []
    while trimmed and trimmed[-1][0] in ends and then and then[-1][0] in ends:
        closing.append(trimmed.pop())
    last = list(then)
    for name, args in closing:
        params = domain.actions[name].params
        at = next((i for i in range(len(last) - 1, -1, -1) if last[i][0] == name), None)
        if at is not None:
            last[at] = (name, tuple(int(a) + int(b) if p.is_count else a
                                    for p, a, b in zip(params, last[at][1], args)))
    return [*trimmed, *last]


def text(step: PlanStep) -> str:
    """A plan step as a call, e.g. ``make_item(2)``."""
    return f"{step[0]}({', '.join(map(str, step[1]))})"


def round_count(value: float) -> int:
    """A scaled quantity as a whole count: rounded half up, at least 1."""
    return max(1, math.floor(value + 0.5))


class Planner:
    """Edits of one known task, on steps written as ``(action, args)``."""

    def __init__(self, domain: Domain, task_id: str):
        if task_id not in domain.tasks:
            raise PlanError(f"unknown task {task_id!r} ({did_you_mean(task_id, domain.tasks)})")
        self.domain = domain
        self.task: Task = domain.tasks[task_id]
        self.base: list[PlanStep] = [(s.action, tuple(s.args)) for s in self.task.steps]
        self.placers = [a for a in domain.actions.values() if placing(a)]

    # -- what steps do --------------------------------------------------------------------------

    def effects(self, step: PlanStep) -> tuple[dict[str, int], dict[str, int]]:
        """What the step consumes and produces: item -> quantity."""
        return self.domain.actions[step[0]].bind(step[1])

    def net(self, step: PlanStep) -> dict[str, int]:
        """The step's net change of each item it touches (produced minus consumed)."""
        return self.domain.actions[step[0]].net(step[1])

    def placement(self, step: PlanStep) -> tuple[str, int] | None:
        """(item, index of its count) when the step places an item: uses it up and makes nothing."""
        spot = placing(self.domain.actions[step[0]])
        return (spot.placed(step[1]), spot.quantity) if spot else None

    def placed(self, steps: Sequence[PlanStep], item: str) -> int:
        """How much of ``item`` the steps place."""
        return sum(int(s[1][p[1]]) for s in steps if (p := self.placement(s)) and p[0] == item)

    def remaining(self, steps: Sequence[PlanStep], item: str) -> int:
        """How much of ``item`` the steps leave at the end beyond the stock (the result itself)."""
        return self.simulate(steps).stock.get(item, 0) - self.domain.items[item].stock

    def amount(self, steps: Sequence[PlanStep], item: str) -> int:
        """How much of ``item`` the steps deliver: what they place, else what they leave at the end."""
        return self.placed(steps, item) or max(self.remaining(steps, item), 0)

    def mentions(self, steps: Sequence[PlanStep], item: str) -> bool:
        """Whether any step changes ``item`` or names it as an argument."""
        return any(item in self.net(s) or item in s[1] for s in steps)

    def simulate(self, steps: Sequence[PlanStep]):
        """The simulation of the steps against the domain's stock."""
        return run([(self.domain.actions[n], a) for n, a in steps], self.domain.items, self.domain.plan_use_up)

    def form(self, steps: Sequence[PlanStep], item: str) -> str | None:
        """The item as the steps deliver it: itself if placed or left at the end, else what a step whose
        only input is ``item`` makes of it (``raw`` -> ``prepared``), followed further the same way."""
        if self.placed(steps, item) or self.remaining(steps, item) > 0:
            return item
        for step in steps:
            net = self.net(step)
            if [i for i, v in net.items() if v < 0] == [item]:
                for made in (i for i, v in net.items() if v > 0):
                    if (found := self.form(steps, made)) is not None:
                        return found
        return None

    def placeable_form(self, item: str) -> str | None:
        """``item`` if some action places it, else what one step makes of it alone that can be placed."""
        if self._placers_of(item):
            return item
        for action, values in users(item, self.domain.actions, self.domain.items):
            if len(action.consumes) == 1:
                for key in action.produces:
                    try:
                        made = resolve_item_ref(key, values)
                    except KeyError:  # names an item parameter left open
                        continue
                    if self._placers_of(made):
                        return made
        return None

    def _placers_of(self, item: str) -> list[Action]:
        return [a for a in self.placers if item == (spot := placer_spot(a)).fixed or
                spot.item is not None and item in allowed_items(a.params[spot.item], self.domain.items)]

    # -- edits ------------------------------------------------------------------------------------

    def remove(self, steps: list[PlanStep], item: str) -> list[PlanStep]:
        """The steps without ``item``, rebalanced; PlanError when there is none or nothing would be left."""
        if not self.mentions(steps, item):
            raise PlanError(f"{self.task.title} has no {item} to leave out")
        kept, needs = self._drop(steps, item)
        result = self.balance(kept)
        if not any(self.net(s) for s in result):
            why = f": {text(needs)} needs it" if needs else ""
            raise PlanError(f"without {item} nothing of {self.task.title} is left{why}; "
                            "leave something else out or choose another task")
        return result

    def _drop(self, steps: list[PlanStep], item: str) -> tuple[list[PlanStep], PlanStep | None]:
        """The steps left without ``item`` and what was made from it (unbalanced), and the first dropped
        step that made something else from it."""
        gone, instead = {item}, dict[str, str]()  # instead: made item -> the item that takes its place
        kept, needs = [], None
        for name, args in steps:
            step = (name, self._substitute(name, args, instead))
            net = self.net(step)
            made = [i for i, v in net.items() if v > 0]
            uses = (gone | set(instead)) & set(self.effects(step)[0])
            if not uses and not (made and set(made) <= gone):
                kept.append(step)
                continue
            if uses:  # what it made from the item is gone too, or replaced by its one other made input
                made = [i for i in made if self.domain.items[i].stock == 0]  # not a stocked thing given back
                others = [i for i, v in net.items() if v < 0 and i not in gone and self.domain.items[i].stock == 0]
                for thing in made:
                    if len(others) == 1:
                        instead[thing] = others[0]
                    else:
                        gone.add(thing)
                if needs is None and made:
                    needs = step
        return kept, needs

    def _substitute(self, name: str, args: tuple[Arg, ...], mapping: dict[str, str]) -> tuple[Arg, ...]:
        """``args`` with each item named in ``mapping`` replaced where the parameter takes the new one."""
        params = self.domain.actions[name].params
        return tuple(mapping[a] if p.type == "item" and isinstance(a, str) and a in mapping
                     and mapping[a] in allowed_items(p, self.domain.items) else a for p, a in zip(params, args))

    def swap(self, steps: list[PlanStep], old: str, new: str) -> list[PlanStep]:
        """The steps with ``new`` in place of ``old`` (as an argument, or placed instead); else PlanError."""
        if not self.mentions(steps, old):
            raise PlanError(f"{self.task.title} has no {old} to swap for {new}")
        form = self.form(steps, old)
        swapped = self._swap_arguments(steps, old, new)
        if swapped is not None and not self.delivers(swapped, old, form):
            return swapped
        wanted = self.placeable_form(new)
        if form is None or not self.placed(steps, form):
            raise PlanError(f"{old} cannot be swapped in {self.task.title}: every step that uses it needs it "
                            "as it is")
        if wanted is None:
            raise PlanError(f"none of my steps can add {new} (nor anything made from it)")
        spots = [i for i, s in enumerate(steps) if (p := self.placement(s)) and p[0] == form]
        kept = [s for i, s in enumerate(steps) if i not in spots]
        return self._place(kept, wanted, self.placed(steps, form), spots[0],
                           [self.domain.actions[steps[spots[0]][0]]] + self._placers_of(wanted))

    def delivers(self, steps: Sequence[PlanStep], item: str, form: str | None) -> bool:
        """Whether the steps still deliver ``item`` (as ``form``, the way the task delivered it) or, for
        an item the task only used along the way, still use it."""
        return self.amount(steps, form) > 0 if form else self.mentions(steps, item)

    def _swap_arguments(self, steps: list[PlanStep], old: str, new: str) -> list[PlanStep] | None:
        """``new`` wherever ``old`` is an argument the action also takes ``new`` as, and what it makes
        renamed to match downstream (None when ``old`` is nowhere such an argument)."""
        mapping, out = {old: new}, []
        for name, args in steps:
            changed = self._substitute(name, args, mapping)
            if changed != args:  # what it makes may be named after the argument: rename that downstream
                params = self.domain.actions[name].params
                before, after = (dict(zip((p.name for p in params), a)) for a in (args, changed))
                for key in self.domain.actions[name].produces:
                    if resolve_item_ref(key, before) != resolve_item_ref(key, after):
                        mapping[resolve_item_ref(key, before)] = resolve_item_ref(key, after)
            out.append((name, changed))
        if out == steps:
            return None
        try:
            return self.balance(out)
        except PlanError:
            return None

    def add(self, steps: list[PlanStep], item: str, count: int | None = None) -> list[PlanStep]:
        """The steps with ``count`` (default: one more) of ``item``, placed where the task places things."""
        form = self.form(steps, item)
        if form is not None:
            return self.set(steps, form, count if count is not None else self.amount(steps, form) + 1)
        wanted = self.placeable_form(item)
        if wanted is None:
            also = self._also(steps, item, count or 1)
            if also is not None:
                return also
            raise PlanError(f"none of my steps can add {item} (nor anything made from it)")
        used = [self.domain.actions[s[0]] for s in reversed(steps) if self.placement(s)]
        return self._place(steps, wanted, count or 1, len(steps) - 1, used + self._placers_of(wanted))

    def _also(self, steps: list[PlanStep], item: str, count: int) -> list[PlanStep] | None:
        """The steps that act on the task's own item of ``item``'s kind done to ``count`` of ``item`` as well,
        right after them ("tidy the hall and the bedroom as well"), where no step places ``item``; None when
        the task has no such item or the copy does not balance."""
        kind = self.domain.items[item].kind
        own = [a for _, args in steps for a in args
               if isinstance(a, str) and a != item and a in self.domain.items and self.domain.items[a].kind == kind]
        for old in dict.fromkeys(own):  # the steps on it and on what is made of it (``carried_<old>``)
            def to_new(a: Arg, old: str = old) -> Arg:
                return a.replace(old, item) if isinstance(a, str) and old in a and a.replace(old, item) in \
                    self.domain.items else a
            acting = [i for i, (_, args) in enumerate(steps) if any(to_new(a) != a for a in args)]
            copies = [(name, tuple(count if p.is_count else to_new(a)
                                   for p, a in zip(self.domain.actions[name].params, args)))
                      for name, args in (steps[i] for i in acting)]
            try:
                return self.balance(steps[:acting[-1] + 1] + copies + steps[acting[-1] + 1:])
            except PlanError:
                continue
        return None

    def _place(self, steps: list[PlanStep], item: str, count: int, at: int, actions: list[Action]) -> list[PlanStep]:
        """A step placing ``count`` of ``item`` at index ``at``, by the first of ``actions`` that takes it
        and leads to a balanced plan."""
        errors = []
        for action in dict.fromkeys(a for a in actions if a in self._placers_of(item)):
            spot = placer_spot(action)
            args = self._defaults(action, steps)
            if spot.item is not None:
                args[spot.item] = item
            args[spot.quantity] = 1
            try:
                return self.balance(steps[:at] + self._sized((action.name, tuple(args)), spot.quantity, count)
                                    + steps[at:])
            except PlanError as exc:
                errors.append(exc)
        raise errors[0] if errors else PlanError(f"none of my steps can add {item}")

    def _defaults(self, action: Action, steps: list[PlanStep]) -> list[Arg]:
        """Arguments for a new step of ``action``: those of its last step in the plan (the same shelf, the
        same cup), else the first item a parameter allows, or its smallest number."""
        used = next((list(args) for name, args in reversed(steps) if name == action.name), None)
        if used is not None and len(used) == len(action.params):
            return used
        return [next(iter(arg_choices(p, self.domain.items)), p.name) for p in action.params]

    def set(self, steps: list[PlanStep], item: str, count: int) -> list[PlanStep]:
        """The steps delivering exactly ``count`` of ``item``, shared among the steps that place it."""
        form = self.form(steps, item)
        if form is None:
            if self.mentions(steps, item):
                return self._set_along(steps, item, count)
            return self.add(steps, item, count)
        counts = {i: p[1] for i, s in enumerate(steps) if (p := self.placement(s)) and p[0] == form}
        spots = list(counts)  # the steps placing it; counts: -> the index of their count
        if not spots:  # what the task leaves at the end: make more or fewer of it
            maker = max(i for i, s in enumerate(steps) if self.net(s).get(form, 0) > 0)
            return self.balance(self._resize(steps, maker, form, count - self.remaining(steps, form)))
        shares = [count // len(spots) + (1 if j < count % len(spots) else 0) for j in range(len(spots))]
        out: list[PlanStep] = []
        for i, step in enumerate(steps):
            if i in spots:
                share = shares[spots.index(i)]
                out += self._sized(step, counts[i], share) if share else []
            else:
                out.append(step)
        return self.balance(out)

    def scale(self, steps: list[PlanStep], item: str, factor: float) -> list[PlanStep]:
        """The steps with the amount of ``item`` multiplied by ``factor``."""
        form = self.form(steps, item)
        if form is None and factor > 1 and self.mentions(steps, item) and self.placeable_form(item):
            return self.add(steps, item)  # a step uses a set amount of it: more goes on top ("extra X")
        if form is None:
            raise self._fixed(item) if self.mentions(steps, item) else PlanError(f"{self.task.title} has no {item}")
        return self.set(steps, form, round_count(self.amount(steps, form) * factor))

    def scale_all(self, steps: list[PlanStep], factor: float) -> list[PlanStep]:
        """The steps with every quantity multiplied by ``factor``, rebalanced; PlanError when nothing changes."""
        out: list[PlanStep] = []
        one_off = [self._takes_a_one_off(s) for s in steps]
        tools = {i for s, once in zip(steps, one_off) if once for i, v in self.net(s).items() if v > 0}
        for (name, args), once in zip(steps, one_off):
            params = self.domain.actions[name].params
            numbers = [i for i, p in enumerate(params) if p.is_count]  # a measure (unit:) is never scaled
            if any(self.net((name, args)).get(tool, 0) < 0 for tool in tools):
                out.append((name, args))  # the one tool there is, given back once
            elif numbers:
                scaled = tuple(max(low(params[i]), round_count(float(a) * factor)) if i in numbers else a
                               for i, a in enumerate(args))
                out += self._sized((name, scaled), numbers[0], int(scaled[numbers[0]]))
            elif any(v > 0 for v in self.net((name, args)).values()) and not once:
                out += [(name, args)] * round_count(factor)  # a tool fetched once is fetched once
            else:
                out.append((name, args))
        result = self.balance(out)
        if result == steps:
            raise PlanError(f"{self.task.title} has no quantity to scale")
        return result

    def _set_along(self, steps: list[PlanStep], item: str, count: int) -> list[PlanStep]:
        """The steps doing ``count`` of ``item`` where the task neither places nor leaves it (the toys it picks
        up and puts away): the first counted step that uses or makes it is set to ``count``, and every later
        counted step along what is made from it in the same proportion; PlanError when no step counts it."""
        along, factor, out = {item}, None, []
        for name, args in steps:
            action = self.domain.actions[name]
            values = {p.name: a for p, a in zip(action.params, args)}
            counted = [k for k, p in enumerate(action.params) if p.is_count and any(
                q == f"${p.name}" and resolve_item_ref(key, values) in along
                for key, q in (*action.consumes.items(), *action.produces.items()))]
            if counted:
                current = int(args[counted[0]])
                factor = factor if factor is not None else count / current
                args = tuple(round_count(float(a) * factor) if k in counted else a for k, a in enumerate(args))
                along |= {i for i, v in self.net((name, args)).items() if v > 0}
            out.append((name, args))
        if factor is None:
            raise self._fixed(item)
        split: list[PlanStep] = []
        for step in out:  # a count beyond a parameter's bound is split over several steps
            k = next((k for k, p in enumerate(self.domain.actions[step[0]].params) if p.is_count), None)
            split += self._sized(step, k, int(step[1][k])) if k is not None else [step]
        return self.balance(split)

    def _takes_a_one_off(self, step: PlanStep) -> bool:
        """Whether the step takes the whole stock of something nothing makes (the one tool there is)."""
        items = self.domain.items
        return any(i in items and items[i].stock == amount and not makers(i, self.domain.actions, items)
                   for i, amount in self.effects(step)[0].items())

    def _fixed(self, item: str) -> PlanError:
        return PlanError(f"{self.task.title} always uses the same amount of {item}; change something else")

    def check_totals(self, steps: Sequence[PlanStep]) -> None:
        """Raise ``PlanError`` for an item held beyond ``simulation.item_limit`` (the checker's definition)."""
        domain = self.domain
        for item, amount, limit, _ in over_limits(self.simulate(steps), domain.items, domain.actions,
                                                  domain.limits.max_quantity):
            raise PlanError(f"{amount} {item.replace('_', ' ')} is more than the {limit} of one thing a plan may "
                            "hold; ask for fewer", limit=True)

    # -- quantities --------------------------------------------------------------------------------

    def _sized(self, step: PlanStep, index: int, count: int) -> list[PlanStep]:
        """``step`` with its number argument ``index`` set to ``count``, split over several steps where
        ``count`` is beyond the parameter's maximum."""
        param = self.domain.actions[step[0]].params[index]
        out = []
        while count > 0:
            part = min(count, high(param))
            out.append((step[0], step[1][:index] + (part,) + step[1][index + 1:]))
            count -= part
        return out

    def _resize(self, steps: list[PlanStep], index: int, item: str, delta: int) -> list[PlanStep]:
        """Make ``delta`` more (or fewer) of ``item`` at step ``index`` (which makes it)."""
        name, args = steps[index]
        action = self.domain.actions[name]
        values = {p.name: a for p, a in zip(action.params, args)}
        quantity = next((q[1:] for key, q in action.produces.items()
                         if isinstance(q, str) and resolve_item_ref(key, values) == item), None)
        if quantity is None:  # a fixed amount: repeat the step, or drop it
            per = self.net(steps[index])[item]
            if delta > 0:
                return steps[:index + 1] + [steps[index]] * math.ceil(delta / per) + steps[index + 1:]
            return steps[:index] + steps[index + 1:]
        k = [p.name for p in action.params].index(quantity)
        count = int(args[k]) + delta
        if count < low(action.params[k]):
            return steps[:index] + steps[index + 1:]
        return steps[:index] + self._sized(steps[index], k, count) + steps[index + 1:]

    def balance(self, steps: list[PlanStep]) -> list[PlanStep]:
        """``steps`` with every shortage and leftover of the simulation resolved."""
        for _ in range(8 * len(steps) + 40):
            result = self.simulate(steps)
            if result.shortages:
                short = result.shortages[0]
                steps = self._more(steps, short.step - 1, short.item, short.needed - short.available)
            elif result.leftovers:
                left = result.leftovers[0]
                steps = self._resize(steps, left.step - 1, left.item, -left.amount)
            else:
                return steps
        raise PlanError(f"the quantities of {self.task.title} do not settle after this edit")

    def _more(self, steps: list[PlanStep], index: int, item: str, deficit: int) -> list[PlanStep]:
        """Make ``deficit`` more of ``item`` before step ``index``: by the last step that makes it, or a
        new step (only for what a plan must use up: made goods, fetched tools)."""
        for i in range(index - 1, -1, -1):
            if self.net(steps[i]).get(item, 0) > 0:
                return self._resize(steps, i, item, deficit)
        spec = self.domain.items[item]
        new = self._maker(item) if spec.kind in self.domain.plan_use_up else None
        if new is not None:
            return steps[:index] + [new] + steps[index:]
        if not spec.stock:
            raise PlanError(f"{text(steps[index])} needs {item}, which nothing before it makes")
        total = sum(self.effects(s)[0].get(item, 0) for s in steps)
        raise PlanError(f"this would need {total} {item.replace('_', ' ')} and there "
                        f"{'is' if spec.stock == 1 else 'are'} only {spec.stock} in stock; ask for less", limit=True)

    def _maker(self, item: str) -> PlanStep | None:
        """A step making one (or the least) of ``item``, with every item argument fixed."""
        for action, values in makers(item, self.domain.actions, self.domain.items):
            args: list[Arg] = []
            for param in action.params:
                choices = arg_choices(param, self.domain.items)
                if param.name in values:
                    args.append(values[param.name])
                elif len(choices) == 1:
                    args.append(choices[0])
                else:
                    break
            else:
                return action.name, tuple(args)
        return None
