# Fitted by `bt-action calibrate --domain kitchen --model embedded/smollm2 --epsilon 0.15`; do not edit by hand.
model: embedded/smollm2
domain: kitchen
epsilon: 0.15
date: '2026-12-20'
data_hash: dcf6dced19145bb5
nodes:
  user_agrees:
    threshold: 0.435803
    n: 11
    auc: 0.6875
    auc_ci:
    - 0.425
    - 0.925
    informative: false
    prompt_hash: a58fbb01ebb6bfa5
    accuracy_at_half: 0.5714
    accuracy_calibrated: 0.5714
  ambiguity:
    threshold: 0.401667
    n: 62
    auc: 0.3915
    auc_ci:
    - 0.2429
    - 0.5368
    informative: false
    prompt_hash: 35933f2e33da74a6
    accuracy_at_half: 0.8333
    accuracy_calibrated: 0.8333
  known_task:
    threshold: 0.589596
    n: 62
    auc: 0.4905
    auc_ci:
    - 0.3703
    - 0.6149
    informative: false
    prompt_hash: f1f66a68784d6edd
    accuracy_at_half: 0.4524
    accuracy_calibrated: 0.5
  mapping:
    threshold: 0.645708
    n: 40
    auc: 0.4207
    auc_ci:
    - 0.2901
    - 0.5604
    informative: false
    prompt_hash: 46348cace923f119
    accuracy_at_half: 0.4444
    accuracy_calibrated: 0.3704
  feasibility:
    threshold: 0.226414
    n: 43
    auc: 0.6535
    auc_ci:
    - 0.5075
    - 0.7825
    informative: true
    prompt_hash: 49dbce346fd1f634
    accuracy_at_half: 0.3235
    accuracy_calibrated: 0.6176
  physical_request:
    threshold: 0.494016
    n: 60
    auc: 0.3246
    auc_ci:
    - 0.1512
    - 0.5048
    informative: false
    prompt_hash: 4f9bd0a30895c9a0
    accuracy_at_half: 0.1053
    accuracy_calibrated: 0.1053
  capability:
    threshold: 0.70891
    n: 43
    auc: 0.6209
    auc_ci:
    - 0.4851
    - 0.7582
    informative: false
    prompt_hash: 24668c49f7c6d5f4
    accuracy_at_half: 0.7941
    accuracy_calibrated: 0.5588
  needs_new_plan:
    threshold: 0.674835
    n: 40
    auc: 0.5351
    auc_ci:
    - 0.3946
    - 0.6766
    informative: false
    prompt_hash: 0f219e59ba315632
    accuracy_at_half: 0.5185
    accuracy_calibrated: 0.4074
knowno:
  task_options:
    qhat: 0.9777
    n: 51
    prompt_hash: 67a1af1498c4a2b5
    permutations: 1
    coverage: 0.9429
    set_size: 9.9714
    help_rate: 1.0
objective: balanced_accuracy
texts: {}
