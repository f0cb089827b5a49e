tree: t
prompts:
  prompts:
    ask: {answer: yes_no, user: "{{ history }} Is it ambiguous?"}
root:
  type: sequence
  children:
    - {type: llm_chek, prompt: ask}
