tree: t
root:
  type: selector
  children: []
