# yaml-language-server: $schema=../../schemas/domain.schema.json
#
# A hotel service robot. It fetches things from the linen room, the amenity store, the kitchen, the bar and
# the front desk and loads them on its cart ("carried_*", one place each of the cart's eight: cart_space);
# it hands them over at the guest's door (deliver_to_room) or puts them in their place in the room
# (place_in_room). Used linen it swaps out goes in the cart's laundry sack ("used_*") and down the laundry
# chute; trays, dishes and bottles it clears ("collected_*") are dropped off; full bin bags go down the
# rubbish chute. Its tools (vacuum cleaner, cleaning caddy, mop, plunger) are fetched like anything else,
# needed (consumed and given back) by the actions that use them, and put back afterwards. Stock is what
# the hotel has right now: linen and amenities in store, portions the kitchen and the bar can still send
# up, the guest's bags. Every task ends with return_to_station, which needs the whole cart free.
#
# Tasks with `params` take the guest's choice (a kind of pillow, a time, a temperature, how many): a
# parameter without a default is asked about when the request does not say it.
domain: hotel
title: Hotel service robot
persona:
  name: Bellamy
  role: >-
    a hotel service robot that looks after guests' rooms: it brings towels, pillows, toiletries and loan
    equipment, changes linen and cleans, delivers room-service food and drinks, carries luggage, fixes small
    things like bulbs, batteries and blocked drains, sets the room's curtains and thermostat and books
    wake-up knocks
  greeting: Good day, I'm Bellamy, your room service robot. How can I help you?

limits:
  max_quantity: 8       # no single count may exceed this (the cart holds eight things)
  max_steps: 20         # a longer plan is rejected

plans:
  end_with: [return_to_station]                   # back at the station with an empty cart
  use_up: [carried, collected, soiled, waste]      # nothing left on the cart, no used linen or rubbish kept

# Words for a kind of thing or job: "could I get a snack?" is a vague request (the robot asks), never one it declines.
vague_words: [snack, meal, food, bite, refreshment, toiletries, amenities, housekeeping, essentials]

item_kinds:
  linen: Towels, robes, bed linen, pillows and blankets in the linen room.
  amenity: Toiletries and small things in the amenity store that guests keep.
  tray_supply: Supplies for the in-room coffee and tea tray.
  loan: Equipment the hotel lends to guests for their stay.
  tableware: Cutlery, plates, glasses and the like for eating and drinking in the room.
  equipment: One of the robot's tools, kept in the housekeeping cupboard and put back after use.
  supply: Consumables the robot uses up (wipes, cleaners, bin liners, bulbs, batteries, polish).
  dish: A room-service dish the kitchen prepares (stock is how many portions it can still send up).
  beverage: A drink the bar prepares (stock is how many it can still send up).
  front_desk: Something kept at the front desk for the guest.
  luggage: The guest's bags (stock is how many of each the guest has).
  leftover: Something left in the room that the robot clears away.
  carried: Something on the robot's cart; it must be delivered, placed or put back before a task ends.
  collected: Something cleared out of the room, on the cart; it must be dropped off before a task ends.
  soiled: Used linen in the cart's laundry sack; it must be sent to the laundry before a task ends.
  waste: A full bin bag; it must be disposed of.
  capacity: Room on the robot's cart, one place per thing carried.
  bed: A bed in the guest's room.
  surface: A surface in the guest's room the robot can wipe.
  floor: A floor in the guest's room.
  drain: A drain or toilet in the guest's bathroom.
  fixture: A light fitting in the guest's room.
  device: A battery-powered device in the guest's room.
  place: A place in the hotel luggage is taken from or to.

items:

  # -- linen room: towels, robes, bed linen, pillows and blankets
  bath_towel:
    kind: linen
    description: A large white bath towel.
    synonyms: [bath towels, big towel, large towel, towel, towels]
    stock: 8
  hand_towel:
    kind: linen
    description: A small hand towel for the washbasin.
    synonyms: [hand towels, small towel, small towels]
    stock: 8
  face_cloth:
    kind: linen
    description: A square terry face cloth.
    synonyms: [face cloths, washcloth, washcloths, flannel, flannels, face towel]
    stock: 8
  bath_mat:
    kind: linen
    description: A terry bath mat for the bathroom floor.
    synonyms: [bath mats, shower mat, floor mat]
    stock: 6
  pool_towel:
    kind: linen
    description: A large striped towel for the pool or the beach.
    synonyms: [pool towels, beach towel, beach towels]
    stock: 8
  adult_bathrobe:
    kind: linen
    description: "A white waffle bathrobe, adult size."
    synonyms: [bathrobe, bathrobes, robe, robes, dressing gown, adult robe]
    stock: 4
  kids_bathrobe:
    kind: linen
    description: A small bathrobe for a child.
    synonyms: [kids robe, "child's bathrobe", "children's bathrobe", "kids' bathrobe", small bathrobe]
    stock: 2
  slippers:
    kind: linen
    description: "A pair of disposable terry slippers, one pair per unit."
    synonyms: [slipper, pair of slippers, hotel slippers]
    stock: 8
  bed_linen_set:
    kind: linen
    description: "A fresh set of sheets, duvet cover and pillowcases for one bed."
    synonyms: [bed linen, sheets, bed sheets, clean sheets, fresh sheets, linen]
    stock: 6
  pillowcase:
    kind: linen
    description: A clean cotton pillowcase.
    synonyms: [pillowcases, pillow case, pillow cases, pillow slip]
    stock: 8
  feather_pillow:
    kind: linen
    description: A soft goose-feather pillow.
    synonyms: [feather pillows, down pillow, soft pillow]
    stock: 6
  foam_pillow: {kind: linen, description: A firm foam pillow., synonyms: [foam pillows, firm pillow], stock: 6}
  hypoallergenic_pillow:
    kind: linen
    description: A feather-free pillow for guests with allergies.
    synonyms: [hypoallergenic pillows, allergy pillow, anti-allergy pillow, non-feather pillow]
    stock: 4
  memory_foam_pillow:
    kind: linen
    description: A contoured memory-foam pillow.
    synonyms: [memory foam pillows, orthopaedic pillow, neck pillow]
    stock: 4
  wool_blanket:
    kind: linen
    description: A warm woollen blanket.
    synonyms: [blanket, blankets, extra blanket, wool blankets, woollen blanket]
    stock: 6
  light_duvet:
    kind: linen
    description: A thin summer duvet.
    synonyms: [summer duvet, thin duvet, light quilt]
    stock: 3
  winter_duvet:
    kind: linen
    description: "A thick, warm winter duvet."
    synonyms: [thick duvet, warm duvet, heavy duvet, winter quilt]
    stock: 3
  mattress_topper:
    kind: linen
    description: A soft mattress topper that goes under the sheet.
    synonyms: [topper, mattress pad]
    stock: 2
  shower_curtain: {kind: linen, description: A clean shower curtain., synonyms: [shower curtains], stock: 3}
  cot_linen_set:
    kind: linen
    description: Sheets and a small blanket for a baby cot.
    synonyms: [cot sheets, cot linen, crib sheets]
    stock: 3

  # -- amenities: toiletries and small things the guest keeps
  shampoo:
    kind: amenity
    description: "A bottle of the hotel's shampoo."
    synonyms: [shampoos, bottle of shampoo]
    stock: 12
  conditioner: {kind: amenity, description: A bottle of hair conditioner., synonyms: [hair conditioner], stock: 12}
  body_wash: {kind: amenity, description: A bottle of shower gel., synonyms: [shower gel, bath gel], stock: 12}
  soap_bar:
    kind: amenity
    description: A wrapped bar of hand soap.
    synonyms: [soap, bar of soap, soaps, hand soap]
    stock: 12
  body_lotion:
    kind: amenity
    description: A bottle of body lotion.
    synonyms: [lotion, moisturiser, moisturizer, hand cream]
    stock: 8
  toothbrush_kit:
    kind: amenity
    description: A toothbrush with a small tube of toothpaste.
    synonyms: [toothbrush, toothpaste, dental kit, tooth brush, toothbrushes]
    stock: 10
  shaving_kit:
    kind: amenity
    description: A disposable razor with shaving foam.
    synonyms: [razor, razors, shaving foam, shaving cream]
    stock: 8
  sewing_kit:
    kind: amenity
    description: "A small sewing kit with needles, thread and buttons."
    synonyms: [needle and thread, mending kit]
    stock: 6
  shower_cap: {kind: amenity, description: A disposable shower cap., synonyms: [shower caps], stock: 10}
  cotton_pads:
    kind: amenity
    description: A vanity kit of cotton pads and cotton buds.
    synonyms: [cotton wool, cotton buds, cotton balls, vanity kit, q tips]
    stock: 8
  toilet_roll:
    kind: amenity
    description: A roll of toilet paper.
    synonyms: [toilet paper, toilet rolls, loo roll, loo rolls, toilet tissue]
    stock: 12
  tissue_box:
    kind: amenity
    description: A box of paper tissues.
    synonyms: [tissues, box of tissues, kleenex, paper tissues]
    stock: 6
  comb: {kind: amenity, description: A plastic hair comb., synonyms: [hair comb, combs], stock: 6}
  earplugs:
    kind: amenity
    description: "A pair of foam earplugs, one pair per unit."
    synonyms: [ear plugs, earplug, pair of earplugs]
    stock: 10
  eye_mask: {kind: amenity, description: A soft sleep mask., synonyms: [eye shade, eyeshade], stock: 6}
  sanitary_kit:
    kind: amenity
    description: A pack of sanitary towels and tampons.
    synonyms: [sanitary towels, tampons, sanitary pads, feminine hygiene kit]
    stock: 4
  plasters:
    kind: amenity
    description: "A strip of sticking plasters, one strip per unit."
    synonyms: [plaster, band aids, band-aids, bandages]
    stock: 8
  laundry_bag:
    kind: amenity
    description: "A laundry bag with a laundry form, for the laundry service."
    synonyms: [laundry bags, bag for laundry]
    stock: 6
  pillow_chocolate:
    kind: amenity
    description: A wrapped chocolate left on the pillow at turndown.
    synonyms: [turndown chocolate, chocolate on the pillow, chocolates]
    stock: 8

  # -- the in-room coffee and tea tray
  coffee_pods:
    kind: tray_supply
    description: A capsule for the in-room coffee machine.
    synonyms: [coffee capsules, coffee pod, capsules, pods, nespresso pods]
    stock: 12
  tea_bags:
    kind: tray_supply
    description: A tea bag for the in-room kettle.
    synonyms: [tea bag, teabags, teabag]
    stock: 16
  milk_pods:
    kind: tray_supply
    description: A small sealed portion of milk for tea or coffee.
    synonyms: [milk portions, little milks, creamers, milk capsules]
    stock: 16
  sugar_sachets:
    kind: tray_supply
    description: A sachet of sugar or sweetener.
    synonyms: [sugar, sugar packets, sweetener, sweeteners]
    stock: 16

  # -- equipment lent to guests
  hair_dryer: {kind: loan, description: A hair dryer., synonyms: [hairdryer, blow dryer, hair drier], stock: 3}
  iron: {kind: loan, description: A steam iron., synonyms: [clothes iron, steam iron], stock: 3}
  ironing_board: {kind: loan, description: A folding ironing board., synonyms: [iron board], stock: 3}
  desk_fan: {kind: loan, description: An electric desk fan., synonyms: [fan, electric fan, standing fan], stock: 3}
  space_heater:
    kind: loan
    description: A portable electric heater.
    synonyms: [heater, electric heater, portable heater, oil heater]
    stock: 3
  humidifier: {kind: loan, description: A small air humidifier., synonyms: [air humidifier], stock: 2}
  extension_cable:
    kind: loan
    description: An extension lead with four sockets.
    synonyms: [extension lead, extension cord, power strip, multi plug]
    stock: 4
  usb_c_charger:
    kind: loan
    description: A phone charger with a USB-C cable.
    synonyms: [usb c charger, usb-c charger, usb-c cable, type c charger, android charger]
    stock: 4
  lightning_charger:
    kind: loan
    description: "A phone charger with a Lightning cable, for iPhones."
    synonyms: [iphone charger, lightning cable, apple charger]
    stock: 4
  micro_usb_charger:
    kind: loan
    description: "A charger with a micro-USB cable, for older phones."
    synonyms: [micro usb charger, micro usb cable, micro-usb charger]
    stock: 2
  uk_adapter:
    kind: loan
    description: A plug adapter for British plugs.
    synonyms: [uk plug adapter, british adapter, uk plug]
    stock: 3
  us_adapter:
    kind: loan
    description: A plug adapter for American plugs.
    synonyms: [us plug adapter, american adapter, us plug]
    stock: 3
  eu_adapter:
    kind: loan
    description: A plug adapter for European two-pin plugs.
    synonyms: [eu plug adapter, european adapter, continental adapter, eu plug]
    stock: 3
  hdmi_cable:
    kind: loan
    description: An HDMI cable to connect a laptop to the TV.
    synonyms: [hdmi, hdmi lead]
    stock: 2
  umbrella: {kind: loan, description: A large hotel umbrella., synonyms: [umbrellas, brolly], stock: 4}
  yoga_mat: {kind: loan, description: An exercise mat., synonyms: [yoga mats, exercise mat, gym mat], stock: 2}
  kettle: {kind: loan, description: An electric kettle., synonyms: [electric kettle, travel kettle], stock: 2}
  baby_cot:
    kind: loan
    description: A travel cot for a baby.
    synonyms: [cot, crib, travel cot, baby crib]
    stock: 2
  rollaway_bed:
    kind: loan
    description: A folding single bed on wheels.
    synonyms: [rollaway, extra bed, folding bed, camp bed]
    stock: 2
  high_chair:
    kind: loan
    description: "A child's high chair for eating in the room."
    synonyms: [highchair, baby chair]
    stock: 2
  bottle_warmer: {kind: loan, description: An electric baby-bottle warmer., synonyms: [baby bottle warmer], stock: 1}
  step_stool:
    kind: loan
    description: A small step stool for children at the washbasin.
    synonyms: [footstool, small stool, kids stool]
    stock: 2
  reading_lamp:
    kind: loan
    description: A clip-on reading lamp.
    synonyms: [reading light, book light, extra lamp]
    stock: 2
  lint_roller:
    kind: loan
    description: A sticky lint roller for clothes.
    synonyms: [lint brush, clothes roller, fluff roller]
    stock: 3
  shoe_horn: {kind: loan, description: A long shoe horn., synonyms: [shoehorn], stock: 2}
  hangers:
    kind: loan
    description: "A wooden clothes hanger, one per unit."
    synonyms: [hanger, coat hangers, clothes hangers]
    stock: 12
  board_games:
    kind: loan
    description: A box of board games and a deck of cards.
    synonyms: [board game, playing cards, deck of cards, cards]
    stock: 2

  # -- tableware
  cutlery_set:
    kind: tableware
    description: "A wrapped set of knife, fork and spoon."
    synonyms: [cutlery, silverware, utensils, knife and fork, knives and forks]
    stock: 8
  plates:
    kind: tableware
    description: "A clean side plate, one per unit."
    synonyms: [plate, side plates, clean plates]
    stock: 8
  napkins:
    kind: tableware
    description: "A linen napkin, one per unit."
    synonyms: [napkin, serviettes, serviette]
    stock: 12
  mugs:
    kind: tableware
    description: "A clean mug, one per unit."
    synonyms: [mug, coffee mugs, teacups, tea cups]
    stock: 8
  wine_glass: {kind: tableware, description: A wine glass., synonyms: [wine glasses], stock: 8}
  champagne_flute:
    kind: tableware
    description: A champagne flute.
    synonyms: [champagne flutes, champagne glasses, flutes, flute]
    stock: 6
  ice_bucket:
    kind: tableware
    description: An ice bucket filled at the ice machine.
    synonyms: [ice, bucket of ice, ice cubes, ice buckets]
    stock: 4
  bottle_opener:
    kind: tableware
    description: "A waiter's friend: corkscrew and bottle opener in one."
    synonyms: [corkscrew, opener, bottle openers]
    stock: 3
  vase: {kind: tableware, description: A glass flower vase., synonyms: [flower vase, vases], stock: 2}

  # -- the robot's own tools, in the housekeeping cupboard
  vacuum_cleaner: {kind: equipment, description: A cordless vacuum cleaner., synonyms: [vacuum, hoover], stock: 1}
  cleaning_caddy:
    kind: equipment
    description: "A caddy with sprays and cloths; wiping and bathroom cleaning need it at hand."
    synonyms: [caddy, cleaning kit, cleaning supplies]
    stock: 1
  mop:
    kind: equipment
    description: "A spray mop; mopping needs it at hand."
    synonyms: [spray mop, mop and bucket]
    stock: 1
  plunger:
    kind: equipment
    description: "A drain plunger; unblocking a drain needs it at hand."
    synonyms: [drain plunger, sink plunger]
    stock: 1

  # -- supplies the robot uses up
  cleaning_wipes:
    kind: supply
    description: "Disinfectant wipes, one per pass over a surface."
    synonyms: [wipes, disinfectant wipes]
    stock: 30
  bathroom_cleaner:
    kind: supply
    description: "Bathroom cleaning spray, one dose per bathroom."
    synonyms: [bathroom spray, toilet cleaner]
    stock: 6
  floor_cleaner:
    kind: supply
    description: "Floor cleaning solution, one dose per floor mopped."
    synonyms: [floor cleaning solution, mopping liquid]
    stock: 6
  bin_liner:
    kind: supply
    description: An empty bin liner.
    synonyms: [bin liners, bin bags, bin bag, trash bags]
    stock: 10
  air_freshener:
    kind: supply
    description: "Room spray, one spray per unit."
    synonyms: [room spray, air spray, febreze]
    stock: 6
  light_bulb:
    kind: supply
    description: A spare LED light bulb that fits every lamp in the rooms.
    synonyms: [bulb, bulbs, light bulbs, lightbulb]
    stock: 6
  aa_battery:
    kind: supply
    description: "A pair of AA batteries, one pair per unit."
    synonyms: [batteries, aa batteries, battery]
    stock: 12
  shoe_polish:
    kind: supply
    description: "Shoe polish, one dose per pair of shoes."
    synonyms: [polish, boot polish, shoe cream]
    stock: 6

  # -- room-service kitchen (stock: portions the kitchen can still send up tonight)
  continental_breakfast:
    kind: dish
    description: "Croissants, bread rolls, butter, jam and a fruit cup."
    synonyms: [continental, pastry breakfast]
    stock: 6
  full_english_breakfast:
    kind: dish
    description: "Eggs, bacon, sausage, beans, mushrooms, tomato and toast."
    synonyms: [full english, english breakfast, fry up, fry-up, cooked breakfast, full breakfast]
    stock: 6
  vegan_breakfast:
    kind: dish
    description: "Avocado on toast, vegan sausages, beans and grilled tomato."
    synonyms: [plant-based breakfast, plant based breakfast]
    stock: 6
  pancakes:
    kind: dish
    description: A stack of three pancakes with maple syrup.
    synonyms: [pancake, pancake stack, american pancakes]
    stock: 6
  eggs_benedict:
    kind: dish
    description: Two poached eggs and ham on an English muffin with hollandaise.
    synonyms: [eggs benny, egg benedict]
    stock: 6
  omelette:
    kind: dish
    description: A three-egg cheese omelette.
    synonyms: [omelet, cheese omelette, omelettes]
    stock: 6
  porridge:
    kind: dish
    description: A bowl of porridge with honey.
    synonyms: [oatmeal, oats, bowl of porridge]
    stock: 6
  smoked_salmon_bagel:
    kind: dish
    description: A bagel with smoked salmon and cream cheese.
    synonyms: [salmon bagel, bagel, lox bagel]
    stock: 6
  fruit_plate:
    kind: dish
    description: A plate of sliced seasonal fruit.
    synonyms: [fruit platter, sliced fruit, fresh fruit]
    stock: 6
  yoghurt_parfait:
    kind: dish
    description: Greek yoghurt with granola and berries.
    synonyms: [yogurt parfait, yoghurt, yogurt, granola]
    stock: 6
  club_sandwich:
    kind: dish
    description: "A triple-decker chicken, bacon and egg sandwich with crisps."
    synonyms: [club, clubhouse sandwich]
    stock: 6
  blt_sandwich:
    kind: dish
    description: "A bacon, lettuce and tomato sandwich."
    synonyms: [blt, bacon lettuce and tomato, bacon sandwich]
    stock: 6
  grilled_cheese:
    kind: dish
    description: A toasted cheese sandwich.
    synonyms: [cheese toastie, toastie, grilled cheese sandwich, cheese sandwich]
    stock: 6
  margherita_pizza:
    kind: dish
    description: A tomato and mozzarella pizza.
    synonyms: [margherita, cheese pizza, plain pizza]
    stock: 6
  pepperoni_pizza: {kind: dish, description: A pepperoni pizza., synonyms: [pepperoni], stock: 6}
  veggie_pizza:
    kind: dish
    description: A pizza with grilled vegetables.
    synonyms: [vegetarian pizza, vegetable pizza]
    stock: 6
  beef_burger:
    kind: dish
    description: A beef burger with cheese and fries.
    synonyms: [burger, hamburger, cheeseburger, beef burgers]
    stock: 6
  chicken_burger:
    kind: dish
    description: A crispy chicken burger with fries.
    synonyms: [chicken burgers, chicken sandwich]
    stock: 6
  veggie_burger:
    kind: dish
    description: A bean burger with fries.
    synonyms: [vegetarian burger, vegan burger, bean burger]
    stock: 6
  caesar_salad:
    kind: dish
    description: "Romaine, croutons, parmesan and grilled chicken."
    synonyms: [caesar, chicken caesar]
    stock: 6
  greek_salad: {kind: dish, description: "Tomato, cucumber, olives and feta.", synonyms: [feta salad], stock: 6}
  quinoa_salad:
    kind: dish
    description: Quinoa with roast vegetables and a lemon dressing.
    synonyms: [grain bowl, quinoa bowl]
    stock: 6
  tomato_soup: {kind: dish, description: Tomato soup with bread., synonyms: [cream of tomato], stock: 6}
  chicken_noodle_soup:
    kind: dish
    description: Chicken noodle soup.
    synonyms: [chicken soup, noodle soup]
    stock: 6
  minestrone:
    kind: dish
    description: Italian vegetable soup.
    synonyms: [minestrone soup, vegetable soup]
    stock: 6
  chocolate_cake:
    kind: dish
    description: A slice of chocolate fudge cake.
    synonyms: [chocolate fudge cake, slice of chocolate cake, chocolate gateau]
    stock: 6
  cheesecake:
    kind: dish
    description: A slice of New York cheesecake.
    synonyms: [slice of cheesecake, new york cheesecake]
    stock: 6
  ice_cream:
    kind: dish
    description: Three scoops of vanilla ice cream.
    synonyms: [gelato, ice creams, scoop of ice cream, vanilla ice cream]
    stock: 6
  fruit_salad: {kind: dish, description: A bowl of fruit salad., synonyms: [fruit cup], stock: 6}
  kids_pasta:
    kind: dish
    description: A small bowl of pasta with tomato sauce.
    synonyms: [pasta for kids, kids spaghetti, "children's pasta"]
    stock: 6
  chicken_nuggets: {kind: dish, description: Chicken nuggets with fries., synonyms: [nuggets], stock: 6}
  fish_fingers: {kind: dish, description: Fish fingers with peas and fries., synonyms: [fish sticks], stock: 6}
  steak_frites:
    kind: dish
    description: A sirloin steak with fries.
    synonyms: [steak, steak and chips, sirloin]
    stock: 6
  spaghetti_bolognese:
    kind: dish
    description: Spaghetti with beef bolognese sauce.
    synonyms: [spag bol, bolognese, spaghetti]
    stock: 6
  fish_and_chips:
    kind: dish
    description: Battered cod with chips and peas.
    synonyms: [fish n chips, fish supper]
    stock: 6
  chicken_curry:
    kind: dish
    description: Chicken tikka masala with rice and naan.
    synonyms: [curry, tikka masala, chicken tikka]
    stock: 6
  mushroom_risotto: {kind: dish, description: A mushroom and parmesan risotto., synonyms: [risotto], stock: 6}
  french_fries: {kind: dish, description: A bowl of fries., synonyms: [fries, chips, bowl of fries], stock: 6}
  chicken_wings:
    kind: dish
    description: Six spicy chicken wings.
    synonyms: [wings, buffalo wings, hot wings]
    stock: 6
  nachos:
    kind: dish
    description: "Tortilla chips with cheese, salsa and guacamole."
    synonyms: [tortilla chips]
    stock: 6
  cheese_plate:
    kind: dish
    description: Three cheeses with crackers and grapes.
    synonyms: [cheese board, cheese platter, cheeses]
    stock: 6
  cookies:
    kind: dish
    description: A plate of four chocolate-chip cookies.
    synonyms: [cookie, chocolate chip cookies, biscuits]
    stock: 6
  finger_sandwiches:
    kind: dish
    description: A plate of afternoon-tea finger sandwiches.
    synonyms: [tea sandwiches]
    stock: 6
  scones:
    kind: dish
    description: Two scones with clotted cream and jam.
    synonyms: [scone, scones with jam]
    stock: 6

  # -- the bar (stock: what the bar can still send up tonight)
  english_breakfast_tea:
    kind: beverage
    description: A pot of English breakfast tea.
    synonyms: [breakfast tea, english tea, builders tea, black tea]
    stock: 6
  earl_grey: {kind: beverage, description: A pot of Earl Grey tea., synonyms: [earl grey tea], stock: 6}
  green_tea: {kind: beverage, description: A pot of green tea., synonyms: [sencha, jasmine tea], stock: 6}
  chamomile_tea:
    kind: beverage
    description: A pot of chamomile tea.
    synonyms: [chamomile, camomile, camomile tea, herbal tea]
    stock: 6
  filter_coffee_pot:
    kind: beverage
    description: A pot of filter coffee for two cups.
    synonyms: [pot of coffee, filter coffee, cafetiere, french press]
    stock: 6
  espresso: {kind: beverage, description: A double espresso., synonyms: [espressos, shot of espresso], stock: 6}
  cappuccino: {kind: beverage, description: A cappuccino., synonyms: [cappuccinos, capuccino, cappucino], stock: 6}
  decaf_coffee_pot:
    kind: beverage
    description: A pot of decaffeinated filter coffee.
    synonyms: [decaf, decaf coffee, decaffeinated coffee]
    stock: 6
  hot_chocolate: {kind: beverage, description: A mug of hot chocolate., synonyms: [hot cocoa, cocoa], stock: 6}
  warm_milk: {kind: beverage, description: A glass of warm milk., synonyms: [hot milk, glass of warm milk], stock: 6}
  glass_of_milk: {kind: beverage, description: A glass of cold milk., synonyms: [cold milk, milk], stock: 6}
  cola: {kind: beverage, description: A can of cola., synonyms: [coke, pepsi, diet coke, cans of coke], stock: 6}
  lemonade: {kind: beverage, description: A can of lemonade., synonyms: [sprite, lemon soda], stock: 6}
  ginger_ale: {kind: beverage, description: A can of ginger ale., synonyms: [ginger beer], stock: 6}
  orange_juice:
    kind: beverage
    description: A glass of fresh orange juice.
    synonyms: [oj, fresh orange juice, orange]
    stock: 6
  apple_juice: {kind: beverage, description: A glass of apple juice., synonyms: [apple], stock: 6}
  still_water:
    kind: beverage
    description: A bottle of still mineral water.
    synonyms: [still, flat water, still mineral water]
    stock: 6
  sparkling_water:
    kind: beverage
    description: A bottle of sparkling mineral water.
    synonyms: [sparkling, fizzy water, soda water, carbonated water]
    stock: 6
  red_wine:
    kind: beverage
    description: A bottle of house red wine.
    synonyms: [red, merlot, bottle of red, cabernet]
    stock: 6
  white_wine:
    kind: beverage
    description: A bottle of house white wine.
    synonyms: [white, chardonnay, sauvignon blanc, bottle of white]
    stock: 6
  rose_wine:
    kind: beverage
    description: "A bottle of house rosé."
    synonyms: [rose, "rosé", bottle of rose]
    stock: 6
  champagne:
    kind: beverage
    description: A bottle of champagne.
    synonyms: [bubbly, bottle of champagne, prosecco]
    stock: 6
  beer: {kind: beverage, description: A bottle of lager., synonyms: [beers, lager, bottle of beer], stock: 6}
  iced_tea: {kind: beverage, description: A glass of peach iced tea., synonyms: [ice tea, peach iced tea], stock: 6}
  smoothie:
    kind: beverage
    description: A mixed-berry smoothie.
    synonyms: [smoothies, fruit smoothie, berry smoothie]
    stock: 6

  # -- kept at the front desk for the guest
  guest_parcel:
    kind: front_desk
    description: A parcel delivered for the guest.
    synonyms: [parcel, package, my parcel, my package]
    stock: 1
  key_card:
    kind: front_desk
    description: A spare key card for the room.
    synonyms: [key, spare key, room key, keycard, spare key card]
    stock: 4
  national_newspaper:
    kind: front_desk
    description: "Today's national newspaper."
    synonyms: [national paper, daily paper, the times]
    stock: 3
  financial_newspaper:
    kind: front_desk
    description: "Today's financial newspaper."
    synonyms: [financial times, business paper, pink paper]
    stock: 3
  local_newspaper:
    kind: front_desk
    description: "Today's local newspaper."
    synonyms: [local paper, city paper]
    stock: 3
  city_map:
    kind: front_desk
    description: A tourist map of the city.
    synonyms: [map, tourist map, street map]
    stock: 4
  pressed_laundry:
    kind: front_desk
    description: "The guest's clothes back from the laundry, washed and pressed."
    synonyms: [pressed clothes, clean laundry, dry cleaning]
    stock: 1

  # -- the guest's luggage (stock: how many of each the guest has)
  suitcase:
    kind: luggage
    description: A large suitcase.
    synonyms: [suitcases, luggage, my bags, my luggage, my suitcase, my suitcases]
    stock: 3
  carry_on_bag:
    kind: luggage
    description: A small wheeled cabin bag.
    synonyms: [carry on, carry-on, cabin bag, hand luggage, trolley bag]
    stock: 2
  garment_bag:
    kind: luggage
    description: A garment bag with a suit or a dress.
    synonyms: [suit bag, suit carrier, garment bags]
    stock: 1
  backpack: {kind: luggage, description: A backpack., synonyms: [rucksack, backpacks], stock: 2}
  golf_bag: {kind: luggage, description: A golf bag with clubs., synonyms: [golf clubs, golf bags], stock: 1}
  stroller: {kind: luggage, description: A folded baby stroller., synonyms: [pushchair, pram, buggy], stock: 1}

  # -- left in the room, to be cleared away
  room_service_tray:
    kind: leftover
    description: A used room-service tray with its plates.
    synonyms: [tray, trays, breakfast tray, dinner tray]
    stock: 2
  dirty_dishes:
    kind: leftover
    description: "Used plates, cups and glasses, one piece per unit."
    synonyms: [dishes, dirty plates, used dishes, dirty cups, dirty glasses]
    stock: 6
  empty_bottles:
    kind: leftover
    description: "Empty bottles and cans, one per unit."
    synonyms: [bottles, empties, empty cans, empty bottle]
    stock: 4
  guest_laundry:
    kind: leftover
    description: "The guest's filled laundry bag for the laundry service."
    synonyms: [laundry, my laundry, dirty laundry, washing]
    stock: 1

  # -- carried on the robot's cart (each takes one place on it)
  carried_bath_towel: {kind: carried, description: "On the robot's cart: a large white bath towel."}
  carried_hand_towel: {kind: carried, description: "On the robot's cart: a small hand towel for the washbasin."}
  carried_face_cloth: {kind: carried, description: "On the robot's cart: a square terry face cloth."}
  carried_bath_mat: {kind: carried, description: "On the robot's cart: a terry bath mat for the bathroom floor."}
  carried_pool_towel:
    kind: carried
    description: "On the robot's cart: a large striped towel for the pool or the beach."
  carried_adult_bathrobe: {kind: carried, description: "On the robot's cart: a white waffle bathrobe, adult size."}
  carried_kids_bathrobe: {kind: carried, description: "On the robot's cart: a small bathrobe for a child."}
  carried_slippers:
    kind: carried
    description: "On the robot's cart: a pair of disposable terry slippers, one pair per unit."
  carried_bed_linen_set:
    kind: carried
    description: "On the robot's cart: a fresh set of sheets, duvet cover and pillowcases for one bed."
  carried_pillowcase: {kind: carried, description: "On the robot's cart: a clean cotton pillowcase."}
  carried_feather_pillow: {kind: carried, description: "On the robot's cart: a soft goose-feather pillow."}
  carried_foam_pillow: {kind: carried, description: "On the robot's cart: a firm foam pillow."}
  carried_hypoallergenic_pillow:
    kind: carried
    description: "On the robot's cart: a feather-free pillow for guests with allergies."
  carried_memory_foam_pillow: {kind: carried, description: "On the robot's cart: a contoured memory-foam pillow."}
  carried_wool_blanket: {kind: carried, description: "On the robot's cart: a warm woollen blanket."}
  carried_light_duvet: {kind: carried, description: "On the robot's cart: a thin summer duvet."}
  carried_winter_duvet: {kind: carried, description: "On the robot's cart: a thick, warm winter duvet."}
  carried_mattress_topper:
    kind: carried
    description: "On the robot's cart: a soft mattress topper that goes under the sheet."
  carried_shower_curtain: {kind: carried, description: "On the robot's cart: a clean shower curtain."}
  carried_cot_linen_set:
    kind: carried
    description: "On the robot's cart: sheets and a small blanket for a baby cot."
  carried_shampoo: {kind: carried, description: "On the robot's cart: a bottle of the hotel's shampoo."}
  carried_conditioner: {kind: carried, description: "On the robot's cart: a bottle of hair conditioner."}
  carried_body_wash: {kind: carried, description: "On the robot's cart: a bottle of shower gel."}
  carried_soap_bar: {kind: carried, description: "On the robot's cart: a wrapped bar of hand soap."}
  carried_body_lotion: {kind: carried, description: "On the robot's cart: a bottle of body lotion."}
  carried_toothbrush_kit:
    kind: carried
    description: "On the robot's cart: a toothbrush with a small tube of toothpaste."
  carried_shaving_kit: {kind: carried, description: "On the robot's cart: a disposable razor with shaving foam."}
  carried_sewing_kit:
    kind: carried
    description: "On the robot's cart: a small sewing kit with needles, thread and buttons."
  carried_shower_cap: {kind: carried, description: "On the robot's cart: a disposable shower cap."}
  carried_cotton_pads:
    kind: carried
    description: "On the robot's cart: a vanity kit of cotton pads and cotton buds."
  carried_toilet_roll: {kind: carried, description: "On the robot's cart: a roll of toilet paper."}
  carried_tissue_box: {kind: carried, description: "On the robot's cart: a box of paper tissues."}
  carried_comb: {kind: carried, description: "On the robot's cart: a plastic hair comb."}
  carried_earplugs: {kind: carried, description: "On the robot's cart: a pair of foam earplugs, one pair per unit."}
  carried_eye_mask: {kind: carried, description: "On the robot's cart: a soft sleep mask."}
  carried_sanitary_kit: {kind: carried, description: "On the robot's cart: a pack of sanitary towels and tampons."}
  carried_plasters:
    kind: carried
    description: "On the robot's cart: a strip of sticking plasters, one strip per unit."
  carried_laundry_bag:
    kind: carried
    description: "On the robot's cart: a laundry bag with a laundry form, for the laundry service."
  carried_pillow_chocolate:
    kind: carried
    description: "On the robot's cart: a wrapped chocolate left on the pillow at turndown."
  carried_coffee_pods: {kind: carried, description: "On the robot's cart: a capsule for the in-room coffee machine."}
  carried_tea_bags: {kind: carried, description: "On the robot's cart: a tea bag for the in-room kettle."}
  carried_milk_pods:
    kind: carried
    description: "On the robot's cart: a small sealed portion of milk for tea or coffee."
  carried_sugar_sachets: {kind: carried, description: "On the robot's cart: a sachet of sugar or sweetener."}
  carried_hair_dryer: {kind: carried, description: "On the robot's cart: a hair dryer."}
  carried_iron: {kind: carried, description: "On the robot's cart: a steam iron."}
  carried_ironing_board: {kind: carried, description: "On the robot's cart: a folding ironing board."}
  carried_desk_fan: {kind: carried, description: "On the robot's cart: an electric desk fan."}
  carried_space_heater: {kind: carried, description: "On the robot's cart: a portable electric heater."}
  carried_humidifier: {kind: carried, description: "On the robot's cart: a small air humidifier."}
  carried_extension_cable: {kind: carried, description: "On the robot's cart: an extension lead with four sockets."}
  carried_usb_c_charger: {kind: carried, description: "On the robot's cart: a phone charger with a USB-C cable."}
  carried_lightning_charger:
    kind: carried
    description: "On the robot's cart: a phone charger with a Lightning cable, for iPhones."
  carried_micro_usb_charger:
    kind: carried
    description: "On the robot's cart: a charger with a micro-USB cable, for older phones."
  carried_uk_adapter: {kind: carried, description: "On the robot's cart: a plug adapter for British plugs."}
  carried_us_adapter: {kind: carried, description: "On the robot's cart: a plug adapter for American plugs."}
  carried_eu_adapter: {kind: carried, description: "On the robot's cart: a plug adapter for European two-pin plugs."}
  carried_hdmi_cable:
    kind: carried
    description: "On the robot's cart: an HDMI cable to connect a laptop to the TV."
  carried_umbrella: {kind: carried, description: "On the robot's cart: a large hotel umbrella."}
  carried_yoga_mat: {kind: carried, description: "On the robot's cart: an exercise mat."}
  carried_kettle: {kind: carried, description: "On the robot's cart: an electric kettle."}
  carried_baby_cot: {kind: carried, description: "On the robot's cart: a travel cot for a baby."}
  carried_rollaway_bed: {kind: carried, description: "On the robot's cart: a folding single bed on wheels."}
  carried_high_chair:
    kind: carried
    description: "On the robot's cart: a child's high chair for eating in the room."
  carried_bottle_warmer: {kind: carried, description: "On the robot's cart: an electric baby-bottle warmer."}
  carried_step_stool:
    kind: carried
    description: "On the robot's cart: a small step stool for children at the washbasin."
  carried_reading_lamp: {kind: carried, description: "On the robot's cart: a clip-on reading lamp."}
  carried_lint_roller: {kind: carried, description: "On the robot's cart: a sticky lint roller for clothes."}
  carried_shoe_horn: {kind: carried, description: "On the robot's cart: a long shoe horn."}
  carried_hangers: {kind: carried, description: "On the robot's cart: a wooden clothes hanger, one per unit."}
  carried_board_games: {kind: carried, description: "On the robot's cart: a box of board games and a deck of cards."}
  carried_cutlery_set: {kind: carried, description: "On the robot's cart: a wrapped set of knife, fork and spoon."}
  carried_plates: {kind: carried, description: "On the robot's cart: a clean side plate, one per unit."}
  carried_napkins: {kind: carried, description: "On the robot's cart: a linen napkin, one per unit."}
  carried_mugs: {kind: carried, description: "On the robot's cart: a clean mug, one per unit."}
  carried_wine_glass: {kind: carried, description: "On the robot's cart: a wine glass."}
  carried_champagne_flute: {kind: carried, description: "On the robot's cart: a champagne flute."}
  carried_ice_bucket: {kind: carried, description: "On the robot's cart: an ice bucket filled at the ice machine."}
  carried_bottle_opener:
    kind: carried
    description: "On the robot's cart: a waiter's friend: corkscrew and bottle opener in one."
  carried_vase: {kind: carried, description: "On the robot's cart: a glass flower vase."}
  carried_vacuum_cleaner: {kind: carried, description: "On the robot's cart: a cordless vacuum cleaner."}
  carried_cleaning_caddy:
    kind: carried
    description: "On the robot's cart: a caddy with sprays and cloths; wiping and bathroom cleaning need it at hand."
  carried_mop: {kind: carried, description: "On the robot's cart: a spray mop; mopping needs it at hand."}
  carried_plunger:
    kind: carried
    description: "On the robot's cart: a drain plunger; unblocking a drain needs it at hand."
  carried_continental_breakfast:
    kind: carried
    description: "On the robot's cart: croissants, bread rolls, butter, jam and a fruit cup."
  carried_full_english_breakfast:
    kind: carried
    description: "On the robot's cart: eggs, bacon, sausage, beans, mushrooms, tomato and toast."
  carried_vegan_breakfast:
    kind: carried
    description: "On the robot's cart: avocado on toast, vegan sausages, beans and grilled tomato."
  carried_pancakes: {kind: carried, description: "On the robot's cart: a stack of three pancakes with maple syrup."}
  carried_eggs_benedict:
    kind: carried
    description: "On the robot's cart: two poached eggs and ham on an English muffin with hollandaise."
  carried_omelette: {kind: carried, description: "On the robot's cart: a three-egg cheese omelette."}
  carried_porridge: {kind: carried, description: "On the robot's cart: a bowl of porridge with honey."}
  carried_smoked_salmon_bagel:
    kind: carried
    description: "On the robot's cart: a bagel with smoked salmon and cream cheese."
  carried_fruit_plate: {kind: carried, description: "On the robot's cart: a plate of sliced seasonal fruit."}
  carried_yoghurt_parfait:
    kind: carried
    description: "On the robot's cart: greek yoghurt with granola and berries."
  carried_club_sandwich:
    kind: carried
    description: "On the robot's cart: a triple-decker chicken, bacon and egg sandwich with crisps."
  carried_blt_sandwich: {kind: carried, description: "On the robot's cart: a bacon, lettuce and tomato sandwich."}
  carried_grilled_cheese: {kind: carried, description: "On the robot's cart: a toasted cheese sandwich."}
  carried_margherita_pizza: {kind: carried, description: "On the robot's cart: a tomato and mozzarella pizza."}
  carried_pepperoni_pizza: {kind: carried, description: "On the robot's cart: a pepperoni pizza."}
  carried_veggie_pizza: {kind: carried, description: "On the robot's cart: a pizza with grilled vegetables."}
  carried_beef_burger: {kind: carried, description: "On the robot's cart: a beef burger with cheese and fries."}
  carried_chicken_burger: {kind: carried, description: "On the robot's cart: a crispy chicken burger with fries."}
  carried_veggie_burger: {kind: carried, description: "On the robot's cart: a bean burger with fries."}
  carried_caesar_salad:
    kind: carried
    description: "On the robot's cart: romaine, croutons, parmesan and grilled chicken."
  carried_greek_salad: {kind: carried, description: "On the robot's cart: tomato, cucumber, olives and feta."}
  carried_quinoa_salad:
    kind: carried
    description: "On the robot's cart: quinoa with roast vegetables and a lemon dressing."
  carried_tomato_soup: {kind: carried, description: "On the robot's cart: tomato soup with bread."}
  carried_chicken_noodle_soup: {kind: carried, description: "On the robot's cart: chicken noodle soup."}
  carried_minestrone: {kind: carried, description: "On the robot's cart: italian vegetable soup."}
  carried_chocolate_cake: {kind: carried, description: "On the robot's cart: a slice of chocolate fudge cake."}
  carried_cheesecake: {kind: carried, description: "On the robot's cart: a slice of New York cheesecake."}
  carried_ice_cream: {kind: carried, description: "On the robot's cart: three scoops of vanilla ice cream."}
  carried_fruit_salad: {kind: carried, description: "On the robot's cart: a bowl of fruit salad."}
  carried_kids_pasta: {kind: carried, description: "On the robot's cart: a small bowl of pasta with tomato sauce."}
  carried_chicken_nuggets: {kind: carried, description: "On the robot's cart: chicken nuggets with fries."}
  carried_fish_fingers: {kind: carried, description: "On the robot's cart: fish fingers with peas and fries."}
  carried_steak_frites: {kind: carried, description: "On the robot's cart: a sirloin steak with fries."}
  carried_spaghetti_bolognese:
    kind: carried
    description: "On the robot's cart: spaghetti with beef bolognese sauce."
  carried_fish_and_chips: {kind: carried, description: "On the robot's cart: battered cod with chips and peas."}
  carried_chicken_curry: {kind: carried, description: "On the robot's cart: chicken tikka masala with rice and naan."}
  carried_mushroom_risotto: {kind: carried, description: "On the robot's cart: a mushroom and parmesan risotto."}
  carried_french_fries: {kind: carried, description: "On the robot's cart: a bowl of fries."}
  carried_chicken_wings: {kind: carried, description: "On the robot's cart: six spicy chicken wings."}
  carried_nachos:
    kind: carried
    description: "On the robot's cart: tortilla chips with cheese, salsa and guacamole."
  carried_cheese_plate: {kind: carried, description: "On the robot's cart: three cheeses with crackers and grapes."}
  carried_cookies: {kind: carried, description: "On the robot's cart: a plate of four chocolate-chip cookies."}
  carried_finger_sandwiches:
    kind: carried
    description: "On the robot's cart: a plate of afternoon-tea finger sandwiches."
  carried_scones: {kind: carried, description: "On the robot's cart: two scones with clotted cream and jam."}
  carried_english_breakfast_tea: {kind: carried, description: "On the robot's cart: a pot of English breakfast tea."}
  carried_earl_grey: {kind: carried, description: "On the robot's cart: a pot of Earl Grey tea."}
  carried_green_tea: {kind: carried, description: "On the robot's cart: a pot of green tea."}
  carried_chamomile_tea: {kind: carried, description: "On the robot's cart: a pot of chamomile tea."}
  carried_filter_coffee_pot: {kind: carried, description: "On the robot's cart: a pot of filter coffee for two cups."}
  carried_espresso: {kind: carried, description: "On the robot's cart: a double espresso."}
  carried_cappuccino: {kind: carried, description: "On the robot's cart: a cappuccino."}
  carried_decaf_coffee_pot: {kind: carried, description: "On the robot's cart: a pot of decaffeinated filter coffee."}
  carried_hot_chocolate: {kind: carried, description: "On the robot's cart: a mug of hot chocolate."}
  carried_warm_milk: {kind: carried, description: "On the robot's cart: a glass of warm milk."}
  carried_glass_of_milk: {kind: carried, description: "On the robot's cart: a glass of cold milk."}
  carried_cola: {kind: carried, description: "On the robot's cart: a can of cola."}
  carried_lemonade: {kind: carried, description: "On the robot's cart: a can of lemonade."}
  carried_ginger_ale: {kind: carried, description: "On the robot's cart: a can of ginger ale."}
  carried_orange_juice: {kind: carried, description: "On the robot's cart: a glass of fresh orange juice."}
  carried_apple_juice: {kind: carried, description: "On the robot's cart: a glass of apple juice."}
  carried_still_water: {kind: carried, description: "On the robot's cart: a bottle of still mineral water."}
  carried_sparkling_water: {kind: carried, description: "On the robot's cart: a bottle of sparkling mineral water."}
  carried_red_wine: {kind: carried, description: "On the robot's cart: a bottle of house red wine."}
  carried_white_wine: {kind: carried, description: "On the robot's cart: a bottle of house white wine."}
  carried_rose_wine: {kind: carried, description: "On the robot's cart: a bottle of house rosé."}
  carried_champagne: {kind: carried, description: "On the robot's cart: a bottle of champagne."}
  carried_beer: {kind: carried, description: "On the robot's cart: a bottle of lager."}
  carried_iced_tea: {kind: carried, description: "On the robot's cart: a glass of peach iced tea."}
  carried_smoothie: {kind: carried, description: "On the robot's cart: a mixed-berry smoothie."}
  carried_guest_parcel: {kind: carried, description: "On the robot's cart: a parcel delivered for the guest."}
  carried_key_card: {kind: carried, description: "On the robot's cart: a spare key card for the room."}
  carried_national_newspaper: {kind: carried, description: "On the robot's cart: today's national newspaper."}
  carried_financial_newspaper: {kind: carried, description: "On the robot's cart: today's financial newspaper."}
  carried_local_newspaper: {kind: carried, description: "On the robot's cart: today's local newspaper."}
  carried_city_map: {kind: carried, description: "On the robot's cart: a tourist map of the city."}
  carried_pressed_laundry:
    kind: carried
    description: "On the robot's cart: the guest's clothes back from the laundry, washed and pressed."
  carried_suitcase: {kind: carried, description: "On the robot's cart: a large suitcase."}
  carried_carry_on_bag: {kind: carried, description: "On the robot's cart: a small wheeled cabin bag."}
  carried_garment_bag: {kind: carried, description: "On the robot's cart: a garment bag with a suit or a dress."}
  carried_backpack: {kind: carried, description: "On the robot's cart: a backpack."}
  carried_golf_bag: {kind: carried, description: "On the robot's cart: a golf bag with clubs."}
  carried_stroller: {kind: carried, description: "On the robot's cart: a folded baby stroller."}

  # -- collected from the room, on the cart
  collected_room_service_tray:
    kind: collected
    description: "Collected from the room, on the cart: a used room-service tray with its plates."
  collected_dirty_dishes:
    kind: collected
    description: "Collected from the room, on the cart: used plates, cups and glasses, one piece per unit."
  collected_empty_bottles:
    kind: collected
    description: "Collected from the room, on the cart: empty bottles and cans, one per unit."
  collected_guest_laundry:
    kind: collected
    description: "Collected from the room, on the cart: the guest's filled laundry bag for the laundry service."

  # -- used linen in the cart's laundry sack (it goes to the laundry)
  used_bath_towel:
    kind: soiled
    description: Used bath towel taken out of the room.
    synonyms: [used towels, wet towels, dirty towels]
  used_hand_towel: {kind: soiled, description: Used hand towel taken out of the room.}
  used_face_cloth: {kind: soiled, description: Used face cloth taken out of the room.}
  used_bath_mat: {kind: soiled, description: Used bath mat taken out of the room.}
  used_adult_bathrobe: {kind: soiled, description: Used bathrobe taken out of the room.}
  used_pillowcase: {kind: soiled, description: Used pillowcase taken out of the room.}
  used_shower_curtain: {kind: soiled, description: Used shower curtain taken out of the room.}
  used_bed_linen_set:
    kind: soiled
    description: Used bed linen set taken out of the room.
    synonyms: [dirty sheets, used sheets]
  full_bin_bag:
    kind: waste
    description: "A full, tied-up bin bag taken out of the room's bins."
    synonyms: [full bag, full bin bags, rubbish, trash, garbage]
  cart_space:
    kind: capacity
    description: "Room for one thing on the robot's cart; it holds eight."
    synonyms: [cart, trolley, room on the cart]
    stock: 8

  # -- in the guest's room
  main_bed:
    kind: bed
    description: "The room's king-size bed."
    synonyms: [bed, my bed, king bed, double bed, big bed]
  twin_bed:
    kind: bed
    description: "The second, single bed in a twin room."
    synonyms: [single bed, other bed, twin]
  sofa_bed:
    kind: bed
    description: The sofa bed in the sitting area.
    synonyms: [sofabed, pull-out sofa, pull out bed]
  desk: {kind: surface, description: The writing desk., synonyms: [writing desk, work desk]}
  coffee_table:
    kind: surface
    description: The low table in the sitting area.
    synonyms: [table, side table, low table]
  bathroom_counter:
    kind: surface
    description: The bathroom vanity around the washbasin.
    synonyms: [vanity, bathroom counter top, vanity unit]
  bathroom_mirror: {kind: surface, description: The bathroom mirror., synonyms: [mirror]}
  minibar_top: {kind: surface, description: The top of the minibar cabinet., synonyms: [minibar cabinet]}
  bedroom_carpet:
    kind: floor
    description: The carpet of the bedroom and sitting area.
    synonyms: [carpet, bedroom floor, rug]
  bathroom_floor: {kind: floor, description: The tiled bathroom floor., synonyms: [bathroom tiles]}
  balcony: {kind: floor, description: "The balcony's tiled floor.", synonyms: [terrace, balcony floor]}
  entrance_hall:
    kind: floor
    description: "The short hallway inside the room's door."
    synonyms: [entryway, hallway, room entrance]
  sink_drain: {kind: drain, description: "The washbasin's drain.", synonyms: [sink, washbasin, basin, bathroom sink]}
  shower_drain: {kind: drain, description: "The shower's drain.", synonyms: [shower, shower tray]}
  bathtub_drain: {kind: drain, description: "The bathtub's drain.", synonyms: [bath, bathtub, tub]}
  toilet: {kind: drain, description: The toilet., synonyms: [loo, wc, toilet bowl]}
  bedside_lamp: {kind: fixture, description: The lamp on the bedside table., synonyms: [bedside light, bedside lamps]}
  desk_lamp: {kind: fixture, description: The lamp on the desk., synonyms: [desk light]}
  floor_lamp: {kind: fixture, description: The standing lamp in the sitting area., synonyms: [standing lamp]}
  bathroom_light:
    kind: fixture
    description: The light over the bathroom mirror.
    synonyms: [bathroom bulb, light in the bathroom, mirror light]
  ceiling_light:
    kind: fixture
    description: The main ceiling light.
    synonyms: [ceiling lamp, main light, overhead light]
  tv_remote:
    kind: device
    description: The television remote control.
    synonyms: [remote, remote control, telly remote, tv controller]
  ac_remote:
    kind: device
    description: The air-conditioning remote control.
    synonyms: [air con remote, aircon remote, air conditioning remote, climate remote]
  alarm_clock: {kind: device, description: The bedside alarm clock., synonyms: [clock, bedside clock, alarm]}

  # -- places in the hotel
  lobby:
    kind: place
    description: The lobby and its front desk.
    synonyms: [reception, front desk, lobby desk, downstairs]
  guest_room: {kind: place, description: "The guest's room.", synonyms: [my room, the room, upstairs, room]}
  luggage_room:
    kind: place
    description: The left-luggage room behind the bell desk.
    synonyms: [left luggage, luggage storage, storage room, bell desk]
  hotel_entrance:
    kind: place
    description: "The main entrance, where taxis stop."
    synonyms: [taxi, taxi rank, main entrance, entrance]
  car_park:
    kind: place
    description: "The hotel's underground car park."
    synonyms: [parking, garage, my car, parking garage]

actions:
  fetch_from_storage:
    description: >-
      Fetches things from the linen room, the amenity store or the housekeeping cupboard (towels, pillows,
      toiletries, loan equipment, tableware, its own tools) and loads them on its cart.
    params:
      - {name: item, type: item, kinds: [linen, amenity, tray_supply, loan, tableware, equipment], description: what to fetch}
      - {name: count, type: number, min: 1, max: 8, description: how many}
    consumes: {$item: $count, cart_space: $count}
    produces: {"carried_${item}": $count}
  collect_from_kitchen:
    description: Collects room-service dishes from the kitchen pass, covered, and loads them on its cart.
    params:
      - {name: dish, type: item, kinds: [dish], description: which dish}
      - {name: count, type: number, min: 1, max: 4, description: portions}
    consumes: {$dish: $count, cart_space: $count}
    produces: {"carried_${dish}": $count}
  collect_from_bar:
    description: Collects drinks from the bar and loads them on its cart.
    params:
      - {name: drink, type: item, kinds: [beverage], description: which drink}
      - {name: count, type: number, min: 1, max: 6, description: how many}
    consumes: {$drink: $count, cart_space: $count}
    produces: {"carried_${drink}": $count}
  collect_from_front_desk:
    description: Collects something kept for the guest at the front desk (a parcel, a key card, a newspaper).
    params:
      - {name: thing, type: item, kinds: [front_desk], description: what to collect}
      - {name: count, type: number, min: 1, max: 4, description: how many}
    consumes: {$thing: $count, cart_space: $count}
    produces: {"carried_${thing}": $count}
  collect_luggage:
    description: Loads the guest's bags on its cart at a place in the hotel.
    params:
      - {name: bag, type: item, kinds: [luggage], description: which bags}
      - {name: count, type: number, min: 1, max: 4, description: how many}
      - {name: place, type: item, kinds: [place], description: where they are}
    consumes: {$bag: $count, cart_space: $count}
    produces: {"carried_${bag}": $count}
  deliver_luggage:
    description: Unloads bags from its cart at a place in the hotel (the room, the lobby, the luggage room, a taxi).
    params:
      - {name: bag, type: item, one_of: [carried_suitcase, carried_carry_on_bag, carried_garment_bag, carried_backpack, carried_golf_bag, carried_stroller], description: which bags}
      - {name: count, type: number, min: 1, max: 4, description: how many}
      - {name: place, type: item, kinds: [place], description: where they go}
    consumes: {$bag: $count}
    produces: {cart_space: $count}
  deliver_to_room:
    description: Knocks at the guest's door and hands over things from its cart (food, drinks, towels, amenities).
    params:
      - {name: thing, type: item, kinds: [carried], description: what to hand over}
      - {name: count, type: number, min: 1, max: 8, description: how many}
    consumes: {$thing: $count}
    produces: {cart_space: $count}
  place_in_room:
    description: >-
      Lets itself into the room and puts things from its cart in their place (toiletries by the washbasin,
      drinks in the minibar, pods on the coffee tray, a cot by the bed).
    params:
      - {name: thing, type: item, kinds: [carried], description: what to put in place}
      - {name: count, type: number, min: 1, max: 8, description: how many}
    consumes: {$thing: $count}
    produces: {cart_space: $count}
  put_back:
    description: Puts things from its cart back in storage (its tools back in the housekeeping cupboard).
    params:
      - {name: thing, type: item, kinds: [carried], description: what to put back}
      - {name: count, type: number, min: 1, max: 8, description: how many}
    consumes: {$thing: $count}
    produces: {cart_space: $count}
  replace_in_room:
    description: >-
      Swaps used linen in the room (towels, bath mat, bathrobe, pillowcases, shower curtain) for fresh ones
      from its cart; the used ones go in the cart's laundry sack.
    params:
      - {name: item, type: item, one_of: [bath_towel, hand_towel, face_cloth, bath_mat, adult_bathrobe, pillowcase, shower_curtain], description: what to replace}
      - {name: count, type: number, min: 1, max: 4, description: how many}
    consumes: {"carried_${item}": $count}
    produces: {"used_${item}": $count}
  strip_bed:
    description: Strips the used sheets, duvet cover and pillowcases off a bed into the cart's laundry sack.
    params: [{name: bed, type: item, kinds: [bed], description: which bed}]
    consumes: {cart_space: 1}
    produces: {used_bed_linen_set: 1}
  make_bed:
    description: Makes a bed up with a fresh set of bed linen from its cart.
    params: [{name: bed, type: item, kinds: [bed], description: which bed}]
    consumes: {carried_bed_linen_set: 1}
    produces: {cart_space: 1}
  tidy_bed:
    description: Straightens the sheets, plumps the pillows and smooths the duvet of a bed.
    params: [{name: bed, type: item, kinds: [bed], description: which bed}]
  turn_down_bed:
    description: Turns the duvet of a bed down for the night.
    params: [{name: bed, type: item, kinds: [bed], description: which bed}]
  send_to_laundry:
    description: Drops used linen from the cart's laundry sack down the laundry chute.
    params:
      - {name: linen, type: item, kinds: [soiled], description: which used linen}
      - {name: count, type: number, min: 1, max: 8, description: how many}
    consumes: {$linen: $count}
    produces: {cart_space: $count}
  take_away:
    description: Clears things left in the room (trays, dirty dishes, empty bottles, a laundry bag) onto its cart.
    params:
      - {name: thing, type: item, kinds: [leftover], description: what to clear}
      - {name: count, type: number, min: 1, max: 6, description: how many}
    consumes: {$thing: $count, cart_space: $count}
    produces: {"collected_${thing}": $count}
  drop_off:
    description: >-
      Drops collected things where they go: trays and dishes at the kitchen, bottles in the recycling, laundry
      at the hotel laundry.
    params:
      - {name: thing, type: item, kinds: [collected], description: what to drop off}
      - {name: count, type: number, min: 1, max: 6, description: how many}
    consumes: {$thing: $count}
    produces: {cart_space: $count}
  vacuum_floor:
    description: Vacuums a floor of the room; needs the vacuum cleaner at hand.
    params: [{name: floor, type: item, kinds: [floor], description: which floor}]
    consumes: {carried_vacuum_cleaner: 1}
    produces: {carried_vacuum_cleaner: 1}
  mop_floor:
    description: Mops a hard floor with a dose of floor cleaner; needs the mop at hand.
    params: [{name: floor, type: item, kinds: [floor], description: which floor}]
    consumes: {floor_cleaner: 1, carried_mop: 1}
    produces: {carried_mop: 1}
  wipe_surface:
    description: Sprays and wipes a surface clean, one wipe per pass; needs the cleaning caddy at hand.
    params:
      - {name: surface, type: item, kinds: [surface], description: what to wipe}
      - {name: passes, type: number, min: 1, max: 3, description: passes}
    consumes: {cleaning_wipes: $passes, carried_cleaning_caddy: 1}
    produces: {carried_cleaning_caddy: 1}
  clean_bathroom:
    description: >-
      Cleans the toilet, washbasin, shower and bath with a dose of bathroom cleaner; needs the cleaning caddy at
      hand.
    consumes: {bathroom_cleaner: 1, carried_cleaning_caddy: 1}
    produces: {carried_cleaning_caddy: 1}
  empty_bins:
    description: Ties up the bags of the room's bins, lifts them onto its cart and puts fresh liners in.
    params: [{name: bins, type: number, min: 1, max: 3, description: bins}]
    consumes: {bin_liner: $bins, cart_space: $bins}
    produces: {full_bin_bag: $bins}
  dispose_rubbish:
    description: Takes full bin bags from its cart down the rubbish chute.
    params: [{name: bags, type: number, min: 1, max: 3, description: bags}]
    consumes: {full_bin_bag: $bags}
    produces: {cart_space: $bags}
  spray_air_freshener:
    description: Sprays room spray in the room to freshen the air.
    params: [{name: sprays, type: number, min: 1, max: 3, description: sprays}]
    consumes: {air_freshener: $sprays}
  unclog_drain:
    description: Unblocks a drain or the toilet; needs the plunger at hand.
    params: [{name: drain, type: item, kinds: [drain], description: which drain}]
    consumes: {carried_plunger: 1}
    produces: {carried_plunger: 1}
  replace_bulb:
    description: Replaces the blown bulb of a light with a spare one.
    params: [{name: fixture, type: item, kinds: [fixture], description: which light}]
    consumes: {light_bulb: 1}
  replace_batteries:
    description: Puts a fresh pair of AA batteries in a device.
    params: [{name: device, type: item, kinds: [device], description: which device}]
    consumes: {aa_battery: 1}
  set_curtains:
    description: Opens or closes the room's curtains.
    params: [{name: position, type: choice, values: [open, closed], description: open or closed}]
  set_thermostat:
    description: Sets the room's thermostat to a temperature.
    params: [{name: temperature, type: number, unit: degrees, min: 16, max: 28, description: the temperature in degrees Celsius}]
  schedule_wake_up:
    description: Books a wake-up knock; at that time the robot knocks at the door until the guest answers.
    params: [{name: time, type: choice, values: [five_thirty, six, six_thirty, seven, seven_thirty, eight, eight_thirty, nine], description: the wake-up time}]
  polish_shoes:
    description: Collects pairs of shoes left outside the door, polishes them and puts them back.
    params: [{name: pairs, type: number, min: 1, max: 4, description: pairs}]
    consumes: {shoe_polish: $pairs}
  return_to_station:
    description: Goes back to its station by the service lift, which it does only with an empty cart.
    consumes: {cart_space: 8}   # needs the whole cart free, and gives it back
    produces: {cart_space: 8}

tasks:

  # -- towels and bathroom linen
  bring_extra_towels:
    title: bring extra towels
    aliases: [extra towels, more towels, some more towels, spare towels]
    description: Brings two bath towels and two hand towels to the room and hands them over.
    steps:
      - fetch_from_storage(bath_towel, 2)
      - fetch_from_storage(hand_towel, 2)
      - deliver_to_room(carried_bath_towel, 2)
      - deliver_to_room(carried_hand_towel, 2)
      - return_to_station()
  bring_a_bath_towel:
    title: bring a bath towel
    aliases: [a bath towel, another bath towel, one more bath towel]
    description: Brings one bath towel to the room.
    steps:
      - fetch_from_storage(bath_towel, 1)
      - deliver_to_room(carried_bath_towel, 1)
      - return_to_station()
  bring_hand_towels:
    title: bring hand towels
    aliases: [hand towels, some hand towels, more hand towels]
    description: "Brings hand towels to the room, two unless the guest says how many."
    params:
      - {name: count, type: number, min: 1, max: 4, default: 2, description: how many}
    steps:
      - fetch_from_storage(hand_towel, $count)
      - deliver_to_room(carried_hand_towel, $count)
      - return_to_station()
  bring_face_cloths:
    title: bring face cloths
    aliases: [face cloths, washcloths, a flannel, some flannels]
    description: Brings two face cloths to the room.
    steps:
      - fetch_from_storage(face_cloth, 2)
      - deliver_to_room(carried_face_cloth, 2)
      - return_to_station()
  bring_a_bath_mat:
    title: bring a bath mat
    aliases: [a bath mat, another bath mat, a second bath mat]
    description: Brings one extra bath mat to the room and hands it over.
    steps:
      - fetch_from_storage(bath_mat, 1)
      - deliver_to_room(carried_bath_mat, 1)
      - return_to_station()
  replace_the_bath_mat:
    title: replace the bath mat
    aliases: [change the bath mat, swap the bath mat, a new bath mat, fresh bath mat]
    description: >-
      Takes the used bath mat out of the bathroom, puts a fresh one down and sends the used one to the laundry.
    steps:
      - fetch_from_storage(bath_mat, 1)
      - replace_in_room(bath_mat, 1)
      - send_to_laundry(used_bath_mat, 1)
      - return_to_station()
  replace_the_towels:
    title: replace the towels
    aliases: [change the towels, swap the towels, replace all the towels, new towels in the bathroom]
    description: >-
      Swaps the bathroom's two bath towels, two hand towels and two face cloths for fresh ones and sends the
      used ones to the laundry.
    steps:
      - fetch_from_storage(bath_towel, 2)
      - fetch_from_storage(hand_towel, 2)
      - fetch_from_storage(face_cloth, 2)
      - replace_in_room(bath_towel, 2)
      - replace_in_room(hand_towel, 2)
      - replace_in_room(face_cloth, 2)
      - send_to_laundry(used_bath_towel, 2)
      - send_to_laundry(used_hand_towel, 2)
      - send_to_laundry(used_face_cloth, 2)
      - return_to_station()
  replace_the_hand_towels:
    title: replace the hand towels
    aliases: [change the hand towels, fresh hand towels]
    description: Swaps the two hand towels by the washbasin for fresh ones.
    steps:
      - fetch_from_storage(hand_towel, 2)
      - replace_in_room(hand_towel, 2)
      - send_to_laundry(used_hand_towel, 2)
      - return_to_station()
  bring_pool_towels:
    title: bring pool towels
    aliases: [beach towels, towels for the pool, towels for the beach, pool towels]
    description: "Brings pool towels to the room, two unless the guest says how many."
    params:
      - {name: count, type: number, min: 1, max: 4, default: 2, description: how many}
    steps:
      - fetch_from_storage(pool_towel, $count)
      - deliver_to_room(carried_pool_towel, $count)
      - return_to_station()
  bring_a_bathrobe:
    title: bring a bathrobe
    aliases: [a bathrobe, a robe, a dressing gown, another bathrobe]
    description: >-
      Brings a bathrobe to the room: an adult one unless the guest asks for a child's, one unless they say how
      many.
    params:
      - {name: robe, type: item, one_of: [adult_bathrobe, kids_bathrobe], default: adult_bathrobe, description: adult or child size}
      - {name: count, type: number, min: 1, max: 2, default: 1, description: how many}
    steps:
      - fetch_from_storage($robe, $count)
      - deliver_to_room(carried_${robe}, $count)
      - return_to_station()
  replace_the_bathrobe:
    title: replace the bathrobe
    aliases: [change the bathrobe, a fresh bathrobe, a clean robe]
    description: Swaps the used bathrobe in the room for a fresh adult one.
    steps:
      - fetch_from_storage(adult_bathrobe, 1)
      - replace_in_room(adult_bathrobe, 1)
      - send_to_laundry(used_adult_bathrobe, 1)
      - return_to_station()
  bring_slippers:
    title: bring slippers
    aliases: [slippers, a pair of slippers, some slippers, hotel slippers]
    description: Brings two pairs of slippers to the room.
    steps:
      - fetch_from_storage(slippers, 2)
      - deliver_to_room(carried_slippers, 2)
      - return_to_station()
  replace_the_shower_curtain:
    title: replace the shower curtain
    aliases: [change the shower curtain, a new shower curtain]
    description: "Takes down the shower curtain, hangs a clean one and sends the old one to the laundry."
    steps:
      - fetch_from_storage(shower_curtain, 1)
      - replace_in_room(shower_curtain, 1)
      - send_to_laundry(used_shower_curtain, 1)
      - return_to_station()

  # -- beds, pillows and blankets
  bring_a_pillow:
    title: bring a pillow
    aliases: [an extra pillow, another pillow, one more pillow, a pillow, extra pillows]
    description: >-
      Brings extra pillows of the kind the guest chooses (feather, foam, hypoallergenic or memory foam), one
      unless they say how many.
    params:
      - {name: pillow, type: item, one_of: [feather_pillow, foam_pillow, hypoallergenic_pillow, memory_foam_pillow], description: the kind of pillow}
      - {name: count, type: number, min: 1, max: 4, default: 1, description: how many}
    steps:
      - fetch_from_storage($pillow, $count)
      - deliver_to_room(carried_${pillow}, $count)
      - return_to_station()
  bring_an_extra_blanket:
    title: bring an extra blanket
    aliases: [extra blanket, another blanket, a blanket, more blankets, a wool blanket]
    description: Brings one woollen blanket to the room.
    steps:
      - fetch_from_storage(wool_blanket, 1)
      - deliver_to_room(carried_wool_blanket, 1)
      - return_to_station()
  bring_a_duvet:
    title: bring a different duvet
    aliases: [a duvet, another duvet, a different duvet, swap the duvet]
    description: >-
      Brings the duvet the guest chooses, a light summer one or a thick winter one, and puts it on the bed.
    params:
      - {name: duvet, type: item, one_of: [light_duvet, winter_duvet], description: light or winter duvet}
    steps:
      - fetch_from_storage($duvet, 1)
      - place_in_room(carried_${duvet}, 1)
      - return_to_station()
  change_the_bed_sheets:
    title: change the bed sheets
    aliases: [change the sheets, fresh sheets, clean sheets, new sheets, change the bed linen]
    description: >-
      Strips a bed (the main bed unless the guest names another), makes it up with fresh linen and sends the
      used linen to the laundry.
    params:
      - {name: bed, type: item, one_of: [main_bed, twin_bed, sofa_bed], default: main_bed, description: which bed}
    steps:
      - strip_bed($bed)
      - fetch_from_storage(bed_linen_set, 1)
      - make_bed($bed)
      - send_to_laundry(used_bed_linen_set, 1)
      - return_to_station()
  make_the_bed:
    title: make the bed
    aliases: [make my bed, make up the bed, tidy the bed, straighten the bed]
    description: "Straightens the sheets, plumps the pillows and smooths the duvet of the main bed."
    steps:
      - tidy_bed(main_bed)
      - return_to_station()
  turndown_service:
    title: turndown service
    aliases: [turndown, turn down the bed, evening turndown, turn-down service]
    description: "Closes the curtains, turns down the main bed and leaves a chocolate on the pillow."
    steps:
      - set_curtains(closed)
      - turn_down_bed(main_bed)
      - fetch_from_storage(pillow_chocolate, 1)
      - place_in_room(carried_pillow_chocolate, 1)
      - return_to_station()
  set_up_the_sofa_bed:
    title: set up the sofa bed
    aliases: [make up the sofa bed, prepare the sofa bed, open the sofa bed]
    description: Makes up the sofa bed with fresh linen and puts two foam pillows on it.
    steps:
      - fetch_from_storage(bed_linen_set, 1)
      - make_bed(sofa_bed)
      - fetch_from_storage(foam_pillow, 2)
      - place_in_room(carried_foam_pillow, 2)
      - return_to_station()
  bring_a_baby_cot:
    title: bring a baby cot
    aliases: [a cot, a crib, a travel cot, a cot for the baby]
    description: Brings a travel cot with cot linen and sets it up by the bed.
    steps:
      - fetch_from_storage(baby_cot, 1)
      - fetch_from_storage(cot_linen_set, 1)
      - place_in_room(carried_baby_cot, 1)
      - place_in_room(carried_cot_linen_set, 1)
      - return_to_station()
  bring_a_rollaway_bed:
    title: bring a rollaway bed
    aliases: [an extra bed, a folding bed, a camp bed, rollaway]
    description: Brings a rollaway bed with a set of bed linen and sets it up in the room.
    steps:
      - fetch_from_storage(rollaway_bed, 1)
      - fetch_from_storage(bed_linen_set, 1)
      - place_in_room(carried_rollaway_bed, 1)
      - place_in_room(carried_bed_linen_set, 1)
      - return_to_station()
  bring_a_mattress_topper:
    title: bring a mattress topper
    aliases: [mattress topper, a softer mattress, a topper]
    description: Brings a mattress topper and puts it on the main bed.
    steps:
      - fetch_from_storage(mattress_topper, 1)
      - place_in_room(carried_mattress_topper, 1)
      - return_to_station()
  change_the_pillowcases:
    title: change the pillowcases
    aliases: [fresh pillowcases, new pillowcases, change the pillow cases]
    description: Swaps the four pillowcases on the main bed for fresh ones.
    steps:
      - fetch_from_storage(pillowcase, 4)
      - replace_in_room(pillowcase, 4)
      - send_to_laundry(used_pillowcase, 4)
      - return_to_station()
  bring_extra_pillowcases:
    title: bring extra pillowcases
    aliases: [spare pillowcases, extra pillow cases]
    description: Brings two clean pillowcases to the room.
    steps:
      - fetch_from_storage(pillowcase, 2)
      - deliver_to_room(carried_pillowcase, 2)
      - return_to_station()

  # -- toiletries and amenities
  bring_shampoo:
    title: bring shampoo
    aliases: [more shampoo, some shampoo, a bottle of shampoo]
    description: Brings one bottle of shampoo to the room.
    steps:
      - fetch_from_storage(shampoo, 1)
      - deliver_to_room(carried_shampoo, 1)
      - return_to_station()
  bring_conditioner:
    title: bring conditioner
    aliases: [some conditioner, more conditioner]
    description: Brings one bottle of conditioner to the room.
    steps:
      - fetch_from_storage(conditioner, 1)
      - deliver_to_room(carried_conditioner, 1)
      - return_to_station()
  bring_shower_gel:
    title: bring shower gel
    aliases: [some shower gel, more shower gel, body wash]
    description: Brings one bottle of shower gel to the room.
    steps:
      - fetch_from_storage(body_wash, 1)
      - deliver_to_room(carried_body_wash, 1)
      - return_to_station()
  bring_soap:
    title: bring soap
    aliases: [a bar of soap, more soap, some soap]
    description: Brings two bars of soap to the room.
    steps:
      - fetch_from_storage(soap_bar, 2)
      - deliver_to_room(carried_soap_bar, 2)
      - return_to_station()
  bring_body_lotion:
    title: bring body lotion
    aliases: [some lotion, body lotion, moisturiser]
    description: Brings one bottle of body lotion to the room.
    steps:
      - fetch_from_storage(body_lotion, 1)
      - deliver_to_room(carried_body_lotion, 1)
      - return_to_station()
  refill_the_toiletries:
    title: refill the toiletries
    aliases: [restock the toiletries, replace the toiletries, top up the toiletries, new toiletries]
    description: "Puts a fresh shampoo, conditioner, shower gel and bar of soap by the washbasin."
    steps:
      - fetch_from_storage(shampoo, 1)
      - fetch_from_storage(conditioner, 1)
      - fetch_from_storage(body_wash, 1)
      - fetch_from_storage(soap_bar, 1)
      - place_in_room(carried_shampoo, 1)
      - place_in_room(carried_conditioner, 1)
      - place_in_room(carried_body_wash, 1)
      - place_in_room(carried_soap_bar, 1)
      - return_to_station()
  bring_a_toothbrush:
    title: bring a toothbrush
    aliases: [toothbrush and toothpaste, a toothbrush, a dental kit]
    description: Brings a toothbrush with toothpaste.
    steps:
      - fetch_from_storage(toothbrush_kit, 1)
      - deliver_to_room(carried_toothbrush_kit, 1)
      - return_to_station()
  bring_a_shaving_kit:
    title: bring a shaving kit
    aliases: [a razor, shaving kit, something to shave with]
    description: Brings a razor with shaving foam.
    steps:
      - fetch_from_storage(shaving_kit, 1)
      - deliver_to_room(carried_shaving_kit, 1)
      - return_to_station()
  bring_a_sewing_kit:
    title: bring a sewing kit
    aliases: [a sewing kit, a needle and thread]
    description: Brings a sewing kit.
    steps:
      - fetch_from_storage(sewing_kit, 1)
      - deliver_to_room(carried_sewing_kit, 1)
      - return_to_station()
  bring_a_shower_cap:
    title: bring a shower cap
    aliases: [a shower cap]
    description: Brings two shower caps.
    steps:
      - fetch_from_storage(shower_cap, 2)
      - deliver_to_room(carried_shower_cap, 2)
      - return_to_station()
  bring_cotton_pads:
    title: bring cotton pads
    aliases: [a vanity kit, some cotton pads, cotton buds]
    description: Brings a vanity kit of cotton pads and buds.
    steps:
      - fetch_from_storage(cotton_pads, 1)
      - deliver_to_room(carried_cotton_pads, 1)
      - return_to_station()
  bring_toilet_paper:
    title: bring toilet paper
    aliases: [more toilet paper, toilet roll, a toilet roll, loo roll]
    description: Brings two rolls of toilet paper to the door.
    steps:
      - fetch_from_storage(toilet_roll, 2)
      - deliver_to_room(carried_toilet_roll, 2)
      - return_to_station()
  restock_the_toilet_paper:
    title: restock the toilet paper
    aliases: [refill the toilet paper, put new toilet rolls in]
    description: Lets itself in and puts two fresh toilet rolls in the bathroom.
    steps:
      - fetch_from_storage(toilet_roll, 2)
      - place_in_room(carried_toilet_roll, 2)
      - return_to_station()
  bring_tissues:
    title: bring tissues
    aliases: [a box of tissues, some tissues, more tissues]
    description: Brings a box of tissues.
    steps:
      - fetch_from_storage(tissue_box, 1)
      - deliver_to_room(carried_tissue_box, 1)
      - return_to_station()
  bring_a_comb:
    title: bring a comb
    aliases: [a comb, a hair comb]
    description: Brings a comb.
    steps:
      - fetch_from_storage(comb, 1)
      - deliver_to_room(carried_comb, 1)
      - return_to_station()
  bring_earplugs:
    title: bring earplugs
    aliases: [earplugs, ear plugs, some earplugs]
    description: Brings two pairs of earplugs.
    steps:
      - fetch_from_storage(earplugs, 2)
      - deliver_to_room(carried_earplugs, 2)
      - return_to_station()
  bring_an_eye_mask:
    title: bring an eye mask
    aliases: [an eye mask, an eyeshade]
    description: Brings a sleep mask.
    steps:
      - fetch_from_storage(eye_mask, 1)
      - deliver_to_room(carried_eye_mask, 1)
      - return_to_station()
  bring_plasters:
    title: bring plasters
    aliases: [some plasters, band aids, a plaster]
    description: Brings two strips of plasters.
    steps:
      - fetch_from_storage(plasters, 2)
      - deliver_to_room(carried_plasters, 2)
      - return_to_station()
  bring_sanitary_products:
    title: bring sanitary products
    aliases: [sanitary products, tampons, sanitary towels]
    description: Brings a pack of sanitary products.
    steps:
      - fetch_from_storage(sanitary_kit, 1)
      - deliver_to_room(carried_sanitary_kit, 1)
      - return_to_station()
  bring_a_laundry_bag:
    title: bring a laundry bag
    aliases: [a laundry bag, laundry bags]
    description: Brings two laundry bags with laundry forms.
    steps:
      - fetch_from_storage(laundry_bag, 2)
      - deliver_to_room(carried_laundry_bag, 2)
      - return_to_station()

  # -- the coffee and tea tray
  restock_the_coffee_pods:
    title: restock the coffee pods
    aliases: [more coffee pods, refill the coffee capsules, coffee pods]
    description: "Puts coffee pods on the in-room coffee tray, four unless the guest says how many."
    params:
      - {name: count, type: number, min: 1, max: 8, default: 4, description: how many}
    steps:
      - fetch_from_storage(coffee_pods, $count)
      - place_in_room(carried_coffee_pods, $count)
      - return_to_station()
  restock_the_tea_tray:
    title: restock the tea tray
    aliases: [refill the tea tray, restock the hospitality tray, top up the tea and coffee]
    description: "Puts three tea bags, three milk portions and two sugar sachets on the in-room tray."
    steps:
      - fetch_from_storage(tea_bags, 3)
      - fetch_from_storage(milk_pods, 3)
      - fetch_from_storage(sugar_sachets, 2)
      - place_in_room(carried_tea_bags, 3)
      - place_in_room(carried_milk_pods, 3)
      - place_in_room(carried_sugar_sachets, 2)
      - return_to_station()
  bring_extra_milk:
    title: bring extra milk for the tea tray
    aliases: [extra milk, more milk for my tea, more little milks]
    description: Brings four small milk portions to the door.
    steps:
      - fetch_from_storage(milk_pods, 4)
      - deliver_to_room(carried_milk_pods, 4)
      - return_to_station()
  bring_more_tea_bags:
    title: bring more tea bags
    aliases: [more tea bags, some tea bags, extra tea bags]
    description: Brings four tea bags to the door.
    steps:
      - fetch_from_storage(tea_bags, 4)
      - deliver_to_room(carried_tea_bags, 4)
      - return_to_station()

  # -- equipment on loan
  bring_an_iron_and_ironing_board:
    title: bring an iron and ironing board
    aliases: [an iron, an ironing board, iron and board]
    description: Brings a steam iron and an ironing board.
    steps:
      - fetch_from_storage(iron, 1)
      - fetch_from_storage(ironing_board, 1)
      - deliver_to_room(carried_iron, 1)
      - deliver_to_room(carried_ironing_board, 1)
      - return_to_station()
  bring_a_hair_dryer:
    title: bring a hair dryer
    aliases: [a hair dryer, a hairdryer, a blow dryer]
    description: Brings a hair dryer to the room.
    steps:
      - fetch_from_storage(hair_dryer, 1)
      - deliver_to_room(carried_hair_dryer, 1)
      - return_to_station()
  bring_a_fan:
    title: bring a fan
    aliases: [a fan, an electric fan, a desk fan]
    description: Brings an electric desk fan to the room.
    steps:
      - fetch_from_storage(desk_fan, 1)
      - deliver_to_room(carried_desk_fan, 1)
      - return_to_station()
  bring_a_heater:
    title: bring a heater
    aliases: [a heater, a space heater, a portable heater]
    description: Brings a portable electric heater to the room.
    steps:
      - fetch_from_storage(space_heater, 1)
      - deliver_to_room(carried_space_heater, 1)
      - return_to_station()
  bring_a_humidifier:
    title: bring a humidifier
    aliases: [a humidifier]
    description: Brings an air humidifier to the room.
    steps:
      - fetch_from_storage(humidifier, 1)
      - deliver_to_room(carried_humidifier, 1)
      - return_to_station()
  bring_an_extension_cable:
    title: bring an extension cable
    aliases: [an extension lead, an extension cord, a power strip]
    description: Brings an extension lead to the room.
    steps:
      - fetch_from_storage(extension_cable, 1)
      - deliver_to_room(carried_extension_cable, 1)
      - return_to_station()
  bring_an_hdmi_cable:
    title: bring an HDMI cable
    aliases: [an hdmi cable, a cable for the tv]
    description: Brings an HDMI cable to the room.
    steps:
      - fetch_from_storage(hdmi_cable, 1)
      - deliver_to_room(carried_hdmi_cable, 1)
      - return_to_station()
  bring_an_umbrella:
    title: bring an umbrella
    aliases: [an umbrella, a brolly]
    description: Brings a hotel umbrella to the room.
    steps:
      - fetch_from_storage(umbrella, 1)
      - deliver_to_room(carried_umbrella, 1)
      - return_to_station()
  bring_a_yoga_mat:
    title: bring a yoga mat
    aliases: [a yoga mat, an exercise mat]
    description: Brings an exercise mat to the room.
    steps:
      - fetch_from_storage(yoga_mat, 1)
      - deliver_to_room(carried_yoga_mat, 1)
      - return_to_station()
  bring_a_kettle:
    title: bring a kettle
    aliases: [a kettle, an electric kettle]
    description: Brings an electric kettle to the room.
    steps:
      - fetch_from_storage(kettle, 1)
      - deliver_to_room(carried_kettle, 1)
      - return_to_station()
  bring_a_high_chair:
    title: bring a high chair
    aliases: [a high chair, a highchair]
    description: "Brings a child's high chair to the room."
    steps:
      - fetch_from_storage(high_chair, 1)
      - deliver_to_room(carried_high_chair, 1)
      - return_to_station()
  bring_a_bottle_warmer:
    title: bring a bottle warmer
    aliases: [a bottle warmer, a baby bottle warmer]
    description: Brings a baby-bottle warmer to the room.
    steps:
      - fetch_from_storage(bottle_warmer, 1)
      - deliver_to_room(carried_bottle_warmer, 1)
      - return_to_station()
  bring_a_step_stool:
    title: bring a step stool
    aliases: [a step stool, a stool for the kids]
    description: Brings a small step stool to the room.
    steps:
      - fetch_from_storage(step_stool, 1)
      - deliver_to_room(carried_step_stool, 1)
      - return_to_station()
  bring_a_reading_lamp:
    title: bring a reading lamp
    aliases: [a reading lamp, a reading light]
    description: Brings a clip-on reading lamp to the room.
    steps:
      - fetch_from_storage(reading_lamp, 1)
      - deliver_to_room(carried_reading_lamp, 1)
      - return_to_station()
  bring_a_lint_roller:
    title: bring a lint roller
    aliases: [a lint roller, a clothes brush]
    description: Brings a lint roller to the room.
    steps:
      - fetch_from_storage(lint_roller, 1)
      - deliver_to_room(carried_lint_roller, 1)
      - return_to_station()
  bring_a_shoe_horn:
    title: bring a shoe horn
    aliases: [a shoe horn, a shoehorn]
    description: Brings a shoe horn to the room.
    steps:
      - fetch_from_storage(shoe_horn, 1)
      - deliver_to_room(carried_shoe_horn, 1)
      - return_to_station()
  bring_board_games:
    title: bring board games
    aliases: [board games, a board game, a deck of cards, something to play]
    description: Brings the box of board games and cards to the room.
    steps:
      - fetch_from_storage(board_games, 1)
      - deliver_to_room(carried_board_games, 1)
      - return_to_station()
  bring_a_phone_charger:
    title: bring a phone charger
    aliases: [a charger, a phone charger, a charging cable, a charger for my phone]
    description: "Brings the phone charger the guest needs: USB-C, Lightning (iPhone) or micro-USB."
    params:
      - {name: charger, type: item, one_of: [usb_c_charger, lightning_charger, micro_usb_charger], description: which plug the phone takes}
    steps:
      - fetch_from_storage($charger, 1)
      - deliver_to_room(carried_${charger}, 1)
      - return_to_station()
  bring_a_plug_adapter:
    title: bring a plug adapter
    aliases: [an adapter, a plug adapter, a travel adapter, a power adapter]
    description: "Brings the plug adapter the guest needs: for British, American or European plugs."
    params:
      - {name: adapter, type: item, one_of: [uk_adapter, us_adapter, eu_adapter], description: which plugs it takes}
    steps:
      - fetch_from_storage($adapter, 1)
      - deliver_to_room(carried_${adapter}, 1)
      - return_to_station()
  bring_hangers:
    title: bring hangers
    aliases: [more hangers, extra hangers, some coat hangers, hangers]
    description: "Brings clothes hangers, four unless the guest says how many."
    params:
      - {name: count, type: number, min: 1, max: 8, default: 4, description: how many}
    steps:
      - fetch_from_storage(hangers, $count)
      - deliver_to_room(carried_hangers, $count)
      - return_to_station()

  # -- tableware and ice
  bring_wine_glasses:
    title: bring wine glasses
    aliases: [wine glasses, two wine glasses, glasses for wine]
    description: Brings two wine glasses.
    steps:
      - fetch_from_storage(wine_glass, 2)
      - deliver_to_room(carried_wine_glass, 2)
      - return_to_station()
  bring_a_bottle_opener:
    title: bring a bottle opener
    aliases: [a corkscrew, a bottle opener, an opener]
    description: Brings a corkscrew and bottle opener.
    steps:
      - fetch_from_storage(bottle_opener, 1)
      - deliver_to_room(carried_bottle_opener, 1)
      - return_to_station()
  bring_ice:
    title: bring a bucket of ice
    aliases: [ice, some ice, an ice bucket, a bucket of ice]
    description: "Brings ice buckets filled at the ice machine, one unless the guest says how many."
    params:
      - {name: count, type: number, min: 1, max: 2, default: 1, description: how many}
    steps:
      - fetch_from_storage(ice_bucket, $count)
      - deliver_to_room(carried_ice_bucket, $count)
      - return_to_station()
  bring_extra_cutlery:
    title: bring extra cutlery
    aliases: [extra cutlery, more cutlery, knives and forks, some cutlery]
    description: Brings two cutlery sets.
    steps:
      - fetch_from_storage(cutlery_set, 2)
      - deliver_to_room(carried_cutlery_set, 2)
      - return_to_station()
  bring_plates:
    title: bring some plates
    aliases: [plates, some plates, extra plates]
    description: Brings four side plates.
    steps:
      - fetch_from_storage(plates, 4)
      - deliver_to_room(carried_plates, 4)
      - return_to_station()
  bring_a_vase:
    title: bring a vase
    aliases: [a vase, a vase for flowers, a flower vase]
    description: Brings a flower vase.
    steps:
      - fetch_from_storage(vase, 1)
      - deliver_to_room(carried_vase, 1)
      - return_to_station()
  bring_napkins:
    title: bring napkins
    aliases: [napkins, some napkins, serviettes]
    description: Brings four napkins.
    steps:
      - fetch_from_storage(napkins, 4)
      - deliver_to_room(carried_napkins, 4)
      - return_to_station()
  bring_mugs:
    title: bring mugs
    aliases: [mugs, two mugs, some mugs, extra mugs]
    description: Brings two clean mugs.
    steps:
      - fetch_from_storage(mugs, 2)
      - deliver_to_room(carried_mugs, 2)
      - return_to_station()

  # -- cleaning
  clean_the_room:
    title: clean the room
    aliases: [clean my room, service the room, make up the room, full clean, room cleaning]
    description: "Vacuums the carpet, wipes the desk and coffee table, cleans the bathroom and empties the two bins."
    steps:
      - fetch_from_storage(vacuum_cleaner, 1)
      - vacuum_floor(bedroom_carpet)
      - put_back(carried_vacuum_cleaner, 1)
      - fetch_from_storage(cleaning_caddy, 1)
      - wipe_surface(desk, 1)
      - wipe_surface(coffee_table, 1)
      - clean_bathroom()
      - put_back(carried_cleaning_caddy, 1)
      - empty_bins(2)
      - dispose_rubbish(2)
      - return_to_station()
  vacuum_the_room:
    title: vacuum the room
    aliases: [vacuum the carpet, hoover the room, hoover the carpet, vacuum my room]
    description: Vacuums the bedroom carpet and puts the vacuum cleaner back.
    steps:
      - fetch_from_storage(vacuum_cleaner, 1)
      - vacuum_floor(bedroom_carpet)
      - put_back(carried_vacuum_cleaner, 1)
      - return_to_station()
  clean_the_bathroom:
    title: clean the bathroom
    aliases: [scrub the bathroom, bathroom clean, clean the toilet and shower]
    description: "Cleans the toilet, washbasin, shower and bath and wipes the bathroom mirror."
    steps:
      - fetch_from_storage(cleaning_caddy, 1)
      - clean_bathroom()
      - wipe_surface(bathroom_mirror, 1)
      - put_back(carried_cleaning_caddy, 1)
      - return_to_station()
  wipe_a_surface:
    title: wipe down a surface
    aliases: [wipe down, give it a wipe, wipe it down, wipe the surfaces]
    description: >-
      Sprays and wipes the surface the guest names clean, two passes: the desk, the coffee table, the bathroom
      counter, the mirror or the minibar top.
    params:
      - {name: surface, type: item, one_of: [desk, coffee_table, bathroom_counter, bathroom_mirror, minibar_top], description: what to wipe}
    steps:
      - fetch_from_storage(cleaning_caddy, 1)
      - wipe_surface($surface, 2)
      - put_back(carried_cleaning_caddy, 1)
      - return_to_station()
  empty_the_bins:
    title: empty the bins
    aliases: [empty the bin, take out the rubbish, take the trash out, empty the wastebaskets]
    description: "Empties the room's two bins, puts fresh liners in and takes the bags down the rubbish chute."
    steps:
      - empty_bins(2)
      - dispose_rubbish(2)
      - return_to_station()
  take_away_the_tray:
    title: take away the room-service tray
    aliases: [collect the tray, pick up the tray, take the tray away, clear the tray]
    description: Takes the used room-service tray back to the kitchen.
    steps:
      - take_away(room_service_tray, 1)
      - drop_off(collected_room_service_tray, 1)
      - return_to_station()
  collect_the_dirty_dishes:
    title: collect the dirty dishes
    aliases: [take the dishes away, clear the dishes, collect the plates]
    description: "Takes four dirty plates, cups and glasses back to the kitchen."
    steps:
      - take_away(dirty_dishes, 4)
      - drop_off(collected_dirty_dishes, 4)
      - return_to_station()
  clear_away_the_empty_bottles:
    title: clear away the empty bottles
    aliases: [take the empties, remove the empty bottles, take away the bottles]
    description: Takes four empty bottles and cans to the recycling.
    steps:
      - take_away(empty_bottles, 4)
      - drop_off(collected_empty_bottles, 4)
      - return_to_station()
  freshen_the_air:
    title: freshen the air in the room
    aliases: [spray some air freshener, freshen up the room, air freshener]
    description: Sprays room spray once to freshen the air.
    steps:
      - spray_air_freshener(1)
      - return_to_station()
  tidy_the_room:
    title: tidy the room
    aliases: [quick tidy, tidy up, a light tidy, tidy up my room]
    description: "Makes the bed, takes away the room-service tray and empties one bin."
    steps:
      - tidy_bed(main_bed)
      - take_away(room_service_tray, 1)
      - drop_off(collected_room_service_tray, 1)
      - empty_bins(1)
      - dispose_rubbish(1)
      - return_to_station()
  unblock_a_drain:
    title: unblock a drain
    aliases: [unclog the drain, unblock the drain, the drain is blocked, a blocked drain]
    description: >-
      Unblocks the drain the guest names with the plunger: the washbasin, the shower, the bath or the toilet.
    params:
      - {name: drain, type: item, one_of: [sink_drain, shower_drain, bathtub_drain, toilet], description: which drain}
    steps:
      - fetch_from_storage(plunger, 1)
      - unclog_drain($drain)
      - put_back(carried_plunger, 1)
      - return_to_station()
  mop_the_floor:
    title: mop the floor
    aliases: [mop the tiles, wash the floor, give the floor a mop]
    description: "Mops the hard floor the guest names: the bathroom floor, the balcony or the entrance hall."
    params:
      - {name: floor, type: item, one_of: [bathroom_floor, balcony, entrance_hall], description: which floor}
    steps:
      - fetch_from_storage(mop, 1)
      - mop_floor($floor)
      - put_back(carried_mop, 1)
      - return_to_station()

  # -- small repairs and room settings
  replace_a_light_bulb:
    title: replace a light bulb
    aliases: [change a light bulb, a bulb has gone, a new light bulb, fix the light]
    description: Replaces the blown bulb of the light the guest names.
    params:
      - {name: fixture, type: item, one_of: [bedside_lamp, desk_lamp, floor_lamp, bathroom_light, ceiling_light], description: which light}
    steps:
      - replace_bulb($fixture)
      - return_to_station()
  replace_the_batteries:
    title: replace the batteries
    aliases: [new batteries, change the batteries, batteries for the remote]
    description: >-
      Puts fresh batteries in the device the guest names: the TV remote, the air-conditioning remote or the
      alarm clock.
    params:
      - {name: device, type: item, one_of: [tv_remote, ac_remote, alarm_clock], description: which device}
    steps:
      - replace_batteries($device)
      - return_to_station()
  set_the_room_temperature:
    title: set the room temperature
    aliases: [change the temperature, set the thermostat, adjust the heating, adjust the air conditioning]
    description: "Sets the room's thermostat to the temperature the guest asks for (16 to 28 degrees)."
    params:
      - {name: temperature, type: number, min: 16, max: 28, unit: degrees, description: degrees Celsius}
    steps:
      - set_thermostat($temperature)
      - return_to_station()
  set_the_curtains:
    title: open or close the curtains
    aliases: [the curtains, do the curtains, draw the curtains]
    description: "Opens or closes the room's curtains, as the guest says."
    params:
      - {name: position, type: choice, values: [open, closed], description: open or closed}
    steps:
      - set_curtains($position)
      - return_to_station()
  book_a_wake_up_call:
    title: book a wake-up call
    aliases: [wake-up call, wake up call, wake me up, a wake-up knock, morning call]
    description: Books a wake-up knock at the time the guest chooses.
    params:
      - {name: time, type: choice, values: [five_thirty, six, six_thirty, seven, seven_thirty, eight, eight_thirty, nine], description: the wake-up time}
    steps:
      - schedule_wake_up($time)
      - return_to_station()
  wake_up_call_with_coffee:
    title: wake-up call with coffee
    aliases: [wake me up with coffee, wake-up coffee, coffee with my wake-up call]
    description: Books a wake-up knock at the time the guest chooses and brings a pot of filter coffee with it.
    params:
      - {name: time, type: choice, values: [five_thirty, six, six_thirty, seven, seven_thirty, eight, eight_thirty, nine], description: the wake-up time}
    steps:
      - schedule_wake_up($time)
      - collect_from_bar(filter_coffee_pot, 1)
      - deliver_to_room(carried_filter_coffee_pot, 1)
      - return_to_station()
  polish_my_shoes:
    title: polish my shoes
    aliases: [shoe shine, shine my shoes, clean my shoes, polish shoes]
    description: >-
      Collects the shoes left outside the door, polishes them and puts them back: one pair unless the guest says
      how many.
    params:
      - {name: pairs, type: number, min: 1, max: 4, default: 1, description: pairs of shoes}
    steps:
      - polish_shoes($pairs)
      - return_to_station()
  collect_my_laundry:
    title: collect my laundry
    aliases: [laundry service, pick up my laundry, take my laundry, send my clothes to the laundry]
    description: "Collects the guest's filled laundry bag and takes it to the hotel laundry."
    steps:
      - take_away(guest_laundry, 1)
      - drop_off(collected_guest_laundry, 1)
      - return_to_station()
  bring_back_my_laundry:
    title: bring back my laundry
    aliases: [return my laundry, my clean clothes, my pressed clothes]
    description: "Collects the guest's washed and pressed clothes from the front desk and brings them up."
    steps:
      - collect_from_front_desk(pressed_laundry, 1)
      - deliver_to_room(carried_pressed_laundry, 1)
      - return_to_station()

  # -- front desk
  bring_my_parcel:
    title: bring my parcel
    aliases: [my package, bring up my package, deliver my parcel, bring up my delivery]
    description: Collects the parcel waiting for the guest at the front desk and brings it up.
    steps:
      - collect_from_front_desk(guest_parcel, 1)
      - deliver_to_room(carried_guest_parcel, 1)
      - return_to_station()
  bring_a_spare_key_card:
    title: bring a spare key card
    aliases: [a spare key, a new key card, a replacement key, another room key]
    description: Collects a spare key card from the front desk and brings it up.
    steps:
      - collect_from_front_desk(key_card, 1)
      - deliver_to_room(carried_key_card, 1)
      - return_to_station()
  bring_a_newspaper:
    title: bring a newspaper
    aliases: [a newspaper, the paper, a morning paper, "today's paper"]
    description: "Brings the newspaper the guest chooses from the front desk: national, financial or local."
    params:
      - {name: paper, type: item, one_of: [national_newspaper, financial_newspaper, local_newspaper], description: which newspaper}
    steps:
      - collect_from_front_desk($paper, 1)
      - deliver_to_room(carried_${paper}, 1)
      - return_to_station()
  bring_a_city_map:
    title: bring a city map
    aliases: [a map, a city map, a tourist map]
    description: Brings a tourist map of the city from the front desk.
    steps:
      - collect_from_front_desk(city_map, 1)
      - deliver_to_room(carried_city_map, 1)
      - return_to_station()

  # -- luggage
  bring_my_bags_up:
    title: bring my bags up
    aliases: [bring my luggage up, carry my suitcases up, bring up my luggage, take my bags to my room]
    description: >-
      Brings the guest's suitcases up to the room from the lobby (or from the luggage room, if the guest says
      so), two unless they say how many.
    params:
      - {name: from, type: item, one_of: [lobby, luggage_room], default: lobby, description: where the bags are}
      - {name: count, type: number, min: 1, max: 3, default: 2, description: suitcases}
    steps:
      - collect_luggage(suitcase, $count, $from)
      - deliver_luggage(carried_suitcase, $count, guest_room)
      - return_to_station()
  take_my_bags_down:
    title: take my bags down
    aliases: [bring my luggage down, take my luggage down, my bags down to reception, store my luggage, bags to the taxi]
    description: >-
      Takes the guest's suitcases from the room down to the lobby, the luggage room or a taxi at the entrance
      (the lobby unless the guest says otherwise), two unless they say how many.
    params:
      - {name: to, type: item, one_of: [lobby, luggage_room, hotel_entrance], default: lobby, description: where they go}
      - {name: count, type: number, min: 1, max: 3, default: 2, description: suitcases}
    steps:
      - collect_luggage(suitcase, $count, guest_room)
      - deliver_luggage(carried_suitcase, $count, $to)
      - return_to_station()
  bring_up_my_garment_bag:
    title: bring up my garment bag
    aliases: [my garment bag, my suit bag]
    description: "Brings the guest's garment bag from the lobby to the room."
    steps:
      - collect_luggage(garment_bag, 1, lobby)
      - deliver_luggage(carried_garment_bag, 1, guest_room)
      - return_to_station()
  bring_up_the_stroller:
    title: bring up the stroller
    aliases: [the pushchair, the pram, bring up the buggy]
    description: "Brings the guest's folded stroller from the lobby to the room."
    steps:
      - collect_luggage(stroller, 1, lobby)
      - deliver_luggage(carried_stroller, 1, guest_room)
      - return_to_station()
  take_my_golf_bag_to_the_car:
    title: take my golf bag to the car
    aliases: [golf clubs to the car, my golf bag]
    description: "Takes the guest's golf bag from the room to the car park."
    steps:
      - collect_luggage(golf_bag, 1, guest_room)
      - deliver_luggage(carried_golf_bag, 1, car_park)
      - return_to_station()

  # -- room service: food
  order_breakfast:
    title: order breakfast
    aliases: [breakfast in bed, breakfast in my room, room service breakfast, breakfast please]
    description: >-
      Brings up the breakfast the guest chooses (continental, full English or vegan) with a set of cutlery per
      breakfast, one unless they say how many.
    params:
      - {name: breakfast, type: item, one_of: [continental_breakfast, full_english_breakfast, vegan_breakfast], description: which breakfast}
      - {name: count, type: number, min: 1, max: 4, default: 1, description: how many}
    steps:
      - fetch_from_storage(cutlery_set, $count)
      - collect_from_kitchen($breakfast, $count)
      - deliver_to_room(carried_cutlery_set, $count)
      - deliver_to_room(carried_${breakfast}, $count)
      - return_to_station()
  order_pancakes:
    title: pancakes
    aliases: [pancakes with syrup, a stack of pancakes]
    description: "Brings up one portion from the kitchen: a stack of three pancakes with maple syrup."
    steps:
      - collect_from_kitchen(pancakes, 1)
      - deliver_to_room(carried_pancakes, 1)
      - return_to_station()
  order_eggs_benedict:
    title: eggs benedict
    aliases: [eggs benny]
    description: >-
      Brings up one portion from the kitchen: two poached eggs and ham on an English muffin with hollandaise.
    steps:
      - collect_from_kitchen(eggs_benedict, 1)
      - deliver_to_room(carried_eggs_benedict, 1)
      - return_to_station()
  order_an_omelette:
    title: an omelette
    aliases: [cheese omelette, omelette]
    description: "Brings up one portion from the kitchen: a three-egg cheese omelette."
    steps:
      - collect_from_kitchen(omelette, 1)
      - deliver_to_room(carried_omelette, 1)
      - return_to_station()
  order_porridge:
    title: porridge
    aliases: [a bowl of porridge, oatmeal]
    description: "Brings up one portion from the kitchen: a bowl of porridge with honey."
    steps:
      - collect_from_kitchen(porridge, 1)
      - deliver_to_room(carried_porridge, 1)
      - return_to_station()
  order_a_salmon_bagel:
    title: smoked salmon bagel
    aliases: [salmon bagel, a bagel with salmon]
    description: "Brings up one portion from the kitchen: a bagel with smoked salmon and cream cheese."
    steps:
      - collect_from_kitchen(smoked_salmon_bagel, 1)
      - deliver_to_room(carried_smoked_salmon_bagel, 1)
      - return_to_station()
  order_a_fruit_plate:
    title: fruit plate
    aliases: [fruit platter, some fresh fruit, a plate of fruit]
    description: "Brings up one portion from the kitchen: a plate of sliced seasonal fruit."
    steps:
      - collect_from_kitchen(fruit_plate, 1)
      - deliver_to_room(carried_fruit_plate, 1)
      - return_to_station()
  order_a_yoghurt_parfait:
    title: yoghurt parfait
    aliases: [yoghurt with granola, yogurt and granola]
    description: "Brings up one portion from the kitchen: greek yoghurt with granola and berries."
    steps:
      - collect_from_kitchen(yoghurt_parfait, 1)
      - deliver_to_room(carried_yoghurt_parfait, 1)
      - return_to_station()
  order_steak_frites:
    title: steak frites
    aliases: [steak and chips, a steak]
    description: "Brings up one portion from the kitchen: a sirloin steak with fries."
    steps:
      - collect_from_kitchen(steak_frites, 1)
      - deliver_to_room(carried_steak_frites, 1)
      - return_to_station()
  order_spaghetti_bolognese:
    title: spaghetti bolognese
    aliases: [spag bol, spaghetti]
    description: "Brings up one portion from the kitchen: spaghetti with beef bolognese sauce."
    steps:
      - collect_from_kitchen(spaghetti_bolognese, 1)
      - deliver_to_room(carried_spaghetti_bolognese, 1)
      - return_to_station()
  order_fish_and_chips:
    title: fish and chips
    aliases: [fish n chips, fish supper]
    description: "Brings up one portion from the kitchen: battered cod with chips and peas."
    steps:
      - collect_from_kitchen(fish_and_chips, 1)
      - deliver_to_room(carried_fish_and_chips, 1)
      - return_to_station()
  order_a_chicken_curry:
    title: chicken curry
    aliases: [a curry, chicken tikka masala]
    description: "Brings up one portion from the kitchen: chicken tikka masala with rice and naan."
    steps:
      - collect_from_kitchen(chicken_curry, 1)
      - deliver_to_room(carried_chicken_curry, 1)
      - return_to_station()
  order_mushroom_risotto:
    title: mushroom risotto
    aliases: [a risotto, risotto]
    description: "Brings up one portion from the kitchen: a mushroom and parmesan risotto."
    steps:
      - collect_from_kitchen(mushroom_risotto, 1)
      - deliver_to_room(carried_mushroom_risotto, 1)
      - return_to_station()
  order_fries:
    title: a bowl of fries
    aliases: [fries, some chips, a portion of chips]
    description: "Brings up one portion from the kitchen: a bowl of fries."
    steps:
      - collect_from_kitchen(french_fries, 1)
      - deliver_to_room(carried_french_fries, 1)
      - return_to_station()
  order_chicken_wings:
    title: chicken wings
    aliases: [wings, hot wings]
    description: "Brings up one portion from the kitchen: six spicy chicken wings."
    steps:
      - collect_from_kitchen(chicken_wings, 1)
      - deliver_to_room(carried_chicken_wings, 1)
      - return_to_station()
  order_nachos:
    title: nachos
    aliases: [a plate of nachos]
    description: "Brings up one portion from the kitchen: tortilla chips with cheese, salsa and guacamole."
    steps:
      - collect_from_kitchen(nachos, 1)
      - deliver_to_room(carried_nachos, 1)
      - return_to_station()
  order_a_cheese_plate:
    title: cheese plate
    aliases: [a cheese board, cheese and crackers]
    description: "Brings up one portion from the kitchen: three cheeses with crackers and grapes."
    steps:
      - collect_from_kitchen(cheese_plate, 1)
      - deliver_to_room(carried_cheese_plate, 1)
      - return_to_station()
  order_a_sandwich:
    title: order a sandwich
    aliases: [a sandwich, something in a sandwich]
    description: >-
      Brings up the sandwich the guest chooses (club, BLT or grilled cheese), one unless they say how many.
    params:
      - {name: sandwich, type: item, one_of: [club_sandwich, blt_sandwich, grilled_cheese], description: which sandwich}
      - {name: count, type: number, min: 1, max: 4, default: 1, description: how many}
    steps:
      - collect_from_kitchen($sandwich, $count)
      - deliver_to_room(carried_${sandwich}, $count)
      - return_to_station()
  order_a_pizza:
    title: order a pizza
    aliases: [a pizza, pizza]
    description: >-
      Brings up the pizza the guest chooses (margherita, pepperoni or veggie), one unless they say how many.
    params:
      - {name: pizza, type: item, one_of: [margherita_pizza, pepperoni_pizza, veggie_pizza], description: which pizza}
      - {name: count, type: number, min: 1, max: 4, default: 1, description: how many}
    steps:
      - collect_from_kitchen($pizza, $count)
      - deliver_to_room(carried_${pizza}, $count)
      - return_to_station()
  order_a_burger:
    title: order a burger
    aliases: [a burger with fries, burger and fries]
    description: "Brings up the burger the guest chooses (beef, chicken or veggie), one unless they say how many."
    params:
      - {name: burger, type: item, one_of: [beef_burger, chicken_burger, veggie_burger], description: which burger}
      - {name: count, type: number, min: 1, max: 4, default: 1, description: how many}
    steps:
      - collect_from_kitchen($burger, $count)
      - deliver_to_room(carried_${burger}, $count)
      - return_to_station()
  order_a_salad:
    title: order a salad
    aliases: [a salad, salad]
    description: "Brings up the salad the guest chooses (caesar, greek or quinoa), one unless they say how many."
    params:
      - {name: salad, type: item, one_of: [caesar_salad, greek_salad, quinoa_salad], description: which salad}
      - {name: count, type: number, min: 1, max: 4, default: 1, description: how many}
    steps:
      - collect_from_kitchen($salad, $count)
      - deliver_to_room(carried_${salad}, $count)
      - return_to_station()
  order_soup:
    title: order soup
    aliases: [some soup, a bowl of soup, soup]
    description: >-
      Brings up the soup the guest chooses (tomato, chicken noodle or minestrone), one unless they say how many.
    params:
      - {name: soup, type: item, one_of: [tomato_soup, chicken_noodle_soup, minestrone], description: which soup}
      - {name: count, type: number, min: 1, max: 4, default: 1, description: how many}
    steps:
      - collect_from_kitchen($soup, $count)
      - deliver_to_room(carried_${soup}, $count)
      - return_to_station()
  order_dessert:
    title: order dessert
    aliases: [a dessert, something sweet, pudding, dessert]
    description: >-
      Brings up the dessert the guest chooses (chocolate cake, cheesecake, ice cream or fruit salad), one unless
      they say how many.
    params:
      - {name: dessert, type: item, one_of: [chocolate_cake, cheesecake, ice_cream, fruit_salad], description: which dessert}
      - {name: count, type: number, min: 1, max: 4, default: 1, description: how many}
    steps:
      - collect_from_kitchen($dessert, $count)
      - deliver_to_room(carried_${dessert}, $count)
      - return_to_station()
  order_a_kids_meal:
    title: "order a kids' meal"
    aliases: [a kids meal, "a children's meal", something for the kids]
    description: >-
      Brings up the kids' meal the guest chooses (pasta, chicken nuggets or fish fingers), one unless they say
      how many.
    params:
      - {name: meal, type: item, one_of: [kids_pasta, chicken_nuggets, fish_fingers], description: "which kids' meal"}
      - {name: count, type: number, min: 1, max: 4, default: 1, description: how many}
    steps:
      - collect_from_kitchen($meal, $count)
      - deliver_to_room(carried_${meal}, $count)
      - return_to_station()
  afternoon_tea:
    title: afternoon tea
    aliases: [high tea, afternoon tea for one, a cream tea]
    description: "Brings up finger sandwiches, two scones with cream and jam, and a pot of English breakfast tea."
    steps:
      - collect_from_kitchen(finger_sandwiches, 1)
      - collect_from_kitchen(scones, 1)
      - collect_from_bar(english_breakfast_tea, 1)
      - deliver_to_room(carried_finger_sandwiches, 1)
      - deliver_to_room(carried_scones, 1)
      - deliver_to_room(carried_english_breakfast_tea, 1)
      - return_to_station()
  romantic_dinner_for_two:
    title: romantic dinner for two
    aliases: [dinner for two, a romantic dinner, candlelit dinner]
    description: "Brings up two steak frites, a bottle of house red wine and two wine glasses."
    steps:
      - fetch_from_storage(wine_glass, 2)
      - collect_from_kitchen(steak_frites, 2)
      - collect_from_bar(red_wine, 1)
      - deliver_to_room(carried_wine_glass, 2)
      - deliver_to_room(carried_steak_frites, 2)
      - deliver_to_room(carried_red_wine, 1)
      - return_to_station()
  cookies_and_milk:
    title: cookies and milk
    aliases: [milk and cookies, a midnight snack, cookies]
    description: Brings up a plate of chocolate-chip cookies and a glass of cold milk.
    steps:
      - collect_from_kitchen(cookies, 1)
      - collect_from_bar(glass_of_milk, 1)
      - deliver_to_room(carried_cookies, 1)
      - deliver_to_room(carried_glass_of_milk, 1)
      - return_to_station()

  # -- room service: drinks
  order_a_pot_of_tea:
    title: order a pot of tea
    aliases: [a pot of tea, some tea, a cup of tea, a cuppa]
    description: "Brings up a pot of the tea the guest chooses: English breakfast, Earl Grey, green or chamomile."
    params:
      - {name: tea, type: item, one_of: [english_breakfast_tea, earl_grey, green_tea, chamomile_tea], description: which tea}
    steps:
      - collect_from_bar($tea, 1)
      - deliver_to_room(carried_${tea}, 1)
      - return_to_station()
  order_coffee:
    title: order a coffee
    aliases: [a coffee, some coffee, a cup of coffee, coffee please]
    description: >-
      Brings up the coffee the guest chooses (a pot of filter coffee, an espresso, a cappuccino or a pot of
      decaf), one unless they say how many.
    params:
      - {name: coffee, type: item, one_of: [filter_coffee_pot, espresso, cappuccino, decaf_coffee_pot], description: which coffee}
      - {name: count, type: number, min: 1, max: 4, default: 1, description: how many}
    steps:
      - collect_from_bar($coffee, $count)
      - deliver_to_room(carried_${coffee}, $count)
      - return_to_station()
  order_a_bottle_of_wine:
    title: order a bottle of wine
    aliases: [a bottle of wine, some wine, wine please]
    description: "Brings up a bottle of the house wine the guest chooses (red, white or rosé) with two wine glasses."
    params:
      - {name: wine, type: item, one_of: [red_wine, white_wine, rose_wine], description: "red, white or rosé"}
    steps:
      - fetch_from_storage(wine_glass, 2)
      - collect_from_bar($wine, 1)
      - deliver_to_room(carried_wine_glass, 2)
      - deliver_to_room(carried_${wine}, 1)
      - return_to_station()
  champagne_on_ice:
    title: champagne on ice
    aliases: [champagne, a bottle of champagne, bubbly on ice]
    description: Brings up a bottle of champagne in an ice bucket with two champagne flutes.
    steps:
      - fetch_from_storage(ice_bucket, 1)
      - fetch_from_storage(champagne_flute, 2)
      - collect_from_bar(champagne, 1)
      - deliver_to_room(carried_ice_bucket, 1)
      - deliver_to_room(carried_champagne_flute, 2)
      - deliver_to_room(carried_champagne, 1)
      - return_to_station()
  order_a_soft_drink:
    title: order a soft drink
    aliases: [a soft drink, a soda, a fizzy drink, a juice]
    description: >-
      Brings up the soft drink the guest chooses (cola, lemonade, ginger ale, orange juice or apple juice), one
      unless they say how many.
    params:
      - {name: drink, type: item, one_of: [cola, lemonade, ginger_ale, orange_juice, apple_juice], description: which soft drink}
      - {name: count, type: number, min: 1, max: 6, default: 1, description: how many}
    steps:
      - collect_from_bar($drink, $count)
      - deliver_to_room(carried_${drink}, $count)
      - return_to_station()
  order_bottled_water:
    title: order bottled water
    aliases: [bottled water, bottles of water, mineral water, some water]
    description: "Brings up bottles of still or sparkling mineral water, two unless the guest says how many."
    params:
      - {name: water, type: item, one_of: [still_water, sparkling_water], description: still or sparkling}
      - {name: count, type: number, min: 1, max: 6, default: 2, description: how many}
    steps:
      - collect_from_bar($water, $count)
      - deliver_to_room(carried_${water}, $count)
      - return_to_station()
  order_hot_chocolate:
    title: hot chocolate
    aliases: [a hot chocolate, hot cocoa, a mug of cocoa]
    description: Brings up a mug of hot chocolate from the bar.
    steps:
      - collect_from_bar(hot_chocolate, 1)
      - deliver_to_room(carried_hot_chocolate, 1)
      - return_to_station()
  order_warm_milk:
    title: a glass of warm milk
    aliases: [warm milk, hot milk]
    description: Brings up a glass of warm milk from the bar.
    steps:
      - collect_from_bar(warm_milk, 1)
      - deliver_to_room(carried_warm_milk, 1)
      - return_to_station()
  order_beers:
    title: order some beers
    aliases: [a couple of beers, some beer, cold beers, beers]
    description: Brings up two bottles of lager from the bar.
    steps:
      - collect_from_bar(beer, 2)
      - deliver_to_room(carried_beer, 2)
      - return_to_station()
  order_iced_tea:
    title: iced tea
    aliases: [an iced tea, peach iced tea]
    description: Brings up a glass of peach iced tea from the bar.
    steps:
      - collect_from_bar(iced_tea, 1)
      - deliver_to_room(carried_iced_tea, 1)
      - return_to_station()
  order_a_smoothie:
    title: a smoothie
    aliases: [a fruit smoothie, berry smoothie]
    description: Brings up a mixed-berry smoothie from the bar.
    steps:
      - collect_from_bar(smoothie, 1)
      - deliver_to_room(carried_smoothie, 1)
      - return_to_station()
  restock_the_minibar:
    title: restock the minibar
    aliases: [refill the minibar, minibar restock, the minibar is empty, top up the minibar]
    description: "Puts two colas, two bottles of still water and two beers in the minibar."
    steps:
      - collect_from_bar(cola, 2)
      - collect_from_bar(still_water, 2)
      - collect_from_bar(beer, 2)
      - place_in_room(carried_cola, 2)
      - place_in_room(carried_still_water, 2)
      - place_in_room(carried_beer, 2)
      - return_to_station()
