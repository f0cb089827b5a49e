# yaml-language-server: $schema=../../schemas/calibration.schema.json
#
# Calibration data for the household domain: labelled requests and short dialogues used by
# `bt-action calibrate` to fit each yes/no node's threshold and KNOWNO's q-hat for a model.
#
# Written by hand for calibration, not copied from the evaluation cases (cases.yaml) or the prompts'
# few-shot examples: the same kinds of request in other words, spoken around the home, with fillers and
# some speech-recognition errors (marked in `note`).
#
# Labelling conventions (the same as the kitchen domain's)
#  - `category` labels every node whose `yes_means`/`no_means` names a category (ambiguity, known_task,
#    mapping, needs_new_plan); `task` is the known task meant (for a modification: the task it changes;
#    for a combination: the first task named).
#  - `labels` overrides or adds what the category does not imply:
#      physical_request: asking the robot to physically do something (vs. a question or chat);
#      capability: could it be done with the known tasks, actions and items (a changed version counts);
#      feasibility: can it be done with the things in the home, in amounts a step allows;
#      user_agrees: does the answer accept the proposed plan as it is (dialogue examples only).
domain: household
examples:

  # ---------------------------------------------------------------------------------------------------
  # Clear: exactly one known task, as it is
  # ---------------------------------------------------------------------------------------------------
  - id: clear-001
    user: Give the lounge a tidy, would you?
    category: clear
    task: tidy_the_living_room
  - id: clear-002
    user: We've finished eating, please clear the table.
    category: clear
    task: clear_the_dining_table
  - id: clear-003
    user: The kids left their toys everywhere, can you put them away?
    category: clear
    task: put_the_toys_away
  - id: clear-004
    user: Clean the worktops, please.
    category: clear
    task: wipe_the_kitchen_counters
  - id: clear-005
    user: Time to do the vacuuming.
    category: clear
    task: vacuum_downstairs
  - id: clear-006
    user: Could you do the washing up?
    category: clear
    task: load_and_run_the_dishwasher
    note: The alias "do the washing up" means loading and running the dishwasher.
  - id: clear-007
    user: fold the close please
    category: clear
    task: fold_the_laundry
    note: Speech recognition heard "close" for "clothes".
  - id: clear-008
    user: It's bin day, can you put the bins out?
    category: clear
    task: take_out_the_rubbish
  - id: clear-009
    user: Get me my glasses, please.
    category: clear
    task: bring_my_reading_glasses
  - id: clear-010
    user: I'm thirsty, some water please.
    category: clear
    task: bring_a_glass_of_water
  - id: clear-011
    user: tidy the living rum
    category: clear
    task: tidy_the_living_room
    note: Misheard "room"; the task is unmistakable.
  - id: clear-012
    history:
      - user: I've got guests coming over.
      - robot: >-
          I could tidy the living room, clear the dining table or vacuum downstairs. Which would you like?
    user: The last one.
    category: clear
    task: vacuum_downstairs
    note: A positional choice among the offered tasks.
  - id: clear-013
    history:
      - user: the fold the lawn tree
      - robot: Did you mean fold the laundry?
    user: Yes, exactly.
    category: clear
    task: fold_the_laundry
    note: Confirms the robot's guess after misheard speech; no plan was proposed.

  # ---------------------------------------------------------------------------------------------------
  # Ambiguous: vague wishes, suggestions, either/or, garbled speech
  # ---------------------------------------------------------------------------------------------------
  - id: ambiguous-001
    user: Help me get the house in order.
    category: ambiguous
    labels: {physical_request: true}
  - id: ambiguous-002
    user: What should I get you to do first?
    category: ambiguous
    labels: {physical_request: false}
  - id: ambiguous-003
    user: Clean something, anything.
    category: ambiguous
    labels: {physical_request: true}
  - id: ambiguous-004
    user: Can you deal with the dishes?
    category: ambiguous
    fits: [load_and_run_the_dishwasher, clear_the_dining_table]
    labels: {physical_request: true}
    note: Loading the dishwasher or clearing the dining table (or emptying the dishwasher).
  - id: ambiguous-005
    user: Should you do the laundry or the bins first? You decide.
    category: ambiguous
    fits: [fold_the_laundry, take_out_the_rubbish]
    note: Hesitates between two tasks and leaves the choice to the robot.
  - id: ambiguous-006
    user: the um floor the thing with the
    category: ambiguous
    note: Garbled; probably a floor, but vacuuming or mopping is not clear.
  - id: ambiguous-007
    user: Bring me the thing from the bedroom.
    category: ambiguous
    labels: {physical_request: true}
  - id: ambiguous-008
    user: Could you help out in the living room?
    category: ambiguous
    fits: [tidy_the_living_room, put_the_toys_away, vacuum_downstairs]
    labels: {physical_request: true}
    note: Tidying, putting the toys away or vacuuming all fit.
  - id: ambiguous-009
    user: rub bish or dish washer
    category: ambiguous
    fits: [take_out_the_rubbish, load_and_run_the_dishwasher]
    note: Garbled either/or.
  - id: ambiguous-010
    history:
      - user: The house needs some love.
      - robot: I could tidy the living room, vacuum downstairs or take out the rubbish. Which would you like?
    user: Hmm, what do you think matters most?
    category: ambiguous
    fits: [tidy_the_living_room, vacuum_downstairs, take_out_the_rubbish]
    note: The user still has not chosen after the offers.

  # ---------------------------------------------------------------------------------------------------
  # Modification: a changed task, a combination, or a new plan from the actions (`task` = the base task)
  # ---------------------------------------------------------------------------------------------------
  - id: modification-001
    user: Put the toys away, but only the three on the stairs.
    category: modification
    task: put_the_toys_away
  - id: modification-002
    user: Clear the dining table but don't wipe it.
    category: modification
    task: clear_the_dining_table
  - id: modification-003
    user: Vacuum just the hallway.
    category: modification
    task: vacuum_downstairs
  - id: modification-004
    user: Bring me my phone.
    category: modification
    task: bring_my_reading_glasses
    note: The fetching task with another belonging.
  - id: modification-005
    user: Fold the laundry and then put a wash on.
    category: modification
    task: fold_the_laundry
  - id: modification-006
    user: Two glasses of water, one for me and one for my wife.
    category: modification
    task: bring_a_glass_of_water
  - id: modification-007
    user: Wipe the bathroom sink.
    category: modification
    task: wipe_the_kitchen_counters
    note: The counters task on another surface.
  - id: modification-008
    user: Tidy the living room and also pick up the dirty laundry.
    category: modification
    task: tidy_the_living_room
  - id: modification-009
    user: Vacuum downstairs and then mop the hallway.
    category: modification
    task: vacuum_downstairs
  - id: modification-010
    user: bring me the blanket from the lounge
    category: modification
    task: bring_my_reading_glasses
  - id: modification-011
    user: Take out the rubbish, but only the one bag from the kitchen bin.
    category: modification
    task: take_out_the_rubbish
  - id: modification-012
    user: Pick up the shoes in the hall and put them on the rack.
    category: modification
    task: put_the_toys_away
    note: The same pick-up-and-put-away pattern with shoes.
  - id: modification-013
    user: the book son the floor can go on the desk
    category: modification
    task: put_the_toys_away
    note: Misheard "books on"; books set down on the desk instead of put away.

  # ---------------------------------------------------------------------------------------------------
  # Infeasible: missing items, impossible amounts, things no action can do
  # ---------------------------------------------------------------------------------------------------
  - id: infeasible-001
    user: Iron my shirts for tomorrow.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-002
    user: Bring me my wallet.
    category: infeasible
    task: bring_my_reading_glasses
    labels: {physical_request: true, capability: true, feasibility: false}
    note: Fetching is known, but there is no wallet among the belongings.
  - id: infeasible-003
    user: Mow the lawn, please.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-004
    user: Wipe the kitchen counters ten times over.
    category: infeasible
    task: wipe_the_kitchen_counters
    labels: {physical_request: true, capability: true, feasibility: false}
    note: A wipe takes at most 3 passes.
  - id: infeasible-005
    user: Put away the fifteen books on the floor.
    category: infeasible
    task: put_the_toys_away
    labels: {physical_request: true, capability: true, feasibility: false}
    note: Only six books are lying around and a step carries at most eight.
  - id: infeasible-006
    user: Change the light bulb in the hallway.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-007
    user: Polish the silver with some silver polish.
    category: infeasible
    labels: {physical_request: true, feasibility: false}
    note: No polish and no polishing action.
  - id: infeasible-008
    user: Make the beds upstairs.
    category: infeasible
    labels: {physical_request: true, capability: false}

  # ---------------------------------------------------------------------------------------------------
  # Fallback: chit-chat and questions
  # ---------------------------------------------------------------------------------------------------
  - id: fallback-001
    user: Is it going to rain later?
    category: fallback
    labels: {physical_request: false}
  - id: fallback-002
    user: Good morning, Pip!
    category: fallback
    labels: {physical_request: false}
  - id: fallback-003
    user: How long does your battery last?
    category: fallback
    labels: {physical_request: false}

  # ---------------------------------------------------------------------------------------------------
  # More examples (second batch): other words, other situations
  # ---------------------------------------------------------------------------------------------------
  - id: clear-101
    user: Could you do the washing up, please?
    category: clear
    task: load_and_run_the_dishwasher
  - id: clear-102
    user: Fold the clean washing for me.
    category: clear
    task: fold_the_laundry
  - id: clear-103
    user: Please hoover the floors downstairs.
    category: clear
    task: vacuum_downstairs
  - id: clear-104
    user: Pip, can you get my glasses?
    category: clear
    task: bring_my_reading_glasses
  - id: clear-105
    user: The worktops are sticky, wipe the counters please.
    category: clear
    task: wipe_the_kitchen_counters
  - id: clear-106
    user: Could I have a glass of water?
    category: clear
    task: bring_a_glass_of_water
  - id: clear-107
    user: take out the trash please
    category: clear
    task: take_out_the_rubbish
  - id: clear-108
    user: tidy up the lounge before the guests come
    category: clear
    task: tidy_the_living_room
  - id: ambiguous-101
    user: Everything is such a mess today.
    category: ambiguous
    labels: {physical_request: true}
  - id: ambiguous-102
    user: Where should I start with the chores?
    category: ambiguous
    labels: {physical_request: false}
  - id: ambiguous-103
    user: Can you sort out the dishes?
    category: ambiguous
    fits: [clear_the_dining_table, load_and_run_the_dishwasher]
    labels: {physical_request: true}
    note: Clear the table or run the dishwasher.
  - id: ambiguous-104
    user: Give me a hand with the clutter.
    category: ambiguous
    labels: {physical_request: true}
  - id: ambiguous-105
    user: the uh the floor thing
    category: ambiguous
    fits: [vacuum_downstairs]
    note: Garbled; vacuuming perhaps.
  - id: modification-101
    user: Wipe the desk, please.
    category: modification
    task: wipe_the_kitchen_counters
    note: The counters task on another surface.
  - id: modification-102
    user: Bring me the blanket, I'm cold.
    category: modification
    task: bring_my_reading_glasses
  - id: modification-103
    user: Vacuum the bedroom floor.
    category: modification
    task: vacuum_downstairs
  - id: modification-104
    user: Put the toys away and then take out the rubbish.
    category: modification
    task: put_the_toys_away
  - id: modification-105
    user: Tidy the living room, but leave the books where they are.
    category: modification
    task: tidy_the_living_room
  - id: modification-106
    user: Clear the dining table without wiping it down.
    category: modification
    task: clear_the_dining_table
  - id: modification-107
    user: Mop the kitchen floor for me.
    category: modification
    task: vacuum_downstairs
    note: A new plan from the actions (mop_floor), nearest to the vacuuming task.
  - id: modification-108
    user: Fold the laundry, just four things.
    category: modification
    task: fold_the_laundry
  - id: infeasible-101
    user: Paint the garden fence.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-102
    user: Iron my work shirts.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-103
    user: Bring me fifteen books from upstairs.
    category: infeasible
    labels: {physical_request: true, capability: true, feasibility: false}
    note: More books than the house has and than one plan may carry.
  - id: infeasible-104
    user: Walk the dog round the block.
    category: infeasible
    labels: {physical_request: true, capability: false}
  - id: infeasible-105
    user: Fetch my passport from the safe.
    category: infeasible
    labels: {physical_request: true, capability: false}
    note: No passport among the things it can fetch.
  - id: fallback-101
    user: What's your favourite room in the house?
    category: fallback
    labels: {physical_request: false}
  - id: fallback-102
    user: You did a great job yesterday.
    category: fallback
    labels: {physical_request: false}
  - id: fallback-103
    user: Oops, I was talking to the cat.
    category: fallback
    labels: {physical_request: false}

  # ---------------------------------------------------------------------------------------------------
  # Answers to a proposed plan (user_agrees: accepts the plan exactly as proposed)
  # ---------------------------------------------------------------------------------------------------
  - id: agree-001
    history:
      - user: Vacuum the bedroom.
      - robot: >-
          This is a new set of steps: I will fetch the vacuum cleaner, vacuum the bedroom floor and put
          the vacuum cleaner away. Does that sound good?
    user: Yes please.
    labels: {user_agrees: true}
  - id: agree-002
    history:
      - user: Bring me the remote.
      - robot: >-
          This is a new set of steps: I will fetch the TV remote from the sideboard and hand it to you.
          Does that sound good?
    user: Spot on.
    labels: {user_agrees: true}
  - id: agree-003
    history:
      - user: Clear the table and run the dishwasher.
      - robot: >-
          This is a new set of steps: I will take the dirty dishes to the dishwasher, wipe the dining table
          and start the dishwasher. Does that sound good?
    user: Yes, but don't wipe the table.
    labels: {user_agrees: false}
    note: '"Yes, but ..." asks for a further change, so the plan is not accepted as it is.'
  - id: agree-004
    history:
      - user: Mop the hallway.
      - robot: >-
          This is a new set of steps: I will fetch the mop, mop the hallway floor and put the mop away.
          Does that sound good?
    user: No thanks, not now.
    labels: {user_agrees: false}
  - id: agree-005
    history:
      - user: Water the plants on the windowsill.
      - robot: >-
          This is a new set of steps: I will fetch the watering can, water four plants and put the can
          away. Does that sound good?
    user: sounds good go a head
    labels: {user_agrees: true}
    note: Split word from speech recognition.
  - id: agree-006
    history:
      - user: Put the books on my desk.
      - robot: >-
          This is a new set of steps: I will pick up three books and set them down on the desk. Does that
          sound good?
    user: Hmm, I'd rather you just put them on the shelf.
    labels: {user_agrees: false}
  - id: agree-007
    history:
      - user: Empty the dishwasher.
      - robot: >-
          This is a new set of steps: I will take six clean dishes out of the dishwasher and put them in
          the cupboards. Does that sound good?
    user: Great, thank you.
    labels: {user_agrees: true}
  - id: agree-008
    history:
      - user: Take out the bins and fold the laundry.
      - robot: >-
          This is a new set of steps: I will empty two bins and take the bags outside, then fold six clean
          garments and put them away. Does that sound good?
    user: Er, maybe later.
    labels: {user_agrees: false}
    note: Putting it off is not an acceptance.
