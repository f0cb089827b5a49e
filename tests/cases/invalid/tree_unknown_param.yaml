tree: t
prompts:
  prompts:
    ask: {answer: yes_no, user: "{{ history }} Is it ambiguous?"}
root: {type: llm_check, promt: ask}
