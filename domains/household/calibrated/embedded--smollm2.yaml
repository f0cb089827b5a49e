# Fitted by `bt-action calibrate --domain household --model embedded/smollm2 --epsilon 0.15`; do not edit by hand.
model: embedded/smollm2
domain: household
epsilon: 0.15
date: '2026-12-20'
data_hash: 8578d6768b1ded39
nodes:
  user_agrees:
    threshold: 0.477472
    n: 6
    auc: 0.75
    auc_ci:
    - 0.375
    - 1.0
    informative: false
    prompt_hash: a58fbb01ebb6bfa5
    accuracy_at_half: 0.5
    accuracy_calibrated: 0.5
  ambiguity:
    threshold: 0.280144
    n: 44
    auc: 0.4809
    auc_ci:
    - 0.2995
    - 0.6404
    informative: false
    prompt_hash: 35933f2e33da74a6
    accuracy_at_half: 0.875
    accuracy_calibrated: 0.5938
  known_task:
    threshold: 0.590913
    n: 44
    auc: 0.632
    auc_ci:
    - 0.49
    - 0.7749
    informative: false
    prompt_hash: f1f66a68784d6edd
    accuracy_at_half: 0.3438
    accuracy_calibrated: 0.5312
  mapping:
    threshold: 0.643038
    n: 23
    auc: 0.4853
    auc_ci:
    - 0.2971
    - 0.6712
    informative: false
    prompt_hash: 46348cace923f119
    accuracy_at_half: 0.4737
    accuracy_calibrated: 0.3684
  feasibility:
    threshold: 0.179627
    n: 31
    auc: 0.685
    auc_ci:
    - 0.4927
    - 0.8608
    informative: false
    prompt_hash: 49dbce346fd1f634
    accuracy_at_half: 0.2083
    accuracy_calibrated: 0.8333
  physical_request:
    threshold: 0.286895
    n: 39
    auc: 0.5813
    auc_ci:
    - 0.371
    - 0.8036
    informative: false
    prompt_hash: 4f9bd0a30895c9a0
    accuracy_at_half: 0.3125
    accuracy_calibrated: 0.7812
  capability:
    threshold: 0.711333
    n: 31
    auc: 0.6836
    auc_ci:
    - 0.5121
    - 0.8454
    informative: true
    prompt_hash: 24668c49f7c6d5f4
    accuracy_at_half: 0.875
    accuracy_calibrated: 0.5833
  needs_new_plan:
    threshold: 0.644694
    n: 23
    auc: 0.4966
    auc_ci:
    - 0.3152
    - 0.6712
    informative: false
    prompt_hash: 0f219e59ba315632
    accuracy_at_half: 0.4737
    accuracy_calibrated: 0.5263
knowno:
  task_options:
    qhat: 0.9385
    n: 33
    prompt_hash: 67a1af1498c4a2b5
    permutations: 3
    coverage: 0.8571
    set_size: 9.2857
    help_rate: 1.0
objective: balanced_accuracy
texts: {}
