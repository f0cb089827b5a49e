tree: t
root:
  type: selector
  children:
    - {type: success, name: done}
    - {type: failure, name: done}
