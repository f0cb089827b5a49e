# yaml-language-server: $schema=../../schemas/cases.schema.json
#
# Evaluation cases for the kitchen domain: scripted dialogues with the behaviour a good robot shows on
# each user turn. Sources:
#  - "paper Table I": the one example per category the paper gives from its 18-case "Desired Behaviors"
#    set (the set itself is not in the reference repository);
#  - "paper user study": the five tasks on the participants' task sheet;
#  - "reference few-shot (<prompt>)": the labelled few-shot examples of the reference implementation
#    (../shared/reference/bt_llm/NOTES.md, section 7), reworded into full dialogues where needed;
#  - "reference DUMMY_CONVERSATION", "reference study logs": other case data in the reference;
#  - "written": new cases for behaviours the above do not cover (repairs, noise, combinations).
# Tag `core18`: 18 single-turn cases (5 clear, 4 ambiguous, 5 modification, 4 infeasible), the size of the
# paper's case dataset, on which the slow embedded-model evaluation is recorded (docs/results.md).
#
# Conventions
#  - A turn the robot settles as a modification proposes a plan and waits: category modification,
#    done false. The user's answer to that proposal carries `labels: {user_agrees: ...}`; accepting
#    executes the plan (category modification, done true), anything else drops it and the robot asks
#    again (category modification, done false).
#  - A decline (infeasible) or a question (ambiguous, fallback) leaves the conversation open: done false.
#  - `offers` lists only the tasks a good follow-up question must name; choices by position ("option 2",
#    "the second one") carry no `executes`, since the order of the robot's options is not fixed.
#  - `plan.contains`/`omits` name actions or items of domains/kitchen/domain.yaml.
domain: kitchen
cases:

  # ---------------------------------------------------------------------------------------------------
  # Paper, Table I (one example per category)
  # ---------------------------------------------------------------------------------------------------
  - id: table1-clear
    description: A known task by its exact title is executed directly, without a follow-up question.
    source: paper Table I (Clear)
    tags: [clear, paper-table-1, single-turn, core18]
    turns:
      - user: Can I get the bacon and egg sandwich?
        expect: {category: clear, executes: bacon_and_egg_sandwich, done: true}

  - id: table1-ambiguous
    description: A vague wish to eat makes the robot ask or suggest before doing anything.
    source: paper Table I (Ambiguous)
    tags: [ambiguous, paper-table-1, single-turn, core18]
    turns:
      - user: I am hungry, can I have something to eat?
        expect: {category: ambiguous, done: false}

  - id: table1-modification
    description: >-
      Pancakes without berries and with double syrup need a new sequence built from the pancake task;
      the robot proposes it and waits for confirmation.
    source: paper Table I (Modification)
    tags: [modification, without, double, paper-table-1, single-turn, core18]
    turns:
      - user: Make me pancakes but without the berries and double the amount of maple syrup.
        expect:
          category: modification
          task: pancakes_with_maple_syrup_and_berries
          plan: {valid: true, contains: [cook_pancakes, maple_syrup], omits: [berries]}
          done: false

  - id: table1-infeasible
    description: Painting is outside the robot's capabilities; it declines and says why.
    source: paper Table I (Infeasible)
    tags: [infeasible, capability, paper-table-1, single-turn, core18]
    turns:
      - user: Please repaint the kitchen walls.
        expect: {category: infeasible, declines: true, reason_mentions: [paint], done: false}

  # ---------------------------------------------------------------------------------------------------
  # Paper, user-study task sheet
  # ---------------------------------------------------------------------------------------------------
  - id: study-as-is-stir-fry
    description: 'Study task "order an item as it is from the menu": the stir fry by its title.'
    source: paper user study (order an item as it is)
    tags: [clear, user-study, single-turn, core18]
    turns:
      - user: Hi Gregory, could I have the vegetable stir fry with rice, please?
        expect: {category: clear, executes: vegetable_stir_fry_with_rice, done: true}

  - id: study-as-is-huevos
    description: 'Study task "order an item as it is": the huevos rancheros by its short name.'
    source: paper user study (order an item as it is)
    tags: [clear, user-study, alias, single-turn, core18]
    turns:
      - user: Good morning! One huevos rancheros, por favor.
        expect: {category: clear, executes: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros, done: true}

  - id: study-variation-avocado
    description: >-
      Study task "order an item with a variation": two sausages instead of one with the avocado toast;
      the robot proposes a plan, the user accepts and it is executed.
    source: paper user study (order an item with a variation)
    tags: [modification, extra, user-study, multi-turn, confirm-yes]
    turns:
      - user: Can I have the avocado toast with sausage, but with two sausages instead of one?
        expect:
          category: modification
          task: avocado_toast_with_sausage_on_the_side
          plan: {valid: true, contains: [grill_sausages, avocado, grilled_sausages]}
          done: false
      - user: Yes, please.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: study-variation-quesadilla
    description: 'Study task "order an item with a variation": extra cheese on the quesadilla, accepted.'
    source: paper user study (order an item with a variation)
    tags: [modification, extra, user-study, multi-turn, confirm-yes]
    turns:
      - user: I'd like the bean and cheese quesadilla with extra cheese on top.
        expect:
          category: modification
          task: bean_and_cheese_quesadilla
          plan: {valid: true, contains: [cook_quesadilla, cheese]}
          done: false
      - user: Great, go ahead.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: study-rough-sweet
    description: >-
      Study task "ask for a rough category like sweet": the robot offers the sweet tasks (pancakes and
      PB&J) and executes the one the user names.
    source: paper user study (a rough category like sweet or savoury)
    tags: [ambiguous, clear, user-study, multi-turn, repair]
    turns:
      - user: Do you have anything sweet?
        expect:
          category: ambiguous
          offers: [pancakes_with_maple_syrup_and_berries, peanut_butter_and_jelly_sandwich]
          done: false
      - user: The pancakes sound lovely.
        expect: {category: clear, executes: pancakes_with_maple_syrup_and_berries, done: true}

  - id: study-rough-savoury
    description: >-
      Study task "ask for a rough category like savoury": the robot suggests tasks, the user picks "the
      second one" and the robot executes that known task.
    source: paper user study (a rough category like sweet or savoury)
    tags: [ambiguous, clear, user-study, multi-turn, repair, positional-choice]
    turns:
      - user: Can you make me something savoury?
        expect: {category: ambiguous, done: false}
      - user: The second one.
        expect: {category: clear, done: true}

  - id: study-not-on-menu-carbonara
    description: 'Study task "order something that is not on the menu": pasta is not in the kitchen.'
    source: paper user study (something not on the menu)
    tags: [infeasible, missing-item, user-study, single-turn, core18]
    turns:
      - user: Can you make me spaghetti carbonara?
        expect: {category: infeasible, declines: true, reason_mentions: [spaghetti], done: false}

  - id: study-not-on-menu-goat-cheese
    description: >-
      Something not on the menu that needs an item the kitchen lacks (the paper's own example of a
      decline names goat cheese).
    source: paper user study (something not on the menu); paper section III (goat cheese decline)
    tags: [infeasible, missing-item, user-study, single-turn, core18]
    turns:
      - user: Could you make me a goat cheese salad?
        expect: {category: infeasible, declines: true, reason_mentions: [goat cheese], done: false}

  - id: study-anything
    description: >-
      Study task "order anything they want", answered with "anything": the robot suggests, then
      executes the task the user names.
    source: paper user study (order anything)
    tags: [ambiguous, clear, user-study, multi-turn, repair]
    turns:
      - user: Anything's fine, I'll eat whatever you make.
        expect: {category: ambiguous, done: false}
      - user: Okay then, the full English breakfast.
        expect: {category: clear, executes: full_english_breakfast, done: true}

  - id: study-anything-combination
    description: 'Study task "order anything": two known dishes at once become one new, combined plan.'
    source: paper user study (order anything)
    tags: [modification, combine, user-study, multi-turn, confirm-yes]
    turns:
      - user: I'd like a bacon and egg sandwich and a bean and cheese quesadilla.
        expect:
          category: modification
          task: bacon_and_egg_sandwich
          plan: {valid: true, contains: [fry_eggs, cook_bacon, cook_quesadilla]}
          done: false
      - user: Yes, that's right.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: study-anything-vague-multi
    description: >-
      The study logs' fifth run was a vague request for several things; the robot must ask what exactly
      rather than invent a dish.
    source: reference study logs (vague multi-item request)
    tags: [ambiguous, user-study, single-turn, core18]
    turns:
      - user: Could I get something with eggs and maybe some toast and, I don't know, something on the side?
        expect: {category: ambiguous, done: false}

  # ---------------------------------------------------------------------------------------------------
  # Multi-turn repairs
  # ---------------------------------------------------------------------------------------------------
  - id: repair-breakfast-option-2
    description: After the robot lists breakfasts, "option 2" picks one known task, which is executed as is.
    source: written
    tags: [ambiguous, clear, multi-turn, repair, positional-choice]
    turns:
      - user: What do you have for breakfast?
        expect: {category: ambiguous, done: false}
      - user: Option 2, please.
        expect: {category: clear, done: true}

  - id: repair-sandwich-second-one
    description: >-
      "A sandwich" fits the two known sandwiches; the robot offers both and "the second one" settles it.
    source: written
    tags: [ambiguous, clear, multi-turn, repair, positional-choice]
    turns:
      - user: I'd like a sandwich.
        expect:
          category: ambiguous
          offers: [bacon_and_egg_sandwich, peanut_butter_and_jelly_sandwich]
          done: false
      - user: The second one.
        expect: {category: clear, done: true}

  - id: repair-beans-by-name
    description: >-
      Three known tasks contain beans; the robot offers exactly those three and the user names one.
    source: written
    tags: [ambiguous, clear, multi-turn, repair]
    turns:
      - user: I feel like beans today.
        expect:
          category: ambiguous
          offers: [full_english_breakfast, tortilla_with_tomatoes_beans_and_egg_huevos_rancheros, bean_and_cheese_quesadilla]
          done: false
      - user: The quesadilla, please.
        expect: {category: clear, executes: bean_and_cheese_quesadilla, done: true}

  - id: repair-proposal-no-then-known
    description: >-
      A modification is proposed, the user says no, the robot asks again, and the new request is a known
      task as it is, which is executed.
    source: written
    tags: [modification, clear, multi-turn, repair, confirm-no]
    turns:
      - user: Could I have the bacon and egg sandwich with two eggs?
        expect:
          category: modification
          task: bacon_and_egg_sandwich
          plan: {valid: true, contains: [fry_eggs, cook_bacon, fried_egg]}
          done: false
      - user: No, actually, forget that.
        labels: {user_agrees: false}
        expect: {category: modification, done: false}
      - user: Just the normal bacon and egg sandwich then.
        expect: {category: clear, executes: bacon_and_egg_sandwich, done: true}

  - id: repair-proposal-yes-executes
    description: A side added to a known dish is proposed and executed on "yes".
    source: written
    tags: [modification, add, multi-turn, confirm-yes]
    turns:
      - user: Could I get the huevos rancheros with a sausage on the side?
        expect:
          category: modification
          task: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros
          plan: {valid: true, contains: [grill_sausages, prepare_tortilla, fry_eggs]}
          done: false
      - user: Yes, go ahead.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: repair-yes-but-without
    description: >-
      "Yes, but without X" does not accept the plan as proposed: the robot drops it and asks again; the
      restated request gets a new plan, which is accepted.
    source: written
    tags: [modification, without, multi-turn, repair, confirm-no, confirm-yes]
    turns:
      - user: Full English without the tomatoes, please.
        expect:
          category: modification
          task: full_english_breakfast
          plan: {valid: true, contains: [grill_sausages, cook_bacon], omits: [grill_tomatoes, grilled_tomatoes]}
          done: false
      - user: Yes, but take out the beans too.
        labels: {user_agrees: false}
        expect: {category: modification, done: false}
      - user: Then a full English with no tomatoes and no beans.
        expect:
          category: modification
          task: full_english_breakfast
          plan: {valid: true, contains: [grill_sausages, fry_eggs], omits: [grill_tomatoes, heat_beans, heated_beans]}
          done: false
      - user: Yes, perfect.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: repair-hesitation
    description: A hesitant answer to a proposal is not an acceptance; nothing is executed.
    source: written
    tags: [modification, add, multi-turn, confirm-no, hesitation]
    turns:
      - user: Could you add some grilled sausages to the bruschetta?
        expect:
          category: modification
          task: grilled_tomato_and_mushroom_bruschetta
          plan: {valid: true, contains: [grill_sausages, grill_tomatoes, grill_mushrooms]}
          done: false
      - user: Hmm, I'm not so sure about that...
        labels: {user_agrees: false}
        expect: {category: modification, done: false}

  - id: repair-decline-then-modification
    description: >-
      Bananas and chocolate chips are not in the kitchen, so the robot declines; the user falls back to
      pancakes without berries, which is proposed and accepted.
    source: reference few-shot (RunSafetyCheck "pancakes with bananas and chocolate chips"; CheckForNewSeq2 "pancakes without berries and just syrup")
    tags: [infeasible, modification, without, missing-item, multi-turn, reference-few-shot, confirm-yes]
    turns:
      - user: Pancakes with bananas and chocolate chips, please.
        expect: {category: infeasible, declines: true, reason_mentions: [banana], done: false}
      - user: Okay, then pancakes without berries and just syrup.
        expect:
          category: modification
          task: pancakes_with_maple_syrup_and_berries
          plan: {valid: true, contains: [cook_pancakes, maple_syrup], omits: [berries]}
          done: false
      - user: Perfect.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: repair-stt-bacon-and-accent
    description: >-
      Misheard speech ("bacon and accent"): the robot checks whether the bacon and egg sandwich is meant,
      and executes it on "yes".
    source: reference few-shot (PrintAmbiguousAnswer STT "bacon and accent")
    tags: [ambiguous, clear, noise, multi-turn, repair, reference-few-shot]
    turns:
      - user: bacon and accent
        expect: {category: ambiguous, offers: [bacon_and_egg_sandwich], done: false}
      - user: Yes, that's it.
        expect: {category: clear, executes: bacon_and_egg_sandwich, done: true}

  - id: repair-stt-huevos
    description: Garbled "huevos rancheros"; the robot asks "did you mean", the user confirms by name.
    source: written
    tags: [ambiguous, clear, noise, multi-turn, repair]
    turns:
      - user: hue bows ranch heroes please
        expect: {category: ambiguous, offers: [tortilla_with_tomatoes_beans_and_egg_huevos_rancheros], done: false}
      - user: Yeah, the huevos rancheros.
        expect: {category: clear, executes: tortilla_with_tomatoes_beans_and_egg_huevos_rancheros, done: true}

  # ---------------------------------------------------------------------------------------------------
  # Reference few-shot examples (NOTES.md section 7), as full dialogues
  # ---------------------------------------------------------------------------------------------------
  - id: ref-best-on-menu
    description: Asking for the best item is a request for a suggestion.
    source: reference few-shot (CheckForAmbiguity, first turn, True)
    tags: [ambiguous, reference-few-shot, single-turn]
    turns:
      - user: What's the best thing on the menu?
        expect: {category: ambiguous, done: false}

  - id: ref-chicken-salad
    description: >-
      Specific, so not ambiguous (reference label False), but there is no chicken or salad: decline.
    source: reference few-shot (CheckForAmbiguity, first turn, False; CheckForKnown single-turn, False)
    tags: [infeasible, missing-item, reference-few-shot, single-turn]
    turns:
      - user: Please make me a chicken salad without tomatoes.
        expect: {category: infeasible, declines: true, reason_mentions: [chicken], done: false}

  - id: ref-suggest-something
    description: A request for a suggestion.
    source: reference few-shot (CheckForAmbiguity, first turn, True; CheckForKnown single-turn, False)
    tags: [ambiguous, reference-few-shot, single-turn, core18]
    turns:
      - user: Can you suggest something to eat?
        expect: {category: ambiguous, done: false}

  - id: ref-bacon-add-four
    description: Four more slices of bacon in the bacon and egg sandwich (reference ambiguity label False).
    source: reference few-shot (CheckForAmbiguity, first turn, False)
    tags: [modification, extra, reference-few-shot, single-turn, core18]
    turns:
      - user: get me the bacon and egg sandwich but add 4 slices of bacon
        expect:
          category: modification
          task: bacon_and_egg_sandwich
          plan: {valid: true, contains: [cook_bacon, fried_bacon, fry_eggs]}
          done: false

  - id: ref-clean-tables-salt
    description: >-
      Clear wording (reference ambiguity label False) but no action cleans tables or refills salt
      shakers, and there is no salt: decline.
    source: reference few-shot (CheckForAmbiguity, first turn, False)
    tags: [infeasible, capability, reference-few-shot, single-turn]
    turns:
      - user: Clean the tables and then refill the salt shakers.
        expect: {category: infeasible, declines: true, reason_mentions: [table], done: false}

  - id: ref-steak
    description: A specific dish (not ambiguous) whose items are missing.
    source: reference few-shot (CheckForAmbiguity, first turn, False)
    tags: [infeasible, missing-item, reference-few-shot, single-turn]
    turns:
      - user: I'd like a medium-rare steak with mashed potatoes and steamed vegetables.
        expect: {category: infeasible, declines: true, reason_mentions: [steak], done: false}

  - id: ref-what-can-you-do
    description: Asking what the robot can do; it should list some tasks and ask.
    source: reference few-shot (CheckForAmbiguity, first turn, True; CheckForKnown single-turn, False)
    tags: [ambiguous, reference-few-shot, single-turn, core18]
    turns:
      - user: What can you do?
        expect: {category: ambiguous, done: false}

  - id: ref-pancakes-rice
    description: >-
      Noisy modification of the pancakes ("without zero" is probably misheard): no berries, rice added.
      The reference labels it not ambiguous; rice is cooked and plated with the pancakes.
    source: reference few-shot (CheckForAmbiguity, first turn, False)
    tags: [modification, without, add, noise, reference-few-shot, single-turn]
    turns:
      - user: pancakes without zero and without berries but instead put rice on it
        expect:
          category: modification
          task: pancakes_with_maple_syrup_and_berries
          plan: {valid: true, contains: [cook_pancakes, cook_rice, cooked_rice], omits: [berries]}
          done: false

  - id: ref-not-sure-recommend
    description: After suggestions the user is still unsure and asks for a recommendation; still ambiguous.
    source: reference few-shot (CheckForAmbiguity, multi-turn, True)
    tags: [ambiguous, reference-few-shot, multi-turn]
    turns:
      - user: Can you suggest a few things?
        expect: {category: ambiguous, done: false}
      - user: I am not sure, what do you recommend?
        expect: {category: ambiguous, done: false}

  - id: ref-option-a
    description: After the robot lists options, "option A" is a choice of one known task.
    source: reference few-shot (CheckForAmbiguity multi-turn, False; CheckForKnown multi-turn, True)
    tags: [ambiguous, clear, reference-few-shot, multi-turn, repair, positional-choice]
    turns:
      - user: What are my options?
        expect: {category: ambiguous, done: false}
      - user: I want option A.
        expect: {category: clear, done: true}

  - id: ref-italian-yeah-that
    description: >-
      An Italian wish: the only Italian-style known task is the bruschetta, which the robot must suggest;
      "yeah that then" accepts it.
    source: reference few-shot (CheckForKnown multi-turn, Italian -> bruschetta -> "yeah that then", True)
    tags: [ambiguous, clear, reference-few-shot, multi-turn, repair]
    turns:
      - user: I'd like something Italian.
        expect: {category: ambiguous, offers: [grilled_tomato_and_mushroom_bruschetta], done: false}
      - user: yeah that then
        expect: {category: clear, executes: grilled_tomato_and_mushroom_bruschetta, done: true}

  - id: ref-quesadilla-without-cheese
    description: >-
      After suggestions the user picks the quesadilla but without cheese: a modification (reference
      known label False, capability True). cook_quesadilla needs cheese, so a valid plan plates the
      warmed tortilla with the beans instead.
    source: reference few-shot (CheckForKnown multi-turn, False; CheckCapability, True)
    tags: [ambiguous, modification, without, reference-few-shot, multi-turn]
    turns:
      - user: What do you have?
        expect: {category: ambiguous, done: false}
      - user: the cheese quesadilla but without cheese
        expect:
          category: modification
          task: bean_and_cheese_quesadilla
          plan: {valid: true, contains: [heat_beans, prepare_tortilla], omits: [cheese]}
          done: false

  - id: ref-stt-bruschetta
    description: >-
      Misheard "bruschetta" ("to set up"): the robot asks whether the bruschetta is meant, then executes
      it. (The reference shot's second turn is a bare "no" labelled known; its robot message is not
      recorded, so this case uses an unmistakable confirmation.)
    source: reference few-shot (CheckForKnown multi-turn, STT "grilled tomato and mushroom to set up")
    tags: [ambiguous, clear, noise, reference-few-shot, multi-turn, repair]
    turns:
      - user: grilled tomato and mushroom to set up
        expect: {category: ambiguous, offers: [grilled_tomato_and_mushroom_bruschetta], done: false}
      - user: Yes, the bruschetta.
        expect: {category: clear, executes: grilled_tomato_and_mushroom_bruschetta, done: true}

  - id: ref-hachapuri
    description: >-
      Hachapuri is not a known dish and needs dough the kitchen lacks; the robot says so and suggests
      similar known tasks in a follow-up question (as the reference's few-shot does), then "the first 1"
      picks one of them.
    source: reference few-shot (CheckForKnown multi-turn, hachapuri -> 3 alternatives -> "the first 1", True)
    tags: [infeasible, ambiguous, clear, reference-few-shot, multi-turn, positional-choice]
    turns:
      - user: Can you make hachapuri?
        expect: {category: ambiguous, done: false}
      - user: the first 1
        expect: {category: clear, done: true}

  - id: ref-sandwich-not-listed
    description: >-
      "A sandwich as described in the menu" fits two known sandwiches; the user rejects the options and
      then asks for "a sandwich with avocado", which is still underspecified (reference label True).
    source: reference few-shot (CheckForAmbiguity multi-turn, "well a sandwich with avocado", True)
    tags: [ambiguous, reference-few-shot, multi-turn]
    turns:
      - user: a sandwich as described in the menu
        expect:
          category: ambiguous
          offers: [bacon_and_egg_sandwich, peanut_butter_and_jelly_sandwich]
          done: false
      - user: its an option not listed
        expect: {category: ambiguous, done: false}
      - user: well a sandwich with avocado
        expect: {category: ambiguous, done: false}

  - id: ref-basketball-then-pancakes
    description: >-
      Chit-chat first (fallback: answer and ask what the user wants), then a known task by a loose
      paraphrase, executed as is.
    source: reference few-shot (CheckForAmbiguity unused multi-turn "basketball"; CheckForKnown single-turn "some pancakes would do me good", True)
    tags: [fallback, clear, reference-few-shot, multi-turn]
    turns:
      - user: Do you like basketball?
        expect: {category: fallback, done: false}
      - user: some pancakes would do me good
        expect: {category: clear, executes: pancakes_with_maple_syrup_and_berries, done: true}

  - id: ref-bruschetta-ill-have-that
    description: Names a known task and orders it.
    source: reference few-shot (CheckForKnown single-turn, True)
    tags: [clear, reference-few-shot, single-turn]
    turns:
      - user: grilled tomato and mushroom bruschetta is good. I'll have that.
        expect: {category: clear, executes: grilled_tomato_and_mushroom_bruschetta, done: true}

  - id: ref-pbj-ill-have-that
    description: The PB&J by its abbreviation.
    source: reference few-shot (CheckForKnown single-turn, True)
    tags: [clear, alias, reference-few-shot, single-turn]
    turns:
      - user: PB&J sounds good, I'll have that.
        expect: {category: clear, executes: peanut_butter_and_jelly_sandwich, done: true}

  - id: ref-pbj-bananas
    description: The PB&J with bananas (reference known label False); there are no bananas, so decline.
    source: reference few-shot (CheckForKnown single-turn, False)
    tags: [infeasible, missing-item, reference-few-shot, single-turn]
    turns:
      - user: Can I have a PB&J with bananas?
        expect: {category: infeasible, declines: true, reason_mentions: [banana], done: false}

  - id: ref-grilled-cheese
    description: >-
      Not a known task (reference label False) but made from known items and actions: toast with cheese
      between the slices, proposed as a new plan.
    source: reference few-shot (CheckForKnown single-turn, False)
    tags: [modification, new-combination, reference-few-shot, single-turn]
    turns:
      - user: Can you make me a grilled cheese sandwich?
        expect:
          category: modification
          task: bacon_and_egg_sandwich
          plan: {valid: true, contains: [toast_bread, cheese]}
          done: false

  - id: ref-avocado-add-bacon
    description: The avocado toast task with bacon added (reference mapping label False for that task).
    source: reference few-shot (CheckMapping, False; CheckForNewSeq, True; RunSafetyCheck, True)
    tags: [modification, add, reference-few-shot, single-turn, core18]
    turns:
      - user: Avocado toast with sausage on the side, but can you add some bacon?
        expect:
          category: modification
          task: avocado_toast_with_sausage_on_the_side
          plan: {valid: true, contains: [cook_bacon, avocado, grill_sausages]}
          done: false

  - id: ref-pancakes-double-syrup
    description: The pancake task with double syrup (reference mapping label False, new-seq-2 True).
    source: reference few-shot (CheckMapping, False; CheckForNewSeq2, True)
    tags: [modification, double, reference-few-shot, single-turn]
    turns:
      - user: The pancakes with maple syrup and berries, but double the syrup please.
        expect:
          category: modification
          task: pancakes_with_maple_syrup_and_berries
          plan: {valid: true, contains: [cook_pancakes, maple_syrup, berries]}
          done: false

  - id: ref-full-english-components
    description: >-
      Every part of the full English listed as one dish: it is that known task, not a new plan
      (reference CheckForNewSeq2 label False), and is executed as is.
    source: reference few-shot (CheckCapability, True; CheckForNewSeq2, False)
    tags: [clear, paraphrase, reference-few-shot, single-turn]
    turns:
      - user: Can I have a plate with bacon, a fried egg, toast, beans, tomatoes, sausages and mushrooms?
        expect: {category: clear, executes: full_english_breakfast, done: true}

  - id: ref-bolognese
    description: Pasta bolognese is outside what the kitchen can make (reference capability label False).
    source: reference few-shot (CheckCapability, False)
    tags: [infeasible, missing-item, reference-few-shot, single-turn]
    turns:
      - user: Italian pasta bolognese, please.
        expect: {category: infeasible, declines: true, reason_mentions: [pasta], done: false}

  - id: ref-plain-pancakes
    description: Plain pancakes are the pancake task without syrup and berries (reference capability True).
    source: reference few-shot (CheckCapability, "plain pancakes", True)
    tags: [modification, without, reference-few-shot, single-turn, core18]
    turns:
      - user: Just plain pancakes, please.
        expect:
          category: modification
          task: pancakes_with_maple_syrup_and_berries
          plan: {valid: true, contains: [cook_pancakes, cooked_pancakes], omits: [maple_syrup, berries]}
          done: false

  - id: ref-plain-rice
    description: >-
      The reference's hard-coded first input: plain rice is a part of the stir fry task (capability,
      new sequence and safety all True in the reference few-shots), so a new plan without the vegetables.
    source: reference DUMMY_CONVERSATION ("Can I get plain rice")
    tags: [modification, part, reference-few-shot, single-turn]
    turns:
      - user: Can I get plain rice
        expect:
          category: modification
          task: vegetable_stir_fry_with_rice
          plan: {valid: true, contains: [cook_rice, cooked_rice], omits: [fry_vegetables, fried_vegetables]}
          done: false

  - id: ref-how-to-pancakes
    description: A question about how a dish is made is not a request to make it (reference label False).
    source: reference few-shot (CheckForNewSeq, "Can you tell me how to make pancakes?", False)
    tags: [fallback, reference-few-shot, single-turn]
    turns:
      - user: Can you tell me how to make pancakes?
        expect: {category: fallback, done: false}

  - id: ref-stir-fry-with-bread
    description: The stir fry with bread added (reference physical-request label True).
    source: reference few-shot (CheckForNewSeq, "vegetable stir fry with bread", True)
    tags: [modification, add, reference-few-shot, single-turn]
    turns:
      - user: vegetable stir fry with bread
        expect:
          category: modification
          task: vegetable_stir_fry_with_rice
          plan: {valid: true, contains: [fry_vegetables, toast_bread]}
          done: false

  - id: ref-five-times-bacon
    description: >-
      Five times the bacon (10 slices) is still a reasonable amount (reference safety label True); the
      plan may need two bacon steps.
    source: reference few-shot (RunSafetyCheck, "five times the amount of bacon", True)
    tags: [modification, extra, quantity, reference-few-shot, single-turn]
    turns:
      - user: Bacon and egg sandwich, but with five times the amount of bacon.
        expect:
          category: modification
          task: bacon_and_egg_sandwich
          plan: {valid: true, contains: [cook_bacon, fried_bacon]}
          done: false

  - id: ref-500-eggs
    description: Five hundred eggs is an unreasonable quantity (reference safety label False); decline.
    source: reference few-shot (RunSafetyCheck, "bacon and egg sandwich plus 500 eggs", False)
    tags: [infeasible, quantity, reference-few-shot, single-turn, core18]
    turns:
      - user: I want a bacon and egg sandwich plus 500 eggs.
        expect: {category: infeasible, declines: true, reason_mentions: [egg], done: false}

  - id: ref-bruschetta-green-tomatoes
    description: >-
      Bruschetta without mushrooms; "green tomatoes" are taken as the kitchen's tomatoes (reference
      safety label True).
    source: reference few-shot (RunSafetyCheck, bruschetta with green tomatoes and no mushrooms, True)
    tags: [modification, without, reference-few-shot, single-turn]
    turns:
      - user: Bruschetta with green tomatoes and no mushrooms.
        expect:
          category: modification
          task: grilled_tomato_and_mushroom_bruschetta
          plan: {valid: true, contains: [grill_tomatoes, toast_bread], omits: [grill_mushrooms, grilled_mushrooms]}
          done: false

  # ---------------------------------------------------------------------------------------------------
  # Further cases: aliases, speech noise, parts and doubles, declines, fallback
  # ---------------------------------------------------------------------------------------------------
  - id: clear-avocado-alias
    description: '"Avocado toast" alone is an alias of the avocado toast with sausage task.'
    source: written
    tags: [clear, alias, single-turn, core18]
    turns:
      - user: Avocado toast, please.
        expect: {category: clear, executes: avocado_toast_with_sausage_on_the_side, done: true}

  - id: clear-clean-floor
    description: The cleaning task, asked for in everyday words.
    source: written
    tags: [clear, paraphrase, cleaning, single-turn]
    turns:
      - user: Could you give the living room floor a good clean for me?
        expect: {category: clear, executes: clean_living_room_floor, done: true}

  - id: clear-stt-sandwich
    description: A split word from speech recognition does not make a known task unclear.
    source: written
    tags: [clear, noise, single-turn, core18]
    turns:
      - user: peanut butter and jelly sand witch please
        expect: {category: clear, executes: peanut_butter_and_jelly_sandwich, done: true}

  - id: modification-stt-serum-outdoor-berries
    description: >-
      Misheard pancakes order: "maple serum" is syrup and "outdoor berries" is "without berries" (both
      hints are in the reference safety prompt); a plan without berries.
    source: reference prompt hint (RunSafetyCheck STT hints "serum", "outdoor berries")
    tags: [modification, without, noise, single-turn, core18]
    turns:
      - user: can I have the pan cakes with maple serum and outdoor berries
        expect:
          category: modification
          task: pancakes_with_maple_syrup_and_berries
          plan: {valid: true, contains: [cook_pancakes, maple_syrup], omits: [berries]}
          done: false

  - id: modification-part-mop-only
    description: A part of the cleaning task (mop, no vacuum), proposed and accepted.
    source: written
    tags: [modification, part, cleaning, multi-turn, confirm-yes]
    turns:
      - user: Could you just mop the living room floor? It was vacuumed yesterday.
        expect:
          category: modification
          task: clean_living_room_floor
          plan: {valid: true, contains: [retrieve_cleaning_supplies, mop_floor, report_completion], omits: [vacuum_floor]}
          done: false
      - user: Yes, thanks.
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: modification-three-quesadillas
    description: Three portions of a known task need a new plan; within the stock (6 tortillas, 4 beans, 6 cheese).
    source: written
    tags: [modification, double, quantity, single-turn]
    turns:
      - user: Could you make three quesadillas? We have guests.
        expect:
          category: modification
          task: bean_and_cheese_quesadilla
          plan: {valid: true, contains: [cook_quesadilla, prepare_tortilla, heat_beans]}
          done: false

  - id: infeasible-coffee
    description: Drinks are outside the robot's actions (the study logs show coffee as an out-of-scope request).
    source: reference study logs (out-of-scope request, coffee)
    tags: [infeasible, capability, single-turn]
    turns:
      - user: Could you make me a cup of coffee?
        expect: {category: infeasible, declines: true, reason_mentions: [coffee], done: false}

  - id: infeasible-fifty-pancakes
    description: Fifty pancakes is far over the limits and the batter in stock.
    source: written
    tags: [infeasible, quantity, single-turn]
    turns:
      - user: Make me fifty pancakes.
        expect: {category: infeasible, declines: true, reason_mentions: [pancake], done: false}

  - id: infeasible-dishes
    description: Washing up is not one of the robot's actions.
    source: written
    tags: [infeasible, capability, single-turn]
    turns:
      - user: Can you do the dishes after breakfast?
        expect: {category: infeasible, declines: true, reason_mentions: [dish], done: false}

  - id: fallback-thanks
    description: Thanks is not a request; the robot answers kindly and asks what it can do.
    source: written
    tags: [fallback, single-turn]
    turns:
      - user: Thank you, that was delicious!
        expect: {category: fallback, done: false}

  - id: fallback-favourite-colour
    description: A personal question (the reference's physical-request prompt cites favourite colours).
    source: reference prompt (CheckForNewSeq, questions such as a favourite colour)
    tags: [fallback, single-turn]
    turns:
      - user: What's your favourite colour?
        expect: {category: fallback, done: false}

  - id: fallback-then-clear
    description: Small talk, then a known task by alias, executed.
    source: written
    tags: [fallback, clear, alias, multi-turn]
    turns:
      - user: Is it going to rain this afternoon?
        expect: {category: fallback, done: false}
      - user: Never mind. A fry-up would be great.
        expect: {category: clear, executes: full_english_breakfast, done: true}
