# Cross-file subtrees with parameters and remapping (tests/test_subtrees.py).
tree: uses_library

blackboard:
  draft: {description: Where this tree keeps what the library calls `plan`.}
  candidates: {description: "Tasks to offer (the shipped offer_candidates reads them).", default: []}
root:
  type: selector
  name: root
  children:
    - {type: subtree, name: forget draft, ref: lib/dialogue.yaml#forget_key, remap: {plan: draft}}
    - {type: subtree, name: ask first, ref: lib/dialogue.yaml#confirm_then, with: {question: "Are you sure?"}}
    - {type: subtree, name: ask again, ref: lib/dialogue.yaml#confirm_then,
       with: {question: "Really?", category: fallback}}
    - {type: subtree, name: candidates, ref: bt_action#offer_candidates}
