tree: t
prompts:
  prompts:
    ask: {answer: yes_no, user: 'Conversation: {{ histroy }} Is it ambiguous?'}
root: {type: llm_check, prompt: ask}
