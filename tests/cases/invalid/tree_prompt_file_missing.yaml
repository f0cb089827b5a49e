tree: t
prompts: nowhere/prompts.yaml
root: {type: success}
