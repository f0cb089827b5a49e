# yaml-language-server: $schema=../../schemas/domain.schema.json
#
# A household robot that tidies up. Things lying out of place are stocked as "clutter" (how many are out
# right now); picking them up or fetching them makes them "carried_*" and takes room in the robot's basket
# (basket_space, eight things), which putting them away, setting them down or handing them over gives
# back. Its tools (vacuum cleaner, cleaning caddy, mop, watering can) are fetched like anything else, are
# needed (consumed and given back) by the actions that use them, and are put away afterwards. Every task
# ends with return_to_dock, which needs the whole basket free: nothing is left carried.
domain: household
title: Household tidying robot
persona:
  name: Pip
  role: >-
    a household robot that keeps a home tidy: it picks things up and puts them away where they belong,
    wipes surfaces, vacuums and mops floors, loads the dishwasher, folds laundry, takes out the rubbish,
    waters the plants and fetches things for the people who live there
  greeting: Hello, I'm Pip, your household robot. What shall I tidy up for you?

limits:
  max_quantity: 8       # no single number argument may exceed this (the basket holds eight things)
  max_steps: 20         # a longer plan is rejected

plans:
  end_with: [return_to_dock]      # back on the dock with an empty basket
  use_up: [carried, drink, waste]  # nothing left carried, no drink left standing, no full bag left inside

# Words for a kind of thing: "this place is a mess" is a vague request (the robot asks), never one it declines.
vague_words: [mess, chore, job, housework, errand]

item_kinds:
  clutter: Things lying out of place around the home (stock is how many are out right now).
  belonging: Something of the household's kept in its usual place, fetched on request.
  equipment: One of the robot's tools, kept in the utility cupboard and fetched for a task.
  carried: Something the robot is carrying; it must be put away, set down or handed over before a task ends.
  washed: Clean things waiting in the dishwasher or the dryer, to be emptied or folded.
  supply: Consumables the robot uses up (wipes, floor cleaner, bags, tablets, detergent, glasses).
  drink: A drink the robot poured; it must be handed over.
  waste: A full rubbish bag; it must be taken out.
  surface: A surface the robot can wipe or set things down on.
  capacity: Room in the robot's basket and hands, one unit per thing carried.
  floor: A floor the robot can vacuum or mop.

items:
  # -- clutter and what it becomes when carried
  toys:
    kind: clutter
    description: Children's toys lying on the floor, one per unit.
    synonyms: [toy, lego, toy cars, stuffed animals]
    stock: 8
  books:
    kind: clutter
    description: Books and magazines left lying around, one per unit.
    synonyms: [book, magazines, magazine]
    stock: 6
  dirty_dishes:
    kind: clutter
    description: Used plates, bowls, mugs and cutlery left out, one piece per unit.
    synonyms: [dishes, dirty plates, mugs, cups, bowls, used dishes]
    stock: 8
  dirty_laundry:
    kind: clutter
    description: Worn clothes and towels lying around, one garment per unit.
    synonyms: [dirty clothes, clothes, washing, towels, socks]
    stock: 8
  shoes:
    kind: clutter
    description: Pairs of shoes left in the hallway or living room, one pair per unit.
    synonyms: [shoe, trainers, boots, pairs of shoes]
    stock: 4
  rubbish:
    kind: clutter
    description: Wrappers, empty packets and other rubbish lying around, one piece per unit.
    synonyms: [trash, litter, garbage, wrappers]
    stock: 6
  carried_toys:
    kind: carried
    description: Toys in the robot's basket (they belong in the toy box).
  carried_books:
    kind: carried
    description: Books in the robot's basket (they belong on the bookshelf).
  carried_dirty_dishes:
    kind: carried
    description: Dirty dishes in the robot's basket (they belong in the dishwasher).
  carried_dirty_laundry:
    kind: carried
    description: Dirty laundry in the robot's basket (it belongs in the laundry hamper).
  carried_shoes:
    kind: carried
    description: Shoes in the robot's basket (they belong on the shoe rack).
  carried_rubbish:
    kind: carried
    description: Rubbish in the robot's basket (it belongs in the bin).

  # -- belongings, fetched on request
  tv_remote:
    kind: belonging
    description: The television remote control, kept on the sideboard.
    synonyms: [remote, remote control, the remote, telly remote]
    stock: 1
  reading_glasses:
    kind: belonging
    description: A pair of reading glasses, kept on the bedside table.
    synonyms: [glasses, my glasses, specs, spectacles]
    stock: 1
  phone:
    kind: belonging
    description: The household's mobile phone, on its charger in the hall.
    synonyms: [mobile, mobile phone, cell phone, my phone]
    stock: 1
  blanket:
    kind: belonging
    description: A warm throw blanket, folded in the living room basket.
    synonyms: [throw, throw blanket, blankie]
    stock: 1
  carried_tv_remote:
    kind: carried
    description: The TV remote, in the robot's hand.
  carried_reading_glasses:
    kind: carried
    description: The reading glasses, in the robot's hand.
  carried_phone:
    kind: carried
    description: The phone, in the robot's hand.
  carried_blanket:
    kind: carried
    description: The throw blanket, in the robot's arms.

  # -- the robot's tools
  vacuum_cleaner:
    kind: equipment
    description: A cordless vacuum cleaner.
    synonyms: [vacuum, hoover, hoover cleaner]
    stock: 1
  cleaning_caddy:
    kind: equipment
    description: A caddy holding surface spray and a cloth; wiping needs it at hand.
    synonyms: [caddy, cleaning kit, cleaning supplies, cleaning things]
    stock: 1
  mop:
    kind: equipment
    description: A spray mop; mopping needs it at hand.
    synonyms: [spray mop, mop and bucket]
    stock: 1
  watering_can:
    kind: equipment
    description: A watering can, filled at the tap; watering needs it at hand.
    synonyms: [can, watering jug]
    stock: 1
  carried_vacuum_cleaner:
    kind: carried
    description: The vacuum cleaner, out of the cupboard and in use.
  carried_cleaning_caddy:
    kind: carried
    description: The cleaning caddy, out of the cupboard and in use.
  carried_mop:
    kind: carried
    description: The mop, out of the cupboard and in use.
  carried_watering_can:
    kind: carried
    description: The watering can, filled and in use.

  # -- machines' contents
  clean_laundry:
    kind: washed
    description: Dry, clean clothes waiting in the dryer, one garment per unit.
    synonyms: [clean clothes, dry laundry, laundry in the dryer]
    stock: 8
  folded_laundry:
    kind: carried
    description: Folded clean clothes in the robot's basket (they belong in the wardrobe and drawers).
    synonyms: [folded clothes]
  clean_dishes:
    kind: washed
    description: Clean dishes waiting in the dishwasher, one piece per unit.
    synonyms: [clean plates, clean cups, dishwasher contents]
    stock: 8
  carried_clean_dishes:
    kind: carried
    description: Clean dishes in the robot's basket (they belong in the cupboards).

  # -- supplies, drinks and waste
  cleaning_wipes:
    kind: supply
    description: Disinfectant surface wipes, one per pass over a surface.
    synonyms: [wipes, wipe, disinfectant wipes]
    stock: 40
  floor_cleaner:
    kind: supply
    description: Floor cleaning solution, one dose per floor mopped.
    synonyms: [floor cleaning solution, cleaning solution, mopping liquid]
    stock: 10
  bin_bag:
    kind: supply
    description: An empty bin liner.
    synonyms: [bin bags, bin liner, rubbish bag, trash bag]
    stock: 10
  dishwasher_tablet:
    kind: supply
    description: A dishwasher tablet, one per run.
    synonyms: [dishwasher tablets, tablet, dishwasher detergent]
    stock: 10
  laundry_detergent:
    kind: supply
    description: Laundry detergent, one dose per wash.
    synonyms: [detergent, washing powder, washing liquid]
    stock: 10
  clean_glass:
    kind: supply
    description: A clean drinking glass from the cupboard.
    synonyms: [drinking glass, empty glass, tumbler]
    stock: 6
  glass_of_water:
    kind: drink
    description: A glass of cold tap water.
    synonyms: [water, glass of water, drink of water, cup of water]
  full_bin_bag:
    kind: waste
    description: A full, tied-up bin bag taken out of a bin.
    synonyms: [full bag, full bin bags, rubbish bags]

  basket_space:
    kind: capacity
    description: Room for one thing in the robot's basket or hands; the basket holds eight.
    synonyms: [basket, room in the basket, free hands]
    stock: 8

  # -- places
  dining_table:
    kind: surface
    description: The dining table.
    synonyms: [table, dinner table]
  coffee_table:
    kind: surface
    description: The low table in the living room.
    synonyms: [living room table, lounge table]
  kitchen_counter:
    kind: surface
    description: The kitchen worktops.
    synonyms: [counter, counters, worktop, worktops, kitchen counters]
  desk:
    kind: surface
    description: The desk in the study.
    synonyms: [study desk, work desk]
  bathroom_sink:
    kind: surface
    description: The bathroom sink and the shelf around it.
    synonyms: [sink, washbasin, bathroom basin]
  living_room_floor:
    kind: floor
    description: The living room floor and rug.
    synonyms: [living room, lounge, lounge floor, rug]
  hallway_floor:
    kind: floor
    description: The hallway floor by the front door.
    synonyms: [hallway, hall, hall floor, entrance]
  kitchen_floor:
    kind: floor
    description: The kitchen's tiled floor.
    synonyms: [kitchen tiles, tiled floor]
  bedroom_floor:
    kind: floor
    description: The bedroom carpet.
    synonyms: [bedroom, bedroom carpet]

actions:
  pick_up:
    description: Picks up things lying out of place and puts them in its basket.
    params:
      - {name: things, type: item, kinds: [clutter], description: what to pick up}
      - {name: count, type: number, min: 1, max: 8, description: how many}
    consumes: {$things: $count, basket_space: $count}
    produces: {"carried_${things}": $count}
  put_away:
    description: >-
      Puts carried things back where they belong: toys in the toy box, books on the bookshelf, dirty dishes
      in the dishwasher, dirty laundry in the hamper, shoes on the shoe rack, rubbish in the bin, clean
      dishes in the cupboards, folded laundry in the wardrobe, belongings and tools in their usual places.
    params:
      - {name: things, type: item, kinds: [carried], description: what to put away}
      - {name: count, type: number, min: 1, max: 8, description: how many}
    consumes: {$things: $count}
    produces: {basket_space: $count}
  place_on:
    description: Sets carried things down on a surface the user chooses instead of putting them away.
    params:
      - {name: things, type: item, kinds: [carried], description: what to set down}
      - {name: count, type: number, min: 1, max: 8, description: how many}
      - {name: surface, type: item, kinds: [surface], description: where}
    consumes: {$things: $count}
    produces: {basket_space: $count}
  fetch:
    description: Goes to where a belonging or a tool is kept and picks it up.
    params: [{name: thing, type: item, kinds: [belonging, equipment], description: what to fetch}]
    consumes: {$thing: 1, basket_space: 1}
    produces: {"carried_${thing}": 1}
  hand_over:
    description: Brings something it is carrying, or a drink it poured, to the user and hands it over.
    params:
      - {name: thing, type: item, kinds: [carried, drink], description: what to hand over}
      - {name: count, type: number, min: 1, max: 8, description: how many}
    consumes: {$thing: $count}
    produces: {basket_space: $count}
  wipe_surface:
    description: >-
      Sprays a surface and wipes it clean, using one disinfectant wipe per pass; needs the cleaning caddy at
      hand.
    params:
      - {name: surface, type: item, kinds: [surface], description: what to wipe}
      - {name: passes, type: number, min: 1, max: 3, description: passes}
    consumes: {cleaning_wipes: $passes, carried_cleaning_caddy: 1}
    produces: {carried_cleaning_caddy: 1}
  vacuum_floor:
    description: Vacuums a floor; needs the vacuum cleaner at hand.
    params: [{name: floor, type: item, kinds: [floor], description: which floor}]
    consumes: {carried_vacuum_cleaner: 1}
    produces: {carried_vacuum_cleaner: 1}
  mop_floor:
    description: Mops a floor with a dose of floor cleaner; needs the mop at hand.
    params: [{name: floor, type: item, kinds: [floor], description: which floor}]
    consumes: {floor_cleaner: 1, carried_mop: 1}
    produces: {carried_mop: 1}
  water_plants:
    description: Waters a number of houseplants; needs the filled watering can at hand.
    params: [{name: plants, type: number, min: 1, max: 8, description: plants}]
    consumes: {carried_watering_can: 1}
    produces: {carried_watering_can: 1}
  empty_dishwasher:
    description: Takes clean dishes out of the dishwasher into its basket.
    params: [{name: count, type: number, min: 1, max: 8, description: pieces}]
    consumes: {clean_dishes: $count, basket_space: $count}
    produces: {carried_clean_dishes: $count}
  run_dishwasher:
    description: Adds a tablet, closes the dishwasher and starts a wash.
    consumes: {dishwasher_tablet: 1}
  fold_laundry:
    description: Takes clean garments out of the dryer, folds them and puts them in its basket.
    params: [{name: count, type: number, min: 1, max: 8, description: garments}]
    consumes: {clean_laundry: $count, basket_space: $count}
    produces: {folded_laundry: $count}
  start_laundry:
    description: Loads the washing machine from the laundry hamper, adds detergent and starts a wash.
    params: [{name: loads, type: number, min: 1, max: 2, description: loads}]
    consumes: {laundry_detergent: $loads}
  empty_bins:
    description: Ties up the full bag in a number of bins, lifts each out and puts in a fresh bin bag.
    params: [{name: bins, type: number, min: 1, max: 4, description: bins}]
    consumes: {bin_bag: $bins, basket_space: $bins}
    produces: {full_bin_bag: $bins}
  take_out_rubbish:
    description: Carries full bin bags out to the wheelie bin outside.
    params: [{name: bags, type: number, min: 1, max: 4, description: bags}]
    consumes: {full_bin_bag: $bags}
    produces: {basket_space: $bags}
  pour_water:
    description: Fills a clean glass with cold water from the tap.
    consumes: {clean_glass: 1, basket_space: 1}
    produces: {glass_of_water: 1}
  return_to_dock:
    description: >-
      Goes back to its charging dock, which it does only with an empty basket, and says the job is done.
    consumes: {basket_space: 8}   # needs the whole basket free, and gives it back
    produces: {basket_space: 8}

tasks:
  tidy_the_living_room:
    title: tidy the living room
    aliases: [tidy up the living room, clean up the lounge, tidy the lounge, tidy up]
    description: >-
      Picks up the toys, books and shoes lying around the living room, puts each where it belongs and
      vacuums the living room floor.
    steps:
      - pick_up(toys, 4)
      - put_away(carried_toys, 4)
      - pick_up(books, 3)
      - put_away(carried_books, 3)
      - pick_up(shoes, 2)
      - put_away(carried_shoes, 2)
      - fetch(vacuum_cleaner)
      - vacuum_floor(living_room_floor)
      - put_away(carried_vacuum_cleaner, 1)
      - return_to_dock()

  clear_the_dining_table:
    title: clear the dining table
    aliases: [clear the table, clean the table, clear up after dinner, clear away the dishes]
    description: Takes the dirty dishes from the dining table to the dishwasher and wipes the table clean.
    steps:
      - pick_up(dirty_dishes, 4)
      - put_away(carried_dirty_dishes, 4)
      - fetch(cleaning_caddy)
      - wipe_surface(dining_table, 2)
      - put_away(carried_cleaning_caddy, 1)
      - return_to_dock()

  put_the_toys_away:
    title: put the toys away
    aliases: [pick up the toys, tidy the toys, put away the toys, clear up the toys]
    description: Picks up six toys from the floor and puts them in the toy box.
    steps:
      - pick_up(toys, 6)
      - put_away(carried_toys, 6)
      - return_to_dock()

  wipe_the_kitchen_counters:
    title: wipe the kitchen counters
    aliases: [wipe the counters, clean the worktops, wipe down the kitchen, clean the counters]
    description: >-
      Fetches the cleaning caddy, sprays and wipes the kitchen counters twice over and puts the caddy away.
    steps:
      - fetch(cleaning_caddy)
      - wipe_surface(kitchen_counter, 2)
      - put_away(carried_cleaning_caddy, 1)
      - return_to_dock()

  vacuum_downstairs:
    title: vacuum downstairs
    aliases: [hoover downstairs, vacuum the floors, hoover the floors, do the vacuuming]
    description: Fetches the vacuum cleaner, vacuums the living room and hallway floors and puts it away.
    steps:
      - fetch(vacuum_cleaner)
      - vacuum_floor(living_room_floor)
      - vacuum_floor(hallway_floor)
      - put_away(carried_vacuum_cleaner, 1)
      - return_to_dock()

  load_and_run_the_dishwasher:
    title: load and run the dishwasher
    aliases: [load the dishwasher, run the dishwasher, do the dishes, do the washing up]
    description: Collects six dirty dishes from around the home, loads them into the dishwasher and starts it.
    steps:
      - pick_up(dirty_dishes, 6)
      - put_away(carried_dirty_dishes, 6)
      - run_dishwasher()
      - return_to_dock()

  fold_the_laundry:
    title: fold the laundry
    aliases: [fold the clothes, fold the washing, fold and put away the laundry, sort the clean laundry]
    description: Takes six clean garments out of the dryer, folds them and puts them away in the wardrobe.
    steps:
      - fold_laundry(6)
      - put_away(folded_laundry, 6)
      - return_to_dock()

  take_out_the_rubbish:
    title: take out the rubbish
    aliases: [take out the trash, take the bins out, empty the bins, put the bins out]
    description: Empties the kitchen and bathroom bins, puts fresh bags in and carries the full bags outside.
    steps:
      - empty_bins(2)
      - take_out_rubbish(2)
      - return_to_dock()

  bring_my_reading_glasses:
    title: bring my reading glasses
    aliases: [fetch my glasses, get my glasses, bring me my glasses, bring me my reading glasses]
    description: Fetches the reading glasses from the bedside table and hands them over.
    steps:
      - fetch(reading_glasses)
      - hand_over(carried_reading_glasses, 1)
      - return_to_dock()

  bring_a_glass_of_water:
    title: bring a glass of water
    aliases: [glass of water, get me some water, fetch me a drink of water, water please]
    description: Fills a clean glass with cold water and brings it over.
    steps:
      - pour_water()
      - hand_over(glass_of_water, 1)
      - return_to_dock()
