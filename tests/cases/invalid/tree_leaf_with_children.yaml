tree: t
root:
  type: sequence
  children:
    - type: say
      text: hello
      children: [{type: success}]
