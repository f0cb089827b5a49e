# Fitted by `bt-action calibrate --domain barista --model embedded/smollm2 --epsilon 0.15`; do not edit by hand.
model: embedded/smollm2
domain: barista
epsilon: 0.15
date: '2026-12-12'
data_hash: d7fe90f27c154fc6
nodes:
  user_agrees:
    threshold: 0.443399
    n: 5
    auc: 1.0
    auc_ci:
    - 1.0
    - 1.0
    informative: true
    prompt_hash: a58fbb01ebb6bfa5
    accuracy_at_half: 1.0
    accuracy_calibrated: 1.0
  ambiguity:
    threshold: 0.283155
    n: 28
    auc: 0.3189
    auc_ci:
    - 0.1432
    - 0.5135
    informative: false
    prompt_hash: 35933f2e33da74a6
    accuracy_at_half: 0.8947
    accuracy_calibrated: 0.8421
  known_task:
    threshold: 0.570123
    n: 28
    auc: 0.4683
    auc_ci:
    - 0.2805
    - 0.6584
    informative: false
    prompt_hash: f1f66a68784d6edd
    accuracy_at_half: 0.3158
    accuracy_calibrated: 0.3684
  mapping:
    threshold: 0.510023
    n: 16
    auc: 0.4734
    auc_ci:
    - 0.2544
    - 0.7278
    informative: false
    prompt_hash: 46348cace923f119
    accuracy_at_half: 0.4
    accuracy_calibrated: 0.4
  feasibility:
    threshold: 0.162454
    n: 19
    auc: 0.6587
    auc_ci:
    - 0.4327
    - 0.851
    informative: false
    prompt_hash: 49dbce346fd1f634
    accuracy_at_half: 0.3333
    accuracy_calibrated: 0.6667
  physical_request:
    threshold: 0.295116
    n: 24
    auc: 0.6158
    auc_ci:
    - 0.3263
    - 0.8737
    informative: false
    prompt_hash: 4f9bd0a30895c9a0
    accuracy_at_half: 0.1053
    accuracy_calibrated: 0.8421
  capability:
    threshold: 0.740738
    n: 19
    auc: 0.4897
    auc_ci:
    - 0.2759
    - 0.7103
    informative: false
    prompt_hash: 24668c49f7c6d5f4
    accuracy_at_half: 0.8
    accuracy_calibrated: 0.3333
  needs_new_plan:
    threshold: 0.603239
    n: 16
    auc: 0.4911
    auc_ci:
    - 0.2604
    - 0.7396
    informative: false
    prompt_hash: 0f219e59ba315632
    accuracy_at_half: 0.4
    accuracy_calibrated: 0.5
knowno:
  task_options:
    qhat: 0.954
    n: 20
    prompt_hash: 67a1af1498c4a2b5
    permutations: 3
    coverage: 0.9412
    set_size: 9.2941
    help_rate: 1.0
objective: balanced_accuracy
