tree: t
root:
  type: sequence
  children:
    - {type: success
    - {type: failure}
