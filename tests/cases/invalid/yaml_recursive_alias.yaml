tree: loop
root: &node {type: sequence, children: [*node]}
