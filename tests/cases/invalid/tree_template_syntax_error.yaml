tree: t
prompts:
  prompts:
    ask: {answer: yes_no, user: '{{ history  Is it?'}
root: {type: llm_check, prompt: ask}
