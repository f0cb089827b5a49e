# yaml-language-server: $schema=../../schemas/calibration.schema.json
#
# Calibration data for the hotel domain: labelled requests and short dialogues used by
# `bt-action calibrate` to fit each yes/no node's threshold and KNOWNO's q-hat for a model.
#
# Written by hand for calibration, not copied from the evaluation cases (cases.yaml) or the prompts'
# few-shot examples: the same kinds of request in other words, as guests say them to a room robot, with
# fillers and some speech-recognition errors (marked in `note`).
#
# Labelling conventions (the same as the kitchen domain's)
#  - `category` labels every node whose `yes_means`/`no_means` names a category (ambiguity, known_task,
#    mapping, needs_new_plan); `task` is the known task meant (for a modification: the task it changes;
#    for a combination: the first task named; for an infeasible request: only where an obvious base task
#    exists); `params` the values a request names for the task's parameters.
#  - `labels` overrides or adds what the category does not imply:
#      physical_request: asking the robot to physically do something (vs. a question or chat);
#      capability: could it be done with the known tasks, actions and items (a changed version counts);
#      feasibility: can it be done with the things in the hotel, in amounts a step allows;
#      user_agrees: does the answer accept the proposed plan as it is (dialogue examples only).
#  - An ambiguous request lists in `fits` the tasks it could mean; one that asks about a task's parameter
#    (which pillow, what time) is ambiguous with that task as its `task` and in `fits`.
domain: hotel
examples:

  # ---------------------------------------------------------------------------------------------------
  # Clear: exactly one known task, as it is
  # ---------------------------------------------------------------------------------------------------
  - id: clear-001
    user: We're short on towels, could you pop a few more up?
    category: clear
    task: bring_extra_towels
  - id: clear-002
    user: Just one bath towel please, my son used the last one.
    category: clear
    task: bring_a_bath_towel
  - id: clear-003
    user: Could housekeeping change our bed linen today?
    category: clear
    task: change_the_bed_sheets
    params: {bed: main_bed}
  - id: clear-004
    user: Can I borrow a hairdryer?
    category: clear
    task: bring_a_hair_dryer
  - id: clear-005
    user: I've run out of shampoo.
    category: clear
    task: bring_shampoo
    note: Indirect; the guest wants shampoo brought.
  - id: clear-006
    user: Would you mind bringing up my parcel from reception?
    category: clear
    task: bring_my_parcel
  - id: clear-007
    user: I locked myself out once already, could I have a spare key card?
    category: clear
    task: bring_a_spare_key_card
  - id: clear-008
    user: I'd like a memory foam pillow, my neck is killing me.
    category: clear
    task: bring_a_pillow
    params: {pillow: memory_foam_pillow, count: 1}
  - id: clear-009
    user: Send up a cheeseburger, please.
    category: clear
    task: order_a_burger
    params: {burger: beef_burger}
    note: '"cheeseburger" is a synonym of the beef burger.'
  - id: clear-010
    user: A caesar salad for me, thanks.
    category: clear
    task: order_a_salad
    params: {salad: caesar_salad}
  - id: clear-011
    user: could i get the tomato soop
    category: clear
    task: order_soup
    params: {soup: tomato_soup}
    note: Misspelt "soup"; the dish is unmistakable.
  - id: clear-012
    user: Make it 19 degrees in here please, it's stuffy.
    category: clear
    task: set_the_room_temperature
    params: {temperature: 19}
  - id: clear-013
    user: Knock on my door at eight in the morning to wake me.
    category: clear
    task: book_a_wake_up_call
    params: {time: eight}
  - id: clear-014
    user: I need a European plug adapter.
    category: clear
    task: bring_a_plug_adapter
    params: {adapter: eu_adapter}
  - id: clear-015
    user: The toilet's blocked, sorry!
    category: clear
    task: unblock_a_drain
    params: {drain: toilet}
  - id: clear-016
    user: Open the curtains, I want to see the view.
    category: clear
    task: set_the_curtains
    params: {position: open}
  - id: clear-017
    user: can you get my suitcases down to reception, we're leaving
    category: clear
    task: take_my_bags_down
    params: {to: lobby}
  - id: clear-018
    user: Please fetch my bags from the luggage room and bring them up.
    category: clear
    task: bring_my_bags_up
    params: {from: luggage_room}
  - id: clear-019
    user: The ceiling light's dead, the bulb must have blown.
    category: clear
    task: replace_a_light_bulb
    params: {fixture: ceiling_light}
  - id: clear-020
    user: the tv remote isn't working, I think it needs new batteries
    category: clear
    task: replace_the_batteries
    params: {device: tv_remote}
  - id: clear-021
    user: I'd like the turn down service this evening.
    category: clear
    task: turndown_service
  - id: clear-022
    user: Could you hoover the carpet, we spilled crisps everywhere.
    category: clear
    task: vacuum_the_room
  - id: clear-023
    user: Please give the bathroom a proper clean.
    category: clear
    task: clean_the_bathroom
  - id: clear-024
    user: A pot of green tea please.
    category: clear
    task: order_a_pot_of_tea
    params: {tea: green_tea}
  - id: clear-025
    user: Two cappuccinos to room 208 please.
    category: clear
    task: order_coffee
    params: {coffee: cappuccino, count: 2}
  - id: clear-026
    user: we'd love a bottle of rosé
    category: clear
    task: order_a_bottle_of_wine
    params: {wine: rose_wine}
  - id: clear-027
    user: Can we get a travel cot set up for our little one?
    category: clear
    task: bring_a_baby_cot
  - id: clear-028
    user: i need an iron and a board to press my suit
    category: clear
    task: bring_an_iron_and_ironing_board
  - id: clear-029
    user: Could you polish my shoes overnight? Just the one pair.
    category: clear
    task: polish_my_shoes
    params: {pairs: 1}
  - id: clear-030
    user: My laundry bag is by the door, can you take it to the laundry?
    category: clear
    task: collect_my_laundry
  - id: clear-031
    user: chicken nuggets for my daughter please
    category: clear
    task: order_a_kids_meal
    params: {meal: chicken_nuggets}
  - id: clear-032
    user: A slice of cheesecake would be heavenly.
    category: clear
    task: order_dessert
    params: {dessert: cheesecake}
  - id: clear-033
    user: The minibar's empty, can you fill it up?
    category: clear
    task: restock_the_minibar
  - id: clear-034
    user: can i get a bowel of porridge
    category: clear
    task: order_porridge
    note: Misspelt "bowl".
  - id: clear-035
    history:
      - user: I'd like some breakfast brought up.
      - robot: Which breakfast would you like, the continental breakfast, the full English breakfast or the vegan breakfast?
    user: The continental, please.
    category: clear
    task: order_breakfast
    params: {breakfast: continental_breakfast}
    note: Answers the robot's question about the parameter.
  - id: clear-036
    history:
      - user: I'm a bit chilly.
      - robot: I could bring an extra blanket, bring a heater or bring a different duvet. Which would you like?
    user: The heater.
    category: clear
    task: bring_a_heater
    note: A choice among the offered tasks.
  - id: clear-037
    history:
      - user: da pillow
      - robot: Did you mean bring a pillow?
    user: yes, a feather one
    category: clear
    task: bring_a_pillow
    params: {pillow: feather_pillow}
    note: Confirms the guess after garbled speech and names the kind.

  # ---------------------------------------------------------------------------------------------------
  # Ambiguous: vague wishes, parameters not said, either/or, garbled speech
  # ---------------------------------------------------------------------------------------------------
  - id: ambiguous-001
    user: Could I get a bite to eat?
    category: ambiguous
    labels: {physical_request: true}
  - id: ambiguous-002
    user: What would you recommend tonight?
    category: ambiguous
    labels: {physical_request: false}
  - id: ambiguous-003
    user: I need a charger.
    category: ambiguous
    task: bring_a_phone_charger
    fits: [bring_a_phone_charger]
    labels: {physical_request: true}
    note: Which charger is not said (a parameter question).
  - id: ambiguous-004
    user: Could you send up a pizza?
    category: ambiguous
    task: order_a_pizza
    fits: [order_a_pizza]
    labels: {physical_request: true}
    note: Which pizza is not said.
  - id: ambiguous-005
    user: A soft drink, please.
    category: ambiguous
    task: order_a_soft_drink
    fits: [order_a_soft_drink]
    labels: {physical_request: true}
  - id: ambiguous-006
    user: I'd like a different duvet.
    category: ambiguous
    task: bring_a_duvet
    fits: [bring_a_duvet]
    labels: {physical_request: true}
    note: Light or winter duvet is not said.
  - id: ambiguous-007
    user: Some dessert maybe?
    category: ambiguous
    task: order_dessert
    fits: [order_dessert]
    labels: {physical_request: true}
  - id: ambiguous-008
    user: Can you mop the floor?
    category: ambiguous
    task: mop_the_floor
    fits: [mop_the_floor]
    labels: {physical_request: true}
    note: Which floor is not said.
  - id: ambiguous-009
    user: The room's a bit of a tip.
    category: ambiguous
    fits: [tidy_the_room, clean_the_room]
    labels: {physical_request: true}
  - id: ambiguous-010
    user: Can you help with our luggage?
    category: ambiguous
    fits: [bring_my_bags_up, take_my_bags_down]
    labels: {physical_request: true}
  - id: ambiguous-011
    user: Should I get the pancakes or the eggs benedict? You pick.
    category: ambiguous
    fits: [order_pancakes, order_eggs_benedict]
    note: Hesitates between two dishes and leaves the choice to the robot.
  - id: ambiguous-012
    user: the um, the bed thing, the sheets or
    category: ambiguous
    fits: [change_the_bed_sheets, make_the_bed]
    note: Garbled speech about the bed.
  - id: ambiguous-013
    user: Can you sort out some toiletries for me?
    category: ambiguous
    fits: [refill_the_toiletries, bring_shampoo, bring_shower_gel]
    labels: {physical_request: true}
  - id: ambiguous-014
    user: We could do with some refreshments.
    category: ambiguous
    labels: {physical_request: true}
  - id: ambiguous-015
    user: What's on the room service menu?
    category: ambiguous
    labels: {physical_request: false}
  - id: ambiguous-016
    history:
      - user: I want something for the room.
      - robot: I could bring a fan, bring a heater or bring a humidifier. Which would you like?
    user: Not sure, what do most people ask for?
    category: ambiguous
    fits: [bring_a_fan, bring_a_heater, bring_a_humidifier]
    note: Still no choice after the offers.
  - id: ambiguous-017
    user: Could you wipe something down for me?
    category: ambiguous
    task: wipe_a_surface
    fits: [wipe_a_surface]
    labels: {physical_request: true}
  - id: ambiguous-018
    user: wake me tomorrow
    category: ambiguous
    task: book_a_wake_up_call
    fits: [book_a_wake_up_call]
    labels: {physical_request: true}
    note: No time said.

  # ---------------------------------------------------------------------------------------------------
  # Modification: a changed task, a combination, or a new plan from the actions (`task` = the base task)
  # ---------------------------------------------------------------------------------------------------
  - id: modification-001
    user: Bring up the extra towels, and a bath mat while you're at it.
    category: modification
    task: bring_extra_towels
  - id: modification-002
    user: The club sandwich, but could you add a bowl of fries on the side?
    category: modification
    task: order_a_sandwich
  - id: modification-003
    user: Champagne on ice, but four glasses, there are four of us.
    category: modification
    task: champagne_on_ice
  - id: modification-004
    user: Just vacuum and do the bathroom, skip the dusting and the bins.
    category: modification
    task: clean_the_room
  - id: modification-005
    user: Afternoon tea without the scones, please.
    category: modification
    task: afternoon_tea
  - id: modification-006
    user: Could you bring three hair dryers? We're all getting ready.
    category: modification
    task: bring_a_hair_dryer
    note: Three of them is within stock (3) and a step's limit.
  - id: modification-007
    user: Refill the toiletries and bring a shower cap too.
    category: modification
    task: refill_the_toiletries
  - id: modification-008
    user: Change the pillowcases and the towels while you're in there.
    category: modification
    task: change_the_pillowcases
  - id: modification-009
    user: Bring two beers and also a bowl of fries.
    category: modification
    task: order_beers
  - id: modification-010
    user: The turndown, but leave the curtains open please.
    category: modification
    task: turndown_service
  - id: modification-011
    user: i'd like the nachos and some chicken wings
    category: modification
    task: order_nachos
  - id: modification-012
    user: Vacuum the hallway by the door, not the whole room.
    category: modification
    task: vacuum_the_room
  - id: modification-013
    user: Restock the tea tray but more milk and no sugar.
    category: modification
    task: restock_the_tea_tray
  - id: modification-014
    user: Empty just the one bin, the bathroom one.
    category: modification
    task: empty_the_bins
  - id: modification-015
    user: Make the bed and also take the breakfast tray away.
    category: modification
    task: make_the_bed
  - id: modification-016
    user: wipe the mirror and mop the bath room floor after
    category: modification
    task: wipe_a_surface
    note: Split word "bath room"; a combination of two parameterised tasks.
  - id: modification-017
    user: A rollaway bed but we've already got sheets, just the bed itself.
    category: modification
    task: bring_a_rollaway_bed
  - id: modification-018
    user: Bring me a kettle and a couple of mugs.
    category: modification
    task: bring_a_kettle

  # ---------------------------------------------------------------------------------------------------
  # Infeasible: missing items, impossible amounts, things no action can do
  # ---------------------------------------------------------------------------------------------------
  - id: infeasible-001
    user: Could you book me a massage at the spa?
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-002
    user: Bring me a bottle of vodka and some tonic.
    category: infeasible
    labels: {physical_request: true, capability: true, feasibility: false}
    note: Fetching drinks is known, but the bar has no vodka or tonic.
  - id: infeasible-003
    user: Send up a sushi platter.
    category: infeasible
    labels: {physical_request: true, capability: true, feasibility: false}
    note: No sushi on the menu.
  - id: infeasible-004
    user: Could I have eleven hangers?
    category: infeasible
    task: bring_hangers
    labels: {physical_request: true, capability: true, feasibility: false}
    note: At most eight of one thing in a plan.
  - id: infeasible-005
    user: Turn the heating right down to 10 degrees.
    category: infeasible
    task: set_the_room_temperature
    labels: {physical_request: true, capability: true, feasibility: false}
    note: The thermostat goes from 16 to 28.
  - id: infeasible-006
    user: Please repaint the scuffed wall by the desk.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-007
    user: Can you change some euros into pounds for me?
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-008
    user: Fix the TV, it only shows static.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-009
    user: Bring up a bouquet of roses for my wife.
    category: infeasible
    labels: {physical_request: true, capability: true, feasibility: false}
    note: Bringing things is known; there are no flowers.
  - id: infeasible-010
    user: Babysit the kids while we go to dinner.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-011
    user: Carry my five suitcases up, please.
    category: infeasible
    task: bring_my_bags_up
    labels: {physical_request: true, capability: true, feasibility: false}
    note: The guest has three suitcases, and the task takes at most three.
  - id: infeasible-012
    user: wash my car in the car park
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-013
    user: I'd like a pair of contact lenses.
    category: infeasible
    labels: {physical_request: true, capability: true, feasibility: false}
  - id: infeasible-014
    user: Could you set my alarm for quarter past four?
    category: infeasible
    task: book_a_wake_up_call
    labels: {physical_request: true, capability: true, feasibility: false}
    note: The earliest wake-up time is half past five.
  - id: infeasible-015
    user: Print my boarding pass for me.
    category: infeasible
    labels: {physical_request: true, capability: false}

  # ---------------------------------------------------------------------------------------------------
  # Fallback: chit-chat and questions
  # ---------------------------------------------------------------------------------------------------
  - id: fallback-001
    user: Is the pool open late tonight?
    category: fallback
    labels: {physical_request: false}
  - id: fallback-002
    user: Morning Bellamy!
    category: fallback
    labels: {physical_request: false}
  - id: fallback-003
    user: Where's a good place for dinner nearby?
    category: fallback
    labels: {physical_request: false}
  - id: fallback-004
    user: You were quick last night, thank you.
    category: fallback
    labels: {physical_request: false}
  - id: fallback-005
    user: sorry, I was on the phone to my mum
    category: fallback
    labels: {physical_request: false}
  - id: fallback-006
    user: What's the wifi password?
    category: fallback
    labels: {physical_request: false}

  # ---------------------------------------------------------------------------------------------------
  # Answers to a proposed plan (user_agrees: accepts the plan exactly as proposed)
  # ---------------------------------------------------------------------------------------------------
  - id: agree-001
    history:
      - user: Bring three bath towels.
      - robot: >-
          This is a new set of steps: I will fetch three bath towels and hand them over at your door. Does
          that sound good?
    user: Lovely, yes.
    labels: {user_agrees: true}
  - id: agree-002
    history:
      - user: Vacuum the balcony.
      - robot: >-
          This is a new set of steps: I will fetch the vacuum cleaner, vacuum the balcony and put the vacuum
          cleaner back. Does that sound good?
    user: Go for it.
    labels: {user_agrees: true}
  - id: agree-003
    history:
      - user: Pancakes and an orange juice.
      - robot: >-
          This is a new set of steps: I will collect pancakes from the kitchen and an orange juice from the
          bar and bring them up. Does that sound good?
    user: Yes, but make it an apple juice.
    labels: {user_agrees: false}
    note: '"Yes, but ..." asks for a further change.'
  - id: agree-004
    history:
      - user: Clean the room but skip the bathroom.
      - robot: >-
          This is a new set of steps: I will vacuum the carpet, wipe the desk and the coffee table and empty
          the bins. Does that sound good?
    user: Nah, leave it for today.
    labels: {user_agrees: false}
  - id: agree-005
    history:
      - user: Two pots of coffee and the cheese plate.
      - robot: >-
          This is a new set of steps: I will collect the cheese plate from the kitchen and two pots of filter
          coffee from the bar and bring them up. Does that sound good?
    user: sounds grate thanks
    labels: {user_agrees: true}
    note: Misheard "great".
  - id: agree-006
    history:
      - user: Replace the towels and the bath mat.
      - robot: >-
          This is a new set of steps: I will swap the bath towels, hand towels, face cloths and the bath mat
          for fresh ones and send the used ones to the laundry. Does that sound good?
    user: Hmm, I'd rather you just did the bath mat.
    labels: {user_agrees: false}
  - id: agree-007
    history:
      - user: Take my golf bag and suitcase to the car.
      - robot: >-
          This is a new set of steps: I will take your golf bag and one suitcase from your room to the car
          park. Does that sound good?
    user: Perfect.
    labels: {user_agrees: true}
  - id: agree-008
    history:
      - user: Bring the kids' pasta and the fish fingers.
      - robot: >-
          This is a new set of steps: I will collect a kids' pasta and fish fingers from the kitchen and bring
          them up. Does that sound good?
    user: Maybe later, they've just had snacks.
    labels: {user_agrees: false}
    note: Putting it off is not an acceptance.
