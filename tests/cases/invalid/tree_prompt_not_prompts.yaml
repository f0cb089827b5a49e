# a YAML file inside the folder that is not a prompt file
tree: other
prompts: domain_bad_enum.yaml
root: {type: say, text: hi}
