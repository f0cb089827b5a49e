# yaml-language-server: $schema=../schemas/tree.schema.json
#
# The paper's single-prompt baseline: one LLM call per user message answers everything. As in the paper,
# a JSON plan in the reply is executed without checking it (set `validate: true` to check it).
tree: baseline
description: The paper's single-prompt baseline as a one-node tree.
prompts: prompts/baseline.yaml
root: {type: single_prompt, name: baseline, prompt: baseline}
