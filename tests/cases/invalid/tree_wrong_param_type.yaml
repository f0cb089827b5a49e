tree: t
root:
  type: retry
  attempts: three
  children: [{type: success}]
