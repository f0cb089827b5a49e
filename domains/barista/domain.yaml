# yaml-language-server: $schema=../../schemas/domain.schema.json
#
# A robot barista behind a café counter. Every drink is made in a cup taken from the stack: the cup holds
# "drink" (one unit per drink being made), which each adding step needs and gives back, and which
# serve_drink hands over, all the order's drinks at once, as the last step. Grounds, hot water and
# steamed milk are made for the drink in progress and must all go into it: nothing prepared is left over.
# Quantities are in doses (coffee), portions (milk, water), pumps (syrup), spoons and scoops.
domain: barista
title: Café barista
persona:
  name: Mika
  role: >-
    a robot barista at a café counter that makes espresso drinks, teas, chai and hot chocolate in
    several cup sizes, with a choice of milk, syrups and toppings, and serves them to customers
  greeting: Hi, I'm Mika, your barista today. What can I make for you?

limits:
  max_quantity: 4       # no single number argument may exceed this (shots, pumps, portions...)
  max_steps: 24         # enough for two or three drinks in one order

plans:
  end_with: [serve_drink]                  # an order is finished when its drinks are on the counter
  use_up: [prepared, steamed_milk, drink]  # everything made goes into a drink; every drink is served

# Words for a kind of thing: "just a coffee" is a vague request (the robot asks), never one it declines.
vague_words: [coffee, brew, caffeine, refreshment, treat]

item_kinds:
  cup: A clean cup from the stack, by size; every drink is made in one.
  coffee: Whole coffee beans from the grinder's hopper, one dose per shot of espresso.
  tea: A tea bag, steeped in hot water in the cup.
  milk: Cold milk or a plant-based alternative from the fridge, in portions.
  steamed_milk: Milk steamed by the wand for the drink in progress; it must go into a drink.
  syrup: A flavour syrup, added by the pump.
  pantry: A stocked supply behind the counter (water, sugar, ice, chocolate, chai, lids).
  topping: A finishing touch added on top of a drink.
  prepared: Made by an action for the drink in progress (grounds, hot water); it must go into a drink.
  drink: A drink being made in its cup; serve_drink hands it to the customer.

items:
  espresso_cup:
    kind: cup
    description: A small ceramic cup for a single or double espresso.
    synonyms: [espresso cups, demitasse, demitasse cup]
    stock: 12
  small_cup:
    kind: cup
    description: A small 8 oz cup.
    synonyms: [small cups, small, short cup, 8 oz cup]
    stock: 20
  medium_cup:
    kind: cup
    description: A regular 12 oz cup, the default size.
    synonyms: [medium cups, medium, regular cup, regular size, 12 oz cup]
    stock: 20
  large_cup:
    kind: cup
    description: A large 16 oz cup.
    synonyms: [large cups, large, big cup, 16 oz cup]
    stock: 20
  house_blend:
    kind: coffee
    description: The café's house espresso blend, medium roast.
    synonyms: [house beans, coffee beans, espresso beans, regular coffee, caffeinated]
    stock: 40
  decaf:
    kind: coffee
    description: Decaffeinated espresso beans.
    synonyms: [decaf beans, decaffeinated, decaffeinated coffee, decaf coffee]
    stock: 12
  house_blend_grounds:
    kind: prepared
    description: Freshly ground house blend, one dose per shot.
    synonyms: [ground coffee, coffee grounds]
  decaf_grounds:
    kind: prepared
    description: Freshly ground decaf, one dose per shot.
    synonyms: [ground decaf]
  black_tea:
    kind: tea
    description: An English breakfast black tea bag.
    synonyms: [english breakfast tea, breakfast tea, black tea bag, builder's tea]
    stock: 20
  green_tea:
    kind: tea
    description: A Japanese sencha green tea bag.
    synonyms: [sencha, green tea bag]
    stock: 15
  peppermint_tea:
    kind: tea
    description: A caffeine-free peppermint herbal tea bag.
    synonyms: [mint tea, peppermint, herbal tea]
    stock: 15
  whole_milk:
    kind: milk
    description: Full-fat cow's milk, the default milk.
    synonyms: [full fat milk, regular milk, dairy milk, normal milk, milk]
    stock: 20
  skimmed_milk:
    kind: milk
    description: Skimmed cow's milk.
    synonyms: [skim milk, skinny milk, low fat milk, nonfat milk]
    stock: 10
  oat_milk:
    kind: milk
    description: Barista-style oat drink.
    synonyms: [oat, oatly, oat drink]
    stock: 12
  almond_milk:
    kind: milk
    description: Unsweetened almond drink.
    synonyms: [almond, almond drink]
    stock: 8
  soy_milk:
    kind: milk
    description: Soy drink.
    synonyms: [soy, soya, soya milk]
    stock: 8
  steamed_whole_milk:
    kind: steamed_milk
    description: Whole milk steamed to a silky microfoam.
  steamed_skimmed_milk:
    kind: steamed_milk
    description: Skimmed milk steamed to a light, airy foam.
  steamed_oat_milk:
    kind: steamed_milk
    description: Oat drink steamed to a silky microfoam.
  steamed_almond_milk:
    kind: steamed_milk
    description: Almond drink steamed until hot and foamy.
  steamed_soy_milk:
    kind: steamed_milk
    description: Soy drink steamed until hot and foamy.
  vanilla_syrup:
    kind: syrup
    description: Vanilla syrup, one pump per serving.
    synonyms: [vanilla]
    stock: 20
  caramel_syrup:
    kind: syrup
    description: Caramel syrup, one pump per serving.
    synonyms: [caramel]
    stock: 20
  hazelnut_syrup:
    kind: syrup
    description: Hazelnut syrup, one pump per serving.
    synonyms: [hazelnut]
    stock: 20
  pumpkin_spice_syrup:
    kind: syrup
    description: Seasonal pumpkin spice syrup, one pump per serving.
    synonyms: [pumpkin spice, pumpkin]
    stock: 10
  water:
    kind: pantry
    description: Filtered water, one cup-sized portion per unit.
    synonyms: [filtered water, cold water]
    stock: 40
  hot_water:
    kind: prepared
    description: Water heated to just off the boil, one portion per unit.
    synonyms: [boiling water]
  sugar:
    kind: pantry
    description: White sugar, one spoon per unit.
    synonyms: [white sugar, sweetener, sugars]
    stock: 30
  ice:
    kind: pantry
    description: Ice cubes, one scoop per unit.
    synonyms: [ice cubes, cubes of ice]
    stock: 30
  chocolate_powder:
    kind: pantry
    description: Sweetened drinking chocolate powder, one spoon per unit.
    synonyms: [chocolate, cocoa powder, drinking chocolate, hot chocolate powder]
    stock: 20
  chai_concentrate:
    kind: pantry
    description: Spiced black tea concentrate with cinnamon, cardamom and ginger, one portion per unit.
    synonyms: [chai, chai syrup, spiced tea]
    stock: 10
  takeaway_lid:
    kind: pantry
    description: A lid for a takeaway cup.
    synonyms: [lid, lids, takeaway lids, to go lid]
    stock: 40
  whipped_cream:
    kind: topping
    description: A swirl of whipped cream.
    synonyms: [whipped cream on top, cream, whip]
    stock: 10
  cinnamon:
    kind: topping
    description: A dusting of ground cinnamon.
    synonyms: [ground cinnamon, cinnamon dusting]
    stock: 20
  cocoa_dusting:
    kind: topping
    description: A dusting of cocoa powder on the foam.
    synonyms: [cocoa, chocolate dusting, chocolate sprinkles]
    stock: 20
  caramel_drizzle:
    kind: topping
    description: A drizzle of caramel sauce on top.
    synonyms: [caramel sauce, drizzle]
    stock: 10
  marshmallows:
    kind: topping
    description: A handful of mini marshmallows.
    synonyms: [marshmallow, mini marshmallows]
    stock: 10
  drink:
    kind: drink
    description: The drink being made in its cup.
    synonyms: [the drink, order, beverage]

actions:
  take_cup:
    description: >-
      Takes a clean cup of the given size from the stack and puts it under the machine; the drink is made in
      it.
    params: [{name: cup, type: item, kinds: [cup], description: the cup size}]
    consumes: {$cup: 1}
    produces: {drink: 1}
  grind_beans:
    description: Grinds doses of coffee beans, one dose per shot.
    params:
      - {name: coffee, type: item, kinds: [coffee], description: which beans}
      - {name: doses, type: number, min: 1, max: 4, description: doses}
    consumes: {$coffee: $doses}
    produces: {"${coffee}_grounds": $doses}
  pull_shots:
    description: Tamps the ground coffee and pulls shots of espresso straight into the drink's cup.
    params:
      - {name: coffee, type: item, kinds: [coffee], description: which ground beans}
      - {name: shots, type: number, min: 1, max: 4, description: shots}
    consumes: {"${coffee}_grounds": $shots, drink: 1}
    produces: {drink: 1}
  heat_water:
    description: Heats portions of filtered water to just off the boil.
    params: [{name: portions, type: number, min: 1, max: 4, description: portions}]
    consumes: {water: $portions}
    produces: {hot_water: $portions}
  pour_hot_water:
    description: Pours portions of hot water into the drink (for an americano, or to top up).
    params: [{name: portions, type: number, min: 1, max: 3, description: portions}]
    consumes: {hot_water: $portions, drink: 1}
    produces: {drink: 1}
  steep_tea:
    description: Pours a portion of hot water over a tea bag in the cup, steeps it and takes the bag out.
    params: [{name: tea, type: item, kinds: [tea], description: which tea}]
    consumes: {$tea: 1, hot_water: 1, drink: 1}
    produces: {drink: 1}
  steam_milk:
    description: Steams portions of a milk in the jug with the steam wand until hot and foamy.
    params:
      - {name: milk, type: item, kinds: [milk], description: which milk}
      - {name: portions, type: number, min: 1, max: 3, description: portions}
    consumes: {$milk: $portions}
    produces: {"steamed_${milk}": $portions}
  pour_milk:
    description: Pours portions of steamed milk into the drink.
    params:
      - {name: milk, type: item, kinds: [steamed_milk], description: which steamed milk}
      - {name: portions, type: number, min: 1, max: 3, description: portions}
    consumes: {$milk: $portions, drink: 1}
    produces: {drink: 1}
  spoon_foam:
    description: >-
      Spoons a thick layer of foam from a portion of steamed milk onto the drink (for a cappuccino).
    params: [{name: milk, type: item, kinds: [steamed_milk], description: which steamed milk}]
    consumes: {$milk: 1, drink: 1}
    produces: {drink: 1}
  pour_cold_milk:
    description: >-
      Pours portions of cold milk into the drink (for iced drinks, or a splash in tea or an americano).
    params:
      - {name: milk, type: item, kinds: [milk], description: which milk}
      - {name: portions, type: number, min: 1, max: 3, description: portions}
    consumes: {$milk: $portions, drink: 1}
    produces: {drink: 1}
  add_syrup:
    description: Pumps a flavour syrup into the drink.
    params:
      - {name: syrup, type: item, kinds: [syrup], description: which syrup}
      - {name: pumps, type: number, min: 1, max: 4, description: pumps}
    consumes: {$syrup: $pumps, drink: 1}
    produces: {drink: 1}
  add_sugar:
    description: Stirs spoons of sugar into the drink.
    params: [{name: spoons, type: number, min: 1, max: 3, description: spoons}]
    consumes: {sugar: $spoons, drink: 1}
    produces: {drink: 1}
  add_ice:
    description: Adds scoops of ice cubes to the drink.
    params: [{name: scoops, type: number, min: 1, max: 3, description: scoops}]
    consumes: {ice: $scoops, drink: 1}
    produces: {drink: 1}
  add_chocolate:
    description: Stirs spoons of drinking chocolate powder into the drink (for a mocha or a hot chocolate).
    params: [{name: spoons, type: number, min: 1, max: 3, description: spoons}]
    consumes: {chocolate_powder: $spoons, drink: 1}
    produces: {drink: 1}
  add_chai:
    description: Pours portions of spiced chai concentrate into the drink.
    params: [{name: portions, type: number, min: 1, max: 2, description: portions}]
    consumes: {chai_concentrate: $portions, drink: 1}
    produces: {drink: 1}
  blend_drink:
    description: Blends the drink with scoops of ice until smooth and thick (for a frappé).
    params: [{name: scoops, type: number, min: 1, max: 3, description: scoops of ice}]
    consumes: {ice: $scoops, drink: 1}
    produces: {drink: 1}
  add_topping:
    description: Finishes the drink with a topping.
    params: [{name: topping, type: item, kinds: [topping], description: which topping}]
    consumes: {$topping: 1, drink: 1}
    produces: {drink: 1}
  put_on_lid:
    description: Presses a takeaway lid onto the drink's cup.
    consumes: {takeaway_lid: 1, drink: 1}
    produces: {drink: 1}
  serve_drink:
    description: >-
      Puts the finished drinks of the order on the counter and calls the customer; an order is served once,
      with every drink made for it.
    params: [{name: drinks, type: number, min: 1, max: 4, description: drinks in the order}]
    consumes: {drink: $drinks}

tasks:
  espresso:
    title: espresso
    aliases: [an espresso, single espresso, short black, a shot of espresso]
    description: Grinds one dose of the house blend and pulls a single shot into an espresso cup.
    steps:
      - take_cup(espresso_cup)
      - grind_beans(house_blend, 1)
      - pull_shots(house_blend, 1)
      - serve_drink(1)

  americano:
    title: americano
    aliases: [caffe americano, long black, black coffee, an americano]
    description: >-
      Pulls a double shot of the house blend into a medium cup and tops it up with two portions of hot
      water.
    steps:
      - take_cup(medium_cup)
      - grind_beans(house_blend, 2)
      - pull_shots(house_blend, 2)
      - heat_water(2)
      - pour_hot_water(2)
      - serve_drink(1)

  cappuccino:
    title: cappuccino
    aliases: [a cappuccino, cappucino, capuccino, cap]
    description: >-
      Pulls a double shot into a medium cup, adds a portion of steamed whole milk, spoons a thick layer of
      foam on top and dusts it with cocoa.
    steps:
      - take_cup(medium_cup)
      - grind_beans(house_blend, 2)
      - pull_shots(house_blend, 2)
      - steam_milk(whole_milk, 2)
      - pour_milk(steamed_whole_milk, 1)
      - spoon_foam(steamed_whole_milk)
      - add_topping(cocoa_dusting)
      - serve_drink(1)

  caffe_latte:
    title: caffe latte
    aliases: [latte, a latte, cafe latte, caffè latte, milky coffee]
    description: Pulls a double shot into a medium cup and fills it with two portions of steamed whole milk.
    steps:
      - take_cup(medium_cup)
      - grind_beans(house_blend, 2)
      - pull_shots(house_blend, 2)
      - steam_milk(whole_milk, 2)
      - pour_milk(steamed_whole_milk, 2)
      - serve_drink(1)

  flat_white:
    title: flat white
    aliases: [a flat white, flatwhite]
    description: Pulls a double shot into a small cup and adds one portion of silky steamed whole milk.
    steps:
      - take_cup(small_cup)
      - grind_beans(house_blend, 2)
      - pull_shots(house_blend, 2)
      - steam_milk(whole_milk, 1)
      - pour_milk(steamed_whole_milk, 1)
      - serve_drink(1)

  mocha:
    title: mocha
    aliases: [caffe mocha, mochaccino, chocolate coffee, a mocha]
    description: >-
      Stirs a spoon of chocolate into a medium cup, pulls a double shot over it, fills it with two portions
      of steamed whole milk and tops it with whipped cream.
    steps:
      - take_cup(medium_cup)
      - add_chocolate(1)
      - grind_beans(house_blend, 2)
      - pull_shots(house_blend, 2)
      - steam_milk(whole_milk, 2)
      - pour_milk(steamed_whole_milk, 2)
      - add_topping(whipped_cream)
      - serve_drink(1)

  hot_chocolate:
    title: hot chocolate
    aliases: [a hot chocolate, hot cocoa, cocoa drink, chocolate milk]
    description: >-
      Stirs two spoons of chocolate into a medium cup, fills it with two portions of steamed whole milk and
      tops it with whipped cream.
    steps:
      - take_cup(medium_cup)
      - add_chocolate(2)
      - steam_milk(whole_milk, 2)
      - pour_milk(steamed_whole_milk, 2)
      - add_topping(whipped_cream)
      - serve_drink(1)

  chai_latte:
    title: chai latte
    aliases: [a chai latte, chai tea latte, spiced chai]
    description: >-
      Pours a portion of chai concentrate into a medium cup, fills it with two portions of steamed whole milk
      and dusts it with cinnamon.
    steps:
      - take_cup(medium_cup)
      - add_chai(1)
      - steam_milk(whole_milk, 2)
      - pour_milk(steamed_whole_milk, 2)
      - add_topping(cinnamon)
      - serve_drink(1)

  iced_caramel_latte:
    title: iced caramel latte
    aliases: [iced latte, caramel iced latte, an iced caramel latte, iced coffee]
    description: >-
      Fills a large takeaway cup with ice, pulls a double shot over it, adds two pumps of caramel syrup and
      two portions of cold whole milk, drizzles caramel on top and puts on a lid.
    steps:
      - take_cup(large_cup)
      - add_ice(2)
      - grind_beans(house_blend, 2)
      - pull_shots(house_blend, 2)
      - add_syrup(caramel_syrup, 2)
      - pour_cold_milk(whole_milk, 2)
      - add_topping(caramel_drizzle)
      - put_on_lid()
      - serve_drink(1)

  cup_of_english_breakfast_tea:
    title: cup of English breakfast tea
    aliases: [cup of tea, a cup of tea, english breakfast, pot of tea, tea with milk]
    description: >-
      Steeps an English breakfast tea bag in a medium cup of hot water and adds a splash of cold whole milk.
    steps:
      - take_cup(medium_cup)
      - heat_water(1)
      - steep_tea(black_tea)
      - pour_cold_milk(whole_milk, 1)
      - serve_drink(1)
