tree: t
prompts:
  prompts:
    ask: {answer: yes_no, user: "{{ history }} Is it ambiguous?"}
root:
  type: sequence
  children:
    - {type: llm_check, prompt: ask}
    - {type: llm_check, prompt: aks}
