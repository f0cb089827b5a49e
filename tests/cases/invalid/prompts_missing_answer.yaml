prompts:
  ask:
    user: Is it ambiguous?
