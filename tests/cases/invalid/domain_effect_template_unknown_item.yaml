# yaml-language-server: $schema=../../../schemas/domain.schema.json
domain: tiny
title: Tiny kitchen
persona: {name: Robo, role: a tiny test robot, greeting: Hello!}
plans: {end_with: [serve]}
item_kinds:
  ingredient: Raw food.
  toast: Toasted bread.
items:
  bread: {kind: ingredient, description: Sliced bread., stock: 4}
  toasted_bread: {kind: toast, description: Toasted bread.}
actions:
  toast_bread:
    description: Toasts bread.
    params: [{name: count, type: number, min: 1, max: 6}]
    consumes: {bread: $count}
    produces: {toasted_bread: $count}
  place_on_plate:
    description: Plates an item.
    params: [{name: item, type: item, kinds: [toast]}, {name: count, type: number, min: 1, max: 4}]
    consumes: {$item: $count}
  spread_on_bread:
    description: Spreads something on toast.
    params: [{name: spread, type: item, kinds: [ingredient]}]
    consumes: {toasted_bread: 1, $spread: 1}
    produces: {"${spread}_toast": 1}
  serve:
    description: Serves the dish.
tasks:
  toast:
    title: toast
    description: Toasts bread and serves it.
    steps:
      - toast_bread(2)
      - place_on_plate(toasted_bread, 2)
      - serve()
