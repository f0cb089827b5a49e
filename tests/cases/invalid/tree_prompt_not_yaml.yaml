tree: passwd
prompts: ../../../../../../../../etc/passwd
root: {type: say, text: hi}
