tree: t
root:
  type: inverter
  children:
    - {type: success}
    - {type: failure}
