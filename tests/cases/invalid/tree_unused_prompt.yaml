tree: t
prompts:
  prompts:
    ask: {answer: yes_no, user: "Is it?"}
    spare: {answer: text, user: Say something.}
root: {type: llm_check, prompt: ask}
