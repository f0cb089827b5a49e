tree: t
root:
  type: retry
  children: [{type: success}]
