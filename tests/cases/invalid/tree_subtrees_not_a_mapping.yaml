tree: t
root: {type: say, text: hi}
subtrees: oops
