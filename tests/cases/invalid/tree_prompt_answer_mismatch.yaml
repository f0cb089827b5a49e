tree: t
prompts:
  prompts:
    ask: {answer: text, user: "Is it ambiguous?"}
root: {type: llm_check, prompt: ask}
