"""The grounding phrases: requests with the decision catalogue grounding must reach, for the kitchen and a
juice bar (``JUICE``), and ``check`` to compare. Shared by tests/test_grounding.py (each phrase a test) and
benchmarks/bench_grounding.py (accuracy and speed over the sets)."""

from engine.domain import load_domain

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
    # counts: "a couple of", "a pair of", "a dozen" are numbers; a count before a unit ("slices", "cups",
    # "rounds"...) and "of" counts the item after "of"
    ("pancakes with a couple of eggs", ("modification", PAN, {"add": ["egg"], "set": {"egg": 2}})),
    ("pancakes with a pair of eggs", ("modification", PAN, {"add": ["egg"], "set": {"egg": 2}})),
    ("a full english with two slices of bacon", ("modification", FEB, {"set": {"bacon": 2}})),
    ("a full english with a couple of rashers of bacon", ("modification", FEB, {"set": {"bacon": 2}})),
    ("huevos rancheros but leave off the cheese", None),  # the dish has no cheese: nothing to leave off
    ("the full english, leave off the beans", ("modification", FEB, {"remove": ["beans"]})),
]
INFEASIBLE = [
    ("Do the ironing, would you?", ("infeasible", "ironing")),  # "do the ...": an imperative, not a question
    ("pancakes with goat cheese", ("infeasible", "I don't have goat cheese")),
    ("bacon and egg sandwich with vegan cheese please", ("infeasible", "I don't have vegan cheese")),
    ("pancakes with chocolate chips, please", ("infeasible", "I don't have chocolate chips")),
    ("can I get the quesadilla with chicken in it?", ("infeasible", "I don't have chicken")),
    ("a pizza", ("infeasible", "I don't have a pizza")),  # no verb said: "I don't have", never "how to a pizza"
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
    ("whatever you think is best", None), ("I'd like something", None),
    ("anything with eggs", ("ambiguous", [BAE, FEB, HUE])),  # the tasks that use eggs
    ("asdf qwer", None), ("uh the um", None), ("blorp zing", None), ("the the the", None),
    ("I don't want the pancakes", None), ("no pancakes", None), ("not the bruschetta", None),
    ("a vegan bacon and egg sandwich", None),
    ("plain pancakes", None), ("pancakes, just syrup", None), ("the full english but only the eggs", None), ("make me toast", None),
    ("some bacon", None), ("bacon", ("ambiguous", [BAE, FEB])),  # the thing itself; what has it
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
    # "with" an item of the kind the task already uses in a one-kind slot, where the title names the task's own:
    # instead, or as well? (where the title does not, "a latte with oat milk", it is instead)
    ("avocado toast with peanut butter", None),
    # a verb after an article is a noun: "this place" is no request to place something
    ("This place is a real mess.", None),
    # a number of an unknown measure of an item
    ("pancakes with two drizzles of syrup", None),
    # "a few", "several": no number said, so how many is the follow-up's (never a guess, never a thing lacking)
    ("a few slices of bacon", None), ("pancakes with a few berries", None), ("several pancakes", None),
    # a fraction of a count: the item is named, how much is no count the catalogue says (never half the task)
    ("half a cup of rice", None), ("stir fry with half a cup of rice", None), ("one and a half pancakes", None),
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
    ("orange juice with two handfuls of ice", ("modification", "orange_juice", {"add": ["ice"], "set": {"ice": 2}})),
    ("carrot and ginger juice with ice", None),  # ice instead of the ginger (one extra slot), or as well?
    ("carrot and ginger juice plus ice", ("modification", "carrot_and_ginger_juice", {"add": ["ice"]})),
    ("the press is a real mess", None),
    ("a sandwich", ("infeasible", "I don't have a sandwich")),
    ("make me a sandwich", ("infeasible", "I don't know how to make a sandwich")),
    ("bacon and accent", None),
    ("a juice", ("ambiguous", ["orange_juice", "apple_juice", "carrot_and_ginger_juice"])),
    ("orange juice or apple juice", ("ambiguous", ["orange_juice", "apple_juice"])),
    ("hello Jo", None), ("what do you have?", None),
]
