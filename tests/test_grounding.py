"""Catalogue grounding: deterministic parsing of requests against a domain, and its two nodes."""

import re
from pathlib import Path

import pytest

from benchmarks.grounding_cases import BAE, CASES, FEB, JUICE, JUICE_CASES, KITCHEN, OFFERED, OPTIONS, PAN, PBJ, check
from engine.domain import load_domain
from engine.grounding import decide, ground, similarity, sound, stem, tokenize


@pytest.mark.parametrize("text, expected", CASES, ids=[c[0] for c in CASES])
def test_kitchen(text, expected):
    grounding = ground(text, KITCHEN)
    decision = decide(grounding, KITCHEN)
    assert check(decision, expected), f"{decision}\n{grounding}"


@pytest.mark.parametrize("text, expected", OPTIONS, ids=[c[0] for c in OPTIONS])
def test_references_to_offered_options(text, expected):
    assert check(decide(ground(text, KITCHEN, offered=OFFERED), KITCHEN), expected)


def test_offered_options_are_read_from_the_previous_robot_message():
    previous = "Would you like the bacon and egg sandwich or the pancakes with maple syrup and berries?"
    grounding = ground("the second one please", KITCHEN, previous=previous)
    assert grounding.offered == (BAE, PAN) and grounding.option == 2
    assert decide(grounding, KITCHEN).task == PAN
    assert decide(ground("the second one please", KITCHEN, previous="How can I help?"), KITCHEN) is None


def test_grounding_is_a_plain_dict_with_the_parts_found():
    grounding = ground("two full english breakfasts with extra cheese and goat butter", KITCHEN)
    value = grounding.as_dict()
    assert value["tasks"][0]["task"] == FEB
    assert value["quantities"][0] == {"value": 2, "of": "task", "ref": FEB, "text": "full english breakfasts"}
    assert {"op": "more", "item": "cheese", "count": None} in value["changes"]
    # "butter" is a word of the catalogue's own names (peanut butter), so it is no misspelt "batter": a phrase
    # mixing a known word and an unknown one, which grounding leaves to the other scorers
    assert value["unknown"] == [] and any("goat butter" in d for d in value["doubts"])


def test_a_domain_can_name_words_for_kinds_of_things(juice, tmp_path):
    """``vague_words``: "a snack" is then vague (the robot asks), not an unknown thing it declines."""
    assert "snack" in KITCHEN.vague_words
    grounding = ground("I need a quick snack", KITCHEN)
    assert decide(grounding, KITCHEN) is None and grounding.doubts == ("'snack'",)
    assert decide(ground("I need a quick snack", juice), juice).category == "infeasible"  # no vague words
    path = tmp_path / "domain.yaml"
    path.write_text(JUICE + "vague_words: [beverage, refreshments]\n")
    domain = load_domain(path)
    assert domain.vague_words == ("beverage", "refreshments")
    assert decide(ground("a beverage please", juice), juice).category == "infeasible"
    for text in ("a beverage please", "some refreshment please", "a cold beverage"):
        assert decide(ground(text, domain), domain) is None, text
    assert decide(ground("orange juice", domain), domain).task == "orange_juice"


@pytest.mark.parametrize("words", ["[beverage, beverage]", "['']", "[3]", "beverage"])
def test_vague_words_are_unique_non_empty_strings(tmp_path, words):
    from engine.errors import ConfigErrors

    path = tmp_path / "domain.yaml"
    path.write_text(JUICE + f"vague_words: {words}\n")
    with pytest.raises(ConfigErrors):
        load_domain(path)


@pytest.mark.parametrize("domain, text, expected", [
    # "a coffee" names a kind of drink (barista vague_words): which one is the follow-up question's, whose
    # candidates are more than the names ending in "coffee" (case ambiguous-just-a-coffee)
    ("barista", "Just a coffee.", None),
    # "a drop of milk": the milk the tea has (case clear-tea-paraphrase)
    ("barista", "I'd love a nice cup of tea with a drop of milk.", ("clear", "cup_of_english_breakfast_tea")),
    # "to take away": how the drink is wanted, which no item names (case modification-flat-white-takeaway)
    ("barista", "A flat white to take away.", None),
    # the latte's one milk: oat milk instead of it (case modification-oat-latte-accepted)
    ("barista", "A latte with oat milk, please.",
     ("modification", "caffe_latte", {"swap": [{"old": "whole_milk", "new": "oat_milk"}]})),
    ("barista", "A cappuccino with goat's milk, please.", ("infeasible", "I don't have goat milk")),
    # "a mess" (household vague_words) and "this place" (no request to place anything)
    ("household", "This place is a real mess.", None),
    # a clause that only says how things are gives a reason, not a part of the request; one that adds a thing
    # does not
    ("barista", "A mocha, it is freezing out there.", ("clear", "mocha")),
    ("barista", "A flat white, in a paper cup", None),
    ("barista", "A latte, the milk is off", None),
    # before the request, a clause about the thing the task acts on gives its reason
    ("household", "The worktops are sticky, wipe the counters please.", ("clear", "wipe_the_kitchen_counters")),
    ("household", "We have finished our meal, clear the table please.", ("clear", "clear_the_dining_table")),
    ("household", "My back's aching, help me out.", None),  # "my back": no thing asked for, so none declined
    # an item's synonym that is also a word of talk ("can" of the watering can) names it only as a noun
    ("household", "Pip, can you get my glasses?", ("clear", "bring_my_reading_glasses")),
    # a name heard as two words, and "with out" for "without"
    ("kitchen", "full English with out the mush rooms",
     ("modification", "full_english_breakfast", {"remove": ["mushrooms"]})),
])
def test_shipped_domains(domain, text, expected):
    d = load_domain(domain)
    assert check(decide(ground(text, d), d), expected)


# --------------------------------------------------------------------------------------------------
# Words


@pytest.mark.parametrize("word, singular", [("berries", "berry"), ("tomatoes", "tomato"), ("sandwiches", "sandwich"),
                                            ("eggs", "egg"), ("veggies", "veggy"), ("veggie", "veggy"),
                                            ("glasses", "glass"), ("cheese", "cheese"), ("hummus", "hummus")])
def test_stem(word, singular):
    assert stem(word) == singular


def test_tokens_and_sounds():
    assert tokenize("I'd like PB&J, caffè-latte!") == ["i", "would", "like", "pb", "and", "j", ",", "caffe", "latte",
                                                        "!"]
    assert sound("accent") == "AKSNT" and sound("quesadilla") == sound("kesadilla")
    assert similarity("sandwhich", "sandwich") == 0.9 and similarity("eg", "egg") == 0.8
    assert similarity("potato", "tomato") == 0 and similarity("please", "peas") == 0


# --------------------------------------------------------------------------------------------------
# Another domain: nothing above is specific to the kitchen

@pytest.fixture(scope="module")
def juice(tmp_path_factory):
    path = tmp_path_factory.mktemp("juice") / "domain.yaml"
    path.write_text(JUICE)
    return load_domain(path)


@pytest.mark.parametrize("text, expected", JUICE_CASES, ids=[c[0] for c in JUICE_CASES])
def test_another_domain(juice, text, expected):
    assert check(decide(ground(text, juice), juice), expected)


def test_equally_close_names_are_ambiguous(tmp_path):
    path = tmp_path / "domain.yaml"
    text = JUICE.replace("aliases: [oj, fresh orange juice]", "aliases: [oj, fresh orange juice, lime juice]")
    path.write_text(text.replace("title: carrot and ginger juice",
                                 "title: carrot and ginger juice\n    aliases: [lima juice]"))
    domain = load_domain(path)
    expected = ("ambiguous", ["orange_juice", "carrot_and_ginger_juice"])
    assert check(decide(ground("lim juice", domain), domain), expected)


def test_no_kitchen_word_in_the_grounding_code():
    words = {w for item in KITCHEN.items.values() for name in (item.name, *item.synonyms)
             for w in re.findall(r"[a-z]+", name.lower())} - {"side", "top", "plain", "and", "of", "on", "with",
                                                                 "slice", "slices"}  # grammar: a measure word
    words |= {w for task in KITCHEN.tasks for w in task.split("_")} - {"and", "with", "on", "the", "side", "clean",
                                                                        "living", "room", "floor", "full"}
    for path in [*sorted(Path("engine/grounding").glob("*.py")), Path("engine/nodes/grounding.py")]:
        code = path.read_text().lower()
        found = sorted(w for w in words if len(w) > 2 and re.search(rf"\b{w}\b", code))
        assert not found, f"{path} names kitchen words: {found}"


# --------------------------------------------------------------------------------------------------
# The nodes, through a real session

TREE = """\
tree: grounded
root:
  type: sequence
  children:
    - {type: ground_request OFFERED}
    - type: selector
      children:
        - type: sequence
          name: clear
          children:
            - {type: catalogue_guard, decides: clear}
            - {type: execute, task: task, category: clear}
        - type: sequence
          name: modification
          children:
            - {type: catalogue_guard, decides: modification}
            - {type: say, text: "{{ task.title }}, changed: {{ edit }}", category: modification}
            - {type: await_user}
        - type: sequence
          name: infeasible
          children:
            - {type: catalogue_guard, decides: infeasible}
            - {type: say, text: "Sorry, {{ reason }}.", category: infeasible}
            - {type: await_user}
        - type: sequence
          name: ambiguous
          children:
            - {type: catalogue_guard, decides: ambiguous}
            - type: say
              text: "Which one: {% for c in candidates %}the {{ c.title }}{{ ' or ' if not loop.last }}{% endfor %}?"
              category: ambiguous
            - {type: await_user}
        - {type: say, text: "Let me think about that.", category: fallback}
"""


class Recorder:
    def __init__(self):
        self.runs = []

    def execute(self, plan, task, domain):
        self.runs.append(task.id if task else plan.title)


def grounded_session(tmp_path, offered_port=False):
    from engine.llm.scripted import ScriptedLLM
    from engine.runtime.session import Session

    path = tmp_path / "grounded.yaml"
    path.write_text(TREE.replace(" OFFERED", ", offered: candidates" if offered_port else ""))
    executor = Recorder()
    return Session(path, "kitchen", ScriptedLLM({}), executor=executor), executor


def _notes(reply, node_type):
    return [n for n in reply.notes if node_type in n["node"].rsplit("/", 1)[-1]]


def test_clear_request_runs_the_task_without_an_llm_call(tmp_path):
    s, executor = grounded_session(tmp_path)
    reply = s.send("could you make me a bacon-and-egg sandwich please")
    assert (reply.category, reply.task, reply.done, reply.llm_calls) == ("clear", BAE, True, 0)
    assert executor.runs == [BAE]
    seen = _notes(reply, "ground_request")[0]
    assert seen["tasks"] == [BAE] and seen["decision"] == "clear"
    assert s.blackboard_values()["grounding"]["decision"]["task"] == BAE


def test_modification_writes_the_task_and_the_edit(tmp_path):
    s, executor = grounded_session(tmp_path)
    reply = s.send("full English, hold the beans")
    assert reply.category == "modification" and not reply.done and not executor.runs
    assert reply.text.startswith("full English breakfast, changed:")
    values = s.blackboard_values()
    assert values["edit"] == {"base_task": FEB, "remove": ["beans"]} and values["task"]["id"] == FEB


def test_infeasible_says_the_reason(tmp_path):
    s, _ = grounded_session(tmp_path)
    reply = s.send("pancakes with goat cheese please")
    assert (reply.category, reply.text) == ("infeasible", "Sorry, I don't have goat cheese.")
    guards = _notes(reply, "catalogue_guard")
    assert [g["decision"] for g in guards] == ["infeasible"] * 3 and guards[-1]["reason"] == "I don't have goat cheese"


@pytest.mark.parametrize("offered_port", [False, True], ids=["from the previous message", "from the blackboard"])
def test_ambiguous_offers_the_candidates_and_an_option_picks_one(tmp_path, offered_port):
    s, executor = grounded_session(tmp_path, offered_port)
    first = s.send("make me a sandwich")
    assert first.category == "ambiguous"
    assert first.text == "Which one: the bacon and egg sandwich or the peanut butter and jelly sandwich?"
    second = s.send("the second one")
    assert (second.category, second.task, second.done) == ("clear", PBJ, True) and executor.runs == [PBJ]


def test_unsure_grounding_lets_the_rest_of_the_tree_decide(tmp_path):
    s, executor = grounded_session(tmp_path)
    reply = s.send("hello, how are the pancakes today?")  # a question about a task: grounding is unsure
    assert (reply.category, reply.text) == ("fallback", "Let me think about that.") and not executor.runs
    assert s.blackboard_values()["grounding"]["decision"] is None
    assert {g["decision"] for g in _notes(reply, "catalogue_guard")} == {None}
    assert _notes(reply, "ground_request")[0]["doubts"] == ["a question"]


def test_a_grounded_edit_is_planned_and_executed(tmp_path):
    from engine.llm.scripted import ScriptedLLM
    from engine.runtime.session import Session

    path = tmp_path / "edit.yaml"
    path.write_text("""\
tree: grounded_edit
root:
  type: selector
  children:
    - type: sequence
      children:
        - {type: key_exists, key: plan}
        - {type: execute, plan: plan, category: modification}
    - type: sequence
      children:
        - {type: ground_request}
        - {type: catalogue_guard, decides: modification}
        - {type: plan_edit}
        - {type: validate_plan}
        - {type: say, text: Shall I?}
        - {type: await_user}
""")
    executor = Recorder()
    s = Session(path, "kitchen", ScriptedLLM({}), executor=executor)
    assert not s.send("full English, hold the beans").done, "a plan runs only once the user has seen it"
    reply = s.send("yes")
    assert reply.done and reply.llm_calls == 0
    steps = [step["action"] for step in reply.plan["sequence"]]
    assert not any("beans" in step for step in steps) and "serve()" in steps


# --------------------------------------------------------------------------------------------------
# The cases whose grounded decision was wrong, played on bt_action_plus with a perfect LLM behind the guards:
# a guard that decides wrongly fails them, one that abstains lets the (oracle) checks decide

GUARDED = [
    ("kitchen", "repair-stt-bacon-and-accent"), ("kitchen", "ref-option-a"), ("kitchen", "ref-hachapuri"),
    ("kitchen", "ref-basketball-then-pancakes"), ("kitchen", "ref-five-times-bacon"), ("kitchen", "ref-500-eggs"),
    ("kitchen", "infeasible-fifty-pancakes"), ("kitchen", "ref-bruschetta-green-tomatoes"),
    ("kitchen", "fallback-then-clear"), ("barista", "clear-tea-paraphrase"), ("barista", "ambiguous-just-a-coffee"),
    ("barista", "modification-flat-white-takeaway"), ("barista", "modification-oat-latte-accepted"),
    ("household", "ambiguous-mess-then-option-2"),
]


@pytest.mark.parametrize("domain_name, case_id", GUARDED, ids=[f"{d}:{c}" for d, c in GUARDED])
def test_guards_pass_the_cases_with_a_perfect_llm(domain_name, case_id):
    from engine.config.load import load_tree
    from engine.evaluation.cases import load_cases
    from engine.evaluation.evaluate import run_case
    from engine.evaluation.oracle import OracleLLM
    from engine.runtime.session import resolve_tree

    domain = load_domain(domain_name)
    case = next(c for c in load_cases(domain) if c.id == case_id)
    tree = load_tree(resolve_tree("bt_action_plus"))
    result = run_case(tree, domain, OracleLLM(tree, domain), case)
    assert result.passed, [(t.user, t.failures, t.text) for t in result.turns if not t.passed]


SOCIAL_CASES = [
    ("Thanks, bye!", ("thanks", "bye")),
    ("hello there", ("greeting",)),
    ("Good evening, Gregory!", ("greeting",)),  # the robot's name is no request
    ("Thanks Gregory, have a good day!", ("thanks", "bye")),  # "a good day": nothing to make, a goodbye
    ("ok, cheers", ("thanks", "okay")), ("no", ("no",)), ("Okay.", ("okay",)),
    ("Thanks, and pancakes please", ()),  # a task named: a request, not small talk
    ("hi, I could eat something", ()),  # a vague request
    ("no thanks", ("thanks", "no")),  # an answer when nothing is asked (a proposal's answer is read before)
    ("hello, can you help?", ()),
]


@pytest.mark.parametrize("text, kinds", SOCIAL_CASES, ids=[c[0] for c in SOCIAL_CASES])
def test_small_talk_alone_is_read_and_anything_more_is_not(text, kinds):
    from engine.grounding.decide import social

    assert social(ground(text, KITCHEN), KITCHEN) == kinds


def test_the_default_robot_answers_thanks_and_goodbye_without_listing_or_guessing():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM

    with Session("bt_action_plus", "kitchen", NoLLM(), calibration=None) as s:
        hello = s.send("Good morning, Gregory!")
        bye = s.send("Thanks, bye!")
    assert hello.category == bye.category == "fallback" and not hello.calls and not bye.calls
    assert hello.text.startswith("Hello! What can I do for you? I can do these: bacon and egg sandwich")
    assert bye.text == "You're welcome! Goodbye, see you soon!"


@pytest.mark.parametrize("text, removed", [
    ("Just plain pancakes, please.", ["maple_syrup", "berries"]),  # what is only put on the plate as it is
    ("a plain quesadilla", None),  # nothing is put on as it is: the task itself
    ("plain pancakes with berries", ["maple_syrup"]),  # what the message names stays
])
def test_plain_leaves_out_what_the_task_only_puts_on(text, removed):
    d = load_domain("kitchen")
    reading = decide(ground(text, d), d, lenient=True)
    if removed is None:
        assert reading is None or reading.edit is None or not reading.edit.remove
    else:
        assert reading.category == "modification" and list(reading.edit.remove) == removed


def test_a_social_phrase_is_not_declined_as_a_thing_to_make():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM

    with Session("bt_action_plus", "barista", NoLLM(), calibration=None) as s:
        reply = s.send("Thanks Mika, have a nice day!")
    assert reply.category == "fallback" and reply.text == "You're welcome! Goodbye, see you soon!" and not reply.calls


def test_no_when_nothing_is_proposed_asks_what_instead():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM

    with Session("bt_action_plus", "kitchen", NoLLM(), calibration=None) as s:
        declined = s.send("Can you fix my bike?")
        answer = s.send("no thanks")
    assert declined.category == "infeasible" and answer.category == "fallback" and not answer.calls
    assert answer.text.startswith("All right. What would you like instead? I can do these:")


def test_the_tasks_are_not_listed_twice_in_a_row():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM

    with Session("bt_action_plus", "kitchen", NoLLM(), calibration=None) as s:
        s.situate([("user", "Can you repaint the kitchen walls?"),
                   ("robot", "I'm sorry, but I can't do that. I can do these: bacon and egg sandwich.")])
        answer = s.send("no")
        again = s.send("hello")
    assert answer.category == "fallback" and answer.text == "All right. What would you like instead?"
    assert again.text.startswith("Hello! What can I do for you? I can do these:")  # not listed just before


def test_a_grounded_decline_and_an_executed_change_read_as_sentences():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM

    with Session("bt_action_plus", "kitchen", NoLLM(), calibration=None) as s:
        decline = s.send("Can you wash my car?")
        s.send("pancakes with double syrup")
        done = s.send("yes")
    assert decline.text == "I'm sorry, but I can't do that. I don't know how to wash my car."
    assert done.text == "Great, I will start on pancakes with maple syrup and berries with double maple syrup now."


def test_short_words_that_sound_different_are_not_slips_of_each_other():
    d = load_domain("household")
    g = ground("Two glasses of water, one for me and one for my wife.", d)
    assert "cleaning_wipes" not in g.items
    assert "kitchen_counter" not in ground("Give me a hand with the clutter.", d).items
    assert "watering_can" in ground("Fetch the can from the shed.", d).items


def test_yes_after_a_decline_takes_no_task_that_a_statement_named():
    """A decline that names the task in a statement and then asks "would you like something else?": a "yes"
    to that question is not a yes to the task (it was a false execution); to a question naming it, it is."""
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM
    from engine.semantic.intent import referent

    d = load_domain("kitchen")
    decline = ("I'm sorry, but I can't do that: bean and cheese quesadilla always uses the same amount of beans. "
               "Would you like something else?")
    assert referent("Great, go ahead.", decline, d) is None
    assert referent("Great, go ahead.", "Just to be sure: would you like the bean and cheese quesadilla?", d) \
        == "bean_and_cheese_quesadilla"
    with Session("bt_action_plus", "kitchen", NoLLM(), calibration=None) as s:
        s.situate([("user", "A quesadilla with twice the beans"), ("robot", decline)])
        reply = s.send("Great, go ahead.")
    assert not reply.done and reply.category != "clear"


@pytest.mark.parametrize("text, asks", [
    ("So what can you actually do?", "catalogue"), ("What are my options?", "catalogue"),
    ("What have you got?", "catalogue"),
    ("Do you do anything vegetarian?", "pick"), ("Surprise me with something nice.", "pick"),
    ("What would you pick?", "pick"),
    ("What's your favourite room in the house?", None), ("Do you take card?", None),
    ("How do you make a quesadilla?", None),  # names a task: not a question about what there is
    ("Can you wash my car?", None),  # asks for a thing the domain lacks
])
def test_a_question_about_what_there_is_asks_for_options(text, asks):
    from engine.grounding.decide import asks_for_options

    assert asks_for_options(ground(text, KITCHEN)) == asks


@pytest.mark.parametrize("domain, text, other", [
    ("barista", "Do you take card?", True), ("barista", "Where are the toilets?", True),
    ("barista", "What's good here?", False),  # asks for a pick
    ("barista", "Do you have oat milk?", False),  # names an item
    ("barista", "How much is a latte?", False),  # names a task
    ("kitchen", "Can you walk the dog?", False),  # a request, not a question about something else
    ("kitchen", "What's your favourite colour?", True),  # the robot's own taste in a thing the domain lacks
    ("barista", "What's your favourite drink?", False),  # asks for a pick
    ("kitchen", "Is it going to rain this afternoon?", True),  # "rain this afternoon" is no imperative
    # a question after a time, place, person or amount, whatever words of the domain it uses
    ("barista", "What time does the café close today?", True), ("barista", "How long have you worked here?", True),
    ("barista", "What time do you close?", True),  # not a question about what there is to choose
    ("household", "Where should I start with the chores?", False),  # asks what to do
    ("barista", "When you can, could you make me something warm?", False),  # a request inside it
    ("barista", "Why not something warm?", False),  # a suggestion
    ("barista", "Hmm, which one would you have?", False),  # asks for a pick
    # praise for the robot that asks for nothing
    ("barista", "Lovely music you're playing.", True), ("household", "You did a great job yesterday.", True),
    ("household", "Great job, could you fold the laundry now?", False),  # a request after the praise
    ("barista", "You're lovely, I'd like something sweet.", False),  # a wish after it
    # a question how a thing is done asks to be told, whatever task it names
    ("kitchen", "Can you tell me how to make pancakes?", True), ("barista", "How do you make a flat white?", True),
    ("household", "Could you explain how the dishwasher is loaded?", True),
    ("kitchen", "How about pancakes?", False), ("barista", "How do I get a flat white?", False),  # asks for it
])
def test_a_question_about_something_else_is_small_talk(domain, text, other):
    from engine.grounding.decide import asks_about_something_else

    d = load_domain(domain)
    assert asks_about_something_else(ground(text, d), d) is other


def test_the_offline_default_answers_a_question_about_something_else_without_offering_tasks():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM, heads_alone

    with Session("bt_action_plus", "barista", NoLLM(), calibration=heads_alone("barista")) as s:
        reply = s.send("Where are the toilets?")
    assert reply.category == "fallback" and not reply.done and not reply.calls
    assert reply.text.startswith("I'm afraid I can't help with that. I can do these: espresso")


def test_how_are_you_is_a_greeting_answered_as_one():
    from engine.grounding.decide import social
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM, heads_alone

    assert social(ground("Hi Gregory, how are you doing today?", KITCHEN), KITCHEN) == ("greeting", "wellbeing")
    assert social(ground("How are you? Can I get pancakes?", KITCHEN), KITCHEN) == ()  # a request follows
    with Session("bt_action_plus", "kitchen", NoLLM(), calibration=heads_alone("kitchen")) as s:
        reply = s.send("Hey, how are you today?")
    assert reply.category == "fallback" and not reply.done
    assert reply.text.startswith("I'm doing well, thank you! What can I do for you?")


def test_the_offline_default_answers_what_can_you_do_by_offering_the_tasks():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM, heads_alone

    with Session("bt_action_plus", "kitchen", NoLLM(), calibration=heads_alone("kitchen")) as s:
        reply = s.send("So what can you actually do?")
    assert reply.category == "ambiguous" and not reply.done and not reply.calls
    titles = [t.title for t in s.domain.tasks.values()]
    assert all(t in reply.text for t in titles) and reply.text.endswith("Which one would you like?")


def test_it_is_stays_a_statement_and_the_possessive_s_goes():
    assert tokenize("It's bin day, what's good? The cat's bowl") == [
        "it", "is", "bin", "day", ",", "what", "is", "good", "?", "the", "cat", "bowl"]


@pytest.mark.parametrize("domain, text, task", [
    ("household", "It's bin day, can you put the bins out?", "take_out_the_rubbish"),
    ("kitchen", "The living room floor is filthy, could you vacuum and mop it?", None),
])
def test_a_statement_before_the_request_leaves_no_stray_words(domain, text, task):
    d = load_domain(domain)
    grounding = ground(text, d)
    assert grounding.stray == ()
    assert [m.task for m in grounding.tasks][:1] == ([task] if task else [])


def test_a_statement_alone_is_still_read_word_for_word():
    assert ground("The living room floor is filthy.", KITCHEN).stray == ("filthy",)


@pytest.mark.parametrize("text", ["Would you mind making me a peanut butter and jam sandwich?",
                                  "Could you be getting me a peanut butter and jelly sandwich?"])
def test_an_inflected_request_verb_is_a_verb(text):
    grounding = ground(text, KITCHEN)
    assert grounding.stray == () and [m.task for m in grounding.tasks] == [PBJ]


def test_verb_base_finds_the_verb_an_inflection_comes_from():
    from engine.grounding.words import verb_base

    verbs = {"make", "mop", "bring", "fix"}
    assert [verb_base(w, verbs) for w in ("making", "mopping", "brings", "fixes", "morning", "thing")] == [
        "make", "mop", "bring", "fix", None, None]


@pytest.mark.parametrize("domain, text, task", [
    ("barista", "can i have a cap a chino please", "cappuccino"),
    ("barista", "amer a car no please", "americano"),
    ("kitchen", "peanut butter and jelly sand witch please", PBJ),
])
def test_a_long_name_heard_as_several_words_is_joined_again(domain, text, task):
    from engine.grounding.parse import rejoined
    from engine.grounding import lexicon

    d = load_domain(domain)
    assert len(rejoined(tokenize(text), lexicon(d))) < len(tokenize(text))
    assert [m.task for m in ground(text, d).tasks] == [task]


@pytest.mark.parametrize("text", ["It's bin day, can you put the bins out?", "Could you take the dog for a walk?",
                                  "Can you deal with the dishes?"])
def test_words_that_make_no_name_together_stay_apart(text):
    from engine.grounding.parse import rejoined
    from engine.grounding import lexicon

    assert rejoined(tokenize(text), lexicon(load_domain("household"))) == tokenize(text)


def test_and_a_verb_on_a_pronoun_is_another_step_of_the_task_named_not_an_item_added():
    household = load_domain("household")
    grounding = ground("Load the dishwasher and put it on.", household)
    assert [m.task for m in grounding.tasks] == ["load_and_run_the_dishwasher"]
    assert grounding.doubts == () and grounding.changes == () and grounding.stray == ()
    added = ground("a bacon and egg sandwich and bacon", KITCHEN)
    assert added.changes == ({"op": "add", "item": "bacon", "count": None},)


@pytest.mark.parametrize("domain, text, reason", [
    ("household", "Fetch my car keys, please.", "I don't know how to fetch my car keys"),
    ("kitchen", "Please repaint the kitchen walls.", "I don't know how to repaint the kitchen walls"),
    ("barista", "Could you warm up a croissant for me?", "I don't know how to warm up a croissant"),
    ("kitchen", "Could you make me a goat cheese salad?", "I don't know how to make a goat cheese salad"),
])
def test_a_thing_asked_for_whose_last_word_the_domain_lacks_is_declined_by_name(domain, text, reason):
    d = load_domain(domain)
    decision = decide(ground(text, d), d)
    assert decision.category == "infeasible" and decision.reason == reason


def test_an_edit_on_a_known_item_with_an_unknown_word_stays_a_doubt():
    grounding = ground("pancakes with maple serum", KITCHEN)
    assert grounding.doubts and decide(grounding, KITCHEN) is None


def test_an_unknown_word_that_may_end_a_longer_item_name_is_no_thing_asked_for():
    grounding = ground("can I have the maple serum", KITCHEN)  # "maple syrup", misheard
    assert grounding.unknown == () and decide(grounding, KITCHEN) is None


@pytest.mark.parametrize("domain, text, task, removed", [
    ("barista", "Just a plain flat white then.", "flat_white", None),  # puts nothing on: plain is as it is
    ("barista", "a plain hot chocolate", "hot_chocolate", ("whipped_cream",)),  # the topping goes
])
def test_plain_leaves_out_what_the_task_puts_on_and_else_means_as_it_is(domain, text, task, removed):
    d = load_domain(domain)
    grounding = ground(text, d)
    strict, lenient = decide(grounding, d), decide(grounding, d, lenient=True)
    if removed is None:
        assert strict.category == "clear" and strict.task == task
    else:
        assert strict is None and lenient.category == "modification" and lenient.edit.remove == removed


def test_what_one_has_got_is_no_request():
    grounding = ground("I've got a real sweet tooth today.", KITCHEN)
    assert grounding.unknown == () and decide(grounding, KITCHEN) is None


def test_it_after_a_statement_is_the_thing_the_statement_is_about():
    decision = decide(ground("The kitchen tap is dripping, can you fix it?", KITCHEN), KITCHEN)
    assert decision.category == "infeasible" and decision.reason == "I don't know how to fix the kitchen tap"
    known = ground("The living room floor is filthy, could you vacuum and mop it?", KITCHEN)
    assert known.unknown == ()  # the floor is a thing of the domain: nothing to decline


def test_a_verb_that_is_also_an_item_name_opening_a_request_is_the_verb():
    household = load_domain("household")
    assert ground("Water the plants please", household).items == ()  # not the glass of water
    water = decide(ground("Water please", household), household)  # no article after it: the thing asked for
    assert water.category == "clear" and water.task == "bring_a_glass_of_water"
    barista = load_domain("barista")  # a verb that names no item stays what it was: here an edit word
    added = ground("Could you add a pump of hazelnut to my cappuccino?", barista)
    assert [c["item"] for c in added.changes] == ["hazelnut_syrup"] and added.stray == ()


def test_an_answer_that_leaves_the_pick_among_the_offers_to_the_robot_offers_them_again():
    d = load_domain("household")
    offer = "I could tidy the living room, vacuum downstairs or take out the rubbish. Which would you like?"
    offered = ("tidy_the_living_room", "vacuum_downstairs", "take_out_the_rubbish")
    for text in ("Hmm, what do you think matters most?", "You decide.", "Which one would you do first?"):
        decision = decide(ground(text, d, previous=offer), d)
        assert decision is not None and decision.category == "ambiguous" and decision.candidates == offered, text
    for text in ("Neither, what else is there?", "Hmm, what do you think matters most?"):  # other tasks; no offer
        previous = None if text.startswith("Hmm") else offer
        decision = decide(ground(text, d, previous=previous), d)
        assert decision is None or decision.candidates != offered, text


def test_do_before_a_subject_asks_a_question_and_names_no_thing_to_do():
    d = load_domain("household")
    assert not ground("What do you think matters most?", d).unknown  # not "do matters most"
    assert ground("Can you do the ironing?", d).unknown  # "do" as the verb still asks for the thing


def test_an_ambiguous_request_naming_items_is_offered_the_tasks_that_use_them():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM, heads_alone

    d = load_domain("kitchen")
    with Session("bt_action_plus", d, NoLLM(), calibration=heads_alone("kitchen")) as s:
        reply = s.send("Something with tomatoes in it.")
    assert reply.category == "ambiguous" and not reply.done
    offered = sorted((reply.text.index(t.title), t) for t in d.tasks.values() if t.title in reply.text)
    uses = ["tomato" in " ".join(f"{st.action} {st.args}" for st in t.steps) for _, t in offered]
    assert uses == [True, True, True]  # the three that use tomatoes, and no other
    from engine.nodes.planning import using_what_is_named  # what the shortlist offers first

    every = list(d.tasks)
    assert using_what_is_named(every, ground("Anything savoury with tomatoes?", d).as_dict(), d) == [
        "full_english_breakfast", "tortilla_with_tomatoes_beans_and_egg_huevos_rancheros",
        "grilled_tomato_and_mushroom_bruschetta"]
    assert "full_english_breakfast" not in using_what_is_named(every, ground("Something without beans?", d).as_dict(), d)
    assert using_what_is_named(every, ground("The pancakes with tomatoes", d).as_dict(), d) == []  # names a task


@pytest.mark.parametrize("text, candidates", [
    ("The, um... what was it... the one with the tortilla.",  # a description by what it has, not an add
     ("tortilla_with_tomatoes_beans_and_egg_huevos_rancheros", "bean_and_cheese_quesadilla")),
    ("Hmm, the quesadilla or the huevos rancheros... I can't decide, which one's better?",  # "better" no batter
     ("bean_and_cheese_quesadilla", "tortilla_with_tomatoes_beans_and_egg_huevos_rancheros")),
])
def test_a_request_between_tasks_is_ambiguous_among_them(text, candidates):
    decision = decide(ground(text, KITCHEN), KITCHEN)
    assert decision is not None and decision.category == "ambiguous" and decision.candidates == candidates


@pytest.mark.parametrize("text, reason", [
    ("Could you take the dog for a walk?", "I don't know how to take the dog for a walk"),
    ("I'll take a latte.", "I don't know how to make a latte"),  # the user's "take" orders it
])
def test_take_asks_for_a_thing_and_the_decline_says_what(text, reason):
    decision = decide(ground(text, KITCHEN), KITCHEN)
    assert decision is not None and decision.category == "infeasible" and decision.reason == reason


@pytest.mark.parametrize("text, named", [
    ("Could you help me with the laundry?", False),  # help in general: ask, never propose the first fit
    ("Could you help me fold the laundry?", True),  # help doing the task named
    ("A coffee with milk, whichever you like.", False),
    ("Tidy the living room, please.", True),
])
def test_a_vague_verb_keeps_a_best_reading_from_being_proposed_at_once(text, named):
    from engine.nodes.grounding import _names_its_task

    d = load_domain("barista" if "coffee" in text else "household")
    g = ground(text, d)
    reading = decide(g, d, lenient=True)
    assert (reading is not None and _names_its_task(g, reading, d)) is named


def test_it_after_a_statement_is_a_thing_beyond_the_domain_when_no_action_of_it_is_asked_for():
    d = load_domain("household")
    leak = decide(ground("The bathroom tap is leaking, can you fix it?", d), d)  # "tap": a word of its texts
    assert leak is not None and leak.category == "infeasible" and leak.reason == "I don't know how to fix the bathroom tap"
    assert not ground("The bins are full, can you do them?", d).unknown  # "do" may ask for a known task


def test_leave_the_item_where_it_is_leaves_it_out_and_asks_no_question():
    d = load_domain("household")
    decision = decide(ground("Tidy the living room, but leave the books where they are.", d), d)
    assert decision is not None and decision.category == "modification" and decision.edit.remove == ("books",)
    assert "a question" in ground("Where are the books?", d).doubts


def test_a_task_named_in_part_that_has_the_item_named_is_read_before_a_swap_into_another():
    d = load_domain("household")
    reading = decide(ground("The kids left their toys everywhere, can you put them away?", d), d, lenient=True)
    assert reading is not None and (reading.category, reading.task) == ("clear", "put_the_toys_away")


def test_a_task_named_only_in_part_beside_another_is_asked_about_before_it_runs():
    from engine.nodes.grounding import GroundingAccounts

    d = load_domain("barista")

    def loose(text):
        ports = {"grounding": ground(text, d).as_dict(), "task": "cup_of_english_breakfast_tea"}
        node = type("Node", (), {"read": staticmethod(ports.get), "runtime": type("R", (), {"domain": d})})()
        return GroundingAccounts.loose_ends(node)  # the guard's own reading, on a stand-in for its ports

    assert loose("A tea, please.")["unnamed"] == ["chai_latte"]  # "tea" also names the chai latte in part
    assert loose("A cup of English breakfast tea, please.")["unnamed"] == []  # named in full


def test_a_new_count_instead_of_the_old_is_a_count_not_a_swap():
    g = ground("Can I have the avocado toast with sausage, but with two sausages instead of one?", KITCHEN)
    d = decide(g, KITCHEN)
    assert not g.doubts and d.category == "modification" and d.edit.set == {"sausages": 2} and not d.edit.swap
    assert len(g.quantities) == 1  # counted once, though two edit words read it
    swap = decide(ground("Pancakes with bacon instead of berries", KITCHEN), KITCHEN)
    assert swap.edit.swap == (("berries", "bacon"),)  # an item after "instead of" is still a swap


def test_a_request_that_names_only_items_is_read_by_the_tasks_that_have_them():
    listed = decide(ground("Can I have a plate with bacon, a fried egg, toast, beans, tomatoes, sausages and "
                           "mushrooms?", KITCHEN), KITCHEN)
    assert listed.category == "clear" and listed.task == "full_english_breakfast"  # only it has them all
    beans = decide(ground("I feel like beans today.", KITCHEN), KITCHEN)
    assert beans.category == "ambiguous" and {"bean_and_cheese_quesadilla",
                                              "tortilla_with_tomatoes_beans_and_egg_huevos_rancheros"} <= set(beans.candidates)
    assert decide(ground("I feel like bacon today.", KITCHEN), KITCHEN).category == "ambiguous"
    both = decide(ground("Can I have bacon, eggs and toast?", KITCHEN), KITCHEN)  # two tasks have all three
    assert both is None or both.category == "ambiguous"  # (and one title is named in part): never run at once
    # one or two items of a single task are no reading of it, nor is a task named in part, nor a verb's object
    assert decide(ground("Can I get plain rice", KITCHEN), KITCHEN) is None
    assert decide(ground("grilled tomato and mushroom to set up", KITCHEN), KITCHEN, lenient=True).category == "clear"
    assert decide(ground("Can you grill the mushrooms?", KITCHEN), KITCHEN) is None or \
        decide(ground("Can you grill the mushrooms?", KITCHEN), KITCHEN).category != "ambiguous"


def test_a_compound_heard_apart_is_joined_and_an_unknown_one_is_read_as_its_head():
    household = load_domain("household")
    g = ground("empty the dish washer and put the clean stuff a way", household)
    assert "dishwasher" in g.words and "away" in g.words and not g.unknown
    assert "plants" in ground("Water the houseplants", household).words  # the plants of water_plants
    barista = load_domain("barista")
    assert "pineapple" in ground("A pineapple juice", barista).words  # a head that is an item's is never taken


def test_a_message_whose_only_word_of_the_domain_is_a_vague_one_asks_for_a_pick():
    from engine.grounding.decide import asks_for_options

    household = load_domain("household")
    assert asks_for_options(ground("This place is a real mess.", household), household) == "pick"
    assert asks_for_options(ground("This place is a real mess.", household)) is None  # vague words are the domain's
    assert asks_for_options(ground("You did a great job yesterday.", household), household) is None  # praise


def test_a_word_of_task_names_said_as_a_verb_asks_for_the_thing_after_it():
    household = load_domain("household")
    windows = decide(ground("Clean the windows.", household), household)
    assert windows.category == "infeasible" and windows.reason == "I don't know how to clean the windows"
    assert decide(ground("Clear the dining table", household), household).task == "clear_the_dining_table"


def test_never_mind_on_its_own_calls_off_what_came_before():
    fry_up = decide(ground("Never mind. A fry-up would be great.", KITCHEN), KITCHEN)
    assert fry_up.category == "clear" and fry_up.task == FEB
    assert decide(ground("Never mind the pancakes.", KITCHEN), KITCHEN) is None  # not on its own


def test_what_the_domain_lacks_is_named_in_the_users_words():
    from engine.grounding.decide import lacking

    barista = load_domain("barista")
    assert lacking(ground("Can I get a matcha latte?", barista), barista) == ["matcha"]
    assert lacking(ground("Can I get a chai latte?", barista), barista) == []


def test_the_shortlist_puts_the_tasks_that_do_what_is_said_first():
    from engine.nodes.planning import doing_what_is_said

    household = load_domain("household")
    g = ground("Bring me something, would you?", household).as_dict()
    assert doing_what_is_said(list(household.tasks), g, household) == ["bring_my_reading_glasses", "bring_a_glass_of_water"]
    named = ground("Bring my reading glasses", household).as_dict()
    assert doing_what_is_said(list(household.tasks), named, household) == []  # a task named: no reordering


def test_the_shortlist_puts_the_tasks_using_a_kind_said_first():
    from engine.nodes.planning import of_a_kind_said

    barista = load_domain("barista")
    coffee = of_a_kind_said(list(barista.tasks), ground("Just a coffee.", barista).as_dict(), barista)
    assert "espresso" in coffee and "flat_white" in coffee and "cup_of_english_breakfast_tea" not in coffee
    # plainest first (fewest items: espresso, then the three six-item coffees, then mocha and cappuccino),
    # ties in the order given: the most likely first whatever the catalogue's order
    assert coffee[0] == "espresso" and set(coffee[1:4]) == {"americano", "caffe_latte", "flat_white"}
    likely_first = ["flat_white", "mocha", "americano", "espresso", "caffe_latte"]
    assert of_a_kind_said(likely_first, ground("Just a coffee.", barista).as_dict(), barista) == [
        "espresso", "flat_white", "americano", "caffe_latte", "mocha"]
    assert of_a_kind_said(list(barista.tasks), ground("A flat white.", barista).as_dict(), barista) == []


def test_leaving_out_what_the_task_does_not_use_is_no_reason_to_give_up_its_best_reading():
    barista = load_domain("barista")
    g = ground("Latte, soy milk, no sugar.", barista)
    assert decide(g, barista) is None  # not sure enough to act on
    best = decide(g, barista, lenient=True)
    assert best.category == "modification" and best.edit.swap == (("whole_milk", "soy_milk"),) and not best.edit.remove


def test_an_answer_revises_the_proposed_edit():
    from engine.domain.edit import Edit
    from engine.grounding.decide import revision

    proposed = Edit("full_english_breakfast", remove=("grilled_tomatoes",))
    more = revision(proposed, ground("Yes, but without the beans too.", KITCHEN), KITCHEN)
    assert more.remove == ("grilled_tomatoes", "beans")
    assert revision(proposed, ground("no, make it plain", KITCHEN), KITCHEN).is_empty  # back to the task as it is
    assert revision(proposed, ground("yes please", KITCHEN), KITCHEN) is None  # no change asked
    assert revision(proposed, ground("the pancakes instead", KITCHEN), KITCHEN) is None  # another task


def test_a_later_edit_goes_on_top_of_an_earlier_one():
    from engine.domain.edit import Edit

    earlier = Edit("t", remove=("a",), add=("b",), swap=(("m", "n"),), scale={"c": 2.0})
    later = earlier.revised_by(Edit("t", remove=("b",), add=("a",), swap=(("m", "o"),), set={"c": 3}))
    assert later.remove == ("b",) and later.add == () and later.swap == (("m", "o"),)
    assert later.scale == {"c": 2.0} and later.set == {"c": 3}


def test_a_no_that_calls_off_what_came_before_is_no_edit():
    for text in ("No, I'd rather have the pancakes.", "no wait, the pancakes instead"):
        g = ground(text, KITCHEN)
        assert not g.doubts and not g.stray and not g.changes, text
        assert decide(g, KITCHEN).task == "pancakes_with_maple_syrup_and_berries"
    assert ground("No bacon, please", KITCHEN).changes == ({"op": "remove", "item": "bacon"},)


def test_a_task_named_in_part_only_by_words_another_says_with_more_is_not_named():
    assert ground("I'd like the peanut butter sandwich", KITCHEN).partial == ("peanut_butter_and_jelly_sandwich",)
    assert set(ground("I want a sandwich.", KITCHEN).partial) == {"bacon_and_egg_sandwich",
                                                                   "peanut_butter_and_jelly_sandwich"}  # a tie


def test_a_thing_asked_for_is_read_before_where_it_is():
    windows = decide(ground("Clean the windows in the living room.", KITCHEN), KITCHEN)
    assert windows.category == "infeasible" and windows.reason == "I don't know how to clean the windows"
    household = load_domain("household")
    assert decide(ground("Help me get the house in order.", household), household) is None  # "in order": no place
    blanket = ground("Bring me the blanket from the lounge", household)
    assert not blanket.unknown  # a known thing, from a known place


def test_a_clause_that_says_when_and_the_tasks_own_place_are_no_words_left_over():
    household = load_domain("household")
    g = ground("tidy up the lounge before the guests come", household)
    assert not g.stray and decide(g, household).task == "tidy_the_living_room"
    kept = ground("Tidy the living room before you vacuum the hallway", household)
    assert decide(kept, household) is None or decide(kept, household).category != "clear"  # a verb: more asked


# --------------------------------------------------------------------------------------------------
# Counts and measures, and declines that are sentences (issue 24, item 5)

# A catalogue whose tasks are named like their items ("bacon" is a task and an item), as generated catalogues
# are: a count before a unit ("two slices of") counts the item after "of", never the task so many times.
GRILL = """\
domain: grill
title: Grill
persona: {name: Gil, role: a robot at a grill, greeting: "Hi, I am Gil."}
limits: {max_quantity: 6, max_steps: 10}
plans: {end_with: [serve]}
item_kinds: {meat: meat to grill, bread: bread, dish: made by an action}
items:
  bacon: {kind: meat, description: Streaky bacon., stock: 8}
  sausage: {kind: meat, description: A pork sausage., synonyms: [sausages], stock: 8}
  bread: {kind: bread, description: A slice of bread., stock: 8}
  plate: {kind: dish, description: What is served.}
actions:
  grill:
    description: Grill meat or bread.
    params: [{name: food, type: item, kinds: [meat, bread]}, {name: count, type: number, min: 1, max: 4}]
    consumes: {$food: $count}
    produces: {plate: 1}
  serve:
    description: Hand the plate over.
tasks:
  %s
"""
# (id, title, steps): synthetic titles of the kinds generated catalogues make
GRILL_TASKS = [("bacon", "bacon", ["grill(bacon, 1)", "serve()"]),
               ("grilled_sausage", "grilled sausage", ["grill(sausage, 1)", "serve()"]),
               ("hot_toast", "hot toast", ["grill(bread, 2)", "serve()"]),
               ("griddled_sausage_sandwich", "griddled sausage sandwich",
                ["grill(bread, 2)", "grill(sausage, 1)", "serve()"])]


@pytest.fixture(scope="module")
def grill(tmp_path_factory):
    tasks = "\n  ".join(f"{tid}:\n    title: {title}\n    description: Grills it.\n    steps: {steps}"
                        for tid, title, steps in GRILL_TASKS).replace("'", '"')
    path = tmp_path_factory.mktemp("grill") / "domain.yaml"
    path.write_text(GRILL % tasks)
    return load_domain(path)


@pytest.mark.parametrize("text, expected", [
    # the count is of the item after "of" (before: "make the bacon twice")
    ("Two slices of bacon", ("modification", "bacon", {"set": {"bacon": 2}})),
    ("three rashers of bacon please", ("modification", "bacon", {"set": {"bacon": 3}})),
    ("a couple of slices of bacon", ("modification", "bacon", {"set": {"bacon": 2}})),
    # a number before the task's own name, no unit: still how many times (or a doubt), as before
    ("two grilled sausages", ("modification", "grilled_sausage", {"scale": {"*": 2.0}})),
    # "a few": no number, so no guess
    ("a few slices of bacon", None),
    # a fraction: the item is named, the amount is no count
    ("half a bowl of bacon", None), ("one and a half grilled sausages", None),
])
def test_counts_in_units_count_the_item(grill, text, expected):
    decision = decide(ground(text, grill), grill)
    assert check(decision, expected), decision


def test_a_count_word_reads_as_its_number():
    for text, value in (("a couple of eggs", 2), ("a pair of eggs", 2), ("a dozen eggs", 12), ("two eggs", 2)):
        g = ground(text, KITCHEN)
        assert g.quantities[0]["value"] == value and g.quantities[0]["ref"] == "egg", text
    for text in ("a few eggs", "several eggs"):  # no number: never a count, never a thing asked for
        g = ground(text, KITCHEN)
        assert not g.quantities and not g.unknown and decide(g, KITCHEN) is None, text


def test_a_fraction_names_the_item_and_is_no_scaling():
    g = ground("a latte with half a cup of oat milk", BARISTA)
    assert {"op": "add", "item": "oat_milk", "count": None} in g.changes
    assert not any(c["op"] == "scale" for c in g.changes) and decide(g, BARISTA) is None
    assert decide(g, BARISTA, lenient=True).edit.swap == (("whole_milk", "oat_milk"),)
    assert ground("stir fry with half the rice", KITCHEN).changes == (
        {"op": "scale", "item": "rice", "factor": 0.5, "text": "rice"},)  # "half the X" still halves it
    counted = decide(ground("a latte with two shots of vanilla", BARISTA), BARISTA)
    assert counted.edit.set == {"vanilla_syrup": 2}  # a unit not in the item's name: two of the item


BARISTA = load_domain("barista")
DECLINE = re.compile(r"^I don't (know how to [a-z]+( [a-z]+)? (?!(a|an|the|some|my)\b)\S|have \S)")


@pytest.mark.parametrize("domain", ["kitchen", "barista", "household", "grill"])
@pytest.mark.parametrize("frame, verb", [("{} please", None), ("Hi, {}, please.", None), ("{}", None),
                                         ("make me {}", "make"), ("Could you make me {}?", "make"),
                                         ("I'd like {}.", "make"), ("bake me {}", "bake"),
                                         ("can you polish {}?", "polish")])
@pytest.mark.parametrize("thing", ["a dessert topping", "a slice of lemon cake", "the garden shed",
                                   "some frozen yoghurt", "a quokka"])
def test_a_decline_is_a_sentence_with_its_verb(domain, frame, verb, thing, grill):
    d = grill if domain == "grill" else load_domain(domain)
    decision = decide(ground(frame.format(thing), d), d)
    if decision is None or decision.category != "infeasible" or "I don't" not in decision.reason:
        return  # not declined by grounding (unsure: a lone word, a question...)
    assert DECLINE.match(decision.reason), decision.reason
    if verb is None:
        assert decision.reason.startswith("I don't have "), decision.reason
    else:
        assert decision.reason.startswith(f"I don't know how to {verb} "), decision.reason


def test_declines_on_the_shipped_domains_keep_the_verb_said():
    kitchen = KITCHEN
    assert decide(ground("A smoked salmon bagel, please.", kitchen), kitchen).reason == \
        "I don't have a smoked salmon bagel"  # no verb said
    assert decide(ground("Can you make me a pepperoni pizza?", kitchen), kitchen).reason == \
        "I don't know how to make a pepperoni pizza"
    assert decide(ground("I'd like a pepperoni pizza", kitchen), kitchen).reason == \
        "I don't know how to make a pepperoni pizza"  # a wish orders it: made
    assert decide(ground("Pancakes with goat cheese", kitchen), kitchen).reason == "I don't have goat cheese"


HOTEL = load_domain("hotel")


@pytest.mark.parametrize("text, task, values", [
    ("I'd like a memory foam pillow, my neck is killing me.", "bring_a_pillow", {"pillow": "memory_foam_pillow"}),
    ("A caesar salad for me, thanks.", "order_a_salad", {"salad": "caesar_salad"}),
    ("A pot of green tea please.", "order_a_pot_of_tea", {"tea": "green_tea"}),
    ("I need a European plug adapter.", "bring_a_plug_adapter", {"adapter": "eu_adapter"}),
    ("set the room temperature to 22 degrees", "set_the_room_temperature", {"temperature": 22}),
    ("book a wake-up call at seven", "book_a_wake_up_call", {"time": "seven"}),
    ("close the curtains", "set_the_curtains", {"position": "closed"}),
])
def test_a_value_of_the_tasks_own_parameter_is_its_own_word(text, task, values):
    from engine.grounding.values import read_values
    grounding = ground(text, HOTEL)
    decision = decide(grounding, HOTEL)
    assert decision is not None and (decision.category, decision.task) == ("clear", task), grounding
    assert read_values(grounding, HOTEL.tasks[task], HOTEL).values == values


def test_the_task_named_alone_still_asks_which_value():
    from engine.grounding.values import read_values
    grounding = ground("bring me a pillow", HOTEL)
    assert decide(grounding, HOTEL).task == "bring_a_pillow"
    assert "pillow" not in read_values(grounding, HOTEL.tasks["bring_a_pillow"], HOTEL).values


def test_a_catalogue_word_is_no_misspelling_of_another_name():
    grounding = ground("Please give the bathroom a proper clean.", HOTEL)
    assert "bring_a_bathrobe" not in {m.task for m in grounding.tasks} and "adult_bathrobe" not in grounding.items


def test_a_message_trailing_off_with_or_is_never_run():
    grounding = ground("bring a pillow um or", HOTEL)
    assert decide(grounding, HOTEL) is None and grounding.doubts


def test_and_the_item_as_well_adds_it():
    barista = load_domain("barista")
    decision = decide(ground("a latte and the oat milk as well", barista), barista)
    assert decision.category == "modification" and decision.edit.add == ("oat_milk",) and not decision.edit.swap


def test_a_composed_plan_keeps_the_values_said():
    decision = decide(ground("a foam pillow and a blanket too", HOTEL), HOTEL)
    assert decision.category == "modification" and decision.edit.then == ("bring_an_extra_blanket",)
    assert decision.edit.swap == (("feather_pillow", "foam_pillow"),)


@pytest.mark.parametrize("text", ["book a wake-up call for tomorrow", "wake me tomorrow"])
def test_time_words_name_nothing_lacking(text):
    grounding = ground(text, HOTEL)
    assert not grounding.unknown and not grounding.doubts
    assert decide(ground("make me a kite tomorrow", KITCHEN), KITCHEN).reason == "I don't know how to make a kite"


@pytest.mark.parametrize("text", ["Morning Bellamy!", "good evening", "Good morning, Bellamy.", "Hi there!"])
def test_a_message_that_only_greets_names_no_task(text):
    from engine.grounding.decide import social

    grounding = ground(text, HOTEL)  # "morning" is a word of the wake-up call's and the newspaper's names
    assert not grounding.tasks and not grounding.partial and not grounding.heads
    assert social(grounding, HOTEL) == ("greeting",) and decide(grounding, HOTEL) is None
    assert ground("Morning Bellamy, a morning paper please", HOTEL).tasks  # a greeting before a request


@pytest.mark.parametrize("text, other", [
    ("Is the pool open late tonight?", True),  # a yes/no question about the world, whatever titles share a word
    ("Where's a good place for dinner nearby?", True),  # "place" heard as "plate" is no task asked for
    ("Is the bar open?", True),
    ("Do you have a spare phone charger?", False),  # asks for a thing
    ("Is it possible to bring more towels?", False),  # a request verb
    ("Can you bring more towels?", False),
])
def test_a_yes_no_question_about_the_world_asks_for_nothing(text, other):
    from engine.grounding.decide import asks_about_something_else

    assert asks_about_something_else(ground(text, HOTEL), HOTEL) is other


def test_a_slip_next_to_a_word_of_one_task_name_picks_that_task():
    # "soop" is one edit from "soup" and "soap": "tomato" is a word of the soup task's soups
    grounding = ground("could i get the tomato soop", HOTEL)
    assert [m.task for m in grounding.tasks] == ["order_soup"] and "bring_soap" not in grounding.partial
    assert decide(grounding, HOTEL).as_dict()["task"] == "order_soup"
    assert {m.task for m in ground("some soop please", HOTEL).tasks} == {"order_soup", "bring_soap"}  # no context


def test_a_value_of_one_task_with_a_count_it_takes_is_that_task():
    grounding = ground("Two cappuccinos to room 208 please.", HOTEL)
    assert [m.task for m in grounding.tasks] == ["order_coffee"] and not grounding.doubts
    assert not grounding.stray and grounding.items == ("cappuccino",)  # "room 208": where, not a count or a thing
    assert not any(q["value"] == 208 for q in grounding.quantities)
    assert decide(grounding, HOTEL).as_dict()["category"] == "clear"
    assert not ground("Six cappuccinos please", HOTEL).tasks  # more than the task's count takes


def test_a_room_that_needs_attention_is_a_vague_request_not_a_thing_lacking():
    household = load_domain("household")
    g = ground("The living room could really use some attention.", household)
    assert not g.unknown and decide(g, household) is None


def test_an_item_said_after_a_task_named_in_full_is_its_edit_not_another_task():
    """ "<task>, sparkling water instead of still": the water is the named task's, though another task brings
    water of a kind; said alone, it asks for that task."""
    hotel = load_domain("hotel")
    g = ground("Top up the minibar please, sparkling water instead of still.", hotel)
    assert [m.task for m in g.tasks] == ["restock_the_minibar"]
    assert decide(g, hotel).edit.swap == (("still_water", "sparkling_water"),)
    assert [m.task for m in ground("Some sparkling water, please.", hotel).tasks] == ["order_bottled_water"]
