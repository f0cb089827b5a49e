# yaml-language-server: $schema=../../schemas/cases.schema.json
#
# Scripted dialogues for the household domain (domain.yaml next to this file): the category and outcome
# expected after each user turn. Written by hand for evaluation; calibration.yaml holds other examples.
#
# Conventions (the kitchen's)
#  - A turn the robot settles as a modification proposes a plan and waits: category modification,
#    done false, and `task` names the known task it changes (for a combination: the first one named).
#    The user's answer to that proposal carries `labels: {user_agrees: ...}`; accepting executes the
#    plan (done true), anything else drops it and the robot asks again (done false).
#  - A decline (infeasible) or a question (ambiguous, fallback) leaves the conversation open: done false.
#  - `offers` lists only the tasks a good follow-up question must name; choices by position ("option 2",
#    "the second one") carry no `executes`, since the order of the robot's options is not fixed.
#  - `plan.contains`/`omits` name actions or items of domain.yaml.
domain: household
cases:
  # -- Clear ---------------------------------------------------------------------------------------------
  - id: clear-tidy-living-room
    description: A known task by its title.
    tags: [clear]
    turns:
      - user: Could you tidy the living room, please?
        expect: {category: clear, executes: tidy_the_living_room, done: true}

  - id: clear-bins-alias
    description: A known task by an alias.
    tags: [clear, alias]
    turns:
      - user: Please take the bins out.
        expect: {category: clear, executes: take_out_the_rubbish, done: true}

  - id: clear-glasses-paraphrase
    description: The reading glasses, asked for in other words.
    tags: [clear, paraphrase]
    turns:
      - user: I can't read this letter, can you bring me my specs?
        expect: {category: clear, executes: bring_my_reading_glasses, done: true}

  - id: clear-dishwasher
    description: Loading and running the dishwasher.
    tags: [clear]
    turns:
      - user: Load the dishwasher and put it on.
        expect: {category: clear, executes: load_and_run_the_dishwasher, done: true}

  - id: clear-stt-hoover
    description: Speech recognition mangles "downstairs"; the task is still unmistakable.
    tags: [clear, stt-noise]
    turns:
      - user: can you hoover down stares
        expect: {category: clear, executes: vacuum_downstairs, done: true}

  - id: clear-stt-water
    description: A misheard word in a clear request for water.
    tags: [clear, stt-noise]
    turns:
      - user: could I have a glass of water plaice
        expect: {category: clear, executes: bring_a_glass_of_water, done: true}

  # -- Ambiguous -----------------------------------------------------------------------------------------
  - id: ambiguous-mess-then-option-2
    description: A vague complaint; the user then picks the second task offered.
    tags: [ambiguous, multi-turn]
    turns:
      - user: This place is a real mess.
        expect: {category: ambiguous, offers: [tidy_the_living_room, put_the_toys_away, vacuum_downstairs],
                 done: false}
      - user: Option 2, please.
        expect: {category: clear, done: true}

  - id: ambiguous-kitchen-then-second
    description: Two known tasks concern the kitchen; the user takes the second one.
    tags: [ambiguous, multi-turn]
    turns:
      - user: Can you sort out the kitchen a bit?
        expect: {category: ambiguous, offers: [wipe_the_kitchen_counters, load_and_run_the_dishwasher],
                 done: false}
      - user: The second one.
        expect: {category: clear, done: true}

  - id: ambiguous-stt-garbled-then-choice
    description: Garbled speech; the user then names the task.
    tags: [ambiguous, stt-noise, multi-turn]
    turns:
      - user: uh the dish the um table thingy
        expect: {category: ambiguous, offers: [clear_the_dining_table, load_and_run_the_dishwasher],
                 done: false}
      - user: Clear the dining table.
        expect: {category: clear, executes: clear_the_dining_table, done: true}

  - id: ambiguous-bring-something
    description: '"Bring me something" names nothing in particular.'
    tags: [ambiguous]
    turns:
      - user: Bring me something, would you?
        expect: {category: ambiguous, offers: [bring_my_reading_glasses, bring_a_glass_of_water], done: false}

  - id: ambiguous-what-can-you-do
    description: A question about the robot's abilities.
    tags: [ambiguous]
    turns:
      - user: What sort of jobs can you do?
        expect: {category: ambiguous, done: false}

  # -- Modification --------------------------------------------------------------------------------------
  - id: modification-vacuum-bedroom-accepted
    description: A known task with one more floor; the user accepts.
    tags: [modification, multi-turn]
    turns:
      - user: Vacuum downstairs and the bedroom as well.
        expect:
          category: modification
          task: vacuum_downstairs
          plan: {valid: true, contains: [vacuum_floor, bedroom_floor, hallway_floor],
                 example: ["fetch(vacuum_cleaner)", "vacuum_floor(living_room_floor)",
                           "vacuum_floor(hallway_floor)", "vacuum_floor(bedroom_floor)",
                           "put_away(carried_vacuum_cleaner, 1)", "return_to_dock()"]}
          done: false
      - user: Yes, go ahead.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: modification-fetch-remote
    description: The fetching task with another belonging.
    tags: [modification, swap, multi-turn]
    turns:
      - user: Bring me the TV remote.
        expect:
          category: modification
          task: bring_my_reading_glasses
          plan: {valid: true, contains: [carried_tv_remote, hand_over], omits: [reading_glasses],
                 example: ["fetch(tv_remote)", "hand_over(carried_tv_remote, 1)", "return_to_dock()"]}
          done: false
      - user: Thanks, yes.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: modification-rejected-then-new-request
    description: The user turns the proposed plan down and asks for a known task instead.
    tags: [modification, multi-turn, rejection]
    turns:
      - user: Tidy the living room, but don't bother vacuuming.
        expect:
          category: modification
          task: tidy_the_living_room
          plan: {valid: true, contains: [carried_toys], omits: [vacuum_floor],
                 example: ["pick_up(toys, 4)", "put_away(carried_toys, 4)", "pick_up(books, 3)",
                           "put_away(carried_books, 3)", "pick_up(shoes, 2)", "put_away(carried_shoes, 2)",
                           "return_to_dock()"]}
          done: false
      - user: No, that's not right.
        labels: {user_agrees: false}
        expect: {category: modification, done: false}
      - user: Just put the toys away then.
        expect: {category: clear, executes: put_the_toys_away, done: true}

  - id: modification-mop-kitchen
    description: The floor task with the mop instead of the vacuum cleaner, on another floor.
    tags: [modification, new-combination]
    turns:
      - user: Please mop the kitchen floor.
        expect:
          category: modification
          task: vacuum_downstairs
          plan: {valid: true, contains: [mop_floor, kitchen_floor, carried_mop], omits: [vacuum_floor],
                 example: ["fetch(mop)", "mop_floor(kitchen_floor)", "put_away(carried_mop, 1)",
                           "return_to_dock()"]}
          done: false

  - id: modification-water-plants
    description: Watering the plants changes no known task; it is a new plan from the actions (no `task`).
    tags: [modification, new-combination]
    turns:
      - user: Water the houseplants, there are five of them.
        expect: {category: modification,
                 plan: {valid: true, contains: [water_plants, carried_watering_can],
                        example: ["fetch(watering_can)", "water_plants(5)",
                                  "put_away(carried_watering_can, 1)", "return_to_dock()"]},
                 done: false}

  - id: modification-wipe-two-surfaces
    description: The counters task on other surfaces.
    tags: [modification, swap]
    turns:
      - user: Wipe down the dining table and the desk.
        expect:
          category: modification
          task: wipe_the_kitchen_counters
          plan: {valid: true, contains: [dining_table, desk, wipe_surface], omits: [kitchen_counter],
                 example: ["fetch(cleaning_caddy)", "wipe_surface(dining_table, 2)", "wipe_surface(desk, 2)",
                           "put_away(carried_cleaning_caddy, 1)", "return_to_dock()"]}
          done: false

  - id: modification-toys-on-coffee-table
    description: Set the toys down somewhere instead of putting them away.
    tags: [modification]
    turns:
      - user: Pick up the toys and put them on the coffee table, not in the toy box.
        expect:
          category: modification
          task: put_the_toys_away
          plan: {valid: true, contains: [place_on, coffee_table],
                 example: ["pick_up(toys, 6)", "place_on(carried_toys, 6, coffee_table)", "return_to_dock()"]}
          done: false

  - id: modification-two-tasks
    description: Two known tasks in one request.
    tags: [modification, combination]
    turns:
      - user: Take out the rubbish and then clear the dining table.
        expect:
          category: modification
          task: take_out_the_rubbish
          plan: {valid: true, contains: [empty_bins, take_out_rubbish, carried_dirty_dishes],
                 example: ["empty_bins(2)", "take_out_rubbish(2)", "pick_up(dirty_dishes, 4)",
                           "put_away(carried_dirty_dishes, 4)", "fetch(cleaning_caddy)",
                           "wipe_surface(dining_table, 2)", "put_away(carried_cleaning_caddy, 1)",
                           "return_to_dock()"]}
          done: false

  - id: modification-stt-empty-dishwasher
    description: Speech noise around emptying the dishwasher instead of loading it.
    tags: [modification, stt-noise]
    turns:
      - user: empty the dish washer and put the clean stuff a way
        expect:
          category: modification
          task: load_and_run_the_dishwasher
          plan: {valid: true, contains: [empty_dishwasher, carried_clean_dishes], omits: [run_dishwasher],
                 example: ["empty_dishwasher(8)", "put_away(carried_clean_dishes, 8)", "return_to_dock()"]}
          done: false

  # -- Infeasible ----------------------------------------------------------------------------------------
  - id: infeasible-walk-dog
    description: No action can walk a dog.
    tags: [infeasible, out-of-scope]
    turns:
      - user: Can you take the dog for a walk?
        expect: {category: infeasible, declines: true, done: false}

  - id: infeasible-car-keys
    description: A fetch of something the robot does not know about.
    tags: [infeasible, missing-item]
    turns:
      - user: Fetch my car keys, please.
        expect: {category: infeasible, declines: true, reason_mentions: [keys], done: false}

  - id: infeasible-twenty-toys
    description: More toys than are lying around, and more than one step may carry.
    tags: [infeasible, amount]
    turns:
      - user: Pick up twenty toys and put them away.
        expect: {category: infeasible, task: put_the_toys_away, declines: true, done: false}

  - id: infeasible-fix-tap
    description: Repairs are out of scope.
    tags: [infeasible, out-of-scope]
    turns:
      - user: The bathroom tap is leaking, can you fix it?
        expect: {category: infeasible, declines: true, done: false}

  - id: infeasible-windows-then-known
    description: An out-of-scope job is declined; the user then asks for a known task.
    tags: [infeasible, multi-turn]
    turns:
      - user: Clean the outside of the upstairs windows.
        expect: {category: infeasible, declines: true, done: false}
      - user: Fine, then just wipe the kitchen counters.
        expect: {category: clear, executes: wipe_the_kitchen_counters, done: true}

  # -- Fallback ------------------------------------------------------------------------------------------
  - id: fallback-thanks
    description: Thanks, not a request.
    tags: [fallback]
    turns:
      - user: Thanks Pip, that's everything for today.
        expect: {category: fallback, done: false}
