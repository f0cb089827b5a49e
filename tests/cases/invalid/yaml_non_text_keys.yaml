tree: keys
root: {type: say, text: hi}
blackboard:
  1: {description: a number}
  ~: {description: null}
  yes: {description: a boolean}
  1.5: {description: a float}
  ? [a, list]
  : {description: a list}
