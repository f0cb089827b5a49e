"""Tick-by-tick tests of every BT-ACTION branch, on a scripted LLM (a test double)."""

import json

import pytest

from engine.llm.base import LLMError, Raw
from engine.llm.scripted import ScriptedLLM
from engine.runtime.session import Session

VALID_PLAN = json.dumps({"sequence": [{"step": "1", "action": "cook_pancakes(3)"},
                                      {"step": "2", "action": "place_on_plate(cooked_pancakes, 3)"},
                                      {"step": "3", "action": "place_on_plate(maple_syrup, 1)"},
                                      {"step": "4", "action": "serve()"}]})
BROKEN_PLAN = json.dumps({"sequence": [{"step": "1", "action": "cook_bacon(500)"},  # schema-valid, out of bounds
                                       {"step": "2", "action": "place_on_plate(fried_bacon, 2)"}]})


class Recorder:
    def __init__(self):
        self.runs = []

    def execute(self, plan, task, domain):
        self.runs.append((task.id if task else None, list(plan.steps)))


def knowno_letter_for(title):
    """An answer function: the letter of the option with this title (options are permuted per call)."""
    def answer(messages):
        for line in messages[-1]["content"].splitlines():
            if title in line and ")" in line[:4]:
                return line.strip()[0]
        raise AssertionError(f"{title} not offered:\n{messages[-1]['content']}")
    return answer


def session(script, **kw):
    executor = Recorder()
    s = Session("bt_action", "kitchen", ScriptedLLM(script), executor=executor, **kw)
    return s, executor


CLEAR = {"*is_ambiguous": "no", "*is_known_task": "yes",
         "*knowno_mapping": knowno_letter_for("bacon and egg sandwich"), "*mapping_holds": "yes"}


def test_clear_request_executes_the_known_task():
    s, executor = session(CLEAR)
    reply = s.send("I want the bacon and egg sandwich")
    assert (reply.category, reply.task, reply.done) == ("clear", "bacon_and_egg_sandwich", True)
    assert executor.runs[0][0] == "bacon_and_egg_sandwich"
    assert reply.plan["sequence"][0] == {"step": "1", "action": "toast_bread(2)"}
    assert reply.llm_calls == 4, "ambiguity, known, knowno, mapping (the reference needs 5)"
    statuses = dict(reply.trace)
    assert statuses["understand_instruction/ambiguous/is_ambiguous"] == "FAILURE"
    assert statuses["understand_instruction/clear"] == "SUCCESS"


def test_ambiguous_then_clear_over_two_turns():
    s, executor = session({**CLEAR, "*is_ambiguous": ["yes", "no"],
                           "*follow_up*": "Would you like the bacon and egg sandwich or pancakes?"})
    first = s.send("I'm hungry")
    assert first.category == "ambiguous" and not first.done
    assert first.text == "Would you like the bacon and egg sandwich or pancakes?"
    assert first.llm_calls == 2
    assert dict(first.trace)["understand_instruction/ambiguous/wait_for_clarification"] == "RUNNING"
    second = s.send("the sandwich please")
    assert second.category == "clear" and second.task == "bacon_and_egg_sandwich" and second.done
    assert [m.role for m in s.history] == ["robot", "user", "robot", "user", "robot"]


def test_knowno_with_several_candidates_asks_among_exactly_those():
    options = Raw("A", [{"A": -0.9, "B": -0.9, "C": -6.0}])  # two options equally likely

    def two_way(messages):
        lines = [l for l in messages[-1]["content"].splitlines() if l[:3] in ("A) ", "B) ")]
        assert len(lines) == 2
        return options

    s, _ = session({"*is_ambiguous": "no", "*is_known_task": "yes", "*knowno_mapping": two_way})
    reply = s.send("the sandwich")
    assert reply.category == "ambiguous" and not reply.done
    knowno = next(n for n in reply.notes if "prediction_set" in n)
    assert len(knowno["prediction_set"]) == 2
    for title in knowno["prediction_set"]:
        assert title in reply.text
    assert reply.llm_calls == 3


def _modification(**over):
    script = {"*is_ambiguous": "no", "*is_known_task": "no", "*is_capable": "yes", "*is_physical_request": "yes",
              "*really_needs_new_plan": "yes", "*is_feasible": "yes. All items are available.",
              "*generate_plan": VALID_PLAN, "*explain_plan": "I will cook three pancakes with syrup. OK?",
              "*user_agrees": "yes"}
    script.update(over)
    return script


def test_modification_proposes_a_checked_plan_and_executes_after_yes():
    s, executor = session(_modification())
    proposal = s.send("pancakes with syrup but no berries")
    assert proposal.category == "modification" and not proposal.done
    assert proposal.text == "I will cook three pancakes with syrup. OK?"
    assert proposal.llm_calls == 8, "the reference needs 8 too"
    assert not executor.runs
    accepted = s.send("yes please")
    assert accepted.done and accepted.category == "modification"
    assert executor.runs[0][1][0] == "cook_pancakes(3)"
    assert accepted.llm_calls == 1, "only the confirmation is judged"


def test_rejected_proposal_asks_again_and_keeps_roles_right():
    s, executor = session(_modification(**{"*user_agrees": "no"}))
    s.send("pancakes with syrup but no berries")
    rejected = s.send("no, that's wrong")
    assert not rejected.done and not executor.runs
    assert "say your request again" in rejected.text
    roles = [m.role for m in s.history]
    assert roles == ["robot", "user", "robot", "user", "robot"], "the reference's role-flip bug"
    # the plan is forgotten: the next message is a fresh request, not a confirmation
    s.gateway.backend.script.update({"*is_ambiguous": "yes", "*follow_up*": "What would you like?"})
    again = s.send("hmm")
    assert again.category == "ambiguous"


def test_infeasible_declines_with_the_reason_from_the_same_call():
    s, _ = session(_modification(**{"*is_feasible": "no. There are no bananas in my kitchen."}))
    reply = s.send("pancakes with bananas")
    assert reply.category == "infeasible" and not reply.done
    assert "There are no bananas in my kitchen." in reply.text
    assert reply.llm_calls == 6, "the reference needs 6"


def test_out_of_capability_is_declined_by_the_fallback():
    s, _ = session({"*is_ambiguous": "no", "*is_known_task": "no", "*is_physical_request": "yes",
                    "*is_capable": "no", "*decline_out_of_scope": "Sorry, painting walls is outside what I can do."})
    reply = s.send("paint the walls blue")
    assert reply.category == "infeasible"
    assert reply.text == "Sorry, painting walls is outside what I can do."
    assert reply.llm_calls == 5


def test_not_a_physical_request_gets_the_fallback_question():
    s, _ = session({"*is_ambiguous": "no", "*is_known_task": "no", "*is_physical_request": "no",
                    "*ask_what_is_meant": "What would you like me to make?"})
    reply = s.send("what is the weather like?")
    assert reply.category == "fallback" and reply.llm_calls == 4, "chit-chat is not asked about capability"


def test_plan_that_fails_the_check_is_reported_not_proposed():
    s, executor = session(_modification(**{"*generate_plan": BROKEN_PLAN}))
    reply = s.send("make me toast")
    assert "ran into a problem" in reply.text and not executor.runs
    check = next(n for n in reply.notes if "valid" in n)
    assert check["valid"] is False and any("cook_bacon(500)" in p for p in check["problems"])
    assert any("must end with" in p for p in check["problems"])
    follow = s.send("something else")  # the failed plan is not awaiting confirmation
    assert not any(c.node.endswith("user_agrees") for c in follow.calls)


def test_redirect_to_known_task_when_the_double_check_says_not_new():
    s, executor = session(_modification(**{"*really_needs_new_plan": "no",
                                           "*knowno_mapping": knowno_letter_for("full English breakfast"),
                                           "*mapping_holds": "yes"}))
    reply = s.send("sausages, bacon, toast, tomatoes, mushrooms, beans and an egg")
    assert reply.task == "full_english_breakfast" and reply.done
    assert reply.text.startswith("I first thought")


@pytest.mark.parametrize("failure, kind", [
    (LLMError("provider", "connection refused"), "provider"),
    (LLMError("timeout", "no answer in 60 s"), "timeout"),
    ("maybe?", "unparseable"),
])
def test_llm_failures_end_the_turn_cleanly_and_keep_the_history(failure, kind, tmp_path):
    transcript = tmp_path / "t.jsonl"
    s, _ = session({"*is_ambiguous": failure}, transcript=transcript)
    reply = s.send("hello")
    assert reply.error.startswith(kind) and reply.category == "fallback" and not reply.done
    assert reply.text and [m.role for m in s.history] == ["robot", "user", "robot"]
    events = [json.loads(line)["event"] for line in transcript.read_text().splitlines()]
    assert events == ["session", "message", "message", "error", "message", "turn"]
    # the conversation goes on
    s.gateway.backend.script.update(CLEAR)
    assert s.send("I want the bacon and egg sandwich").done


def test_unparseable_answer_is_retried_once():
    s, _ = session({**CLEAR, "*is_ambiguous": ["perhaps", "no"]})
    reply = s.send("I want the bacon and egg sandwich")
    assert reply.done and reply.error is None
    assert [c.error is not None for c in reply.calls][:2] == [True, False]


def test_generated_plan_cannot_name_an_unknown_action():
    invented = json.dumps({"sequence": [{"step": "1", "action": "toast_breads(2)"}, {"step": "2", "action": "serve()"}]})
    s, _ = session(_modification(**{"*generate_plan": invented}))
    reply = s.send("make me toast")
    assert "ran into a problem" in reply.text
    failed = [c for c in reply.calls if c.node.endswith("generate_plan")]
    assert failed and all("does not match" in c.error for c in failed)


def test_generated_plan_cannot_name_an_unknown_item():
    from engine.domain import load_domain
    from engine.domain.plan import plan_schema
    from engine.llm.base import LLMError, Raw, parse_json

    schema = plan_schema(load_domain("kitchen"))
    with pytest.raises(LLMError, match="does not match"):
        parse_json(Raw(json.dumps({"sequence": [{"step": "1", "action": "place_on_plate(goat_cheese, 1)"}]})), schema)
    assert parse_json(Raw(VALID_PLAN), schema)["sequence"][0]["action"] == "cook_pancakes(3)"


def test_public_api_drives_a_conversation():
    import engine

    s = engine.Session("bt_action", "kitchen", ScriptedLLM(CLEAR), executor=Recorder())
    assert isinstance(s.send("I want the bacon and egg sandwich"), engine.Reply)


def test_invalid_json_plan_takes_the_failure_branch():
    s, _ = session(_modification(**{"*generate_plan": "{not json"}))
    reply = s.send("pancakes with syrup but no berries")
    assert "ran into a problem" in reply.text and reply.error is None


def test_call_budget_exhausted_ends_the_turn():
    s, _ = session(_modification(), budget=3)
    reply = s.send("pancakes with syrup but no berries")
    assert reply.error.startswith("budget") and reply.llm_calls == 3


def test_identical_calls_are_cached_within_a_session():
    s, _ = session(CLEAR)
    s.send("I want the bacon and egg sandwich")
    backend = s.gateway.backend
    before = len(backend.seen)
    s.history = s.history[:1]
    s.send("I want the bacon and egg sandwich")
    assert len(backend.seen) == before, "no new back-end calls for identical prompts"


def test_sessions_do_not_share_state():
    a, _ = session(_modification())
    b, _ = session(CLEAR)
    a.send("pancakes with syrup but no berries")  # a now waits for a confirmation
    reply = b.send("I want the bacon and egg sandwich")
    assert reply.done and reply.task == "bacon_and_egg_sandwich"
