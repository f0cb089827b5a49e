tree: t
root: {type: success}
subtrees:
  orphan: {type: failure}
