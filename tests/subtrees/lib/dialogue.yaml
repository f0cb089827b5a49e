# A library of subtrees for tests/test_subtrees.py, used from ../uses_library.yaml.
tree: dialogue_library
description: Subtrees with parameters, used from another file.
blackboard:
  plan: {description: A proposal.}
root:
  type: selector
  name: examples
  children:
    - {type: subtree, name: example forget, ref: forget_key}
    - {type: subtree, name: example ask, ref: confirm_then, with: {question: "Shall I?"}}
subtrees:
  confirm_then:
    params:
      question: {description: What the robot asks before waiting.}
      category: {description: The turn's category, default: ambiguous}
    type: sequence
    name: confirm then
    children:
      - {type: say, name: ask, text: "${question}", category: "${category}"}
      - {type: await_user, name: wait for answer}
  forget_key:
    type: sequence
    name: forget key
    children:
      - {type: key_exists, name: is set, key: plan}
      - {type: unset_key, name: unset, key: plan}
