tree: t
root:
  type: sequence
  children:
    - {type: subtree, ref: modifcation}
subtrees:
  modification: {type: success}
