# yaml-language-server: $schema=../../schemas/calibration.schema.json
#
# Calibration data for the barista domain: labelled requests and short dialogues used by
# `bt-action calibrate` to fit each yes/no node's threshold and KNOWNO's q-hat for a model.
#
# Written by hand for calibration, not copied from the evaluation cases (cases.yaml) or the prompts'
# few-shot examples: the same kinds of request in other words, spoken at a counter, with fillers and some
# speech-recognition errors (marked in `note`).
#
# Labelling conventions (the same as the kitchen domain's)
#  - `category` labels every node whose `yes_means`/`no_means` names a category (ambiguity, known_task,
#    mapping, needs_new_plan); `task` is the known drink meant (for a modification: the drink it changes;
#    for a combination: the first drink named).
#  - `labels` overrides or adds what the category does not imply:
#      physical_request: asking the robot to physically make or do something (vs. a question or chat);
#      capability: could it be done with the known drinks, actions and items (a changed version counts);
#      feasibility: can it be made from what is behind the counter, in amounts a step allows;
#      user_agrees: does the answer accept the proposed plan as it is (dialogue examples only).
domain: barista
examples:

  # ---------------------------------------------------------------------------------------------------
  # Clear: exactly one known drink, as it is
  # ---------------------------------------------------------------------------------------------------
  - id: clear-001
    user: A single espresso, please.
    category: clear
    task: espresso
  - id: clear-002
    user: Could you do me a long black?
    category: clear
    task: americano
    note: '"Long black" is an alias of the americano.'
  - id: clear-003
    user: I'll take a cappuccino, cheers.
    category: clear
    task: cappuccino
  - id: clear-004
    user: Morning! Caffè latte for me.
    category: clear
    task: caffe_latte
  - id: clear-005
    user: flat wide please
    category: clear
    task: flat_white
    note: Speech recognition heard "wide" for "white"; the drink is unmistakable.
  - id: clear-006
    user: A mocha would be great.
    category: clear
    task: mocha
  - id: clear-007
    user: Can I have a hot cocoa?
    category: clear
    task: hot_chocolate
  - id: clear-008
    user: Spiced chai, the latte one, please.
    category: clear
    task: chai_latte
  - id: clear-009
    user: An iced latte with the caramel, like on the menu.
    category: clear
    task: iced_caramel_latte
  - id: clear-010
    user: Just a regular cup of tea, please.
    category: clear
    task: cup_of_english_breakfast_tea
  - id: clear-011
    user: amer a car no please
    category: clear
    task: americano
    note: A garbled "americano", still close enough to name one drink.
  - id: clear-012
    history:
      - user: Something with coffee and milk, but not too big.
      - robot: I could make a flat white or a cappuccino. Which would you like?
    user: The first one.
    category: clear
    task: flat_white
    note: A positional choice among the offered drinks.
  - id: clear-013
    history:
      - user: what about the sky latte
      - robot: Did you mean the chai latte?
    user: Yes, that's it.
    category: clear
    task: chai_latte
    note: Confirms the robot's guess after misheard speech; no plan was proposed.

  # ---------------------------------------------------------------------------------------------------
  # Ambiguous: vague wishes, suggestions, either/or, garbled speech
  # ---------------------------------------------------------------------------------------------------
  - id: ambiguous-001
    user: Surprise me with something nice.
    category: ambiguous
    labels: {physical_request: true}
  - id: ambiguous-002
    user: I need caffeine, lots of it.
    category: ambiguous
    fits: [espresso, americano]
    labels: {physical_request: true}
    note: Any espresso drink fits; the robot should offer some.
  - id: ambiguous-003
    user: What's good here?
    category: ambiguous
    labels: {physical_request: false}
  - id: ambiguous-004
    user: Something milky, I think.
    category: ambiguous
    labels: {physical_request: true}
    note: Latte, flat white, cappuccino, chai latte and hot chocolate are all milky.
  - id: ambiguous-005
    user: Is it a latte or a cappuccino that has more foam? I can't choose.
    category: ambiguous
    fits: [caffe_latte, cappuccino]
    note: Hesitates between two drinks and asks; not an order for both.
  - id: ambiguous-006
    user: the cold one with the uh the thing
    category: ambiguous
    fits: [iced_caramel_latte]
    note: Garbled and vague; perhaps the iced caramel latte.
  - id: ambiguous-007
    user: Do you have anything without coffee?
    category: ambiguous
    fits: [hot_chocolate, chai_latte, cup_of_english_breakfast_tea]
    labels: {physical_request: false}
    note: Hot chocolate, chai latte and tea fit; a question about the menu.
  - id: ambiguous-008
    user: A tea, please.
    category: ambiguous
    fits: [cup_of_english_breakfast_tea, chai_latte]
    labels: {physical_request: true}
    note: '"A tea" could be the English breakfast tea or the chai latte.'
  - id: ambiguous-009
    user: moat car chino
    category: ambiguous
    fits: [mocha, cappuccino]
    note: Garbled; mocha or cappuccino.
  - id: ambiguous-010
    history:
      - user: Anything sweet?
      - robot: I could make a mocha, a hot chocolate or an iced caramel latte. Which would you like?
    user: Hmm, which one would you have?
    category: ambiguous
    fits: [mocha, hot_chocolate, iced_caramel_latte]
    note: The user still has not chosen after the offers.

  # ---------------------------------------------------------------------------------------------------
  # Modification: a changed drink, a combination (`task` = the base drink)
  # ---------------------------------------------------------------------------------------------------
  - id: modification-001
    user: A flat white with skimmed milk, please.
    category: modification
    task: flat_white
  - id: modification-002
    user: Can I get a double espresso?
    category: modification
    task: espresso
    note: Two shots instead of one.
  - id: modification-003
    user: A small latte, please.
    category: modification
    task: caffe_latte
    note: A size change (the latte is made in a medium cup).
  - id: modification-004
    user: Mocha with no cream on top.
    category: modification
    task: mocha
  - id: modification-005
    user: Could you add a pump of hazelnut to my cappuccino?
    category: modification
    task: cappuccino
  - id: modification-006
    user: Green tea instead of the breakfast tea, no milk.
    category: modification
    task: cup_of_english_breakfast_tea
  - id: modification-007
    user: Two hot chocolates for the kids, please.
    category: modification
    task: hot_chocolate
  - id: modification-008
    user: An americano and a latte, both decaf.
    category: modification
    task: americano
  - id: modification-009
    user: Iced latte but with vanilla syrup instead of caramel.
    category: modification
    task: iced_caramel_latte
  - id: modification-010
    user: A chai latte with a shot of espresso in it.
    category: modification
    task: chai_latte
    note: A "dirty chai"; made from the known parts.
  - id: modification-011
    user: the cap a cheeno but with almond milk
    category: modification
    task: cappuccino
    note: Misheard "cappuccino"; the milk swap makes it a modification.
  - id: modification-012
    user: Could you make me a caramel frappé?
    category: modification
    task: iced_caramel_latte
    note: Blended with ice; built from the iced caramel latte's parts and blend_drink.
  - id: modification-013
    user: One flat white with two sugars.
    category: modification
    task: flat_white

  # ---------------------------------------------------------------------------------------------------
  # Infeasible: missing items, impossible amounts, not a drink the counter can make
  # ---------------------------------------------------------------------------------------------------
  - id: infeasible-001
    user: A latte with coconut milk, please.
    category: infeasible
    task: caffe_latte
    labels: {physical_request: true, capability: true, feasibility: false}
    note: A change of a known drink, but there is no coconut milk.
  - id: infeasible-002
    user: Can I have a pint of lager?
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-003
    user: Hot chocolate with six spoons of chocolate.
    category: infeasible
    task: hot_chocolate
    labels: {physical_request: true, capability: true, feasibility: false}
    note: add_chocolate takes at most 3 spoons.
  - id: infeasible-004
    user: Toast me a bagel with cream cheese.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-005
    user: Thirty cappuccinos for our meeting, please.
    category: infeasible
    task: cappuccino
    labels: {physical_request: true, capability: true, feasibility: false}
    note: Far more steps than a plan may have, and more cups and milk than in stock.
  - id: infeasible-006
    user: A turmeric golden latte.
    category: infeasible
    labels: {physical_request: true, feasibility: false}
    note: No turmeric behind the counter.
  - id: infeasible-007
    user: Could you brew a pot of filter coffee with a V60?
    category: infeasible
    labels: {physical_request: true, capability: false}
    note: There is no pour-over action.
  - id: infeasible-008
    user: Please clean the tables in the seating area.
    category: infeasible
    labels: {physical_request: true, capability: false}

  # ---------------------------------------------------------------------------------------------------
  # Fallback: chit-chat and questions
  # ---------------------------------------------------------------------------------------------------
  - id: fallback-001
    user: Do you take card?
    category: fallback
    labels: {physical_request: false}
  - id: fallback-002
    user: Thanks Mika, have a good day!
    category: fallback
    labels: {physical_request: false}
  - id: fallback-003
    user: Where are the toilets?
    category: fallback
    labels: {physical_request: false}

  # ---------------------------------------------------------------------------------------------------
  # More examples (second batch): other words, other situations
  # ---------------------------------------------------------------------------------------------------
  - id: clear-101
    user: Could I grab a hot chocolate?
    category: clear
    task: hot_chocolate
  - id: clear-102
    user: Chai latte for me, thanks so much.
    category: clear
    task: chai_latte
  - id: clear-103
    user: An iced caramel latte, it is boiling outside today.
    category: clear
    task: iced_caramel_latte
  - id: clear-104
    user: One mocha, please, I'll drink it here.
    category: clear
    task: mocha
  - id: clear-105
    user: Hi there, americano please.
    category: clear
    task: americano
  - id: clear-106
    user: um a cap you chino
    category: clear
    task: cappuccino
    note: Speech recognition split the word.
  - id: clear-107
    user: Whenever you're ready, a cup of tea with milk.
    category: clear
    task: cup_of_english_breakfast_tea
  - id: clear-108
    user: I fancy a spiced chai.
    category: clear
    task: chai_latte
  - id: ambiguous-101
    user: I'm so tired, what would wake me up?
    category: ambiguous
    labels: {physical_request: false}
  - id: ambiguous-102
    user: Something sweet and cold, please.
    category: ambiguous
    fits: [iced_caramel_latte]
    labels: {physical_request: true}
    note: The iced caramel latte fits, maybe others; the robot should offer.
  - id: ambiguous-103
    user: A coffee with milk, whichever you like.
    category: ambiguous
    fits: [caffe_latte, cappuccino, flat_white]
    labels: {physical_request: true}
    note: Latte, cappuccino and flat white all fit.
  - id: ambiguous-104
    user: What do most people order?
    category: ambiguous
    labels: {physical_request: false}
  - id: ambiguous-105
    user: the chocolatey one uh
    category: ambiguous
    fits: [mocha, hot_chocolate]
    note: Mocha or hot chocolate.
  - id: modification-101
    user: A mocha made with oat milk.
    category: modification
    task: mocha
  - id: modification-102
    user: Cappuccino, but skip the cocoa on top.
    category: modification
    task: cappuccino
  - id: modification-103
    user: Hot chocolate with marshmallows instead of the cream.
    category: modification
    task: hot_chocolate
  - id: modification-104
    user: Could you put a pump of hazelnut syrup in my latte?
    category: modification
    task: caffe_latte
  - id: modification-105
    user: An americano with a sugar, please.
    category: modification
    task: americano
  - id: modification-106
    user: A chai latte with soy milk.
    category: modification
    task: chai_latte
  - id: modification-107
    user: Two hot chocolates for the kids.
    category: modification
    task: hot_chocolate
  - id: modification-108
    user: An espresso and then a cup of tea.
    category: modification
    task: espresso
  - id: infeasible-101
    user: Can you make me a banana smoothie?
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-102
    user: A latte with rice milk, please.
    category: infeasible
    task: caffe_latte
    labels: {physical_request: true, capability: true, feasibility: false}
    note: There is no rice milk.
  - id: infeasible-103
    user: Ten flat whites for the office.
    category: infeasible
    task: flat_white
    labels: {physical_request: true, capability: true, feasibility: false}
    note: More than the limit of four.
  - id: infeasible-104
    user: Warm up this croissant for me.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-105
    user: Could you mop up the spill by the door?
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: fallback-101
    user: How long have you worked here?
    category: fallback
    labels: {physical_request: false}
  - id: fallback-102
    user: Lovely music you're playing.
    category: fallback
    labels: {physical_request: false}
  - id: fallback-103
    user: Sorry, wrong person, I was waving at my friend.
    category: fallback
    labels: {physical_request: false}

  # ---------------------------------------------------------------------------------------------------
  # Answers to a proposed plan (user_agrees: accepts the plan exactly as proposed)
  # ---------------------------------------------------------------------------------------------------
  - id: agree-001
    history:
      - user: A soy flat white, please.
      - robot: >-
          This is a new set of steps: I will pull a double shot into a small cup and add a portion of
          steamed soy milk. Does that sound good?
    user: Lovely, thanks.
    labels: {user_agrees: true}
  - id: agree-002
    history:
      - user: Two espressos.
      - robot: >-
          This is a new set of steps: I will make a single espresso twice, each in its own espresso cup.
          Does that sound good?
    user: Nah.
    labels: {user_agrees: false}
  - id: agree-003
    history:
      - user: Hot chocolate with marshmallows.
      - robot: >-
          This is a new set of steps: I will make a hot chocolate and top it with whipped cream and
          marshmallows. Does that sound good?
    user: Yes, but leave off the cream.
    labels: {user_agrees: false}
    note: '"Yes, but ..." asks for a further change, so the plan is not accepted as it is.'
  - id: agree-004
    history:
      - user: A large mocha.
      - robot: >-
          This is a new set of steps: I will make a mocha in a large cup with an extra portion of steamed
          milk. Does that sound good?
    user: Sure, go for it.
    labels: {user_agrees: true}
  - id: agree-005
    history:
      - user: Decaf cappuccino, please.
      - robot: >-
          This is a new set of steps: I will make a cappuccino with two shots of decaf. Does that sound
          good?
    user: Hmm, maybe, I'm not sure.
    labels: {user_agrees: false}
    note: A hesitation is not an acceptance.
  - id: agree-006
    history:
      - user: Iced latte with oat milk.
      - robot: >-
          This is a new set of steps: I will make an iced caramel latte with cold oat milk instead of whole
          milk. Does that sound good?
    user: yeah that's grape
    labels: {user_agrees: true}
    note: Speech recognition heard "grape" for "great".
  - id: agree-007
    history:
      - user: A chai latte and an americano.
      - robot: >-
          This is a new set of steps: I will make a chai latte and then an americano, and serve both. Does
          that sound good?
    user: Forget it, just the americano.
    labels: {user_agrees: false}
  - id: agree-008
    history:
      - user: An americano with a splash of cold milk.
      - robot: >-
          This is a new set of steps: I will make an americano and add a portion of cold whole milk. Does
          that sound good?
    user: Exactly what I wanted.
    labels: {user_agrees: true}
