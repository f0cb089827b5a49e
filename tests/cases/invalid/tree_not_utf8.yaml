tree: t
root: {type: say, text: "café"}
