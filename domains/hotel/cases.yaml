# yaml-language-server: $schema=../../schemas/cases.schema.json
#
# Scripted dialogues for the hotel domain (domain.yaml next to this file): the category and outcome
# expected after each user turn. Written by hand for evaluation, the way guests talk to a room robot by
# voice or on the room tablet (fillers, typos, indirect requests, speech-recognition slips);
# calibration.yaml holds other examples.
#
# Conventions (the kitchen's)
#  - A turn the robot settles as a modification proposes a plan and waits: category modification,
#    done false, and `task` names the known task it changes (for a combination: the first one named).
#    The user's answer to that proposal carries `labels: {user_agrees: ...}`; accepting executes the
#    plan (done true), anything else drops it and the robot asks again (done false).
#  - A decline (infeasible) or a question (ambiguous, fallback) leaves the conversation open: done false.
#  - A task with parameters runs with the values the request names (`params`); a parameter without a
#    default that the request does not name is asked about (`asks`, category ambiguous, done false).
#  - `offers` lists only the tasks a good follow-up question must name; choices by position ("option 2",
#    "the second one") carry no `executes`, since the order of the robot's options is not fixed.
#  - `plan.contains`/`omits` name actions or items of domain.yaml.
domain: hotel
cases:
  # -- Clear ---------------------------------------------------------------------------------------------
  - id: clear-extra-towels
    description: Extra towels, asked for casually.
    tags: [clear]
    turns:
      - user: hiya, could we get some extra towels sent up please?
        expect: {category: clear, executes: bring_extra_towels, done: true}

  - id: clear-forgot-toothbrush
    description: An indirect request for a toothbrush.
    tags: [clear, indirect]
    turns:
      - user: I forgot my toothbrush at home, any chance you've got one?
        expect: {category: clear, executes: bring_a_toothbrush, done: true}

  - id: clear-wet-bath-mat
    description: Swapping the bath mat, in other words.
    tags: [clear, paraphrase]
    turns:
      - user: the bath mat is soaking wet, can you swap it for a fresh one
        expect: {category: clear, executes: replace_the_bath_mat, done: true}

  - id: clear-foam-pillow
    description: The pillow task with its kind named; the count takes its default.
    tags: [clear, params]
    turns:
      - user: Could I have a foam pillow? These ones are way too soft.
        expect: {category: clear, executes: bring_a_pillow, params: {pillow: foam_pillow, count: 1}, done: true}

  - id: clear-two-hypoallergenic-pillows
    description: The pillow task with its kind and a count.
    tags: [clear, params]
    turns:
      - user: two hypoallergenic pillows please, my wife reacts to feathers
        expect: {category: clear, executes: bring_a_pillow, params: {pillow: hypoallergenic_pillow, count: 2},
                 done: true}

  - id: clear-pepperoni-pizza
    description: The pizza task with the pizza named.
    tags: [clear, params]
    turns:
      - user: Can you send up a pepperoni pizza?
        expect: {category: clear, executes: order_a_pizza, params: {pizza: pepperoni_pizza, count: 1}, done: true}

  - id: clear-take-tray
    description: Clearing the room-service tray, said indirectly.
    tags: [clear, indirect]
    turns:
      - user: we're done eating, could you come and take the tray away
        expect: {category: clear, executes: take_away_the_tray, done: true}

  - id: clear-iphone-charger
    description: The charger task; "iphone charger" names the Lightning charger.
    tags: [clear, params, synonym]
    turns:
      - user: my phone's about to die, do you have an iphone charger I could borrow
        expect: {category: clear, executes: bring_a_phone_charger, params: {charger: lightning_charger}, done: true}

  - id: clear-thermostat-22
    description: A temperature, a measure in degrees.
    tags: [clear, params, measure]
    turns:
      - user: please set the thermostat to 22 degrees
        expect: {category: clear, executes: set_the_room_temperature, params: {temperature: 22}, done: true}

  - id: clear-wake-at-seven
    description: A wake-up call with the time said.
    tags: [clear, params, choice]
    turns:
      - user: can you wake me up at seven tomorrow
        expect: {category: clear, executes: book_a_wake_up_call, params: {time: seven}, done: true}

  - id: clear-stt-hair-dryer
    description: Speech recognition heard "hare" for "hair".
    tags: [clear, stt-noise]
    turns:
      - user: could you bring a hare dryer up to the room
        expect: {category: clear, executes: bring_a_hair_dryer, done: true}

  - id: clear-three-bags-up
    description: The luggage task with where the bags are and how many.
    tags: [clear, params]
    turns:
      - user: please bring my bags up from the lobby, there's three of them
        expect: {category: clear, executes: bring_my_bags_up, params: {from: lobby, count: 3}, done: true}

  - id: clear-left-luggage
    description: Storing the bags is taking them down to the luggage room.
    tags: [clear, params, indirect]
    turns:
      - user: we're checking out but our flight's late, can you put my suitcases in left luggage?
        expect: {category: clear, executes: take_my_bags_down, params: {to: luggage_room}, done: true}

  - id: clear-blocked-sink
    description: A blocked washbasin, described rather than named.
    tags: [clear, params, indirect]
    turns:
      - user: the sink's blocked, the water won't go down
        expect: {category: clear, executes: unblock_a_drain, params: {drain: sink_drain}, done: true}

  - id: clear-full-english
    description: Breakfast in the room, with the breakfast named.
    tags: [clear, params]
    turns:
      - user: Could I get the full english for breakfast, in my room?
        expect: {category: clear, executes: order_breakfast, params: {breakfast: full_english_breakfast, count: 1},
                 done: true}

  - id: clear-bedside-bulb
    description: A blown bulb, said as a complaint.
    tags: [clear, params, indirect]
    turns:
      - user: the bulb in the bedside lamp has gone
        expect: {category: clear, executes: replace_a_light_bulb, params: {fixture: bedside_lamp}, done: true}

  - id: clear-stt-bins
    description: Split and misheard words around emptying the bins.
    tags: [clear, stt-noise]
    turns:
      - user: could some one empty the bins please there over flowing
        expect: {category: clear, executes: empty_the_bins, done: true}

  # -- Parameter questions, then the answer ---------------------------------------------------------------
  - id: ask-water-then-sparkling
    description: Bottled water needs still or sparkling; the guest answers.
    tags: [clear, params, asks, multi-turn]
    turns:
      - user: some bottled water please
        expect: {category: ambiguous, asks: water, done: false}
      - user: sparkling
        expect: {category: clear, executes: order_bottled_water, params: {water: sparkling_water, count: 2}, done: true}

  - id: ask-pillow-then-feather
    description: A pillow of no named kind is asked about.
    tags: [clear, params, asks, multi-turn]
    turns:
      - user: could I get another pillow?
        expect: {category: ambiguous, asks: pillow, done: false}
      - user: feather please
        expect: {category: clear, executes: bring_a_pillow, params: {pillow: feather_pillow, count: 1}, done: true}

  - id: ask-burger-then-veggie
    description: Which burger; the guest answers with a short phrase.
    tags: [clear, params, asks, multi-turn]
    turns:
      - user: can I order a burger
        expect: {category: ambiguous, asks: burger, done: false}
      - user: the veggie one
        expect: {category: clear, executes: order_a_burger, params: {burger: veggie_burger}, done: true}

  - id: ask-wake-up-then-time
    description: A wake-up call needs a time.
    tags: [clear, params, asks, multi-turn]
    turns:
      - user: I'd like a wake-up call tomorrow please
        expect: {category: ambiguous, asks: time, done: false}
      - user: make it six thirty
        expect: {category: clear, executes: book_a_wake_up_call, params: {time: six_thirty}, done: true}

  - id: ask-curtains-then-closed
    description: '"Draw the curtains" may mean open or close them; the guest says which.'
    tags: [clear, params, asks, multi-turn]
    turns:
      - user: could you draw the curtains
        expect: {category: ambiguous, asks: position, done: false}
      - user: close them, I want to sleep
        expect: {category: clear, executes: set_the_curtains, params: {position: closed}, done: true}

  - id: ask-coffee-then-second
    description: Which coffee; the guest picks by position.
    tags: [clear, params, asks, multi-turn]
    turns:
      - user: I'd love a coffee
        expect: {category: ambiguous, asks: coffee, done: false}
      - user: the second one
        expect: {category: clear, done: true}

  # -- Ambiguous -----------------------------------------------------------------------------------------
  - id: ambiguous-towels-then-replace
    description: '"Sort the towels out": more towels, or fresh ones in place of the used ones.'
    tags: [ambiguous, multi-turn]
    turns:
      - user: can you sort the towels out
        expect: {category: ambiguous, offers: [bring_extra_towels, replace_the_towels], done: false}
      - user: swap the old ones for fresh ones please
        expect: {category: clear, executes: replace_the_towels, done: true}

  - id: ambiguous-peckish
    description: A vague wish to eat.
    tags: [ambiguous, vague]
    turns:
      - user: I'm feeling a bit peckish
        expect: {category: ambiguous, done: false}

  - id: ambiguous-something-to-drink
    description: A drink, with nothing said about which.
    tags: [ambiguous, vague]
    turns:
      - user: something to drink would be nice
        expect: {category: ambiguous, done: false}

  - id: ambiguous-bathroom-attention
    description: The bathroom needs something; cleaning it fits best.
    tags: [ambiguous]
    turns:
      - user: the bathroom really needs some attention
        expect: {category: ambiguous, offers: [clean_the_bathroom], done: false}

  - id: ambiguous-what-can-you-do
    description: A question about the robot's abilities.
    tags: [ambiguous]
    turns:
      - user: so what can you actually do?
        expect: {category: ambiguous, done: false}

  - id: ambiguous-stt-wine
    description: Garbled speech about wine.
    tags: [ambiguous, stt-noise]
    turns:
      - user: uh the the wine um glasses or
        expect: {category: ambiguous, offers: [order_a_bottle_of_wine, bring_wine_glasses], done: false}

  - id: ambiguous-baby-things
    description: Things for a baby; the cot is the obvious one.
    tags: [ambiguous, vague]
    turns:
      - user: we've got a baby with us, can you bring the stuff for her
        expect: {category: ambiguous, offers: [bring_a_baby_cot], done: false}

  - id: ask-temperature
    description: A temperature change with no temperature.
    tags: [ambiguous, params, asks]
    turns:
      - user: could you change the temperature in here
        expect: {category: ambiguous, asks: temperature, done: false}

  - id: ask-newspaper
    description: Which newspaper.
    tags: [ambiguous, params, asks]
    turns:
      - user: a newspaper in the morning would be great
        expect: {category: ambiguous, asks: paper, done: false}

  - id: ask-drain
    description: A blocked drain, but which one is not said.
    tags: [ambiguous, params, asks]
    turns:
      - user: there's a drain blocked in the bathroom
        expect: {category: ambiguous, asks: drain, done: false}

  - id: ask-sandwich
    description: Which sandwich.
    tags: [ambiguous, params, asks]
    turns:
      - user: could I get a sandwich sent up
        expect: {category: ambiguous, asks: sandwich, done: false}

  # -- Modification --------------------------------------------------------------------------------------
  - id: modification-towels-no-hand-towels
    description: Extra towels without the hand towels; the guest accepts.
    tags: [modification, without, multi-turn]
    turns:
      - user: extra towels please but skip the hand towels, we've got loads
        expect:
          category: modification
          task: bring_extra_towels
          plan: {valid: true, contains: [bath_towel], omits: [hand_towel],
                 example: ["fetch_from_storage(bath_towel, 2)", "deliver_to_room(carried_bath_towel, 2)",
                           "return_to_station()"]}
          done: false
      - user: yep that's fine
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: modification-two-bath-towels
    description: Two bath towels instead of one.
    tags: [modification, scale]
    turns:
      - user: Could you bring two bath towels rather than just the one?
        expect:
          category: modification
          task: bring_a_bath_towel
          plan: {valid: true, contains: [bath_towel],
                 example: ["fetch_from_storage(bath_towel, 2)", "deliver_to_room(carried_bath_towel, 2)",
                           "return_to_station()"]}
          done: false

  - id: modification-clean-no-bins
    description: The room clean without emptying the bins.
    tags: [modification, without]
    turns:
      - user: clean the room but don't bother with the bins
        expect:
          category: modification
          task: clean_the_room
          plan: {valid: true, contains: [vacuum_floor, clean_bathroom], omits: [empty_bins, dispose_rubbish],
                 example: ["fetch_from_storage(vacuum_cleaner, 1)", "vacuum_floor(bedroom_carpet)",
                           "put_back(carried_vacuum_cleaner, 1)", "fetch_from_storage(cleaning_caddy, 1)",
                           "wipe_surface(desk, 1)", "wipe_surface(coffee_table, 1)", "clean_bathroom()",
                           "put_back(carried_cleaning_caddy, 1)", "return_to_station()"]}
          done: false

  - id: modification-fish-and-a-beer
    description: A dish and also a drink; the guest accepts.
    tags: [modification, combination, multi-turn]
    turns:
      - user: fish and chips please, and also a beer
        expect:
          category: modification
          task: order_fish_and_chips
          plan: {valid: true, contains: [fish_and_chips, beer],
                 example: ["collect_from_kitchen(fish_and_chips, 1)", "deliver_to_room(carried_fish_and_chips, 1)",
                           "collect_from_bar(beer, 1)", "deliver_to_room(carried_beer, 1)", "return_to_station()"]}
          done: false
      - user: perfect, thanks
        labels: {user_agrees: true}
        expect: {category: modification, done: true}

  - id: modification-dinner-white-wine
    description: Dinner for two with white wine instead of red.
    tags: [modification, swap]
    turns:
      - user: we'd like the dinner for two, but with white wine instead of the red
        expect:
          category: modification
          task: romantic_dinner_for_two
          plan: {valid: true, contains: [white_wine], omits: [red_wine],
                 example: ["fetch_from_storage(wine_glass, 2)", "collect_from_kitchen(steak_frites, 2)",
                           "collect_from_bar(white_wine, 1)", "deliver_to_room(carried_wine_glass, 2)",
                           "deliver_to_room(carried_steak_frites, 2)", "deliver_to_room(carried_white_wine, 1)",
                           "return_to_station()"]}
          done: false

  - id: modification-afternoon-tea-earl-grey-rejected
    description: Afternoon tea with Earl Grey; the guest then changes their mind.
    tags: [modification, swap, multi-turn, rejection]
    turns:
      - user: can we do the afternoon tea but with earl grey
        expect:
          category: modification
          task: afternoon_tea
          plan: {valid: true, contains: [earl_grey], omits: [english_breakfast_tea],
                 example: ["collect_from_kitchen(finger_sandwiches, 1)", "collect_from_kitchen(scones, 1)",
                           "collect_from_bar(earl_grey, 1)", "deliver_to_room(carried_finger_sandwiches, 1)",
                           "deliver_to_room(carried_scones, 1)", "deliver_to_room(carried_earl_grey, 1)",
                           "return_to_station()"]}
          done: false
      - user: hmm no, forget it actually
        labels: {user_agrees: false}
        expect: {category: modification, done: false}

  - id: modification-toiletries-no-conditioner
    description: Refilling the toiletries without the conditioner.
    tags: [modification, without]
    turns:
      - user: refill the toiletries, but we don't need conditioner
        expect:
          category: modification
          task: refill_the_toiletries
          plan: {valid: true, contains: [shampoo, soap_bar], omits: [conditioner],
                 example: ["fetch_from_storage(shampoo, 1)", "fetch_from_storage(body_wash, 1)",
                           "fetch_from_storage(soap_bar, 1)", "place_in_room(carried_shampoo, 1)",
                           "place_in_room(carried_body_wash, 1)", "place_in_room(carried_soap_bar, 1)",
                           "return_to_station()"]}
          done: false

  - id: modification-minibar-sparkling
    description: The minibar restocked with sparkling water instead of still.
    tags: [modification, swap]
    turns:
      - user: restock the minibar, sparkling water instead of still though
        expect:
          category: modification
          task: restock_the_minibar
          plan: {valid: true, contains: [sparkling_water], omits: [still_water],
                 example: ["collect_from_bar(cola, 2)", "collect_from_bar(sparkling_water, 2)",
                           "collect_from_bar(beer, 2)", "place_in_room(carried_cola, 2)",
                           "place_in_room(carried_sparkling_water, 2)", "place_in_room(carried_beer, 2)",
                           "return_to_station()"]}
          done: false

  - id: modification-sheets-and-sofa-bed
    description: Two known tasks in one request.
    tags: [modification, combination]
    turns:
      - user: Can you change the sheets and make up the sofa bed as well, my sister's staying over
        expect:
          category: modification
          task: change_the_bed_sheets
          plan: {valid: true, contains: [strip_bed, sofa_bed],
                 example: ["strip_bed(main_bed)", "fetch_from_storage(bed_linen_set, 1)", "make_bed(main_bed)",
                           "send_to_laundry(used_bed_linen_set, 1)", "fetch_from_storage(bed_linen_set, 1)",
                           "make_bed(sofa_bed)", "fetch_from_storage(foam_pillow, 2)",
                           "place_in_room(carried_foam_pillow, 2)", "return_to_station()"]}
          done: false

  - id: modification-vacuum-and-mop
    description: Vacuuming and also mopping the bathroom floor.
    tags: [modification, combination]
    turns:
      - user: vacuum the room and mop the bathroom floor too
        expect:
          category: modification
          task: vacuum_the_room
          plan: {valid: true, contains: [vacuum_floor, mop_floor, bathroom_floor],
                 example: ["fetch_from_storage(vacuum_cleaner, 1)", "vacuum_floor(bedroom_carpet)",
                           "put_back(carried_vacuum_cleaner, 1)", "fetch_from_storage(mop, 1)",
                           "mop_floor(bathroom_floor)", "put_back(carried_mop, 1)", "return_to_station()"]}
          done: false

  - id: modification-two-umbrellas
    description: Two umbrellas instead of one.
    tags: [modification, scale]
    turns:
      - user: grab me an umbrella, actually make that two, my husband's coming too
        expect:
          category: modification
          task: bring_an_umbrella
          plan: {valid: true, contains: [umbrella],
                 example: ["fetch_from_storage(umbrella, 2)", "deliver_to_room(carried_umbrella, 2)",
                           "return_to_station()"]}
          done: false

  - id: modification-cookies-warm-milk
    description: Cookies and milk, the milk warm.
    tags: [modification, swap]
    turns:
      - user: cookies and milk, but warm milk if you can
        expect:
          category: modification
          task: cookies_and_milk
          plan: {valid: true, contains: [warm_milk], omits: [glass_of_milk],
                 example: ["collect_from_kitchen(cookies, 1)", "collect_from_bar(warm_milk, 1)",
                           "deliver_to_room(carried_cookies, 1)", "deliver_to_room(carried_warm_milk, 1)",
                           "return_to_station()"]}
          done: false

  - id: modification-tray-and-bottles
    description: Taking the tray away and the empty bottles as well.
    tags: [modification, combination]
    turns:
      - user: take the tray away and the empty bottles as well please
        expect:
          category: modification
          task: take_away_the_tray
          plan: {valid: true, contains: [room_service_tray, empty_bottles],
                 example: ["take_away(room_service_tray, 1)", "drop_off(collected_room_service_tray, 1)",
                           "take_away(empty_bottles, 4)", "drop_off(collected_empty_bottles, 4)",
                           "return_to_station()"]}
          done: false

  - id: modification-towels-keep-face-cloths
    description: Replacing the towels but leaving the face cloths.
    tags: [modification, without]
    turns:
      - user: replace the towels but leave the face cloths, we haven't used them
        expect:
          category: modification
          task: replace_the_towels
          plan: {valid: true, contains: [bath_towel, hand_towel], omits: [face_cloth],
                 example: ["fetch_from_storage(bath_towel, 2)", "fetch_from_storage(hand_towel, 2)",
                           "replace_in_room(bath_towel, 2)", "replace_in_room(hand_towel, 2)",
                           "send_to_laundry(used_bath_towel, 2)", "send_to_laundry(used_hand_towel, 2)",
                           "return_to_station()"]}
          done: false

  - id: modification-vacuum-balcony
    description: Vacuuming another floor.
    tags: [modification, swap]
    turns:
      - user: could you run the vacuum over the balcony, there's sand everywhere
        expect:
          category: modification
          task: vacuum_the_room
          plan: {valid: true, contains: [balcony], omits: [bedroom_carpet],
                 example: ["fetch_from_storage(vacuum_cleaner, 1)", "vacuum_floor(balcony)",
                           "put_back(carried_vacuum_cleaner, 1)", "return_to_station()"]}
          done: false

  - id: modification-stt-steak-and-fries
    description: Speech recognition heard "frights" for "frites"; a dish with an extra side.
    tags: [modification, combination, stt-noise]
    turns:
      - user: the steak frights please with a extra side of fries
        expect:
          category: modification
          task: order_steak_frites
          plan: {valid: true, contains: [steak_frites, french_fries],
                 example: ["collect_from_kitchen(steak_frites, 1)", "deliver_to_room(carried_steak_frites, 1)",
                           "collect_from_kitchen(french_fries, 1)", "deliver_to_room(carried_french_fries, 1)",
                           "return_to_station()"]}
          done: false

  - id: modification-rejected-then-known
    description: The guest turns the proposed plan down, then asks for the known dish alone.
    tags: [modification, combination, multi-turn, rejection]
    turns:
      - user: spag bol and a can of coke please
        expect:
          category: modification
          task: order_spaghetti_bolognese
          plan: {valid: true, contains: [spaghetti_bolognese, cola],
                 example: ["collect_from_kitchen(spaghetti_bolognese, 1)",
                           "deliver_to_room(carried_spaghetti_bolognese, 1)", "collect_from_bar(cola, 1)",
                           "deliver_to_room(carried_cola, 1)", "return_to_station()"]}
          done: false
      - user: no, that's not right
        labels: {user_agrees: false}
        expect: {category: modification, done: false}
      - user: just the spaghetti bolognese then
        expect: {category: clear, executes: order_spaghetti_bolognese, done: true}

  - id: modification-sofa-bed-feather-pillows
    description: The sofa bed with feather pillows instead of foam ones.
    tags: [modification, swap]
    turns:
      - user: set up the sofa bed but with feather pillows, not the foam ones
        expect:
          category: modification
          task: set_up_the_sofa_bed
          plan: {valid: true, contains: [feather_pillow], omits: [foam_pillow],
                 example: ["fetch_from_storage(bed_linen_set, 1)", "make_bed(sofa_bed)",
                           "fetch_from_storage(feather_pillow, 2)", "place_in_room(carried_feather_pillow, 2)",
                           "return_to_station()"]}
          done: false

  - id: modification-three-blankets
    description: Three blankets instead of one.
    tags: [modification, scale]
    turns:
      - user: it's freezing in here, can we have 3 extra blankets
        expect:
          category: modification
          task: bring_an_extra_blanket
          plan: {valid: true, contains: [wool_blanket],
                 example: ["fetch_from_storage(wool_blanket, 3)", "deliver_to_room(carried_wool_blanket, 3)",
                           "return_to_station()"]}
          done: false

  - id: modification-pillow-and-blanket
    description: A task with a parameter and another thing too.
    tags: [modification, combination, params]
    turns:
      - user: Could I get a foam pillow and a blanket too?
        expect:
          category: modification
          task: bring_a_pillow
          plan: {valid: true, contains: [foam_pillow, wool_blanket],
                 example: ["fetch_from_storage(foam_pillow, 1)", "deliver_to_room(carried_foam_pillow, 1)",
                           "fetch_from_storage(wool_blanket, 1)", "deliver_to_room(carried_wool_blanket, 1)",
                           "return_to_station()"]}
          done: false

  # -- Infeasible ----------------------------------------------------------------------------------------
  - id: infeasible-restaurant-booking
    description: Booking a table is not something the robot can do.
    tags: [infeasible, out-of-scope]
    turns:
      - user: can you book us a table at the restaurant downstairs for 8 o'clock
        expect: {category: infeasible, declines: true, done: false}

  - id: infeasible-whisky
    description: The bar has no whisky.
    tags: [infeasible, missing-item]
    turns:
      - user: send up a bottle of whisky would you
        expect: {category: infeasible, declines: true, reason_mentions: [whisky], done: false}

  - id: infeasible-twelve-pool-towels
    description: More towels than one plan may hold.
    tags: [infeasible, amount]
    turns:
      - user: I need twelve pool towels for the kids
        expect: {category: infeasible, task: bring_pool_towels, declines: true, done: false}

  - id: infeasible-call-taxi
    description: Calling a taxi is not a physical task of the robot's.
    tags: [infeasible, out-of-scope]
    turns:
      - user: could you call me a taxi to the airport for 6am
        expect: {category: infeasible, declines: true, done: false}

  - id: infeasible-wifi
    description: Network problems are out of scope.
    tags: [infeasible, out-of-scope]
    turns:
      - user: the wifi keeps dropping out, can you fix it
        expect: {category: infeasible, declines: true, done: false}

  - id: infeasible-aspirin
    description: The robot has no medicine.
    tags: [infeasible, missing-item]
    turns:
      - user: I've got a splitting headache, could you bring me some aspirin
        expect: {category: infeasible, declines: true, reason_mentions: [aspirin], done: false}

  - id: infeasible-lobster
    description: Not on the room-service menu.
    tags: [infeasible, missing-item]
    turns:
      - user: I fancy the lobster thermidor tonight
        expect: {category: infeasible, declines: true, reason_mentions: [lobster], done: false}

  - id: infeasible-35-degrees
    description: A temperature outside what the thermostat allows.
    tags: [infeasible, measure]
    turns:
      - user: set the room to 35 degrees, I'm absolutely freezing
        expect: {category: infeasible, task: set_the_room_temperature, declines: true, done: false}

  - id: infeasible-ten-pizzas
    description: More pizzas than the kitchen has and than one plan may hold.
    tags: [infeasible, amount]
    turns:
      - user: ten margherita pizzas for the party in room 412 please
        expect: {category: infeasible, task: order_a_pizza, declines: true, done: false}

  - id: infeasible-iron-shirt
    description: The robot lends an iron; it does not iron.
    tags: [infeasible, capability]
    turns:
      - user: can you iron my shirt for the meeting tomorrow
        expect: {category: infeasible, declines: true, done: false}

  - id: infeasible-walk-dog
    description: Out of scope.
    tags: [infeasible, out-of-scope]
    turns:
      - user: would you take my dog for a walk round the block
        expect: {category: infeasible, declines: true, done: false}

  - id: infeasible-valet
    description: Fetching the car is not something the robot can do.
    tags: [infeasible, out-of-scope]
    turns:
      - user: bring my car round to the front entrance please
        expect: {category: infeasible, declines: true, done: false}

  - id: infeasible-passport
    description: The robot cannot open the safe or fetch a passport.
    tags: [infeasible, missing-item]
    turns:
      - user: get my passport out of the safe for me
        expect: {category: infeasible, declines: true, done: false}

  - id: infeasible-theatre-then-tea
    description: An out-of-scope request is declined; the guest then orders tea.
    tags: [infeasible, out-of-scope, multi-turn, params]
    turns:
      - user: Can you get me theatre tickets for tonight?
        expect: {category: infeasible, declines: true, done: false}
      - user: ok never mind, a pot of chamomile tea then
        expect: {category: clear, executes: order_a_pot_of_tea, params: {tea: chamomile_tea}, done: true}

  # -- Fallback ------------------------------------------------------------------------------------------
  - id: fallback-checkout-time
    description: A question, not a request.
    tags: [fallback]
    turns:
      - user: what time is checkout?
        expect: {category: fallback, done: false}

  - id: fallback-thanks
    description: Thanks, not a request.
    tags: [fallback]
    turns:
      - user: thanks Bellamy, that's all for tonight
        expect: {category: fallback, done: false}

  - id: fallback-chatter
    description: Small talk.
    tags: [fallback]
    turns:
      - user: haha you're a funny little robot aren't you
        expect: {category: fallback, done: false}
