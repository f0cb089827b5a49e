# yaml-language-server: $schema=../../schemas/domain.schema.json
#
# The kitchen of the BT-ACTION paper: its 24 functions, 29 ingredients and 10 known sequences, with typed
# parameters, bounds and effects added so that plans can be checked by simulating the stock.
# Every departure from the reference data is marked "FIX:" where it is made.
domain: kitchen
title: Kitchen assistant
persona:
  name: Gregory
  role: >-
    a kitchen assistant robot that prepares simple meals (breakfasts, sandwiches, toast, rice and
    vegetables, pancakes, quesadillas) from the ingredients in its kitchen, serves them, and cleans
    the floor
  greeting: Hello! I am Gregory, your home assistant. How can I help you today?

limits:
  max_quantity: 10      # no single number argument may exceed this
  max_steps: 30         # a longer plan is rejected

plans:
  end_with: [serve, report_completion]   # a meal ends by serving it; cleaning ends by reporting
  use_up: [prepared, toast, equipment]   # nothing cooked or toasted is left over; tools go back

# Words for a kind of thing: "a quick snack" is a vague request (the robot asks), never one it declines.
vague_words: [snack, meal, dish, food, lunch, dinner, supper, brunch, bite, treat]

item_kinds:
  ingredient: A raw ingredient from the pantry; it must be cooked or prepared before it is served.
  spread: A spreadable ingredient from the pantry, spread on toast with spread_on_bread.
  topping: A ready-to-eat ingredient from the pantry, placed directly on a plate or a sandwich.
  prepared: Food cooked or prepared by an action, ready to be plated.
  toast: Toasted bread, plain or with a spread, made by an action.
  assembly: A dish being assembled on the plate, such as a sandwich.
  equipment: Tools the robot fetches for a task and puts back afterwards.

items:
  # The reference's 29 ingredients, in its order (the safety prompt cites them by number).
  avocado:
    kind: spread
    description: A ripe mashed avocado, seasoned and ready to use in dishes.
    synonyms: [avocados, mashed avocado]
    stock: 3
  avocado_toast:
    kind: toast
    description: A slice of toasted bread with mashed avocado spread on top.
    synonyms: [avocado toast, avocado on toast]
  bacon:
    kind: ingredient
    description: Thin raw slices of pork.
    synonyms: [raw bacon, bacon slices, rashers, bacon rashers]
    stock: 10
  beans:
    kind: ingredient
    description: Pre-cooked or canned beans, one portion per unit, to be heated before serving.
    synonyms: [baked beans, canned beans, tin of beans, bean]
    stock: 4
  berries:
    kind: topping
    description: Fresh berries, washed and ready to eat, one portion per unit.
    synonyms: [berry, fresh berries, mixed berries]
    stock: 6
  bread:
    kind: ingredient
    description: Sliced bread.
    synonyms: [bread slices, sliced bread, slice of bread, slices of bread, loaf]
    stock: 20
  cheese:
    kind: topping
    description: Grated cheese, one portion per unit, used as a topping or filling; melts when heated.
    synonyms: [grated cheese, cheddar]
    stock: 6
  cooked_quesadilla:
    kind: prepared
    description: A quesadilla that has been filled and cooked until the exterior is crispy.
    synonyms: [quesadilla, quesadillas]
  cooked_pancakes:
    kind: prepared
    description: Pancakes that have been cooked until golden brown and fluffy.
    synonyms: [pancakes, pancake]
  cooked_rice:
    kind: prepared
    description: Rice that has been cooked and is ready to be served, one portion per unit.
    synonyms: [boiled rice, steamed rice, plain rice]
  egg:
    kind: ingredient
    description: A raw egg.
    synonyms: [eggs, raw egg, raw eggs]
    stock: 12
  fried_bacon:
    kind: prepared
    description: Thin slices of pork that have been fried until crispy.
    synonyms: [crispy bacon, cooked bacon]
  fried_egg:
    kind: prepared
    description: A fried egg made sunny side up.
    synonyms: [fried eggs, sunny side up egg, sunny side up eggs]
  fried_vegetables:
    kind: prepared
    description: Vegetables that have been stir-fried until tender and slightly crispy, one serving per unit.
    synonyms: [stir-fried vegetables, stir fried vegetables, fried veggies]
  grilled_mushrooms:
    kind: prepared
    description: Mushrooms that have been grilled, ready to be added to dishes.
    synonyms: [grilled mushroom]
  grilled_sausages:
    kind: prepared
    description: Sausages that have been cooked thoroughly by grilling.
    synonyms: [grilled sausage, cooked sausages, cooked sausage]
  grilled_tomatoes:
    kind: prepared
    description: Tomatoes that have been grilled and seasoned.
    synonyms: [grilled tomato]
  heated_beans:
    kind: prepared
    description: Beans that have been warmed through, ready for serving, one portion per unit.
    synonyms: [warm beans, hot beans, heated baked beans]
  jelly:
    kind: spread
    description: A fruit preserve, used as a spread.
    synonyms: [jam, fruit preserve, preserve]
    stock: 10
  jelly_toast:
    kind: toast
    description: A slice of toasted bread with jelly spread on top.
    synonyms: [jelly toast, jam toast, toast with jam]
  maple_syrup:
    kind: topping
    description: A sweet syrup made from the sap of sugar maple trees, one serving per unit.
    synonyms: [syrup, maple]
    stock: 6
  mushrooms:
    kind: ingredient
    description: Fresh mushrooms.
    synonyms: [mushroom, fresh mushrooms, raw mushrooms]
    stock: 12
  peanut_butter:
    kind: spread
    description: A spread made from ground peanuts.
    synonyms: [pb, nut butter]
    stock: 10
  peanut_butter_toast:
    kind: toast
    description: A slice of toasted bread with peanut butter spread on top.
    synonyms: [peanut butter toast, pb toast]
  prepared_tortilla:
    kind: prepared
    description: A tortilla that has been heated and is ready for dish assembly.
    synonyms: [warm tortilla, heated tortilla]
  sausages:
    kind: ingredient
    description: Raw meat sausages, to be cooked thoroughly by grilling.
    synonyms: [sausage, raw sausages, raw sausage]
    stock: 8
  toasted_bread:
    kind: toast
    description: Bread that has been toasted to a crispy texture and golden color.
    synonyms: [toast, toasted bread, slice of toast, toast slices]
  tomatoes:
    kind: ingredient
    description: Fresh tomatoes, usually grilled or seasoned before serving.
    synonyms: [tomato, fresh tomatoes, raw tomatoes]
    stock: 6
  tortilla:
    kind: ingredient
    description: A flatbread used as a base for wraps and quesadillas, heated before assembly.
    synonyms: [tortillas, flatbread, wrap, wraps]
    stock: 6

  # FIX: the reference has no raw rice (only cooked_rice), although cook_rice "boils" some; added.
  rice:
    kind: ingredient
    description: Uncooked rice, one portion per unit.
    synonyms: [uncooked rice, raw rice]
    stock: 6
  # FIX: the reference has no raw vegetables (only fried_vegetables); added for fry_vegetables.
  vegetables:
    kind: ingredient
    description: Mixed fresh vegetables, one serving per unit.
    synonyms: [veggies, vegetable, mixed vegetables, veg]
    stock: 6
  # FIX: the pancake description mentions mixing batter but the reference has no pancake ingredient;
  # added so that cook_pancakes consumes something.
  pancake_batter:
    kind: ingredient
    description: Ready-mixed pancake batter, enough for one pancake per unit.
    synonyms: [batter, pancake mix]
    stock: 12
  # FIX: the reference's "sandwich being assembled" is implicit; made an item so that
  # place_on_sandwich needs an initiated (or combined) sandwich.
  sandwich:
    kind: assembly
    description: A sandwich or open sandwich being assembled on the plate.
    synonyms: [sandwiches, open sandwich]
  # FIX: the cleaning functions imply tools that are fetched and returned; made an item so that
  # vacuuming or mopping needs the supplies retrieved first.
  cleaning_supplies:
    kind: equipment
    description: The vacuum cleaner, mop, bucket and cleaning solution.
    synonyms: [cleaning tools, cleaning products, mop and bucket, vacuum cleaner]

actions:
  # The reference's 24 functions, in its order.
  combine_breads:
    description: Joins two pieces of toast, such as for a sandwich, with the fillings in between.
    params:
      # The reference's "sandwich_item" (a hard-coded list: the four kinds of toast).
      - {name: first, type: item, kinds: [toast], description: the bottom slice}
      - {name: second, type: item, kinds: [toast], description: the top slice}
    consumes: {$first: 1, $second: 1}
    produces: {sandwich: 1}
  cook_pancakes:
    description: Cooks a number of pancakes from batter on a hot surface until golden brown on both sides.
    params: [{name: count, type: number, min: 1, max: 8, description: pancakes}]
    consumes: {pancake_batter: $count}
    produces: {cooked_pancakes: $count}
  cook_quesadilla:
    # FIX: the reference plates the tortilla, beans and cheese and then cooks "a filled tortilla" that
    # nothing produces. Here the action fills and cooks: it consumes a prepared tortilla, a portion of
    # heated beans and a portion of cheese (see the bean_and_cheese_quesadilla task).
    description: >-
      Fills a prepared tortilla with a portion of heated beans and grated cheese and cooks it on a hot
      surface until the exterior is crispy and the cheese melts.
    consumes: {prepared_tortilla: 1, heated_beans: 1, cheese: 1}
    produces: {cooked_quesadilla: 1}
  cook_rice:
    description: Boils a number of portions of rice until fully cooked and fluffy.
    params: [{name: count, type: number, min: 1, max: 4, description: portions}]
    consumes: {rice: $count}
    produces: {cooked_rice: $count}
  fry_vegetables:
    # FIX: the reference says this "cooks ... by washing, peeling, and cutting them" (preparation, not
    # cooking); it now describes both.
    description: >-
      Washes, peels and cuts a number of servings of vegetables, then stir-fries them until tender and
      slightly crispy.
    params: [{name: count, type: number, min: 1, max: 4, description: servings}]
    consumes: {vegetables: $count}
    produces: {fried_vegetables: $count}
  cook_bacon:
    description: Fries a number of bacon slices until crispy.
    params: [{name: count, type: number, min: 1, max: 8, description: slices}]
    consumes: {bacon: $count}
    produces: {fried_bacon: $count}
  fry_eggs:
    description: Fries a number of eggs sunny-side up.
    params: [{name: count, type: number, min: 1, max: 6, description: eggs}]
    consumes: {egg: $count}
    produces: {fried_egg: $count}
  grill_mushrooms:
    description: Grills a number of mushrooms until fully cooked and they have released their moisture.
    params: [{name: count, type: number, min: 1, max: 10, description: mushrooms}]
    consumes: {mushrooms: $count}
    produces: {grilled_mushrooms: $count}
  grill_sausages:
    description: Grills a number of sausages until they are thoroughly cooked.
    params: [{name: count, type: number, min: 1, max: 6, description: sausages}]
    consumes: {sausages: $count}
    produces: {grilled_sausages: $count}
  grill_tomatoes:
    description: Grills a number of tomatoes until tender, seasoned to taste.
    params: [{name: count, type: number, min: 1, max: 6, description: tomatoes}]
    consumes: {tomatoes: $count}
    produces: {grilled_tomatoes: $count}
  heat_beans:
    description: Warms a number of portions of canned beans until hot, ready to serve.
    params: [{name: count, type: number, min: 1, max: 4, description: portions}]
    consumes: {beans: $count}
    produces: {heated_beans: $count}
  initiate_sandwich:
    description: Begins assembling a sandwich on the plate, using a slice of toasted bread as the base.
    params: [{name: base, type: item, one_of: [toasted_bread], description: the base slice}]
    consumes: {$base: 1}
    produces: {sandwich: 1}
  inspect_cleanliness:
    description: Visually inspects the cleaned area to ensure that it meets cleanliness standards.
  mop_floor:
    description: Cleans the floor using a mop and a cleaning solution to remove stains and spills.
    consumes: {cleaning_supplies: 1}   # consumed and given back: the supplies must be at hand
    produces: {cleaning_supplies: 1}
  place_on_plate:
    description: Places a number of items (food that is ready to eat) directly onto the serving plate.
    params:
      - {name: item, type: item, kinds: [prepared, toast, topping], description: what to plate}
      - {name: count, type: number, min: 1, max: 10, description: how many}
    consumes: {$item: $count}
  place_on_sandwich:
    description: Adds a number of an ingredient to the sandwich being assembled.
    params:
      - {name: item, type: item, kinds: [prepared, toast, topping], description: what to add}
      - {name: count, type: number, min: 1, max: 4, description: how many}
    consumes: {$item: $count, sandwich: 1}   # needs a sandwich, which it gives back
    produces: {sandwich: 1}
  prepare_tortilla:
    description: Heats a number of tortillas until warm and pliable, ready for assembly.
    params: [{name: count, type: number, min: 1, max: 4, description: tortillas}]
    consumes: {tortilla: $count}
    produces: {prepared_tortilla: $count}
  report_completion:
    description: Signals the completion of the cleaning task and reports the status.
  retrieve_cleaning_supplies:
    description: Gathers all necessary cleaning tools and products needed for the task.
    produces: {cleaning_supplies: 1}
  return_supplies:
    description: >-
      Returns all cleaning tools and products to their original storage locations after the task is
      completed.
    consumes: {cleaning_supplies: 1}
  serve:
    description: Presents the prepared meal or dish to the diners for consumption.
  spread_on_bread:
    # FIX: the reference says "such as butter or jam" (there is no butter, and jam is called jelly) and
    # never says what it makes. Here it turns one slice of toasted bread and one serving of a spread
    # into that spread's toast: avocado -> avocado_toast, jelly -> jelly_toast,
    # peanut_butter -> peanut_butter_toast.
    description: >-
      Spreads a spread (mashed avocado, peanut butter or jelly) evenly on a plain slice of toasted
      bread, making avocado toast, peanut butter toast or jelly toast.
    params: [{name: spread, type: item, kinds: [spread], description: what to spread}]
    consumes: {toasted_bread: 1, $spread: 1}
    produces: {"${spread}_toast": 1}
  toast_bread:
    description: Toasts a number of bread slices until golden brown and crispy.
    params: [{name: count, type: number, min: 1, max: 6, description: slices}]
    consumes: {bread: $count}
    produces: {toasted_bread: $count}
  vacuum_floor:
    description: Uses a vacuum cleaner to remove dirt, dust, and debris from the floor.
    consumes: {cleaning_supplies: 1}   # consumed and given back: the supplies must be at hand
    produces: {cleaning_supplies: 1}

tasks:
  bacon_and_egg_sandwich:
    title: bacon and egg sandwich
    aliases: [bacon egg sandwich, bacon and egg sarnie, egg and bacon sandwich, bacon and egg butty]
    description: >-
      Toasts two slices of bread, fries an egg and bacon, builds the sandwich on one slice with the egg
      and the bacon, tops it with the other slice and serves it.
    steps:
      - toast_bread(2)
      - fry_eggs(1)
      - initiate_sandwich(toasted_bread)
      - place_on_sandwich(fried_egg, 1)
      - cook_bacon(2)
      - place_on_sandwich(fried_bacon, 2)
      - place_on_sandwich(toasted_bread, 1)
      - serve()

  avocado_toast_with_sausage_on_the_side:
    title: avocado toast with sausage on the side
    aliases: [avocado toast, avocado toast with sausage, avocado toast and sausage]
    description: >-
      Toasts a slice of bread and spreads mashed avocado on it, grills a sausage, plates the avocado
      toast with the sausage beside it and serves.
    steps:
      - toast_bread(1)
      # FIX: the reference grills 2 sausages but plates 1; the description says "a grilled sausage".
      - grill_sausages(1)
      - spread_on_bread(avocado)
      # FIX: the reference never plates the avocado toast it makes.
      - place_on_plate(avocado_toast, 1)
      - place_on_plate(grilled_sausages, 1)
      - serve()

  peanut_butter_and_jelly_sandwich:
    title: peanut butter and jelly sandwich
    aliases: [PB&J, PBJ, PB and J, peanut butter and jam sandwich, peanut butter jelly sandwich]
    description: >-
      Toasts two slices of bread, spreads peanut butter on one and jelly on the other, puts them
      together and serves the sandwich.
    # Consistent as written once spread_on_bread turns one slice of toast into one spread toast
    # (the reference spreads twice "on an empty piece of toast" without saying which).
    steps:
      - toast_bread(2)
      - spread_on_bread(peanut_butter)
      - spread_on_bread(jelly)
      - combine_breads(jelly_toast, peanut_butter_toast)
      - serve()

  vegetable_stir_fry_with_rice:
    title: vegetable stir fry with rice
    aliases: [stir fry, vegetable stir fry, stir fry with rice, veggie stir fry, rice and vegetables]
    # FIX: the reference description ends with "adding sauce", but there is no sauce (no ingredient,
    # no step); it is left out.
    description: >-
      Boils a portion of rice, stir-fries a serving of vegetables, plates the rice and vegetables
      together and serves.
    steps:
      - cook_rice(1)
      - fry_vegetables(1)
      - place_on_plate(cooked_rice, 1)
      - place_on_plate(fried_vegetables, 1)
      - serve()

  pancakes_with_maple_syrup_and_berries:
    title: pancakes with maple syrup and berries
    aliases: [pancakes, pancakes with syrup, pancakes with berries, pancake breakfast]
    description: >-
      Cooks three pancakes from batter, plates them, tops them with maple syrup and fresh berries and
      serves.
    steps:
      - cook_pancakes(3)
      - place_on_plate(cooked_pancakes, 3)
      - place_on_plate(maple_syrup, 1)
      - place_on_plate(berries, 1)
      - serve()

  full_english_breakfast:
    title: full English breakfast
    aliases: [full breakfast, English breakfast, fry up, fry-up, full English]
    description: >-
      Grills sausages, tomatoes and mushrooms, fries bacon and an egg, toasts bread and heats beans,
      arranges every part together on one plate and serves a hearty traditional breakfast.
    steps:
      - grill_sausages(2)
      - cook_bacon(2)
      - toast_bread(2)
      - grill_tomatoes(1)
      - grill_mushrooms(3)
      - heat_beans(1)
      - fry_eggs(1)
      - place_on_plate(grilled_sausages, 2)
      - place_on_plate(fried_bacon, 2)
      - place_on_plate(toasted_bread, 2)
      - place_on_plate(grilled_tomatoes, 1)
      - place_on_plate(grilled_mushrooms, 3)
      - place_on_plate(heated_beans, 1)
      - place_on_plate(fried_egg, 1)
      - serve()

  tortilla_with_tomatoes_beans_and_egg_huevos_rancheros:
    title: tortilla with tomatoes beans and egg (huevos rancheros)
    aliases: [huevos rancheros, tortilla with tomatoes beans and egg, ranchero eggs]
    # The reference cooks the egg "to the desired doneness"; fry_eggs only fries sunny-side up.
    description: >-
      Grills a tomato, heats beans and fries an egg sunny-side up, warms a tortilla, then plates the
      tortilla topped with the beans, the tomato and the egg and serves.
    steps:
      - grill_tomatoes(1)
      - heat_beans(1)
      - fry_eggs(1)
      - prepare_tortilla(1)
      - place_on_plate(prepared_tortilla, 1)
      - place_on_plate(heated_beans, 1)
      - place_on_plate(grilled_tomatoes, 1)
      - place_on_plate(fried_egg, 1)
      - serve()

  bean_and_cheese_quesadilla:
    title: bean and cheese quesadilla
    aliases: [quesadilla, cheese quesadilla, bean quesadilla, bean and cheese quesadillas]
    description: >-
      Heats beans and warms a tortilla, fills the tortilla with the beans and grated cheese, cooks it
      until the cheese melts and the outside is golden and crispy, plates it and serves it hot.
    steps:
      - heat_beans(1)
      - prepare_tortilla(1)
      # FIX: the reference plates the prepared tortilla, the heated beans and the cheese here and then
      # cooks the quesadilla from the plate; plating consumes an item, so cook_quesadilla now takes
      # the tortilla, beans and cheese itself and the three place_on_plate steps are gone.
      - cook_quesadilla()
      - place_on_plate(cooked_quesadilla, 1)
      - serve()

  grilled_tomato_and_mushroom_bruschetta:
    title: grilled tomato and mushroom bruschetta
    aliases: [bruschetta, tomato and mushroom bruschetta, mushroom bruschetta, tomato bruschetta]
    description: >-
      Grills tomatoes and mushrooms, toasts two slices of bread, tops each slice with a grilled tomato
      and a grilled mushroom and serves them straight away.
    steps:
      - grill_tomatoes(2)
      - grill_mushrooms(2)
      - toast_bread(2)
      - initiate_sandwich(toasted_bread)
      - place_on_sandwich(grilled_tomatoes, 1)
      - place_on_sandwich(grilled_mushrooms, 1)
      - initiate_sandwich(toasted_bread)
      - place_on_sandwich(grilled_tomatoes, 1)
      - place_on_sandwich(grilled_mushrooms, 1)
      - serve()

  clean_living_room_floor:
    title: clean living room floor
    aliases: [clean the floor, clean the living room, clean floor, vacuum and mop the floor]
    # FIX: the reference description says the floor is swept; the recipe vacuums (there is no sweep
    # action), and it also mentions removing clutter, which no step does. Described as performed.
    description: >-
      Fetches the cleaning supplies, vacuums the living room floor to remove dust and debris, mops it
      clean, puts the supplies away, inspects the result and reports that the floor is clean.
    steps:
      - retrieve_cleaning_supplies()
      - vacuum_floor()
      - mop_floor()
      - return_supplies()
      - inspect_cleanliness()
      - report_completion()
