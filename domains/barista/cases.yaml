# yaml-language-server: $schema=../../schemas/cases.schema.json
#
# Scripted dialogues for the barista domain (domain.yaml next to this file): the category and outcome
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
domain: barista
cases:
  # -- Clear ---------------------------------------------------------------------------------------------
  - id: clear-flat-white
    description: A known drink by its exact title.
    tags: [clear]
    turns:
      - user: Can I get a flat white, please?
        expect: {category: clear, executes: flat_white, done: true}

  - id: clear-latte-alias
    description: A known drink by an alias ("latte" for the caffe latte).
    tags: [clear, alias]
    turns:
      - user: Just a latte, thanks.
        expect: {category: clear, executes: caffe_latte, done: true}

  - id: clear-tea-paraphrase
    description: The English breakfast tea, asked for in other words.
    tags: [clear, paraphrase]
    turns:
      - user: I'd love a nice cup of tea with a drop of milk.
        expect: {category: clear, executes: cup_of_english_breakfast_tea, done: true}

  - id: clear-iced-caramel-latte
    description: The only iced drink on the list.
    tags: [clear]
    turns:
      - user: One iced caramel latte, please.
        expect: {category: clear, executes: iced_caramel_latte, done: true}

  - id: clear-stt-cappuccino
    description: Speech recognition splits "cappuccino"; the drink is still unmistakable.
    tags: [clear, stt-noise]
    turns:
      - user: can i have a cap a chino please
        expect: {category: clear, executes: cappuccino, done: true}

  - id: clear-stt-chai
    description: A misheard filler word around a clear request.
    tags: [clear, stt-noise]
    turns:
      - user: hi yeah a chai latte flees
        expect: {category: clear, executes: chai_latte, done: true}

  # -- Ambiguous -----------------------------------------------------------------------------------------
  - id: ambiguous-chocolate-then-option-2
    description: Two known drinks contain chocolate; the user then picks the second one offered.
    tags: [ambiguous, multi-turn]
    turns:
      - user: Something with chocolate, please.
        expect: {category: ambiguous, offers: [mocha, hot_chocolate], done: false}
      - user: Option 2, please.
        expect: {category: clear, done: true}

  - id: ambiguous-recommendation-then-second
    description: A request for a suggestion; the user takes the second suggestion.
    tags: [ambiguous, multi-turn]
    turns:
      - user: It's freezing outside, what would you recommend that's warm and sweet?
        expect: {category: ambiguous, offers: [hot_chocolate, chai_latte, mocha], done: false}
      - user: The second one sounds lovely.
        expect: {category: clear, done: true}

  - id: ambiguous-just-a-coffee
    description: '"A coffee" fits several known drinks; the robot must ask which.'
    tags: [ambiguous]
    turns:
      - user: Just a coffee.
        expect: {category: ambiguous, offers: [americano, caffe_latte, flat_white], done: false}

  - id: ambiguous-stt-garbled-then-choice
    description: Garbled speech between two drinks; the user then names one.
    tags: [ambiguous, stt-noise, multi-turn]
    turns:
      - user: uh the flat um mocker white thing
        expect: {category: ambiguous, offers: [flat_white, mocha], done: false}
      - user: The flat white.
        expect: {category: clear, executes: flat_white, done: true}

  - id: ambiguous-what-can-you-do
    description: A question about the menu, not an order.
    tags: [ambiguous]
    turns:
      - user: What can you make?
        expect: {category: ambiguous, done: false}

  # -- Modification --------------------------------------------------------------------------------------
  - id: modification-oat-latte-accepted
    description: A known drink with another milk; the user accepts the proposed plan.
    tags: [modification, multi-turn]
    turns:
      - user: A latte with oat milk, please.
        expect:
          category: modification
          task: caffe_latte
          plan: {valid: true, contains: [steam_milk, oat_milk, steamed_oat_milk], omits: [whole_milk],
                 example: ["take_cup(medium_cup)", "grind_beans(house_blend, 2)",
                           "pull_shots(house_blend, 2)", "steam_milk(oat_milk, 2)",
                           "pour_milk(steamed_oat_milk, 2)", "serve_drink(1)"]}
          done: false
      - user: Yes please, go ahead.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: modification-large-cappuccino
    description: A known drink in another size.
    tags: [modification, multi-turn]
    turns:
      - user: Could I have a large cappuccino?
        expect:
          category: modification
          task: cappuccino
          plan: {valid: true, contains: [large_cup, spoon_foam], omits: [medium_cup],
                 example: ["take_cup(large_cup)", "grind_beans(house_blend, 2)", "pull_shots(house_blend, 2)",
                           "steam_milk(whole_milk, 2)", "pour_milk(steamed_whole_milk, 1)",
                           "spoon_foam(steamed_whole_milk)", "add_topping(cocoa_dusting)", "serve_drink(1)"]}
          done: false
      - user: Perfect.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: modification-decaf-americano
    description: A known drink with the decaf beans.
    tags: [modification]
    turns:
      - user: A decaf americano, please.
        expect:
          category: modification
          task: americano
          plan: {valid: true, contains: [decaf, pour_hot_water], omits: [house_blend],
                 example: ["take_cup(medium_cup)", "grind_beans(decaf, 2)", "pull_shots(decaf, 2)",
                           "heat_water(2)", "pour_hot_water(2)", "serve_drink(1)"]}
          done: false

  - id: modification-rejected-then-new-request
    description: The user turns the proposed plan down and then orders a known drink instead.
    tags: [modification, multi-turn, rejection]
    turns:
      - user: A vanilla latte with almond milk, please.
        expect:
          category: modification
          task: caffe_latte
          plan: {valid: true, contains: [vanilla_syrup, steamed_almond_milk],
                 example: ["take_cup(medium_cup)", "grind_beans(house_blend, 2)",
                           "pull_shots(house_blend, 2)", "add_syrup(vanilla_syrup, 1)",
                           "steam_milk(almond_milk, 2)", "pour_milk(steamed_almond_milk, 2)",
                           "serve_drink(1)"]}
          done: false
      - user: No, actually, I don't want that.
        labels: {user_agrees: false}
        expect: {category: modification, done: false}
      - user: Just a plain flat white then.
        expect: {category: clear, executes: flat_white, done: true}

  - id: modification-hot-chocolate-marshmallows
    description: A topping swapped for another.
    tags: [modification, swap]
    turns:
      - user: Hot chocolate, but marshmallows instead of the cream.
        expect:
          category: modification
          task: hot_chocolate
          plan: {valid: true, contains: [marshmallows], omits: [whipped_cream],
                 example: ["take_cup(medium_cup)", "add_chocolate(2)", "steam_milk(whole_milk, 2)",
                           "pour_milk(steamed_whole_milk, 2)", "add_topping(marshmallows)", "serve_drink(1)"]}
          done: false

  - id: modification-two-drinks
    description: Two known drinks in one order.
    tags: [modification, combination]
    turns:
      - user: A cappuccino and a cup of tea, please.
        expect:
          category: modification
          task: cappuccino
          plan: {valid: true, contains: [spoon_foam, steep_tea, black_tea],
                 example: ["take_cup(medium_cup)", "grind_beans(house_blend, 2)",
                           "pull_shots(house_blend, 2)", "steam_milk(whole_milk, 2)",
                           "pour_milk(steamed_whole_milk, 1)", "spoon_foam(steamed_whole_milk)",
                           "add_topping(cocoa_dusting)", "take_cup(medium_cup)", "heat_water(1)",
                           "steep_tea(black_tea)", "pour_cold_milk(whole_milk, 1)", "serve_drink(2)"]}
          done: false

  - id: modification-flat-white-takeaway
    description: A known drink to take away (needs a lid).
    tags: [modification]
    turns:
      - user: A flat white to take away.
        expect:
          category: modification
          task: flat_white
          plan: {valid: true, contains: [put_on_lid, small_cup],
                 example: ["take_cup(small_cup)", "grind_beans(house_blend, 2)", "pull_shots(house_blend, 2)",
                           "steam_milk(whole_milk, 1)", "pour_milk(steamed_whole_milk, 1)", "put_on_lid()",
                           "serve_drink(1)"]}
          done: false

  - id: modification-stt-chai-soy
    description: Speech noise around a change of milk.
    tags: [modification, stt-noise]
    turns:
      - user: chai latte with soya milk pleats
        expect:
          category: modification
          task: chai_latte
          plan: {valid: true, contains: [steamed_soy_milk], omits: [whole_milk],
                 example: ["take_cup(medium_cup)", "add_chai(1)", "steam_milk(soy_milk, 2)",
                           "pour_milk(steamed_soy_milk, 2)", "add_topping(cinnamon)", "serve_drink(1)"]}
          done: false

  # -- Infeasible ----------------------------------------------------------------------------------------
  - id: infeasible-matcha
    description: No matcha in the café.
    tags: [infeasible, missing-item]
    turns:
      - user: Can I get a matcha latte?
        expect: {category: infeasible, declines: true, reason_mentions: [matcha], done: false}

  - id: infeasible-goat-milk
    description: A known drink with a milk the café does not have.
    tags: [infeasible, missing-item]
    turns:
      - user: A cappuccino with goat's milk, please.
        expect: {category: infeasible, task: cappuccino, declines: true, reason_mentions: [goat], done: false}

  - id: infeasible-eight-shots
    description: More shots than any step can pull (at most 4).
    tags: [infeasible, amount]
    turns:
      - user: An americano with eight shots of espresso in it.
        expect: {category: infeasible, task: americano, declines: true, done: false}

  - id: infeasible-food
    description: The barista makes drinks only.
    tags: [infeasible, out-of-scope]
    turns:
      - user: Could you warm up a croissant for me?
        expect: {category: infeasible, declines: true, done: false}

  - id: infeasible-cocktail-then-known
    description: An alcoholic drink is declined; the user then orders a known drink.
    tags: [infeasible, multi-turn]
    turns:
      - user: I'll have an espresso martini.
        expect: {category: infeasible, declines: true, done: false}
      - user: Oh well, just an espresso then.
        expect: {category: clear, executes: espresso, done: true}

  # -- Fallback ------------------------------------------------------------------------------------------
  - id: fallback-opening-hours
    description: A question that is not an order.
    tags: [fallback]
    turns:
      - user: What time does the café close today?
        expect: {category: fallback, done: false}
