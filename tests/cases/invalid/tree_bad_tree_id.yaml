tree: My Tree
root: {type: success}
