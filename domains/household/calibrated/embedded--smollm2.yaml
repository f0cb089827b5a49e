# Fitted by `bt-action calibrate --domain household --model embedded/smollm2 --epsilon 0.15`; do not edit by hand.
model: embedded/smollm2
domain: household
epsilon: 0.15
date: '2026-12-12'
data_hash: 2c7169bb73e98258
nodes:
  user_agrees:
    threshold: 0.502626
    n: 5
    auc: 0.75
    auc_ci:
    - 0.375
    - 1.0
    informative: false
    prompt_hash: a58fbb01ebb6bfa5
    accuracy_at_half: 0.3333
    accuracy_calibrated: 0.3333
  ambiguity:
    threshold: 0.279464
    n: 28
    auc: 0.4486
    auc_ci:
    - 0.2378
    - 0.6622
    informative: false
    prompt_hash: 35933f2e33da74a6
    accuracy_at_half: 0.8947
    accuracy_calibrated: 0.6316
  known_task:
    threshold: 0.592101
    n: 28
    auc: 0.6629
    auc_ci:
    - 0.4638
    - 0.8348
    informative: false
    prompt_hash: f1f66a68784d6edd
    accuracy_at_half: 0.3684
    accuracy_calibrated: 0.7368
  mapping:
    threshold: 0.715066
    n: 16
    auc: 0.4438
    auc_ci:
    - 0.2249
    - 0.6982
    informative: false
    prompt_hash: 46348cace923f119
    accuracy_at_half: 0.6
    accuracy_calibrated: 0.5
  feasibility:
    threshold: 0.210899
    n: 19
    auc: 0.7212
    auc_ci:
    - 0.524
    - 0.8894
    informative: true
    prompt_hash: 49dbce346fd1f634
    accuracy_at_half: 0.3333
    accuracy_calibrated: 0.6667
  physical_request:
    threshold: 0.421853
    n: 24
    auc: 0.5321
    auc_ci:
    - 0.2692
    - 0.8397
    informative: false
    prompt_hash: 4f9bd0a30895c9a0
    accuracy_at_half: 0.2632
    accuracy_calibrated: 0.4211
  capability:
    threshold: 0.682665
    n: 19
    auc: 0.7103
    auc_ci:
    - 0.5034
    - 0.9034
    informative: true
    prompt_hash: 24668c49f7c6d5f4
    accuracy_at_half: 0.7333
    accuracy_calibrated: 0.5333
  needs_new_plan:
    threshold: 0.625199
    n: 16
    auc: 0.5207
    auc_ci:
    - 0.2781
    - 0.7456
    informative: false
    prompt_hash: 0f219e59ba315632
    accuracy_at_half: 0.3
    accuracy_calibrated: 0.6
knowno:
  task_options:
    qhat: 0.9569
    n: 20
    prompt_hash: 67a1af1498c4a2b5
    permutations: 3
    coverage: 1.0
    set_size: 10.2941
    help_rate: 1.0
objective: balanced_accuracy
