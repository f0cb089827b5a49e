# yaml-language-server: $schema=../../../schemas/domain.schema.json
domain: tiny
title: Tiny kitchen
persona: {name: Robo, role: a tiny test robot, greeting: Hello!}
plans: {end_with: [serve], use_up: [toast]}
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
  serve:
    description: Serves the dish.
tasks:
  toast:
    title: toast
    description: Toasts three slices, plates two and serves them.
    steps:
      - toast_bread(3)
      - place_on_plate(toasted_bread, 2)
      - serve()
