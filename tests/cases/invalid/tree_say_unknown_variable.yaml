tree: t
root:
  type: sequence
  children:
    - {type: say, text: 'You said {{ user_input }}, so {{ replly }}'}
