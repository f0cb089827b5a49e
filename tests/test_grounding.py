"""Catalogue grounding: deterministic parsing of requests against a domain, and its two nodes."""

import re
from pathlib import Path

import pytest

from engine.domain import load_domain
from engine.grounding import decide, ground, similarity, sound, stem, tokenize

KITCHEN = load_domain("kitchen")
BAE, AVO, PBJ = "bacon_and_egg_sandwich", "avocado_toast_with_sausage_on_the_side", "peanut_butter_and_jelly_sandwich"
STIR, PAN, FEB = "vegetable_stir_fry_with_rice", "pancakes_with_maple_syrup_and_berries", "full_english_breakfast"
HUE, QUE = "tortilla_with_tomatoes_beans_and_egg_huevos_rancheros", "bean_and_cheese_quesadilla"
BRU, CLEAN = "grilled_tomato_and_mushroom_bruschetta", "clean_living_room_floor"

# Each case: (message, expected). Expected is ("clear", task), ("modification", task, edit dict),
# ("infeasible", words of the reason), ("ambiguous", [candidates]) or None (grounding must abstain).
TITLES = [(t.title, ("clear", t.id)) for t in KITCHEN.tasks.values()]
ALIASES = [(a, ("clear", t.id)) for t in KITCHEN.tasks.values() for a in t.aliases]
PARAPHRASES = [
    ("could you make me a bacon-and-egg sandwich please", ("clear", BAE)),
    ("sandwich with bacon and egg please", ("clear", BAE)),
    ("two slices... no wait, just a bacon and egg sandwich", None),
    ("I'd like the avocado toast with sausage on the side", ("clear", AVO)),
    ("can I get a PB&J?", ("clear", PBJ)),
    ("peanut butter and jelly sandwiches please", ("clear", PBJ)),
    ("veggie stir fry please", ("clear", STIR)),
    ("I'll have the pancakes with syrup", ("clear", PAN)),
    ("just the pancakes", ("clear", PAN)),
    ("I just want the pancakes", ("clear", PAN)),
    ("one full English, please", ("clear", FEB)),
    ("hey Gregory, a full breakfast would be great", ("clear", FEB)),
    ("I'm in the mood for huevos rancheros", ("clear", HUE)),
    ("a cheese quesadilla would be lovely thanks", ("clear", QUE)),
    ("could I have the bruschetta?", ("clear", BRU)),
    ("please clean the floor", ("clear", CLEAN)),
    ("can you vacuum and mop the floor", ("clear", CLEAN)),
]
TYPOS = [
    ("bacon and eg sandwhich", ("clear", BAE)),
    ("avocado tost with sausage", ("clear", AVO)),
    ("peanut buter and jely sandwich", ("clear", PBJ)),
    ("vegtable stir fry with rice", ("clear", STIR)),
    ("pancakes with mapel syrup and berries", ("clear", PAN)),
    ("full englsh breakfast", ("clear", FEB)),
    ("huevos rancheroes", ("clear", HUE)),
    ("bean and cheese quesadila", ("clear", QUE)),
    ("a kesadilla please", ("clear", QUE)),
    ("grilled tomato and mushroom bruschete", ("clear", BRU)),
    ("clean the livng room flor", ("clear", CLEAN)),
]
SPEECH = [
    ("bacon and accent sandwich", ("clear", BAE)),
    # one word of the name's three heard and the rest guessed from a sound: the robot asks (cases.yaml
    # repair-stt-bacon-and-accent), so grounding abstains
    ("bacon and accent", None),
    ("pan cakes with maple syrup and berries", ("clear", PAN)),
    ("a full english brake fast", ("clear", FEB)),
    ("bruce getta please", ("clear", BRU)),
    ("peanut butter and jelly sand witch", ("clear", PBJ)),
    ("vegetable steer fry", ("clear", STIR)),
    ("bacon and pizza sandwich", None),  # not a slip of the tongue: pizza does not sound like egg
]
MODIFICATIONS = [
    ("bacon and egg sandwich without bacon", ("modification", BAE, {"remove": ["bacon"]})),
    ("full English, hold the beans", ("modification", FEB, {"remove": ["beans"]})),
    ("pancakes but no berries please", ("modification", PAN, {"remove": ["berries"]})),
    ("bruschetta minus the mushrooms", ("modification", BRU, {"remove": ["mushrooms"]})),
    ("full english breakfast but not the mushrooms", ("modification", FEB, {"remove": ["mushrooms"]})),
    ("can I get the quesadilla without beans?", ("modification", QUE, {"remove": ["beans"]})),
    ("huevos rancheros with extra cheese", ("modification", HUE, {"add": ["cheese"]})),
    ("the quesadilla with mushrooms added", ("modification", QUE, {"add": ["mushrooms"]})),
    ("add cheese to the bacon and egg sandwich", ("modification", BAE, {"add": ["cheese"]})),
    ("pancakes plus bacon", ("modification", PAN, {"add": ["bacon"]})),
    # both tasks, one after the other (the calibration data's convention: a combination is a modification)
    ("pancakes and a full english", ("modification", PAN, {"then": [FEB]})),
    ("the bruschetta and then pancakes", ("modification", BRU, {"then": [PAN]})),
    ("bacon and egg sandwich with tomatoes on top", ("modification", BAE, {"add": ["tomatoes"]})),
    ("bacon egg and cheese sandwich", ("modification", BAE, {"add": ["cheese"]})),
    ("swap the bacon for sausage in the bacon and egg sandwich",
     ("modification", BAE, {"swap": [{"old": "bacon", "new": "sausages"}]})),
    ("avocado toast, but swap the sausage for bacon",
     ("modification", AVO, {"swap": [{"old": "sausages", "new": "bacon"}]})),
    ("pancakes with bacon instead of berries",
     ("modification", PAN, {"swap": [{"old": "berries", "new": "bacon"}]})),
    ("pancakes, but replace the berries with jam",
     ("modification", PAN, {"swap": [{"old": "berries", "new": "jelly"}]})),
    ("avocado toast with bacon rather than sausage",
     ("modification", AVO, {"swap": [{"old": "sausages", "new": "bacon"}]})),
    ("bacon and egg sandwich with double bacon", ("modification", BAE, {"scale": {"bacon": 2.0}})),
    ("bacon and egg sandwich with twice the bacon", ("modification", BAE, {"scale": {"bacon": 2.0}})),
    ("pancakes with extra syrup", ("modification", PAN, {"scale": {"maple_syrup": 2.0}})),
    ("peanut butter and jelly sandwich with double peanut butter",
     ("modification", PBJ, {"scale": {"peanut_butter": 2.0}})),
    ("stir fry with half the rice", ("modification", STIR, {"scale": {"rice": 0.5}})),
    ("a double portion of pancakes", ("modification", PAN, {"scale": {"*": 2.0}})),
    ("two bacon and egg sandwiches", ("modification", BAE, {"scale": {"*": 2.0}})),
    ("pancakes for two", ("modification", PAN, {"scale": {"*": 2.0}})),
    ("full english with 3 eggs", ("modification", FEB, {"set": {"egg": 3}})),
    ("full english breakfast with two extra sausages", ("modification", FEB, {"set": {"sausages": 4}})),
    # beyond one step's bound (fry_eggs takes at most 6) but within the plan's: the planner splits the step
    ("a full english with 8 eggs", ("modification", FEB, {"set": {"egg": 8}})),
    ("Bacon and egg sandwich, but with five times the amount of bacon.",
     ("modification", BAE, {"scale": {"bacon": 5.0}})),
    ("pancakes with three times the syrup", ("modification", PAN, {"scale": {"maple_syrup": 3.0}})),
    ("bacon and egg sandwich with no bacon and extra cheese",
     ("modification", BAE, {"remove": ["bacon"], "add": ["cheese"]})),
    # measure words count the item in its own units; an item named twice ("rashers of bacon") is one item
    ("the pancakes with 2 slices of bacon", ("modification", PAN, {"add": ["bacon"], "set": {"bacon": 2}})),
    ("bacon and egg sandwich with three more rashers of bacon", ("modification", BAE, {"set": {"bacon": 5}})),
    ("huevos rancheros but leave off the cheese", None),  # the dish has no cheese: nothing to leave off
    ("the full english, leave off the beans", ("modification", FEB, {"remove": ["beans"]})),
]
INFEASIBLE = [
    ("Do the ironing, would you?", ("infeasible", "ironing")),  # "do the ...": an imperative, not a question
    ("pancakes with goat cheese", ("infeasible", "I don't have goat cheese")),
    ("bacon and egg sandwich with vegan cheese please", ("infeasible", "I don't have vegan cheese")),
    ("pancakes with chocolate chips, please", ("infeasible", "I don't have chocolate chips")),
    ("can I get the quesadilla with chicken in it?", ("infeasible", "I don't have chicken")),
    ("a pizza", ("infeasible", "I don't know how to make a pizza")),
    ("can you make me a pizza?", ("infeasible", "I don't know how to make a pizza")),
    ("I want a chicken curry", ("infeasible", "chicken curry")),
    ("could you make some sushi", ("infeasible", "sushi")),
    ("bake me a chocolate cake", ("infeasible", "I don't know how to bake a chocolate cake")),
    ("can you clean the bathroom?", ("infeasible", "I don't know how to clean the bathroom")),
    ("mow the lawn", ("infeasible", "I don't know how to mow the lawn")),
    # a number beyond a limit: the reason names what was asked, in the user's words
    ("500 eggs", ("infeasible", "500 eggs is more than the 10 I can make at once")),
    ("I'd like 500 eggs please", ("infeasible", "500 eggs is more than the 10")),
    ("I want a bacon and egg sandwich plus 500 eggs.", ("infeasible", "500 eggs is more than the 10")),
    ("Make me fifty pancakes.", ("infeasible", "50 pancakes is more than the 10 I can make at once")),
    ("twenty sandwiches", ("infeasible", "20 sandwiches is more than the 10 I can make at once")),
    ("twenty bacon and egg sandwiches", ("infeasible", "20 bacon and egg sandwiches is more than the 10")),
    ("eleven pancakes", ("infeasible", "11 pancakes is more than the 10")),
    ("a dozen quesadillas", ("infeasible", "12 quesadillas is more than the 10")),
    ("avocado toast with 4 avocados", ("infeasible", "4 avocados is more than the 3 I have")),  # stock, never made
    ("full english with 9 extra sausages", ("infeasible", "9 sausages is more than the 8 I have")),
    ("pancakes with ten times the syrup", ("infeasible", "10 syrup is more than the 6 I have")),
    ("Can you make me spaghetti carbonara?", ("infeasible", "I don't know how to make spaghetti carbonara")),
]
AMBIGUOUS = [
    ("pancakes or a full english", ("ambiguous", [PAN, FEB])),
    ("either the quesadilla or the bruschetta", ("ambiguous", [QUE, BRU])),
    ("a sandwich", ("ambiguous", [BAE, PBJ])),
    ("make me a sandwich", ("ambiguous", [BAE, PBJ])),
    ("I'd like a sandwich please", ("ambiguous", [BAE, PBJ])),
    ("cook me breakfast", ("ambiguous", [PAN, FEB])),
    ("breakfast please", ("ambiguous", [PAN, FEB])),
    # "something sweet": which tasks are sweet is in no name; a guessed candidate set would be worse than
    # letting the LLM's follow-up question ask, so grounding abstains.
    ("something sweet", None),
]
ABSTAIN = [
    ("hello", None), ("how are you?", None), ("thanks!", None), ("good morning", None),
    ("tell me a joke", None), ("what's the weather like?", None),
    ("what can you make?", None), ("do you have cheese?", None), ("what is in the full english breakfast?", None),
    ("is the bruschetta vegetarian?", None), ("how long do pancakes take?", None),
    ("I'm hungry", None), ("surprise me", None), ("something nice", None),
    ("whatever you think is best", None), ("I'd like something", None), ("anything with eggs", None),
    ("asdf qwer", None), ("uh the um", None), ("blorp zing", None), ("the the the", None),
    ("I don't want the pancakes", None), ("no pancakes", None), ("not the bruschetta", None),
    ("a vegan bacon and egg sandwich", None),
    ("plain pancakes", None), ("pancakes, just syrup", None), ("the full english but only the eggs", None), ("make me toast", None), ("some bacon", None),
    ("vegetable stir fry with rice, no mushrooms", None),  # nothing to leave out: the LLM judges it
    ("the second one", None),  # nothing was offered
    ("the pancakes were great yesterday", None),
    ("bacon and cheese sandwich", None),
    # chit-chat and questions, even about things the domain lacks (cases ref-basketball-then-pancakes,
    # fallback-then-clear): the fallback answers them, never a decline
    ("Do you like basketball?", None), ("Is it going to rain this afternoon?", None),
    ("do you have any goat cheese?", None),
    # a lone word the catalogue does not name, with no article: an unfamiliar name that may be near a known
    # task (case ref-hachapuri: the robot suggests some), not surely something the domain lacks
    ("Can you make hachapuri?", None), ("sushi please", None), ("make me italian", None),
    # words about the conversation, not things asked for (case ref-option-a)
    ("What are my options?", None), ("I want option A.", None),  # nothing was offered
    # a description of a known item (case ref-bruschetta-green-tomatoes): the tomatoes there are, or a kind
    # the kitchen lacks; an edit over known items stays the LLM's
    ("Bruschetta with green tomatoes and no mushrooms.", None), ("pancakes with purple berries", None),
    # "with" an item of the kind the task already uses in a one-kind slot: instead, or as well?
    ("avocado toast with peanut butter", None),
    # a verb after an article is a noun: "this place" is no request to place something
    ("This place is a real mess.", None),
    # a number of an unknown measure of an item
    ("pancakes with two drizzles of syrup", None),
]
# A measure of an item names the item ("a drop of", "a drizzle of"): here one the task already has.
MEASURES = [("pancakes with a drizzle of syrup", ("clear", PAN)),
            ("bacon and egg sandwich with a sprinkle of cheese", ("modification", BAE, {"add": ["cheese"]}))]
ABSTAIN += MEASURES
CASES = TITLES + ALIASES + PARAPHRASES + TYPOS + SPEECH + MODIFICATIONS + INFEASIBLE + AMBIGUOUS + ABSTAIN


def check(decision, expected) -> bool:
    """Whether a decision is the expected one (category and what goes with it)."""
    if expected is None or decision is None:
        return decision is None and expected is None
    if decision.category != expected[0]:
        return False
    if expected[0] == "clear":
        return decision.task == expected[1]
    if expected[0] == "modification":
        return decision.task == expected[1] and decision.edit.as_dict() == {"base_task": expected[1], **expected[2]}
    if expected[0] == "infeasible":
        return expected[1] in decision.reason
    return list(decision.candidates) == expected[1]


@pytest.mark.parametrize("text, expected", CASES, ids=[c[0] for c in CASES])
def test_kitchen(text, expected):
    grounding = ground(text, KITCHEN)
    decision = decide(grounding, KITCHEN)
    assert check(decision, expected), f"{decision}\n{grounding}"


OFFERED = [BAE, PAN]
OPTIONS = [
    ("option 2", ("clear", PAN)), ("the first one", ("clear", BAE)), ("the last one please", ("clear", PAN)),
    ("2", ("clear", PAN)), ("the second", ("clear", PAN)), ("the sandwich", ("clear", BAE)),
    ("number one", ("clear", BAE)), ("the second one without berries", ("modification", PAN, {"remove": ["berries"]})),
    ("option 3", None), ("the first one, the pancakes", None),
    # lettered options (the oracle and some follow-up questions letter them), "the first 1" (case ref-hachapuri)
    ("I want option A.", ("clear", BAE)), ("option b please", ("clear", PAN)), ("Option B.", ("clear", PAN)),
    ("option c", None), ("option a sandwich", None), ("the first 1", ("clear", BAE)),
]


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
    assert value["unknown"] == [{"text": "goat butter", "slot": "edit", "verb": None}]
    assert decide(grounding, KITCHEN).reason == "I don't have goat butter"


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
    # the latte's one milk: oat milk instead of it, or as well? (case modification-oat-latte-accepted)
    ("barista", "A latte with oat milk, please.", None),
    ("barista", "A cappuccino with goat's milk, please.", ("infeasible", "I don't have goat milk")),
    # "a mess" (household vague_words) and "this place" (no request to place anything)
    ("household", "This place is a real mess.", None),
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

JUICE = """\
domain: juice
title: Juice bar
persona: {name: Jo, role: a robot that presses juice, greeting: "Hi, I am Jo."}
limits: {max_quantity: 4, max_steps: 10}
plans: {end_with: [serve]}
item_kinds: {fruit: fresh fruit and roots, extra: something added to a glass, drink: made by an action}
items:
  orange: {kind: fruit, description: An orange., synonyms: [oranges], stock: 8}
  apple: {kind: fruit, description: An apple., synonyms: [apples], stock: 8}
  carrot: {kind: fruit, description: A carrot., synonyms: [carrots], stock: 8}
  ginger: {kind: extra, description: A slice of root., stock: 4}
  ice: {kind: extra, description: Frozen water., synonyms: [ice cubes], stock: 10}
  juice: {kind: drink, description: A glass of pressed juice.}
actions:
  press:
    description: Press fruit into a glass.
    params: [{name: fruit, type: item, kinds: [fruit]}, {name: count, type: number, min: 1, max: 3}]
    consumes: {$fruit: $count}
    produces: {juice: 1}
  add_to_glass:
    description: Add an extra to the glass.
    params: [{name: extra, type: item, kinds: [extra]}, {name: count, type: number, min: 1, max: 2}]
    consumes: {$extra: $count, juice: 1}
    produces: {juice: 1}
  serve:
    description: Hand the glass over.
tasks:
  orange_juice:
    title: orange juice
    aliases: [oj, fresh orange juice]
    description: Press three oranges and serve.
    steps: ["press(orange, 3)", "serve()"]
  apple_juice:
    title: apple juice
    description: Press three apples and serve.
    steps: ["press(apple, 3)", "serve()"]
  carrot_and_ginger_juice:
    title: carrot and ginger juice
    description: Press carrots, add ginger and serve.
    steps: ["press(carrot, 3)", "add_to_glass(ginger, 1)", "serve()"]
"""
JUICE_CASES = [
    ("an orange juice please", ("clear", "orange_juice")),
    ("oj", ("clear", "orange_juice")),
    ("aple juice", ("clear", "apple_juice")),
    ("juice with carrot and ginger", ("clear", "carrot_and_ginger_juice")),
    ("carrot and ginger juice without ginger", ("modification", "carrot_and_ginger_juice", {"remove": ["ginger"]})),
    ("orange juice with ice", ("modification", "orange_juice", {"add": ["ice"]})),
    ("apple juice but swap the apples for carrots",
     ("modification", "apple_juice", {"swap": [{"old": "apple", "new": "carrot"}]})),
    ("orange juice with mango", ("infeasible", "I don't have mango")),
    ("5 orange juices", ("infeasible", "5 orange juices is more than the 4 I can make at once")),
    # one step adds at most 2 ice, but the planner splits a step: the plan's limit (4) is what counts
    ("orange juice with 3 ice cubes", ("modification", "orange_juice", {"add": ["ice"], "set": {"ice": 3}})),
    ("orange juice with 5 ice cubes", ("infeasible", "5 ice cubes is more than the 4 I can make at once")),
    ("carrot and ginger juice with three times the ginger",
     ("modification", "carrot_and_ginger_juice", {"scale": {"ginger": 3.0}})),
    ("orange juice, five times the oranges", ("infeasible", "15 oranges is more than the 4 I can make at once")),
    ("carrot and danger juice", ("clear", "carrot_and_ginger_juice")),  # two of three words heard
    ("can you press kumquat?", None),
    ("can you press a kumquat?", ("infeasible", "I don't know how to press a kumquat")),
    ("do you like football?", None), ("is it going to be sunny?", None),
    ("orange juice with green apples", None), ("an orange juice to take away", None),
    ("orange juice with a handful of ice", ("modification", "orange_juice", {"add": ["ice"]})),
    ("orange juice with two handfuls of ice", None),
    ("carrot and ginger juice with ice", None),  # ice instead of the ginger (one extra slot), or as well?
    ("carrot and ginger juice plus ice", ("modification", "carrot_and_ginger_juice", {"add": ["ice"]})),
    ("the press is a real mess", None),
    ("a sandwich", ("infeasible", "I don't know how to make a sandwich")),
    ("bacon and accent", None),
    ("a juice", ("ambiguous", ["orange_juice", "apple_juice", "carrot_and_ginger_juice"])),
    ("orange juice or apple juice", ("ambiguous", ["orange_juice", "apple_juice"])),
    ("hello Jo", None), ("what do you have?", None),
]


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
    reply = s.send("hello, how are you?")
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
