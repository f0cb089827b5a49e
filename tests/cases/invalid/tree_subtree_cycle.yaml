tree: t
root: {type: subtree, ref: a}
subtrees:
  a:
    type: sequence
    children:
      - {type: subtree, ref: b}
  b:
    type: selector
    children:
      - {type: subtree, ref: a}
