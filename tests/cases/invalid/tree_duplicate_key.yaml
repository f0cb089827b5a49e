tree: t
root:
  type: say
  text: hello
  text: again
