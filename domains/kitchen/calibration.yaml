# yaml-language-server: $schema=../../schemas/calibration.schema.json
#
# Calibration data for the kitchen domain: labelled requests and short dialogues used by
# `bt-action calibrate` to fit each yes/no node's threshold and KNOWNO's q-hat for a model.
#
# Written by hand for calibration. They are deliberately NOT the evaluation cases (cases.yaml), nor the
# prompts' few-shot examples, nor the reference's labelled few-shots: same kinds of request, other words.
# Utterances are written the way people talk to a kitchen robot by voice: fillers, half sentences, and
# some speech-recognition errors (marked in `note`).
#
# Labelling conventions
#  - `category` labels every node whose `yes_means`/`no_means` names it (ambiguity, known_task, capability,
#    physical_request, needs_new_plan, mapping, feasibility in trees/bt_action.yaml); `task` is the known
#    task meant (for a modification: the task it changes; for a combination: the first task named;
#    for an infeasible request: only where an obvious base task exists).
#  - `labels` gives the answer where the category says nothing or would say the wrong thing:
#      physical_request on ambiguous requests (the category implies nothing there);
#      capability/needs_new_plan/mapping on infeasible changes of a known task ("the full English with
#      black pudding"): the capability question counts a changed known task as yes, so these are capable
#      and need a new plan, and the feasibility check is what declines them;
#      user_agrees on the answers to a proposed plan (accepts it exactly as proposed).
#  - Clear speech-recognition noise on a filler word keeps a request clear; noise that makes the dish
#    itself uncertain makes it ambiguous (the robot should ask "Did you mean ...?").
#  - "Two tasks at once" is ambiguous when the user hesitates between them (either/or), and a
#    modification (combination) when the user wants both.
domain: kitchen
examples:

  # ---------------------------------------------------------------------------------------------------
  # Clear: exactly one known task, as it is (by title, alias, paraphrase, or a choice among offers)
  # ---------------------------------------------------------------------------------------------------
  - id: clear-001
    user: Could you make me a bacon and egg sandwich, please?
    category: clear
    task: bacon_and_egg_sandwich
  - id: clear-002
    user: I really fancy an egg and bacon butty this morning.
    category: clear
    task: bacon_and_egg_sandwich
    note: Two aliases mixed ("egg and bacon", "butty"); still the one known sandwich.
  - id: clear-003
    user: morning gregory um one bacon and egg sand which for me
    category: clear
    task: bacon_and_egg_sandwich
    note: Speech recognition split "sandwich"; the dish is unmistakable.
  - id: clear-004
    user: Avocado toast with a sausage on the side, thanks.
    category: clear
    task: avocado_toast_with_sausage_on_the_side
  - id: clear-005
    user: I'll go for the avocado toast and sausage.
    category: clear
    task: avocado_toast_with_sausage_on_the_side
  - id: clear-006
    user: PB and J, please.
    category: clear
    task: peanut_butter_and_jelly_sandwich
  - id: clear-007
    user: Would you mind making me a peanut butter and jam sandwich?
    category: clear
    task: peanut_butter_and_jelly_sandwich
    note: Jam is the domain's jelly; the alias "peanut butter and jam sandwich" is listed.
  - id: clear-008
    user: Make me the veggie stir fry.
    category: clear
    task: vegetable_stir_fry_with_rice
    note: The known stir fry comes with rice; naming it without the rice is still the task as listed.
  - id: clear-009
    user: For dinner I'd like the rice and vegetables, the stir fry.
    category: clear
    task: vegetable_stir_fry_with_rice
  - id: clear-010
    user: Pancakes with maple syrup and berries, please.
    category: clear
    task: pancakes_with_maple_syrup_and_berries
  - id: clear-011
    user: I'm in the mood for a pancake breakfast today.
    category: clear
    task: pancakes_with_maple_syrup_and_berries
  - id: clear-012
    user: Full English please, I'm absolutely starving.
    category: clear
    task: full_english_breakfast
  - id: clear-013
    user: Can you do me a proper fry-up?
    category: clear
    task: full_english_breakfast
  - id: clear-014
    user: I'd like the huevos rancheros, please.
    category: clear
    task: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros
  - id: clear-015
    user: Could you make the tortilla one with tomatoes, beans and an egg on it?
    category: clear
    task: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros
    note: Paraphrase of the title; the quesadilla also uses a tortilla but has no egg or tomatoes.
  - id: clear-016
    user: One bean and cheese quesadilla, please.
    category: clear
    task: bean_and_cheese_quesadilla
  - id: clear-017
    user: Gregory, make me a cheese quesadilla.
    category: clear
    task: bean_and_cheese_quesadilla
    note: >-
      "cheese quesadilla" is an alias of the bean and cheese quesadilla; it does not ask to drop the
      beans.
  - id: clear-018
    user: Bruschetta, please.
    category: clear
    task: grilled_tomato_and_mushroom_bruschetta
  - id: clear-019
    user: Can I get the grilled tomato and mushroom bruschetta?
    category: clear
    task: grilled_tomato_and_mushroom_bruschetta
  - id: clear-020
    user: Please clean the living room floor.
    category: clear
    task: clean_living_room_floor
  - id: clear-021
    user: The living room floor is filthy, could you vacuum and mop it?
    category: clear
    task: clean_living_room_floor
  - id: clear-022
    user: Gregory, the kids dropped cereal all over the living room, can you clean the floor in there?
    category: clear
    task: clean_living_room_floor
  - id: clear-023
    user: I'd like the full in glitch breakfast please
    category: clear
    task: full_english_breakfast
    note: >-
      Speech recognition turned "full English" into "full in glitch"; with "breakfast" only one task fits.
  - id: clear-024
    user: a pee bee and jay sandwich please
    category: clear
    task: peanut_butter_and_jelly_sandwich
    note: The letters PB&J transcribed as words.
  - id: clear-025
    user: can you make the vegetable steer fry with rice
    category: clear
    task: vegetable_stir_fry_with_rice
    note: '"steer fry" is a mishearing of "stir fry".'
  - id: clear-026
    user: pan cakes with maple syrup and berries
    category: clear
    task: pancakes_with_maple_syrup_and_berries
    note: Split word from speech recognition; otherwise the exact title.
  - id: clear-027
    history:
      - user: I want something savoury.
      - robot: >-
          I could make the full English breakfast, the bean and cheese quesadilla or the vegetable stir
          fry with rice. Which would you like?
    user: The quesadilla one.
    category: clear
    task: bean_and_cheese_quesadilla
    note: The user picks one of the offered tasks by name, so it is no longer ambiguous.
  - id: clear-028
    history:
      - user: What's good for lunch?
      - robot: >-
          For lunch I could make the vegetable stir fry with rice or the grilled tomato and mushroom
          bruschetta. Which one sounds better?
    user: Let's go with the first one.
    category: clear
    task: vegetable_stir_fry_with_rice
    note: A positional choice; the first task the robot named is the stir fry.
  - id: clear-029
    history:
      - user: the avocado toes with sauce itch
      - robot: Did you mean the avocado toast with sausage on the side?
    user: Yes, that one.
    category: clear
    task: avocado_toast_with_sausage_on_the_side
    note: >-
      Confirms the robot's guess after garbled speech; "yes" here picks a known task, no plan was
      proposed.
  - id: clear-030
    history:
      - user: I can't decide, something with eggs maybe.
      - robot: >-
          With eggs I could make the bacon and egg sandwich, the full English breakfast or the huevos
          rancheros. Which would you like?
    user: Mm, the last one.
    category: clear
    task: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros

  # ---------------------------------------------------------------------------------------------------
  # Ambiguous: vague wishes, requests for suggestions, either/or, garbled speech
  # ---------------------------------------------------------------------------------------------------
  - id: ambiguous-001
    user: I'm a bit peckish, what have you got?
    category: ambiguous
  - id: ambiguous-002
    user: I've got a real sweet tooth today.
    category: ambiguous
    fits: [pancakes_with_maple_syrup_and_berries, peanut_butter_and_jelly_sandwich]
    labels: {physical_request: true}
    note: A rough category; the pancakes and the PB&J both fit.
  - id: ambiguous-003
    user: I want something savoury, but not too heavy.
    category: ambiguous
    labels: {physical_request: true}
  - id: ambiguous-004
    user: So what can you actually do?
    category: ambiguous
    labels: {physical_request: false}
    note: A question about the robot's abilities; the robot should list some tasks.
  - id: ambiguous-005
    user: What would you recommend for breakfast?
    category: ambiguous
    labels: {physical_request: false}
  - id: ambiguous-006
    user: Just a sandwich of some kind, please.
    category: ambiguous
    fits: [bacon_and_egg_sandwich, peanut_butter_and_jelly_sandwich]
    labels: {physical_request: true}
    note: Two known sandwiches (bacon and egg, peanut butter and jelly); the robot must ask which.
  - id: ambiguous-007
    user: Can I have the, uh, the thing with the eggs?
    category: ambiguous
    fits: [bacon_and_egg_sandwich, full_english_breakfast, tortilla_with_tomatoes_beans_and_egg_huevos_rancheros]
    labels: {physical_request: true}
    note: Three known tasks contain an egg.
  - id: ambiguous-008
    user: uh the sand wedge with the um bay
    category: ambiguous
    fits: [bacon_and_egg_sandwich]
    note: Garbled speech; perhaps a sandwich with bacon, but too unclear to act on.
  - id: ambiguous-009
    user: Breakfast, please.
    category: ambiguous
    fits: [full_english_breakfast, pancakes_with_maple_syrup_and_berries, tortilla_with_tomatoes_beans_and_egg_huevos_rancheros]
    labels: {physical_request: true}
    note: Several known tasks are breakfasts (full English, pancakes, huevos rancheros...).
  - id: ambiguous-010
    user: Hmm, the quesadilla or the huevos rancheros... I can't decide, which one's better?
    category: ambiguous
    fits: [bean_and_cheese_quesadilla, tortilla_with_tomatoes_beans_and_egg_huevos_rancheros]
    note: Hesitates between two known tasks and asks for advice; not a request for both.
  - id: ambiguous-011
    user: Something with tomatoes in it.
    category: ambiguous
    fits: [grilled_tomato_and_mushroom_bruschetta, tortilla_with_tomatoes_beans_and_egg_huevos_rancheros, full_english_breakfast]
    labels: {physical_request: true}
  - id: ambiguous-012
    user: Dealer's choice, just make whatever you think is best.
    category: ambiguous
    labels: {physical_request: true}
    note: Leaves the choice to the robot; it should recommend and ask, not pick and cook.
  - id: ambiguous-013
    user: could you blue the mushroom no wait the toast thingy
    category: ambiguous
    fits: [grilled_tomato_and_mushroom_bruschetta, avocado_toast_with_sausage_on_the_side]
    note: Garbled and self-corrected; could be the bruschetta or one of the toasts.
  - id: ambiguous-014
    history:
      - user: Something light, please.
      - robot: >-
          Something light could be the grilled tomato and mushroom bruschetta, the avocado toast with
          sausage on the side or the peanut butter and jelly sandwich. Which would you like?
    user: Hmm, I don't know. What would you pick?
    category: ambiguous
    fits: [grilled_tomato_and_mushroom_bruschetta, avocado_toast_with_sausage_on_the_side, peanut_butter_and_jelly_sandwich]
    note: After the offers the user still has not chosen and asks for a recommendation.
  - id: ambiguous-015
    user: Do you do anything vegetarian?
    category: ambiguous
    labels: {physical_request: false}
  - id: ambiguous-016
    user: My stomach's rumbling, feed me.
    category: ambiguous
    labels: {physical_request: true}
  - id: ambiguous-017
    user: The, um... what was it... the one with the tortilla.
    category: ambiguous
    fits: [bean_and_cheese_quesadilla, tortilla_with_tomatoes_beans_and_egg_huevos_rancheros]
    labels: {physical_request: true}
    note: Both the quesadilla and the huevos rancheros use a tortilla.
  - id: ambiguous-018
    user: pan pan cake or the um bean
    category: ambiguous
    fits: [pancakes_with_maple_syrup_and_berries, bean_and_cheese_quesadilla]
    note: Garbled; pancakes or a bean dish, the user has not settled on one.

  # ---------------------------------------------------------------------------------------------------
  # Modification: a changed version, a combination or a part of a known task (`task` = the base task)
  # ---------------------------------------------------------------------------------------------------
  # without X
  - id: modification-001
    user: Can I get the full English but without the beans?
    category: modification
    task: full_english_breakfast
  - id: modification-002
    user: Huevos rancheros, but leave off the egg please.
    category: modification
    task: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros
  - id: modification-003
    user: Just the avocado toast, skip the sausage.
    category: modification
    task: avocado_toast_with_sausage_on_the_side
    note: >-
      "avocado toast" alone is an alias, but "skip the sausage" removes a part, so it changes the task.
  - id: modification-004
    user: Bruschetta with no mushrooms, I can't stand mushrooms.
    category: modification
    task: grilled_tomato_and_mushroom_bruschetta
  - id: modification-005
    user: full English with out the mush rooms
    category: modification
    task: full_english_breakfast
    note: Speech recognition split "without" and "mushrooms".
  # extra X
  - id: modification-006
    user: Bacon and egg sandwich with extra bacon, like four slices.
    category: modification
    task: bacon_and_egg_sandwich
  - id: modification-007
    user: Could you do the stir fry with an extra portion of rice?
    category: modification
    task: vegetable_stir_fry_with_rice
  - id: modification-008
    user: Pancakes, and go heavy on the berries, loads of them.
    category: modification
    task: pancakes_with_maple_syrup_and_berries
  # add X
  - id: modification-009
    user: Can you add some cheese to the huevos rancheros?
    category: modification
    task: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros
  - id: modification-010
    user: I'd like the PB&J, but put some berries in it too.
    category: modification
    task: peanut_butter_and_jelly_sandwich
  - id: modification-011
    user: Stir fry with rice, and throw a fried egg on top.
    category: modification
    task: vegetable_stir_fry_with_rice
  - id: modification-012
    user: Avocado toast with sausage, and could you grill a few mushrooms for the plate as well?
    category: modification
    task: avocado_toast_with_sausage_on_the_side
  # double
  - id: modification-013
    user: Make the full English twice, my husband's eating too.
    category: modification
    task: full_english_breakfast
  - id: modification-014
    user: Two bean and cheese quesadillas, please.
    category: modification
    task: bean_and_cheese_quesadilla
    note: Two portions of a known task need a new sequence (cook_quesadilla makes one at a time).
  - id: modification-015
    user: A double portion of the vegetable stir fry, I'm really hungry.
    category: modification
    task: vegetable_stir_fry_with_rice
  - id: modification-016
    user: Can you do me a tall stack, six pancakes instead of three?
    category: modification
    task: pancakes_with_maple_syrup_and_berries
  # swap X for Y
  - id: modification-017
    user: Bacon and egg sandwich, but swap the bacon for sausage.
    category: modification
    task: bacon_and_egg_sandwich
  - id: modification-018
    user: Could you make the huevos rancheros with mushrooms instead of tomatoes?
    category: modification
    task: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros
  - id: modification-019
    user: Avocado toast, but bacon on the side instead of the sausage.
    category: modification
    task: avocado_toast_with_sausage_on_the_side
  - id: modification-020
    user: Jam toast with a grilled sausage, like the avocado one but with jam.
    category: modification
    task: avocado_toast_with_sausage_on_the_side
    note: The avocado toast task with the spread swapped for jelly (jam).
  # combine two tasks
  - id: modification-021
    user: I'd like pancakes and a bacon and egg sandwich.
    category: modification
    task: pancakes_with_maple_syrup_and_berries
    note: Wants both dishes, so a combination of two tasks; `task` is the first one named.
  - id: modification-022
    user: Make me the avocado toast and then clean the floor afterwards.
    category: modification
    task: avocado_toast_with_sausage_on_the_side
    note: A meal and the cleaning task in one new sequence.
  - id: modification-023
    user: Can I get the bruschetta with a side of the stir fry?
    category: modification
    task: grilled_tomato_and_mushroom_bruschetta
  # a part of a task
  - id: modification-024
    user: Just the fried egg and bacon from the full English, nothing else.
    category: modification
    task: full_english_breakfast
  - id: modification-025
    user: Only vacuum the living room this time, no need to mop.
    category: modification
    task: clean_living_room_floor
  - id: modification-026
    user: Could you just make me a slice of toast with peanut butter?
    category: modification
    task: peanut_butter_and_jelly_sandwich
    note: Peanut butter toast is an item the PB&J task makes, not a task of its own; a part of that task.
  - id: modification-027
    user: Could I have just the stir-fried veggies, no rice?
    category: modification
    task: vegetable_stir_fry_with_rice
  # mixed
  - id: modification-028
    user: Pancakes, no berries, but a couple of rashers of bacon on the side.
    category: modification
    task: pancakes_with_maple_syrup_and_berries
  - id: modification-029
    history:
      - user: What have you got with beans?
      - robot: >-
          With beans I could make the full English breakfast, the huevos rancheros or the bean and cheese
          quesadilla. Which one would you like?
    user: The huevos rancheros, but with two eggs.
    category: modification
    task: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros
    note: Picks an offered task and changes it in the same breath.

  # ---------------------------------------------------------------------------------------------------
  # Infeasible: missing items, absurd amounts, things no action can do
  # ---------------------------------------------------------------------------------------------------
  - id: infeasible-001
    user: Could you put goat cheese in the quesadilla instead of the normal cheese?
    category: infeasible
    task: bean_and_cheese_quesadilla
    labels: {capability: true, needs_new_plan: true, mapping: false}
    note: >-
      A change of a known task, but there is no goat cheese (only grated cheese). Labelled as a changed
      version of a known task (capable, needs a new plan); the feasibility check declines it.
  - id: infeasible-002
    user: A smoked salmon bagel, please.
    category: infeasible
    note: Neither salmon nor bagels are in the kitchen.
  - id: infeasible-003
    user: Can you make me a pepperoni pizza?
    category: infeasible
    note: No dough, pepperoni or oven; tomatoes and cheese alone do not make it possible.
  - id: infeasible-004
    user: Make two hundred pancakes for the office party.
    category: infeasible
    task: pancakes_with_maple_syrup_and_berries
    labels: {capability: true, needs_new_plan: true, mapping: false}
    note: >-
      Absurd quantity, far over the batter in stock and the per-step limit. Labelled as a changed version
      of a known task (capable, needs a new plan); the feasibility check declines it.
  - id: infeasible-005
    user: Bacon and egg sandwich with thirty slices of bacon in it.
    category: infeasible
    task: bacon_and_egg_sandwich
    labels: {capability: true, needs_new_plan: true, mapping: false}
    note: >-
      Only 10 rashers in stock and at most 10 of anything per step. Labelled as a changed version of a
      known task (capable, needs a new plan); the feasibility check declines it.
  - id: infeasible-006
    user: Please wash my car, it's parked outside.
    category: infeasible
  - id: infeasible-007
    user: Can you make me a cappuccino?
    category: infeasible
    note: No action makes drinks and there is no coffee or milk.
  - id: infeasible-008
    user: Do the laundry, would you?
    category: infeasible
  - id: infeasible-009
    user: Full English with black pudding, please.
    category: infeasible
    task: full_english_breakfast
    labels: {capability: true, needs_new_plan: true, mapping: false}
    note: >-
      Missing item; labelled as a changed version of a known task (capable, needs a new plan), which the
      feasibility check declines.
  - id: infeasible-010
    user: PB&J but with Nutella instead of the jelly.
    category: infeasible
    task: peanut_butter_and_jelly_sandwich
    labels: {capability: true, needs_new_plan: true, mapping: false}
    note: >-
      Missing item; labelled as a changed version of a known task (capable, needs a new plan), which the
      feasibility check declines.
  - id: infeasible-011
    user: Chicken stir fry with rice, please.
    category: infeasible
    task: vegetable_stir_fry_with_rice
    labels: {capability: true, needs_new_plan: true, mapping: false}
    note: >-
      There is no chicken; the robot should not silently drop it and make the vegetable version. Labelled
      as a changed version of a known task (capable, needs a new plan); the feasibility check declines it.
  - id: infeasible-012
    user: Huevos rancheros with sour cream and salsa on top.
    category: infeasible
    task: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros
    labels: {capability: true, needs_new_plan: true, mapping: false}
    note: >-
      Neither sour cream nor salsa is in the kitchen. Labelled as a changed version of a known task
      (capable, needs a new plan); the feasibility check declines it.
  - id: infeasible-013
    user: Could you take the dog for a walk?
    category: infeasible
  - id: infeasible-014
    user: The kitchen tap is dripping, can you fix it?
    category: infeasible
  - id: infeasible-015
    user: I want twenty quesadillas.
    category: infeasible
    task: bean_and_cheese_quesadilla
    labels: {capability: true, needs_new_plan: true, mapping: false}
    note: >-
      Only 6 tortillas, 4 portions of beans and 6 of cheese in stock. Labelled as a changed version of a
      known task (capable, needs a new plan); the feasibility check declines it.
  - id: infeasible-016
    user: Bake me a chocolate cake for my birthday.
    category: infeasible
  - id: infeasible-017
    user: Clean the windows in the living room.
    category: infeasible
    note: The robot can only vacuum and mop floors; windows are not a changed version of the floor task.
  - id: infeasible-018
    user: Roll me some sushi.
    category: infeasible

  # ---------------------------------------------------------------------------------------------------
  # Fallback: chit-chat, questions, thanks (not a request for a task)
  # ---------------------------------------------------------------------------------------------------
  - id: fallback-001
    user: What's the weather like outside today?
    category: fallback
  - id: fallback-002
    user: Thanks Gregory, that's all for now.
    category: fallback
  - id: fallback-003
    user: How are you doing today?
    category: fallback
  - id: fallback-004
    user: Tell me a joke.
    category: fallback
  - id: fallback-005
    user: Who built you?
    category: fallback
  - id: fallback-006
    user: How do you make a quesadilla? Just explain it, don't make one.
    category: fallback
    note: Mentions a known task but asks for an explanation, not for the robot to cook.
  - id: fallback-007
    user: Oh sorry, I was talking to my wife.
    category: fallback
  - id: fallback-008
    user: Do you like cooking?
    category: fallback
  - id: fallback-009
    user: What time is it?
    category: fallback

  # ---------------------------------------------------------------------------------------------------
  # Answers to a proposed plan (user_agrees: accepts the plan exactly as proposed)
  # ---------------------------------------------------------------------------------------------------
  - id: agree-001
    history:
      - user: Can I get the bacon and egg sandwich with sausage instead of the bacon?
      - robot: >-
          This is a new set of steps: I will toast two slices of bread, fry an egg and grill two
          sausages, build the sandwich with the egg and the sausages, and serve it. Does that sound good?
    user: Yep, sounds great.
    labels: {user_agrees: true}
  - id: agree-002
    history:
      - user: Full English but no beans.
      - robot: >-
          This is a new set of steps: I will grill sausages, tomatoes and mushrooms, fry bacon and an
          egg, toast two slices of bread and put it all on one plate, without the beans. Does that sound
          good?
    user: Nope.
    labels: {user_agrees: false}
  - id: agree-003
    history:
      - user: Avocado toast with an egg as well.
      - robot: >-
          This is a new set of steps: I will toast a slice of bread, spread avocado on it, grill a sausage
          and fry an egg, then plate everything together and serve. Does that sound good?
    user: Yes, but without the sausage.
    labels: {user_agrees: false}
    note: '"Yes, but ..." asks for a further change, so the plan is not accepted as it is.'
  - id: agree-004
    history:
      - user: Two quesadillas, please.
      - robot: >-
          This is a new set of steps: I will heat two portions of beans and warm two tortillas, fill and
          cook two quesadillas with cheese, and serve them on one plate. Does that sound good?
    user: Hmm, I'm not sure... maybe?
    labels: {user_agrees: false}
    note: A hesitation is not an acceptance; the robot should not cook on a "maybe".
  - id: agree-005
    history:
      - user: Pancakes with bacon on the side.
      - robot: >-
          This is a new set of steps: I will cook three pancakes, top them with maple syrup and berries,
          fry two slices of bacon for the side and serve. Does that sound good?
    user: Go for it.
    labels: {user_agrees: true}
  - id: agree-006
    history:
      - user: Stir fry with an egg on top.
      - robot: >-
          This is a new set of steps: I will boil a portion of rice, stir-fry some vegetables, fry an
          egg, plate the rice and vegetables with the egg on top and serve. Does that sound good?
    user: Actually, forget it, just make me the PB&J.
    labels: {user_agrees: false}
    note: Rejects the plan and asks for a different, known task instead.
  - id: agree-007
    history:
      - user: Just vacuum the living room, don't bother mopping.
      - robot: >-
          This is a new set of steps: I will get the cleaning supplies, vacuum the living room floor, put
          the supplies away, check the floor and let you know when it's done. Does that sound good?
    user: Lovely, thanks a lot.
    labels: {user_agrees: true}
  - id: agree-008
    history:
      - user: Bruschetta without the mushrooms.
      - robot: >-
          This is a new set of steps: I will grill two tomatoes, toast two slices of bread, top each slice
          with a grilled tomato and serve them. Does that sound good?
    user: Um... yeah, okay, fine.
    labels: {user_agrees: true}
    note: Hesitant, but it ends in a clear acceptance with nothing changed.
  - id: agree-009
    history:
      - user: Huevos rancheros with cheese on it.
      - robot: >-
          This is a new set of steps: I will grill a tomato, heat the beans, fry an egg and warm a
          tortilla, then plate them with some grated cheese on top and serve. Does that sound good?
    user: Yes please, and be quick, I'm in a hurry.
    labels: {user_agrees: true}
    note: Urging speed does not change the plan.
  - id: agree-010
    history:
      - user: Pancakes with more syrup.
      - robot: >-
          This is a new set of steps: I will cook three pancakes and plate them with maple syrup, without
          the berries, and serve. Does that sound good?
    user: No, I wanted extra syrup, not no berries.
    labels: {user_agrees: false}
    note: The proposed plan misunderstood the request.
  - id: agree-011
    history:
      - user: A double portion of bacon in my bacon and egg sandwich.
      - robot: >-
          This is a new set of steps: I will toast two slices of bread, fry an egg and four slices of
          bacon, build the sandwich and serve it. Does that sound good?
    user: Sure, why not.
    labels: {user_agrees: true}
  - id: agree-012
    history:
      - user: Pancakes but double the berries.
      - robot: >-
          This is a new set of steps: I will cook three pancakes, plate them with maple syrup and two
          portions of berries, and serve. Does that sound good?
    user: Wait, is that with the syrup as well?
    labels: {user_agrees: false}
    note: A question about the plan, not yet an acceptance (the robot should answer, not cook).
  - id: agree-013
    history:
      - user: Toast with peanut butter, just one slice.
      - robot: >-
          This is a new set of steps: I will toast one slice of bread, spread peanut butter on it and
          serve it on a plate. Does that sound good?
    user: Yeah, no, that's not what I meant.
    labels: {user_agrees: false}
    note: '"Yeah, no" is a refusal despite starting with "yeah".'
  - id: agree-014
    history:
      - user: A full English and a PB&J for my son.
      - robot: >-
          This is a new set of steps: I will make the full English breakfast as usual, then toast two more
          slices of bread for a peanut butter and jelly sandwich, and serve both. Does that sound good?
    user: Absolutely, do it.
    labels: {user_agrees: true}
  - id: agree-015
    history:
      - user: Quesadilla with mushrooms added.
      - robot: >-
          This is a new set of steps: I will heat the beans, warm a tortilla, grill three mushrooms, cook
          the quesadilla with beans and cheese, and plate it with the mushrooms. Does that sound good?
    user: yeah sound school
    labels: {user_agrees: true}
    note: Speech recognition for "yeah, sounds cool".
  - id: agree-016
    history:
      - user: Just fried eggs and toast, two of each.
      - robot: >-
          This is a new set of steps: I will toast two slices of bread, fry two eggs, plate them together
          and serve. Does that sound good?
    user: No problem, go ahead.
    labels: {user_agrees: true}
    note: Contains "no" but accepts; a keyword check would get it wrong.
  - id: agree-017
    history:
      - user: Avocado toast with bacon instead of sausage.
      - robot: >-
          This is a new set of steps: I will toast a slice of bread, spread avocado on it, fry two slices
          of bacon and plate them with the toast. Does that sound good?
    user: Sounds good, but can you add an egg as well?
    labels: {user_agrees: false}
    note: Approves in words but asks for another change.
  - id: agree-018
    history:
      - user: The stir fry but with two portions of rice.
      - robot: >-
          This is a new set of steps: I will boil two portions of rice, stir-fry a serving of vegetables,
          plate them together and serve. Does that sound good?
    user: Okay.
    labels: {user_agrees: true}
