tree: t
root: {type: say, text: hi, category: clearr}
