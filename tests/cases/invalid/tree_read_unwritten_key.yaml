tree: t
blackboard:
  plan: {description: a plan}
root: {type: validate_plan, plan: plna}
