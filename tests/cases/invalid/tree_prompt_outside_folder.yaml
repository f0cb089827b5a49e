tree: outside
prompts: ../../../domains/kitchen/domain.yaml
root: {type: say, text: hi}
